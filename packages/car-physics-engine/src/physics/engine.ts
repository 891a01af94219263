/**
 * Engine and gearbox: the torque curve lookup, engine braking, the rev limiter, and the
 * signed overall ratio between wheel and crankshaft.
 */
import type { CarConfig } from './config';

/** rad/s → rpm (docs/model.md#errata-and-sources, erratum 3: the lecture's rpm formula lacks the
 * factor 60). */
export const RADPS_TO_RPM = 60 / (2 * Math.PI);

/** Width of the soft rev limiter below the redline, rpm: torque falls linearly to 0 across it. */
export const LIMITER_BAND_RPM = 100;

/**
 * Full-throttle torque at `rpm`, N·m: linear interpolation over the curve's points, held flat
 * beyond the first and last point (LookupCurve of the lecture, eq. 11).
 */
export function curveTorqueNm(cfg: CarConfig, rpm: number): number {
  scratch.lookupRpm = rpm;
  lookupCurve(cfg, scratch);
  return scratch.curveNm;
}

/** LookupCurve through the in/out record: reads `io.lookupRpm`, writes `io.curveNm`. */
function lookupCurve(cfg: CarConfig, io: EngineEval): void {
  const rpm = io.lookupRpm;
  const xs = cfg.curveRpm;
  const ys = cfg.curveNm;
  const n = xs.length;
  if (rpm <= xs[0]!) {
    io.curveNm = ys[0]!;
    io.curveSlope = 0;
    return;
  }
  if (rpm >= xs[n - 1]!) {
    io.curveNm = ys[n - 1]!;
    io.curveSlope = 0;
    return;
  }
  let lo = 0;
  // Stryker disable next-line ArithmeticOperator: rpm < xs[n − 1] here, so every probe at or past n − 1 (xs[n] undefined, `undefined <= rpm` false) moves hi down: the bisection ends on the same segment
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid]! <= rpm) lo = mid;
    else hi = mid;
  }
  const x0 = xs[lo]!;
  const y0 = ys[lo]!;
  io.curveNm = y0 + ((ys[hi]! - y0) * (rpm - x0)) / (xs[hi]! - x0);
  io.curveSlope = (ys[hi]! - y0) / (xs[hi]! - x0);
}

/**
 * Signed overall ratio x_g·x_d between wheel and crankshaft for `gear`: positive forward,
 * negative in reverse (gear −1), zero in neutral (gear 0).
 */
export function overallRatio(cfg: CarConfig, gear: number): number {
  return cfg.overallRatioByGear[gear + 1] ?? 0;
}

/**
 * Engine torque at the crankshaft, N·m, for a crank speed `coupledRpm` (wheel ω × ratio,
 * may be below idle or negative) and a throttle in [0, 1]:
 *
 *   τ = throttle · τ_max(max(idle, rpm)) · limiter − (1 − throttle) · τ_eb · clamp((rpm − idle)/(redline − idle), 0, 1)
 *
 * (eq. 11–12 of the lecture, plus engine braking that vanishes at idle so that it can slow the
 * car but never push it backwards, and a soft limiter over the last LIMITER_BAND_RPM.)
 */
export function engineTorqueNm(cfg: CarConfig, coupledRpm: number, throttle: number): number {
  scratch.coupledRpm = coupledRpm;
  scratch.throttle = throttle;
  evalEngineTorque(cfg, scratch);
  return scratch.torqueNm;
}

/** In/out record of `evalEngineTorque` (numbers pass through fields, unboxed, in the hot step). */
export interface EngineEval {
  /** Crank speed the wheels impose, rpm (may be below idle or negative). */
  coupledRpm: number;
  /** Throttle, 0…1. */
  throttle: number;
  /** Out: crankshaft torque, N·m. */
  torqueNm: number;
  /**
   * Scratch of the curve lookup: the rpm looked up, max(coupledRpm, idleRpm) in
   * `evalEngineTorque`, rpm.
   */
  lookupRpm: number;
  /** The full-throttle torque on the curve at lookupRpm, N·m (flat beyond the curve's ends). */
  curveNm: number;
  /** The curve's slope at lookupRpm, N·m per rpm (its segment's; 0 beyond its ends). */
  curveSlope: number;
  /** Out of `evalEngineTorqueSlope` only: ∂τ/∂rpm at `coupledRpm`, N·m per rpm. */
  slopeNmPerRpm: number;
}

