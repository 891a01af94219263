/**
 * The FMVSS 126 sine-with-dwell test (49 CFR 571.126, "Electronic stability control systems
 * for light vehicles"; final rule in the Federal Register, Vol. 72, No. 66, April 6, 2007,
 * pp. 17310–17315), as a steering script and a judge, for the aids tests and a later test lab.
 *
 * The standard, as this module applies it:
 *  - S7.6, slowly increasing steer: at 80 ± 2 km/h the steering is wound on slowly; A is the
 *    steering angle that gives 0.3 g of steady-state lateral acceleration, from a straight line
 *    fitted to the lateral acceleration against the steering angle, averaged over the runs to
 *    the left and to the right.
 *  - S7.9, sine with dwell: coasting at 80 ± 2 km/h with the throttle released, the steering
 *    follows a sine of 0.7 Hz that stops for 500 ms at its second peak and then finishes its
 *    last quarter period: δ(t) = a·sin(2π·f·t) up to t = 3/(4f), −a for the dwell, then
 *    a·sin(2π·f·(t − dwell)) up to t = 1/f + dwell (the completion of steer, COS). A series
 *    starts at 1.5·A and grows by 0.5·A up to 6.5·A, once steering left first and once right.
 *  - S5.2.1 and S5.2.2, lateral stability: the yaw rate 1.0 s after COS is at most 35 %, and
 *    1.75 s after COS at most 20 %, of the first peak of the yaw rate after the steering
 *    changes sign (between its first and second peaks).
 *  - S5.2.3, responsiveness: for amplitudes of 5·A and more, the centre of gravity has moved
 *    at least 1.83 m sideways from its initial straight path 1.07 s after the beginning of
 *    steer (BOS), for vehicles of 3500 kg GVWR or less.
 *
 * What the model lacks, and what is done instead:
 *  - There is no steering wheel, only the front wheel angle δ: A and the amplitudes are road
 *    wheel angles, and the rule's cap of 270° at the steering wheel (which matters only when
 *    6.5·A is less) is not applied. BOS is the start of the script; the rule's BOS is when the
 *    steering wheel reaches 5°, a few hundredths of a second later, so the displacement judged
 *    here, taken earlier, is the smaller one (the stricter reading).
 *  - The slowly increasing steer winds the front wheels at 0.0147 rad/s: the rule's 13.5°/s
 *    at the steering wheel through a 16:1 steering ratio (a typical passenger car's; assumed).
 *    The speed is held by the steady-speed rig (packages/car-physics-engine/src/sim/rig.ts) in place of a driver's throttle.
 *    The line is fitted to the samples between 0.1 g and 0.375 g (our choice of the linear
 *    band; A lies inside it).
 *  - The car starts at exactly 80 km/h, in the gear its automatic would hold there coasting
 *    (the highest whose rpm is at least the downshift rpm), wheels rolling, steering at once.
 *
 * Outside the physics: it allocates its records freely (once per run).
 */
import type { CarState, Controls } from 'car-physics-engine';
import {
  type CarConfig,
  createState,
  GRAVITY_MPS2,
  RADPS_TO_RPM,
  sin as detSin,
  step,
  stepHeld,
} from 'car-physics-engine/model';

/** S7.9: the sine's frequency, Hz. */
export const SWD_FREQUENCY_HZ = 0.7;
/** S7.9: the dwell at the second peak, s. */
export const SWD_DWELL_S = 0.5;
/** S7.9 and S7.6: the test speed, 80 km/h, in m/s. */
export const SWD_SPEED_MPS = 80 / 3.6;
/** S7.9: the amplitudes of a series as multiples of A: 1.5, 2, …, 6.5. */
export const SWD_AMPLITUDE_FACTORS: readonly number[] = Array.from(
  { length: 11 },
  (_, i) => 1.5 + 0.5 * i,
);
/** S5.2.1 and S5.2.2: yaw-rate ratio limits 1.0 s and 1.75 s after COS. */
export const SWD_YAW_RATIO_1S = 0.35;
export const SWD_YAW_RATIO_175S = 0.2;
/** S5.2.3: the lateral displacement required 1.07 s after BOS (GVWR ≤ 3500 kg), m. */
export const SWD_LATERAL_M = 1.83;
export const SWD_LATERAL_TIME_S = 1.07;
/** S5.2.3: the displacement is judged for amplitudes of this many × A and above. */
export const SWD_LATERAL_FROM_FACTOR = 5;
/** The completion of steer (COS) after BOS, s: one period plus the dwell. */
export const SWD_STEER_END_S = 1 / SWD_FREQUENCY_HZ + SWD_DWELL_S;
/** How long a run lasts after BOS: to the last yaw-rate check, s. */
export const SWD_RUN_S = SWD_STEER_END_S + 1.75;

