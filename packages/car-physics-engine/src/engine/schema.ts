/**
 * The engine package's `car-physics-engine/schema`: everything a tuning panel, a level editor or
 * a command line needs to show and check parameters, beyond stepping a car. Every parameter's
 * label, unit, default and range (`SCHEMA`) and its description in words; each telemetry
 * channel's and each preset's description and sources; the checks the engine runs on a
 * parameter patch, with the helpers to report an input error in the same form (field, value,
 * allowed range). The texts live here and not in the main entry, so that a game that only steps
 * a car does not bundle them (tests/package/size.test.ts).
 *
 * @packageDocumentation
 */
export {
  SCHEMA,
  PARAM_GROUPS,
  LS1_TORQUE_CURVE,
  defaultParams,
  cloneParams,
  listParams,
} from '../physics/schema';
export type {
  CarParams,
  ModelParams,
  ParamGroup,
  ParamPatch,
  Schema,
  BooleanSpec,
  ChoiceSpec,
  CurveSpec,
  ListSpec,
  NumberSpec,
  ParamSpec,
} from '../physics/schema';
export { PARAM_DESCRIPTIONS, paramDescription } from '../physics/schema-text';
export {
  CHANNEL_DESCRIPTIONS,
  channelDescription,
  describedChannels,
} from '../physics/channel-text';
export {
  PRESETS,
  DEFAULT_PRESET,
  MODEL_CHAPTERS,
  findPreset,
  presetParams,
  type ModelChapter,
  type Preset,
} from '../physics/presets';
export { PRESET_NOTES, presetNotes, type PresetNotes } from '../physics/preset-text';
export {
  ValidationError,
  applyPatch,
  checkValue,
  fail,
  isPlainObject,
  parseParamPatch,
  show,
  specOf,
} from '../physics/validate';
