/**
 * Acceleration: full throttle from rest in first gear, the automatic shifting, steering
 * straight; no roll-out (times run from the first step, not after the first foot as US
 * magazines time them). Measured: 0–100 km/h, 0–60 mph, the standing quarter mile
 * (402.336 m) and the speed there (the trap speed), each interpolated between steps.
 */
import type { Controls } from 'car-physics-engine';
import { type CarConfig, createState, neutralControls, step } from 'car-physics-engine/model';
import { SeriesRecorder, crossing, finiteOrNull, lerp, stepsPer } from './fit';
import { type LabRunHooks, NO_HOOKS } from './run-hooks';
import { LabError, type LabOutcome, type LabSetup } from './types';

/** 100 km/h, m/s. */
export const KMH_100_MPS = 100 / 3.6;
/** 60 mph, m/s (1 mile = 1609.344 m). */
export const MPH_60_MPS = (60 * 1609.344) / 3600;
/** A quarter mile, m. */
export const QUARTER_MILE_M = 402.336;
/** The longest acceleration run, s (a quarter mile not covered by then counts as not reached). */
export const ACCELERATION_MAX_S = 120;

/** Why `cfg` cannot fly the acceleration test (or topSpeed), or undefined. */
export function cannotDrive(cfg: CarConfig): string | undefined {
  const p = cfg.params;
  if (p.model.drive === 'constantForce') {
    return p.engine.constantForceN > 0 ? undefined : 'no drive: engine.constantForceN is 0';
  }
  return cfg.curveNm.some((t) => t > 0) ? undefined : 'no drive: the torque curve is 0 everywhere';
}

/** Flies the acceleration test on `cfg` at the setup's step. */
export function runAcceleration(
  setup: LabSetup,
  cfg: CarConfig,
  hooks: LabRunHooks = NO_HOOKS,
): LabOutcome {
  const why = cannotDrive(cfg);
  if (why) throw new LabError(`acceleration: ${why}`);
  const dt = setup.dtS;
  // Stryker disable next-line ObjectLiteral: createState's defaults (DEFAULT_INITIAL) are speed 0 in gear 1, the same start
  const s = createState(cfg, { speedMps: 0, gear: 1 });
  const c: Controls = { ...neutralControls(), throttle: 1 };
  const rec = new SeriesRecorder(['tS', 'speedKmh', 'distanceM', 'gear'], stepsPer(0.05, dt));
  rec.add(0, 0, 0, s.gear);
  let t100: number | undefined;
  let t60: number | undefined;
  let tQuarter: number | undefined;
  let trap: number | undefined;
  const n = Math.ceil(ACCELERATION_MAX_S / dt);
  for (let i = 1; i <= n && tQuarter === undefined; i++) {
    const v0 = s.vLongMps;
    const x0 = s.xM;
    step(s, c, cfg, dt);
    const t0 = (i - 1) * dt;
    const v = s.vLongMps;
    let f = crossing(v0, v, KMH_100_MPS);
    if (t100 === undefined && f !== undefined) t100 = t0 + f * dt;
    f = crossing(v0, v, MPH_60_MPS);
    if (t60 === undefined && f !== undefined) t60 = t0 + f * dt;
    f = crossing(x0, s.xM, QUARTER_MILE_M);
    if (f !== undefined) {
      tQuarter = t0 + f * dt;
      trap = lerp(v0, v, f) * 3.6;
    }
    rec.add(i * dt, v * 3.6, s.xM, s.gear);
    hooks.trace?.add(i * dt, s);
    // Progress: the share of the quarter mile covered.
    hooks.progress?.(s.xM / QUARTER_MILE_M);
  }
  return {
    results: {
      zeroTo100KmhS: finiteOrNull(t100),
      zeroTo60MphS: finiteOrNull(t60),
      quarterMileS: finiteOrNull(tQuarter),
      quarterMileTrapKmh: finiteOrNull(trap),
    },
    theory: {},
    series: { speed: rec.done() },
  };
}
