/**
 * Step stage 3: the drive torque at the wheels (lecture: engine force) and the brakes.
 */
import * as clutch from './clutch';
import * as config from './config';
import type { CarConfig } from './config';
import * as engine from './engine';
import type { CarState } from './state';
import type { StepContext } from './step-context';

// Imports bound once to module constants (see step.ts).
const { FL, FR, RL, RR, WHEEL_COUNT } = config;
const { RADPS_TO_RPM, evalEngineTorque } = engine;
const { stageEngineDrive } = clutch;

/**
 * Drive torque on each wheel, x.driveNm (the total in x.wheelTorque): the engine's torque curve
 * at the rpm the driven wheels impose, through gearbox, differential and efficiency
 * (τ_drive = τ_engine·x_g·x_d·n), or the lecture's constant force × throttle; open
 * differentials share it equally. Brakes: torque on the wheels split by the front bias (plus
 * the handbrake on the rear), or a constant force on the body, x.bodyBrakeN.
 */
export function stageTorques(s: CarState, cfg: CarConfig, x: StepContext): void {
  x.clutchOn = false;
  // Each wheel's inertia in this step's wheel solve: I_w, or with a spinning engine behind a
  // locked clutch I_w + its share of the engine's (clutch.ts); the aids may read it.
  const iw = cfg.wheelInertiaKgM2;
  const inertia = x.wheelInertia;
  // Stryker disable next-line EqualityOperator: the pass at k = 4 writes past the end of a 4-element Float64Array, which ignores it
  for (let k = 0; k < WHEEL_COUNT; k++) inertia[k] = iw;
  if (x.spinning) {
    // An engine with inertia behind a clutch (clutch.ts, beyond the lecture).
    stageEngineDrive(s, cfg, x);
  } else {
    stageLectureDrive(s, cfg, x);
  }
  stageBrakes(cfg, x);
}

/** The lecture's drive: the engine's torque at the rpm the wheels impose, or a constant force. */
function stageLectureDrive(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const throttle = x.throttle;
  const ratio = cfg.overallRatioByGear[s.gear + 1]!;
  let driven = 0;
  for (let k = 0; k < WHEEL_COUNT; k++) driven += cfg.driveShare[k]! * s.wheelOmegaRadps[k]!;
  const coupledRpm = driven * ratio * RADPS_TO_RPM;
  let wheelTorque = 0;
  if (p.model.drive === 'engine') {
    // τ_drive = τ_engine · x_g · x_d · n (lecture, engine force)
    // Stryker disable next-line ConditionalExpression: in neutral the crank is at ±0 rpm, where the engine's torque u·τ_max·limiter − (1 − u)·τ_eb·0 is ≥ 0, and times the ratio 0 it is +0, the drive it had (for a finite spin; NaN spins make the step NaN anyway); the record x.engine is read only in gear
    if (ratio !== 0) {
      const engineIo = x.engine;
      engineIo.coupledRpm = coupledRpm;
      engineIo.throttle = throttle;
      evalEngineTorque(cfg, engineIo);
      wheelTorque = engineIo.torqueNm * ratio * p.gearbox.efficiency;
    }
  } else {
    // F_traction = u · F_engine (lecture eq. 1), as a torque r·F on the driven wheels.
    const dir = ratio > 0 ? 1 : ratio < 0 ? -1 : 0;
    wheelTorque = dir * throttle * p.engine.constantForceN * p.wheels.radiusM;
  }
  const driveNm = x.driveNm;
  // Stryker disable next-line EqualityOperator: the pass at k = 4 writes past the end of a 4-element Float64Array, which ignores it
  for (let k = 0; k < WHEEL_COUNT; k++) driveNm[k] = wheelTorque * cfg.driveShare[k]!;
  x.wheelTorque = wheelTorque;
}

/** Brakes: torque on the wheels (split by front bias), or a constant force on the body. */
function stageBrakes(cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const brake = x.brake;
  const handbrake = x.handbrake;
  const brakeNm = x.brakeNm;
  let bodyBrakeN = 0;
  const bias = p.brakes.frontBias;
  if (p.model.brakes === 'torque') {
    brakeNm[FL] = brakeNm[FR] = 0.5 * brake * p.brakes.maxTorqueNm * bias;
    brakeNm[RL] = brakeNm[RR] = 0.5 * brake * p.brakes.maxTorqueNm * (1 - bias);
  } else {
    brakeNm[FL] = brakeNm[FR] = brakeNm[RL] = brakeNm[RR] = 0;
    bodyBrakeN = brake * p.brakes.constantForceN;
  }
  brakeNm[RL] = brakeNm[RL]! + 0.5 * handbrake * p.brakes.handbrakeTorqueNm;
  brakeNm[RR] = brakeNm[RR]! + 0.5 * handbrake * p.brakes.handbrakeTorqueNm;
  x.bodyBrakeN = bodyBrakeN;
}
