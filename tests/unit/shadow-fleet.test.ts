// @vitest-environment happy-dom
import 'vitest-canvas-mock';
import fc from 'fast-check';
import { afterEach, assert, describe, expect, it } from 'vitest';
import { START } from '../../src/app';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import { copyState, neutralControls } from '../../packages/car-physics-engine/src/physics/state';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { MAX_SHADOWS, ShadowFleet } from '../../src/sim/shadow-fleet';
import { ShadowCars } from '../../src/ui/shadows/shadow-cars';
import { disposeApps, makeApp } from './app-fixture';

afterEach(disposeApps);

function makeShadowApp() {
  const made = makeApp();
  return { ...made, shadows: new ShadowCars(made.app, made.setup) };
}

const KEYS = ['ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight', 'Space', 'KeyE', 'KeyQ'] as const;
const press = (type: 'keydown' | 'keyup', code: string) =>
  window.dispatchEvent(new KeyboardEvent(type, { code, key: code, cancelable: true }));

/** A drive: per segment, the set of keys held and the frames it lasts. */
const driveArb = fc.array(
  fc.record({
    keys: fc.subarray([...KEYS]),
    frames: fc.integer({ min: 1, max: 40 }),
  }),
  { minLength: 3, maxLength: 10 },
);

function runDrive(
  frames: (n: number) => void,
  drive: { keys: readonly string[]; frames: number }[],
  after?: (i: number) => void,
): void {
  drive.forEach((seg, i) => {
    for (const k of seg.keys) press('keydown', k);
    frames(seg.frames);
    for (const k of seg.keys) press('keyup', k);
    after?.(i);
  });
}

const pose = (s: { xM: number; yM: number; headingRad: number; vLongMps: number }) => [
  s.xM,
  s.yM,
  s.headingRad,
  s.vLongMps,
];

