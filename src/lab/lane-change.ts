/**
 * Double lane change: ISO 3888-2 ("Passenger cars — Test track for a severe lane-change
 * manoeuvre — Part 2: Obstacle avoidance", the VDA test, 2011 edition), to the left.
 *
 * The track (ISO 3888-2 Table 1; w the car's width, chassis.widthM):
 *   section 1, entry lane:  12 m long, 1.1·w + 0.25 m wide;
 *   section 2, lane change: 13.5 m;
 *   section 3, side lane:   11 m long, w + 1 m wide, its right edge 1 m left of lane 1's left edge;
 *   section 4, lane change: 12.5 m;
 *   section 5, exit lane:   12 m long, 1.3·w + 0.25 m wide (at least 3 m), its right edge in
 *                           line with lane 1's;
 * 61 m in all. The cones' bases touch the lane edges, so a run is clean when no corner of the
 * car's outline crosses an edge while it is alongside that lane.
 *
 * Checked (not against the standard's own text, which is not public): BS ISO 3888-2:2011's
 * published scope and clause 4 give the total of 61 m, fixed section lengths, widths that are
 * functions of the vehicle width and cones whose base circles are tangential to the track
 * limits; Project Chrono's ISO 3888-2 double-lane-change driver (the HMMWV demo's
 * ISO3888_Wrapper) has the same lengths (12, 13.5, 11, 12.5, 12 m), 1.1·w + 0.25 and w + 1,
 * the 1 m offset, and an exit lane 3 m wide with its right edge in line with lane 1's; for the
 * widths of passenger cars (w ≤ 2.11 m) max(3, 1.3·w + 0.25) is that 3 m.
 *
 * The procedure: the car enters lane 1 at the test speed in the gear its automatic holds
 * there (drivers.ts cruisingGear) and the throttle is released at the entry (ISO 3888-2's
 * annex), so it coasts through on engine braking. maxEntrySpeedKmh is the fastest whole km/h
 * at which a run is clean, found by bisection (the slower neighbour always passes).
 *
 * The driver (PreviewDriver below): it aims at the centre line of the lanes, joined through
 * the change sections by half-cosines, at a point a preview time ahead (pure pursuit from the
 * rear axle), asks for the curvature that reaches it, κ = 2·sin(α)/ℓ, and steers the bicycle
 * model's angle for it, (L + K·v²)·κ, K the setup's theoretical understeer gradient, at most
 * 1 rad/s at the road wheels (about 900°/s at the steering wheel, a quick driver). As a test
 * driver takes a few attempts at each speed, each speed is tried with preview times of 0.4,
 * 0.5, 0.65 and 0.8 s (the one that passed last first); any clean run passes the speed. Clean
 * runs need not be monotonic in speed, so the result is the edge the bisection finds between
 * 20 km/h (clean) and 200 km/h: a clean speed whose next whole km/h is not.
 *
 * What the model lacks: its length. The outline is taken as w wide and from 0.8 m behind the
 * rear axle to 0.8 m ahead of the front axle (assumed overhangs of a passenger car).
 */
import type { CarState, Controls } from 'car-physics-engine';
import {
  atan2 as detAtan2,
  type CarConfig,
  cos as detCos,
  createState,
  hypot,
  neutralControls,
  sin as detSin,
  step,
} from 'car-physics-engine/model';
import { cruisingGear } from './drivers';
import { round } from './fit';
import { cannotCorner } from './skidpad';
import { understeerGradientRadPerMps2 } from './theory';
import { type LabRunHooks, NO_HOOKS } from './run-hooks';
import { LabError, type LabOutcome, type LabSetup } from './types';

/** A coned lane: from x0 to x1 along the track, between its right and left edges (+ left), m. */
export interface Lane {
  x0: number;
  x1: number;
  right: number;
  left: number;
}

/** Assumed overhang ahead of the front axle and behind the rear axle, m. */
export const LANE_OVERHANG_M = 0.8;
/** Preview times the driver tries at each speed, s. */
export const LANE_PREVIEW_S: readonly number[] = [0.4, 0.5, 0.65, 0.8];
/** The road wheels' fastest steer, rad/s. */
export const LANE_STEER_RATE_RADPS = 1;
/** Bounds of the speed search, km/h. */
export const LANE_MIN_KMH = 20;
export const LANE_MAX_KMH = 200;
/** Total length of the track, m. */
export const LANE_TRACK_M = 61;

/** The three coned lanes for a car `widthM` wide, lane 1 centred on y = 0. */
export function laneChangeTrack(widthM: number): Lane[] {
  const h1 = 1.1 * widthM + 0.25;
  const h3 = widthM + 1;
  const h5 = Math.max(3, 1.3 * widthM + 0.25);
  const r3 = h1 / 2 + 1;
  return [
    { x0: 0, x1: 12, right: -h1 / 2, left: h1 / 2 },
    { x0: 25.5, x1: 36.5, right: r3, left: r3 + h3 },
    { x0: 49, x1: 61, right: -h1 / 2, left: -h1 / 2 + h5 },
  ];
}

