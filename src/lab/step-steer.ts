/**
 * Step steer: ISO 7401 ("Road vehicles — Lateral transient response test methods — Open-loop
 * test methods"), the step steer input at 80 km/h to 4 m/s² of steady lateral acceleration.
 *
 * The car starts straight at 80 km/h in the gear its automatic would hold there (drivers.ts
 * cruisingGear) and a throttle driver (drivers.ts SpeedHolder) holds the speed
 * throughout, before and after the step. After 2 s straight the road wheels are turned as fast
 * as the standard's 200–500°/s at the steering wheel allows: 400°/s through the assumed 16:1
 * steering ratio (drivers.ts STEERING_RATIO), and held for 4 s. The angle for 4 m/s² is found
 * by runs: the bicycle model's angle first, then scaled by 4 m/s² over the steady lateral
 * acceleration measured, until it is within 1 % (at most four runs).
 *
 * Measured (ISO 7401's names; time from the instant the steer reaches half its value):
 *  - yawRateGainPerS: steady yaw rate over the road-wheel angle (the last second's mean), 1/s;
 *  - responseTimeS: until the yaw rate first reaches 90 % of its steady value, s;
 *  - overshootPct: how far the yaw rate's peak exceeds its steady value, per cent.
 * Theory: the bicycle model's gain v/(L + K·v²), and its response time and overshoot for the
 * same steer ramp at the same speed (theory.ts bicycleSteerResponse: two linear states, the
 * tyres' cornering stiffness at the static loads).
 */
import type { Controls } from 'car-physics-engine';
import {
  type CarConfig,
  createState,
  GRAVITY_MPS2,
  neutralControls,
  step,
} from 'car-physics-engine/model';
import { STEERING_RATIO, SpeedHolder, cruisingGear } from './drivers';
import { SeriesRecorder, finiteOrNull, stepsPer } from './fit';
import { cannotCorner } from './skidpad';
import { DEG, bicycleSteerResponse, steerForLateralRad, yawRateGainPerS } from './theory';
import { type LabRunHooks, NO_HOOKS } from './run-hooks';
import { LabError, type LabOutcome, type LabSetup } from './types';

/** ISO 7401: test speed 80 km/h, m/s; the steady lateral acceleration, m/s². */
export const STEP_SPEED_MPS = 80 / 3.6;
export const STEP_LATERAL_MPS2 = 4;
/** Road-wheel steer rate, rad/s: 400°/s at the steering wheel through STEERING_RATIO. */
export const STEP_STEER_RATE_RADPS = ((400 / STEERING_RATIO) * Math.PI) / 180;
/** Straight running before the step, s; the hold after it, s; the steady window, s. */
export const STEP_BEFORE_S = 2;
export const STEP_HOLD_S = 4;
export const STEP_STEADY_S = 1;

/** One step-steer run's measurements. */
interface StepRun {
  deltaRad: number;
  steadyYawRadps: number;
  steadyLateralMps2: number;
  responseTimeS: number;
  overshootPct: number;
  series: Record<string, number[]>;
}

function flyStep(cfg: CarConfig, dt: number, deltaRad: number, hooks: LabRunHooks): StepRun {
  // Each try starts the trace again: the last one is the run the results describe.
  hooks.trace?.clear();
  const maxAngle = cfg.params.steering.maxAngleRad;
  const v0 = STEP_SPEED_MPS;
  const s = createState(cfg, { speedMps: v0, gear: cruisingGear(cfg, v0) });
  const c: Controls = neutralControls();
  const speed = new SpeedHolder(v0);
  const ramp = deltaRad / STEP_STEER_RATE_RADPS;
  const t50 = STEP_BEFORE_S + ramp / 2;
  const total = STEP_BEFORE_S + ramp + STEP_HOLD_S;
  const n = Math.round(total / dt);
  const yaw = new Float64Array(n + 1);
  let steadyYaw = 0;
  let steadyAy = 0;
  let count = 0;
  const rec = new SeriesRecorder(
    ['tS', 'steerDeg', 'yawRateDegps', 'lateralMps2', 'speedKmh'],
    stepsPer(0.01, dt),
  );
  for (let i = 1; i <= n; i++) {
    const t = i * dt;
    // The steer this step holds: the ramp evaluated at the step's midpoint.
    const tm = t - dt / 2 - STEP_BEFORE_S;
    // Stryker disable next-line EqualityOperator: at the boundaries the ramp gives the same steer: δ·0/ramp = 0 at tm = 0, and δ·ramp/ramp = δ (to rounding) at tm = ramp
    const d = tm <= 0 ? 0 : tm >= ramp ? deltaRad : (deltaRad * tm) / ramp;
    c.steer = d / maxAngle;
    speed.drive(s, c, dt);
    step(s, c, cfg, dt);
    hooks.trace?.add(t, s);
    yaw[i] = s.yawRateRadps;
    if (t > total - STEP_STEADY_S) {
      steadyYaw += s.yawRateRadps;
      steadyAy += s.accelLatMps2;
      count++;
    }
    rec.add(t - t50, d * DEG, s.yawRateRadps * DEG, s.accelLatMps2, s.vLongMps * 3.6);
  }
  steadyYaw /= count;
  steadyAy /= count;
  const resp = responseOf(yaw, dt, t50, STEP_STEADY_S);
  return {
    deltaRad,
    steadyYawRadps: steadyYaw,
    steadyLateralMps2: steadyAy,
    responseTimeS: resp.responseS,
    overshootPct: resp.overshootPct,
    series: rec.done(),
  };
}

