/**
 * Live telemetry charts drawn with uPlot: a stack of time charts over the recorder's rolling
 * window sharing one cursor (uPlot `cursor.sync`), and two tyre-curve charts with each
 * wheel's operating point on them.
 *
 *   slip     slip ratio per wheel and slip angle front/rear, the tyre's peaks marked
 *            (σ_peak = μ/C_t, α_peak = μ/C_a: where the force saturates);
 *   weight   load per wheel and per axle, the static loads marked (W_f = c/L·m·g, W_r = b/L·m·g);
 *   engine   rpm with the redline, gear as a step line;
 *   motion   speed (km/h), longitudinal and lateral acceleration (g);
 *   torques  drive and brake torque at each wheel, after the aids and differentials (N·m);
 *   aids     how much each driver aid acts (0…1), and the clutch's slip when there is one;
 *   tyreLong F_x/W against slip ratio, tyreLat F_y/W against slip angle (front and rear C_a).
 *
 * The recorder samples on the physics step; the page calls `frame()` once per animation frame,
 * and the redraw cycle (./chart-cycle) decides when an update starts, reads the window once and
 * spreads the drawing over the frames. y ranges are fixed where the parameters bound them.
 *
 * Pause: `setPaused(true)` freezes the charts (a view: the recorder follows the loop, not
 * the charts); the cursor still moves (the tyre charts then show the operating points at the
 * cursor's time), a drag zooms every time chart, a double-click resets to the window, and
 * `setPaused(false)` returns to the live window.
 *
 * The parts: the toolbar (./chart-toolbar), uPlot options and axes (./chart-options), the
 * reference lines and operating points (./chart-markers), the redraw cycle and its timings
 * (./chart-cycle, ./timing-ring); this file builds the charts and owns them: their entries,
 * visibility, sizes, pause, parameters, cursor and export.
 */
import uPlot from './uplot';
import 'uplot/dist/uPlot.min.css';
import './telemetry.css';
import type { CarParams } from 'car-physics-engine';
import { type CycleChart, RedrawCycle } from './chart-cycle';
import { ChartLinks, seriesOfChannel } from './chart-links';
import { type ChartState, applyReference } from './chart-markers';
import {
  type OptionsContext,
  type TelemetryOptions,
  curveOptions,
  timeOptions,
} from './chart-options';
import {
  CHART_IDS,
  CHART_TITLES,
  type ChartId,
  DEFAULT_CHART_IDS,
  TIME_CHART_IDS,
  TIME_SERIES,
  type TimeChartId,
} from './chart-series';
import { type Toolbar, buildToolbar } from './chart-toolbar';
import { downloadText } from './download';
import { OnScreen } from './on-screen';
import type { TelemetryRecorder } from './recorder';
import { type ChartReference, chartReference } from './reference';
import { TyreCurves } from './tyre-curves';
import type { RedrawStats } from './timing-ring';
import { WindowReader } from './window-reader';

export { CHART_IDS, type ChartId, DEFAULT_CHART_IDS } from './chart-series';
export type { RedrawStats } from './timing-ring';
export type { TelemetryOptions } from './chart-options';

/** A chart: its figure, reference state and uPlot, and how the cycle draws it (./chart-cycle). */
interface ChartEntry extends CycleChart {
  readonly id: ChartId;
  readonly figure: HTMLElement;
  readonly state: ChartState;
  /** Reader group (time charts), −1 for the curve charts. */
  readonly group: number;
  visible: boolean;
  widthPx: number;
}

let mountCount = 0;

/**
 * The telemetry panel: builds the charts into `container` (DOM handed in) and draws the
 * recorder's samples. Create with `mountTelemetry`.
 */
export class TelemetryCharts {
  /** The panel's root element (inside the container). */
  readonly element: HTMLElement;
  private readonly doc: Document;
  private readonly reader: WindowReader;
  private readonly entries = new Map<ChartId, ChartEntry>();
  private readonly now: () => number;
  private readonly heightPx: number;
  private readonly fallbackWidthPx: number;
  private readonly span: number;
  private readonly pointsPerPx: number;
  /** When the charts redraw, and how the drawing is spread over the frames (./chart-cycle). */
  private readonly cycle: RedrawCycle;
  private readonly csvFilename: string;
  private readonly toolbar: Toolbar;
  private readonly resizeObserver: ResizeObserver | null;
  private readonly onScreen = new OnScreen(globalThis.window ?? null, () => this.cycle.markDirty());
  private readonly optionsContext: OptionsContext;