/** Half-cosine from a at x0 to b at x1, evaluated at x. */
function blend(a: number, b: number, x0: number, x1: number, x: number): number {
  const u = (x - x0) / (x1 - x0);
  return a + ((b - a) * (1 - detCos(Math.PI * u))) / 2;
}

/** The driver's centre line through the lanes, y (m) at x (m). Allocates nothing. */
export function laneCentreLine(lanes: readonly Lane[], x: number): number {
  const l0 = lanes[0]!;
  const l1 = lanes[1]!;
  const l2 = lanes[2]!;
  // Stryker disable next-line ArithmeticOperator: lane 1 is centred on y = 0 (left = −right), so its centre is 0 whether the sum is halved or doubled
  const c0 = (l0.left + l0.right) / 2;
  const c1 = (l1.left + l1.right) / 2;
  const c2 = (l2.left + l2.right) / 2;
  // Stryker disable next-line EqualityOperator: at x = l0.x1 the half-cosine starts at c0 exactly, (1 − cos 0)/2 = 0
  if (x <= l0.x1) return c0;
  // Stryker disable next-line EqualityOperator: at x = l1.x0 the half-cosine ends on c1, (1 − cos π)/2 = 1, to rounding
  if (x < l1.x0) return blend(c0, c1, l0.x1, l1.x0, x);
  // Stryker disable next-line EqualityOperator: at x = l1.x1 the half-cosine starts at c1 exactly
  if (x <= l1.x1) return c1;
  // Stryker disable next-line EqualityOperator: at x = l2.x0 the half-cosine ends on c2, to rounding
  if (x < l2.x0) return blend(c1, c2, l1.x1, l2.x0, x);
  return c2;
}

/** The pure-pursuit preview driver (module comment). */
export class PreviewDriver {
  private deltaRad = 0;
  private readonly k: number;

  constructor(
    readonly cfg: CarConfig,
    readonly lanes: readonly Lane[],
    readonly previewS: number,
  ) {
    this.k = understeerGradientRadPerMps2(cfg);
  }

  /** Writes the steering for the next step of `dt` s to `c.steer`. */
  drive(s: CarState, c: Controls, dt: number): void {
    const p = this.cfg.params;
    const L = this.cfg.wheelbaseM;
    const c0 = detCos(s.headingRad);
    const s0 = detSin(s.headingRad);
    const xr = s.xM - p.chassis.cgToRearAxleM * c0;
    const yr = s.yM - p.chassis.cgToRearAxleM * s0;
    const v = Math.max(1, s.vLongMps);
    const ld = Math.max(3, v * this.previewS);
    const tx = xr + ld;
    const ty = laneCentreLine(this.lanes, tx);
    const alpha = detAtan2(ty - yr, tx - xr) - s.headingRad;
    const dist = hypot(ty - yr, tx - xr);
    const kappa = (2 * detSin(alpha)) / dist;
    const max = p.steering.maxAngleRad;
    let want = (L + Math.max(0, this.k) * v * v) * kappa;
    // Stryker disable next-line EqualityOperator: at want = max the clamp sets the same value; `<=` is killed
    if (want > max) want = max;
    else
      // Stryker disable next-line EqualityOperator: at want = −max the clamp sets the same value; `>=` is killed
      if (want < -max) want = -max;
    const rate = LANE_STEER_RATE_RADPS * dt;
    this.deltaRad += Math.max(-rate, Math.min(rate, want - this.deltaRad));
    c.steer = this.deltaRad / max;
  }
}

/** How one run went: clean or not, and the path of the CG. */
interface LaneRun {
  clean: boolean;
  xs: number[];
  ys: number[];
}

/** Whether the outline of `s` is clear of the cones (every step: allocates nothing). */
function outlineClear(cfg: CarConfig, s: CarState, lanes: readonly Lane[]): boolean {
  const p = cfg.params;
  const half = p.chassis.widthM / 2;
  const front = p.chassis.cgToFrontAxleM + LANE_OVERHANG_M;
  const rear = -(p.chassis.cgToRearAxleM + LANE_OVERHANG_M);
  const co = detCos(s.headingRad);
  const si = detSin(s.headingRad);
  // The four corners: front left, front right, rear left, rear right.
  // Stryker disable next-line EqualityOperator: a fifth pass (k = 4) checks the rear left corner (k = 2) again
  for (let k = 0; k < 4; k++) {
    // Stryker disable next-line EqualityOperator: `k >= 2` checks the same four corners, the rear ones first (any corner out returns false, in any order); `k <= 2` is killed
    const lx = k < 2 ? front : rear;
    // Stryker disable next-line EqualityOperator: `k % 2 !== 0` checks the same four corners, the right one of each pair first (any corner out returns false, in any order)
    const ly = k % 2 === 0 ? half : -half;
    const x = s.xM + lx * co - ly * si;
    const y = s.yM + lx * si + ly * co;
    for (let j = 0; j < lanes.length; j++) {
      const lane = lanes[j]!;
      if (x >= lane.x0 && x <= lane.x1 && (y > lane.left || y < lane.right)) return false;
    }
  }
  return true;
}

