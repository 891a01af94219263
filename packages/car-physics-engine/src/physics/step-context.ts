/**
 * The working record of one step: every number that one stage of `step()` hands to a later
 * one (Box2D's solver context). One instance lives in step.ts and is reused for every step and
 * every car, so nothing is allocated; each stage reads what it needs from it and writes what
 * it computes. Numbers pass through its fields rather than as call arguments, which would be
 * boxed on the heap where a call is not inlined.
 */
import { WHEEL_COUNT } from './config';
import { type EngineEval, createEngineEval } from './engine';
import { NO_GEAR_REQUEST } from './state';

export interface StepContext {
  /** Time step, s. */
  dt: number;
  /** Controls as applied (clamped): pedals 0…1, front wheel angle δ (rad) and its cos, sin. */
  throttle: number;
  brake: number;
  handbrake: number;
  delta: number;
  /** The driver's gear selection of this step, or NO_GEAR_REQUEST (gearbox.ts). */
  gearRequest: number;
  cosD: number;
  sinD: number;
  /** Switches of the model for this step. */
  dynamic: boolean;
  blend: boolean;
  mfTyre: boolean;
  /** The MF tyre's relaxation length, m (0: off), and whether it is on. */
  sigma: number;
  relax: boolean;
  /**
   * The features beyond the lecture that have code of their own in the step, each read from
   * here as one flag (bench/feature-cost.ts times the step with each flag's code taken out):
   * a driver's aid on (with slip-ratio wheels), a locked or limited-slip axle differential, a
   * locked or limited-slip centre differential (all-wheel drive), an engine that spins on its
   * own behind a clutch (clutch.ts engineSpins).
   */
  aids: boolean;
  axleDiff: boolean;
  centreDiff: boolean;
  spinning: boolean;
  /** Body velocity at the start of the step, turned by r·dt: forward, left (m/s), yaw (rad/s). */
  vx: number;
  vy: number;
  yr: number;
  /** The fastest contact patch's speed over the ground, squared, m²/s². */
  patchSq: number;
  /** Slip angles of the axles (rad), their velocities across the wheels and the front's along. */
  alphaF: number;
  alphaR: number;
  frontLat: number;
  rearLat: number;
  frontAlong: number;
  denomF: number;
  denomR: number;
  /** The blend's dynamic share, 0…1 (1 outside the blend). */
  share: number;
  /**
   * The lecture's drive (torques.ts): the engine's torque at the rpm the driven wheels impose,
   * its in/out record (crank rpm, the rpm looked up on the curve, the curve's torque there and
   * the crankshaft torque). Not written with a spinning engine (clutch.ts has its own).
   */
  engine: EngineEval;
  /** Drive torque at the driven wheels in total, N·m; a body brake force, N. */
  wheelTorque: number;
  bodyBrakeN: number;
  /** Axle lateral damper coefficients of the body solve, N per m/s, and ∂α/∂v_across, s/m. */
  kf: number;
  kr: number;
  daF: number;
  daR: number;
  /** Drag along and across the body and rolling resistance, N. */
  dragX: number;
  dragY: number;
  rolling: number;
  /** The blend's kinematic pull: axle damper coefficients, N per m/s, and the axles' errors. */
  pullF: number;
  pullR: number;
  errF: number;
  errR: number;
  /** The body solve's velocity change over the step. */
  dvx: number;
  dvy: number;
  dyr: number;

