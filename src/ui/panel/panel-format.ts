/**
 * How the parameter panel names and shows things: group titles, labels with units, values
 * and ranges for status lines and tooltips, the row record every editor registers, and
 * what an editor (lists, curves, chapters, setup files) may ask of the panel.
 */
import type GUI from 'lil-gui';
import type { NumberController } from 'lil-gui';
import type { CarParams, ParamPatch, ValidationError } from 'car-physics-engine';
import type { ParamGroup, ParamSpec } from 'car-physics-engine/schema';
import type { SetupStore } from '../../setup/setup-store';

/** How a status line is shown: plain information, the app's note, or a refusal. */
export type NoteKind = 'info' | 'note' | 'error';

const GROUP_TITLES: Readonly<Record<string, string>> = {
  chassis: 'Chassis',
  aero: 'Aerodynamics',
  tyres: 'Tyres',
  wheels: 'Wheels',
  engine: 'Engine',
  gearbox: 'Gearbox',
  drivetrain: 'Drivetrain and differentials',
  brakes: 'Brakes',
  aids: 'Driver aids',
  steering: 'Steering',
  model: 'Model: the lecture’s chapters',
};

/** The folder title of a parameter group. */
export const groupTitle = (g: string): string =>
  GROUP_TITLES[g] ?? g.charAt(0).toUpperCase() + g.slice(1);

/** "Mass [kg]", or the label alone for a unitless parameter. */
export const withUnit = (label: string, unit: string): string =>
  unit ? `${label} [${unit}]` : label;

const unitSuffix = (unit: string): string => (unit ? ` ${unit}` : '');

/** A value for a status line or a tooltip. */
export function showValue(spec: ParamSpec, v: unknown): string {
  switch (spec.kind) {
    case 'number':
      return `${String(v)}${unitSuffix(spec.unit)}`;
    case 'boolean':
      return v ? 'on' : 'off';
    case 'choice':
      return String(v);
    case 'list':
      return (v as number[]).join(' · ');
    case 'curve':
      return `${(v as unknown[]).length} points`;
  }
}

/** The allowed values of a parameter, in a sentence. */
export function rangeText(spec: ParamSpec): string {
  switch (spec.kind) {
    case 'number':
      return `Range ${spec.min} to ${spec.max}${unitSuffix(spec.unit)}, step ${spec.step}.`;
    case 'boolean':
      return 'On or off.';
    case 'choice':
      return `One of: ${spec.options.join(', ')}.`;
    case 'list':
      return `${spec.minLength} to ${spec.maxLength} values, each ${spec.min} to ${spec.max}${unitSuffix(spec.unit)}.`;
    case 'curve':
      return `${spec.minPoints} to ${spec.maxPoints} points; ${spec.xUnit} ${spec.xMin} to ${spec.xMax} (increasing), ${spec.yUnit} ${spec.yMin} to ${spec.yMax}.`;
  }
}

/** The patch that sets one parameter. */
export const patchOf = (group: string, key: string, value: unknown): ParamPatch =>
  ({ [group]: { [key]: value } }) as ParamPatch;

/** One parameter's place in the panel. */
export interface Row {
  readonly group: ParamGroup;
  readonly key: string;
  readonly spec: ParamSpec;
  /** `group.key`. */
  readonly name: string;
  /** The element marked with `data-param` (a controller row or a folder). */
  readonly element: HTMLElement;
  /** Inline refusal message under the row. */
  readonly error: HTMLElement;
  /** Shows the current value, the changed mark and the tooltip. */
  refresh(): void;
}

/** A hidden inline error line (role alert), for a row's refusals. */
export function errorElement(doc: Document): HTMLElement {
  const el = doc.createElement('div');
  el.className = 'cp-field-error';
  el.setAttribute('role', 'alert');
  el.hidden = true;
  return el;
}

/** What the panel offers its editors. */
export interface PanelHost {
  readonly doc: Document;
  /** The panel's root lil-gui. */
  readonly gui: GUI;
  /** The setup the panel shows and changes. */
  readonly store: SetupStore;
  /** The current parameters and the preset's (the store's: read, do not mutate). */
  readonly params: Readonly<CarParams>;
  readonly presetParams: Readonly<CarParams>;
  readonly presetId: string;
  /** The engine rpm to mark on the torque curve, or null. */
  readonly liveRpm: number | null;
  /** Sets one row's parameter; on refusal shows why, keeps the old value and returns false. */
  commit(row: Row, value: unknown, note?: string): boolean;
  /** Sends a patch to the store; returns the refusal, or null when it applied. */
  propose(patch: ParamPatch, note: string): ValidationError | null;
  /** Sets a row back to the preset's value. */
  resetRow(row: Row): void;
  /** Registers a row (its element gets `data-param`). */
  addRow(row: Row): void;
  /** Runs `fn` on every refresh of the panel (after each change). */
  addRefresher(fn: () => void): void;
  /** A row's tooltip: label, description, range and the preset's value. */
  tooltip(group: ParamGroup, key: string, spec: ParamSpec): string;
  /** Makes a number field apply typed text on Enter or blur, refusing values out of range. */
  attachTypedEntry(
    c: NumberController,
    current: () => number,
    commit: (v: number | string) => boolean,
  ): void;
  /** Full-throttle torque of the current curve at `rpm`, N·m. */
  torqueAt(rpm: number): number;
  /** Sets what runs when the live rpm changes (the torque curve's mark). */
  setCurveLive(fn: () => void): void;
  /** Replaces the status lines. */
  setStatus(lines: readonly string[], kind: NoteKind): void;
  /** The label of a parameter by its dotted name (the name itself if unknown). */
  labelOf(name: string): string;
}