/**
 * The sine-with-dwell steering at time `t` after BOS (s), in the unit of `amplitude` (the
 * model's steer −1…1, or radians), first to the left (direction +1) or to the right (−1).
 * Pure: the same t always gives the same value.
 */
export function sineWithDwellSteer(t: number, amplitude: number, direction: 1 | -1): number {
  const f = SWD_FREQUENCY_HZ;
  const peak2 = 3 / (4 * f);
  let v: number;
  // Stryker disable next-line EqualityOperator: `t < 0` differs only at t = ±0, where the sine piece gives detSin(±0) = ±0: the same +0 at t = 0 and, at t = −0, a −0 equal to 0 (direction −1 gives −0 anyway); `t > 0` is killed.
  if (t <= 0) v = 0;
  else if (
    // Stryker disable next-line EqualityOperator: `t < peak2` differs only at t = peak2, where detSin(2π·f·3/(4f)) is −1 exactly (tested), the dwell's value; `t > peak2` is killed.
    t <= peak2
  )
    v = detSin(2 * Math.PI * f * t);
  else if (
    // Stryker disable next-line EqualityOperator: `t <= peak2 + SWD_DWELL_S` → `<` differs only at the dwell's end, where detSin(2π·f·(peak2 + dwell − dwell)) is −1 exactly (tested), the dwell's value; `>` is killed.
    t <=
    peak2 + SWD_DWELL_S
  )
    v = -1;
  else if (t <= SWD_STEER_END_S) v = detSin(2 * Math.PI * f * (t - SWD_DWELL_S));
  else v = 0;
  return direction * amplitude * v;
}

/** The slowly increasing steer's rate at the front wheels, rad/s (13.5°/s through 16:1). */
export const SIS_RATE_RADPS = ((13.5 / 16) * Math.PI) / 180;
/** The lateral-acceleration band the line of the slowly increasing steer is fitted over, g. */
export const SIS_FIT_BAND_G: readonly [number, number] = [0.1, 0.375];

/**
 * S7.6: the front wheel angle A (rad) that gives 0.3 g in a slowly increasing steer at
 * 80 km/h: the steering wound on at SIS_RATE_RADPS with the speed held on the rig, a least-
 * squares line of lateral acceleration against the steering angle through the samples in
 * SIS_FIT_BAND_G, solved for 0.3 g; the mean of |A| steering left and steering right.
 */
export function slowlyIncreasingSteerA(cfg: CarConfig, dt = 0.001): number {
  const maxAngle = cfg.params.steering.maxAngleRad;
  let sum = 0;
  for (const dir of [1, -1] as const) {
    const s = createState(cfg, { speedMps: SWD_SPEED_MPS, gear: coastingGear(cfg) });
    const c: Controls = { throttle: 0, brake: 0, steer: 0, handbrake: 0 };
    let n = 0;
    let sx = 0;
    let sy = 0;
    let sxx = 0;
    let sxy = 0;
    const lo = SIS_FIT_BAND_G[0] * GRAVITY_MPS2;
    const hi = SIS_FIT_BAND_G[1] * GRAVITY_MPS2;
    for (let i = 1; ; i++) {
      const delta = SIS_RATE_RADPS * i * dt;
      c.steer = (dir * delta) / maxAngle;
      stepHeld(s, c, cfg, dt, SWD_SPEED_MPS);
      const ay = dir * s.accelLatMps2;
      if (ay >= lo && ay <= hi) {
        n++;
        sx += delta;
        sy += ay;
        sxx += delta * delta;
        sxy += delta * ay;
      }
      if (ay > hi || delta > maxAngle) break;
    }
    if (n < 2) throw new Error('slowly increasing steer: the car never reached the fit band');
    const slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const intercept = (sy - slope * sx) / n;
    sum += (0.3 * GRAVITY_MPS2 - intercept) / slope;
  }
  return sum / 2;
}

/** The gear the automatic holds coasting at 80 km/h: the highest at or above downshift rpm. */
export function coastingGear(cfg: CarConfig, speedMps = SWD_SPEED_MPS): number {
  const omega = speedMps / cfg.params.wheels.radiusM;
  // Stryker disable next-line EqualityOperator: stopping before g = 1 (`g > 1`) falls through to `return 1`, which first gear returns anyway; `<` and `<=` are killed.
  for (let g = cfg.gearCount; g >= 1; g--) {
    if (omega * cfg.overallRatioByGear[g + 1]! * RADPS_TO_RPM >= cfg.params.gearbox.downshiftRpm) {
      return g;
    }
  }
  return 1;
}

