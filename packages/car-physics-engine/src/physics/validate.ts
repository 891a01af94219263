/**
 * Validation of parameter values against the schema. Pure: used by the CLI's scenario
 * loader and by every place that lets a user set a parameter.
 *
 * Every error names the field (a dotted path), the value and the allowed range.
 */
import {
  type CarParams,
  type CurveSpec,
  type ListSpec,
  type ParamGroup,
  type ParamPatch,
  type ParamSpec,
  PARAM_GROUPS,
  SCHEMA,
  cloneParams,
} from './schema';

/** A bad input: `path` names the field, `message` is one complete line for the user. */
export class ValidationError extends Error {
  constructor(
    /**
     * The field at fault, as a path from the top of the input: `chassis.massKg`,
     * `params.gearbox.ratios[2]`, `controls[3].t`, `initial.snapshot`, `preset`.
     */
    readonly path: string,
    message: string,
  ) {
    super(message);
    this.name = 'ValidationError';
  }
}

/** Shows a value briefly in an error message (long strings and arrays are cut). */
export function show(v: unknown): string {
  let s: string;
  if (typeof v === 'number') s = Number.isNaN(v) ? 'NaN' : String(v);
  // (The directive sits inside the condition: a comment before `else` belongs to no node.)
  else if (
    /* Stryker disable next-line ConditionalExpression: without this branch JSON.stringify(undefined) gives undefined and `?? String(v)` writes the same 'undefined' */ v ===
    undefined
  )
    s = 'undefined';
  else {
    try {
      s = JSON.stringify(v) ?? String(v);
    } catch {
      // Too deep or cyclic for JSON (and then for String too): say what it is.
      s = Array.isArray(v) ? 'a list' : typeof v === 'object' ? 'an object' : typeof v;
    }
  }
  return s.length > 60 ? `${s.slice(0, 57)}...` : s;
}

const fmtUnit = (unit: string): string => (unit ? ` ${unit}` : '');

function rangeText(min: number, max: number, unit: string): string {
  return `${min} to ${max}${fmtUnit(unit)}`;
}

/** Throws a ValidationError: `<path>: <value> is not allowed; expected <expected>`. */
export function fail(path: string, value: unknown, expected: string): never {
  throw new ValidationError(path, `${path}: ${show(value)} is not allowed; expected ${expected}`);
}

/** A finite number in [min, max], or a ValidationError naming the field and the range. */
export function checkNumber(
  path: string,
  v: unknown,
  min: number,
  max: number,
  unit: string,
): number {
  // Stryker disable next-line ConditionalExpression: Number.isFinite is false for every non-number (it does not coerce), so the type test alone decides nothing
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    fail(path, v, `a number from ${rangeText(min, max, unit)}`);
  }
  if (v < min || v > max) fail(path, v, `a number from ${rangeText(min, max, unit)}`);
  return v;
}

function checkList(path: string, v: unknown, spec: ListSpec): number[] {
  const what = `a list of ${spec.minLength} to ${spec.maxLength} numbers, each from ${rangeText(spec.min, spec.max, spec.unit)}`;
  if (!Array.isArray(v) || v.length < spec.minLength || v.length > spec.maxLength) {
    fail(path, v, what);
  }
  return v.map((x, i) => checkNumber(`${path}[${i}]`, x, spec.min, spec.max, spec.unit));
}

function checkCurve(path: string, v: unknown, spec: CurveSpec): [number, number][] {
  const what = `a list of ${spec.minPoints} to ${spec.maxPoints} [${spec.xUnit}, ${spec.yUnit}] points`;
  if (!Array.isArray(v) || v.length < spec.minPoints || v.length > spec.maxPoints) {
    fail(path, v, what);
  }
  const out: [number, number][] = [];
  v.forEach((pt: unknown, i) => {
    const p = `${path}[${i}]`;
    if (!Array.isArray(pt) || pt.length !== 2) fail(p, pt, `a pair [${spec.xUnit}, ${spec.yUnit}]`);
    const x = checkNumber(`${p}[0]`, pt[0], spec.xMin, spec.xMax, spec.xUnit);
    const y = checkNumber(`${p}[1]`, pt[1], spec.yMin, spec.yMax, spec.yUnit);
    const prev = out[i - 1];
    if (prev !== undefined && x <= prev[0]) {
      fail(`${p}[0]`, x, `an ${spec.xUnit} above the previous point's ${prev[0]} (increasing)`);
    }
    out.push([x, y]);
  });
  return out;
}

