/**
 * The best-lap ghost as data and as a file: the poses of a lap every 10 ms of lap time with
 * its preset and lap time, and the versioned JSON it is stored (local storage) and exported
 * as. Pure and DOM-free. Parsing checks every field and names the first that is wrong with
 * its value and what is allowed; a ghost that does not check out is not used at all.
 *
 * File format, version 1:
 * `{ "format": "car-sandbox-ghost", "version": 1, "preset": "corvette", "lapTimeS": 36.512,
 *    "sectorsS": [12.1, 12.3, 12.1], "sampleDtS": 0.01, "x": […], "y": […], "heading": […] }`
 * with n = floor(lapTimeS / sampleDtS) + 1 samples (sample k at lap time k·sampleDtS), x and y
 * in m to the millimetre, heading in rad to 1e-4.
 */
import { findPreset } from 'car-physics-engine/schema';
import { MAX_TRACE_S, type PoseTrace, TRACE_DT_S } from './pose-trace';

/** The `format` field of a ghost file. */
export const GHOST_FORMAT = 'car-sandbox-ghost';
/** The version this code writes and reads. */
export const GHOST_VERSION = 1;
/** The local-storage key of the stored ghost. */
export const GHOST_STORAGE_KEY = 'car-sandbox:best-lap-ghost';
/** The largest |x| or |y| accepted, m. */
const MAX_COORD_M = 100_000;

/** A lap to race against. */
export interface Ghost {
  /** The preset the lap was driven on. */
  readonly presetId: string;
  /** Lap time, s, in (0, MAX_TRACE_S]. */
  readonly lapTimeS: number;
  /** Sector times, s (NaN where unknown). */
  readonly sectorsS: readonly [number, number, number];
  /** Sample interval, s of lap time (TRACE_DT_S). */
  readonly sampleDtS: number;
  /** Poses, one per sample: m, m, rad. */
  readonly xM: Float64Array;
  readonly yM: Float64Array;
  readonly headingRad: Float64Array;
}

/** The number of samples a lap of `lapTimeS` has at `dtS`. */
export function sampleCount(lapTimeS: number, dtS: number): number {
  return Math.floor(lapTimeS / dtS + 1e-9) + 1;
}

/** A ghost from a finished lap's trace (copies the samples; allocates). */
export function ghostFromTrace(
  trace: PoseTrace,
  presetId: string,
  lapTimeS: number,
  sectorsS: readonly [number, number, number],
): Ghost {
  // The trace's count can be one off the lap time's at a sample boundary: repeat the last pose.
  const n = sampleCount(lapTimeS, TRACE_DT_S);
  const xM = new Float64Array(n);
  const yM = new Float64Array(n);
  const headingRad = new Float64Array(n);
  const last = trace.length - 1;
  // Stryker disable next-line EqualityOperator: at k = n the writes fall past the Float64Arrays' end and are dropped; `>=` is killed.
  for (let k = 0; k < n; k++) {
    const j = Math.min(k, last);
    xM[k] = trace.x(j);
    yM[k] = trace.y(j);
    headingRad[k] = trace.heading(j);
  }
  return { presetId, lapTimeS, sectorsS, sampleDtS: TRACE_DT_S, xM, yM, headingRad };
}

const round = (v: number, step: number): number => Math.round(v / step) * step;
/** Rounds for the file, and prints without float noise (1.2300000000000002 → 1.23). */
const fixed = (v: number, digits: number): number =>
  Number(round(v, 10 ** -digits).toFixed(digits));

/** The ghost as the JSON object of the file format. */
export function ghostToObject(g: Ghost): Record<string, unknown> {
  const lapTimeS = fixed(g.lapTimeS, 4);
  // The rounded lap time decides the file's sample count (one more or less at a boundary).
  const n = sampleCount(lapTimeS, g.sampleDtS);
  const last = g.xM.length - 1;
  const col = (a: Float64Array, digits: number): number[] =>
    Array.from({ length: n }, (_, k) => fixed(a[Math.min(k, last)]!, digits));
  return {
    format: GHOST_FORMAT,
    version: GHOST_VERSION,
    preset: g.presetId,
    lapTimeS,
    sectorsS: g.sectorsS.map((s) => (Number.isFinite(s) ? fixed(s, 4) : null)),
    sampleDtS: g.sampleDtS,
    x: col(g.xM, 3),
    y: col(g.yM, 3),
    heading: col(g.headingRad, 4),
  };
}

/** The ghost as the file's text. */
export function ghostToJson(g: Ghost): string {
  return JSON.stringify(ghostToObject(g));
}

/** The result of parsing: the ghost, or what was wrong. */
export type GhostParse = { ghost: Ghost; error?: undefined } | { ghost?: undefined; error: string };

const describe = (v: unknown): string => {
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? `${v.slice(0, 40)}…` : v);
  if (Array.isArray(v)) return `an array of ${v.length}`;
  if (v === null) return 'null';
  if (typeof v === 'object') return 'an object';
  return String(v);
};