/** A fresh in/out record for `evalEngineTorque` (one per caller, made once, reused). */
export function createEngineEval(): EngineEval {
  // Stryker disable next-line ObjectLiteral: every field of the record is written before it is read (the caller writes the crank rpm and throttle, evalEngineTorque the torque and the lookup, evalEngineTorqueSlope the slope; the inspector reads x.engine only in gear, after stage 3 wrote it)
  return {
    coupledRpm: 0,
    throttle: 0,
    torqueNm: 0,
    lookupRpm: 0,
    curveNm: 0,
    curveSlope: 0,
    slopeNmPerRpm: 0,
  };
}

const scratch: EngineEval = createEngineEval();

/** `engineTorqueNm` through an in/out record, for the step. */
export function evalEngineTorque(cfg: CarConfig, io: EngineEval): void {
  const e = cfg.params.engine;
  const coupled = io.coupledRpm;
  const throttle = io.throttle;
  // Stryker disable next-line EqualityOperator: at coupled = idle both branches are the same number
  const rpm = coupled > e.idleRpm ? coupled : e.idleRpm;
  let limiter = (e.redlineRpm - rpm) / LIMITER_BAND_RPM;
  // Stryker disable next-line EqualityOperator: at limiter = 0 or 1 the clamp gives the value it clamps
  limiter = limiter < 0 ? 0 : limiter > 1 ? 1 : limiter;
  let braking = (coupled - e.idleRpm) / (e.redlineRpm - e.idleRpm);
  // Stryker disable next-line EqualityOperator: at braking = 0 or 1 the clamp gives the value it clamps
  braking = braking < 0 ? 0 : braking > 1 ? 1 : braking;
  io.lookupRpm = rpm;
  lookupCurve(cfg, io);
  const tmax = io.curveNm;
  io.torqueNm = throttle * tmax * limiter - (1 - throttle) * e.brakingTorqueNm * braking;
}

/**
 * `evalEngineTorque` and its slope ∂τ/∂rpm at `io.coupledRpm` into `io.slopeNmPerRpm` (N·m per
 * rpm; the one-sided slope of the piecewise-linear τ, taken on the segment the rpm is in):
 *
 *   ∂τ/∂rpm = u·(τ_max'·limiter + τ_max·limiter') − (1 − u)·τ_eb·braking',
 *
 * limiter' = −1/LIMITER_BAND_RPM inside the band, braking' = 1/(redline − idle) between idle and
 * the redline, τ_max' the curve's segment slope; all 0 below idle, where the curve is held.
 * For the engine with inertia (clutch.ts), which integrates the falling parts implicitly.
 */
export function evalEngineTorqueSlope(cfg: CarConfig, io: EngineEval): void {
  evalEngineTorque(cfg, io);
  const e = cfg.params.engine;
  const coupled = io.coupledRpm;
  const throttle = io.throttle;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: at coupled = idle both branches agree; below idle this limiter enters the slope only as dCurve·limiter and τ_max·dLimiter·below, and dCurve = below = 0 there (for a finite crank speed; a NaN one makes the torque NaN already)
  const rpm = coupled > e.idleRpm ? coupled : e.idleRpm;
  let limiter = (e.redlineRpm - rpm) / LIMITER_BAND_RPM;
  let dLimiter = -1 / LIMITER_BAND_RPM;
  if (limiter <= 0) {
    limiter = 0;
    dLimiter = 0;
  } else if (limiter >= 1) {
    limiter = 1;
    dLimiter = 0;
  }
  const span = e.redlineRpm - e.idleRpm;
  const braking = (coupled - e.idleRpm) / span;
  const dBraking = braking > 0 && braking < 1 ? 1 / span : 0;
  const dCurve = coupled > e.idleRpm ? io.curveSlope : 0;
  const below = coupled > e.idleRpm ? 1 : 0;
  io.slopeNmPerRpm =
    throttle * (dCurve * limiter + io.curveNm * dLimiter * below) -
    (1 - throttle) * e.brakingTorqueNm * dBraking;
}
