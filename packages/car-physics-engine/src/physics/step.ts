/**
 * One fixed time step of the car model. Pure and deterministic; allocates nothing.
 *
 * The step is a list of stages over one working record (step-context.ts), each in its own
 * module and each naming the lecture chapter it implements:
 *  1. loads.ts: wheel loads from the previous step's acceleration (weight transfer;
 * docs/model.md#errata-and-sources, erratum 9) and each tyre's friction limit at its load.
 *  2. slip-angles.ts: the contact patches' speeds and the axles' slip angles (curves at a high
 *     speed; errata 5, 7), relaxed on the MF tyre when that is on; the blend's share.
 *  3. torques.ts: drive torque from the engine curve and gearbox, or a constant force (engine
 *     force); the brakes. aids.ts: ABS, traction and stability control (beyond the lecture).
 *  4. wheels.ts: wheel spin by a backward-Euler step per wheel, which gives each tyre's
 *     longitudinal force (slip ratio; errata 1, 2, 8), or rolling wheels limited by μ·W.
 *  5. lateral.ts: lateral tyre forces as dampers, drag and rolling resistance, the blend's pull.
 *  6. body-solve.ts: the body's velocity by a linearly implicit step, the end-of-step forces
 *     and spins, and the new pose, or kinematic turning at r = v·sin δ / L (curves at a low
 *     speed); Coulomb braking that stops at zero (basic linear dynamics; erratum 10). The ω×v
 *     term of the rotating body frame is applied as exact rotations of the velocity (by r·dt
 *     before the forces, by (r' − r)·dt after), which keep |v| and so never add energy.
 *  7. gearbox.ts: the automatic, the engine rpm, then the driver's gear request (Controls).
 *
 * Stability: the stiff parts (the wheel-spin relaxation, rate C_t·W·r²/(I_w·|v|), and the
 * lateral slip relaxation, rate C_a·W/(m·|v|)) are integrated implicitly, so the step is
 * stable for any dt in the schema's range. The forward speed is explicit; with the wheels
 * implicit, the slip velocity of the four wheels moving together is multiplied per step by
 * (1 − a)/(1 + a·m·r²/(4·I_w)), a = C_t·g·dt/|v|, which stays inside (−1, 1) for any a while
 * m·r²/(4·I_w) = m/(2·m_wheel) > 1: the schema's ranges (car ≥ 500 kg, wheel ≤ 100 kg) keep it
 * ≥ 2.5. The left/right (yaw) mode has the ratio 2·I_z/(m_wheel·t²) ≥ 1.6 (I_z ≥ 500 kg·m²,
 * t ≤ 2.5 m). tests/physics/stability.test.ts checks both corners.
 */
import * as aids from './aids';
import * as bodySolve from './body-solve';
import * as config from './config';
import type { CarConfig } from './config';
import * as gearbox from './gearbox';
import * as lateral from './lateral';
import * as loadsStage from './loads';
import * as rotations from './rotation';
import * as slipAngles from './slip-angles';
import type { CarState, Controls } from './state';
import { type StepContext, createStepContext } from './step-context';
import * as torques from './torques';
import * as wheels from './wheels';

// Imports bound once to module constants: where modules are compiled to CommonJS (tsx, the
// Vitest runner) every use of an imported name is a getter call, which would cost the hot
// step about half its time. Bundled for the browser, these are plain constants either way.
const { trig, rotation, trigCosSin } = rotations;
const { copyWheels } = config;
const { writeLoads, writeFrictionLimits } = loadsStage;
const { stagePatches, stageSlipAngles } = slipAngles;
const { stageTorques } = torques;
const { stageWheels } = wheels;
const { stageLateral, stageResistance, stageBlendPull } = lateral;
const { stageBodySolve, stageEndForces, stageIntegrate } = bodySolve;
const { stageGearbox, NO_GEAR_REQUEST } = gearbox;
const { stageAids } = aids;

export { BLEND_RELAX_S } from './lateral';
export { REST_EPS } from './body-solve';

/** The model's default fixed step, s (1 kHz). */
export const DEFAULT_DT_S = 0.001;
/** The range of fixed steps the model is made and tested for, s: its lower end (0.1 ms). */
export const MIN_DT_S = 0.0001;
/**
 * The range's upper end, s (1/30 s): `step` takes any dt in (0, MAX_DT_S]; the schema's ranges
 * keep the step stable up to it (the module's comment, tests/physics/stability.test.ts).
 */
export const MAX_DT_S = 1 / 30;

/** The working record of the step, reused for every step and every car. */
const ctx = createStepContext();

/**
 * The working record as the last call of `step` left it, read-only: the numbers one stage
 * handed to the next (the equation inspector, src/inspect, shows a moment from them right
 * after stepping a copy of the car). Every car shares the record: read it before any car is
 * stepped again.
 */
export function lastStepContext(): Readonly<StepContext> {
  return ctx;
}

/**
 * Advances `s` by `dt` seconds under `controls`. `dt` must be in (0, 1/30]; controls are
 * clamped to their ranges (NaN counts as 0).
 */
