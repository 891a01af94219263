/**
 * The setup codec: the user's setup is a preset plus the changes from it, kept in the URL
 * fragment (so that a link reproduces it), in local storage (so that a reload keeps it) and in
 * JSON files (the scenario format's `preset` and `params`, so the CLI can run an exported file).
 *
 * Pure and DOM-free. Every decoder takes untrusted input and never throws: a bad part (wrong
 * type, out of range, unknown or forbidden key, malformed encoding, oversized input) is left
 * out, reported in `ignored` with the validator's message naming the field, the value and the
 * allowed range, and everything else applies.
 *
 * Link format, version 1 (`&`-separated `name=value`, each side percent-encoded):
 *
 *     v=1&preset=hatchback&chassis.massKg=1000&model.drag=0&gearbox.ratios=3.2,2,1.4
 *       &engine.torqueCurve=1000:110,3500:153,6500:110
 *
 * numbers as the shortest text that reads back to the same double; booleans 1/0 (true/false
 * are read too); choices as their option; lists comma-separated; curves as `x:y` pairs
 * comma-separated. Only changes from the preset are written, in schema order.
 */
import { listParams, type ParamPatch } from 'car-physics-engine';
import { isPlainObject, type ParamSpec, show, specOf } from 'car-physics-engine/schema';
import {
  Collector,
  type DecodedSetup,
  FRAGMENT_VERSION,
  type IgnoredPart,
  MAX_ENTRIES,
  MAX_ENTRY_CHARS,
  MAX_FRAGMENT_CHARS,
  MAX_JSON_CHARS,
  SCENARIO_ONLY_FIELDS,
  STORAGE_KEY,
  type Setup,
  clip,
  hasOwn,
  nothing,
} from './setup-core';
import { cloneValue } from './param-values';

export {
  type DecodedSetup,
  FRAGMENT_VERSION,
  type IgnoredPart,
  MAX_ENTRIES,
  MAX_ENTRY_CHARS,
  MAX_FRAGMENT_CHARS,
  MAX_JSON_CHARS,
  MAX_REPORTED,
  STORAGE_KEY,
  type Setup,
  changeCount,
  changedPaths,
  diffParams,
  paramsOf,
  setupOf,
} from './setup-core';

/* ------------------------------------------------------------------------------------------ */
/* Link fragment                                                                               */
/* ------------------------------------------------------------------------------------------ */

/** Percent-encodes, keeping `,` and `:` (safe in a fragment) readable. */
function enc(s: string): string {
  return encodeURIComponent(s).replace(/%2C/g, ',').replace(/%3A/g, ':');
}

/** Shortest text that reads back to the same double (−0 is written as 0). */
const numText = (n: number): string => String(n);

function formatValue(spec: ParamSpec, v: unknown): string {
  switch (spec.kind) {
    case 'number':
      return numText(v as number);
    case 'boolean':
      return v ? '1' : '0';
    case 'choice':
      return String(v);
    case 'list':
      return (v as number[]).map(numText).join(',');
    case 'curve':
      return (v as [number, number][]).map(([x, y]) => `${numText(x)}:${numText(y)}`).join(',');
  }
}

const NUMBER_TEXT = /^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$/;

/**
 * A decimal number (`12`, `-0.5`, `1e3`; no hex, no `Infinity`, no blanks), or the text
 * itself, so that the validator names the text in its message.
 */
export function readNumberText(s: string): number | string {
  return NUMBER_TEXT.test(s) ? Number(s) : s;
}
const readNumber = readNumberText;

function parseValue(spec: ParamSpec, s: string): unknown {
  switch (spec.kind) {
    case 'number':
      return readNumber(s);
    case 'boolean':
      if (s === '1' || s === 'true') return true;
      if (s === '0' || s === 'false') return false;
      return s;
    case 'choice':
      return s;
    case 'list':
      return s === '' ? [] : s.split(',').map(readNumber);
    case 'curve':
      return s === ''
        ? []
        : s.split(',').map((pt) => {
            const xy = pt.split(':');
            return xy.length === 2 ? [readNumber(xy[0]!), readNumber(xy[1]!)] : pt;
          });
  }
}

/**
 * The link fragment of a setup, without the leading `#`: URL-safe (RFC 3986 fragment
 * characters only), and short (only the changes are written).
 */
export function encodeFragment(setup: Setup): string {
  const parts = [`v=${FRAGMENT_VERSION}`, `preset=${enc(setup.presetId)}`];
  for (const { group, key, spec } of listParams()) {
    const g = setup.changes[group] as Record<string, unknown> | undefined;
    if (g === undefined || !hasOwn(g, key)) continue;
    parts.push(`${group}.${key}=${enc(formatValue(spec, g[key]))}`);
  }
  return parts.join('&');
}

function safeDecode(s: string): string | undefined {
  try {
    return decodeURIComponent(s);
  } catch {
    return undefined;
  }
}

