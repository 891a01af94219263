/**
 * The engine package's `car-physics-engine/schema`: every parameter's description, unit, default
 * and range (for a tuning panel or a level editor), the presets' sources, and the checks the
 * engine runs on a parameter patch.
 */
export { SCHEMA, defaultParams, listParams } from '../physics/schema';
export type { CarParams, ParamGroup, ParamPatch } from '../physics/schema';
export type { ParamSpec } from '../physics/schema-spec';
export { PRESETS, MODEL_CHAPTERS } from '../physics/presets';
export { ValidationError, parseParamPatch } from '../physics/validate';
