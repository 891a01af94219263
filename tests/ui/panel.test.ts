// @vitest-environment happy-dom
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import {
  MODEL_CHAPTERS,
  PRESETS,
  presetParams,
} from '../../packages/car-physics-engine/src/physics/presets';
import {
  type CarParams,
  PARAM_GROUPS,
  defaultParams,
  listParams,
} from '../../packages/car-physics-engine/src/physics/schema';
import { paramDescription } from '../../packages/car-physics-engine/src/physics/schema-text';
import { type Panel, type PanelOptions, mountPanel } from '../../src/ui/panel/panel';
import { type Setup, decodeSetupObject, setupToObject } from '../../src/setup/setup-codec';
import { SetupStore } from '../../src/setup/setup-store';
import { choose } from './dom-helpers';

/* ------------------------------------------------------------------------------------------ */
/* Helpers                                                                                     */
/* ------------------------------------------------------------------------------------------ */

let container: HTMLElement;
let panel: Panel;
let calls: { params: CarParams; note: string }[];
let reply: string | undefined;
let saved: { name: string; text: string }[];
let store: SetupStore;

/**
 * Mounts the panel on a setup store that starts from `initial` (checked as the page checks a
 * link: the bad parts are left out and shown as notes). The test subscribes to the store
 * before the panel, as the App does: `calls` records every change, `reply` is its note.
 */
function mount(extra: Partial<Omit<PanelOptions, 'store'>> & { initial?: Setup } = {}): Panel {
  const { initial, notes = [], ...rest } = extra;
  const start = decodeSetupObject(initial ? setupToObject(initial) : {}, 'initial setup');
  store = new SetupStore(start);
  store.subscribe((c) => {
    calls.push({ params: c.params as CarParams, note: c.note });
    return reply;
  });
  panel = mountPanel(container, {
    store,
    saveFile: (name, text) => saved.push({ name, text }),
    notes: [...notes, ...start.ignored.map((i) => i.message)],
    ...rest,
  });
  return panel;
}

beforeEach(() => {
  container = document.createElement('div');
  document.body.appendChild(container);
  calls = [];
  reply = undefined;
  saved = [];
});

afterEach(() => {
  panel?.destroy();
  container.remove();
});

const row = (name: string): HTMLElement => {
  const el = container.querySelector<HTMLElement>(`[data-param="${name}"]`);
  if (!el) throw new Error(`no row for ${name}`);
  return el;
};

/** Types text into a row's number field and presses Enter, as a user would. */
function typeInto(input: HTMLInputElement, text: string): void {
  input.focus();
  input.value = text;
  input.dispatchEvent(new Event('input', { bubbles: true }));
  input.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
  input.blur();
}

const numberInput = (name: string): HTMLInputElement =>
  row(name).querySelector<HTMLInputElement>('.lil-widget input')!;

const statusText = (): string => container.querySelector('.cp-status')!.textContent ?? '';

/** The visible inline error right under a row (null when hidden). */
function fieldError(name: string): string | null {
  const r = row(name);
  const el =
    r.nextElementSibling?.classList.contains('cp-field-error') === true
      ? (r.nextElementSibling as HTMLElement)
      : r.querySelector<HTMLElement>('.cp-field-error');
  return el && !el.hidden ? (el.textContent ?? '') : null;
}

function button(text: string | RegExp): HTMLButtonElement {
  const all = Array.from(container.querySelectorAll<HTMLButtonElement>('button'));
  const b = all.find((x) =>
    typeof text === 'string' ? x.textContent?.includes(text) : text.test(x.textContent ?? ''),
  );
  if (!b) throw new Error(`no button ${String(text)}`);
  return b;
}

/** The text of the selected option (lil-gui's option values are its labels). */
const selectedText = (select: HTMLSelectElement): string =>
  select.options[select.selectedIndex]?.textContent ?? '';

/** The corvette (defaults) with edits made by hand: the independent expectation. */
function defaultsWith(edit: (p: CarParams) => void): CarParams {
  const p = defaultParams();
  edit(p);
  return p;
}

const lastCall = (): { params: CarParams; note: string } => {
  const c = calls[calls.length - 1];
  if (!c) throw new Error('onChange was not called');
  return c;
};