  private ref: ChartReference;
  private pausedValue = false;
  private destroyed = false;

  /** The tyre charts' curves and operating points (recomputed in place by setParams). */
  private readonly curves: TyreCurves;
  /** Absolute sample number under the time cursor, −1 when none. */
  private hoverAbs = -1;
  /** The cursor's time for listeners, and the highlighted series (./chart-links). */
  private readonly links: ChartLinks;
  private readonly legendOpts = { idx: 0 };

  constructor(
    container: HTMLElement,
    readonly recorder: TelemetryRecorder,
    opts: TelemetryOptions,
  ) {
    this.doc = container.ownerDocument;
    this.ref = chartReference(opts.params);
    this.now = opts.now ?? (() => performance.now());
    this.heightPx = opts.chartHeightPx ?? 170;
    this.fallbackWidthPx = opts.fallbackWidthPx ?? 360;
    this.span = Math.min(50, Math.max(2, opts.peakSpan ?? 5));
    this.pointsPerPx = Math.min(8, Math.max(0.25, opts.livePointsPerPx ?? 0.75));
    this.csvFilename = opts.csvFilename ?? 'telemetry.csv';
    this.curves = new TyreCurves(opts.curvePoints ?? 241);
    this.curves.sample(opts.params, this.ref, this.span);

    this.reader = new WindowReader(
      recorder,
      TIME_CHART_IDS.map((id) => TIME_SERIES[id]),
    );
    this.cycle = new RedrawCycle(
      {
        recorder,
        reader: this.reader,
        readPoints: () => (this.pausedValue ? Infinity : this.livePoints()),
        readOperatingPoints: () => this.curves.readOperatingPoints(recorder.ring, this.hoverAbs),
        inSight: (c) => this.onScreen.has(c.u.root),
        now: this.now,
      },
      opts,
    );
    this.links = new ChartLinks(recorder.ring, {
      chart: (id) => this.entry(id).u,
      figure: (id) => this.entry(id).figure,
      show: (id) => this.setChartVisible(id, true),
    });

    const d = this.doc;
    container.classList.add('tm-host');
    const root = d.createElement('section');
    root.className = 'tm-root';
    root.setAttribute('aria-label', 'Telemetry');
    this.element = root;
    this.toolbar = buildToolbar(
      d,
      CHART_IDS,
      CHART_TITLES,
      opts.windowChoicesS ?? [5, 10, 20, 30, 60],
      recorder.windowS,
      recorder.historyS,
      {
        toggle: (id, visible) => this.setChartVisible(id, visible),
        window: (s) => this.setWindow(s),
        exportCsv: () => this.downloadCsv(),
      },
    );
    const charts = d.createElement('div');
    charts.className = 'tm-charts';
    root.append(this.toolbar.element, charts);
    container.appendChild(root);
    this.optionsContext = {
      foreground: readForeground(container),
      syncKey: `telemetry-${++mountCount}`,
      widthPx: this.fallbackWidthPx,
      heightPx: this.heightPx,
      gearCount: () => this.ref.gearCount,
      onCursor: (u) => {
        const idx = u.cursor.idx;
        const abs = idx == null || !(u.cursor.left! >= 0) ? -1 : this.reader.sampleAt(idx);
        if (abs === this.hoverAbs) return;
        this.hoverAbs = abs;
        if (this.links.listening) this.links.cursorMoved(abs);
        if (!this.cycle.inRedraw) this.drawCurves();
      },
    };

    const visible = new Set<ChartId>(opts.visible ?? DEFAULT_CHART_IDS);
    for (const id of CHART_IDS) {
      const figure = d.createElement('figure');
      figure.className = 'tm-chart';
      figure.dataset.chart = id;
      const cap = d.createElement('figcaption');
      cap.textContent = CHART_TITLES[id];
      const host = d.createElement('div');
      host.className = 'tm-plot';
      figure.append(cap, host);
      charts.appendChild(figure);
      const entry = this.createEntry(id, figure, host);
      this.onScreen.watch(entry.u.root); // the plot and legend: a caption alone draws nothing
      this.entries.set(id, entry);
      this.cycle.add(entry);
      entry.visible = visible.has(id);
      this.toolbar.toggles.get(id)!.checked = entry.visible;
      figure.hidden = !entry.visible;
      if (entry.group >= 0) this.reader.setEnabled(entry.group, entry.visible);
    }

    const RO = d.defaultView?.ResizeObserver;
    this.resizeObserver = RO ? new RO(() => this.resize()) : null;
    this.resizeObserver?.observe(charts);
    this.resize();
    this.redraw();
  }