/**
 * Reads a setup from a link fragment (with or without the leading `#`). Never throws; an
 * empty fragment is the default preset with no changes. `source` names the input in messages
 * about the input as a whole ("link", "stored setup").
 */
export function decodeFragment(fragment: unknown, source = 'link'): DecodedSetup {
  try {
    if (typeof fragment !== 'string') {
      return nothing(source, `${source}: ${show(fragment)} is not allowed; expected text`);
    }
    const text = fragment.startsWith('#') ? fragment.slice(1) : fragment;
    if (text.length > MAX_FRAGMENT_CHARS) {
      return nothing(
        source,
        `${source}: the setup is ${text.length} characters long; at most ${MAX_FRAGMENT_CHARS} are read, so all of it was ignored`,
      );
    }
    const c = new Collector();
    const pieces = text === '' ? [] : text.split('&');
    if (pieces.length > MAX_ENTRIES) {
      c.ignore(
        source,
        `${source}: ${pieces.length} entries; only the first ${MAX_ENTRIES} are read`,
      );
      pieces.length = MAX_ENTRIES;
    }
    let presetSeen = false;
    for (const piece of pieces) {
      if (piece === '') continue;
      const eq = piece.indexOf('=');
      const rawName = eq < 0 ? piece : piece.slice(0, eq);
      const name = safeDecode(rawName);
      const shownName = clip(name ?? rawName);
      if (piece.length > MAX_ENTRY_CHARS) {
        c.ignore(
          shownName,
          `${shownName}: the entry is ${piece.length} characters long; at most ${MAX_ENTRY_CHARS} are read`,
        );
        continue;
      }
      const value = eq < 0 ? undefined : safeDecode(piece.slice(eq + 1));
      if (name === undefined || (eq >= 0 && value === undefined)) {
        // Reported under the parameter's own path where the name is one, as every other report
        // about a parameter is (the panel and the damaged-link property look there).
        const dot = name === undefined ? -1 : name.indexOf('.');
        const known =
          name !== undefined && dot > 0 && specOf(name.slice(0, dot), name.slice(dot + 1));
        c.ignore(
          known ? `params.${name}` : shownName,
          `${shownName}: malformed percent-encoding in "${clip(piece)}"`,
        );
        continue;
      }
      if (value === undefined) {
        c.ignore(shownName, `${shownName}: no value; expected ${shownName}=value`);
        continue;
      }
      if (name === 'v') {
        if (value !== String(FRAGMENT_VERSION)) {
          c.ignore('v', `v: ${show(value)} is not a known version; read as version 1`);
        }
        continue;
      }
      if (name === 'preset') {
        if (presetSeen) c.ignore('preset', 'preset: given more than once; the first is used');
        else c.setPreset('preset', value);
        presetSeen = true;
        continue;
      }
      const dot = name.indexOf('.');
      if (dot < 0) {
        c.ignore(
          shownName,
          `${shownName}: unknown entry; expected v, preset or group.key (like chassis.massKg)`,
        );
        continue;
      }
      const group = name.slice(0, dot);
      const key = name.slice(dot + 1);
      const spec = specOf(group, key);
      c.offer('params', group, key, spec === undefined ? value : parseValue(spec, value));
    }
    return c.finish('params');
  } catch (e) {
    return nothing(
      source,
      `${source}: could not be read (${e instanceof Error ? e.name : 'error'})`,
    );
  }
}

/* ------------------------------------------------------------------------------------------ */
/* Local storage                                                                               */
/* ------------------------------------------------------------------------------------------ */

/** The string kept in local storage for a setup (the link format). */
export function encodeStorage(setup: Setup): string {
  return encodeFragment(setup);
}

/** Reads a stored setup; `null` (nothing stored) is the default preset. Never throws. */
export function decodeStorage(stored: unknown): DecodedSetup {
  return decodeFragment(stored ?? '', 'stored setup');
}

/** The part of the Web Storage API the codec uses (so that tests can pass a plain object). */
export interface SetupStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

/**
 * Reads the stored setup, or null when there is none or storage cannot be read (private
 * browsing, blocked cookies). Never throws.
 */
export function loadStoredSetup(
  store: SetupStorage | null | undefined,
  key = STORAGE_KEY,
): DecodedSetup | null {
  let raw: string | null;
  try {
    raw = store ? store.getItem(key) : null;
  } catch {
    return null;
  }
  return raw === null ? null : decodeStorage(raw);
}

/** Stores a setup; false when storage refuses it (quota, privacy mode). Never throws. */
export function saveStoredSetup(
  store: SetupStorage | null | undefined,
  setup: Setup,
  key = STORAGE_KEY,
): boolean {
  try {
    if (!store) return false;
    store.setItem(key, encodeStorage(setup));
    return true;
  } catch {
    return false;
  }
}

/* ------------------------------------------------------------------------------------------ */
/* JSON files (the scenario format's preset and params)                                        */
/* ------------------------------------------------------------------------------------------ */

/** A setup as the scenario format writes it: `{ "preset": "...", "params": { group: { key } } }`. */
export interface SetupFile {
  preset: string;
  params: ParamPatch;
}

