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

/**
 * The working record of one step (see the module's comment): the numbers one stage of `step()`
 * hands to a later one, and lastStepContext() shows to the equation inspector. Each field says
 * what it is, its unit, and which stage writes it and which read it; stages are named by module
 * and function (slip-angles.ts stageSlipAngles, …), in the order step.ts lists them.
 */
export interface StepContext {
  /** Time step, s. */
  dt: number;
  /**
   * Throttle as applied, 0…1 (Controls.throttle clamped, NaN as 0). Written by step(); read by
   * torques.ts and clutch.ts (the drive torque).
   */
  throttle: number;
  /**
   * Brake pedal as applied, 0…1 (Controls.brake clamped, NaN as 0). Written by step(); read by
   * torques.ts stageBrakes (the service brake torques, or the body brake force) and body-solve.ts
   * stageBodySolve (with no brake at all no wheel can need holding, and the solve takes one pass).
   */
  brake: number;
  /**
   * Handbrake as applied, 0…1 (Controls.handbrake clamped, NaN as 0). Written by step(); read by
   * torques.ts stageBrakes (brakes.handbrakeTorqueNm on the rear wheels), abs.ts stageAbs (the
   * handbrake's share, which ABS leaves on) and body-solve.ts stageBodySolve (as `brake`).
   */
  handbrake: number;
  /**
   * Front wheel angle δ, rad: Controls.steer clamped to −1…1 × steering.maxAngleRad (+ is left).
   * Written by step(); read by esc.ts (the yaw-rate reference), and through cosD, sinD by the
   * stages that turn forces and velocities into the front wheels' frame.
   */
  delta: number;
  /** The driver's gear selection of this step, or NO_GEAR_REQUEST (gearbox.ts). */
  gearRequest: number;
  /**
   * cos δ of `delta` (rotation.ts trig, kept while the steering holds still). Written by step();
   * read by slip-angles.ts (the patches' speeds and the front slip angle) and body-solve.ts (the
   * front wheels' force directions e_k and the end-of-step ground speeds).
   */
  cosD: number;
  /**
   * sin δ of `delta`, as cosD. Written by step(); read by slip-angles.ts, lateral.ts
   * stageBlendPull (the kinematic yaw rate v·sin δ / L) and body-solve.ts (as cosD; the kinematic
   * yaw rate in stageIntegrate).
   */
  sinD: number;
  /** Switches of the model for this step. */
  dynamic: boolean;
  /**
   * The "blend" lateral model is on (model.lateral): the kinematic turn at low speed blended
   * into the dynamic one by the share below. Written by step(); read by slip-angles.ts
   * stageSlipAngles (the share) and lateral.ts stageBlendPull (the kinematic pull).
   */
  blend: boolean;
  /**
   * The Magic Formula tyre is on (model.tyre "magicFormula"), else the lecture tyre. Written by
   * step(); read by loads.ts writeFrictionLimits (μ(F_z)·F_z), wheels.ts and differential.ts (which
   * tyre each wheel's solve uses), lateral.ts (the secant G_y or C_a·W), and the aids (abs.ts,
   * tcs.ts, slip-target.ts: the peak slip and the tyre force at a target slip).
   */
  mfTyre: boolean;
  /** The MF tyre's relaxation length, m (0: off), and whether it is on. */
  sigma: number;
  /**
   * The MF tyre's relaxation is on (sigma > 0): slips lag over the relaxation length. Written by
   * step(); read by slip-angles.ts (the transient slip angles), wheels.ts and differential.ts (the
   * tyre's tangent for the body solve: an affine force), lateral.ts (the carcass damping and the
   * dampers' coefficients), and body-solve.ts (the held wheel's tangent, the end-of-step update of
   * state.relaxedSlipRatio and state.relaxedSlipTan).
   */
  relax: boolean;
  /**
   * The features beyond the lecture that have code of their own in the step, each read from
   * here as one flag (bench/feature-cost.ts times the step with each flag's code taken out):
   * a driver's aid on (with slip-ratio wheels), a locked or limited-slip axle differential, a
   * locked or limited-slip centre differential (all-wheel drive), an engine that spins on its
   * own behind a clutch (clutch.ts engineSpins).
   */
  aids: boolean;
  /**
   * A locked or limited-slip axle differential (drivetrain.differential not "open"). Written by
   * step(); read by wheels.ts solveAll and solveAxleWheels, which then solve each driven axle as
   * one (differential.ts solveAxle).
   */
  axleDiff: boolean;
  /**
   * A locked or limited-slip centre differential on an all-wheel-drive car (drivetrain.layout
   * "awd", centreDifferential not "open"). Written by step(); read by wheels.ts solveAll, which
   * then solves the wheels through centre-differential.ts solveCentre.
   */
  centreDiff: boolean;
  /**
   * An engine with inertia behind a clutch (engine.inertiaKgM2 > 0, model.drive "engine",
   * model.wheels "slip"). Written by step(); read by torques.ts stageTorques, which then takes the
   * drive from clutch.ts stageEngineDrive instead of the lecture's.
   */
  spinning: boolean;
  /** Body velocity at the start of the step, turned by r·dt: forward, left (m/s), yaw (rad/s). */
  vx: number;
  /**
   * The body's lateral velocity (left), m/s, at the start of the step turned by r·dt (step.ts:
   * the ω×v term applied as an exact rotation). Written by step(); read by slip-angles.ts (the
   * patches' speeds, the slip angles), lateral.ts (drag across the body, the blend's axle errors)
   * and body-solve.ts stageIntegrate (the new lateral velocity vy + dvy).
   */
  vy: number;
  /**
   * The yaw rate at the start of the step, rad/s (counter-clockwise positive; not turned).
   * Written by step(); read by slip-angles.ts, lateral.ts stageBlendPull (the error against the
   * kinematic yaw rate), esc.ts (the error against its reference) and body-solve.ts stageIntegrate
   * (the new yaw rate yr + dyr).
   */
  yr: number;
  /** The fastest contact patch's speed over the ground, squared, m²/s². */
  patchSq: number;
  /** Slip angles of the axles (rad), their velocities across the wheels and the front's along. */
  alphaF: number;
  /**
   * The rear axle's slip angle α_r, rad: atan2(v_lat − ω·c, max(|v_long|, floor)) (erratum 5),
   * or the transient angle atan(q) with relaxation; 0 in the kinematic model. Written by
   * slip-angles.ts stageSlipAngles; read by lateral.ts (F_y = −K·α), wheels.ts and slip-target.ts
   * (the MF tyre's combined slip), and body-solve.ts stageIntegrate (the end-of-step α_r).
   */
  alphaR: number;
  /**
   * The front axle centre's velocity across the front wheels, m/s: −v_x·sin δ + (v_y + ω·b)·cos δ
   * (0 in the kinematic model). Written by slip-angles.ts stageSlipAngles; read by lateral.ts
   * stageLateral (the carcass damping and the damper coefficient α_f/v_across) and body-solve.ts
   * stageIntegrate (α_f at the end of the step).
   */
  frontLat: number;
  /**
   * The rear axle centre's velocity across the rear wheels, m/s: v_y − ω·c (0 in the kinematic
   * model). Written by slip-angles.ts stageSlipAngles; read by lateral.ts stageLateral and
   * body-solve.ts stageIntegrate, as frontLat.
   */
  rearLat: number;
  /**
   * The front axle centre's velocity along the front wheels, m/s. Declared and initialised to 0
   * in createStepContext; no stage of the step writes or reads it.
   */
  frontAlong: number;
  /**
   * The front slip angle's denominator, max(|v along the front wheels|, tyres.slipSpeedFloorMps),
   * m/s (≥ the floor; the floor in the kinematic model). Written by slip-angles.ts
   * stageSlipAngles; read by lateral.ts stageLateral (the damper coefficient ∂α/∂v_across = 1/D
   * where the velocity across is 0).
   */
  denomF: number;
  /**
   * The rear slip angle's denominator, max(|v_long|, tyres.slipSpeedFloorMps), m/s (≥ the floor).
   * Written by slip-angles.ts stageSlipAngles; read by lateral.ts stageLateral, as denomF.
   */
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
  /**
   * The brakes as one force on the body, N (≥ 0; Coulomb friction against the forward speed,
   * erratum 10): brake × brakes.constantForceN with model.brakes "constantForce", else 0; the
   * rolling-wheel model adds each wheel's brake torque / r, limited by its μ·W. Written by
   * torques.ts stageBrakes and wheels.ts rollingWheels; read by body-solve.ts stageIntegrate.
   */
  bodyBrakeN: number;
  /** Axle lateral damper coefficients of the body solve, N per m/s, and ∂α/∂v_across, s/m. */
  kf: number;
  /**
   * The rear axle's lateral damper coefficient for the body solve, N per m/s (≥ 0): the sum of
   * its wheels' K times daR, plus its carcass damping with relaxation. Written by lateral.ts
   * stageLateral; read by body-solve.ts stageBodySolve (the stiffness S).
   */
  kr: number;
  /**
   * ∂α_f/∂v_across for the front axle, s/m: the secant α_f/v_across (1/denomF where v_across is
   * 0), or with relaxation (α'/q)·g. Written by lateral.ts stageLateral; read by body-solve.ts
   * stageIntegrate (the front slip angle at the end of the step).
   */
  daF: number;
  /**
   * ∂α_r/∂v_across for the rear axle, s/m, as daF. Written by lateral.ts stageLateral; read by
   * body-solve.ts stageIntegrate.
   */
  daR: number;
  /** Drag along and across the body and rolling resistance, N. */
  dragX: number;
  /**
   * Aerodynamic drag across the body, N: −C_drag·v_y·|v| (0 with model.drag off). Written by
   * lateral.ts stageResistance; read by body-solve.ts stageBodySolve (the lateral force).
   */
  dragY: number;
  /**
   * Rolling resistance along the body, N: −C_rr·v_x (0 with model.rollingResistance off).
   * Written by lateral.ts stageResistance; read by body-solve.ts stageBodySolve and by step()
   * into state.rollingForceN.
   */
  rolling: number;
  /** The blend's kinematic pull: axle damper coefficients, N per m/s, and the axles' errors. */
  pullF: number;
  /**
   * The blend's kinematic pull at the rear axle, N per m/s (≥ 0): k_r = (1 − share)·m·b/(L·τ),
   * cut to the friction the rear tyres have left over |errR|; 0 outside the blend or at its full
   * dynamic share. Written by
   * lateral.ts stageBlendPull; read by body-solve.ts stageBodySolve.
   */
  pullR: number;
  /**
   * The front axle's error against the kinematic turn, m/s: e_f = v_lat + b·(r − v·sin δ / L);
   * 0 outside the blend or at its full dynamic share. Written by lateral.ts stageBlendPull; read by body-solve.ts
   * stageBodySolve (the pull's force −pullF·errF).
   */
  errF: number;
  /**
   * The rear axle's error against the kinematic turn, m/s: e_r = v_lat − c·(r − v·sin δ / L);
   * 0 outside the blend or at its full dynamic share. Written by lateral.ts stageBlendPull; read by body-solve.ts
   * stageBodySolve (the pull's force −pullR·errR).
   */
  errR: number;
  /** The body solve's velocity change over the step. */
  dvx: number;
  /**
   * The body solve's change of the lateral velocity over the step, m/s (0 in the kinematic
   * model). Written by body-solve.ts stageBodySolve; read by body-solve.ts holdCentre,
   * stageEndForces (each wheel's change of ground speed) and stageIntegrate (the new v_lat).
   */
  dvy: number;
  /**
   * The body solve's change of the yaw rate over the step, rad/s (0 in the kinematic model).
   * Written and read as dvy.
   */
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
  /**
   * Per wheel: the blended lateral demand over the unblended one, s_y'/s_y (≥ 0), where slideOn
   * is 1; stale elsewhere (read only where slideOn is 1). Written by slide-demands.ts
   * slideDemands; read by lateral.ts stageLateral (it scales the wheel's lateral stiffness).
   */
  slideRatio: Float64Array;
  /** The lecture tyre's lateral demand s_y (fraction of μ·W). */
  lateralDemand: Float64Array;
  /** Drive and brake torque, N·m. */
  driveNm: Float64Array;
  /**
   * Per wheel: the brake torque, N·m (≥ 0; it opposes the spin and never reverses it): the
   * service brake split by brakes.frontBias plus half the handbrake on each rear wheel. Written
   * by torques.ts stageBrakes; raised by tcs.ts (a driven wheel that spins alone), lowered by
   * abs.ts and raised by esc.ts (single-wheel braking);
   * read by the wheel solves (wheels.ts, differential.ts, centre-differential.ts), body-solve.ts
   * (which braked wheels it may hold) and by step() into state.brakeTorqueNm.
   */
  brakeNm: Float64Array;
  /** Lateral secant stiffness K, N/rad (F_y = −K·α). */
  latK: Float64Array;
  /** The body's longitudinal stiffness through each wheel, N per m/s, and ∂ω/∂v_ground, 1/m. */
  longC: Float64Array;
  /**
   * Per wheel: its spin's response to its ground speed, ∂ω/∂v_ground = r·k/(I/dt + r²·k), 1/m
   * (≥ 0); 0 for a wheel its brake holds, for both wheels of an axle solved as one, and for
   * rolling wheels. Written by wheels.ts solveWheels and rollingWheels and differential.ts
   * solveAxle; zeroed by body-solve.ts for a wheel it holds; read by body-solve.ts
   * stageBodySolve, holdCentre and stageEndForces (the end-of-step spin) and
   * centre-differential.ts solveCentre (q_k).
   */
  wheelResp: Float64Array;
  /** Each wheel's yaw lever for its longitudinal force, x·sin δ − y·cos δ, m. */
  ex2: Float64Array;
  /** The tyre force and its stiffness were the wheel held at ω = 0. */
  restForce: Float64Array;
  /**
   * Per wheel: ∂F_x/∂(ω·r) of the tyre were the wheel held at ω = 0, N per m/s. Written by
   * wheels.ts solveWheels and differential.ts solveAxle; read by body-solve.ts holdWheel (the
   * held wheel's stiffness where its ground speed is 0, or with relaxation).
   */
  restSlope: Float64Array;
  /** Friction limit μ·W or μ(F_z)·F_z, N. */
  frictionN: Float64Array;
  /** MF tyre: lateral secant G_y, N/rad; the transient slip's update q' = qc + gain·u'. */
  latSecant: Float64Array;
  /**
   * MF tyre with relaxation, per wheel: q_c = σ_e·q/den of the transient slip ratio's update
   * q' = q_c + g·u' (u' = ω'·r − v' at the end of the step; magic-formula.ts mfWheel),
   * dimensionless; 0 without relaxation. Written by wheels.ts solveWheels; read by body-solve.ts
   * stageEndForces into state.relaxedSlipRatio.
   */
  relaxQc: Float64Array;
  /**
   * MF tyre with relaxation, per wheel: g = dt/den of that update, s/m (> 0); 0 without
   * relaxation. Written by wheels.ts solveWheels; read by body-solve.ts stageEndForces.
   */
  relaxGain: Float64Array;
  /** Each wheel's spin at the start of the step, rad/s. */
  omega0: Float64Array;
  /**
   * Each wheel's tyre as a function of its spin, for an axle solved as one (differential.ts):
   * lecture tyre s_x = aSlip·(ω·r − v), F = fmaxN·f(s_x, sySlip); MF tyre
   * F = clamp(mfFc + mfK·(ω·r − v), ±mfCap).
   */
  aSlip: Float64Array;
  /**
   * Lecture tyre, per wheel: its friction limit μ_k·W, N (≥ 0; μ_k = μ·state.wheelGrip). Written
   * by wheels.ts solveWheels and lectureTyreCoefficients; read by differential.ts (tyreForce, and
   * the bracket of the axle's root).
   */
  fmaxN: Float64Array;
  /**
   * Lecture tyre, per wheel: the lateral demand s_y on the friction circle, a fraction of μ·W
   * (lateralDemand; 0 with model.frictionCircle off). Written by wheels.ts solveWheels and
   * lectureTyreCoefficients; read by differential.ts (the force and demand at the shared spin).
   */
  sySlip: Float64Array;
  /**
   * MF tyre, per wheel: the force's slope k in F = clamp(mfFc + k·u, ±mfCap), N per m/s
   * (u = ω·r − v; magic-formula.ts mfWheel: the secant G_x/d, or with relaxation G_x·g plus the
   * carcass damping). Written by wheels.ts solveWheels; read by differential.ts tyreForce.
   */
  mfK: Float64Array;
  /**
   * MF tyre, per wheel: the force's constant f_c = G_x·q_c in that law, N (the relaxed slip's
   * memory; 0 without relaxation). Written by wheels.ts solveWheels; read by differential.ts
   * tyreForce.
   */
  mfFc: Float64Array;
  /**
   * MF tyre, per wheel: the force's cap √(D² − F_y²), N (≥ 0; D with the friction circle off):
   * what the tyre can give along after its lateral force. Written by wheels.ts solveWheels; read
   * by differential.ts (tyreForce, and the bracket of the axle's root).
   */
  mfCap: Float64Array;
  /**
   * Per driven axle [front, rear]: 1 when its differential holds both wheels together this
   * step (a locked axle, or a limited-slip one within its torque bound), and the pair's
   * 2·I_w/dt + r²·(k_1 + k_2), the denominator of its spin's response.
   */
  pairOn: Float64Array;
  /**
   * Per driven axle [front, rear]: 2·I/dt + r²·(k_1 + k_2), kg·m²/s, the denominator of the held
   * pair's spin response (valid where pairOn is 1). Written by differential.ts solveAxle; read by
   * body-solve.ts (the pair's stiffness g = r²/pairDen, its end-of-step spin) and
   * centre-differential.ts solveCentre (p_k = 1/pairDen).
   */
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
  /**
   * Per wheel, while centreHeld: σ_k·q_k, the tyre force's response to the torque λ moved to the
   * front, N per N·m (+ front, − rear; centre-differential.ts module comment). Written by
   * centre-differential.ts solveCentre; read by body-solve.ts stageBodySolve (the stiffness
   * +G·u·uᵀ), holdCentre and stageEndForces (the forces' share of λ).
   */
  centreQ: Float64Array;
  /**
   * Per wheel, while centreHeld: σ_k·p_k, the spin's response to λ, rad/s per N·m (+ front,
   * − rear). Written by centre-differential.ts solveCentre; read by body-solve.ts holdCentre and
   * stageEndForces (the spins' share of λ).
   */
  centreP: Float64Array;
  /**
   * While centreHeld: G = 1/(α_F + α_R), N·m per rad/s (> 0), in λ = −G·Σ σ_k·q_k·δv_k, the
   * torque that keeps the carriers together as the body's solve changes the ground speeds. Written by centre-differential.ts solveCentre; read by body-solve.ts
   * stageBodySolve, holdCentre and stageEndForces.
   */
  centreGain: number;
  /** Each wheel's change of ground speed over the step (the body solve's), m/s. */
  dvWheel: Float64Array;
  /**
   * Each wheel's spin (rad/s) and longitudinal tyre force (N) as the wheel solve and the body
   * solve left them, before the end-of-step response (stageEndForces): what the equation
   * inspector shows the end values to be computed from.
   */
  omegaSolve: Float64Array;
  /**
   * Per wheel: the longitudinal tyre force, N, as the wheel solve and the body solve left it,
   * before the end-of-step response. Written by body-solve.ts stageEndForces (a copy of
   * state.tyreForceLongN); read by no stage, only by the equation inspector (src/inspect).
   */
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
