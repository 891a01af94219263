/**
 * The test-track lab in the page: a "Test-track lab" button that opens a dialog in which the
 * user picks tests and up to four setups (the current one, presets, the current one at a
 * lecture chapter, the current one with one number changed), runs them in the lab's worker (./lab-runner) with a progress bar and a
 * Cancel button, reads the results as tables (./lab-table: measured, theory, difference per
 * setup), plots a test's curves with the setups overlaid (./lab-plots), and exports CSV and
 * JSON (./lab-export). The page keeps drawing meanwhile: the runs are in the worker. Under each
 * table, a Watch button per setup flies that run on the track (./lab-watch) at the chosen speed.
 */
import './lab.css';
import { LAB_TESTS, type LabReport, type TestName } from '../../lab/lab';
import { type LabJobMessage, type LabJobSetup, MAX_LAB_SETUPS } from '../../lab/lab-job';
import { downloadText } from '../../telemetry/download';
import { labExportCsv, labExportJson } from './lab-export';
import { type LabPlot, availablePlots, drawPlot } from './lab-plots';
import { LabRunner, type LabWorkerLike } from './lab-runner';
import {
  type LabSetupSource,
  NO_SETUP,
  changeChoiceId,
  labNumberParams,
  labSetupChoices,
  resolveLabSetup,
} from './lab-setups';
import { type LabColumn, buildResultTables } from './lab-table';
import { type LabWatcher, WATCH_SPEEDS, watchRunOf } from './lab-watch';

/** Options of the lab panel. */
export interface LabPanelOptions {
  /** The page's setup (the SetupStore). */
  readonly source: LabSetupSource;
  /** Fixed step of the runs, s. Default 0.001 (the CLI's). */
  readonly dtS?: number;
  /** Makes the worker (tests hand in a fake). Default: the lab's module worker. */
  readonly makeWorker?: () => LabWorkerLike;
  /** Setups chosen at first, by choice id. Default: the current setup only. */
  readonly initialSetups?: readonly string[];
  /** Flies a result's run on the page's view (./lab-watch). Without one, no Watch buttons. */
  readonly watcher?: LabWatcher;
}

/** The lab's dialog and its state. */
export class LabPanel {
  /** The button that opens the dialog. */
  readonly openButton: HTMLButtonElement;
  readonly dialog: HTMLDialogElement;
  private readonly doc: Document;
  private readonly runner: LabRunner;
  private readonly dtS: number;
  private readonly testBoxes = new Map<TestName, HTMLInputElement>();
  private readonly allBox: HTMLInputElement;
  private readonly pickers: HTMLSelectElement[] = [];
  private readonly runButton: HTMLButtonElement;
  private readonly cancelButton: HTMLButtonElement;
  private readonly progress: HTMLProgressElement;
  private readonly statusLine: HTMLElement;
  private readonly errorLine: HTMLElement;
  private readonly tables: HTMLElement;
  private readonly exports: HTMLElement;
  private readonly plotPicker: HTMLSelectElement;
  private readonly plotHost: HTMLElement;
  private readonly plotSection: HTMLElement;
  private readonly variants: string[] = [];
  private readonly variantParam: HTMLSelectElement;
  private readonly variantValue: HTMLInputElement;
  private readonly watchSpeed: HTMLSelectElement;
  private plot: LabPlot | null = null;
  private tablesPending = false;
  private jobSetups: LabJobSetup[] = [];
  private columnsValue: { label: string; reports: LabReport[] }[] = [];

