/**
 * The parameter panel: a lil-gui panel generated from the parameter schema, a view of the
 * setup store.
 *
 * Every parameter appears, grouped as the schema groups them, with its label and unit, and its
 * description, range and preset value on hover. The model switches (one per chapter) come
 * first, with buttons that build the model up chapter by chapter (./panel-chapters). Gear
 * ratios are a list of gears that can grow and shrink (./panel-list-editor); the torque curve
 * is a chart with the live rpm marked and a table of points (./panel-curve-editor); presets
 * and setup files are in ./panel-setup-io. The driver's aids and the drivetrain show each
 * row's description under it, not only on hover (./panel-descriptions).
 *
 * The panel keeps no setup of its own: an edit is a patch sent to the store (cause 'panel'),
 * and the panel shows whatever the store announces, from any cause (a key, a link, an
 * import), with the change's note, the parts a decoder ignored and what the other
 * subscribers replied (say, "the car was in 6th gear, which no longer exists"). A value out
 * of range, of the wrong type, or one that breaks a rule between parameters is refused by
 * the store's validator with a message naming the range, and the old value stays.
 *
 * The panel only builds DOM inside the container it is handed; it reads no URL and no storage.
 */
import GUI, { type Controller, type NumberController } from 'lil-gui';
import { type CarParams, type ParamPatch, ValidationError } from 'car-physics-engine';
import { type CarConfig, compileConfig, curveTorqueNm } from 'car-physics-engine/model';
import {
  cloneParams,
  PARAM_GROUPS,
  type ParamGroup,
  type ParamSpec,
  SCHEMA,
  paramDescription,
} from 'car-physics-engine/schema';
import { buildChapterControls } from './panel-chapters';
import { buildCurveEditor } from './panel-curve-editor';
import { addGroupIntro, describeRow } from './panel-descriptions';
import {
  type NoteKind,
  type PanelHost,
  type Row,
  errorElement,
  groupTitle,
  patchOf,
  rangeText,
  showValue,
  withUnit,
} from './panel-format';
import { buildListEditor } from './panel-list-editor';
import { buildSetupFolder, importSetupText } from './panel-setup-io';
import { sameValue, valueAt } from '../../setup/param-values';
import {
  type DecodedSetup,
  type Setup,
  encodeSetupJson,
  readNumberText,
} from '../../setup/setup-codec';
import type { SetupChange, SetupStore } from '../../setup/setup-store';
import './panel.css';

export type { NoteKind } from './panel-format';

/** Options of `mountPanel`. */
export interface PanelOptions {
  /** The setup the panel shows and changes. */
  readonly store: SetupStore;
  /** Lines to show at the start, e.g. `ignoredNotes(decoded.ignored, 'link')`. */
  readonly notes?: readonly string[];
  /** Panel title. */
  readonly title?: string;
  /** Panel width, px. */
  readonly widthPx?: number;
  /** Saves an exported file; default: a download through a temporary link. */
  readonly saveFile?: (fileName: string, text: string) => void;
}

/** A mounted panel. */
export interface Panel {
  /** The panel's root element (inside the container). */
  readonly element: HTMLElement;
  /** A fresh copy of the current parameters (the store's). */
  getParams(): CarParams;
  /** The current setup: the preset and the changes from it (the store's). */
  getSetup(): Setup;
  /** Marks the engine rpm on the torque curve chart; null hides the mark. Cheap to call often. */
  setLiveRpm(rpm: number | null): void;
  /** Shows a line in the panel's status area. */
  showNote(text: string, kind?: NoteKind): void;
  /**
   * Imports a setup file's text: applies it and lists the parts left out, or, for a file
   * that is not a setup, changes nothing and says what was wrong.
   */
  importSetupText(text: string, fileName?: string): DecodedSetup;
  /** The current setup as a setup file's text (what "export" saves). */
  exportSetupText(): string;
  /** Removes the panel from the page and stops following the store. */
  destroy(): void;
}

/**
 * Builds the panel inside `container`. Nothing is read from or written to the page outside it.
 */
export function mountPanel(container: HTMLElement, options: PanelOptions): Panel {
  return new ParamPanel(container, options);
}

