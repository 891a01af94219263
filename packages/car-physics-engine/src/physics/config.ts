/**
 * Derived, step-ready values computed once from a parameter set (not per step).
 * Recompute with `compileConfig` whenever a parameter changes.
 */
import {
  MF_LAT_SLIP_MAX_RAD,
  MF_LONG_SLIP_MAX,
  type MfCurve,
  compileMfCurve,
} from './magic-formula';
import type { CarParams } from './schema';

/** Standard gravity, m/s². */
export const GRAVITY_MPS2 = 9.81;

/** Wheel order used by every per-wheel array: front-left, front-right, rear-left, rear-right. */
export const WHEEL_NAMES = ['FL', 'FR', 'RL', 'RR'] as const;
/** Index of the front-left wheel in every per-wheel array, 0. */
export const FL = 0;
/** Index of the front-right wheel, 1. */
export const FR = 1;
/** Index of the rear-left wheel, 2. */
export const RL = 2;
/** Index of the rear-right wheel, 3. */
export const RR = 3;

/** Number of wheels (always four). */
export const WHEEL_COUNT = 4;

/**
 * Copies the four per-wheel numbers of `src` into `dst`. Written out: `TypedArray.set` is a
 * builtin call that V8 does not inline, about 15 ns a call in the hot step; this is inlined.
 */
export function copyWheels(dst: Float64Array, src: Float64Array): void {
  dst[0] = src[0]!;
  dst[1] = src[1]!;
  dst[2] = src[2]!;
  dst[3] = src[3]!;
}

/**
 * A parameter set compiled for the step (`compileConfig`): the values the step derives from the
 * parameters, computed once and not per step. Recompile it whenever a parameter changes (the
 * main entry's `car.setParams` does).
 */
export interface CarConfig {
  /** The parameter set this config was compiled from (not copied: recompile on change). */
  readonly params: CarParams;
  /** L = b + c, m. */
  readonly wheelbaseM: number;
  /** Car weight m·g, N. */
  readonly weightN: number;
  /** One wheel's spin inertia I_w = m_w·r²/2 (a solid disc; docs/model.md#errata-and-sources,
   * erratum 4), kg·m². */
  readonly wheelInertiaKgM2: number;
  /** Wheel positions in the body frame, x forward from the CG, m: b, b, −c, −c (FL, FR, RL, RR). */
  readonly wheelXM: Float64Array;
  /** Wheel positions in the body frame, y left of the CG, m: ±half the track (FL, FR, RL, RR). */
  readonly wheelYM: Float64Array;
  /** Share of the drive torque on each wheel (sums to 1 over the driven wheels). */
  readonly driveShare: Float64Array;
  /** Torque curve points' rpm (engine.torqueCurve's x), strictly increasing. */
  readonly curveRpm: Float64Array;
  /** Torque curve points' full-throttle torque, N·m (engine.torqueCurve's y, 0…5000). */
  readonly curveNm: Float64Array;
  /** Forward gear ratios, first gear at index 0. */
  readonly ratios: Float64Array;
  /** Number of forward gears. */
  readonly gearCount: number;
  /**
   * Signed overall ratio x_g·x_d by gear, at index gear + 1: reverse (negative), neutral (0),
   * then the forward gears.
   */
  readonly overallRatioByGear: Float64Array;
  /**
   * The Magic Formula tyre's longitudinal curve (tyres.mfLongB, C, E; x the slip ratio), with
   * its peak found on (0, MF_LONG_SLIP_MAX] (compileMfCurve).
   */
  readonly mfLong: MfCurve;
  /**
   * The Magic Formula tyre's lateral curve (tyres.mfLatB, C, E; x the slip angle, rad), with its
   * peak found on (0, MF_LAT_SLIP_MAX_RAD].
   */
  readonly mfLat: MfCurve;
}

/** Builds the step-ready config for a parameter set. Allocates; call on parameter changes. */
export function compileConfig(params: CarParams): CarConfig {
  const { cgToFrontAxleM: b, cgToRearAxleM: c, trackWidthM: t } = params.chassis;
  const r = params.wheels.radiusM;
  const half = t / 2;
  const share = new Float64Array(4);
  switch (params.drivetrain.layout) {
    case 'rwd':
      share[RL] = share[RR] = 0.5;
      break;
    case 'fwd':
      share[FL] = share[FR] = 0.5;
      break;
    case 'awd': {
      // The centre differential's split (an open centre; locked and limited-slip centres
      // redistribute it in the step).
      const f = params.drivetrain.frontTorqueShare;
      share[FL] = share[FR] = f / 2;
      share[RL] = share[RR] = (1 - f) / 2;
      break;
    }
  }
  const curve = params.engine.torqueCurve;
  const ty = params.tyres;
  return {
    params,
    wheelbaseM: b + c,
    weightN: params.chassis.massKg * GRAVITY_MPS2,
    wheelInertiaKgM2: (params.wheels.massKg * r * r) / 2,
    wheelXM: Float64Array.of(b, b, -c, -c),
    wheelYM: Float64Array.of(half, -half, half, -half),
    driveShare: share,
    curveRpm: Float64Array.from(curve, (p) => p[0]),
    curveNm: Float64Array.from(curve, (p) => p[1]),
    ratios: Float64Array.from(params.gearbox.ratios),
    gearCount: params.gearbox.ratios.length,
    overallRatioByGear: Float64Array.from(
      [-params.gearbox.reverseRatio, 0, ...params.gearbox.ratios],
      (x) => x * params.gearbox.differentialRatio,
    ),
    mfLong: compileMfCurve(ty.mfLongB, ty.mfLongC, ty.mfLongE, MF_LONG_SLIP_MAX),
    mfLat: compileMfCurve(ty.mfLatB, ty.mfLatC, ty.mfLatE, MF_LAT_SLIP_MAX_RAD),
  };
}