  /** True while paused (`setPaused`). */
  get paused(): boolean {
    return this.pausedValue;
  }

  /** Number of complete updates (every visible chart drawn once) so far. */
  get redrawCount(): number {
    return this.cycle.count;
  }

  /** The uPlot instance of a chart (for tests and probes; do not keep it across `destroy`). */
  chart(id: ChartId): uPlot {
    return this.entry(id).u;
  }

  /**
   * Call once per animation frame. Starts an update if 1/(redrawHz × rate) s (less 10 %) has
   * passed since the last began, that one is finished, and the recorder has new samples (or
   * the view changed): the window is read once, then the charts are drawn until
   * `frameBudgetMs` is spent, the rest on the next calls (./chart-cycle). Never draws while
   * paused. Returns true if it drew something.
   * @param nowMs The frame time, ms (e.g. the requestAnimationFrame timestamp). Default: the clock.
   * @param rate The share of the redraw rate the page affords now, (0, 1] (default 1).
   */
  frame(nowMs: number = this.now(), rate = 1): boolean {
    if (this.pausedValue || this.destroyed) return false;
    return this.cycle.frame(nowMs, rate);
  }

  /**
   * Reads the current window and redraws every visible chart now (ignores the throttle, the
   * frame budget and the pause; a paused chart is set back to the whole window). The
   * duration is recorded.
   */
  redraw(): void {
    if (this.destroyed) return;
    this.cycle.redraw();
  }

  /**
   * Freezes (true) or resumes (false) the recorder and the charts. On pause the charts show
   * every sample up to the pause; the cursor, zoom (drag) and reset (double-click) work. On
   * resume the next `frame` returns to the live window.
   */
  setPaused(paused: boolean): void {
    if (paused === this.pausedValue) return;
    this.pausedValue = paused;
    this.toolbar.showPaused(paused);
    if (paused) this.redraw();
    else this.cycle.resumeLive();
  }

  /**
   * Updates the peak markers, static loads, redline, gear axis, fixed ranges and tyre curves
   * for new parameters, and redraws (even while paused; a paused zoom is kept).
   */
  setParams(params: CarParams): void {
    this.ref = chartReference(params);
    this.curves.sample(params, this.ref, this.span);
    for (const e of this.entries.values()) {
      applyReference(e.id, e.state, this.ref, this.span);
      if (e.visible) this.applyScales(e);
    }
    this.cycle.markDirty();
  }

  /** The reference values (peaks, static loads, ranges) derived from the current parameters. */
  get reference(): ChartReference {
    return this.ref;
  }

  /** Sets the rolling window, s (clamped to the recorder's history), and redraws. */
  setWindow(windowS: number): void {
    this.recorder.windowS = windowS;
    this.toolbar.showWindow(this.recorder.windowS);
    this.redraw();
  }

  /** Shows or hides a chart (hidden charts are neither read nor drawn). */
  setChartVisible(id: ChartId, visible: boolean): void {
    const e = this.entry(id);
    if (e.visible === visible) return;
    e.visible = visible;
    this.toolbar.toggles.get(id)!.checked = visible;
    e.figure.hidden = !visible;
    if (e.group >= 0) this.reader.setEnabled(e.group, visible);
    if (!visible) return;
    this.resizeEntry(e);
    this.applyScales(e);
    if (e.kind === 'time') {
      // Read the window for this chart alone; while paused, take over the others' zoom.
      const zoom = this.pausedValue ? this.visibleTimeZoom(e) : null;
      this.cycle.drawAlone(e);
      if (zoom) e.u.setScale('x', zoom);
    } else {
      this.cycle.drawEntry(e);
    }
  }

  /** True if the chart is shown. */
  isChartVisible(id: ChartId): boolean {
    return this.entry(id).visible;
  }