/* ------------------------------------------------------------------------------------------ */
/* Structure                                                                                   */
/* ------------------------------------------------------------------------------------------ */

describe('built from the schema', () => {
  test('every parameter has exactly one row, inside its group’s folder', () => {
    mount();
    const all = listParams();
    expect(container.querySelectorAll('[data-param]')).toHaveLength(all.length);
    for (const { group, key } of all) {
      const els = container.querySelectorAll(`[data-param="${group}.${key}"]`);
      expect(els, `${group}.${key}`).toHaveLength(1);
      const folder = (els[0] as HTMLElement).parentElement!.closest('.cp-group');
      const expected = group === 'model' ? 'cp-model' : `cp-group-${group}`;
      expect(folder?.classList.contains(expected), `${group}.${key} in ${expected}`).toBe(true);
    }
  });

  test('each row shows label and unit, and on hover the description and range', () => {
    mount();
    for (const { group, key, spec } of listParams()) {
      const el = row(`${group}.${key}`);
      const label = spec.unit ? `${spec.label} [${spec.unit}]` : spec.label;
      const title =
        spec.kind === 'list' || spec.kind === 'curve'
          ? el.querySelector<HTMLElement>('.lil-title')!.title
          : el.title;
      const shown =
        spec.kind === 'list' || spec.kind === 'curve'
          ? el.querySelector('.lil-title')!.textContent
          : el.querySelector('.lil-name')!.textContent;
      expect(shown).toContain(spec.label);
      if (spec.kind !== 'curve') expect(shown).toContain(label);
      expect(title).toContain(paramDescription(group, key));
      if (spec.kind === 'number') {
        expect(title).toContain(`Range ${spec.min} to ${spec.max}`);
        expect(title).toContain(`Preset value: ${String(spec.default)}`);
      }
      if (spec.kind === 'choice') expect(title).toContain(spec.options.join(', '));
    }
  });

  test('the groups appear in schema order, with the model switches first', () => {
    mount();
    const folders = Array.from(container.querySelectorAll('.lil-root > .lil-children > .lil-gui'));
    expect(folders[0]!.classList.contains('cp-model')).toBe(true);
    const order = folders
      .map((f) => PARAM_GROUPS.find((g) => f.classList.contains(`cp-group-${g}`)))
      .filter((g) => g !== undefined);
    expect(order).toEqual(PARAM_GROUPS.filter((g) => g !== 'model'));
  });

  test('every number row starts at the preset value', () => {
    mount({ initial: { presetId: 'hatchback', changes: {} } });
    const p = presetParams('hatchback');
    for (const { group, key, spec } of listParams()) {
      if (spec.kind !== 'number') continue;
      const v = (p[group] as Record<string, unknown>)[key];
      expect(Number(numberInput(`${group}.${key}`).value), `${group}.${key}`).toBe(v);
    }
  });
});

/* ------------------------------------------------------------------------------------------ */
/* Editing numbers                                                                             */
/* ------------------------------------------------------------------------------------------ */