describe('shadow cars on the App', () => {
  it('a shadow on the driver’s setup ends bit-identical after random drives; another preset goes apart', () => {
    fc.assert(
      fc.property(driveArb, (drive) => {
        const { app, shadows, frames } = makeShadowApp();
        // Disposed however the run ends: a failing one is shrunk, i.e. run many more times.
        try {
          expect(shadows.add('current')).toBeNull();
          expect(shadows.add('preset:lecture-basic')).toBeNull();
          // Throttle first, so the cars have somewhere to go apart.
          press('keydown', 'ArrowUp');
          frames(60);
          press('keyup', 'ArrowUp');
          // The other car's largest distance from the driver, m, at the end of each segment.
          let apartM = 0;
          const gap = (): void => {
            const o = shadows.shadows[1]!.state;
            apartM = Math.max(apartM, Math.hypot(o.xM - app.state.xM, o.yM - app.state.yM));
          };
          gap();
          // One added mid-drive catches up on the recording so far.
          expect(shadows.add('current')).toBeNull();
          runDrive(frames, drive, gap);
          const [same, , late] = shadows.shadows;
          expect(pose(same!.state)).toEqual(pose(app.state));
          expect(same!.state.wheelOmegaRadps).toEqual(app.state.wheelOmegaRadps);
          expect(same!.state.gear).toBe(app.state.gear);
          expect(pose(late!.state)).toEqual(pose(app.state));
          // Apart somewhere on the drive (where it ends, the same inputs may bring them together).
          expect(apartM).toBeGreaterThan(0.5);
        } finally {
          disposeApps();
        }
      }),
      { numRuns: 8 },
    );
  });

  it('follows the replay’s seeks: back to the middle and forward again, the same setup === the driver', () => {
    const { app, shadows, frames } = makeShadowApp();
    shadows.add('current');
    shadows.add('preset:rally-gravel');
    press('keydown', 'ArrowUp');
    press('keydown', 'ArrowLeft');
    frames(200);
    press('keyup', 'ArrowLeft');
    frames(100);
    press('keyup', 'ArrowUp');
    const end = pose(app.state);
    const rallyEnd = pose(shadows.shadows[1]!.state);
    app.enterReplay();
    for (const target of [2500, 1234, 0, 4999, app.recording.lengthSteps]) {
      app.replay.seek(target);
      expect(app.recording.stepCount).toBe(target);
      expect(pose(shadows.shadows[0]!.state)).toEqual(pose(app.state));
    }
    // At the end again, each shadow is where it was at the end of the drive.
    expect(pose(app.state)).toEqual(end);
    expect(pose(shadows.shadows[1]!.state)).toEqual(rallyEnd);
  });

  it('a shadow added in a replay catches up on a seek past its keyframes', () => {
    const { app, shadows, frames } = makeShadowApp();
    press('keydown', 'ArrowUp');
    press('keydown', 'ArrowRight');
    frames(300);
    press('keyup', 'ArrowRight');
    press('keyup', 'ArrowUp');
    app.enterReplay();
    // Seeks restore the keyframe just before their step (no telemetry window to refill).
    app.replay.windowSteps = 0;
    app.replay.seek(1500);
    // Added at step 1500: its keyframes stop there (0, 1000).
    expect(shadows.add('current')).toBeNull();
    expect(shadows.add('preset:hatchback')).toBeNull();
    expect(pose(shadows.shadows[0]!.state)).toEqual(pose(app.state));
    const hatchAt = (): number[] => pose(shadows.shadows[1]!.state);
    app.replay.seek(4800);
    expect(app.recording.stepCount).toBe(4800);
    expect(pose(shadows.shadows[0]!.state)).toEqual(pose(app.state));
    const hatch4800 = hatchAt();
    // And the hatchback is where it would be had it driven from the start.
    app.replay.seek(0);
    app.replay.seek(4800);
    expect(hatchAt()).toEqual(hatch4800);
  });

  it('restarts beside the driver on a reset and on a setup change', () => {
    const { app, setup, shadows, frames } = makeShadowApp();
    shadows.add('preset:hatchback');
    press('keydown', 'ArrowUp');
    frames(90);
    press('keyup', 'ArrowUp');
    const sh = shadows.shadows[0]!;
    expect(sh.state.xM).not.toBe(app.state.xM);
    app.reset();
    expect([sh.state.xM, sh.state.yM, sh.state.headingRad]).toEqual([
      START.xM,
      START.yM,
      START.headingRad,
    ]);
    expect(sh.state.vLongMps).toBe(0);
    press('keydown', 'ArrowUp');
    frames(60);
    setup.apply({ kind: 'params', patch: { chassis: { massKg: 1600 } } }, 'panel', 'mass');
    expect(sh.state.xM).toBe(app.state.xM);
    expect(sh.state.yM).toBe(app.state.yM);
    expect(sh.state.vLongMps).toBe(app.state.vLongMps);
    press('keyup', 'ArrowUp');
  });

  it('a "current" shadow is a copy: it keeps the setup as it was when added', () => {
    const { setup, shadows } = makeShadowApp();
    shadows.add('current');
    const mass = setup.params.chassis.massKg;
    setup.apply({ kind: 'params', patch: { chassis: { massKg: mass + 200 } } }, 'panel', 'mass');
    expect(shadows.shadows[0]!.params.chassis.massKg).toBe(mass);
    expect(shadows.shadows[0]!.label).toBe('Current (copy)');
  });

  it('takes at most three, says why, and removes by index', () => {
    const { shadows } = makeShadowApp();
    for (let k = 0; k < MAX_SHADOWS; k++) expect(shadows.add('preset:hatchback')).toBeNull();
    expect(shadows.shadows.map((s) => s.label)).toEqual([
      'hatchback',
      'hatchback 2',
      'hatchback 3',
    ]);
    expect(shadows.add('preset:corvette')).toMatch(/At most 3/);
    expect(shadows.shadows).toHaveLength(3);
    const before = [0, 1, 2].map((k) => shadows.colour(k));
    expect(new Set(before).size).toBe(3);
    expect(shadows.remove(1)).toBe(true);
    // Each keeps its colour; the next one takes the one set free.
    expect([shadows.colour(0), shadows.colour(1)]).toEqual([before[0], before[2]]);
    expect(shadows.shadows.map((s) => s.label)).toEqual(['hatchback', 'hatchback 3']);
    expect(shadows.remove(5)).toBe(false);
    expect(shadows.add('preset:nope')).toMatch(/nope/);
    expect(shadows.tokens()).toEqual(['hatchback', 'hatchback']);
    expect(shadows.add('preset:corvette')).toBeNull();
    expect(shadows.colour(2)).toBe(before[1]);
  });
});

describe('ShadowFleet', () => {
  it('seek restores each shadow’s state at a keyframe, and the steps after it repeat exactly', () => {
    const cfg = compileConfig(presetParams('hatchback'));
    const fleet = new ShadowFleet(100);
    const drive = {
      initialState: { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 },
      stepS: () => 0.001,
      cursor: () => ({ controlsAt: () => assert.fail('no steps to catch up') }),
    };
    fleet.add(
      { label: 'a', source: 'preset:hatchback', presetId: 'hatchback', params: cfg.params },
      drive,
      0,
    );
    const c = { ...neutralControls(), throttle: 1, steer: 0.3 };
    const sh = fleet.shadows[0]!;
    for (let k = 1; k <= 250; k++) fleet.step(c, 0.001, k);
    const at250 = structuredClone(sh.state);
    for (let k = 251; k <= 400; k++) fleet.step(c, 0.001, k);
    fleet.seek(200, drive);
    for (let k = 201; k <= 250; k++) fleet.step(c, 0.001, k);
    expect(sh.state).toEqual(at250);
    // And it is the plain physics step: the same 250 steps on a fresh car.
    const ref = createState(cfg, {});
    for (let k = 0; k < 250; k++) step(ref, c, cfg, 0.001);
    const refCopy = structuredClone(sh.state);
    copyState(refCopy, ref);
    expect(sh.state).toEqual(refCopy);
  });
});