  constructor(
    container: HTMLElement,
    private readonly options: LabPanelOptions,
  ) {
    this.doc = container.ownerDocument;
    this.dtS = options.dtS ?? 0.001;
    this.runner = new LabRunner(options.makeWorker);
    const el = <K extends keyof HTMLElementTagNameMap>(tag: K, cls = '', text = '') => {
      const e = this.doc.createElement(tag);
      if (cls) e.className = cls;
      if (text) e.textContent = text;
      return e;
    };
    const button = (text: string, cls: string, onClick: () => void): HTMLButtonElement => {
      const b = el('button', cls, text);
      b.type = 'button';
      b.addEventListener('click', onClick);
      return b;
    };

    const launch = el('div', 'lab-launch');
    this.openButton = button('Test-track lab…', 'lab-open', () => this.open());
    this.openButton.title =
      'Run standard tests (braking, skidpad, …) on setups and compare with theory';
    launch.append(this.openButton);
    container.prepend(launch);

    this.dialog = el('dialog', 'lab');
    this.dialog.setAttribute('aria-labelledby', 'lab-title');
    // Escape closes the dialog even when the page's keys (capture phase) took the key's
    // default, and when the focus is on no element of the dialog (a button just disabled).
    this.doc.addEventListener('keydown', this.onKeyDown);
    const head = el('header', 'lab-head');
    const title = el('h2', '', 'Test-track lab');
    title.id = 'lab-title';
    head.append(
      title,
      button('Close', 'lab-close', () => this.close()),
    );
    const intro = el(
      'p',
      'lab-intro',
      'Each test is flown by a driver model on the setups you choose, and measured beside what theory predicts from the setup. The difference is the lesson.',
    );

    const tests = el('fieldset', 'lab-tests');
    tests.append(el('legend', '', 'Tests'));
    const allLabel = el('label', 'lab-all');
    this.allBox = el('input');
    this.allBox.type = 'checkbox';
    this.allBox.checked = true;
    this.allBox.addEventListener('change', () => {
      for (const b of this.testBoxes.values()) b.checked = this.allBox.checked;
      this.allBox.indeterminate = false;
    });
    allLabel.append(this.allBox, ' all tests');
    tests.append(allLabel);
    for (const t of LAB_TESTS) {
      const label = el('label', 'lab-test');
      const box = el('input');
      box.type = 'checkbox';
      box.checked = true;
      box.value = t.name;
      box.addEventListener('change', () => this.syncAllBox());
      this.testBoxes.set(t.name, box);
      label.append(box, ' ', el('strong', '', t.name), ` — ${t.description}`);
      tests.append(label);
    }

    const setups = el('fieldset', 'lab-setups');
    setups.append(el('legend', '', `Setups to compare (up to ${MAX_LAB_SETUPS})`));
    for (let i = 0; i < MAX_LAB_SETUPS; i++) {
      const label = el('label', 'lab-setup-pick');
      const select = el('select');
      select.dataset.slot = String(i + 1);
      this.pickers.push(select);
      label.append(el('span', '', `Setup ${i + 1}`), select);
      setups.append(label);
    }
    const variant = el('div', 'lab-variant');
    const paramLabel = el('label', 'lab-setup-pick');
    this.variantParam = el('select');
    for (const p of labNumberParams()) {
      const o = el('option', '', p.text);
      o.value = p.name;
      this.variantParam.append(o);
    }
    this.variantParam.value = 'chassis.massKg';
    this.variantParam.addEventListener('change', () => this.showVariantValue());
    paramLabel.append(
      el('span', '', 'The current setup with one change: parameter'),
      this.variantParam,
    );
    const valueLabel = el('label', 'lab-setup-pick lab-variant-value');
    this.variantValue = el('input');
    this.variantValue.type = 'number';
    this.variantValue.step = 'any';
    valueLabel.append(el('span', '', 'new value'), this.variantValue);
    variant.append(
      paramLabel,
      valueLabel,
      button('Add as a setup', 'lab-variant-add', () => this.addVariant()),
    );
    setups.append(variant);
    this.fillPickers(options.initialSetups ?? ['current']);
    this.showVariantValue();

    const run = el('div', 'lab-run');
    this.runButton = button('Run', 'lab-run-button', () => this.run());
    this.cancelButton = button('Cancel', 'lab-cancel', () => this.cancel());
    this.cancelButton.disabled = true;
    this.progress = el('progress');
    this.progress.max = 1;
    this.progress.value = 0;
    this.progress.setAttribute('aria-label', 'Lab progress');
    this.statusLine = el('span', 'lab-status', 'Choose tests and setups, then Run.');
    this.statusLine.setAttribute('role', 'status');
    run.append(this.runButton, this.cancelButton, this.progress, this.statusLine);
    this.errorLine = el('p', 'lab-error');
    this.errorLine.setAttribute('role', 'alert');
    this.errorLine.hidden = true;

    const results = el('section', 'lab-results');
    results.setAttribute('aria-label', 'Results');
    this.exports = el('div', 'lab-exports');
    this.exports.append(
      button('Export CSV', 'lab-csv', () =>
        downloadText(this.doc, 'lab.csv', labExportCsv(this.columns)),
      ),
      button('Export JSON', 'lab-json', () =>
        downloadText(this.doc, 'lab.json', labExportJson(this.columns), 'application/json'),
      ),
    );
    this.watchSpeed = el('select', 'lab-watch-speed');
    for (const x of WATCH_SPEEDS) {
      const o = el('option', '', `${x}×`);
      o.value = String(x);
      this.watchSpeed.append(o);
    }
    this.watchSpeed.value = '1';
    if (options.watcher) {
      const speedLabel = el('label', 'lab-watch-pick');
      speedLabel.append(el('span', '', 'Watch runs at'), this.watchSpeed);
      this.exports.append(speedLabel);
    }
    this.exports.hidden = true;
    this.tables = el('div', 'lab-tables');
    results.append(this.exports, this.tables);

    this.plotSection = el('section', 'lab-plots');
    this.plotSection.setAttribute('aria-label', 'Plots');
    this.plotSection.hidden = true;
    const plotLabel = el('label', 'lab-plot-pick');
    this.plotPicker = el('select');
    this.plotPicker.addEventListener('change', () => this.drawPlot());
    plotLabel.append(el('span', '', 'Plot'), this.plotPicker);
    this.plotHost = el('div', 'lab-plot-host');
    this.plotSection.append(plotLabel, this.plotHost);

    this.dialog.append(head, intro, tests, setups, run, this.errorLine, results, this.plotSection);
    this.doc.body.append(this.dialog);
  }

