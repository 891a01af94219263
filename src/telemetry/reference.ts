/**
 * Reference values the charts mark, derived from the current parameters: the tyre's peak
 * slips (where the force saturates, or with the Magic Formula tyre where its curve peaks),
 * the static wheel loads, the engine's redline, the fixed y ranges, and the tyre curves
 * themselves, of the tyre model in use. Pure functions, no DOM; recomputed on a parameter
 * change, not per frame.
 *
 * The Magic Formula tyre's force per unit load depends on the load (load sensitivity), so its
 * curves are drawn at the static wheel load: the longitudinal one at the mean of the four
 * wheels, the lateral ones at the front and the rear wheels' static loads.
 */
import type { CarParams } from 'car-physics-engine';
import {
  compileConfig,
  GRAVITY_MPS2,
  lateralStiffnessNPerRad,
  loadSensitiveMu,
  longForceN,
  type MfCurve,
  mfShape,
} from 'car-physics-engine/model';

/** Degrees per radian. */
export const DEG_PER_RAD = 180 / Math.PI;

/** Values derived from a parameter set for the charts' markers and ranges. */
export interface ChartReference {
  /** The tyre model the curves and peaks are of. */
  readonly tyre: 'lecture' | 'magicFormula';
  /** Friction coefficient μ. */
  readonly mu: number;
  /**
   * Slip ratio of the longitudinal force's peak: μ/C_t (where the lecture's tyre saturates),
   * or where the Magic Formula curve peaks.
   */
  readonly peakSlipRatio: number;
  /** Slip angle of the front / rear lateral force's peak (μ/C_a, or the curve's), rad. */
  readonly peakSlipAngleFrontRad: number;
  readonly peakSlipAngleRearRad: number;
  /**
   * Force per unit load at the peaks, F/W: μ for the lecture's tyre; μ(W)·D-shape at the peak
   * for the Magic Formula tyre at the static wheel load (mean, front, rear).
   */
  readonly peakForceLong: number;
  readonly peakForceLatFront: number;
  readonly peakForceLatRear: number;
  /** Car weight m·g, N. */
  readonly weightN: number;
  /** Static axle loads W_f = (c/L)·m·g and W_r = (b/L)·m·g, N (L = b + c). */
  readonly staticFrontN: number;
  readonly staticRearN: number;
  /** Engine redline, rpm. */
  readonly redlineRpm: number;
  /** Number of forward gears. */
  readonly gearCount: number;
  /** Symmetric bound of the acceleration axis, g: μ + 0.3 rounded up to a half g, ≥ 1. */
  readonly accelRangeG: number;
  /** The Magic Formula tyre's compiled curves (absent with the lecture's tyre). */
  readonly mfLong?: MfCurve;
  readonly mfLat?: MfCurve;
}

/** Derives the chart reference values of `p`. */
export function chartReference(p: CarParams): ChartReference {
  const t = p.tyres;
  const mu = t.frictionCoefficient;
  const { massKg, cgToFrontAxleM: b, cgToRearAxleM: c } = p.chassis;
  const weight = massKg * GRAVITY_MPS2;
  const wheelbase = b + c;
  // The tyre can push the car no harder than μ·g (all four wheels at μ·W) plus the drag, so
  // μ + 0.3 g holds every acceleration of a sane setup.
  const accel = Math.max(1, Math.ceil((mu + 0.3) * 2) / 2);
  const staticFrontN = (c / wheelbase) * weight;
  const staticRearN = (b / wheelbase) * weight;
  const common = {
    mu,
    weightN: weight,
    staticFrontN,
    staticRearN,
    redlineRpm: p.engine.redlineRpm,
    gearCount: p.gearbox.ratios.length,
    accelRangeG: accel,
  };
  if (p.model.tyre === 'magicFormula') {
    const cfg = compileConfig(p);
    const peak = (curve: MfCurve, loadN: number): number =>
      muAt(p, loadN) * mfShape(curve.b, curve.c, curve.e, curve.peakSlip);
    return {
      ...common,
      tyre: 'magicFormula',
      peakSlipRatio: cfg.mfLong.peakSlip,
      peakSlipAngleFrontRad: cfg.mfLat.peakSlip,
      peakSlipAngleRearRad: cfg.mfLat.peakSlip,
      peakForceLong: peak(cfg.mfLong, weight / 4),
      peakForceLatFront: peak(cfg.mfLat, staticFrontN / 2),
      peakForceLatRear: peak(cfg.mfLat, staticRearN / 2),
      mfLong: cfg.mfLong,
      mfLat: cfg.mfLat,
    };
  }
  return {
    ...common,
    tyre: 'lecture',
    peakSlipRatio: mu / t.tractionStiffness,
    peakSlipAngleFrontRad: mu / t.corneringStiffnessFront,
    peakSlipAngleRearRad: mu / t.corneringStiffnessRear,
    peakForceLong: mu,
    peakForceLatFront: mu,
    peakForceLatRear: mu,
  };
}

