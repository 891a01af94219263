/**
 * The "Shadow cars" part of the Compare section (docs/page.md#recording-a-drive): a picker of
 * setups and an "Add shadow car" button, a row per shadow (its colour, its label, a Remove
 * button), and a place for the comparison charts (src/telemetry/compare-charts.ts, mounted
 * once uPlot has loaded).
 *
 * The picker offers every preset, the current setup (added as a copy), the lecture chapter
 * below the current one (src/ui/panel/panel-chapters.ts), and the current setup with one number
 * changed (a parameter and a value); the choices are the lab's (./lab-setups). At most
 * MAX_SHADOWS: the button then disables and the line under it says why.
 */
import { PRESETS } from 'car-physics-engine';
import { MODEL_CHAPTERS } from 'car-physics-engine/schema';
import { MAX_SHADOWS } from '../../sim/shadow-fleet';
import { type LabSetupSource, changeChoiceId, labNumberParams, shortName } from '../lab/lab-setups';
import { chapterIndex } from '../panel/panel-chapters';
import type { ShadowCars } from './shadow-cars';
import './shadow-panel.css';
import { el, setText } from '../dom-el';

/** The <option> value of "the current setup with one change" (a parameter and a value follow). */
const CHANGE = 'change';

/** What the panel reads of the setup: the lab's source, and its changes. */
export interface ShadowPanelSetup extends LabSetupSource {
  /** Subscribes to every change of the setup; returns the unsubscribe function. */
  subscribe(fn: () => void): () => void;
}

/** The mounted panel. */
export interface ShadowPanel {
  /** The <details> element. */
  readonly root: HTMLDetailsElement;
  /** Where the comparison charts go. */
  readonly chartsHost: HTMLElement;
  /** Shows a line under the button (a refused link entry, an error). */
  say(text: string): void;
  /** Removes the panel and its listeners. */
  dispose(): void;
}

