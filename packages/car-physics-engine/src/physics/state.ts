/**
 * The car's state (what the step integrates) and its outputs (what the step computed last,
 * for telemetry), plus the driver's controls.
 *
 * Coordinates (docs/model.md): world x east, y north, heading counter-clockwise from +x; body x
 * forward, y left; positive steer turns left; positive yaw rate is counter-clockwise.
 */
import { type CarConfig, WHEEL_COUNT } from './config';

/** The driver's inputs for one step. Values outside their ranges are clamped by the step. */
export interface Controls {
  /** Throttle pedal, 0…1. */
  throttle: number;
  /** Brake pedal, 0…1. */
  brake: number;
  /** Steering, −1…1 (× steering.maxAngleRad; + is left). */
  steer: number;
  /** Handbrake, 0…1. */
  handbrake: number;
  /**
   * A gear the driver selects (−1 R, 0 N, 1…n; clamped to the gearbox), or NO_GEAR_REQUEST
   * (or absent) for none. The step applies it at its end, after the automatic (gearbox.ts,
   * the one writer of the gear). A request is for one step: whoever sets it clears it after
   * that step (packages/car-physics-engine/src/sim/runner.ts, the App).
   */
  gearRequest?: number;
}

/** `Controls.gearRequest` when the driver selects no gear this step. */
export const NO_GEAR_REQUEST = -1000;

/** Controls with everything released. */
export function neutralControls(): Controls {
  return { throttle: 0, brake: 0, steer: 0, handbrake: 0, gearRequest: NO_GEAR_REQUEST };
}

/**
 * One car's state: what the step integrates (time, pose, velocities, wheel spins, gear, the
 * tyres' transient slips, the engine's spin), one input the step reads (the surface under each
 * wheel), and what the last step computed, for telemetry and drawing (loads, slips, forces,
 * torques, the aids' activity). Created by create-state.ts createState; `step` advances it in
 * place and allocates nothing; snapshot.ts saves and restores it bit for bit.
 */
export interface CarState {
  /** Simulated time, s. */
  timeS: number;
  /** World position of the centre of gravity: x (east), m. */
  xM: number;
  /** World position of the centre of gravity: y (north), m. */
  yM: number;
  /** Heading, rad, counter-clockwise from world +x (not wrapped, so it is continuous). */
  headingRad: number;
  /** Body-frame velocity of the CG, m/s: forward (body x; negative going backwards). */
  vLongMps: number;
  /** Body-frame velocity of the CG, m/s: left (body y); 0 in the kinematic lateral model. */
  vLatMps: number;
  /** Yaw rate, rad/s, counter-clockwise positive. */
  yawRateRadps: number;
  /** Spin of each wheel (FL, FR, RL, RR), rad/s, positive rolling forward. */
  wheelOmegaRadps: Float64Array;
  /** Selected gear: −1 reverse, 0 neutral, 1…n forward. */
  gear: number;
  /** Time left before the automatic may shift again, s. */
  shiftHoldS: number;
  /**
   * Magic Formula tyre with a relaxation length (tyres.relaxationLengthM > 0): the transient slip
   * ratio q of each wheel, which lags the slip (ω·r − v)/|v| over the relaxation length (0 when
   * the lag is off). Written by body-solve.ts stageEndForces at the end of each step, read by
   * the wheel solve at the next (magic-formula.ts mfWheel).
   */
  relaxedSlipRatio: Float64Array;
  /**
   * The tangent of the transient slip angle, q = tan α', of the front [0] and rear [1] axle
   * (Magic Formula tyre with tyres.relaxationLengthM > 0; 0 when the lag is off). Written by
   * body-solve.ts stageIntegrate at the end of each step, read by slip-angles.ts at the next.
   */
  relaxedSlipTan: Float64Array;
  /**
   * The surface under each wheel (FL, FR, RL, RR): a factor on tyres.frictionCoefficient,
   * MIN_WHEEL_GRIP…2 (1: the road the setup describes; grass, ice or a puddle less). An input
   * the step reads and never writes (a game sets it, e.g. through the engine package's
   * setWheelGrip, which clamps it to that range).
   */
  wheelGrip: Float64Array;
  /** Body-frame CG acceleration of the last step, forward, m/s² (dvLong/dt − vLat·r). */
  accelLongMps2: number;
  /**
   * Body-frame CG acceleration of the last step, to the left, m/s² (dvLat/dt + vLong·r; v·r in
   * the kinematic model). With accelLongMps2 it gives the next step's weight transfer (loads.ts).
   */
  accelLatMps2: number;

