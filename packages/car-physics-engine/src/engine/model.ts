/**
 * The engine package's `car-physics-engine/model`: the model under the `Car` of the main entry,
 * for tools that look inside a step (the sandbox's telemetry, equation inspector, lessons and
 * test-track lab use it). The state and the compiled configuration as plain records, the step
 * function and its working record, the telemetry row writer, the deterministic math, the engine
 * and tyre curves, the snapshot format and the scenario runner's pieces. A game needs none of it
 * to drive a car (the main entry's `createCar` does all of this); the same semver applies to it.
 *
 * @packageDocumentation
 */
export {
  type CarConfig,
  compileConfig,
  copyWheels,
  GRAVITY_MPS2,
  WHEEL_NAMES,
  WHEEL_COUNT,
  FL,
  FR,
  RL,
  RR,
} from '../physics/config';
export {
  type CarState,
  type Controls,
  type InitialState,
  DEFAULT_INITIAL,
  MIN_WHEEL_GRIP,
  NO_GEAR_REQUEST,
  copyState,
  kineticEnergyJ,
  neutralControls,
  writeStaticLoads,
} from '../physics/state';
export { createState } from '../physics/create-state';
export {
  step,
  lastStepContext,
  DEFAULT_DT_S,
  MIN_DT_S,
  MAX_DT_S,
  BLEND_RELAX_S,
  REST_EPS,
} from '../physics/step';
export type { ClutchWork, StepContext } from '../physics/step-context';
export {
  CHANNELS,
  CHANNEL_COUNT,
  type ChannelSpec,
  channelIndex,
  writeSample,
} from '../physics/channels';
export { atan, atan2, cos, hypot, sin } from '../physics/det-math';
export {
  type EngineEval,
  LIMITER_BAND_RPM,
  RADPS_TO_RPM,
  curveTorqueNm,
  engineTorqueNm,
  overallRatio,
} from '../physics/engine';
export {
  type MfCurve,
  loadSensitiveMu,
  mfPureForceN,
  mfShape,
  compileMfCurve,
} from '../physics/magic-formula';
export { lateralStiffnessNPerRad, longForceN } from '../physics/tyre';
export {
  SNAPSHOT_FIELDS,
  SNAPSHOT_LENGTH,
  SNAPSHOT_VERSION,
  readSnapshot,
  snapshotScalar,
  writeSnapshot,
} from '../physics/snapshot';
export { stepHeld } from '../sim/rig';
export {
  type ControlEvent,
  type Scenario,
  DEFAULT_DURATION_S,
  MAX_DURATION_S,
  MAX_INITIAL_SPEED_MPS,
  MAX_POSITION_M,
  parseScenario,
} from '../sim/scenario';
export { ScenarioRun, runScenario } from '../sim/runner';