/** Builds the panel into `host` (the page's `#compare` section). */
export function mountShadowPanel(
  host: HTMLElement,
  shadows: ShadowCars,
  setup: ShadowPanelSetup,
): ShadowPanel {
  const doc = host.ownerDocument;
  const root = el(doc, 'details', { className: 'shadow-cars', open: true });
  const summary = el(doc, 'summary', { textContent: 'Shadow cars' });
  const hint = el(doc, 'p', {
    className: 'shadow-hint',
    textContent: 'Cars that drive your inputs, step for step, on another setup.',
  });
  const pick = el(doc, 'select', { className: 'shadow-pick' });
  pick.setAttribute('aria-label', 'Setup of the shadow car');
  const param = el(doc, 'select', { className: 'shadow-param' });
  param.setAttribute('aria-label', 'Parameter to change');
  for (const p of labNumberParams()) param.append(option(doc, p.text, p.name));
  const value = el(doc, 'input', { className: 'shadow-value', type: 'number', step: 'any' });
  value.setAttribute('aria-label', 'New value');
  const change = el(doc, 'div', { className: 'shadow-change', hidden: true });
  change.append(param, value);
  const add = el(doc, 'button', { type: 'button', textContent: 'Add shadow car' });
  const msg = el(doc, 'p', { className: 'shadow-msg' });
  msg.setAttribute('role', 'status');
  const list = el(doc, 'ul', { className: 'shadow-list' });
  list.setAttribute('aria-label', 'Shadow cars');
  const addRow = el(doc, 'div', { className: 'shadow-add' });
  addRow.append(pick, add);
  const chartsHost = el(doc, 'div', { className: 'compare-charts' });
  root.append(summary, hint, addRow, change, msg, list, chartsHost);
  host.append(root);

  let note = '';
  const fullText = `At most ${MAX_SHADOWS} shadow cars: remove one to add another.`;
  /** The line under the button: why it is disabled, else the last thing said. */
  const showMessage = (): void => {
    const text = shadows.full && note === '' ? fullText : note;
    setText(msg, text);
  };
  const say = (text: string): void => {
    note = text;
    showMessage();
  };

  let shownChapter = Number.NaN;
  /** Fills the picker; again only when the chapter below changes (a slider drags on). */
  const fillPicker = (): void => {
    const i = chapterIndex(setup.params);
    if (i === shownChapter) return;
    shownChapter = i;
    const keep = pick.value;
    pick.replaceChildren();
    const presets = el(doc, 'optgroup', { label: 'Presets' });
    for (const p of PRESETS) presets.append(option(doc, shortName(p.name), `preset:${p.id}`));
    const mine = el(doc, 'optgroup', { label: 'The current setup' });
    mine.append(option(doc, 'The current setup (a copy)', 'current'));
    const below = i > 0 ? MODEL_CHAPTERS[i - 1] : undefined;
    if (below) {
      mine.append(option(doc, `At the chapter below: ${i}. ${below.title}`, `chapter:${below.id}`));
    }
    mine.append(option(doc, 'With one number changed…', CHANGE));
    pick.append(presets, mine);
    const values = Array.from(pick.options, (o) => o.value);
    pick.value = values.includes(keep) ? keep : values[0]!;
    onPick();
  };

  const onPick = (): void => {
    const isChange = pick.value === CHANGE;
    change.hidden = !isChange;
    if (isChange && value.value === '') value.value = String(currentValue(param.value));
  };
  const currentValue = (name: string): number => {
    const [g, k] = name.split('.') as [string, string];
    const group = (setup.params as unknown as Record<string, Record<string, unknown>>)[g];
    const v = group?.[k];
    return typeof v === 'number' ? v : 0;
  };

  const render = (): void => {
    const full = shadows.full;
    add.disabled = full;
    add.title = full ? fullText : '';
    showMessage();
    list.replaceChildren(
      ...shadows.shadows.map((s, k) => {
        const li = el(doc, 'li');
        const swatch = el(doc, 'span', { className: 'shadow-swatch' });
        swatch.style.background = shadows.colour(k);
        swatch.setAttribute('aria-hidden', 'true');
        const name = el(doc, 'span', { className: 'shadow-label', textContent: s.label });
        const remove = el(doc, 'button', { type: 'button', textContent: 'Remove' });
        remove.setAttribute('aria-label', `Remove ${s.label}`);
        remove.addEventListener('click', () => {
          say('');
          shadows.remove(k);
          // The focus goes on to what is there now (the next row's button, or the picker).
          const next =
            list.querySelectorAll('button')[k] ?? list.querySelector('li:last-child button');
          (next instanceof HTMLElement ? next : pick).focus();
        });
        li.append(swatch, name, remove);
        return li;
      }),
    );
  };

  const onAdd = (): void => {
    let choice = pick.value;
    if (choice === CHANGE) {
      const v = value.value.trim();
      if (v === '' || !Number.isFinite(Number(v))) {
        say(`New value: "${v}" is not a number.`);
        return;
      }
      choice = changeChoiceId(param.value, Number(v));
    }
    const why = shadows.add(choice);
    say(why ?? '');
  };

  pick.addEventListener('change', onPick);
  param.addEventListener('change', () => {
    value.value = String(currentValue(param.value));
  });
  add.addEventListener('click', onAdd);
  const offs = [shadows.onChange(render), setup.subscribe(fillPicker)];
  fillPicker();
  render();

  return {
    root,
    chartsHost,
    say(text: string) {
      say(text);
      render();
    },
    dispose() {
      for (const off of offs) off();
      root.remove();
    },
  };
}

/** An <option> saying `text` for `value` (no Option constructor: test DOMs lack it). */
function option(doc: Document, text: string, value: string): HTMLOptionElement {
  const o = doc.createElement('option');
  o.textContent = text;
  o.value = value;
  return o;
}