/** One sine-with-dwell run, judged. */
export interface SineWithDwellResult {
  /** Front wheel amplitude, rad; first steering direction (+1 left). */
  amplitudeRad: number;
  direction: 1 | -1;
  /** The first peak of the yaw rate after the steering changes sign, rad/s (signed). */
  peakYawRadps: number;
  /** Yaw rate over that peak 1.0 s and 1.75 s after COS (S5.2.1, S5.2.2). */
  ratio1s: number;
  ratio175s: number;
  /** Lateral displacement of the CG from its initial path 1.07 s after BOS, m (unsigned, in the
   * direction of the first steer). */
  lateralM: number;
  /** S5.2.1 and S5.2.2 both met; S5.2.3 met (true below 5·A, where it is not judged). */
  yawPass: boolean;
  lateralPass: boolean;
  /** The largest |yaw rate| of the run, rad/s (a spin shows here). */
  maxYawRadps: number;
  /** The largest escActive seen, 0…1. */
  maxEscActive: number;
}

/**
 * Runs a sine with dwell of front wheel amplitude `amplitudeRad` on `cfg` (as given: switch
 * the aids in its params) and judges it. `factor` is the amplitude over A (S5.2.3 applies from
 * 5). The car starts straight at 80 km/h heading along +x, throttle released, on its automatic.
 */
export function runSineWithDwell(
  cfg: CarConfig,
  amplitudeRad: number,
  direction: 1 | -1,
  factor: number,
  dt = 0.001,
): SineWithDwellResult {
  const maxAngle = cfg.params.steering.maxAngleRad;
  const s: CarState = createState(cfg, { speedMps: SWD_SPEED_MPS, gear: coastingGear(cfg) });
  const c: Controls = { throttle: 0, brake: 0, steer: 0, handbrake: 0 };
  const n = Math.round(SWD_RUN_S / dt);
  const signChange = 1 / (2 * SWD_FREQUENCY_HZ);
  // The steps at which the criteria are read: the nearest to 1.07 s after BOS, and to 1.0 s and
  // 1.75 s after COS (by index, so that no dt can step over them).
  const iLateral = Math.round(SWD_LATERAL_TIME_S / dt);
  const i1 = Math.round((SWD_STEER_END_S + 1) / dt);
  // Stryker disable next-line MethodExpression: SWD_RUN_S is SWD_STEER_END_S + 1.75, so both arguments are the same number n and max gives n too.
  const i175 = Math.min(n, Math.round((SWD_STEER_END_S + 1.75) / dt));
  let peak = 0;
  let peakFound = false;
  let prev = 0;
  let r1 = NaN;
  let r175 = NaN;
  let lateral = NaN;
  let maxYaw = 0;
  let maxEsc = 0;
  for (let i = 1; i <= n; i++) {
    const t = i * dt;
    c.steer = sineWithDwellSteer(t, amplitudeRad, direction) / maxAngle;
    step(s, c, cfg, dt);
    const yr = s.yawRateRadps;
    // Stryker disable next-line EqualityOperator: at equality `>=` assigns the value already held; `<=` is killed.
    if (Math.abs(yr) > maxYaw) maxYaw = Math.abs(yr);
    // Stryker disable next-line EqualityOperator: at equality `>=` assigns the value already held; `<=` is killed.
    if (s.escActive > maxEsc) maxEsc = s.escActive;
    // The first local peak after the steering changes sign: the yaw rate against the first
    // direction, where its magnitude stops growing (searched from the sign change on).
    if (!peakFound && t > signChange) {
      const v = -direction * yr;
      // Stryker disable next-line EqualityOperator: at v = peak `>=` assigns the value already held, and the else it skips does nothing then (peak is the largest v so far, so prev ≤ peak = v and v < prev is false); `<=` is killed.
      if (v > peak) peak = v;
      else if (v < prev && peak > 0) peakFound = true;
      if (t > SWD_STEER_END_S) peakFound = true;
      prev = v;
    }
    if (i === iLateral) lateral = direction * s.yM;
    if (i === i1) r1 = -direction * yr;
    // Stryker disable next-line ConditionalExpression: i175 is n (see above), so assigning at every step (`true`) leaves the last step's value, the same; `false` is killed.
    if (i === i175) r175 = -direction * yr;
  }
  const ratio1s = r1 / peak;
  const ratio175s = r175 / peak;
  return {
    amplitudeRad,
    direction,
    peakYawRadps: -direction * peak,
    ratio1s,
    ratio175s,
    lateralM: lateral,
    yawPass: ratio1s <= SWD_YAW_RATIO_1S && ratio175s <= SWD_YAW_RATIO_175S,
    lateralPass: factor < SWD_LATERAL_FROM_FACTOR || lateral >= SWD_LATERAL_M,
    maxYawRadps: maxYaw,
    maxEscActive: maxEsc,
  };
}