export function step(s: CarState, controls: Controls, cfg: CarConfig, dt: number): void {
  const p = cfg.params;
  const model = p.model;
  const x = ctx;
  x.dt = dt;

  // Controls clamped to their ranges, NaN as 0 (written out: see rotation.ts on boxing).
  const ct = controls.throttle;
  const cb = controls.brake;
  const ch0 = controls.handbrake;
  const cs = controls.steer;
  const cg = controls.gearRequest;
  x.gearRequest = cg === undefined ? NO_GEAR_REQUEST : cg;
  // Stryker disable next-line EqualityOperator: at the bounds themselves the clamp gives the bound either way (0 for ct = 0, 1 for ct = 1)
  const throttle = ct > 0 ? (ct < 1 ? ct : 1) : 0;
  // Stryker disable next-line EqualityOperator: at the bounds themselves the clamp gives the bound either way (0 for cb = 0, 1 for cb = 1)
  const brake = cb > 0 ? (cb < 1 ? cb : 1) : 0;
  // Stryker disable next-line EqualityOperator: at the bounds themselves the clamp gives the bound either way (0 for 0, 1 for 1)
  const handbrake = ch0 > 0 ? (ch0 < 1 ? ch0 : 1) : 0;
  // Stryker disable next-line EqualityOperator,UnaryOperator: cs = 1 gives 1 either way; the last test is reached only for cs < −1 or NaN, where `<= -1` and `< +1` answer as `< -1` does (`cs >= -1` → `> -1` is killed at cs = −1)
  const delta = (cs >= -1 ? (cs <= 1 ? cs : 1) : cs < -1 ? -1 : 0) * p.steering.maxAngleRad;
  // The steering often holds still between steps: keep its cosine and sine.
  // Stryker disable next-line ConditionalExpression: recomputing cos δ and sin δ of an unchanged δ writes the same two numbers (`false` is killed)
  if (delta !== trig[0]) {
    trig[0] = delta;
    trigCosSin(0, 1);
  }
  x.throttle = throttle;
  x.brake = brake;
  x.handbrake = handbrake;
  x.delta = delta;
  x.cosD = trig[1]!;
  x.sinD = trig[2]!;
  // Stryker disable next-line EqualityOperator: at s.gear = gearCount the cut writes the gear it already has
  if (s.gear > cfg.gearCount) s.gear = cfg.gearCount;

  const dynamic = model.lateral !== 'kinematic';
  const mfTyre = model.tyre === 'magicFormula';
  // The MF tyre's relaxation length (0: off; the lecture tyre has none).
  const sigma = mfTyre ? p.tyres.relaxationLengthM : 0;
  x.dynamic = dynamic;
  x.blend = model.lateral === 'blend';
  x.mfTyre = mfTyre;
  x.sigma = sigma;
  x.relax = sigma > 0;
  const aid = p.aids;
  const drivetrain = p.drivetrain;
  // Stryker disable next-line ConditionalExpression: with every aid off, stageAids (the only reader of x.aids) runs just its three switched-off ifs, so letting it run changes nothing
  x.aids = (aid.abs || aid.tcs || aid.esc) && model.wheels === 'slip';
  x.axleDiff = drivetrain.differential !== 'open';
  x.centreDiff = drivetrain.layout === 'awd' && drivetrain.centreDifferential !== 'open';
  x.spinning = p.engine.inertiaKgM2 > 0 && model.drive === 'engine' && model.wheels === 'slip';

  const yr = s.yawRateRadps;
  let vx = s.vLongMps;
  let vy = s.vLatMps;
  // Stryker disable next-line ConditionalExpression: at yr = 0 the turn is by ±0 rad, where rotation()'s series gives cos 1 and sin ±0 exactly, the identity (checked on 24 mixed drives, 7,917 steps at yr = 0: the same snapshots to the bit); a kinematic car's turn is killed
  if (dynamic && yr !== 0) {
    // The body frame turns by r·dt over the step (the ω×v term of dv/dt in a rotating frame).
    // Turn the velocity first, exactly (|v| is kept, so no energy is made), and let the tyres
    // see the turned velocity: in a steady turn the forces then balance exactly the state that
    // is reported. The rest, (r' − r)·dt, is turned after the lateral update.
    trig[5] = yr * dt;
    rotation();
    const co = trig[3]!;
    const si = trig[4]!;
    const rx = vx * co + vy * si;
    vy = -vx * si + vy * co;
    vx = rx;
  }
  x.vx = vx;
  x.vy = vy;
  x.yr = yr;

  // The tyre forces pass between the stages in the working record; the state keeps them as the
  // step's output (a stage that writes no force for a wheel this step leaves the last one).
  copyWheels(x.forceLong, s.tyreForceLongN);
  copyWheels(x.forceLat, s.tyreForceLatN);
  writeLoads(s, cfg, s.wheelLoadN);
  writeFrictionLimits(cfg, x.mfTyre, s.wheelLoadN, s.wheelGrip, x.frictionN);
  stagePatches(cfg, x);
  stageSlipAngles(s, cfg, x);
  stageTorques(s, cfg, x);
  stageAids(s, cfg, x);
  stageWheels(s, cfg, x);
  copyWheels(s.brakeTorqueNm, x.brakeNm);
  copyWheels(s.driveTorqueNm, x.driveNm);
  stageLateral(s, cfg, x);
  stageResistance(cfg, x);
  stageBlendPull(cfg, x);
  stageBodySolve(s, cfg, x);
  stageEndForces(s, cfg, x);
  stageIntegrate(s, cfg, x);
  stageGearbox(s, cfg, x);
  copyWheels(s.tyreForceLongN, x.forceLong);
  copyWheels(s.tyreForceLatN, x.forceLat);

  s.steerAngleRad = delta;
  s.throttle = throttle;
  s.brake = brake;
  s.handbrake = handbrake;
  s.driveForceN = x.wheelTorque / p.wheels.radiusM;
  s.dragForceN = x.dragX;
  s.rollingForceN = x.rolling;
}