/** Response time (s) and overshoot (%) of a yaw-rate record sampled at `dt` from t = 0. */
function responseOf(
  yaw: Float64Array,
  dt: number,
  t50: number,
  steadyWindowS: number,
): { responseS: number; overshootPct: number; steady: number } {
  const n = yaw.length - 1;
  const m = Math.max(1, Math.round(steadyWindowS / dt));
  let steady = 0;
  for (let i = n - m + 1; i <= n; i++) steady += yaw[i]!;
  steady /= m;
  let response = NaN;
  let peak = 0;
  for (let i = 1; i <= n; i++) {
    // Stryker disable next-line ArithmeticOperator: i/dt only makes every t ≥ t50, as the next line's `false` does: equivalent for the reason there
    const t = i * dt;
    // Stryker disable next-line ConditionalExpression: the yaw rate lags the steer, so before the steer reaches half its value it is far below 90 % of its steady value and below its later peak (at most 7 % of steady on the presets, MF tyre and a 10000 kg·m² car): reading those samples changes neither
    if (t < t50) continue;
    const r = yaw[i]!;
    if (Number.isNaN(response) && r >= 0.9 * steady) {
      const prev = yaw[i - 1]!;
      response = (i - 1) * dt + ((0.9 * steady - prev) / (r - prev)) * dt - t50;
    }
    // Stryker disable next-line EqualityOperator: taking an equal value again leaves the same peak
    if (r > peak) peak = r;
  }
  return {
    responseS: response,
    overshootPct: Math.max(0, ((peak - steady) / steady) * 100),
    steady,
  };
}

/** How close to 4 m/s² the steady lateral acceleration must come for a valid run. */
export const STEP_LATERAL_TOLERANCE = 0.05;

/**
 * Why `cfg` cannot fly the step steer, or undefined: it needs the dynamic lateral model and
 * tyres that can hold 4 m/s² with some margin (μ·g ≥ 1.1 × 4 m/s²).
 */
export function cannotStepSteer(cfg: CarConfig): string | undefined {
  const why = cannotCorner(cfg);
  if (why) return why;
  const mu = cfg.params.tyres.frictionCoefficient;
  if (mu * GRAVITY_MPS2 < 1.1 * STEP_LATERAL_MPS2) {
    return `tyres.frictionCoefficient ${mu} gives at most ${(mu * GRAVITY_MPS2).toFixed(2)} m/s²; ISO 7401's step steer holds ${STEP_LATERAL_MPS2} m/s²`;
  }
  return undefined;
}

/** Flies the step steer on `cfg` at the setup's step. */
export function runStepSteer(
  setup: LabSetup,
  cfg: CarConfig,
  hooks: LabRunHooks = NO_HOOKS,
): LabOutcome {
  const why = cannotStepSteer(cfg);
  if (why) throw new LabError(`stepSteer: ${why}`);
  const dt = setup.dtS;
  const v = STEP_SPEED_MPS;
  const maxAngle = cfg.params.steering.maxAngleRad;
  let delta = Math.min(maxAngle, steerForLateralRad(cfg, v, STEP_LATERAL_MPS2));
  let run = flyStep(cfg, dt, delta, hooks);
  for (let k = 0; k < 3; k++) {
    const ratio = STEP_LATERAL_MPS2 / run.steadyLateralMps2;
    if (!(ratio > 0) || Math.abs(ratio - 1) <= 0.01) break;
    const next = Math.min(maxAngle, delta * ratio);
    if (next === delta) break;
    delta = next;
    run = flyStep(cfg, dt, delta, hooks);
  }
  if (!(Math.abs(run.steadyLateralMps2 / STEP_LATERAL_MPS2 - 1) <= STEP_LATERAL_TOLERANCE)) {
    throw new LabError(
      `stepSteer: the car settles at ${run.steadyLateralMps2.toFixed(2)} m/s², not ${STEP_LATERAL_MPS2} m/s², at any steer up to ${(delta * DEG).toFixed(2)}°`,
    );
  }
  // The bicycle model's response to the same ramp, for its response time and overshoot.
  const ramp = delta / STEP_STEER_RATE_RADPS;
  const bike = bicycleSteerResponse(cfg, v, delta, ramp, ramp + STEP_HOLD_S, 0.001);
  const bikeResp = responseOf(bike, 0.001, ramp / 2, STEP_STEADY_S);
  return {
    results: {
      yawRateGainPerS: run.steadyYawRadps / delta,
      responseTimeS: finiteOrNull(run.responseTimeS),
      overshootPct: run.overshootPct,
      steerDeg: delta * DEG,
      steadyLateralMps2: run.steadyLateralMps2,
    },
    theory: {
      yawRateGainPerS: yawRateGainPerS(cfg, v),
      responseTimeS: finiteOrNull(bikeResp.responseS),
      overshootPct: bikeResp.overshootPct,
      steerDeg: steerForLateralRad(cfg, v, STEP_LATERAL_MPS2) * DEG,
    },
    series: { response: run.series },
  };
}
