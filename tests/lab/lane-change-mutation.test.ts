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
import { describe, expect, it } from 'vitest';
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