  /** The results so far, one column per setup of the last run. */
  get columns(): readonly LabColumn[] {
    return this.columnsValue;
  }

  /** What flies a result's run on the view (./lab-watch), if the page gave one. */
  get watcher(): LabWatcher | undefined {
    return this.options.watcher;
  }

  /** Whether a run is under way. */
  get running(): boolean {
    return this.runner.running;
  }

  /** Opens the dialog (the "current setup" choice says what the current setup is now). */
  open(): void {
    this.fillPickers(this.pickers.map((p) => p.value));
    if (!this.dialog.open) this.dialog.showModal();
    // The worker compiles its code while the user chooses (a cold one costs the page frames).
    const current = resolveLabSetup('current', this.options.source, this.dtS);
    if (current && typeof current !== 'string') this.runner.warm(current.setup);
    // Reports that came while the dialog was closed (their tables wait for it to open).
    if (this.tablesPending) this.scheduleTables(true);
  }

  /** Closes the dialog (a run goes on). */
  close(): void {
    if (this.dialog.open) this.dialog.close();
    this.openButton.focus();
  }

  /** The tests ticked. */
  chosenTests(): TestName[] {
    return [...this.testBoxes].filter(([, b]) => b.checked).map(([n]) => n);
  }

  /** Ticks exactly `names` (for the page hook and tests). */
  chooseTests(names: readonly TestName[]): void {
    for (const [n, b] of this.testBoxes) b.checked = names.includes(n);
    this.syncAllBox();
  }

  /** Sets the pickers to these choice ids (the rest to none). */
  chooseSetups(ids: readonly string[]): void {
    this.fillPickers(ids);
  }

  /** Starts a run of the ticked tests on the chosen setups; says why not when it cannot. */
  run(): void {
    const tests = this.chosenTests();
    const setups: LabJobSetup[] = [];
    const problems: string[] = [];
    for (const p of this.pickers) {
      const s = resolveLabSetup(p.value, this.options.source, this.dtS);
      if (typeof s === 'string') problems.push(`Setup ${p.dataset.slot}: ${s}.`);
      else if (s) setups.push(s);
    }
    if (tests.length === 0) problems.push('Tick at least one test.');
    if (setups.length === 0 && problems.length === 0) problems.push('Choose at least one setup.');
    if (problems.length > 0) {
      this.showError(problems.join(' '));
      return;
    }
    this.showError('');
    this.destroyPlot();
    this.plotSection.hidden = true;
    this.jobSetups = setups;
    this.columnsValue = setups.map((s) => ({ label: s.label, reports: [] }));
    this.renderTables();
    this.progress.max = tests.length * setups.length;
    this.progress.value = 0;
    this.setRunning(true);
    this.statusLine.textContent = 'Starting the lab…';
    this.runner.run(tests, setups, {
      onMessage: (m) => this.onMessage(m),
      onFailure: (why) => {
        this.setRunning(false);
        this.statusLine.textContent = 'The run stopped.';
        this.showError(why);
      },
    });
  }