  // Per wheel (FL, FR, RL, RR).
  /** Contact-patch speed along the wheel's heading, m/s. */
  groundSpeed: Float64Array;
  /** Contact-patch speed across the wheel's heading (its own, not the axle centre's), m/s. */
  patchLat: Float64Array;
  /**
   * The lecture tyre past its peak (slide.ts slideDemands): 1 where the wheel's lateral demand
   * is blended towards its sliding direction, and the blended demand over the axle's, ≥ 0, by
   * which its lateral stiffness C_a·W/max(1, |s|) is scaled (stageLateral).
   */
  slideOn: Float64Array;
  slideRatio: Float64Array;
  /** The lecture tyre's lateral demand s_y (fraction of μ·W). */
  lateralDemand: Float64Array;
  /** Drive and brake torque, N·m. */
  driveNm: Float64Array;
  brakeNm: Float64Array;
  /** Lateral secant stiffness K, N/rad (F_y = −K·α). */
  latK: Float64Array;
  /** The body's longitudinal stiffness through each wheel, N per m/s, and ∂ω/∂v_ground, 1/m. */
  longC: Float64Array;
  wheelResp: Float64Array;
  /** Each wheel's yaw lever for its longitudinal force, x·sin δ − y·cos δ, m. */
  ex2: Float64Array;
  /** The tyre force and its stiffness were the wheel held at ω = 0. */
  restForce: Float64Array;
  restSlope: Float64Array;
  /** Friction limit μ·W or μ(F_z)·F_z, N. */
  frictionN: Float64Array;
  /** MF tyre: lateral secant G_y, N/rad; the transient slip's update q' = qc + gain·u'. */
  latSecant: Float64Array;
  relaxQc: Float64Array;
  relaxGain: Float64Array;
  /** Each wheel's spin at the start of the step, rad/s. */
  omega0: Float64Array;
  /**
   * Each wheel's tyre as a function of its spin, for an axle solved as one (differential.ts):
   * lecture tyre s_x = aSlip·(ω·r − v), F = fmaxN·f(s_x, sySlip); MF tyre
   * F = clamp(mfFc + mfK·(ω·r − v), ±mfCap).
   */
  aSlip: Float64Array;
  fmaxN: Float64Array;
  sySlip: Float64Array;
  mfK: Float64Array;
  mfFc: Float64Array;
  mfCap: Float64Array;
  /**
   * Per driven axle [front, rear]: 1 when its differential holds both wheels together this
   * step (a locked axle, or a limited-slip one within its torque bound), and the pair's
   * 2·I_w/dt + r²·(k_1 + k_2), the denominator of its spin's response.
   */
  pairOn: Float64Array;
  pairDen: Float64Array;
  /**
   * Each wheel's 1/(I/dt + r²·k) from its own solve (wheels.ts), s/(kg·m²): its spin's response
   * to a torque, 0 for a wheel its brake holds (and for both wheels of an axle solved as one).
   */
  spinInvDen: Float64Array;
  /**
   * A locked or limited-slip centre differential that holds both axles together this step
   * (centre-differential.ts), and per wheel its coefficients there: the force's response q_k
   * (N per N·m) and the spin's p_k (rad/s per N·m) to the torque moved to the front (both
   * signed: + at the front, − at the rear); centreGain = 1/(α_F + α_R), N·m per rad/s.
   */
  centreHeld: boolean;
  centreQ: Float64Array;
  centreP: Float64Array;
  centreGain: number;
  /** Each wheel's change of ground speed over the step (the body solve's), m/s. */
  dvWheel: Float64Array;
  /**
   * Each wheel's spin (rad/s) and longitudinal tyre force (N) as the wheel solve and the body
   * solve left them, before the end-of-step response (stageEndForces): what the equation
   * inspector shows the end values to be computed from.
   */
  omegaSolve: Float64Array;
  forceSolve: Float64Array;
  /**
   * Each wheel's spin inertia in this step's wheel solve, kg·m²: I_w, plus its share of the
   * engine's reflected inertia while the clutch holds (clutch.ts); the wheels' start spins in
   * x.omega0 then include the engine's momentum.
   */
  wheelInertia: Float64Array;
  /** The engine has inertia this step (engine drive, slip wheels, engine.inertiaKgM2 > 0). */
  clutchOn: boolean;
  /**
   * The slip angle's relaxation per axle: q_c and gain g (s/m) of the front [0, 1] and the rear
   * [2, 3], and each axle's low-speed carcass damping, N per m/s [4, 5].
   */
  latRelax: Float64Array;
}

/** A fresh context (allocates: once per module). */
export function createStepContext(): StepContext {
  const wheels = () => new Float64Array(WHEEL_COUNT);
  return {
    dt: 0.001,
    throttle: 0,
    brake: 0,
    handbrake: 0,
    delta: 0,
    gearRequest: NO_GEAR_REQUEST,
    cosD: 1,
    sinD: 0,
    dynamic: true,
    blend: false,
    mfTyre: false,
    sigma: 0,
    relax: false,
    aids: false,
    axleDiff: false,
    centreDiff: false,
    spinning: false,
    vx: 0,
    vy: 0,
    yr: 0,
    patchSq: 0,
    alphaF: 0,
    alphaR: 0,
    frontLat: 0,
    rearLat: 0,
    frontAlong: 0,
    denomF: 1,
    denomR: 1,
    share: 1,
    engine: createEngineEval(),
    wheelTorque: 0,
    bodyBrakeN: 0,
    kf: 0,
    kr: 0,
    daF: 0,
    daR: 0,
    dragX: 0,
    dragY: 0,
    rolling: 0,
    pullF: 0,
    pullR: 0,
    errF: 0,
    errR: 0,
    dvx: 0,
    dvy: 0,
    dyr: 0,
    groundSpeed: wheels(),
    patchLat: wheels(),
    slideOn: wheels(),
    slideRatio: wheels(),
    lateralDemand: wheels(),
    driveNm: wheels(),
    brakeNm: wheels(),
    latK: wheels(),
    longC: wheels(),
    wheelResp: wheels(),
    ex2: wheels(),
    restForce: wheels(),
    restSlope: wheels(),
    frictionN: wheels(),
    latSecant: wheels(),
    relaxQc: wheels(),
    relaxGain: wheels(),
    latRelax: new Float64Array(6),
    omega0: wheels(),
    aSlip: wheels(),
    fmaxN: wheels(),
    sySlip: wheels(),
    mfK: wheels(),
    mfFc: wheels(),
    mfCap: wheels(),
    pairOn: new Float64Array(2),
    pairDen: new Float64Array(2),
    spinInvDen: wheels(),
    centreHeld: false,
    centreQ: wheels(),
    centreP: wheels(),
    centreGain: 0,
    dvWheel: wheels(),
    omegaSolve: wheels(),
    forceSolve: wheels(),
    wheelInertia: wheels(),
    clutchOn: false,
  };
}