function numberArray(obj: Record<string, unknown>, name: string, n: number): Float64Array | string {
  const v = obj[name];
  if (!Array.isArray(v)) return `"${name}" is ${describe(v)}; it must be an array of numbers`;
  if (v.length !== n) {
    return `"${name}" has ${v.length} samples; the lap time and sample interval need ${n}`;
  }
  const out = new Float64Array(n);
  for (let k = 0; k < n; k++) {
    const e: unknown = v[k];
    // Stryker disable next-line ConditionalExpression: Number.isFinite is false for every non-number, so dropping the typeof check (`false`) refuses the same values with the same message; the others are killed.
    if (typeof e !== 'number' || !Number.isFinite(e) || Math.abs(e) > MAX_COORD_M) {
      return `"${name}[${k}]" is ${describe(e)}; it must be a number in [−${MAX_COORD_M}, ${MAX_COORD_M}]`;
    }
    out[k] = e;
  }
  return out;
}

/** Checks a parsed JSON value as a ghost file; names the first field that is wrong. */
export function parseGhost(value: unknown): GhostParse {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    return { error: `the file is ${describe(value)}; a ghost file is a JSON object` };
  }
  const o = value as Record<string, unknown>;
  if (o.format !== GHOST_FORMAT) {
    return { error: `"format" is ${describe(o.format)}; a ghost file has "${GHOST_FORMAT}"` };
  }
  if (o.version !== GHOST_VERSION) {
    return {
      error: `"version" is ${describe(o.version)}; this page reads version ${GHOST_VERSION}`,
    };
  }
  // Stryker disable next-line ConditionalExpression: findPreset compares ids with ===, so a non-string finds no preset and is refused with the same message without the typeof check (`false`); the others are killed.
  if (typeof o.preset !== 'string' || findPreset(o.preset) === undefined) {
    return { error: `"preset" is ${describe(o.preset)}; it must be the id of a preset` };
  }
  const lap = o.lapTimeS;
  // Stryker disable next-line ConditionalExpression: Number.isFinite is false for every non-number, so the typeof check (`false`) changes nothing; the others are killed.
  if (typeof lap !== 'number' || !Number.isFinite(lap) || lap <= 0 || lap > MAX_TRACE_S) {
    return { error: `"lapTimeS" is ${describe(lap)}; it must be a time in (0, ${MAX_TRACE_S}] s` };
  }
  if (o.sampleDtS !== TRACE_DT_S) {
    return { error: `"sampleDtS" is ${describe(o.sampleDtS)}; it must be ${TRACE_DT_S}` };
  }
  const sec = o.sectorsS;
  if (!Array.isArray(sec) || sec.length !== 3) {
    return { error: `"sectorsS" is ${describe(sec)}; it must be an array of 3 times (or null)` };
  }
  const sectors: number[] = [];
  for (let k = 0; k < 3; k++) {
    const s: unknown = sec[k];
    if (s === null) sectors.push(Number.NaN);
    else if (
      // Stryker disable next-line ConditionalExpression,LogicalOperator: Number.isFinite is false for a non-number and s > 0 && s ≤ lap is false for NaN and ±∞, so without the typeof check (`true`) or with `||` between the first two the same sectors pass; `s > 0`, `s <= lap` (→ true) and the other operators are killed.
      typeof s === 'number' &&
      Number.isFinite(s) &&
      s > 0 &&
      s <= lap
    )
      sectors.push(s);
    else {
      return {
        error: `"sectorsS[${k}]" is ${describe(s)}; it must be null or a time in (0, ${lap}] s`,
      };
    }
  }
  const n = sampleCount(lap, TRACE_DT_S);
  const xM = numberArray(o, 'x', n);
  if (typeof xM === 'string') return { error: xM };
  const yM = numberArray(o, 'y', n);
  if (typeof yM === 'string') return { error: yM };
  const headingRad = numberArray(o, 'heading', n);
  if (typeof headingRad === 'string') return { error: headingRad };
  return {
    ghost: {
      presetId: o.preset,
      lapTimeS: lap,
      sectorsS: sectors as unknown as readonly [number, number, number],
      sampleDtS: TRACE_DT_S,
      xM,
      yM,
      headingRad,
    },
  };
}

/** Parses a ghost file's text (JSON syntax errors included). */
export function parseGhostJson(text: string): GhostParse {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    return { error: `the file is not JSON (${e instanceof Error ? e.message : String(e)})` };
  }
  return parseGhost(value);
}

/** The part of the Web Storage API the ghost store uses. */
export interface GhostStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

/**
 * Reads the stored ghost: the ghost, null when none is stored, or what was wrong with the
 * stored value (which is then ignored).
 */
export function loadGhost(storage: GhostStorage | null): GhostParse | null {
  let text: string | null;
  try {
    // Stryker disable next-line OptionalChaining: without `?.` a null storage throws inside this try, whose catch returns null as well.
    text = storage?.getItem(GHOST_STORAGE_KEY) ?? null;
  } catch {
    return null;
  }
  if (text === null) return null;
  const r = parseGhostJson(text);
  return r.error === undefined ? r : { error: `The stored best lap was ignored: ${r.error}.` };
}

/** Stores the ghost (null: removes it); returns whether the storage took it. */
export function saveGhost(storage: GhostStorage | null, g: Ghost | null): boolean {
  // Stryker disable next-line ConditionalExpression: without this check a null storage throws inside the try below, whose catch returns false as well; `true` is killed.
  if (!storage) return false;
  try {
    if (g === null) storage.removeItem(GHOST_STORAGE_KEY);
    else storage.setItem(GHOST_STORAGE_KEY, ghostToJson(g));
    return true;
  } catch {
    return false;
  }
}