class ParamPanel implements Panel, PanelHost {
  readonly element: HTMLElement;
  readonly doc: Document;
  readonly gui: GUI;
  readonly store: SetupStore;
  private readonly status: HTMLElement;
  private readonly rows: Row[] = [];
  private readonly rowByName = new Map<string, Row>();
  /** The objects lil-gui edits; written back from the store's params on every refresh. */
  private readonly view: Record<string, Record<string, unknown>> = {};
  private readonly refreshers: (() => void)[] = [];
  private liveRpmValue: number | null = null;
  private drawnRpm: number | null = null;
  private curveLive: (() => void) | null = null;
  /** Compiled config of `cfgParams`, for the torque lookup (rebuilt when params change). */
  private cfg: CarConfig | null = null;
  private cfgParams: Readonly<CarParams> | null = null;
  private readonly unsubscribe: () => void;

  constructor(container: HTMLElement, options: PanelOptions) {
    this.store = options.store;
    this.doc = container.ownerDocument;
    this.element = this.doc.createElement('div');
    this.element.className = 'cp-panel';
    container.appendChild(this.element);
    this.gui = new GUI({
      container: this.element,
      title: options.title ?? 'Car parameters',
      width: options.widthPx ?? 340,
    });
    // Keys typed into a field of the panel must not drive the car (lil-gui does the same
    // for its own controllers; this covers the torque curve table).
    for (const type of ['keydown', 'keyup'] as const) {
      this.element.addEventListener(type, (e) => {
        const t = e.target;
        if (t instanceof HTMLInputElement && t.type === 'text') e.stopPropagation();
      });
    }

    this.status = this.doc.createElement('div');
    this.status.className = 'cp-status';
    this.status.setAttribute('role', 'status');
    this.status.setAttribute('aria-live', 'polite');
    this.gui.$children.prepend(this.status);

    this.buildModelFolder();
    buildSetupFolder(this, options.saveFile, this.element);
    for (const group of PARAM_GROUPS) {
      if (group !== 'model') this.buildGroupFolder(group);
    }
    this.refreshAll();
    this.unsubscribe = this.store.subscribe(this.onChange);

    const lines = options.notes ?? [];
    if (lines.length > 0) this.setStatus(lines, 'error');
  }

  /* ---------------------------------------------------------------------------------------- */
  /* Public API                                                                               */
  /* ---------------------------------------------------------------------------------------- */

  get params(): Readonly<CarParams> {
    return this.store.params;
  }

  get presetParams(): Readonly<CarParams> {
    return this.store.presetParams;
  }

  get presetId(): string {
    return this.store.presetId;
  }

  get liveRpm(): number | null {
    return this.liveRpmValue;
  }

  getParams(): CarParams {
    return cloneParams(this.store.params as CarParams);
  }

  getSetup(): Setup {
    return this.store.setup;
  }

  setLiveRpm(rpm: number | null): void {
    const r = rpm === null || !Number.isFinite(rpm) ? null : rpm;
    this.liveRpmValue = r;
    if (
      r === this.drawnRpm ||
      (r !== null && this.drawnRpm !== null && Math.abs(r - this.drawnRpm) < 0.5)
    ) {
      return;
    }
    this.drawnRpm = r;
    this.curveLive?.();
  }

  showNote(text: string, kind: NoteKind = 'note'): void {
    this.setStatus([text], kind);
  }

  importSetupText(text: string, fileName = 'file'): DecodedSetup {
    return importSetupText(this, text, fileName);
  }

  exportSetupText(): string {
    return encodeSetupJson(this.store.setup);
  }

  destroy(): void {
    this.unsubscribe();
    this.gui.destroy();
    this.element.remove();
  }

  /* ---------------------------------------------------------------------------------------- */
  /* For the editors (PanelHost)                                                              */
  /* ---------------------------------------------------------------------------------------- */

  /** Full-throttle torque of the current curve at `rpm`, N·m (the physics' own lookup). */
  torqueAt(rpm: number): number {
    if (this.cfgParams !== this.store.params) {
      this.cfg = compileConfig(this.store.params as CarParams);
      this.cfgParams = this.store.params;
    }
    return curveTorqueNm(this.cfg!, rpm);
  }

  setCurveLive(fn: () => void): void {
    this.curveLive = fn;
  }

  addRefresher(fn: () => void): void {
    this.refreshers.push(fn);
  }

  labelOf(name: string): string {
    return this.rowByName.get(name)?.spec.label ?? name;
  }

