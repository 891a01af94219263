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
 * The clutch's work in a step (clutch.ts, with engine inertia): what stageEngineDrive (stage 3)
 * finds and the later stages use: the aids' trim (clutchBeforeWheels), the locked try's check
 * after the wheel solve (clutchAfterWheels) and the engine's new speed at the end
 * (clutchEndStep). Written only while StepContext.clutchOn.
 */
export interface ClutchWork {
  /** Signed overall ratio G = x_g·x_d of the gear (0 in neutral). */
  ratio: number;
  /** Engine speed ω_e at the start of the step, rad/s (≥ idle). */
  engine0: number;
  /** Gearbox input speed G·ω̄ at the start of the step, rad/s. */
  gearbox0: number;
  /** Engine torque τ_e at ω_e and the driver's throttle, N·m. */
  torque0: number;
  /** Its slope ∂τ_e/∂ω where it falls, N·m per rad/s (≤ 0; 0 where it rises). */
  slope: number;
  /** The aids' trim of the drive, read as a cut of the engine's torque (0…1; 1 without aids). */
  trim: number;
  /** Drive torque at the wheels written for the locked try, before the aids, N·m. */
  driveSum: number;
  /** The clutch's capacity with the shift's ramp, before its rpm factor, N·m (≥ 0). */
  capMax: number;
  /** Whether the locked try was solved (a gear, and some capacity). */
  tried: boolean;
  /** Whether the locked try held (|τ_c| within the capacity). */
  locked: boolean;
  /** The slip's sign, ±1: +1 while the engine turns faster than the gearbox input. */
  sigma: number;
  /** Slipping: the engine's speed at the end of the step, rad/s. */
  engineOut: number;
  /** The driven wheels' spins at the start of the step, rad/s (x.omega0 holds the merged ones). */
  readonly spin0: Float64Array;
  /** The clutch's own evaluation of the engine's torque curve (in and out). */
  readonly engine: EngineEval;
}

/**
 * The working record of one step (see the module's comment): the numbers one stage of `step()`
 * hands to a later one, and lastStepContext() shows to the equation inspector. Each field says
 * what it is, its unit, and which stage writes it and which read it; stages are named by module
 * and function (slip-angles.ts stageSlipAngles, …), in the order step.ts lists them.
 */
