/**
 * The double lane change (src/lab/lane-change.ts, ISO 3888-2; issue 26, mutation testing).
 * The preview driver one step at a time against its law worked by hand (pure pursuit from the
 * rear axle at a point v·T ahead, at least 3 m, on the centre line; κ = 2·sin α/ℓ; the bicycle
 * model's steer (L + max(0, K)·v²)·κ within full lock, at most 1 rad/s), and the search's
 * result against its definition, checked by runs flown here with a cone check of its own: the
 * speed found is clean with one of the four preview times and the next whole km/h is clean with
 * none; the path, the lanes, the progress (ten speeds tried of eleven planned), the trace of the
 * clean run, a car that stops before the end of the track, and the refusal.
 */
import { describe, expect, it, vi } from 'vitest';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { GRAVITY_MPS2 } from '../../packages/car-physics-engine/src/physics/config';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import {
  type CarState,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { cruisingGear } from '../../src/lab/drivers';
import {
  LANE_PREVIEW_S,
  PreviewDriver,
  laneCentreLine,
  laneChangeTrack,
  runLaneChange,
} from '../../src/lab/lane-change';
import { LabError } from '../../src/lab/types';
import { cfgOf, labSetup } from './helpers';
import { ulpStep } from '../physics/ulps';
import { recordingHooks, six, type StepRow } from './recording-hooks';

type Cfg = ReturnType<typeof cfgOf>;

/** The steer the driver asks for by hand: pure pursuit, the bicycle model, lock, rate. */
function steerByHand(cfg: Cfg, s: CarState, preview: number, dt: number, prev: number): number {
  const p = cfg.params;
  const L = p.chassis.cgToFrontAxleM + p.chassis.cgToRearAxleM;
  const K =
    (1 / p.tyres.corneringStiffnessFront - 1 / p.tyres.corneringStiffnessRear) / GRAVITY_MPS2;
  const xr = s.xM - p.chassis.cgToRearAxleM * Math.cos(s.headingRad);
  const yr = s.yM - p.chassis.cgToRearAxleM * Math.sin(s.headingRad);
  const v = Math.max(1, s.vLongMps);
  const ld = Math.max(3, v * preview);
  const lanes = laneChangeTrack(p.chassis.widthM);
  const ty = laneCentreLine(lanes, xr + ld);
  const alpha = Math.atan2(ty - yr, ld) - s.headingRad;
  const kappa = (2 * Math.sin(alpha)) / Math.hypot(ty - yr, ld);
  const max = p.steering.maxAngleRad;
  const want = Math.max(-max, Math.min(max, (L + Math.max(0, K) * v * v) * kappa));
  return prev + Math.max(-dt, Math.min(dt, want - prev));
}

function stateAt(cfg: Cfg, x: number, y: number, heading: number, v: number): CarState {
  const s = createState(cfg, { speedMps: v });
  s.xM = x;
  s.yM = y;
  s.headingRad = heading;
  return s;
}

describe('PreviewDriver', () => {
  const cfg = cfgOf(labSetup('corvette'));
  const max = cfg.params.steering.maxAngleRad;

  it('steers (L + K·v²)·2·sin α/ℓ towards the centre line ahead, 1 rad/s at most', () => {
    // In the first change section, left of lane 1's centre, heading a little right: the
    // point ahead is off the axis and the steer is small, within the step's rate.
    for (const [x, y, h, v, T, dt] of [
      [14, 0.3, -0.02, 20, 0.5, 0.5],
      [30, 3.2, 0.05, 25, 0.4, 0.5],
      [40, 3, -0.1, 15, 0.8, 0.5],
      [2, 0.5, 0, 0.5, 0.65, 0.5],
      [20, -0.5, 0.3, 30, 0.4, 0.5],
    ] as const) {
      const d = new PreviewDriver(cfg, laneChangeTrack(cfg.params.chassis.widthM), T);
      const c = neutralControls();
      const s = stateAt(cfg, x, y, h, v);
      d.drive(s, c, dt);
      expect(c.steer * max).toBeCloseTo(steerByHand(cfg, s, T, dt, 0), 9);
    }
  });

  it('holds the rate: 1 rad/s × dt per step, and full lock', () => {
    const d = new PreviewDriver(cfg, laneChangeTrack(cfg.params.chassis.widthM), 0.4);
    const c = neutralControls();
    // Far left of the line and heading left: it wants full right lock.
    const s = stateAt(cfg, 5, 3, 0.5, 20);
    let prev = 0;
    for (let k = 0; k < 5; k++) {
      d.drive(s, c, 0.002);
      const want = steerByHand(cfg, s, 0.4, 0.002, prev);
      expect(c.steer * max).toBeCloseTo(want, 12);
      expect(c.steer * max).toBeCloseTo(prev - 0.002, 12);
      prev = want;
    }
    // Heading 70° off the line at 5 m/s (3 m ahead) it wants more than full lock: with a long step it
    // reaches the clamp, −max to the right (not +max), and +max the other way.
    const left = stateAt(cfg, 5, 3, 1.2, 5);
    d.drive(left, c, 10);
    expect(c.steer).toBeCloseTo(-1, 12);
    const right = stateAt(cfg, 5, -3, -1.2, 5);
    const d2 = new PreviewDriver(cfg, laneChangeTrack(cfg.params.chassis.widthM), 0.4);
    d2.drive(right, c, 10);
    expect(c.steer).toBeCloseTo(1, 12);
  });

  it('an oversteering car: K < 0 counts as 0 (L·κ)', () => {
    const over = cfgOf(labSetup('corvette', { tyres: { corneringStiffnessRear: 10 } }));
    const d = new PreviewDriver(over, laneChangeTrack(over.params.chassis.widthM), 0.5);
    const c = neutralControls();
    const s = stateAt(over, 14, 0.3, -0.02, 20);
    d.drive(s, c, 1);
    expect(c.steer * over.params.steering.maxAngleRad).toBeCloseTo(
      steerByHand(over, s, 0.5, 1, 0),
      9,
    );
  });
});

/** One run flown here: clean when no corner of the outline crosses a cone line, by hand. */
function flyByHand(cfg: Cfg, kmh: number, preview: number, dt: number) {
  const p = cfg.params;
  const lanes = laneChangeTrack(p.chassis.widthM);
  const front = p.chassis.cgToFrontAxleM + 0.8;
  const rear = p.chassis.cgToRearAxleM + 0.8;
  const v = kmh / 3.6;
  const s = createState(cfg, { speedMps: v, gear: cruisingGear(cfg, v), xM: -front });
  const c = neutralControls();
  const driver = new PreviewDriver(cfg, lanes, preview);
  const rows: { x: number; y: number; heading: number }[] = [];
  const steps = Math.ceil((3 * 61) / Math.max(1, v) / dt) + 1;
  for (let i = 1; i <= steps; i++) {
    driver.drive(s, c, dt);
    step(s, c, cfg, dt);
    rows.push({ x: s.xM, y: s.yM, heading: s.headingRad });
    for (const [lx, ly] of [
      [front, p.chassis.widthM / 2],
      [front, -p.chassis.widthM / 2],
      [-rear, p.chassis.widthM / 2],
      [-rear, -p.chassis.widthM / 2],
    ] as const) {
      const x = s.xM + lx * Math.cos(s.headingRad) - ly * Math.sin(s.headingRad);
      const y = s.yM + lx * Math.sin(s.headingRad) + ly * Math.cos(s.headingRad);
      for (const l of lanes) {
        if (x >= l.x0 && x <= l.x1 && (y > l.left || y < l.right)) return { clean: false, rows };
      }
    }
    if (Math.abs(s.headingRad) > Math.PI / 3) return { clean: false, rows };
    if (s.xM - rear > 61) return { clean: true, rows };
  }
  return { clean: false, rows };
}

function fly(preset: string, patch: ParamPatch, dt: number) {
  const setup = labSetup(preset, patch, dt);
  const cfg = cfgOf(setup);
  const rec = recordingHooks();
  const out = runLaneChange(setup, cfg, rec.hooks);
  return { out, rows: rec.rows, runs: rec.runs, progress: rec.progress, cfg };
}

describe('runLaneChange', () => {
  it('bisects 20…200 km/h for the fastest clean speed, trying the preview that passed last first', () => {
    const dt = 0.002;
    const { out, rows, progress, cfg } = fly('corvette', {}, dt);
    expect(LANE_PREVIEW_S).toEqual([0.4, 0.5, 0.65, 0.8]);
    // The search by hand, with runs flown here.
    const order = [0.4, 0.5, 0.65, 0.8];
    const passes = (kmh: number) => {
      for (let k = 0; k < order.length; k++) {
        const T = order[k]!;
        const run = flyByHand(cfg, kmh, T, dt);
        if (run.clean) {
          order.splice(k, 1);
          order.unshift(T);
          return run;
        }
      }
      return undefined;
    };
    const tried: number[] = [];
    const ok = (kmh: number) => {
      tried.push(kmh);
      return passes(kmh) !== undefined;
    };
    expect(ok(20)).toBe(true);
    let lo = 20;
    let hi = 200;
    expect(ok(200)).toBe(false);
    while (hi - lo > 1) {
      const mid = Math.floor((lo + hi) / 2);
      if (ok(mid)) lo = mid;
      else hi = mid;
    }
    expect(out.results.maxEntrySpeedKmh).toBe(lo);
    expect(lo).toBeGreaterThan(40);
    // Progress: one per speed tried, of 3 + ⌈log₂ 180⌉ = 11.
    expect(progress).toEqual(tried.map((_, k) => (k + 1) / 11));
    // The trace is the clean run at that speed flown again.
    const final = passes(lo)!;
    expect(final.rows).toHaveLength(rows.length);
    final.rows.forEach((q, i) => {
      expect(rows[i]!.x).toBe(q.x);
      expect(rows[i]!.y).toBe(q.y);
    });
    rows.forEach((r: StepRow, i) => expect(r.t).toBeCloseTo((i + 1) * dt, 12));
    expect(rows.at(-1)!.x - (cfg.params.chassis.cgToRearAxleM + 0.8)).toBeGreaterThan(61);
    // Its path every 10 steps, and the lanes.
    const kept = rows.filter((_, i) => (i + 1) % 10 === 0);
    expect(out.series.path).toEqual({
      xM: kept.map((r) => six(r.x)),
      yM: kept.map((r) => six(r.y)),
    });
    const lanes = laneChangeTrack(cfg.params.chassis.widthM);
    expect(out.series.lanes).toEqual({
      x0M: [0, 25.5, 49],
      x1M: [12, 36.5, 61],
      rightM: lanes.map((l) => six(l.right)),
      leftM: lanes.map((l) => six(l.left)),
    });
    expect(out.theory).toEqual({});
  });

  it('a car that stops within the track (rolling resistance 200, drag 5): no clean speed', () => {
    const { out, rows, runs, progress } = fly(
      'corvette',
      { aero: { rollingResistance: 200, dragCoefficient: 5 } },
      0.01,
    );
    expect(out.results.maxEntrySpeedKmh).toBeNull();
    expect(out.series.path).toEqual({ xM: [], yM: [] });
    expect(rows).toHaveLength(0);
    expect(runs).toHaveLength(0);
    expect(progress).toEqual([1 / 11]);
  });

  it('refuses the kinematic lateral model, saying why', () => {
    const setup = labSetup('lecture-basic');
    expect(() => runLaneChange(setup, cfgOf(setup))).toThrow(LabError);
    expect(() => runLaneChange(setup, cfgOf(setup))).toThrow(
      /^laneChange: model\.lateral "kinematic"/,
    );
  });
});

// The cone check, the heading limit, the exit and the time limit on runs scripted here: the
// engine's step is replaced by a script that puts the car at the k-th step of each run (k from
// 1, counted per state) where the test says, so that a single corner of the outline, or one
// exactly on a cone line, or a heading exactly at 60°, can be placed at will. The module is
// loaded with the script in place of the engine's step; the rest is the engine's own. The
// expected outcome is worked out here from the track's own geometry (ISO 3888-2, the module
// comment): a run with a corner beyond an edge fails at every speed (no clean speed, null),
// a run that stays within passes at every speed (the search's top, 200 km/h).
interface Pose {
  x: number;
  y: number;
  heading: number;
}
type PoseFn = (k: number, v: number) => Pose;

async function scripted(pose: PoseFn, dt = 0.01): Promise<unknown> {
  const runs = new WeakMap<CarState, { k: number; v: number }>();
  const fake = (s: CarState) => {
    const r = runs.get(s) ?? { k: 0, v: s.vLongMps };
    r.k++;
    runs.set(s, r);
    const p = pose(r.k, r.v);
    s.xM = p.x;
    s.yM = p.y;
    s.headingRad = p.heading;
  };
  vi.resetModules();
  vi.doMock('car-physics-engine/model', async (importOriginal) => ({
    ...(await importOriginal<typeof import('car-physics-engine/model')>()),
    step: fake,
  }));
  const M = await import('../../src/lab/lane-change');
  vi.doUnmock('car-physics-engine/model');
  const setup = labSetup('corvette', {}, dt);
  return M.runLaneChange(setup, cfgOf(setup)).results.maxEntrySpeedKmh;
}

/** A double a with op(a) === target exactly (op increasing), searched near a0. */
function solveExact(op: (a: number) => number, target: number, a0: number): number {
  let a = a0;
  for (let n = 0; n < 64 && op(a) !== target; n++) a = ulpStep(a, op(a) < target ? 1 : -1);
  expect(op(a)).toBe(target);
  return a;
}

describe('runLaneChange on scripted paths', () => {
  const cfg = cfgOf(labSetup('corvette'));
  const ch = cfg.params.chassis;
  const w = ch.widthM;
  const half = w / 2;
  const front = ch.cgToFrontAxleM + 0.8;
  const rear = ch.cgToRearAxleM + 0.8;
  // The track by hand (ISO 3888-2 Table 1): lane 1 centred on 0, 1.1·w + 0.25 wide; lane 3
  // 1 m left of it, w + 1 wide; lane 5 max(3, 1.3·w + 0.25) wide from lane 1's right edge.
  const h1 = 1.1 * w + 0.25;
  const r3 = h1 / 2 + 1;
  const h5 = Math.max(3, 1.3 * w + 0.25);
  const centre = (x: number) => (x < 18.75 ? 0 : x < 42.75 ? r3 + (w + 1) / 2 : -h1 / 2 + h5 / 2);
  /** Along the centres of the lanes, heading straight, 0.5 m a step from the start. */
  const along = (k: number): Pose => {
    const x = -front + 0.5 * k;
    return { x, y: centre(x), heading: 0 };
  };
  /** The path along the lanes with step `at` replaced by `p`. */
  const withPose =
    (at: number, p: Pose): PoseFn =>
    (k) =>
      k === at ? p : along(k);
  /** y of the corner (lx ahead of the CG, ly to the left) of a car at y, heading h. */
  const cornerY = (y: number, h: number, lx: number, ly: number) =>
    y + lx * Math.sin(h) + ly * Math.cos(h);

  it('the path along the lanes is clean at every speed (200 km/h)', async () => {
    expect(await scripted(along)).toBe(200);
  });

  it('each corner of the outline alone 1 cm over an edge of lane 1 fails the run', async () => {
    // Heading h, the corner on the side it turns away from is the farthest out: nose right
    // (h < 0), the rear left corner is the leftmost and the front right the rightmost; nose
    // left, the front left and the rear right. The others are at least (front + rear)·sin 0.1
    // ≈ 0.4 m farther in, or across the car (the diagonal one some 3 cm inside the other edge).
    const cases = [
      { h: 0.1, lx: front, ly: half, edge: h1 / 2, out: 0.01 },
      { h: -0.1, lx: front, ly: -half, edge: -h1 / 2, out: -0.01 },
      { h: -0.1, lx: -rear, ly: half, edge: h1 / 2, out: 0.01 },
      { h: 0.1, lx: -rear, ly: -half, edge: -h1 / 2, out: -0.01 },
    ];
    for (const { h, lx, ly, edge, out } of cases) {
      const y = edge + out - (lx * Math.sin(h) + ly * Math.cos(h));
      for (const [ox, oy] of [
        [front, half],
        [front, -half],
        [-rear, half],
        [-rear, -half],
      ] as const) {
        const cy = cornerY(y, h, ox, oy);
        if (ox !== lx || oy !== ly) expect(Math.abs(cy)).toBeLessThan(h1 / 2 - 0.02);
      }
      // At x = 6 m every corner is alongside lane 1 (0…12 m).
      expect(await scripted(withPose(20, { x: 6, y, heading: h }))).toBeNull();
      // 1 cm inside instead, clean.
      const yIn = edge - out - (lx * Math.sin(h) + ly * Math.cos(h));
      expect(await scripted(withPose(20, { x: 6, y: yIn, heading: h }))).toBe(200);
    }
  });

  it('a front corner 1 cm short of lane 3 (heading 0.1): its x is lx·cos h − ly·sin h ahead', async () => {
    // On lane 1's line, right of lane 3's right edge: in lane 3 it would fail. The frontmost
    // corner is the front right one, front·cos h + half·sin h ahead of the CG.
    const h = 0.1;
    const x = 25.5 - 0.01 - (front * Math.cos(h) + half * Math.sin(h));
    expect(x - rear * Math.cos(h) - half * Math.sin(h)).toBeGreaterThan(12);
    expect(await scripted(withPose(20, { x, y: 0, heading: h }))).toBe(200);
    // 1 cm into lane 3, it fails.
    const x2 = x + 0.02;
    expect(await scripted(withPose(20, { x: x2, y: 0, heading: h }))).toBeNull();
  });

  it("a corner exactly on a lane's end counts as alongside it; exactly on an edge is clean", async () => {
    // Heading 0 (cos 0 = 1, sin 0 = 0 exactly): the corners are at x ± (front, rear), y ± w/2.
    // The front corners exactly on lane 3's start (25.5 m), on lane 1's line (right of lane 3).
    const xs = solveExact((a) => a + front, 25.5, 25.5 - front);
    expect(await scripted(withPose(20, { x: xs, y: 0, heading: 0 }))).toBeNull();
    // The rear corners exactly on lane 3's end (36.5 m), on lane 1's line; the front corners
    // short of lane 5 (49 m).
    const xe = solveExact((a) => a - rear, 36.5, 36.5 + rear);
    expect(xe + front).toBeLessThan(49);
    expect(await scripted(withPose(60, { x: xe, y: 0, heading: 0 }))).toBeNull();
    // Left corners exactly on lane 1's left edge, then right corners on its right edge: clean.
    const yl = solveExact((a) => a + half, h1 / 2, h1 / 2 - half);
    expect(await scripted(withPose(20, { x: 6, y: yl, heading: 0 }))).toBe(200);
    const yr = solveExact((a) => a - half, -h1 / 2, -h1 / 2 + half);
    expect(await scripted(withPose(20, { x: 6, y: yr, heading: 0 }))).toBe(200);
  });

  it('a heading beyond 60° fails the run, exactly 60° does not', async () => {
    // In the first change section (no cones): at x = 18.75 m and 60° the outline spans
    // about 16.5…21 m.
    const at = (heading: number) => withPose(20, { x: 18.75, y: 0.5, heading });
    expect(await scripted(at(Math.PI / 3))).toBe(200);
    expect(await scripted(at(-Math.PI / 3))).toBe(200);
    expect(await scripted(at(Math.PI / 3 + 0.01))).toBeNull();
    expect(await scripted(at(-Math.PI / 3 - 0.01))).toBeNull();
  });

  it('the run ends when the rear of the outline is past 61 m, not on it', async () => {
    // Step 150 puts the rear exactly on 61 m; step 151 turns the car 63° (beyond the limit):
    // the run is not over at 150, so 151 fails it.
    const xr = solveExact((a) => a - rear, 61, 61 + rear);
    const y = -h1 / 2 + h5 / 2;
    const pose: PoseFn = (k) =>
      k === 150
        ? { x: xr, y, heading: 0 }
        : k === 151
          ? { x: xr, y, heading: 1.1 }
          : along(Math.min(k, 120));
    expect(await scripted(pose)).toBeNull();
    // A step later past 61 m instead: clean.
    const pose2: PoseFn = (k) =>
      k === 150
        ? { x: xr, y, heading: 0 }
        : k === 151
          ? { x: xr + 0.01, y, heading: 0 }
          : along(Math.min(k, 120));
    expect(await scripted(pose2)).toBe(200);
  });

  it('the time limit: three times the track at the entry speed, in whole steps, and one more', async () => {
    // A run getting through at step m exactly (its rear past 61 m at m, not at m − 1).
    const dt = 0.01;
    const limit = (v: number) => Math.ceil((3 * 61) / v / dt) + 1;
    const through =
      (extra: number): PoseFn =>
      (k, v) => {
        const m = limit(v) + extra;
        const x = -front + (k * (61 + rear + front)) / (m - 0.5);
        return { x, y: centre(x), heading: 0 };
      };
    expect(await scripted(through(0), dt)).toBe(200);
    expect(await scripted(through(1), dt)).toBeNull();
  });
});