  /**
   * Sends a patch to the store. On success the store announces it (and the panel shows it
   * through `onChange`); on refusal the ValidationError is returned and nothing changes.
   */
  propose(patch: ParamPatch, note: string): ValidationError | null {
    try {
      this.store.apply({ kind: 'params', patch }, 'panel', note);
    } catch (e) {
      if (e instanceof ValidationError) return e;
      throw e;
    }
    return null;
  }

  /** Commits a value for one parameter row; on refusal shows why and keeps the old value. */
  commit(row: Row, value: unknown, note?: string): boolean {
    const err = this.propose(
      patchOf(row.group, row.key, value),
      note ?? `${row.spec.label} (${row.name}) set to ${showValue(row.spec, value)}`,
    );
    if (err) {
      this.refuse(row, err.message);
      return false;
    }
    this.clearError(row);
    return true;
  }

  resetRow(row: Row): void {
    const v = valueAt(this.presetParams, row.group, row.key);
    this.commit(
      row,
      v,
      `${row.spec.label} (${row.name}) reset to the preset’s ${showValue(row.spec, v)}`,
    );
  }

  addRow(row: Row): void {
    row.element.dataset.param = row.name;
    this.rows.push(row);
    this.rowByName.set(row.name, row);
  }

  tooltip(group: ParamGroup, key: string, spec: ParamSpec): string {
    const preset = showValue(spec, valueAt(this.presetParams, group, key));
    return `${withUnit(spec.label, spec.unit)} (${group}.${key})\n${paramDescription(group, key)}\n${rangeText(spec)}\nPreset value: ${preset}.`;
  }

  setStatus(lines: readonly string[], kind: NoteKind): void {
    this.status.replaceChildren();
    for (const line of lines) this.addStatusLine(line, kind);
  }

  /**
   * lil-gui applies every keystroke in a number field at once, clamped into the range; here a
   * typed value is applied only on Enter or when the field loses focus, and a value out of
   * range is refused (with the message) instead of clamped. Slider drags and arrow keys stay
   * live (they cannot leave the range).
   */
  attachTypedEntry(
    c: NumberController,
    current: () => number,
    commit: (v: number | string) => boolean,
  ): void {
    const input = c.$input;
    const root = c.domElement;
    const typed = (): void => {
      const text = input.value.trim();
      const v = readNumberText(text);
      if (v === current() || text === String(current())) return;
      if (!commit(v)) input.value = String(current());
    };
    // Capture on the row runs before lil-gui's own listeners on the input.
    root.addEventListener('input', (e) => e.target === input && e.stopPropagation(), true);
    root.addEventListener(
      'keydown',
      (e) => e.target === input && (e as KeyboardEvent).key === 'Enter' && typed(),
      true,
    );
    root.addEventListener('blur', (e) => e.target === input && typed(), true);
    root.addEventListener('change', (e) => e.target === input && typed(), true);
  }

  /* ---------------------------------------------------------------------------------------- */
  /* Changes                                                                                  */
  /* ---------------------------------------------------------------------------------------- */

  /** Every accepted change, from any cause: refresh, then say what happened. */
  private readonly onChange = (change: SetupChange): void => {
    // A refusal's inline message is stale once anything has been accepted.
    for (const row of this.rows) this.clearError(row);
    this.refreshAll();
    this.setStatus([describeChange(change, this)], 'info');
    for (const p of change.ignored) this.addStatusLine(`Ignored: ${p.message}`, 'error');
    for (const r of change.replies) this.addStatusLine(r.text, r.kind);
  };

  private refuse(row: Row, message: string): void {
    row.error.textContent = `Refused: ${message}. The value stays ${showValue(row.spec, valueAt(this.params, row.group, row.key))}.`;
    row.error.hidden = false;
    row.element.classList.add('cp-invalid');
    this.setStatus([`Refused: ${message}`], 'error');
    row.refresh();
  }

  private clearError(row: Row): void {
    row.error.textContent = '';
    row.error.hidden = true;
    row.element.classList.remove('cp-invalid');
  }

  private addStatusLine(text: string, kind: NoteKind): void {
    const p = this.doc.createElement('p');
    p.className = `cp-status-line cp-status-${kind}`;
    p.textContent = text;
    if (kind === 'error') p.setAttribute('role', 'alert');
    this.status.appendChild(p);
  }

  /* ---------------------------------------------------------------------------------------- */
  /* Building                                                                                 */
  /* ---------------------------------------------------------------------------------------- */