function flyLaneChange(
  cfg: CarConfig,
  dt: number,
  speedMps: number,
  previewS: number,
  keepPath: boolean,
  hooks: LabRunHooks,
): LaneRun {
  // Stryker disable next-line ConditionalExpression: only the result's run (keepPath) is given hooks; the search's runs get NO_HOOKS, whose trace is undefined, and nothing is traced before the result's run, so clearing always or never leaves the same trace
  if (keepPath) hooks.trace?.clear();
  const lanes = laneChangeTrack(cfg.params.chassis.widthM);
  const front = cfg.params.chassis.cgToFrontAxleM + LANE_OVERHANG_M;
  const rear = cfg.params.chassis.cgToRearAxleM + LANE_OVERHANG_M;
  const s = createState(cfg, { speedMps, gear: cruisingGear(cfg, speedMps), xM: -front });
  const c: Controls = neutralControls();
  const driver = new PreviewDriver(cfg, lanes, previewS);
  const xs: number[] = [];
  const ys: number[] = [];
  const maxSteps = Math.ceil((3 * LANE_TRACK_M) / Math.max(1, speedMps) / dt) + 1;
  let clean = true;
  for (let i = 1; i <= maxSteps; i++) {
    driver.drive(s, c, dt);
    step(s, c, cfg, dt);
    // Stryker disable next-line ConditionalExpression: the search's runs get NO_HOOKS (no trace), so tracing them too adds nothing; `false` is killed
    if (keepPath) hooks.trace?.add(i * dt, s);
    if (keepPath && i % 10 === 0) {
      xs.push(round(s.xM));
      ys.push(round(s.yM));
    }
    if (!outlineClear(cfg, s, lanes) || Math.abs(s.headingRad) > Math.PI / 3) {
      clean = false;
      break;
    }
    if (s.xM - rear > LANE_TRACK_M) break;
    if (i === maxSteps) clean = false;
  }
  return { clean, xs, ys };
}

/**
 * Whether the car passes clean at `kmh` with any of the driver's preview times, trying first
 * the one that passed last (`order` is reordered so); the clean run's path.
 */
function passes(
  cfg: CarConfig,
  dt: number,
  kmh: number,
  order: number[],
  // Stryker disable next-line BooleanLiteral: the search's runs pass no hooks, so keeping their paths by default only builds lists nobody reads; the result's run passes true
  keepPath = false,
  hooks: LabRunHooks = NO_HOOKS,
): LaneRun | undefined {
  // Stryker disable next-line EqualityOperator: a fifth try has no preview time (undefined): its steer and path are NaN, no cone or exit test is true on NaN, so it runs to maxSteps and fails, and passes returns undefined as after four; `>=` is killed
  for (let k = 0; k < order.length; k++) {
    const preview = order[k]!;
    const run = flyLaneChange(cfg, dt, kmh / 3.6, preview, keepPath, hooks);
    if (run.clean) {
      order.splice(k, 1);
      order.unshift(preview);
      return run;
    }
  }
  return undefined;
}

/**
 * Flies the double lane change on `cfg` at the setup's step. Progress: the speeds tried, of
 * the search's 2 + ⌈log₂(180)⌉ = 10 and the clean run flown again for its path.
 */
export function runLaneChange(
  setup: LabSetup,
  cfg: CarConfig,
  hooks: LabRunHooks = NO_HOOKS,
): LabOutcome {
  const why = cannotCorner(cfg);
  if (why) throw new LabError(`laneChange: ${why}`);
  const dt = setup.dtS;
  const order = [...LANE_PREVIEW_S];
  // The progress bar's plan only (the search itself never reads it).
  // Stryker disable next-line ArithmeticOperator: ⌈log₂ 220⌉ = ⌈log₂ 180⌉ = 8; `3 − …` is killed
  const planned = 3 + Math.ceil(Math.log2(LANE_MAX_KMH - LANE_MIN_KMH)); // eslint-disable-line no-restricted-properties
  let tried = 0;
  const tryAt = (kmh: number): boolean => {
    const ok = passes(cfg, dt, kmh, order) !== undefined;
    hooks.progress?.(Math.min(1, ++tried / planned));
    return ok;
  };
  let best: number | null = null;
  if (tryAt(LANE_MIN_KMH)) {
    let lo = LANE_MIN_KMH;
    let hi = LANE_MAX_KMH;
    if (tryAt(hi)) lo = hi;
    while (hi - lo > 1) {
      const mid = Math.floor((lo + hi) / 2);
      if (tryAt(mid)) lo = mid;
      else hi = mid;
    }
    best = lo;
  }
  const lanes = laneChangeTrack(cfg.params.chassis.widthM);
  const run = best === null ? undefined : passes(cfg, dt, best, order, true, hooks);
  return {
    results: { maxEntrySpeedKmh: best },
    theory: {},
    series: {
      path: { xM: run?.xs ?? [], yM: run?.ys ?? [] },
      lanes: {
        x0M: lanes.map((l) => l.x0),
        x1M: lanes.map((l) => l.x1),
        rightM: lanes.map((l) => round(l.right)),
        leftM: lanes.map((l) => round(l.left)),
      },
    },
  };
}