  /**
   * Shows or hides one series of a chart by its legend label (e.g. 'σ RL', 'W front', 'gear',
   * 'RR' on the tyre charts). Throws if there is no such series.
   */
  setSeriesVisible(id: ChartId, label: string, visible: boolean): void {
    const u = this.entry(id).u;
    const i = u.series.findIndex((s, k) => k > 0 && s.label === label);
    if (i < 0) throw new Error(`chart ${id} has no series ${label}`);
    u.setSeries(i, { show: visible });
  }

  /** The legend labels of a chart's series (x excluded), in order. */
  seriesLabels(id: ChartId): string[] {
    return this.entry(id)
      .u.series.slice(1)
      .map((s) => String(s.label));
  }

  /**
   * Subscribes to the shared time cursor: `fn(timeS)` whenever the sample under it changes, with
   * its simulated time, s (the recorder's `t`), or NaN when the cursor leaves the charts.
   * Returns the unsubscribe function. Nobody listening costs the cursor nothing.
   */
  onCursorTime(fn: (timeS: number) => void): () => void {
    return this.links.onCursorTime(fn);
  }

  /** The time of the sample under the time cursor, s; NaN when the cursor is off the charts. */
  get cursorTimeS(): number {
    return this.links.timeOf(this.hoverAbs);
  }

  /**
   * Highlights the series of a telemetry channel (CLI name, e.g. 'loadFL'; `@prev` allowed):
   * focused in its chart (the others dimmed), the chart shown, outlined and scrolled into view;
   * null clears. Returns the chart, or null when no time chart plots the channel.
   */
  highlightChannel(channel: string | null): TimeChartId | null {
    return this.links.highlight(channel);
  }

  /** Whether a time chart plots telemetry channel `channel` (CLI name; `@prev` allowed). */
  plotsChannel(channel: string): boolean {
    return seriesOfChannel(channel.replace(/@prev$/, '')) !== null;
  }

  /** The series highlighted now (`highlightChannel`): its chart and uPlot series index, or null. */
  get highlightedSeries(): { readonly id: TimeChartId; readonly series: number } | null {
    return this.links.highlighted;
  }

  /** Resizes every visible chart to its container's width (call if the layout changed). */
  resize(): void {
    for (const e of this.entries.values()) if (e.visible) this.resizeEntry(e);
  }

  /** The recorded telemetry as CSV (the CLI's format: `TelemetryWriter`). */
  exportCsv(): string {
    return this.recorder.exportCsv();
  }

  /** Downloads `exportCsv()` as a file (the toolbar's Export button). */
  downloadCsv(filename: string = this.csvFilename): void {
    downloadText(this.doc, filename, this.exportCsv());
  }

  /** The last telemetry frame durations (see `RedrawStats`), ms, oldest first (a copy). */
  redrawDurationsMs(): Float64Array {
    return this.cycle.timings.durations();
  }

  /** Mean, median, 95th percentile and maximum of the kept frame durations, ms. */
  redrawStats(): RedrawStats {
    return this.cycle.timings.stats();
  }

  /** Forgets the kept frame durations (e.g. after a warm-up). */
  resetRedrawStats(): void {
    this.cycle.timings.clear();
  }

