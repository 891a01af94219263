/**
 * Skidpad: ISO 4138 ("Passenger cars — Steady-state circular driving behaviour — Open-loop
 * test methods"), the constant-radius method on a 40 m radius, turning left.
 *
 * The speed is held on the steady-speed rig (packages/car-physics-engine/src/sim/rig.ts) in neutral, so that no drive or
 * engine braking loads the tyres along, and raised in two ways that ISO 4138 both allows:
 * through the fit band in steps (0.1, 0.15, … 0.4 g of v²/R, each reached in 1 s and held for
 * 2 s, the last second averaged: truly steady points, free of the yaw moment a rising speed
 * needs), then slowly and continuously (0.04 g per second) to the limit. A path-holding driver
 * (drivers.ts CircleDriver) steers to stay on the circle. The run ends when the car can no
 * longer hold it: more than 2 m off the radius, more than 15° of sideslip, or full lock held
 * for a second.
 *
 * Measured:
 *  - maxLateralG: the highest lateral acceleration (smoothed over 0.25 s) while the car is
 *    within 1 m (2.5 %) of the radius;
 *  - understeerGradientDegPerG: ISO 4138's understeer gradient, the steer-angle gradient less
 *    the Ackermann-angle gradient, dδ/da_y − d(L/R)/da_y, with the Ackermann angle that of the
 *    path flown (the steer that turns the car as it turns with no slip angles, exact rather
 *    than L·r/v, so that neither the driver's small radius errors nor the small-angle
 *    approximation count), a least-squares line through the
 *    steady points over 0.1–0.4 g (those the car holds, on the circle and at their level, and
 *    below 85 % of its limit; at least three, else null); degrees of road-wheel angle per g;
 *  - steerAtLimitDeg: the road-wheel angle (smoothed) at the highest lateral acceleration.
 * Theory (theory.ts): K of the bicycle model, μ·g, and δ = L/R + K·μ·g at the limit.
 */
import type { Controls } from 'car-physics-engine';
import {
  atan2 as detAtan2,
  type CarConfig,
  createState,
  GRAVITY_MPS2,
  neutralControls,
  stepHeld,
} from 'car-physics-engine/model';
import { CircleDriver } from './drivers';
import { lineFit, round, stepsPer } from './fit';
import {
  DEG,
  steerForLateralRad,
  understeerGradientDegPerG,
  understeerGradientRadPerMps2,
} from './theory';
import { type LabRunHooks, NO_HOOKS } from './run-hooks';
import { LabError, type LabOutcome, type LabSetup } from './types';

/** ISO 4138: the radius, m. */
export const SKIDPAD_RADIUS_M = 40;
/** The circle's centre, m: the car starts at the origin heading east and turns left round it. */
export const SKIDPAD_CENTRE_M: Readonly<{ x: number; y: number }> = { x: 0, y: SKIDPAD_RADIUS_M };
/** The lateral acceleration the run starts at, g; its rise per second, g/s; settling time, s. */
export const SKIDPAD_START_G = 0.08;
export const SKIDPAD_RAMP_G_PER_S = 0.04;
export const SKIDPAD_SETTLE_S = 3;
/** The band the understeer gradient is fitted over, g, and its steady points, g. */
export const SKIDPAD_FIT_BAND_G: readonly [number, number] = [0.1, 0.4];
export const SKIDPAD_LEVELS_G: readonly number[] = [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4];
/** Each steady point: reached in this long, s, then held this long, s, the last second averaged. */
export const SKIDPAD_LEVEL_RISE_S = 1;
export const SKIDPAD_LEVEL_HOLD_S = 2;
export const SKIDPAD_LEVEL_MEAN_S = 1;

/**
 * The target lateral acceleration v²/R at time `t` of the run, m/s²: the start level while the
 * car settles, the steady points each after a linear rise, then the slow ramp.
 */
export function skidpadTargetMps2(t: number): number {
  const g = GRAVITY_MPS2;
  // Stryker disable next-line EqualityOperator: at t = SKIDPAD_SETTLE_S the first rise starts at u = 0, prev + (level − prev)·0 = the start level, the same value
  if (t <= SKIDPAD_SETTLE_S) return SKIDPAD_START_G * g;
  let u = t - SKIDPAD_SETTLE_S;
  let prev = SKIDPAD_START_G;
  const period = SKIDPAD_LEVEL_RISE_S + SKIDPAD_LEVEL_HOLD_S;
  for (const level of SKIDPAD_LEVELS_G) {
    // Stryker disable next-line EqualityOperator: at u = period this level's hold ends on the level, and the next rise starts from it at u = 0 (after the last, the ramp at 0 s): the same value
    if (u <= period) {
      return (
        // Stryker disable next-line EqualityOperator,ArithmeticOperator: at u = the rise time the rise reaches the level, prev + (level − prev)·1, to rounding; and the rise time is 1 s, so ·SKIDPAD_LEVEL_RISE_S = /SKIDPAD_LEVEL_RISE_S (the line's other arithmetic mutants are killed)
        (u >= SKIDPAD_LEVEL_RISE_S ? level : prev + ((level - prev) * u) / SKIDPAD_LEVEL_RISE_S) * g
      );
    }
    u -= period;
    prev = level;
  }
  return (prev + SKIDPAD_RAMP_G_PER_S * u) * g;
}