describe('number entry', () => {
  test('an out-of-range value is refused with a visible message; the old value stays', () => {
    mount();
    const input = numberInput('chassis.massKg');
    typeInto(input, '20000');
    expect(calls).toHaveLength(0);
    expect(panel.getParams().chassis.massKg).toBe(1500);
    expect(input.value).toBe('1500');
    const err = fieldError('chassis.massKg');
    expect(err).toContain('20000 is not allowed');
    expect(err).toContain('500 to 10000 kg');
    expect(err).toContain('stays 1500 kg');
    expect(statusText()).toContain('500 to 10000 kg');
    expect(row('chassis.massKg').classList.contains('cp-invalid')).toBe(true);
  });

  test('text that is not a number is refused the same way', () => {
    mount();
    typeInto(numberInput('tyres.frictionCoefficient'), 'grippy');
    expect(calls).toHaveLength(0);
    expect(fieldError('tyres.frictionCoefficient')).toContain(
      '"grippy" is not allowed; expected a number from 0.05 to 2.5',
    );
    expect(panel.getParams().tyres.frictionCoefficient).toBe(1);
  });

  test('a valid value calls onChange once with the new params', () => {
    mount();
    typeInto(numberInput('chassis.massKg'), '1400');
    expect(calls).toHaveLength(1);
    expect(lastCall().params).toEqual(defaultsWith((p) => (p.chassis.massKg = 1400)));
    expect(lastCall().note).toContain('1400 kg');
    expect(panel.getParams().chassis.massKg).toBe(1400);
    expect(row('chassis.massKg').classList.contains('cp-changed')).toBe(true);
    expect(panel.getSetup()).toEqual({
      presetId: 'corvette',
      changes: { chassis: { massKg: 1400 } },
    });
  });

  test('a valid value after a refused one clears the message', () => {
    mount();
    typeInto(numberInput('chassis.massKg'), '1');
    expect(fieldError('chassis.massKg')).not.toBeNull();
    typeInto(numberInput('chassis.massKg'), '1600');
    expect(fieldError('chassis.massKg')).toBeNull();
    expect(panel.getParams().chassis.massKg).toBe(1600);
  });

  test('typing does not apply each keystroke (lil-gui would clamp "1" to 500)', () => {
    mount();
    const input = numberInput('chassis.massKg');
    input.focus();
    input.value = '1';
    input.dispatchEvent(new Event('input', { bubbles: true }));
    expect(calls).toHaveLength(0);
    expect(panel.getParams().chassis.massKg).toBe(1500);
  });

  test('a value that breaks a rule between parameters is refused, naming the rule', () => {
    mount();
    typeInto(numberInput('engine.redlineRpm'), '1000');
    expect(calls).toHaveLength(0);
    expect(fieldError('engine.redlineRpm')).toContain(
      'expected below engine.redlineRpm (1000 rpm)',
    );
    expect(panel.getParams().engine.redlineRpm).toBe(6000);
  });

  test('the note the app gives back is shown', () => {
    mount();
    reply = 'Stayed in 4th: the new ratios apply from the next shift.';
    typeInto(numberInput('gearbox.differentialRatio'), '3.9');
    expect(calls).toHaveLength(1);
    expect(statusText()).toContain(reply);
  });

  test('reset this parameter restores the preset value', () => {
    mount({ initial: { presetId: 'hatchback', changes: {} } });
    typeInto(numberInput('chassis.massKg'), '1200');
    const reset = row('chassis.massKg').querySelector<HTMLButtonElement>('.cp-reset')!;
    expect(reset.disabled).toBe(false);
    reset.click();
    expect(lastCall().params).toEqual(presetParams('hatchback'));
    expect(lastCall().note).toContain('reset to the preset’s 940 kg');
    expect(reset.disabled).toBe(true);
    expect(row('chassis.massKg').classList.contains('cp-changed')).toBe(false);
  });
});

describe('switches and choices', () => {
  test('a checkbox applies at once', () => {
    mount();
    row('model.drag').querySelector<HTMLInputElement>('input[type="checkbox"]')!.click();
    expect(lastCall().params).toEqual(defaultsWith((p) => (p.model.drag = false)));
  });

  test('a choice applies at once', () => {
    mount();
    choose(row('model.lateral').querySelector('select')!, 'dynamic');
    expect(lastCall().params).toEqual(defaultsWith((p) => (p.model.lateral = 'dynamic')));
    choose(row('drivetrain.layout').querySelector('select')!, 'awd');
    expect(lastCall().params.drivetrain.layout).toBe('awd');
  });
});

/* ------------------------------------------------------------------------------------------ */
/* The lecture's chapters                                                                      */
/* ------------------------------------------------------------------------------------------ */

