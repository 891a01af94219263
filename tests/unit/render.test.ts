// @vitest-environment happy-dom
import 'vitest-canvas-mock';
import { describe, expect, it, vi } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  DEFAULT_PRESET,
  presetParams,
} from '../../packages/car-physics-engine/src/physics/presets';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { Camera, MAX_PX_PER_M, MIN_PX_PER_M } from '../../src/render/camera';
import { carDims } from '../../src/render/car-view';
import { forceScaleMPerN } from '../../src/render/debug-overlay';
import { Hud, type HudInfo, gearLabel, niceLengthM, speedIn } from '../../src/render/hud';
import { Renderer } from '../../src/render/renderer';
import { SkidMarks } from '../../src/render/skid-marks';
import { Smoke } from '../../src/render/smoke';
import { type R, hudInfo, overlap, touchButtons } from './render-helpers';

const cfg = compileConfig(presetParams(DEFAULT_PRESET));

describe('camera', () => {
  const p = { x: 0, y: 0 };

  it('north-up: east is to the right, north is up (the canvas y is flipped)', () => {
    const cam = new Camera();
    cam.update(10, 20, 1.2, 800, 600, 1);
    cam.toScreen(10, 20, p);
    expect(p).toEqual({ x: 400, y: 300 });
    cam.toScreen(11, 20, p);
    expect(p.x).toBeCloseTo(400 + cam.pxPerM, 9);
    expect(p.y).toBeCloseTo(300, 9);
    cam.toScreen(10, 21, p);
    expect(p.x).toBeCloseTo(400, 9);
    expect(p.y).toBeCloseTo(300 - cam.pxPerM, 9);
  });

  it('rotating: the car heading points straight up the screen', () => {
    const cam = new Camera();
    cam.mode = 'rotating';
    for (const h of [0, 0.7, 2, -2.5, 9]) {
      cam.update(3, -4, h, 800, 600, 2);
      const c = { x: 0, y: 0 };
      cam.toScreen(3, -4, c);
      cam.toScreen(3 + Math.cos(h), -4 + Math.sin(h), p);
      expect(p.x - c.x).toBeCloseTo(0, 9);
      expect(c.y - p.y).toBeCloseTo(cam.pxPerM * 2, 9);
      // Left of the car (heading + 90°) is to the left of the screen.
      cam.toScreen(3 - Math.sin(h), -4 + Math.cos(h), p);
      expect(p.x - c.x).toBeCloseTo(-cam.pxPerM * 2, 9);
    }
  });

  it('toWorld inverts toScreen, and the zoom stays in its limits', () => {
    const cam = new Camera();
    cam.mode = 'rotating';
    cam.update(-50, 12, 0.4, 1024, 768, 1.5);
    const w = { x: 0, y: 0 };
    cam.toScreen(-47.5, 19, p);
    cam.toWorld(p.x, p.y, w);
    expect(w.x).toBeCloseTo(-47.5, 9);
    expect(w.y).toBeCloseTo(19, 9);
    cam.zoomBy(1e6);
    expect(cam.pxPerM).toBe(MAX_PX_PER_M);
    cam.zoomBy(1e-9);
    expect(cam.pxPerM).toBe(MIN_PX_PER_M);
  });
});

/** A state whose rear wheels spin (slip ratio 1) at (x, y). */
function spinningState(x: number, y: number) {
  const s = createState(cfg, { xM: x, yM: y });
  s.slipRatio[2] = s.slipRatio[3] = 1;
  s.gripDemand[2] = s.gripDemand[3] = 3;
  return s;
}

describe('skid marks', () => {
  it('lays a mark behind each sliding tyre as the car moves', () => {
    const sk = new SkidMarks();
    for (let i = 0; i < 10; i++) sk.update(spinningState(i * 0.5, 0), cfg, i * 0.02);
    // Two rear wheels, nine moves each (the first position only starts the trail).
    expect(sk.count).toBe(18);
  });

  it('lays no mark for gripping tyres, nor across a jump (reset)', () => {
    const sk = new SkidMarks();
    for (let i = 0; i < 10; i++) sk.update(createState(cfg, { xM: i }), cfg, i);
    expect(sk.count).toBe(0);
    sk.update(spinningState(0, 0), cfg, 0);
    sk.update(spinningState(100, 0), cfg, 0.1);
    expect(sk.count).toBe(0);
  });

  it('is a ring: memory is bounded however long the car slides', () => {
    const sk = new SkidMarks({ capacity: 64, lifeS: 1e9 });
    for (let i = 0; i < 10_000; i++) sk.add(i, 0, i + 1, 0, i);
    expect(sk.count).toBe(64);
  });

  it('drops marks older than their life', () => {
    const sk = new SkidMarks({ capacity: 100, lifeS: 10 });
    for (let i = 0; i < 20; i++) sk.add(i, 0, i + 1, 0, i);
    sk.expire(25);
    // Born at 16…19 are younger than 10 s at t = 25.
    expect(sk.count).toBe(4);
    sk.expire(100);
    expect(sk.count).toBe(0);
  });

  it('draws thousands of segments with one stroke per fade level', () => {
    const sk = new SkidMarks({ capacity: 5000, lifeS: 20 });
    for (let i = 0; i < 5000; i++) sk.add(i * 0.1, 0, i * 0.1 + 0.1, 0, (i / 5000) * 20);
    const ctx = document.createElement('canvas').getContext('2d')!;
    const stroke = vi.spyOn(ctx, 'stroke');
    sk.draw(ctx, 20, 0.25);
    expect(stroke.mock.calls.length).toBeGreaterThan(1);
    expect(stroke.mock.calls.length).toBeLessThanOrEqual(8);
  });
});

