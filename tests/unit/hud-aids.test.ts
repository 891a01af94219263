// @vitest-environment happy-dom
/**
 * The HUD's drivetrain chips: which show (an aid switched on, a differential that is not
 * open), which are lit (the aid acted within the hold time), from a state snapshot; and where
 * they go: inside the view, clear of every other part of the HUD and of the touch buttons.
 */
import 'vitest-canvas-mock';
import { describe, expect, it } from 'vitest';
import { CHANNELS } from '../../packages/car-physics-engine/src/physics/channels';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { defaultParams } from '../../packages/car-physics-engine/src/physics/schema';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { AID_CHIPS, AidActivity, HOLD_S, differentialLabel } from '../../src/render/aid-activity';
import { Hud, type HudInfo } from '../../src/render/hud';
import type { HudAidsInfo } from '../../src/render/hud-aids';
import { type R, hudInfo as baseHudInfo, overlap, touchButtons } from './render-helpers';

const hudInfo = (touch: boolean, aids: HudAidsInfo): HudInfo => baseHudInfo({ touch, aids });

describe('aid chips from the schema and the channels', () => {
  it('one chip per aid switch with an activity channel, in schema order', () => {
    expect(AID_CHIPS.map((c) => c.label)).toEqual(['ABS', 'TCS', 'ESC']);
    for (const c of AID_CHIPS) expect(CHANNELS.some((ch) => ch.name === c.channel)).toBe(true);
  });

  it('a chip for a differential that is not open', () => {
    expect(differentialLabel('open')).toBeNull();
    expect(differentialLabel('limitedSlip')).toEqual({ long: 'LSD', short: 'LSD' });
    expect(differentialLabel('locked')).toEqual({ long: 'LOCKED DIFF', short: 'LOCKED' });
  });
});

describe('aid activity as the chips show it', () => {
  const s = createState(compileConfig(defaultParams()), {});

  it('keeps the largest activity of the frame’s steps, and holds it lit a while', () => {
    const a = new AidActivity();
    // Sixteen steps in a frame; ABS acts in one of them only.
    for (let i = 0; i < 16; i++) {
      s.absActive = i === 5 ? 0.4 : 0;
      a.sample(s);
    }
    a.frame(1 / 60);
    expect(Array.from(a.level)).toEqual([0.4, 0, 0]);
    // No more activity: still lit within the hold time, dark after it.
    s.absActive = 0;
    let t = 0;
    while (t + 1 / 60 < HOLD_S - 1e-9) {
      a.sample(s);
      a.frame(1 / 60);
      t += 1 / 60;
      expect(a.level[0]).toBe(0.4);
    }
    for (let i = 0; i < 3; i++) a.frame(1 / 60);
    expect(a.level[0]).toBe(0);
  });

  it('stays as it was while paused, and forgets on a reset', () => {
    const a = new AidActivity();
    s.tcsActive = 1;
    a.sample(s);
    s.tcsActive = 0;
    a.frame(1 / 60);
    for (let i = 0; i < 100; i++) a.frame(0);
    expect(a.level[1]).toBe(1);
    a.clear();
    expect(Array.from(a.level)).toEqual([0, 0, 0]);
  });
});

describe('HUD drivetrain chips', () => {
  it('show only for the aids switched on, and light up while an aid acts', () => {
    const hud = new Hud(() => document.createElement('canvas'));
    const ctx = document.createElement('canvas').getContext('2d')!;
    const level = new Float64Array(3);
    const on = { abs: true, tcs: false, esc: true };
    hud.draw(ctx, hudInfo(false, { on, level, differential: 'open' }), 1280, 720, 1);
    expect(hud.aidChipStates()).toEqual([
      { name: 'abs', text: 'ABS', lit: false },
      { name: 'esc', text: 'ESC', lit: false },
    ]);
    expect(hud.chipRects.has('abs')).toBe(true);
    expect(hud.chipRects.has('tcs')).toBe(false);
    expect(hud.chipRects.has('differential')).toBe(false);
    level[2] = 0.7;
    const all = { abs: true, tcs: true, esc: true };
    hud.draw(ctx, hudInfo(false, { on: all, level, differential: 'locked' }), 1280, 720, 1);
    expect(hud.aidChipStates()).toEqual([
      { name: 'abs', text: 'ABS', lit: false },
      { name: 'tcs', text: 'TCS', lit: false },
      { name: 'esc', text: 'ESC', lit: true },
      { name: 'differential', text: 'LOCKED DIFF', lit: false },
    ]);
    // Switched off again: the chips and their rectangles go.
    const none = { abs: false, tcs: false, esc: false };
    hud.draw(ctx, hudInfo(false, { on: none, level, differential: 'open' }), 1280, 720, 1);
    expect(hud.aidChipStates()).toEqual([]);
    for (const n of ['abs', 'tcs', 'esc', 'differential']) expect(hud.chipRects.has(n)).toBe(false);
  });

  for (const [w, h, touch] of [
    [390, 844, true],
    [390, 664, true],
    [390, 506, false],
    [1280, 720, false],
    [1024, 600, true],
    [700, 900, false],
  ] as const) {
    it(`all four sit above the speed, overlapping nothing, in a ${w} × ${h} view${touch ? ' (touch)' : ''}`, () => {
      const hud = new Hud(() => document.createElement('canvas'));
      const ctx = document.createElement('canvas').getContext('2d')!;
      const aids = {
        on: { abs: true, tcs: true, esc: true },
        level: new Float64Array([1, 0, 0.5]),
        differential: 'limitedSlip',
      };
      hud.draw(ctx, hudInfo(touch, aids), w, h, 1);
      const names = ['abs', 'tcs', 'esc', 'differential'];
      for (const n of names) expect(hud.chipRects.has(n), n).toBe(true);
      const speed = hud.parts.speed;
      for (const n of names) {
        const r = hud.chipRects.get(n)!;
        expect(r.y + r.height, n).toBeLessThanOrEqual(speed.y);
        expect(r.x, n).toBeGreaterThanOrEqual(speed.x);
        expect(r.y, n).toBeGreaterThanOrEqual(hud.parts.tach.y - 1);
      }
      const rects: [string, R][] = [
        ...Object.entries(hud.parts)
          .filter(([name, r]) => name !== 'chips' && r.width > 0)
          .map(([name, r]): [string, R] => [name, r]),
        ...[...hud.chipRects].map(([name, r]): [string, R] => [`chip ${name}`, r]),
        ...(touch ? Object.entries(touchButtons(w, h)) : []),
      ];
      for (const [name, r] of rects) {
        expect(r.x, name).toBeGreaterThanOrEqual(0);
        expect(r.y, name).toBeGreaterThanOrEqual(0);
        expect(r.x + r.width, name).toBeLessThanOrEqual(w);
        expect(r.y + r.height, name).toBeLessThanOrEqual(h);
      }
      for (let i = 0; i < rects.length; i++) {
        for (let j = i + 1; j < rects.length; j++) {
          const [a, ra] = rects[i]!;
          const [b, rb] = rects[j]!;
          expect(overlap(ra, rb), `${a} and ${b}`).toBe(false);
        }
      }
    });
  }
});