/** The scenario-shaped object of a setup (deep-copied). */
export function setupToObject(setup: Setup): SetupFile {
  return { preset: setup.presetId, params: diffPatchCopy(setup.changes) };
}

function diffPatchCopy(p: ParamPatch): ParamPatch {
  const out: Record<string, Record<string, unknown>> = {};
  for (const { group, key } of listParams()) {
    const g = p[group] as Record<string, unknown> | undefined;
    if (g !== undefined && hasOwn(g, key)) (out[group] ??= {})[key] = cloneValue(g[key]);
  }
  return out as ParamPatch;
}

/** A setup file's text: pretty-printed JSON that the CLI also reads as a scenario. */
export function encodeSetupJson(setup: Setup): string {
  return `${JSON.stringify(setupToObject(setup), null, 2)}\n`;
}

/**
 * Reads a setup from an untrusted object shaped like a scenario file (`preset`, `params`;
 * the other scenario fields are ignored with a note). Never throws. `source` names the input.
 */
export function decodeSetupObject(raw: unknown, source = 'file'): DecodedSetup {
  try {
    if (!isPlainObject(raw)) {
      return nothing(
        source,
        `${source}: ${show(raw)} is not allowed; expected an object with "preset" and "params"`,
      );
    }
    if (!hasOwn(raw, 'preset') && !hasOwn(raw, 'params')) {
      const fields = Object.keys(raw).slice(0, 5).map(clip);
      const has = fields.length === 0 ? 'it is empty' : `it has ${fields.join(', ')}`;
      return nothing(source, `${source}: not a setup; expected "preset" and "params", but ${has}`);
    }
    const c = new Collector();
    for (const field of Object.keys(raw)) {
      if (field === 'preset' || field === 'params') continue;
      const name = clip(field);
      c.ignore(
        name,
        SCENARIO_ONLY_FIELDS.has(field)
          ? `${name}: part of a scenario, not of a setup; ignored`
          : `${name}: unknown field; a setup has preset and params`,
      );
    }
    if (hasOwn(raw, 'preset')) c.setPreset('preset', raw.preset);
    if (hasOwn(raw, 'params')) {
      const params = raw.params;
      if (!isPlainObject(params)) {
        c.ignore(
          'params',
          `params: ${show(params)} is not allowed; expected an object of parameter groups`,
        );
      } else {
        for (const group of Object.keys(params)) {
          const entries = params[group];
          if (!c.checkGroup('params', group)) continue;
          if (!isPlainObject(entries)) {
            const gPath = `params.${group}`;
            c.ignore(
              gPath,
              `${gPath}: ${show(entries)} is not allowed; expected an object of ${group} parameters`,
            );
            continue;
          }
          for (const key of Object.keys(entries)) c.offer('params', group, key, entries[key]);
        }
      }
    }
    return c.finish('params');
  } catch (e) {
    return nothing(
      source,
      `${source}: could not be read (${e instanceof Error ? e.name : 'error'})`,
    );
  }
}

/** Reads a setup file's text (JSON). Never throws. */
export function decodeSetupJson(text: unknown, source = 'file'): DecodedSetup {
  if (typeof text !== 'string') {
    return nothing(source, `${source}: ${show(text)} is not allowed; expected text`);
  }
  if (text.length > MAX_JSON_CHARS) {
    return nothing(
      source,
      `${source}: ${text.length} characters; at most ${MAX_JSON_CHARS} are read, so all of it was ignored`,
    );
  }
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    const why = e instanceof Error ? e.message : 'unreadable';
    return nothing(source, `${source}: not valid JSON (${clipLine(why)})`);
  }
  return decodeSetupObject(raw, source);
}

const clipLine = (s: string): string => (s.length > 80 ? `${s.slice(0, 77)}...` : s);

/* ------------------------------------------------------------------------------------------ */
/* Page start                                                                                  */
/* ------------------------------------------------------------------------------------------ */

/** Where the starting setup came from. */
export type SetupSource = 'link' | 'storage' | 'default';

/**
 * The setup a page starts with: the link's when the fragment holds one (a shared link wins),
 * else the stored one, else the default preset. Never throws.
 */
export function initialSetup(
  fragment: string,
  stored: string | null,
): DecodedSetup & { readonly from: SetupSource } {
  const f = typeof fragment === 'string' && fragment.startsWith('#') ? fragment.slice(1) : fragment;
  if (typeof f === 'string' && f !== '') return { ...decodeFragment(f), from: 'link' };
  if (typeof stored === 'string') return { ...decodeStorage(stored), from: 'storage' };
  return { ...decodeFragment(''), from: 'default' };
}

/**
 * Lines telling the user what was left out, e.g. for the panel's `notes`:
 * `From the link, ignored: params.chassis.massKg: 99999 is not allowed; expected …`.
 */
export function ignoredNotes(ignored: readonly IgnoredPart[], from: string): string[] {
  return ignored.map((p) => `From the ${from}, ignored: ${p.message}`);
}
