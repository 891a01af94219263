// @vitest-environment happy-dom
/**
 * The panel's "Driver aids" and "Drivetrain" groups: every switch with its "what it does" on
 * show (the schema's description, tied to the control), the key that flips it, the folder's
 * introduction; a row that only matters with another setting is dimmed and says so; edits
 * go to the store, and bad input keeps the old value with a message.
 */
import { afterEach, beforeEach, describe, expect, test } from 'vitest';
import { SCHEMA } from '../../packages/car-physics-engine/src/physics/schema';
import { paramDescription } from '../../packages/car-physics-engine/src/physics/schema-text';
import { type Panel, mountPanel } from '../../src/ui/panel/panel';
import { appliesWhen } from '../../src/ui/panel/panel-descriptions';
import { SetupStore, type SetupChange } from '../../src/setup/setup-store';
import { choose } from './dom-helpers';

let container: HTMLElement;
let panel: Panel;
let store: SetupStore;
let changes: SetupChange[];

beforeEach(() => {
  container = document.createElement('div');
  document.body.appendChild(container);
  store = new SetupStore({ presetId: 'corvette' });
  changes = [];
  store.subscribe((c) => void changes.push(c));
  panel = mountPanel(container, { store });
});

afterEach(() => {
  panel.destroy();
  container.remove();
});

const row = (name: string): HTMLElement => {
  const el = container.querySelector<HTMLElement>(`[data-param="${name}"]`);
  if (!el) throw new Error(`no row for ${name}`);
  return el;
};

/** The description paragraph under a row (after its inline error line). */
function descriptionOf(name: string): HTMLElement {
  let el = row(name).nextElementSibling;
  while (el && !el.classList.contains('cp-desc')) {
    if (el.hasAttribute('data-param')) break;
    el = el.nextElementSibling;
  }
  if (!el?.classList.contains('cp-desc')) throw new Error(`no description under ${name}`);
  return el as HTMLElement;
}

function typeInto(input: HTMLInputElement, text: string): void {
  input.focus();
  input.value = text;
  input.dispatchEvent(new Event('input', { bubbles: true }));
  input.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
  input.blur();
}

describe('the aids group', () => {
  test('is open, titled, and introduced', () => {
    const folder = container.querySelector<HTMLElement>('.cp-group-aids')!;
    expect(folder).not.toBeNull();
    expect(folder.classList.contains('lil-closed')).toBe(false);
    expect(folder.querySelector('.lil-title')!.textContent).toBe('Driver aids');
    expect(folder.querySelector('.cp-group-intro')!.textContent).toContain('lights up');
  });

  test('shows every parameter’s description under its row, tied to its control', () => {
    for (const key of Object.keys(SCHEMA.aids)) {
      const name = `aids.${key}`;
      const desc = descriptionOf(name);
      expect(desc.textContent, name).toContain(paramDescription('aids', key));
      const control = row(name).querySelector('input, select')!;
      expect(control.getAttribute('aria-describedby'), name).toBe(desc.id);
      expect(container.querySelectorAll(`[id="${desc.id}"]`)).toHaveLength(1);
    }
  });

  test('names the key of each switch', () => {
    expect(descriptionOf('aids.abs').querySelector('kbd')!.textContent).toBe('1');
    expect(descriptionOf('aids.tcs').querySelector('kbd')!.textContent).toBe('2');
    expect(descriptionOf('aids.esc').querySelector('kbd')!.textContent).toBe('3');
    expect(descriptionOf('drivetrain.differential').querySelector('kbd')!.textContent).toBe('4');
  });

  test('a switch sends its patch to the store (cause panel), and the store’s change shows', () => {
    row('aids.abs').querySelector<HTMLInputElement>('input[type="checkbox"]')!.click();
    expect(changes).toHaveLength(1);
    expect(changes[0]!.cause).toBe('panel');
    expect(changes[0]!.changed).toEqual(['aids.abs']);
    expect(store.params.aids.abs).toBe(true);
    // A change from elsewhere (a key) is shown too.
    store.apply({ kind: 'params', patch: { aids: { esc: true } } }, 'keys', 'ESC on (3).');
    const esc = row('aids.esc').querySelector<HTMLInputElement>('input[type="checkbox"]')!;
    expect(esc.checked).toBe(true);
    expect(container.querySelector('.cp-status')!.textContent).toContain('aids.esc');
  });
});

describe('tuning keys of an aid', () => {
  test('are dimmed while their aid is off, and say so', () => {
    const tuning = Object.keys(SCHEMA.aids).filter((k) => appliesWhen('aids', k) !== undefined);
    for (const key of tuning) {
      const owner = appliesWhen('aids', key)!.key;
      expect(key.startsWith(owner), key).toBe(true);
      expect(row(`aids.${key}`).classList.contains('cp-inactive'), key).toBe(true);
      expect(descriptionOf(`aids.${key}`).textContent).toContain(`(aids.${owner})`);
    }
    // The switches themselves are never dimmed.
    for (const key of ['abs', 'tcs', 'esc']) {
      expect(appliesWhen('aids', key)).toBeUndefined();
      expect(row(`aids.${key}`).classList.contains('cp-inactive')).toBe(false);
    }
    for (const key of ['abs', 'tcs', 'esc']) {
      row(`aids.${key}`).querySelector<HTMLInputElement>('input[type="checkbox"]')!.click();
    }
    for (const key of tuning) {
      expect(row(`aids.${key}`).classList.contains('cp-inactive'), key).toBe(false);
    }
  });
});

describe('the drivetrain group', () => {
  test('describes its rows and dims the LSD’s while the differential is open', () => {
    const folder = container.querySelector<HTMLElement>('.cp-group-drivetrain')!;
    expect(folder.querySelector('.cp-group-intro')!.textContent).toContain('differential');
    expect(descriptionOf('drivetrain.differential').textContent).toContain('limited slip');
    for (const name of ['drivetrain.lsdPreloadNm', 'drivetrain.lsdLockingRatio']) {
      expect(row(name).classList.contains('cp-inactive'), name).toBe(true);
      expect(descriptionOf(name).textContent).toContain('Used only with the limited-slip');
    }
    expect(row('drivetrain.frontTorqueShare').classList.contains('cp-inactive')).toBe(true);

    choose(row('drivetrain.differential').querySelector('select')!, 'limitedSlip');
    expect(store.params.drivetrain.differential).toBe('limitedSlip');
    for (const name of ['drivetrain.lsdPreloadNm', 'drivetrain.lsdLockingRatio']) {
      expect(row(name).classList.contains('cp-inactive'), name).toBe(false);
      expect(descriptionOf(name).textContent).not.toContain('Used only');
    }
    choose(row('drivetrain.layout').querySelector('select')!, 'awd');
    expect(row('drivetrain.frontTorqueShare').classList.contains('cp-inactive')).toBe(false);
  });

  test('bad input keeps the old value with a visible message', () => {
    const input =
      row('drivetrain.lsdPreloadNm').querySelector<HTMLInputElement>('.lil-widget input')!;
    typeInto(input, '-50');
    expect(changes).toHaveLength(0);
    expect(store.params.drivetrain.lsdPreloadNm).toBe(SCHEMA.drivetrain.lsdPreloadNm.default);
    const err = row('drivetrain.lsdPreloadNm').nextElementSibling as HTMLElement;
    expect(err.classList.contains('cp-field-error')).toBe(true);
    expect(err.hidden).toBe(false);
    expect(err.textContent).toContain('Refused');
    expect(input.value).toBe(String(SCHEMA.drivetrain.lsdPreloadNm.default));
  });
});