describe('model chapters', () => {
  // The lecture's build-up, written out (independent of MODEL_CHAPTERS).
  const basic = {
    drive: 'constantForce',
    wheels: 'rolling',
    brakes: 'constantForce',
    weightTransfer: false,
    lateral: 'kinematic',
    drag: true,
    rollingResistance: true,
    frictionCircle: false,
    tyre: 'lecture',
  } as const;
  const ladder = [
    basic,
    { ...basic, weightTransfer: true },
    { ...basic, weightTransfer: true, drive: 'engine' },
    { ...basic, weightTransfer: true, drive: 'engine', wheels: 'slip', brakes: 'torque' },
    {
      ...basic,
      weightTransfer: true,
      drive: 'engine',
      wheels: 'slip',
      brakes: 'torque',
      lateral: 'blend',
    },
    defaultParams().model,
    // Beyond the lecture: the Magic Formula tyre on the full model.
    { ...defaultParams().model, tyre: 'magicFormula' },
  ];

  test('one click starts from basic linear dynamics, then each click adds a chapter', () => {
    mount();
    typeInto(numberInput('chassis.massKg'), '1300');
    button('start from chapter 1').click();
    expect(lastCall().params.model).toEqual(ladder[0]);
    expect(lastCall().params.chassis.massKg).toBe(1300);
    expect(lastCall().note).toContain('Basic linear dynamics');
    for (let i = 1; i < ladder.length; i++) {
      button('next chapter').click();
      expect(lastCall().params.model, `chapter ${i + 1}`).toEqual(ladder[i]);
      expect(lastCall().note).toContain(`Chapter ${i + 1} of ${ladder.length}`);
    }
    expect(button('next chapter').disabled).toBe(true);
    button('previous chapter').click();
    expect(lastCall().params.model).toEqual(ladder[ladder.length - 2]);
  });

  test('the chapter chooser jumps to a chapter and shows a custom mix', () => {
    mount();
    const select = container.querySelector<HTMLSelectElement>('.cp-chapter select')!;
    // The default car is the full model on the lecture's tyre: the chapter before the last.
    const last = MODEL_CHAPTERS.length;
    expect(last).toBe(7);
    expect(selectedText(select)).toBe(`6 · ${MODEL_CHAPTERS[5]!.title}`);
    expect(Array.from(select.options).map((o) => o.textContent)).toContain(
      '7 · Magic Formula tyre (beyond the lecture)',
    );
    choose(select, '3 · Engine force');
    expect(lastCall().params.model).toEqual(ladder[2]);
    row('model.drag').querySelector<HTMLInputElement>('input[type="checkbox"]')!.click();
    expect(selectedText(select)).toContain('custom mix');
    expect(container.querySelector('.cp-chapter-adds')!.textContent).toContain('custom mix');
  });

  test('chapter 7 switches the Magic Formula tyre on; its coefficients are in the Tyres group', () => {
    mount();
    const select = container.querySelector<HTMLSelectElement>('.cp-chapter select')!;
    choose(select, '7 · Magic Formula tyre (beyond the lecture)');
    expect(lastCall().params.model.tyre).toBe('magicFormula');
    expect(lastCall().note).toContain('Chapter 7 of 7');
    const tyres = container.querySelector('.cp-group-tyres')!;
    for (const key of [
      'mfLongB',
      'mfLongC',
      'mfLongE',
      'mfLatB',
      'mfLatC',
      'mfLatE',
      'loadSensitivity',
      'nominalLoadN',
    ]) {
      expect(tyres.querySelector(`[data-param="tyres.${key}"]`), key).not.toBeNull();
    }
    typeInto(numberInput('tyres.mfLongB'), '12');
    expect(lastCall().params.tyres.mfLongB).toBe(12);
    expect(lastCall().params.model.tyre).toBe('magicFormula');
  });
});

/* ------------------------------------------------------------------------------------------ */
/* Gear ratios                                                                                 */
/* ------------------------------------------------------------------------------------------ */

