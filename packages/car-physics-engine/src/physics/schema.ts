/**
 * The parameter schema: the single source of truth for every parameter of the car model.
 *
 * Defaults, ranges, validation, the CLI's `--list-params`, and (later) the panel and the
 * URL codec all read this one table. Keys are part of the public scenario format: a
 * scenario file writes `{ "params": { "<group>": { "<key>": value } } }`.
 *
 * Defaults are the lecture's Corvette C5 (Marco Monster, "Car Physics for Games", 2003).
 */
import { BODY_GROUPS } from './schema-body';
import { CONTROL_GROUPS } from './schema-control';
import { POWERTRAIN_GROUPS } from './schema-powertrain';
import type {
  BooleanSpec,
  ChoiceSpec,
  CurveSpec,
  ListSpec,
  NumberSpec,
  ParamSpec,
} from './schema-spec';

export type {
  BooleanSpec,
  ChoiceSpec,
  CurveSpec,
  ListSpec,
  NumberSpec,
  ParamSpec,
} from './schema-spec';
export { LS1_TORQUE_CURVE } from './schema-powertrain';

/**
 * Every parameter, grouped. Ranges are wide enough for test rigs as well as cars; the lower
 * bounds on car mass and yaw inertia against the upper bound on wheel mass keep the
 * semi-implicit step stable at any dt up to 1/30 s (see docs in packages/car-physics-engine/src/physics/step.ts).
 */
export const SCHEMA = {
  ...BODY_GROUPS,
  ...POWERTRAIN_GROUPS,
  ...CONTROL_GROUPS,
} as const satisfies Record<string, Record<string, ParamSpec>>;

/** The schema's type: every group and key with its spec's literal type (labels, ranges). */
export type Schema = typeof SCHEMA;
/** A group's name: "chassis", "aero", "tyres", … in schema order (PARAM_GROUPS lists them). */
export type ParamGroup = keyof Schema;

/**
 * The value type of a parameter with spec `S`: a choice's union of options, a number, a boolean,
 * a list of numbers, or a curve's [x, y] points (what CarParams holds for each key).
 */
export type ValueOf<S> =
  S extends ChoiceSpec<infer T>
    ? T
    : S extends NumberSpec
      ? number
      : S extends BooleanSpec
        ? boolean
        : S extends ListSpec
          ? number[]
          : S extends CurveSpec
            ? [number, number][]
            : never;

/** The value of every parameter, shaped like the schema: `params.chassis.massKg`. */
export type CarParams = {
  -readonly [G in ParamGroup]: { -readonly [K in keyof Schema[G]]: ValueOf<Schema[G][K]> };
};

/** The model switches, one per chapter of the lecture. */
export type ModelParams = CarParams['model'];

/** A partial setup: any subset of groups and keys (the scenario file's `params`). */
export type ParamPatch = { [G in ParamGroup]?: Partial<CarParams[G]> };

/** The groups in schema order. */
export const PARAM_GROUPS = Object.keys(SCHEMA) as ParamGroup[];

/** Every parameter as a flat list of [group, key, spec], in schema order. */
export function listParams(): {
  /** The parameter's group, e.g. "chassis". */
  group: ParamGroup;
  /** The parameter's key within its group, e.g. "massKg". */
  key: string;
  /** Its spec: label, unit, default, range (SCHEMA[group][key]). */
  spec: ParamSpec;
}[] {
  const out: { group: ParamGroup; key: string; spec: ParamSpec }[] = [];
  for (const group of PARAM_GROUPS) {
    for (const [key, spec] of Object.entries(SCHEMA[group])) out.push({ group, key, spec });
  }
  return out;
}

function cloneValue(v: unknown): unknown {
  if (Array.isArray(v)) return v.map(cloneValue);
  return v;
}

/** A fresh, deep-copied set of the schema's defaults. */
export function defaultParams(): CarParams {
  const out: Record<string, Record<string, unknown>> = {};
  for (const { group, key, spec } of listParams()) {
    (out[group] ??= {})[key] = cloneValue(spec.default);
  }
  return out as CarParams;
}

/** A deep copy of a parameter set. */
export function cloneParams(p: CarParams): CarParams {
  const out: Record<string, Record<string, unknown>> = {};
  for (const { group, key } of listParams()) {
    (out[group] ??= {})[key] = cloneValue((p[group] as Record<string, unknown>)[key]);
  }
  return out as CarParams;
}
