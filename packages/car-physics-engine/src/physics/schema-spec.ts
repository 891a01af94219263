/**
 * The kinds of parameter the schema holds (schema.ts), and their constructors. Every spec
 * carries its label, unit, default, range and UI step; its description, in words, is in
 * ./schema-text.ts (kept apart so that a program stepping a car does not carry the text).
 */

/** A number with a unit, a closed range and a UI step. */
export interface NumberSpec {
  /** The discriminant of ParamSpec: a number. */
  readonly kind: 'number';
  /** The short name the panel and `--list-params` show, e.g. "mass", "C_a front". */
  readonly label: string;
  /** The value's unit as shown, e.g. "kg", "N·m", "rpm"; "" for a dimensionless number. */
  readonly unit: string;
  /** The default value, in `unit`, within [min, max]. */
  readonly default: number;
  /** The smallest value validate.ts accepts, in `unit` (inclusive). */
  readonly min: number;
  /** The largest value validate.ts accepts, in `unit` (inclusive). */
  readonly max: number;
  /** The panel's slider step, in `unit` (> 0); not a constraint on the value. */
  readonly step: number;
}

/** An on/off switch. */
export interface BooleanSpec {
  /** The discriminant of ParamSpec: a switch. */
  readonly kind: 'boolean';
  /** The short name the panel and `--list-params` show. */
  readonly label: string;
  /** Always "" (a switch has no unit; present so that every spec has one). */
  readonly unit: '';
  /** The default: true on, false off. */
  readonly default: boolean;
}

/** One string out of a fixed set (a union type, not an enum). */
export interface ChoiceSpec<T extends string = string> {
  /** The discriminant of ParamSpec: one string out of `options`. */
  readonly kind: 'choice';
  /** The short name the panel and `--list-params` show. */
  readonly label: string;
  /** Always "" (a choice has no unit). */
  readonly unit: '';
  /** Every value allowed, in the order the panel lists them. */
  readonly options: readonly T[];
  /** The default, one of `options`. */
  readonly default: T;
}

/** A list of numbers, each in [min, max], with a length in [minLength, maxLength]. */
export interface ListSpec {
  /** The discriminant of ParamSpec: a list of numbers. */
  readonly kind: 'list';
  /** The short name the panel and `--list-params` show. */
  readonly label: string;
  /** The unit of every entry; "" for dimensionless entries (gear ratios). */
  readonly unit: string;
  /** The default list, each entry in [min, max], its length in [minLength, maxLength]. */
  readonly default: readonly number[];
  /** The smallest value of an entry, in `unit` (inclusive). */
  readonly min: number;
  /** The largest value of an entry, in `unit` (inclusive). */
  readonly max: number;
  /** The fewest entries the list may have (≥ 1 in the schema). */
  readonly minLength: number;
  /** The most entries the list may have. */
  readonly maxLength: number;
}

/** A curve of [x, y] points with strictly increasing x. */
export interface CurveSpec {
  /** The discriminant of ParamSpec: a curve of points. */
  readonly kind: 'curve';
  /** The short name the panel and `--list-params` show. */
  readonly label: string;
  /** The unit of the curve's value (its y), e.g. "N·m". */
  readonly unit: string;
  /** The unit of each point's x, e.g. "rpm". */
  readonly xUnit: string;
  /** The unit of each point's y, e.g. "N·m". */
  readonly yUnit: string;
  /** The default points [x, y], x strictly increasing, each within the ranges below. */
  readonly default: readonly (readonly [number, number])[];
  /** The smallest x of a point, in `xUnit` (inclusive). */
  readonly xMin: number;
  /** The largest x of a point, in `xUnit` (inclusive). */
  readonly xMax: number;
  /** The smallest y of a point, in `yUnit` (inclusive). */
  readonly yMin: number;
  /** The largest y of a point, in `yUnit` (inclusive). */
  readonly yMax: number;
  /** The fewest points the curve may have. */
  readonly minPoints: number;
  /** The most points the curve may have. */
  readonly maxPoints: number;
}

/** Any parameter's spec, told apart by its `kind`. */
export type ParamSpec = NumberSpec | BooleanSpec | ChoiceSpec | ListSpec | CurveSpec;

export const num = (
  label: string,
  unit: string,
  dflt: number,
  min: number,
  max: number,
  step: number,
): NumberSpec => ({ kind: 'number', label, unit, default: dflt, min, max, step });

export const bool = (label: string, dflt: boolean): BooleanSpec => ({
  kind: 'boolean',
  label,
  unit: '',
  default: dflt,
});

export const choice = <T extends string>(
  label: string,
  options: readonly T[],
  dflt: NoInfer<T>,
): ChoiceSpec<T> => ({ kind: 'choice', label, unit: '', options, default: dflt });
