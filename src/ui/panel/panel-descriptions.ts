/**
 * Rows that say what they do in the panel itself, not only on hover: the groups a learner
 * switches pieces on in (the driver's aids, the drivetrain) show each parameter's schema
 * description under its row, tied to the control for screen readers (aria-describedby), and
 * an introduction under the folder's title. A row that only matters with another setting (the
 * LSD's preload with an open differential) is dimmed, with a line saying when it applies; a
 * row a key also flips says which key (./setup-keys).
 *
 * Built from the schema: a key added to one of these groups later gets its description by
 * itself. The tables below name only the groups and the settings rows depend on.
 */
import type GUI from 'lil-gui';
import {
  type ParamGroup,
  type ParamSpec,
  SCHEMA,
  paramDescription,
} from 'car-physics-engine/schema';
import type { PanelHost } from './panel-format';
import { valueAt } from '../../setup/param-values';
import { keyForParam } from '../../setup/setup-keys';

/** Groups whose rows show their description inline, with the folder's introduction. */
export const DESCRIBED_GROUPS: Readonly<Partial<Record<ParamGroup, string>>> = {
  aids: 'Controllers beyond the lecture that run inside the physics step, like the electronics of a real car; each is off in the lecture’s presets. Switch one on and its chip appears above the speed on the view; the chip lights up while the aid acts.',
  drivetrain:
    'How the engine’s torque reaches the wheels: which wheels are driven, and how each driven axle shares its torque between its two wheels (the differential).',
};

/** A row that matters only while another parameter of its group has one of some values. */
interface AppliesWhen {
  /** The other parameter's key (same group). */
  readonly key: string;
  readonly values: readonly unknown[];
  /** When it applies, for the user: "Used by the limited-slip differential only." */
  readonly text: string;
}

/** Rows that apply only with another setting, by dotted name. */
export const APPLIES_WHEN: Readonly<Record<string, AppliesWhen>> = {
  'drivetrain.lsdPreloadNm': {
    key: 'differential',
    values: ['limitedSlip'],
    text: 'Used only with the limited-slip differential (differential: limitedSlip).',
  },
  'drivetrain.lsdLockingRatio': {
    key: 'differential',
    values: ['limitedSlip'],
    text: 'Used only with the limited-slip differential (differential: limitedSlip).',
  },
  'drivetrain.frontTorqueShare': {
    key: 'layout',
    values: ['awd'],
    text: 'Used only with all-wheel drive (layout: awd).',
  },
};

/**
 * When a row applies: the table's entry, or for a tuning key of an aid (`absSlipFactor`,
 * `escGainNmPerRadps`: a key that starts with the name of a switch of its group) while that
 * switch is on. So a tuning key added to the aids later is dimmed with its aid by itself.
 */
export function appliesWhen(group: ParamGroup, key: string): AppliesWhen | undefined {
  const listed = APPLIES_WHEN[`${group}.${key}`];
  if (listed) return listed;
  const specs = SCHEMA[group] as Record<string, ParamSpec>;
  const owner = Object.entries(specs).find(
    ([k, spec]) => spec.kind === 'boolean' && k !== key && key.startsWith(k),
  );
  if (!owner) return undefined;
  return {
    key: owner[0],
    values: [true],
    text: `Used only with ${owner[1].label} on (${group}.${owner[0]}).`,
  };
}

let descriptionIds = 0;

/** Whether `group`'s rows show their descriptions inline. */
export const isDescribedGroup = (group: ParamGroup): boolean => group in DESCRIBED_GROUPS;

/** Puts the group's introduction at the top of its folder (described groups only). */
export function addGroupIntro(host: PanelHost, folder: GUI, group: ParamGroup): void {
  const text = DESCRIBED_GROUPS[group];
  if (!text) return;
  const p = host.doc.createElement('p');
  p.className = 'cp-group-intro';
  p.textContent = text;
  folder.$children.prepend(p);
}

/**
 * Shows `spec.description` under a scalar row of a described group, tied to its control, and
 * dims the row while the setting it depends on says it does nothing. `after` is the element
 * the description goes after (the row's inline error line).
 */
export function describeRow(
  host: PanelHost,
  rowEl: HTMLElement,
  after: HTMLElement,
  group: ParamGroup,
  key: string,
): void {
  if (!isDescribedGroup(group)) return;
  const doc = host.doc;
  const desc = doc.createElement('p');
  desc.className = 'cp-desc';
  desc.id = `cp-desc-${group}-${key}-${++descriptionIds}`;
  desc.textContent = paramDescription(group, key);
  const keyLabel = keyForParam(group, key);
  if (keyLabel) {
    const kbd = doc.createElement('kbd');
    kbd.textContent = keyLabel;
    desc.append(' Key: ', kbd, '.');
  }
  const when = appliesWhen(group, key);
  const note = when ? doc.createElement('span') : null;
  if (note) {
    note.className = 'cp-applies';
    desc.append(' ', note);
  }
  after.after(desc);
  for (const el of rowEl.querySelectorAll('input, select')) {
    el.setAttribute('aria-describedby', desc.id);
  }
  if (!when || !note) return;
  host.addRefresher(() => {
    const applies = when.values.includes(valueAt(host.params, group, when.key));
    rowEl.classList.toggle('cp-inactive', !applies);
    desc.classList.toggle('cp-inactive', !applies);
    note.textContent = applies ? '' : when.text;
  });
}