  private refreshAll(): void {
    for (const row of this.rows) row.refresh();
    for (const f of this.refreshers) f();
  }

  private buildModelFolder(): void {
    const folder = this.gui.addFolder(groupTitle('model'));
    folder.domElement.classList.add('cp-group', 'cp-model');
    buildChapterControls(this, folder);
    this.addParamControls(folder, 'model');
    this.markFolderChanges(folder, 'model');
  }

  private buildGroupFolder(group: ParamGroup): void {
    const folder = this.gui.addFolder(groupTitle(group));
    folder.domElement.classList.add('cp-group', `cp-group-${group}`);
    // The aids are three switches a learner looks for: open. The rest start closed.
    if (group !== 'aids') folder.close();
    addGroupIntro(this, folder, group);
    this.addParamControls(folder, group);
    this.markFolderChanges(folder, group);
  }

  /** Puts the changed mark on a group's folder title when any of its parameters differs. */
  private markFolderChanges(folder: GUI, group: ParamGroup): void {
    this.refreshers.push(() => {
      const changed = Object.keys(SCHEMA[group]).some(
        (key) =>
          !sameValue(valueAt(this.params, group, key), valueAt(this.presetParams, group, key)),
      );
      folder.domElement.classList.toggle('cp-changed', changed);
    });
  }

  private addParamControls(folder: GUI, group: ParamGroup): void {
    const specs = SCHEMA[group] as Record<string, ParamSpec>;
    const view = (this.view[group] ??= {});
    for (const [key, spec] of Object.entries(specs)) {
      view[key] = valueAt(this.params, group, key);
      if (spec.kind === 'list') buildListEditor(this, folder, group, key, spec);
      else if (spec.kind === 'curve') buildCurveEditor(this, folder, group, key, spec);
      else this.buildScalar(folder, group, key, spec);
    }
  }

  private buildScalar(folder: GUI, group: ParamGroup, key: string, spec: ParamSpec): void {
    const view = this.view[group]!;
    let c: Controller;
    if (spec.kind === 'number') c = folder.add(view, key, spec.min, spec.max, spec.step);
    else if (spec.kind === 'choice') c = folder.add(view, key, [...spec.options]);
    else c = folder.add(view, key);
    c.name(withUnit(spec.label, spec.unit));

    const reset = this.doc.createElement('button');
    reset.type = 'button';
    reset.className = 'cp-reset';
    reset.textContent = '↺';
    reset.setAttribute('aria-label', `reset ${spec.label} to the preset`);
    c.domElement.appendChild(reset);
    const error = errorElement(this.doc);
    c.domElement.after(error);
    describeRow(this, c.domElement, error, group, key);

    const name = `${group}.${key}`;
    const row: Row = {
      group,
      key,
      spec,
      name,
      element: c.domElement,
      error,
      refresh: () => {
        const v = valueAt(this.params, group, key);
        view[key] = v;
        c.updateDisplay();
        const preset = valueAt(this.presetParams, group, key);
        const changed = !sameValue(v, preset);
        c.domElement.classList.toggle('cp-changed', changed);
        reset.disabled = !changed;
        c.domElement.title = this.tooltip(group, key, spec);
        reset.title = `Reset to the preset’s value (${showValue(spec, preset)})`;
      },
    };
    this.addRow(row);
    reset.addEventListener('click', () => this.resetRow(row));
    c.onChange((v: unknown) => {
      if (!sameValue(v, valueAt(this.params, group, key))) this.commit(row, v);
    });
    if (spec.kind === 'number') {
      this.attachTypedEntry(
        c as NumberController,
        () => valueAt(this.params, group, key) as number,
        (v) => this.commit(row, v),
      );
    }
  }
}

/**
 * The status line for a change: its own note, or for a change from outside the panel that
 * names none, what changed ("Changed from the keyboard: automatic (gearbox.autoShift) → off.").
 */
function describeChange(change: SetupChange, host: PanelHost): string {
  if (change.cause !== 'keys') return change.note;
  const parts = change.changed.map((name) => {
    const [group, key] = name.split('.') as [string, string];
    const v = valueAt(change.params, group, key);
    const shown = typeof v === 'boolean' ? (v ? 'on' : 'off') : String(v);
    return `${host.labelOf(name)} (${name}) → ${shown}`;
  });
  return parts.length === 0 ? change.note : `Changed from the keyboard: ${parts.join('; ')}.`;
}