describe('smoke', () => {
  it('puffs on wheelspin only, from a bounded pool, and fades out', () => {
    const sm = new Smoke({ capacity: 50, lifeS: 1 });
    sm.update(createState(cfg), cfg, 0, 0.1);
    expect(sm.count).toBe(0);
    let t = 0;
    for (let i = 0; i < 200; i++) {
      t += 1 / 60;
      sm.update(spinningState(i * 0.3, 0), cfg, t, 1 / 60);
    }
    expect(sm.count).toBe(50);
    sm.update(createState(cfg), cfg, t + 2, 0);
    expect(sm.count).toBe(0);
  });
});

describe('renderer', () => {
  it('sizes the backing store in device pixels (crisp on high-DPI screens)', () => {
    const canvas = document.createElement('canvas');
    const r = new Renderer(canvas);
    r.resize(640, 360, 2);
    expect([canvas.width, canvas.height]).toEqual([1280, 720]);
    r.resize(641, 361, 1.5, 962, 542);
    expect([canvas.width, canvas.height]).toEqual([962, 542]);
  });

  it('draws a frame with the debug overlay without throwing', () => {
    const canvas = document.createElement('canvas');
    const r = new Renderer(canvas);
    r.resize(800, 450, 1);
    const s = spinningState(0, 0);
    const frame = {
      state: s,
      cfg,
      pose: { xM: 0, yM: 0, headingRad: 0.3, steerAngleRad: 0.2 },
      simDtS: 1 / 60,
      hud: {
        speedMps: 12,
        vLongMps: 12,
        units: 'kmh' as const,
        engineRpm: 4000,
        redlineRpm: 6000,
        gear: 2,
        autoShift: true,
        throttle: 1,
        brake: 0,
        handbrake: 0,
        model: cfg.params.model,
        shaping: true,
        camera: 'northUp' as const,
        sound: false,
        gamepad: '',
        paused: true,
        pxPerM: 14,
        touch: false,
      },
      debug: true,
      debugInfo: { fps: 60, workMs: 1, p95WorkMs: 2, stepsLastFrame: 16, alpha: 0.5 },
    };
    for (let i = 0; i < 3; i++) r.draw(frame);
    expect(r.framesDrawn).toBe(3);
    expect(r.smoke.count).toBeGreaterThan(0);
  });
});

describe('view helpers', () => {
  it('labels gears, converts speeds and picks scale-bar lengths', () => {
    expect([gearLabel(-1), gearLabel(0), gearLabel(3)]).toEqual(['R', 'N', '3']);
    expect(speedIn('kmh', 10)).toBeCloseTo(36, 12);
    expect(speedIn('mph', 44.704)).toBeCloseTo(100, 9);
    expect([niceLengthM(0.9), niceLengthM(2.4), niceLengthM(6), niceLengthM(80)]).toEqual([
      1, 2, 5, 100,
    ]);
  });

  it('draws the car and the friction circles to the scale of the parameters', () => {
    const d = carDims(cfg);
    const p = cfg.params;
    // The body is as wide as the setup says (chassis.widthM), whatever the track.
    expect(d.bodyWidthM).toBe(p.chassis.widthM);
    const narrow = compileConfig({ ...p, chassis: { ...p.chassis, widthM: 1.5 } });
    expect(carDims(narrow).bodyWidthM).toBe(1.5);
    expect(d.frontOverhangM).toBeCloseTo(3 * p.wheels.radiusM, 12);
    // A static wheel's circle is 0.35 × the track in radius.
    const r = p.tyres.frictionCoefficient * (cfg.weightN / 4) * forceScaleMPerN(cfg);
    expect(r).toBeCloseTo(0.35 * p.chassis.trackWidthM, 12);
  });
});

describe('HUD switch chips', () => {
  it('wrap onto more lines in a narrow view (beside the side columns) instead of running off it', () => {
    const hud = new Hud(() => document.createElement('canvas'));
    const info = hudInfo({ speedMps: 0, vLongMps: 0, engineRpm: 1000, gear: 1, throttle: 0 });
    const ctx = document.createElement('canvas').getContext('2d')!;
    hud.draw(ctx, info, 2000, 800, 1);
    const wide = hud.chipsBottomCss;
    hud.draw(ctx, info, 200, 800, 1);
    const narrow = hud.chipsBottomCss;
    // Two lines (the model's switches, the view's) when wide; more when narrow.
    expect(wide).toBe(10 + 2 * 25 + 4);
    expect(narrow).toBeGreaterThan(wide);
  });
});

describe('HUD layout', () => {
  const info = (touch: boolean, paused: boolean): HudInfo => hudInfo({ touch, paused });

  for (const [w, h, touch] of [
    [390, 506, true],
    [390, 506, false],
    [1280, 720, false],
    [1024, 600, true],
  ] as const) {
    it(`nothing overlaps in a ${w} × ${h} view${touch ? ' with the touch controls' : ''}`, () => {
      const hud = new Hud(() => document.createElement('canvas'));
      const ctx = document.createElement('canvas').getContext('2d')!;
      hud.draw(ctx, info(touch, true), w, h, 1);
      const rects: [string, R][] = [
        ...Object.entries(hud.parts)
          .filter(([name, r]) => name !== 'chips' && r.width > 0)
          .map(([name, r]): [string, R] => [name, r]),
        ...[...hud.chipRects].map(([name, r]): [string, R] => [`chip ${name}`, r]),
        ...(touch ? Object.entries(touchButtons(w, h)) : []),
      ];
      expect(hud.chipRects.size).toBe(13);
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