export interface StepContext {
  /**
   * Time step, s, in (0, MAX_DT_S]. Written by step(); read by every stage that integrates over it
   * (the wheel, clutch and body solves, the slip relaxation, the aids' targets, the gearbox's
   * timers).
   */
  dt: number;
  /**
   * Throttle as applied, 0…1 (Controls.throttle clamped, NaN as 0). Written by step(); read by
   * torques.ts and clutch.ts (the drive torque) and tcs.ts (which trims only a drive the driver
   * asks for).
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
  /**
   * The driver's gear selection of this step (Controls.gearRequest), or NO_GEAR_REQUEST. Written by
   * step(); read by gearbox.ts stageGearbox, which applies it at the end of the step, after the
   * automatic.
   */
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
  /**
   * The lateral model has tyre forces: model.lateral "dynamic" or "blend", not "kinematic". Written
   * by step(); read by slip-angles.ts (slip angles only then), wheels.ts (the sliding tyre's
   * blend), lateral.ts, esc.ts (off in the kinematic model) and body-solve.ts (the full 3×3 solve,
   * or the forward speed alone).
   */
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
  /**
   * The MF tyre's relaxation length (tyres.relaxationLengthM), m, ≥ 0: 0 is off, and it is always 0
   * on the lecture tyre. Written by step(); read by slip-angles.ts (the transient slip angles),
   * wheels.ts (the transient slip ratios) and slip-target.ts.
   */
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
   * A driver's aid is on (aids.abs, tcs or esc) and the wheels have slip ratios (model.wheels
   * "slip"). Written by step(); read by aids.ts stageAids, which does nothing without it. This flag
   * and the three after it are the features beyond the lecture that have code of their own in the
   * step, each read from here as one flag (bench/feature-cost.ts times the step with each flag's
   * code taken out).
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
  /**
   * The body's forward velocity at the start of the step, turned by r·dt (step.ts: the ω×v term
   * applied as an exact rotation), m/s. Written by step(); read by slip-angles.ts, lateral.ts
   * (drag, rolling resistance, the blend's kinematic yaw rate), esc.ts (its reference yaw rate and
   * speed threshold) and body-solve.ts stageIntegrate (the new forward velocity vx + dvx).
   */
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
  /**
   * The fastest contact patch's speed over the ground in any direction, squared, m²/s² (≥ 0).
   * Written by slip-angles.ts stagePatches; read by stageSlipAngles (the blend's share).
   */
  patchSq: number;
  /**
   * The front axle's slip angle α_f, rad: atan2(velocity across the front wheels, max(|velocity
   * along them|, floor)) (erratum 5), or the transient angle atan(q) with relaxation; 0 in the
   * kinematic model. Written by slip-angles.ts stageSlipAngles; read by lateral.ts (F_y = −K·α),
   * wheels.ts and slip-target.ts (the MF tyre's combined slip), and body-solve.ts stageIntegrate
   * (the end-of-step α_f).
   */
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
  /**
   * The blend's dynamic share, 0…1 (1 outside the blend): a smoothstep in the fastest patch's speed
   * over steering.blendSpeedMps. Written by slip-angles.ts stageSlipAngles; read by lateral.ts (it
   * scales the lateral stiffness; 1 − share sets the kinematic pull).
   */
  share: number;
  /**
   * The lecture's drive (torques.ts): the engine's torque at the rpm the driven wheels impose, its
   * in/out record (crank rpm, the rpm looked up on the curve, the curve's torque there and the
   * crankshaft torque). Written by torques.ts stageLectureDrive through evalEngineTorque, with
   * model.drive "engine" in a gear (not in neutral, and not with a spinning engine: clutch.ts has
   * its own); no later stage reads it (the equation inspector does).
   */
  engine: EngineEval;
  /**
   * The drive torque at the driven wheels in total, N·m (+ drives forward; negative in reverse or
   * with engine braking): τ_engine·x_g·x_d·n, or the constant force × r. Written by torques.ts
   * stageLectureDrive or clutch.ts (the engine with inertia); trimmed by tcs.ts; read by step()
   * into state.driveForceN (÷ r).
   */
  wheelTorque: number;
  /**
   * The brakes as one force on the body, N (≥ 0; Coulomb friction against the forward speed,
   * erratum 10): brake × brakes.constantForceN with model.brakes "constantForce", else 0; the
   * rolling-wheel model adds each wheel's brake torque / r, limited by its μ·W. Written by
   * torques.ts stageBrakes and wheels.ts rollingWheels; read by body-solve.ts stageIntegrate.
   */
  bodyBrakeN: number;
  /**
   * The front axle's lateral damper coefficient for the body solve, N per m/s (≥ 0): the sum of its
   * wheels' K times daF, plus its carcass damping with relaxation. Written by lateral.ts
   * stageLateral; read by body-solve.ts stageBodySolve (the stiffness S).
   */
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
  /**
   * Aerodynamic drag along the body, N: −C_drag·v_x·|v| (0 with model.drag off). Written by
   * lateral.ts stageResistance; read by body-solve.ts stageBodySolve and by step() into
   * state.dragForceN.
   */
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
  /**
   * The blend's kinematic pull at the front axle, N per m/s (≥ 0): k_f = (1 − share)·m·c/(L·τ), cut
   * to the friction the front tyres have left over |errF|; 0 outside the blend or at its full
   * dynamic share. Written by lateral.ts stageBlendPull; read by body-solve.ts stageBodySolve.
   */
  pullF: number;
  /**
   * The blend's kinematic pull at the rear axle, N per m/s (≥ 0): k_r = (1 − share)·m·b/(L·τ), cut
   * to the friction the rear tyres have left over |errR|; 0 outside the blend or at its full
   * dynamic share. Written by lateral.ts stageBlendPull; read by body-solve.ts stageBodySolve.
   */
  pullR: number;
  /**
   * The front axle's error against the kinematic turn, m/s: e_f = v_lat + b·(r − v·sin δ / L); 0
   * outside the blend or at its full dynamic share. Written by lateral.ts stageBlendPull; read by
   * body-solve.ts stageBodySolve (the pull's force −pullF·errF).
   */
  errF: number;
  /**
   * The rear axle's error against the kinematic turn, m/s: e_r = v_lat − c·(r − v·sin δ / L); 0
   * outside the blend or at its full dynamic share. Written by lateral.ts stageBlendPull; read by
   * body-solve.ts stageBodySolve (the pull's force −pullR·errR).
   */
  errR: number;
  /**
   * The body solve's change of the forward velocity over the step, m/s (the body brake's Coulomb
   * friction comes after it, in stageIntegrate). Written by body-solve.ts stageBodySolve; read by
   * body-solve.ts holdCentre, stageEndForces (each wheel's change of ground speed) and
   * stageIntegrate.
   */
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
  /**
   * Per wheel: the contact patch's speed along the wheel's heading (front wheels turned by δ), m/s.
   * Written by slip-angles.ts stagePatches; read by the wheel solves (wheels.ts, differential.ts:
   * the slip velocity ω·r − v), slide-demands.ts, the aids (abs.ts, tcs.ts, slip-target.ts) and
   * body-solve.ts (a held wheel's damper, the end-of-step slip ratio).
   */
  groundSpeed: Float64Array;
  /**
   * Per wheel: the contact patch's speed across the wheel's heading (its own, not the axle
   * centre's), m/s. Written by slip-angles.ts stagePatches; read by slide-demands.ts and wheels.ts
   * solveWheels (the sliding direction).
   */
  patchLat: Float64Array;
  /**
   * Per wheel, the lecture tyre past its peak (slide-demands.ts slideDemands): 1 where the wheel's
   * lateral demand is blended towards its sliding direction this step, else 0. Zeroed by wheels.ts
   * stageWheels, set by slideDemands; read by lateral.ts stageLateral (whether slideRatio scales
   * the wheel's lateral stiffness C_a·W/max(1, |s|)).
   */
  slideOn: Float64Array;
  /**
   * Per wheel: the blended lateral demand over the unblended one, s_y'/s_y (≥ 0), where slideOn
   * is 1; stale elsewhere (read only where slideOn is 1). Written by slide-demands.ts
   * slideDemands; read by lateral.ts stageLateral (it scales the wheel's lateral stiffness).
   */
  slideRatio: Float64Array;
  /**
   * Per wheel: the lecture tyre's lateral demand s_y = C_a·α/μ_k, a signed fraction of μ_k·W.
   * Written by slip-angles.ts stageSlipAngles; blended towards the sliding direction by
   * slide-demands.ts past the peak; read by wheels.ts and differential.ts (the friction circle),
   * slip-target.ts, and wheels.ts rollingWheels (the demand).
   */
  lateralDemand: Float64Array;
  /**
   * Per wheel: the drive torque, N·m (+ drives forward): the total's share by the differentials'
   * fixed split (config.driveShare). Written by torques.ts or clutch.ts; trimmed by tcs.ts;
   * rewritten by differential.ts (a locked or limited-slip axle's split) and centre-differential.ts
   * (the centre's); read by the wheel solves, abs.ts (the brake limit for this drive) and step()
   * into state.driveTorqueNm.
   */
  driveNm: Float64Array;
  /**
   * Per wheel: the brake torque, N·m (≥ 0; it opposes the spin and never reverses it): the
   * service brake split by brakes.frontBias plus half the handbrake on each rear wheel. Written
   * by torques.ts stageBrakes; raised by tcs.ts (a driven wheel that spins alone), lowered by
   * abs.ts and raised by esc.ts (single-wheel braking); read by the wheel solves (wheels.ts,
   * differential.ts, centre-differential.ts), body-solve.ts (which braked wheels it may hold) and
   * by step() into state.brakeTorqueNm.
   */
  brakeNm: Float64Array;
  /**
   * Per wheel: the lateral secant stiffness K, N/rad (≥ 0; F_y = −K·α), times the blend's dynamic
   * share: C_a·W/max(1, |s|) on the lecture tyre (× slideRatio past the peak), the combined-slip
   * secant G_y on the MF tyre; 0 in the kinematic model. Written by lateral.ts stageLateral; read
   * by body-solve.ts stageIntegrate (the end-of-step lateral forces).
   */
  latK: Float64Array;
  /**
   * Per wheel: the body's longitudinal stiffness through the wheel, c = −∂F_x/∂v_ground, N per
   * m/s (≥ 0, body-solve.ts): the tyre's secant k in series with the spin's response,
   * k·(I/dt)/(I/dt + r²·k), or k itself where the brake holds the wheel or its axle is solved as
   * one; 0 for rolling wheels. Written by wheels.ts solveWheels and rollingWheels, differential.ts solveAxle and
   * body-solve.ts holdWheel; read by body-solve.ts (the stiffness S, the end-of-step forces) and
   * centre-differential.ts (q_k).
   */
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
  /**
   * Per wheel: the yaw lever of its longitudinal force, x·sin δ − y·cos δ, m (δ = 0 at the rear).
   * Written by body-solve.ts stageBodySolve; read there and by holdCentre and stageEndForces (each
   * wheel's change of ground speed e·δV).
   */
  ex2: Float64Array;
  /**
   * Each tyre's force along its wheel, N (+ forward), within the step: taken from
   * state.tyreForceLongN at its start (step.ts), written by the wheel solves (wheels.ts,
   * differential.ts, body-solve.ts holdWheel) and the end-of-step response (body-solve.ts
   * stageEndForces), read by lateral.ts (the friction circle) and body-solve.ts; written back to
   * state.tyreForceLongN, the output, at the step's end.
   */
  forceLong: Float64Array;
  /**
   * Each tyre's force across its wheel, N (+ left), within the step: taken from
   * state.tyreForceLatN at its start, written by lateral.ts stageLateral and body-solve.ts, read
   * by body-solve.ts; written back to state.tyreForceLatN at the step's end.
   */
  forceLat: Float64Array;
  /**
   * Per wheel: the longitudinal tyre force were the wheel held at ω = 0 by its brake, N. Written by
   * wheels.ts solveWheels and differential.ts solveAxle; read by body-solve.ts holdWheel.
   */
  restForce: Float64Array;
  /**
   * Per wheel: ∂F_x/∂(ω·r) of the tyre were the wheel held at ω = 0, N per m/s. Written by
   * wheels.ts solveWheels and differential.ts solveAxle; read by body-solve.ts holdWheel (the
   * held wheel's stiffness where its ground speed is 0, or with relaxation).
   */
  restSlope: Float64Array;
  /**
   * Per wheel: the friction limit, N (≥ 0): μ_k·W on the lecture tyre, μ_k(F_z)·F_z with the load
   * sensitivity on the MF tyre, μ_k = μ·state.wheelGrip. Written by loads.ts writeFrictionLimits
   * (from step()); read by the MF tyre's wheel solve, slip-angles.ts (the slip angle's relaxation),
   * lateral.ts (the friction left for the carcass damping and the blend's pull),
   * centre-differential.ts (its bracket), rollingWheels and the aids (tcs.ts, esc.ts,
   * slip-target.ts).
   */
  frictionN: Float64Array;
  /**
   * MF tyre, per wheel: the lateral secant G_y, N/rad (F_y = −G_y·α). Written by wheels.ts
   * solveWheels (magic-formula.ts mfWheel) and rollingWheels; read by lateral.ts stageLateral (K =
   * share·G_y).
   */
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
  /**
   * Per wheel: its spin at the start of the step, rad/s (a copy of state.wheelOmegaRadps; with a
   * locked clutch, the engine's momentum merged in, clutch.ts). Written by wheels.ts stageWheels
   * and clutch.ts clutchBeforeWheels, clutchAfterWheels; read by the wheel solves (wheels.ts,
   * differential.ts, centre-differential.ts).
   */
  omega0: Float64Array;
  /**
   * Lecture tyre, per wheel: the slip gain a = C_t/(max(|v|, floor)·μ_k), s/m, so that
   * s_x = a·(ω·r − v). With fmaxN and sySlip it gives the tyre's force as a function of the spin,
   * F = fmaxN·f(s_x, sySlip), for an axle solved as one (differential.ts; on the MF tyre mfK,
   * mfFc and mfCap do: F = clamp(mfFc + mfK·(ω·r − v), ±mfCap)). Written by wheels.ts solveWheels
   * and lectureTyreCoefficients; read by differential.ts (tyreForce, the demand at the shared
   * spin).
   */
  aSlip: Float64Array;
  /**
   * Lecture tyre, per wheel: its friction limit μ_k·W, N (≥ 0; μ_k = μ·state.wheelGrip). Written
   * by wheels.ts solveWheels and lectureTyreCoefficients; read by differential.ts (tyreForce, and
   * the bracket of the axle's root).
   */
  fmaxN: Float64Array;
  /**
   * Lecture tyre, per wheel: the lateral demand s_y on the friction circle, a fraction of μ_k·W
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
   * Per driven axle [front, rear]: 1 when its differential holds both wheels together this step (a
   * locked axle, or a limited-slip one within its torque bound), else 0. Cleared by wheels.ts
   * solveAll and solveAxleWheels, set by differential.ts solveAxle, cleared by body-solve.ts for a
   * pair it holds at ω = 0; read by body-solve.ts and centre-differential.ts.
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
   * Each wheel's 1/(I/dt + r²·k) from its own solve, s/(kg·m²): its spin's response to a torque, 0
   * for a wheel its brake holds (and for both wheels of an axle solved as one). Written by
   * wheels.ts solveWheels and solveAxleWheels; read by centre-differential.ts solveCentre (p_k).
   */
  spinInvDen: Float64Array;
  /**
   * A locked or limited-slip centre differential holds both axles together this step
   * (centre-differential.ts), with the coefficients centreQ, centreP and centreGain. Cleared by
   * wheels.ts stageWheels and solveAll, set by centre-differential.ts solveCentre, cleared by
   * body-solve.ts holdCentre when it holds the drivetrain at ω = 0; read by body-solve.ts.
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
   * torque that keeps the carriers together as the body's solve changes the ground speeds.
   * Written by centre-differential.ts solveCentre; read by body-solve.ts stageBodySolve,
   * holdCentre and stageEndForces.
   */
  centreGain: number;
  /**
   * Per wheel: its change of ground speed over the step from the body solve, e_k·δV, m/s. Written
   * by body-solve.ts holdCentre and stageEndForces; read there (the centre's λ, the end-of-step
   * spins and forces).
   */
  dvWheel: Float64Array;
  /**
   * Per wheel: its spin as the wheel solve and the body solve left it, before the end-of-step
   * response (stageEndForces), rad/s. Written by body-solve.ts stageEndForces (a copy of
   * state.wheelOmegaRadps); read by no stage, only by the equation inspector (src/inspect), which
   * shows the end values to be computed from it.
   */
  omegaSolve: Float64Array;
  /**
   * Per wheel: the longitudinal tyre force, N, as the wheel solve and the body solve left it,
   * before the end-of-step response. Written by body-solve.ts stageEndForces (a copy of
   * x.forceLong); read by no stage, only by the equation inspector (src/inspect).
   */
  forceSolve: Float64Array;
  /**
   * Each wheel's spin inertia in this step's wheel solve, kg·m²: I_w, plus its share of the
   * engine's reflected inertia while the clutch holds (clutch.ts); the wheels' start spins in
   * omega0 then include the engine's momentum. Written by torques.ts stageTorques (I_w) and
   * clutch.ts; read by the wheel solves (wheels.ts, differential.ts, centre-differential.ts).
   */
  wheelInertia: Float64Array;
  /**
   * The engine has inertia this step (engine drive, slip wheels, engine.inertiaKgM2 > 0). Cleared
   * by torques.ts stageTorques, set by clutch.ts stageEngineDrive; read by wheels.ts stageWheels
   * (the locked clutch's try) and gearbox.ts stageGearbox (the clutch at the end of the step and at
   * a shift).
   */
  clutchOn: boolean;
  /** The clutch's hand-over between its stages (ClutchWork; clutch.ts), while clutchOn. */
  readonly clutch: ClutchWork;
  /**
   * The slip angle's relaxation per axle: q_c and gain g (s/m) of the front [0, 1] and the rear
   * [2, 3], and each axle's low-speed carcass damping, N per m/s [4, 5]. Written by
   * slip-angles.ts stageSlipAngles (relaxation.ts relaxAxle), the dampings cut by lateral.ts
   * stageLateral to the friction left; read by lateral.ts and body-solve.ts stageIntegrate
   * (state.relaxedSlipTan at the end of the step).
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
    forceLong: wheels(),
    forceLat: wheels(),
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
    clutch: {
      ratio: 0,
      engine0: 0,
      gearbox0: 0,
      torque0: 0,
      slope: 0,
      trim: 1,
      driveSum: 0,
      capMax: 0,
      tried: false,
      locked: false,
      sigma: 1,
      engineOut: 0,
      spin0: wheels(),
      engine: createEngineEval(),
    },
  };
}
