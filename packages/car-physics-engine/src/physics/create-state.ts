/**
 * A new car: its state at a start (state.ts describes the state; this makes one, with its engine
 * started: the one piece of behaviour a new state needs, so the data module imports none).
 */
import { startEngine } from './clutch';
import { type CarConfig, WHEEL_COUNT } from './config';
import { writeEngineRpm } from './gearbox';
import { type CarState, DEFAULT_INITIAL, type InitialState, writeStaticLoads } from './state';

/** Creates a car in its initial state (allocates: once per car). */
export function createState(cfg: CarConfig, init: Partial<InitialState> = {}): CarState {
  const i = { ...DEFAULT_INITIAL, ...init };
  const r = cfg.params.wheels.radiusM;
  const gear = Math.max(-1, Math.min(cfg.gearCount, Math.trunc(i.gear)));
  const s: CarState = {
    timeS: 0,
    xM: i.xM,
    yM: i.yM,
    headingRad: i.headingRad,
    vLongMps: i.speedMps,
    vLatMps: 0,
    yawRateRadps: 0,
    wheelOmegaRadps: new Float64Array(WHEEL_COUNT).fill(i.speedMps / r),
    gear,
    shiftHoldS: 0,
    relaxedSlipRatio: new Float64Array(WHEEL_COUNT),
    relaxedSlipTan: new Float64Array(2),
    wheelGrip: new Float64Array(WHEEL_COUNT).fill(1),
    accelLongMps2: 0,
    accelLatMps2: 0,
    engineOmegaRadps: 0,
    clutchShiftS: 0,
    clutchSlipRpm: 0,
    engineRpm: 0,
    steerAngleRad: 0,
    throttle: 0,
    brake: 0,
    handbrake: 0,
    wheelLoadN: new Float64Array(WHEEL_COUNT),
    slipRatio: new Float64Array(WHEEL_COUNT),
    slipAngleFrontRad: 0,
    slipAngleRearRad: 0,
    tyreForceLongN: new Float64Array(WHEEL_COUNT),
    tyreForceLatN: new Float64Array(WHEEL_COUNT),
    gripDemand: new Float64Array(WHEEL_COUNT),
    brakeTorqueNm: new Float64Array(WHEEL_COUNT),
    driveTorqueNm: new Float64Array(WHEEL_COUNT),
    absActive: 0,
    tcsActive: 0,
    escActive: 0,
    driveForceN: 0,
    dragForceN: 0,
    rollingForceN: 0,
  };
  writeStaticLoads(cfg, s.wheelLoadN);
  startEngine(s, cfg);
  writeEngineRpm(s, cfg);
  return s;
}