/** Index of the steady point whose averaging window holds time `t`, or −1. */
function levelAt(t: number): number {
  const period = SKIDPAD_LEVEL_RISE_S + SKIDPAD_LEVEL_HOLD_S;
  const u = t - SKIDPAD_SETTLE_S;
  // Stryker disable next-line ConditionalExpression,EqualityOperator,UnaryOperator: levelAt is called only for t > SKIDPAD_SETTLE_S, so u > 0 and this return is never taken (for u in (−3, 0] the lines below give −1 too)
  if (u <= 0) return -1;
  const k = Math.floor(u / period);
  if (k >= SKIDPAD_LEVELS_G.length) return -1;
  return u - k * period > period - SKIDPAD_LEVEL_MEAN_S ? k : -1;
}
/**
 * Steady points a gradient needs (of SKIDPAD_LEVELS_G; a car with little grip reaches only the
 * lower ones, and the fit is then over those; fewer and the gradient is null).
 */
export const SKIDPAD_MIN_POINTS = 3;
/**
 * Steady points count only up to this share of the car's measured limit: at μ 1 that takes in
 * the whole band, but a car with little grip is at its limit inside it, far from linear.
 */
export const SKIDPAD_LINEAR_SHARE = 0.85;
/** Distance from the radius a steady point may reach, m (a car at its limit drifts wider). */
export const SKIDPAD_STEADY_PATH_M = 0.3;
/** Distance from the radius within which the car still counts as on the circle, m. */
export const SKIDPAD_ON_PATH_M = 1;
/** Ends of the run: off the radius, m; sideslip, rad; full lock held, s. */
export const SKIDPAD_LOST_M = 2;
export const SKIDPAD_LOST_SIDESLIP_RAD = (15 * Math.PI) / 180;
export const SKIDPAD_LOCK_S = 1;

/** Why `cfg` cannot fly a cornering test (skidpad, step steer, lane change, sine with dwell). */
export function cannotCorner(cfg: CarConfig): string | undefined {
  return cfg.params.model.lateral === 'kinematic'
    ? 'model.lateral "kinematic" turns the car on its wheelbase geometry, without slip angles or a grip limit; switch to "blend" or "dynamic"'
    : undefined;
}

