/**
 * The core of the setup codec: the setup's types, its diff against a preset, and the collector
 * that every decoder (link, storage, JSON file) feeds, which keeps what checks out and says why
 * it left out the rest. Pure and DOM-free; never throws on what it is given.
 */
import {
  type CarParams,
  DEFAULT_PRESET,
  listParams,
  type ParamPatch,
  PRESETS,
  ValidationError,
} from 'car-physics-engine';
import {
  applyPatch,
  checkValue,
  fail,
  findPreset,
  PARAM_GROUPS,
  presetParams,
  SCHEMA,
  show,
  specOf,
} from 'car-physics-engine/schema';
import { cloneValue, sameValue, valueAt } from './param-values';

/** The current setup: a preset and the changes from it. */
export interface Setup {
  /** Id of one of `PRESETS`. */
  readonly presetId: string;
  /** Parameters whose value differs from the preset's (a clean, validated patch). */
  readonly changes: ParamPatch;
}

/** A part of the input that was left out, and why (one line for the user). */
export interface IgnoredPart {
  /** The field, as a dotted path (`params.chassis.massKg`), or the input as a whole (`link`). */
  readonly path: string;
  /** The reason, naming the field, the value and the allowed range. */
  readonly message: string;
}

/** What a decoder returns: the setup that applies, its parameters, and what was left out. */
export interface DecodedSetup {
  readonly setup: Setup;
  /** The preset with the accepted changes applied; always valid. */
  readonly params: CarParams;
  readonly ignored: readonly IgnoredPart[];
  /**
   * Set when the input as a whole could not be read as a setup (not JSON, not an object,
   * too long, no "preset" or "params"): why, in one line. The setup is then the default
   * preset unchanged, and an import should change nothing.
   */
  readonly unreadable?: string;
}

/** Version written into links (`v=1`). */
export const FRAGMENT_VERSION = 1;
/**
 * Longest link fragment or stored string read, characters. A full setup with a 64-point
 * curve and 17-digit numbers stays under 6 000; anything longer is not ours.
 */
export const MAX_FRAGMENT_CHARS = 16_384;
/** Longest single `name=value` entry read, characters (a 64-point curve fits in 3 000). */
export const MAX_ENTRY_CHARS = 4_096;
/** Most `name=value` entries read from a link; the schema has about 50 parameters. */
export const MAX_ENTRIES = 256;
/** Longest setup file read, characters (a pretty-printed full setup is under 10 000). */
export const MAX_JSON_CHARS = 262_144;
/** Most ignored parts listed one by one; the rest are counted in one last line. */
export const MAX_REPORTED = 50;
/** Key under which the page keeps the setup in local storage. */
export const STORAGE_KEY = 'car-physics-sandbox.setup.v1';

/** Names that must never become object keys, whatever the input says. */
export const FORBIDDEN_NAMES: ReadonlySet<string> = new Set([
  '__proto__',
  'constructor',
  'prototype',
]);

/** Top-level fields of a scenario file that are not part of a setup (read, then ignored). */
export const SCENARIO_ONLY_FIELDS: ReadonlySet<string> = new Set([
  'initial',
  'controls',
  'test',
  'duration',
  'dt',
]);

export const hasOwn = (o: object, k: string): boolean => Object.prototype.hasOwnProperty.call(o, k);

/** A name cut for an error message (keys in hostile input can be huge). */
export const clip = (name: string): string => (name.length > 40 ? `${name.slice(0, 37)}...` : name);

/** The parameters of `params` that differ from `base`, as a patch (deep-copied, schema order). */
export function diffParams(base: CarParams, params: CarParams): ParamPatch {
  const out: Record<string, Record<string, unknown>> = {};
  for (const { group, key } of listParams()) {
    const v = valueAt(params, group, key);
    if (!sameValue(valueAt(base, group, key), v)) (out[group] ??= {})[key] = cloneValue(v);
  }
  return out as ParamPatch;
}

/** The setup of `params` relative to preset `presetId` (which must exist). */
export function setupOf(presetId: string, params: CarParams): Setup {
  return { presetId, changes: diffParams(presetParams(presetId), params) };
}

/**
 * The parameters of a setup: the preset with the changes applied. Throws for an unknown
 * preset or an invalid change (a setup from a decoder is always valid); use
 * `decodeSetupObject` for untrusted setups.
 */
export function paramsOf(setup: Setup): CarParams {
  return applyPatch(presetParams(setup.presetId), setup.changes);
}

/** Number of changed parameters in a setup. */
export function changeCount(setup: Setup): number {
  let n = 0;
  for (const g of Object.keys(setup.changes)) {
    n += Object.keys(setup.changes[g as keyof ParamPatch] ?? {}).length;
  }
  return n;
}

/** The dotted names (`chassis.massKg`) of the changed parameters, in schema order. */
export function changedPaths(setup: Setup): string[] {
  const out: string[] = [];
  for (const { group, key } of listParams()) {
    const g = setup.changes[group] as Record<string, unknown> | undefined;
    if (g !== undefined && hasOwn(g, key)) out.push(`${group}.${key}`);
  }
  return out;
}

/* ------------------------------------------------------------------------------------------ */
/* Decoding: one collector shared by every format                                              */
/* ------------------------------------------------------------------------------------------ */