  /** Stops the run under way; the results so far stay. */
  cancel(): void {
    if (!this.runner.running) return;
    this.runner.cancel();
    this.setRunning(false);
    this.statusLine.textContent = `Cancelled after ${Math.floor(this.progress.value)} of ${this.progress.max} runs.`;
    this.finish();
  }

  /** Removes the button and the dialog and stops any run. */
  destroy(): void {
    this.doc.removeEventListener('keydown', this.onKeyDown);
    this.runner.cancel();
    this.destroyPlot();
    this.dialog.remove();
    this.openButton.parentElement?.remove();
  }

  /**
   * Offers the current setup with the chosen parameter at the typed value as a setup, and
   * puts it in the first empty picker (the last one when none is empty); says why not.
   */
  addVariant(): void {
    const value = this.variantValue.valueAsNumber;
    if (!Number.isFinite(value)) {
      this.showError('Type a number for the new value.');
      return;
    }
    const id = changeChoiceId(this.variantParam.value, value);
    const s = resolveLabSetup(id, this.options.source, this.dtS);
    if (!s || typeof s === 'string') {
      this.showError(`That setup cannot be made: ${s ?? 'no setup'}.`);
      return;
    }
    this.showError('');
    if (!this.variants.includes(id)) this.variants.push(id);
    const ids = this.pickers.map((p) => p.value);
    const free = ids.indexOf(NO_SETUP);
    ids[free >= 0 ? free : ids.length - 1] = id;
    this.fillPickers(ids);
    this.statusLine.textContent = `Added “${s.label}” as setup ${(free >= 0 ? free : ids.length - 1) + 1}.`;
  }

  private showVariantValue(): void {
    const [group, key] = this.variantParam.value.split('.') as [string, string];
    const v = (this.options.source.params as unknown as Record<string, Record<string, unknown>>)[
      group
    ]?.[key];
    if (typeof v === 'number') this.variantValue.value = String(v);
  }

  private readonly onKeyDown = (e: KeyboardEvent): void => {
    if (e.key !== 'Escape' || !this.dialog.open) return;
    e.preventDefault();
    this.close();
  };

  private onMessage(m: LabJobMessage): void {
    switch (m.kind) {
      case 'progress': {
        // Within a run only the bar moves (the status line, read out, says which run it is).
        this.progress.value = m.done + m.fraction;
        if (m.fraction > 0) break;
        const label = this.jobSetups[m.setupIndex]?.label ?? '';
        this.statusLine.textContent = `Running ${m.test} on ${label} (${m.done + 1} of ${m.total})…`;
        break;
      }
      case 'report':
        this.columnsValue[m.setupIndex]?.reports.push(m.report);
        this.scheduleTables();
        break;
      case 'done':
        this.progress.value = m.total;
        this.setRunning(false);
        this.statusLine.textContent = `Done: ${m.total} run${m.total === 1 ? '' : 's'}.`;
        this.finish();
        break;
      case 'error':
        this.setRunning(false);
        this.statusLine.textContent = 'The run stopped.';
        this.showError(`The lab refused the run: ${m.message}.`);
        break;
    }
  }

  /**
   * Redraws the tables on the next animation frame (once however many reports came); while
   * the dialog is closed, not until it opens (or the run ends), so that a run watched from the
   * track costs the page's frames nothing but the messages.
   */
  private scheduleTables(force = false): void {
    if (this.tablesPending && !force) return;
    this.tablesPending = true;
    if (!this.dialog.open) return;
    const view = this.doc.defaultView;
    const later = (fn: () => void): void => {
      if (view?.requestAnimationFrame) view.requestAnimationFrame(fn);
      else setTimeout(fn, 0);
    };
    later(() => {
      if (!this.tablesPending) return;
      this.tablesPending = false;
      this.renderTables();
    });
  }

  private finish(): void {
    this.tablesPending = false;
    this.renderTables();
    const plots = availablePlots(this.columnsValue);
    this.plotPicker.replaceChildren(
      ...plots.map((p) => {
        const o = this.doc.createElement('option');
        o.value = p.id;
        o.textContent = p.title;
        return o;
      }),
    );
    this.plotSection.hidden = plots.length === 0;
    if (plots.length > 0) this.drawPlot();
  }