  // Engine with inertia and the clutch (clutch.ts; engine.inertiaKgM2 > 0, beyond the lecture).
  /** The engine's own speed, rad/s (≥ idle); without inertia it follows the wheels (engineRpm). */
  engineOmegaRadps: number;
  /** Time left of the clutch's closing after a shift, s (0: closed; gearbox.shiftTimeS at a shift). */
  clutchShiftS: number;
  /** Output: engine rpm − gearbox input rpm (x_g·x_d × the driven wheels' spin), rpm; 0 locked. */
  clutchSlipRpm: number;

  /**
   * Driver aids (aids.ts): how much ABS acts this step, 0…1: the largest share of a wheel's
   * service brake it took off (abs.ts). 0 with the aid off.
   */
  absActive: number;
  /**
   * How much traction control acts this step, 0…1: the share of the drive torque it trimmed, or
   * of a wheel's drive it braked away, whichever is larger (tcs.ts). 0 with the aid off.
   */
  tcsActive: number;
  /**
   * How much stability control acts this step, 0…1: its single-wheel brake torque over that
   * wheel's grip r·μ·W (esc.ts). 0 with the aid off.
   */
  escActive: number;

  // Outputs of the last step (for telemetry and drawing).
  /** Engine speed, rpm (at least idle). */
  engineRpm: number;
  /** Front wheel angle δ, rad. */
  steerAngleRad: number;
  /** Throttle as applied (Controls.throttle clamped, NaN as 0), 0…1. */
  throttle: number;
  /** Brake pedal as applied (Controls.brake clamped, NaN as 0), 0…1. */
  brake: number;
  /** Handbrake as applied (Controls.handbrake clamped, NaN as 0), 0…1. */
  handbrake: number;
  /** Vertical load on each wheel, N. */
  wheelLoadN: Float64Array;
  /** Slip ratio of each wheel, (ω·r − v)/max(|v|, floor); 0 in the rolling-wheel model. */
  slipRatio: Float64Array;
  /** Slip angle of the front axle at the end of the step, rad (0 in the kinematic model). */
  slipAngleFrontRad: number;
  /** Slip angle of the rear axle at the end of the step, rad (0 in the kinematic model). */
  slipAngleRearRad: number;
  /**
   * Tyre force of each wheel in its own frame, along its heading (+ forward), N, at the end of
   * the step. The stages pass it in the working record (step-context.ts forceLong); step.ts
   * writes it here at the end and takes it back at the next step's start.
   */
  tyreForceLongN: Float64Array;
  /**
   * Tyre force of each wheel in its own frame, across it to its left, N (F_y = −K·α; 0 in the
   * kinematic model), at the end of the step (the stages pass it in step-context.ts forceLat).
   */
  tyreForceLatN: Float64Array;
  /** Combined tyre demand of each wheel as a fraction of μ·W (> 1: sliding). */
  gripDemand: Float64Array;
  /** Brake torque at each wheel after the aids, N·m (≥ 0; it opposes the spin). */
  brakeTorqueNm: Float64Array;
  /**
   * Drive torque at each wheel after the aids and the differentials, N·m (+ drives forward;
   * negative in reverse or with the engine braking).
   */
  driveTorqueNm: Float64Array;
  /** Total drive force at the contact patches before the grip limit, N. */
  driveForceN: number;
  /** Aerodynamic drag along the body x axis, N: −C_drag·v_long·|v| (0 with model.drag off). */
  dragForceN: number;
  /** Rolling resistance along the body x axis, N: −C_rr·v_long (0 with it off in the model). */
  rollingForceN: number;
}