/** Flies the skidpad on `cfg` at the setup's step. */
export function runSkidpad(
  setup: LabSetup,
  cfg: CarConfig,
  hooks: LabRunHooks = NO_HOOKS,
): LabOutcome {
  const why = cannotCorner(cfg);
  if (why) throw new LabError(`skidpad: ${why}`);
  const dt = setup.dtS;
  const R = SKIDPAD_RADIUS_M;
  const g = GRAVITY_MPS2;
  const L = cfg.wheelbaseM;
  const mu = cfg.params.tyres.frictionCoefficient;
  const maxAngle = cfg.params.steering.maxAngleRad;
  const b = cfg.params.chassis.cgToFrontAxleM;
  const cRear = cfg.params.chassis.cgToRearAxleM;
  const a0 = SKIDPAD_START_G * g;
  const v0 = Math.sqrt(a0 * R);
  const s = createState(cfg, { speedMps: v0, gear: 0 });
  s.yawRateRadps = v0 / R;
  const c: Controls = neutralControls();
  // The driver starts from the bicycle model's steer for the first level (L/R + K·a).
  const driver = new CircleDriver(
    cfg,
    R,
    SKIDPAD_CENTRE_M.x,
    SKIDPAD_CENTRE_M.y,
    steerForLateralRad(cfg, v0, a0),
  );
  // Stryker disable next-line ArithmeticOperator: the driver writes c.steer (CircleDriver.drive) before the first step reads it, so this first value is never used
  c.steer = driver.deltaRad / maxAngle;

  // Sums over each steady point's averaging window: count, a_y in g, δ less the Ackermann
  // angle, δ.
  // The fifth, the largest distance from the radius in the window, m.
  const sums = SKIDPAD_LEVELS_G.map(() => [0, 0, 0, 0, 0]);
  const every = stepsPer(0.1, dt);
  const curve: Record<string, number[]> = {
    lateralG: [],
    steerDeg: [],
    ackermannDeg: [],
    radialErrorM: [],
    tS: [],
  };
  const tauF = 0.25;
  const kf = dt / (tauF + dt);
  let ayF = a0;
  let deltaF = driver.deltaRad;
  let best = -Infinity;
  let steerAtBest = NaN;
  let lockS = 0;
  let endReason = 'the target lateral acceleration exceeded 1.5·μ';
  const aEnd = (1.5 * mu + 0.2) * g;
  for (let i = 1; ; i++) {
    const t = i * dt;
    const aTarget = skidpadTargetMps2(t);
    if (aTarget > aEnd) break;
    const v = Math.sqrt(aTarget * R);
    driver.drive(s, c, dt);
    stepHeld(s, c, cfg, dt, v);
    hooks.trace?.add(t, s);
    // Progress: the target's way up to μ·g, where the run usually ends (the sink clamps at 1).
    if (hooks.progress && i % every === 0) hooks.progress(aTarget / (mu * g));
    const ay = s.accelLatMps2;
    const delta = s.steerAngleRad;
    ayF += kf * (ay - ayF);
    deltaF += kf * (delta - deltaF);
    const e = driver.radialErrorM(s);
    // The Ackermann angle of the path flown: the steer that would turn the car as it turns
    // now with no slip angles, atan((v_y + b·r)/v_x) − atan((v_y − c·r)/v_x) (≈ L·r/v = L/R).
    const ack =
      detAtan2(s.vLatMps + b * s.yawRateRadps, s.vLongMps) -
      detAtan2(s.vLatMps - cRear * s.yawRateRadps, s.vLongMps);
    if (t > SKIDPAD_SETTLE_S) {
      const k = levelAt(t);
      if (k >= 0) {
        const sum = sums[k]!;
        sum[0]!++;
        sum[1]! += ay / g;
        sum[2]! += delta - ack;
        sum[3]! += delta;
        sum[4] = Math.max(sum[4]!, Math.abs(e));
      }
      if (Math.abs(e) <= SKIDPAD_ON_PATH_M && ayF > best) {
        best = ayF;
        steerAtBest = deltaF;
      }
    }
    if (i % every === 0) {
      curve.tS!.push(round(t));
      curve.lateralG!.push(round(ay / g));
      curve.steerDeg!.push(round(delta * DEG));
      curve.ackermannDeg!.push(round(ack * DEG));
      curve.radialErrorM!.push(round(e));
    }
    lockS = Math.abs(delta) >= maxAngle * (1 - 1e-9) ? lockS + dt : 0;
    if (Math.abs(e) > SKIDPAD_LOST_M) {
      endReason = `more than ${SKIDPAD_LOST_M} m off the radius`;
      break;
    }
    if (Math.abs(detAtan2(s.vLatMps, s.vLongMps)) > SKIDPAD_LOST_SIDESLIP_RAD) {
      endReason = 'sideslip beyond 15°';
      break;
    }
    if (lockS > SKIDPAD_LOCK_S) {
      endReason = 'full lock held for 1 s';
      break;
    }
  }
  let gradient: number | null = null;
  let steerGradient: number | null = null;
  // The steady points the car held: a whole window within 0.3 m of the circle, at its level
  // (2 %), below 85 % of its limit.
  const done = sums.filter(
    (x, k) =>
      x[0]! * dt >= 0.99 * SKIDPAD_LEVEL_MEAN_S &&
      x[4]! <= SKIDPAD_STEADY_PATH_M &&
      Math.abs(x[1]! / x[0]! / SKIDPAD_LEVELS_G[k]! - 1) <= 0.02 &&
      x[1]! / x[0]! <= SKIDPAD_LINEAR_SHARE * (best / g),
  );
  const fitX = done.map((x) => x[1]! / x[0]!);
  const fitY = done.map((x) => x[2]! / x[0]!);
  const rawY = done.map((x) => x[3]! / x[0]!);
  if (done.length >= SKIDPAD_MIN_POINTS) {
    gradient = lineFit(fitX, fitY).slope * DEG;
    steerGradient = lineFit(fitX, rawY).slope * DEG;
  }
  const K = understeerGradientRadPerMps2(cfg);
  return {
    results: {
      maxLateralG: Number.isFinite(best) ? best / g : null,
      understeerGradientDegPerG: gradient,
      steerAtLimitDeg: Number.isFinite(steerAtBest) ? steerAtBest * DEG : null,
      steerGradientDegPerG: steerGradient,
      endedBecause: endReason,
    },
    theory: {
      maxLateralG: mu,
      understeerGradientDegPerG: understeerGradientDegPerG(cfg),
      steerAtLimitDeg: (L / R + K * mu * g) * DEG,
      ackermannDeg: (L / R) * DEG,
    },
    series: {
      steer: curve,
      steadyPoints: {
        lateralG: fitX.map(round),
        steerDeg: rawY.map((d) => round(d * DEG)),
        understeerDeg: fitY.map((d) => round(d * DEG)),
      },
    },
  };
}