/** Checks one value against its spec and returns a fresh copy of it. */
export function checkValue(path: string, spec: ParamSpec, v: unknown): unknown {
  switch (spec.kind) {
    case 'number':
      return checkNumber(path, v, spec.min, spec.max, spec.unit);
    case 'boolean':
      if (typeof v !== 'boolean') fail(path, v, 'true or false');
      return v;
    case 'choice':
      // Stryker disable next-line ConditionalExpression: the options are all strings, so includes() is false for every non-string and the type test alone decides nothing
      if (typeof v !== 'string' || !spec.options.includes(v)) {
        fail(path, v, `one of ${spec.options.map((o) => `"${o}"`).join(', ')}`);
      }
      return v;
    case 'list':
      return checkList(path, v, spec);
    case 'curve':
      return checkCurve(path, v, spec);
  }
}

/** A non-null, non-array object. */
export function isPlainObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

const hasOwn = (o: object, k: string): boolean => Object.prototype.hasOwnProperty.call(o, k);

/** Looks up a parameter's spec, or undefined for an unknown group or key. */
export function specOf(group: string, key: string): ParamSpec | undefined {
  if (!hasOwn(SCHEMA, group)) return undefined;
  const g = SCHEMA[group as ParamGroup] as Record<string, ParamSpec>;
  return hasOwn(g, key) ? g[key] : undefined;
}

/**
 * Checks an untrusted `params` object (a scenario's, a file's) against the schema and returns
 * a clean patch. Throws a ValidationError on the first bad entry: an unknown group or key,
 * a wrong type, or a value out of range.
 */
export function parseParamPatch(raw: unknown, path = 'params'): ParamPatch {
  if (!isPlainObject(raw)) fail(path, raw, 'an object of parameter groups');
  const out: Record<string, Record<string, unknown>> = {};
  for (const group of Object.keys(raw)) {
    const gPath = `${path}.${group}`;
    if (!hasOwn(SCHEMA, group)) {
      throw new ValidationError(
        gPath,
        `${gPath}: unknown parameter group; expected one of ${PARAM_GROUPS.join(', ')}`,
      );
    }
    const entries = raw[group];
    if (!isPlainObject(entries)) fail(gPath, entries, `an object of ${group} parameters`);
    const g = SCHEMA[group as ParamGroup] as Record<string, ParamSpec>;
    const clean: Record<string, unknown> = {};
    for (const key of Object.keys(entries)) {
      const kPath = `${gPath}.${key}`;
      const spec = hasOwn(g, key) ? g[key] : undefined;
      if (spec === undefined) {
        throw new ValidationError(
          kPath,
          `${kPath}: unknown parameter; ${group} has ${Object.keys(g).join(', ')}`,
        );
      }
      clean[key] = checkValue(kPath, spec, entries[key]);
    }
    out[group] = clean;
  }
  return out as ParamPatch;
}

/**
 * Checks the rules that tie parameters together. Throws a ValidationError naming the field.
 */
export function checkParamRelations(p: CarParams, path = 'params'): void {
  if (p.engine.idleRpm >= p.engine.redlineRpm) {
    throw new ValidationError(
      `${path}.engine.idleRpm`,
      `${path}.engine.idleRpm: ${p.engine.idleRpm} is not allowed; expected below engine.redlineRpm (${p.engine.redlineRpm} rpm)`,
    );
  }
  if (p.gearbox.downshiftRpm >= p.gearbox.upshiftRpm) {
    throw new ValidationError(
      `${path}.gearbox.downshiftRpm`,
      `${path}.gearbox.downshiftRpm: ${p.gearbox.downshiftRpm} is not allowed; expected below gearbox.upshiftRpm (${p.gearbox.upshiftRpm} rpm)`,
    );
  }
}

/** Applies a checked patch to a copy of `base`, checks the relations, and returns the copy. */
export function applyPatch(base: CarParams, patch: ParamPatch, path = 'params'): CarParams {
  const out = cloneParams(base);
  for (const group of Object.keys(patch) as ParamGroup[]) {
    const entries = patch[group] as Record<string, unknown>;
    const target = out[group] as Record<string, unknown>;
    for (const key of Object.keys(entries)) {
      const v = entries[key];
      target[key] = Array.isArray(v)
        ? (v as unknown[]).map((x) => (Array.isArray(x) ? [...x] : x))
        : v;
    }
  }
  checkParamRelations(out, path);
  return out;
}