  /** Removes the charts and the panel from the container and stops observing it. */
  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    this.resizeObserver?.disconnect();
    this.onScreen.disconnect();
    for (const e of this.entries.values()) e.u.destroy();
    this.element.remove();
  }

  // ---------------------------------------------------------------------------------------

  private entry(id: ChartId): ChartEntry {
    const e = this.entries.get(id);
    if (!e) throw new Error(`no telemetry chart ${id}`);
    return e;
  }

  private widthOf(e: ChartEntry): number {
    const w = e.figure.clientWidth;
    return w > 0 ? Math.floor(w) : this.fallbackWidthPx;
  }

  private resizeEntry(e: ChartEntry): void {
    const w = this.widthOf(e);
    if (w === e.widthPx) return;
    e.widthPx = w;
    e.u.setSize({ width: w, height: this.heightPx });
  }

  /** The x range of another visible time chart (a paused zoom), or null. */
  private visibleTimeZoom(except: ChartEntry): { min: number; max: number } | null {
    for (const id of TIME_CHART_IDS) {
      const e = this.entries.get(id)!;
      if (e === except || !e.visible) continue;
      const sx = e.u.scales.x!;
      if (sx.min != null && sx.max != null) return { min: sx.min, max: sx.max };
    }
    return null;
  }

  /** Point budget of a live read: the widest visible time chart × livePointsPerPx. */
  private livePoints(): number {
    let w = 0;
    for (const id of TIME_CHART_IDS) {
      const e = this.entries.get(id)!;
      if (e.visible && e.widthPx > w) w = e.widthPx;
    }
    return Math.round((w > 0 ? w : this.fallbackWidthPx) * this.pointsPerPx);
  }

  /** Hands a chart its fixed ranges (and a curve chart its curves) after a parameter change. */
  private applyScales(e: ChartEntry): void {
    const u = e.u;
    u.batch(() => {
      if (e.kind === 'curve') {
        u.setData(e.id === 'tyreLong' ? this.curves.longData : this.curves.latData, false);
      }
      for (const [key, r] of e.state.ranges) u.setScale(key, { min: r[0], max: r[1] });
      // Rebuild every path and the axes (the gear axis changes with the gear count).
      u.redraw(true, true);
    });
  }

  /** Redraws the tyre curves with the operating points of the hovered (or newest) sample. */
  private drawCurves(): void {
    this.curves.readOperatingPoints(this.recorder.ring, this.hoverAbs);
    const long = this.entries.get('tyreLong')!;
    const lat = this.entries.get('tyreLat')!;
    if (long.visible) this.cycle.drawEntry(long);
    if (lat.visible) this.cycle.drawEntry(lat);
  }

  private createEntry(id: ChartId, figure: HTMLElement, host: HTMLElement): ChartEntry {
    const kind = id === 'tyreLong' || id === 'tyreLat' ? 'curve' : 'time';
    const group = TIME_CHART_IDS.indexOf(id as (typeof TIME_CHART_IDS)[number]);
    const state: ChartState = { markers: [], ranges: new Map() };
    applyReference(id, state, this.ref, this.span);
    let opts: uPlot.Options;
    let data: uPlot.AlignedData;
    if (group >= 0) {
      opts = timeOptions(this.optionsContext, state, TIME_SERIES[TIME_CHART_IDS[group]!]);
      data = this.reader.data(group);
    } else {
      opts =
        id === 'tyreLong'
          ? curveOptions(this.optionsContext, id, state, this.curves.opSlip, this.curves.opLong)
          : curveOptions(this.optionsContext, id, state, this.curves.opAngle, this.curves.opLat);
      data = id === 'tyreLong' ? this.curves.longData : this.curves.latData;
    }
    const u = new uPlot(opts, data, host);
    const xr = { min: 0, max: 1 };
    const legendOpts = this.legendOpts;
    const reader = this.reader;
    const cycle = this.cycle;
    const update =
      group >= 0
        ? (): void => {
            u.setData(reader.data(group), false);
            u.setScale('x', xr);
            const n = reader.count;
            // Not hovering: the legend shows the newest values (a few times a second).
            if (n > 0 && cycle.legendDue && !(u.cursor.left! >= 0)) {
              legendOpts.idx = n - 1;
              u.setLegend(legendOpts, false);
            }
          }
        : (): void => {
            u.redraw(false);
            // Refresh the operating points in the legend (a few times a second).
            if (cycle.legendDue && !(u.cursor.left! >= 0)) {
              legendOpts.idx = 0;
              u.setLegend(legendOpts, false);
            }
          };
    return { id, kind, figure, state, u, group, xr, update, visible: true, widthPx: -1 };
  }
}

/** The container's text colour for the axes (the page's theme), or a dark grey. */
function readForeground(el: HTMLElement): string {
  const view = el.ownerDocument.defaultView;
  const c = view ? view.getComputedStyle(el).color : '';
  return c && c !== 'canvastext' ? c : '#333333';
}

/**
 * Builds the telemetry panel into `container` and returns it. The page then:
 * - calls `recorder.record(state)` after every physics step;
 * - calls `frame(timestamp)` once per animation frame;
 * - calls `setPaused(p)` with the simulation's pause, `setParams(p)` on a parameter change;
 * - calls `destroy()` to remove it.
 */
export function mountTelemetry(
  container: HTMLElement,
  recorder: TelemetryRecorder,
  options: TelemetryOptions,
): TelemetryCharts {
  return new TelemetryCharts(container, recorder, options);
}