describe('gear ratios', () => {
  const gearInputs = (): HTMLInputElement[] =>
    Array.from(row('gearbox.ratios').querySelectorAll<HTMLInputElement>('.lil-number input'));

  test('one field per gear; editing one applies the list', () => {
    mount();
    expect(gearInputs().map((i) => Number(i.value))).toEqual([2.66, 1.78, 1.3, 1.0, 0.74, 0.5]);
    typeInto(gearInputs()[1]!, '1.9');
    expect(lastCall().params.gearbox.ratios).toEqual([2.66, 1.9, 1.3, 1.0, 0.74, 0.5]);
  });

  test('an out-of-range gear is refused with the range', () => {
    mount();
    typeInto(gearInputs()[0]!, '12');
    expect(calls).toHaveLength(0);
    expect(fieldError('gearbox.ratios')).toContain(
      '12 is not allowed; expected a number from 0.1 to 10',
    );
    expect(gearInputs()[0]!.value).toBe('2.66');
  });

  test('removing a gear applies and shows the app’s note; below one gear is refused', () => {
    mount();
    reply = 'The car was in 6th: now in 5th.';
    button('remove the top gear').click();
    expect(lastCall().params.gearbox.ratios).toEqual([2.66, 1.78, 1.3, 1.0, 0.74]);
    expect(gearInputs()).toHaveLength(5);
    expect(statusText()).toContain(reply);
    for (let n = 4; n >= 1; n--) button('remove the top gear').click();
    expect(panel.getParams().gearbox.ratios).toEqual([2.66]);
    const before = calls.length;
    button('remove the top gear').click();
    expect(calls).toHaveLength(before);
    expect(fieldError('gearbox.ratios')).toContain('expected a list of 1 to 10 numbers');
  });

  test('adding a gear appends a taller one', () => {
    mount();
    button('add a gear').click();
    const r = lastCall().params.gearbox.ratios;
    expect(r).toHaveLength(7);
    expect(r[6]).toBeLessThan(0.5);
    expect(gearInputs()).toHaveLength(7);
  });
});

/* ------------------------------------------------------------------------------------------ */
/* Torque curve                                                                                */
/* ------------------------------------------------------------------------------------------ */

describe('torque curve', () => {
  const rows = (): HTMLTableRowElement[] =>
    Array.from(row('engine.torqueCurve').querySelectorAll('tbody tr'));
  const cellInput = (i: number, axis: 'x' | 'y'): HTMLInputElement =>
    rows()[i]!.querySelector<HTMLInputElement>(`.cp-curve-${axis}`)!;
  const edit = (input: HTMLInputElement, text: string): void => {
    input.value = text;
    input.dispatchEvent(new Event('change', { bubbles: true }));
  };

  test('a table of the points', () => {
    mount();
    const shown = rows().map((_, i) => [
      Number(cellInput(i, 'x').value),
      Number(cellInput(i, 'y').value),
    ]);
    expect(shown).toEqual(defaultParams().engine.torqueCurve);
  });

  test('a valid edit applies; a non-increasing rpm is refused and the old value stays', () => {
    mount();
    edit(cellInput(2, 'y'), '440');
    expect(lastCall().params.engine.torqueCurve[2]).toEqual([2000, 440]);
    const n = calls.length;
    edit(cellInput(2, 'x'), '1200');
    expect(calls).toHaveLength(n);
    expect(fieldError('engine.torqueCurve')).toContain(
      "1200 is not allowed; expected an rpm above the previous point's 1500 (increasing)",
    );
    expect(cellInput(2, 'x').value).toBe('2000');
    edit(cellInput(0, 'y'), '6000');
    expect(fieldError('engine.torqueCurve')).toContain(
      '6000 is not allowed; expected a number from 0 to 5000 N·m',
    );
  });

  test('points can be added and removed', () => {
    mount();
    button('add a point').click();
    expect(lastCall().params.engine.torqueCurve).toHaveLength(14);
    expect(lastCall().params.engine.torqueCurve[13]).toEqual([6400, 393]);
    rows()[0]!.querySelector<HTMLButtonElement>('.cp-curve-remove')!.click();
    expect(lastCall().params.engine.torqueCurve[0]).toEqual([1500, 418]);
    expect(rows()).toHaveLength(13);
  });

  test('the live rpm is marked with the torque at that rpm', () => {
    mount();
    const readout = (): string => container.querySelector('.cp-curve-readout')!.textContent ?? '';
    panel.setLiveRpm(3000);
    expect(readout()).toContain('3000 rpm');
    expect(readout()).toContain('454 N·m');
    const live = rows().map((r) => r.classList.contains('cp-live'));
    expect(live.flatMap((on, i) => (on ? [i] : []))).toEqual([4, 5]);
    panel.setLiveRpm(4125); // halfway between 4000 (476) and 4250 (478)
    expect(readout()).toContain('477 N·m');
    panel.setLiveRpm(null);
    expect(readout()).not.toContain('rpm,');
    expect(rows().some((r) => r.classList.contains('cp-live'))).toBe(false);
  });
});