/** The friction coefficient at a wheel load, N: μ, or μ(F_z) with the Magic Formula's load sensitivity. */
function muAt(p: CarParams, loadN: number): number {
  const t = p.tyres;
  return loadSensitiveMu(t.frictionCoefficient, t.loadSensitivity, t.nominalLoadN, loadN);
}

/**
 * Longitudinal force per unit load, F_x/W, at slip ratio `slipRatio` in pure longitudinal
 * slip: the model's own `longForceN` with s_x = C_t·σ/μ, s_y = 0 and W = 1, which is
 * μ·clamp(s_x, −1, 1) = clamp(C_t·σ, −μ, μ).
 */
export function longForcePerLoad(p: CarParams, slipRatio: number): number {
  const { frictionCoefficient: mu, tractionStiffness: ct } = p.tyres;
  return longForceN((ct * slipRatio) / mu, 0, 1, mu, p.model.frictionCircle);
}

/**
 * Lateral force per unit load, F_y/W, at slip angle `slipAngleRad` in pure lateral slip,
 * for cornering stiffness `corneringStiffness` (1/rad): F_y = −K·α with the model's secant
 * stiffness K = C_a·W/max(1, |s_y|), s_y = C_a·α/μ, so F_y/W = −clamp(C_a·α, −μ, μ).
 */
export function latForcePerLoad(
  p: CarParams,
  corneringStiffness: number,
  slipAngleRad: number,
): number {
  const mu = p.tyres.frictionCoefficient;
  const sy = (corneringStiffness * slipAngleRad) / mu;
  return -lateralStiffnessNPerRad(corneringStiffness, 1, Math.abs(sy)) * slipAngleRad;
}

/**
 * Samples the tyre curves into preallocated arrays: `x` gets `x.length` slips evenly over
 * [−span·peak, span·peak] (slip ratio, and slip angle in degrees for the lateral curves);
 * `longY` F_x/W against slip ratio; `latFrontY`, `latRearY` F_y/W against slip angle for the
 * front and rear cornering stiffness. All four arrays must have the same length ≥ 2.
 */
export function sampleTyreCurves(
  p: CarParams,
  ref: ChartReference,
  span: number,
  longX: Float64Array,
  longY: Float64Array,
  latXDeg: Float64Array,
  latFrontY: Float64Array,
  latRearY: Float64Array,
): void {
  const n = longX.length;
  const sMax = span * ref.peakSlipRatio;
  const aMax = span * Math.max(ref.peakSlipAngleFrontRad, ref.peakSlipAngleRearRad);
  const t = p.tyres;
  const lon = ref.mfLong;
  const lat = ref.mfLat;
  // Magic Formula: F/W = μ(W)·g(x) at the static wheel loads (the lateral force opposes α).
  const muLong = muAt(p, ref.weightN / 4);
  const muFront = muAt(p, ref.staticFrontN / 2);
  const muRear = muAt(p, ref.staticRearN / 2);
  for (let i = 0; i < n; i++) {
    const u = -1 + (2 * i) / (n - 1);
    const sigma = u * sMax;
    const alpha = u * aMax;
    longX[i] = sigma;
    latXDeg[i] = alpha * DEG_PER_RAD;
    if (lon && lat) {
      longY[i] = muLong * mfShape(lon.b, lon.c, lon.e, sigma);
      const g = mfShape(lat.b, lat.c, lat.e, alpha);
      latFrontY[i] = -muFront * g;
      latRearY[i] = -muRear * g;
    } else {
      longY[i] = longForcePerLoad(p, sigma);
      latFrontY[i] = latForcePerLoad(p, t.corneringStiffnessFront, alpha);
      latRearY[i] = latForcePerLoad(p, t.corneringStiffnessRear, alpha);
    }
  }
}
