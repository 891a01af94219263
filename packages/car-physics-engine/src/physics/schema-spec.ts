/**
 * The kinds of parameter the schema holds (schema.ts), and their constructors. Every spec
 * carries its label, unit, default, range and UI step; its description, in words, is in
 * ./schema-text.ts (kept apart so that a program stepping a car does not carry the text).
 */

/** A number with a unit, a closed range and a UI step. */
export interface NumberSpec {
  readonly kind: 'number';
  readonly label: string;
  readonly unit: string;
  readonly default: number;
  readonly min: number;
  readonly max: number;
  readonly step: number;
}

/** An on/off switch. */
export interface BooleanSpec {
  readonly kind: 'boolean';
  readonly label: string;
  readonly unit: '';
  readonly default: boolean;
}

/** One string out of a fixed set (a union type, not an enum). */
export interface ChoiceSpec<T extends string = string> {
  readonly kind: 'choice';
  readonly label: string;
  readonly unit: '';
  readonly options: readonly T[];
  readonly default: T;
}

/** A list of numbers, each in [min, max], with a length in [minLength, maxLength]. */
export interface ListSpec {
  readonly kind: 'list';
  readonly label: string;
  readonly unit: string;
  readonly default: readonly number[];
  readonly min: number;
  readonly max: number;
  readonly minLength: number;
  readonly maxLength: number;
}

/** A curve of [x, y] points with strictly increasing x. */
export interface CurveSpec {
  readonly kind: 'curve';
  readonly label: string;
  readonly unit: string;
  readonly xUnit: string;
  readonly yUnit: string;
  readonly default: readonly (readonly [number, number])[];
  readonly xMin: number;
  readonly xMax: number;
  readonly yMin: number;
  readonly yMax: number;
  readonly minPoints: number;
  readonly maxPoints: number;
}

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