interface Entry {
  readonly group: string;
  readonly key: string;
  readonly path: string;
  readonly value: unknown;
}

/** Gathers accepted entries and ignored parts; builds the result. Never throws. */
export class Collector {
  readonly entries: Entry[] = [];
  readonly ignored: IgnoredPart[] = [];
  private dropped = 0;
  private readonly seen = new Set<string>();
  presetId = DEFAULT_PRESET;

  ignore(path: string, message: string): void {
    if (this.ignored.length < MAX_REPORTED) this.ignored.push({ path, message });
    else this.dropped++;
  }

  /** Ignores a ValidationError's field, or any other error as "could not be read". */
  ignoreError(path: string, e: unknown): void {
    if (e instanceof ValidationError) this.ignore(e.path, e.message);
    else this.ignore(path, `${path}: could not be read (${e instanceof Error ? e.name : 'error'})`);
  }

  setPreset(path: string, raw: unknown): void {
    if (typeof raw === 'string' && findPreset(raw) !== undefined && !FORBIDDEN_NAMES.has(raw)) {
      this.presetId = raw;
      return;
    }
    try {
      fail(path, raw, `one of ${PRESETS.map((p) => `"${p.id}"`).join(', ')}`);
    } catch (e) {
      this.ignoreError(path, e);
    }
  }

  /** True for a known group; otherwise says why the group is ignored. */
  checkGroup(root: string, group: string): boolean {
    const gPath = `${root}.${clip(group)}`;
    if (FORBIDDEN_NAMES.has(group)) {
      this.ignore(gPath, `${gPath}: not a parameter group (a reserved name, ignored)`);
      return false;
    }
    if (!hasOwn(SCHEMA, group)) {
      this.ignore(
        gPath,
        `${gPath}: unknown parameter group; expected one of ${PARAM_GROUPS.join(', ')}`,
      );
      return false;
    }
    return true;
  }

  /** Checks one `group.key = value` against the schema; keeps it or says why not. */
  offer(root: string, group: string, key: string, raw: unknown): void {
    if (!this.checkGroup(root, group)) return;
    const path = `${root}.${group}.${clip(key)}`;
    if (FORBIDDEN_NAMES.has(key)) {
      this.ignore(path, `${path}: not a parameter (a reserved name, ignored)`);
      return;
    }
    const spec = specOf(group, key);
    if (spec === undefined) {
      const keys = Object.keys(SCHEMA[group as keyof typeof SCHEMA]).join(', ');
      this.ignore(path, `${path}: unknown parameter; ${group} has ${keys}`);
      return;
    }
    if (this.seen.has(path)) {
      this.ignore(path, `${path}: given more than once; the first value is used`);
      return;
    }
    this.seen.add(path);
    try {
      this.entries.push({ group, key, path, value: checkValue(path, spec, raw) });
    } catch (e) {
      this.ignoreError(path, e);
    }
  }

  /**
   * Applies the accepted entries to the preset. An entry that breaks a rule between
   * parameters (idle below redline, downshift below upshift) is left out: the one the error
   * names if it was given, otherwise the given partner whose removal clears the error.
   */
  finish(root: string): DecodedSetup {
    const base = presetParams(this.presetId);
    const entries = [...this.entries];
    let params: CarParams;
    for (;;) {
      try {
        params = applyPatch(base, toPatch(entries), root);
        break;
      } catch (e) {
        if (!(e instanceof ValidationError) || entries.length === 0) {
          // Cannot happen (presets are valid, entries are checked); keep the page alive anyway.
          this.ignoreError(root, e);
          entries.length = 0;
          params = base;
          break;
        }
        let i = entries.findIndex((en) => en.path === e.path);
        let message = e.message;
        if (i < 0) {
          i = findPartner(base, entries, e.path, root);
          message = `${entries[i]!.path}: ${show(entries[i]!.value)} is not allowed here; ${e.message}`;
        }
        const [gone] = entries.splice(i, 1);
        this.ignore(gone!.path, message);
      }
    }
    if (this.dropped > 0) {
      this.ignored.push({ path: root, message: `… and ${this.dropped} more ignored parts` });
    }
    const setup: Setup = { presetId: this.presetId, changes: diffParams(base, params) };
    return { setup, params, ignored: this.ignored };
  }
}

function toPatch(entries: readonly Entry[]): ParamPatch {
  const out: Record<string, Record<string, unknown>> = {};
  for (const en of entries) (out[en.group] ??= {})[en.key] = en.value;
  return out as ParamPatch;
}

/** The entry whose removal clears the relation error at `path` (last resort: the last one). */
function findPartner(base: CarParams, entries: Entry[], path: string, root: string): number {
  for (let i = entries.length - 1; i >= 0; i--) {
    const rest = entries.filter((_, j) => j !== i);
    try {
      applyPatch(base, toPatch(rest), root);
      return i;
    } catch (e) {
      if (!(e instanceof ValidationError) || e.path !== path) return i;
    }
  }
  return entries.length - 1;
}

/** The result for input that could not be read at all: the default preset, nothing changed. */
export function nothing(path: string, message: string): DecodedSetup {
  const c = new Collector();
  c.ignore(path, message);
  return { ...c.finish('params'), unreadable: message };
}