/**
 * The least surface factor (state.wheelGrip): a tyre with no friction at all would leave its
 * demands (force over μ·W) undefined; 0.001 of the road's friction is ice far beyond any real one.
 */
export const MIN_WHEEL_GRIP = 0.001;

/** Where and how a car starts. */
export interface InitialState {
  /** Forward speed, m/s (negative: rolling backwards); wheels spin to match. */
  speedMps: number;
  /** Gear: −1 reverse, 0 neutral, 1…n forward (createState truncates and clamps it to the gearbox). */
  gear: number;
  /** World position of the centre of gravity, x (east), m. */
  xM: number;
  /** World position of the centre of gravity, y (north), m. */
  yM: number;
  /** Heading, rad, counter-clockwise from world +x. */
  headingRad: number;
}

/** A car at rest at the origin heading east in first gear. */
export const DEFAULT_INITIAL: Readonly<InitialState> = {
  speedMps: 0,
  gear: 1,
  xM: 0,
  yM: 0,
  headingRad: 0,
};

/** Static axle loads: W_f = (c/L)·W, W_r = (b/L)·W (lecture eq. 7–8), split evenly left/right. */
export function writeStaticLoads(cfg: CarConfig, out: Float64Array): void {
  const { cgToFrontAxleM: b, cgToRearAxleM: c } = cfg.params.chassis;
  const front = (cfg.weightN * c) / cfg.wheelbaseM;
  const rear = (cfg.weightN * b) / cfg.wheelbaseM;
  out[0] = out[1] = front / 2;
  out[2] = out[3] = rear / 2;
}

/**
 * Copies every field of `src` into `dst` in place (typed arrays element-wise), so that holders
 * of `dst` and of its arrays keep valid references (a reset that keeps the same object).
 */
export function copyState(dst: CarState, src: CarState): void {
  const d = dst as unknown as Record<string, unknown>;
  const s = src as unknown as Record<string, unknown>;
  for (const key of Object.keys(s)) {
    const v = s[key];
    if (v instanceof Float64Array) (d[key] as Float64Array).set(v);
    else d[key] = v;
  }
}

/**
 * Kinetic energy of the car, J: translation ½·m·|v|², yaw ½·I_z·r², and, in the slip-wheel
 * model, the wheels' spin ½·I_w·Σω² and an engine with inertia's ½·I_e·ω_e² (in the rolling
 * model the wheels' and the engine's inertia play no part).
 */
export function kineticEnergyJ(s: CarState, cfg: CarConfig): number {
  const p = cfg.params;
  const v2 = s.vLongMps * s.vLongMps + s.vLatMps * s.vLatMps;
  let e =
    0.5 * p.chassis.massKg * v2 +
    0.5 * p.chassis.yawInertiaKgM2 * (s.yawRateRadps * s.yawRateRadps);
  if (p.model.wheels === 'slip') {
    for (let k = 0; k < WHEEL_COUNT; k++) {
      const w = s.wheelOmegaRadps[k]!;
      e += 0.5 * cfg.wheelInertiaKgM2 * (w * w);
    }
    // The engine with inertia (clutch.ts): ½·I_e·ω_e².
    const ie = p.engine.inertiaKgM2;
    // Stryker disable next-line EqualityOperator,ConditionalExpression: at ie = 0 the term ½·0·ω_e² adds 0, so `ie >= 0` or no test of ie gives the same energy
    if (ie > 0 && p.model.drive === 'engine')
      e += 0.5 * ie * (s.engineOmegaRadps * s.engineOmegaRadps);
  }
  return e;
}