/* ------------------------------------------------------------------------------------------ */
/* Presets, resets, export, import                                                             */
/* ------------------------------------------------------------------------------------------ */

describe('setup', () => {
  const presetSelect = (): HTMLSelectElement =>
    container.querySelector<HTMLSelectElement>('.cp-preset select')!;

  test('choosing a preset resets every parameter to it and says so', () => {
    mount();
    typeInto(numberInput('chassis.massKg'), '1400');
    const hatch = PRESETS.find((p) => p.id === 'hatchback')!;
    choose(presetSelect(), hatch.name);
    expect(lastCall().params).toEqual(presetParams('hatchback'));
    expect(statusText()).toContain(hatch.name);
    expect(statusText()).toContain('every parameter reset');
    expect(statusText()).toContain('1 change dropped');
    expect(panel.getSetup()).toEqual({ presetId: 'hatchback', changes: {} });
    expect(Number(numberInput('chassis.massKg').value)).toBe(940);
  });

  test('reset to preset drops every change', () => {
    mount({ initial: { presetId: 'rally-gravel', changes: {} } });
    typeInto(numberInput('chassis.massKg'), '1300');
    typeInto(numberInput('tyres.frictionCoefficient'), '0.4');
    expect(container.querySelector('.cp-changes')!.textContent).toContain('2 changes');
    button('reset to preset').click();
    expect(lastCall().params).toEqual(presetParams('rally-gravel'));
    expect(statusText()).toContain('2 changes dropped');
    expect(container.querySelector('.cp-changes')!.textContent).toContain('No changes');
  });

  test('export saves the setup as a scenario-shaped JSON file', () => {
    mount();
    typeInto(numberInput('chassis.massKg'), '1400');
    button('export setup').click();
    expect(saved).toHaveLength(1);
    expect(saved[0]!.name).toBe('car-setup-corvette.json');
    expect(JSON.parse(saved[0]!.text)).toEqual({
      preset: 'corvette',
      params: { chassis: { massKg: 1400 } },
    });
  });

  test('import applies the good parts and lists what was ignored', () => {
    mount();
    const text = JSON.stringify({
      preset: 'hatchback',
      params: {
        chassis: { massKg: 99999, cgHeightM: 0.6 },
        __proto__: { x: 1 },
        aero: { wings: 1 },
      },
    });
    const d = panel.importSetupText(text, 'mine.json');
    expect(d.ignored).toHaveLength(2);
    const expected = presetParams('hatchback');
    expected.chassis.cgHeightM = 0.6;
    expect(lastCall().params).toEqual(expected);
    const s = statusText();
    expect(s).toContain('Imported mine.json');
    expect(s).toContain(
      'params.chassis.massKg: 99999 is not allowed; expected a number from 500 to 10000 kg',
    );
    expect(s).toContain('params.aero.wings: unknown parameter');
    expect(selectedText(presetSelect())).toBe(PRESETS.find((p) => p.id === 'hatchback')!.name);
  });

  test('import through the file picker', async () => {
    mount();
    const input = container.querySelector<HTMLInputElement>('input[type="file"]')!;
    const file = new File([JSON.stringify({ preset: 'rally-gravel' })], 'rally.json', {
      type: 'application/json',
    });
    Object.defineProperty(input, 'files', { value: [file], configurable: true });
    input.dispatchEvent(new Event('change'));
    await vi.waitFor(() => expect(calls).toHaveLength(1));
    expect(lastCall().params).toEqual(presetParams('rally-gravel'));
    expect(statusText()).toContain('Imported rally.json');
  });

  test('the starting setup and the notes given are shown', () => {
    mount({
      initial: { presetId: 'rally-gravel', changes: { chassis: { massKg: 1300 } } },
      notes: ['From the link, ignored: params.chassis.massKg: 1 is not allowed'],
    });
    expect(calls).toHaveLength(0);
    expect(panel.getParams().chassis.massKg).toBe(1300);
    expect(Number(numberInput('chassis.massKg').value)).toBe(1300);
    expect(statusText()).toContain('From the link, ignored');
  });

  test('an invalid starting setup is checked (by the decoder): the bad part is ignored and shown', () => {
    mount({ initial: { presetId: 'corvette', changes: { chassis: { massKg: -1 } } } });
    expect(panel.getParams()).toEqual(defaultParams());
    expect(statusText()).toContain('params.chassis.massKg: -1 is not allowed');
  });

  test('a setup from the store (a link) replaces every field', () => {
    mount();
    store.apply(
      {
        kind: 'setup',
        setup: { presetId: 'hatchback', changes: { tyres: { frictionCoefficient: 0.5 } } },
      },
      'link',
      'Setup from the link: every parameter set to it.',
    );
    const expected = presetParams('hatchback');
    expected.tyres.frictionCoefficient = 0.5;
    expect(lastCall().params).toEqual(expected);
    expect(Number(numberInput('tyres.frictionCoefficient').value)).toBe(0.5);
    expect(container.querySelectorAll('[data-param="gearbox.ratios"] .lil-number')).toHaveLength(5);
    expect(statusText()).toContain('Setup from the link');
  });

  test('shows the parts a decoder ignored; the store refuses an invalid setup outright', () => {
    mount();
    store.apply(
      {
        kind: 'setup',
        setup: { presetId: 'corvette', changes: { chassis: { massKg: 1400 } } },
        ignored: [{ path: 'params.aero.wings', message: 'params.aero.wings: unknown parameter' }],
      },
      'link',
      'Setup from the link',
    );
    expect(lastCall().params).toEqual(defaultsWith((p) => (p.chassis.massKg = 1400)));
    const s = statusText();
    expect(s).toContain('Setup from the link');
    expect(s).toContain('Ignored: params.aero.wings: unknown parameter');
    const n = calls.length;
    expect(() =>
      store.apply(
        { kind: 'setup', setup: { presetId: 'corvette', changes: { chassis: { cgHeightM: 9 } } } },
        'link',
        'bad',
      ),
    ).toThrow(/cgHeightM: 9 is not allowed/);
    expect(calls).toHaveLength(n);
    expect(panel.getParams().chassis.massKg).toBe(1400);
  });

  test('a change from the keys shows in the panel, once, with what changed', () => {
    mount();
    store.apply({ kind: 'params', patch: { gearbox: { autoShift: false } } }, 'keys', 'T');
    expect(calls).toHaveLength(1);
    expect(statusText()).toBe('Changed from the keyboard: automatic (gearbox.autoShift) → off.');
    const box = row('gearbox.autoShift').querySelector<HTMLInputElement>('input[type="checkbox"]')!;
    expect(box.checked).toBe(false);
  });

  test('a file that is not a setup changes nothing and says, once, what was wrong', () => {
    mount();
    typeInto(numberInput('chassis.massKg'), '1400');
    const n = calls.length;
    panel.importSetupText('{"name": "car-physics-sandbox", "version": "0.1.0"}', 'package.json');
    expect(calls).toHaveLength(n);
    const lines = Array.from(container.querySelectorAll('.cp-status-line')).map(
      (p) => p.textContent,
    );
    expect(lines).toEqual([
      'Not imported: package.json: not a setup; expected "preset" and "params", but it has name, version. The setup is unchanged.',
    ]);
    panel.importSetupText('this is not json', 'notes.txt');
    expect(calls).toHaveLength(n);
    expect(statusText()).toMatch(
      /^Not imported: notes\.txt: not valid JSON \(.*\)\. The setup is unchanged\.$/,
    );
    expect(panel.getParams().chassis.massKg).toBe(1400);
  });

  test('keys typed in the panel do not reach the page', () => {
    mount();
    const seen: string[] = [];
    const onKey = (e: KeyboardEvent): void => void seen.push(e.key);
    window.addEventListener('keydown', onKey);
    const input = container.querySelector<HTMLInputElement>('.cp-curve-x')!;
    input.dispatchEvent(new KeyboardEvent('keydown', { key: 'w', bubbles: true }));
    window.removeEventListener('keydown', onKey);
    expect(seen).toEqual([]);
  });

  test('destroy removes the panel', () => {
    mount();
    panel.destroy();
    expect(container.children).toHaveLength(0);
  });
});