  private drawPlot(): void {
    this.destroyPlot();
    const spec = availablePlots(this.columnsValue).find((p) => p.id === this.plotPicker.value);
    if (!spec) return;
    const width = this.plotHost.clientWidth || 600;
    try {
      this.plot = drawPlot(this.plotHost, spec, this.columnsValue, width);
    } catch (e) {
      this.showError(`The plot could not be drawn: ${e instanceof Error ? e.message : e}`);
    }
  }

  private destroyPlot(): void {
    this.plot?.destroy();
    this.plot = null;
  }

  /**
   * Closes the dialog and flies `test`'s run on setup `setupIndex` on the track (the run goes
   * on in the worker); says why not when that run has no path.
   */
  watch(test: TestName, setupIndex: number): void {
    const col = this.columnsValue[setupIndex];
    const report = col?.reports.find((r) => r.test === test);
    const run = report && col ? watchRunOf(report, col.label) : null;
    if (!this.options.watcher || !run) {
      this.showError(`There is no run of ${test} on setup ${setupIndex + 1} to watch.`);
      return;
    }
    this.close();
    this.options.watcher.watch(run, Number(this.watchSpeed.value));
  }

  /** The Watch buttons under a test's table: one per setup whose run has a path. */
  private watchButtons(test: TestName): HTMLElement | null {
    if (!this.options.watcher) return null;
    const row = this.doc.createElement('div');
    row.className = 'lab-watch-row';
    this.columnsValue.forEach((col, i) => {
      const report = col.reports.find((r) => r.test === test);
      if (!report?.trajectory || report.skipped) return;
      const b = this.doc.createElement('button');
      b.type = 'button';
      b.className = 'lab-watch';
      b.dataset.test = test;
      b.dataset.setup = String(i);
      b.textContent = `Watch on ${col.label}`;
      b.title = `Fly this ${test} run on the track (the dialog closes; Stop watching on the view)`;
      b.addEventListener('click', () => this.watch(test, i));
      row.append(b);
    });
    return row.childElementCount > 0 ? row : null;
  }

  private renderTables(): void {
    const tables = buildResultTables(this.doc, this.columnsValue).map((t) => {
      const wrap = this.doc.createElement('div');
      wrap.className = 'lab-scroll';
      wrap.tabIndex = 0;
      wrap.setAttribute('role', 'region');
      wrap.setAttribute('aria-label', `Results of ${t.dataset.test}`);
      wrap.append(t);
      const watch = this.watchButtons(t.dataset.test as TestName);
      if (!watch) return wrap;
      const group = this.doc.createElement('div');
      group.append(wrap, watch);
      return group;
    });
    this.tables.replaceChildren(...tables);
    this.exports.hidden = tables.length === 0;
  }

  private setRunning(on: boolean): void {
    this.runButton.disabled = on;
    this.cancelButton.disabled = !on;
    this.dialog.classList.toggle('lab-busy', on);
  }

  private showError(text: string): void {
    this.errorLine.textContent = text;
    this.errorLine.hidden = text === '';
  }

  private syncAllBox(): void {
    const n = this.chosenTests().length;
    this.allBox.checked = n === this.testBoxes.size;
    this.allBox.indeterminate = n > 0 && n < this.testBoxes.size;
  }

  private fillPickers(ids: readonly string[]): void {
    const choices = labSetupChoices(this.options.source, this.variants);
    this.pickers.forEach((select, i) => {
      const groups = new Map<string, HTMLElement>();
      const nodes: HTMLElement[] = [];
      for (const c of choices) {
        const o = this.doc.createElement('option');
        o.value = c.id;
        o.textContent = c.text;
        if (!c.group) {
          nodes.push(o);
          continue;
        }
        let g = groups.get(c.group);
        if (!g) {
          g = this.doc.createElement('optgroup');
          g.setAttribute('label', c.group);
          groups.set(c.group, g);
          nodes.push(g);
        }
        g.append(o);
      }
      select.replaceChildren(...nodes);
      const want = ids[i] ?? NO_SETUP;
      select.value = choices.some((c) => c.id === want) ? want : NO_SETUP;
    });
  }
}

/** Builds the lab's button at the top of `container` and its dialog. */
export function mountLab(container: HTMLElement, options: LabPanelOptions): LabPanel {
  return new LabPanel(container, options);
}
