/**
 * The setups the lab can compare: the page's current setup, every preset, and the current
 * setup with the model switches of one lecture chapter (how the same car measures as the model
 * is built up), and the current setup with one number changed (`change:group.key=value`, made
 * by the user; what a change does; also `change:aids.abs=false` or
 * `change:drivetrain.differential=locked` for a switch or a choice, which the lessons' "try
 * changing" adds as a shadow car). A choice is a string id (`current`, `preset:ID`,
 * `chapter:ID`, `change:…`, or `none`), as
 * the pickers' <select> values hold it; `resolveLabSetup` turns it into a setup to run.
 */
import type { LabJobSetup } from '../../lab/lab-job';
import { type CarParams, listParams, PRESETS } from 'car-physics-engine';
import {
  applyPatch,
  findPreset,
  MODEL_CHAPTERS,
  parseParamPatch,
  presetParams,
} from 'car-physics-engine/schema';
import { changedNames } from '../../setup/setup-store';

/** What the lab reads of the page's setup (the SetupStore has it). */
export interface LabSetupSource {
  readonly presetId: string;
  readonly params: Readonly<CarParams>;
}

/** One entry of a setup picker. */
export interface LabSetupChoice {
  /** The <option> value. */
  readonly id: string;
  /** What the option says. */
  readonly text: string;
  /** Its group in the picker (an <optgroup>), or '' for none. */
  readonly group: string;
}

/** The "no setup" choice. */
export const NO_SETUP = 'none';

/** A preset's name without its note in brackets ("Corvette C5 (the lecture)" → "Corvette C5"). */
export const shortName = (name: string): string => name.replace(/\s*\(.*\)\s*$/, '');

/** A number parameter the lab can change: its dotted name and what the picker says. */
export interface LabNumberParam {
  readonly name: string;
  readonly text: string;
}

/** Every number parameter, in schema order ("chassis: mass (kg)"). */
export function labNumberParams(): LabNumberParam[] {
  return listParams()
    .filter(({ spec }) => spec.kind === 'number')
    .map(({ group, key, spec }) => ({
      name: `${group}.${key}`,
      text: `${group}: ${spec.label}${spec.unit ? ` (${spec.unit})` : ''}`,
    }));
}

/** The choice id of the current setup with parameter `name` (dotted) at `value`. */
export const changeChoiceId = (name: string, value: number): string => `change:${name}=${value}`;

/**
 * The parameter and value of a `change:` id, with the label it shows; null for another id.
 * The value is read as the parameter's kind takes it: `true`/`false` for a switch (shown on,
 * off), an option's name for a choice, a number otherwise.
 */
function parseChange(id: string): {
  group: string;
  key: string;
  value: number | boolean | string;
  kind: string | undefined;
  label: string;
} | null {
  const m = /^change:([A-Za-z]+)\.([A-Za-z]+)=(.+)$/.exec(id);
  if (!m) return null;
  const [, group, key, text] = m as unknown as [string, string, string, string];
  const spec = listParams().find((p) => p.group === group && p.key === key)?.spec;
  let value: number | boolean | string;
  let shown: string;
  if (spec?.kind === 'boolean') {
    value = text === 'true' ? true : text === 'false' ? false : text;
    shown = value === true ? 'on' : value === false ? 'off' : text;
  } else if (spec?.kind === 'choice') {
    value = text;
    shown = text;
  } else {
    value = Number(text);
    shown = `${value}${spec?.unit ? ` ${spec.unit}` : ''}`;
  }
  const label = spec ? `Current, ${group} ${spec.label} ${shown}` : id;
  return { group, key, value, kind: spec?.kind, label };
}

/**
 * Every choice a picker offers, for the page's setup as it is now, with the `change:` choices
 * the user made (`variants`).
 */
export function labSetupChoices(
  source: LabSetupSource,
  variants: readonly string[] = [],
): LabSetupChoice[] {
  const changes = changedNames(presetParams(source.presetId), source.params as CarParams).length;
  const preset = findPreset(source.presetId);
  const base = preset ? shortName(preset.name) : source.presetId;
  const current =
    changes === 0
      ? `The current setup (${base})`
      : `The current setup (${base}, ${changes} change${changes === 1 ? '' : 's'})`;
  return [
    { id: NO_SETUP, text: '— none —', group: '' },
    { id: 'current', text: current, group: '' },
    ...PRESETS.map((p) => ({ id: `preset:${p.id}`, text: shortName(p.name), group: 'Presets' })),
    ...MODEL_CHAPTERS.map((ch, i) => ({
      id: `chapter:${ch.id}`,
      text: `Chapter ${i + 1}: ${ch.title}`,
      group: 'The current setup at a lecture chapter',
    })),
    ...variants.flatMap((id) => {
      const c = parseChange(id);
      return c ? [{ id, text: c.label, group: 'The current setup with one change' }] : [];
    }),
  ];
}

/**
 * The setup a choice stands for, with its short label; null for "none"; a sentence saying why
 * for a choice that is not one (or a chapter whose switches the current setup cannot take).
 */
export function resolveLabSetup(
  id: string,
  source: LabSetupSource,
  dtS: number,
): LabJobSetup | null | string {
  if (id === NO_SETUP) return null;
  if (id === 'current') {
    return {
      label: 'Current setup',
      setup: { presetId: source.presetId, params: structuredClone(source.params), dtS },
    };
  }
  if (id.startsWith('preset:')) {
    const preset = findPreset(id.slice('preset:'.length));
    if (!preset) return `there is no preset "${id.slice(7)}"`;
    return {
      label: shortName(preset.name),
      setup: { presetId: preset.id, params: presetParams(preset.id), dtS },
    };
  }
  if (id.startsWith('chapter:')) {
    const i = MODEL_CHAPTERS.findIndex((ch) => ch.id === id.slice('chapter:'.length));
    const ch = MODEL_CHAPTERS[i];
    if (!ch) return `there is no lecture chapter "${id.slice(8)}"`;
    try {
      const params = applyPatch(
        source.params as CarParams,
        parseParamPatch({ model: { ...ch.model } }, 'chapter'),
      );
      return {
        label: `Chapter ${i + 1}: ${ch.title}`,
        setup: { presetId: source.presetId, params, dtS },
      };
    } catch (e) {
      return `chapter ${i + 1} does not fit the current setup: ${e instanceof Error ? e.message : e}`;
    }
  }
  const change = parseChange(id);
  if (change) {
    const { group, key, value, kind, label } = change;
    if (kind !== 'boolean' && kind !== 'choice') {
      if (!labNumberParams().some((p) => p.name === `${group}.${key}`)) {
        return `there is no number parameter "${group}.${key}"`;
      }
      if (typeof value !== 'number' || !Number.isFinite(value))
        return `${label}: the value is not a number`;
    }
    try {
      const params = applyPatch(
        source.params as CarParams,
        parseParamPatch({ [group]: { [key]: value } }, 'change'),
      );
      return { label, setup: { presetId: source.presetId, params, dtS } };
    } catch (e) {
      return `${label} is refused: ${e instanceof Error ? e.message : e}`;
    }
  }
  return `"${id}" is not a setup`;
}
