/**
 * The car-physics engine's entry point: what a game needs to drive a car of the sandbox's model
 * (docs/engine.md). Every name here is the package's contract.
 *
 * @packageDocumentation
 */
export { Car, type CreateCarOptions, MAX_WHEEL_GRIP, WHEEL_INDEX, createCar } from './car';
export { type CarEvents, LOCK_SPEED_MPS } from './events';
export { type Pose, createPose, lerpPose, poseOf } from './pose';
export { SNAPSHOT_LENGTH, SNAPSHOT_VERSION } from '../physics/snapshot';
export { CHANNELS, CHANNEL_COUNT, type ChannelSpec, channelIndex } from '../physics/channels';
export { PRESETS, DEFAULT_PRESET } from '../physics/presets';
export { listParams } from '../physics/schema';
export type { CarParams, ParamPatch, ValueOf } from '../physics/schema';
export { type CarState, type Controls, MIN_WHEEL_GRIP, NO_GEAR_REQUEST } from '../physics/state';
export { DEFAULT_DT_S, MAX_DT_S, MIN_DT_S } from '../physics/step';
export { ValidationError } from '../physics/validate';
export {
  FixedStepLoop,
  FrameStats,
  type LoopOptions,
  type StepFn,
  defaultLoopOptions,
} from '../sim/loop';
export { runScenario } from '../sim/runner';
export { type Scenario, parseScenario } from '../sim/scenario';
