/**
 * What other parts of the page read from the telemetry charts and ask of them (the equation
 * inspector, src/ui/inspector/inspector-panel.ts): the time of the sample under the shared time cursor,
 * to listeners, and one channel's series highlighted.
 *
 * The cursor's time is read from the recorder's ring (its `t` column) for the sample the charts
 * already track under the cursor (charts.ts `hoverAbs`). With nobody listening the charts' cursor
 * hook does one length check and nothing else: no read, no call, no allocation.
 *
 * A highlight focuses the series (uPlot's `setSeries(i, { focus: true })`: the chart's other
 * series are dimmed to uPlot's focus alpha, 0.3), outlines its chart and its legend entry
 * (classes `tm-focus`, `tm-focus-series`), shows the chart if it was hidden and scrolls it into
 * view. uPlot's focus by proximity is off in these charts (`cursor.focus.prox` < 0), so the
 * highlight stays until it is cleared or another channel is highlighted.
 */
import type uPlot from 'uplot';
import { TIME_CHART_IDS, TIME_SERIES, type TimeChartId } from './chart-series';
import { TIME_CHANNEL } from './recorder';
import type { ColumnRing } from './ring-buffer';

/** A series of a time chart: the chart, and the series' index in uPlot (1 = the first after x). */
export interface SeriesRef {
  readonly id: TimeChartId;
  readonly series: number;
}

/** The chart and uPlot series that plot a channel (CLI name), or null when none does. */
export function seriesOfChannel(channel: string): SeriesRef | null {
  for (const id of TIME_CHART_IDS) {
    const i = TIME_SERIES[id].findIndex((s) => s.channel === channel);
    if (i >= 0) return { id, series: i + 1 };
  }
  return null;
}

/** What a highlight needs of the charts (TelemetryCharts provides it). */
export interface LinkedCharts {
  /** The uPlot instance of a time chart. */
  chart(id: TimeChartId): uPlot;
  /** The chart's figure (caption, plot and legend). */
  figure(id: TimeChartId): HTMLElement;
  /** Shows a hidden chart. */
  show(id: TimeChartId): void;
}

const FOCUS = { focus: true } as const;

/** The cursor's listeners and the highlighted series of one set of charts. */
export class ChartLinks {
  private readonly listeners: ((timeS: number) => void)[] = [];
  private focused: SeriesRef | null = null;

  constructor(
    private readonly ring: ColumnRing,
    private readonly charts: LinkedCharts,
  ) {}

  /** Whether anybody listens to the cursor (the charts' hook checks this before anything else). */
  get listening(): boolean {
    return this.listeners.length > 0;
  }

  /** The time of absolute sample `abs` of the ring, s; NaN for −1 or a sample no longer held. */
  timeOf(abs: number): number {
    const ring = this.ring;
    const k = abs - ring.firstAbsolute;
    return abs >= 0 && k >= 0 && k < ring.length
      ? ring.columns[TIME_CHANNEL]![ring.slot(k)]!
      : Number.NaN;
  }

  /**
   * Subscribes to the time cursor: `fn(timeS)` each time the sample under it changes, with that
   * sample's simulated time, s, or NaN when the cursor leaves the charts. Returns the unsubscribe
   * function.
   */
  onCursorTime(fn: (timeS: number) => void): () => void {
    this.listeners.push(fn);
    return () => {
      const i = this.listeners.indexOf(fn);
      if (i >= 0) this.listeners.splice(i, 1);
    };
  }

  /**
   * The cursor is on absolute sample `abs` of the ring (`ColumnRing.totalPushed` numbering; −1:
   * off the charts). Call only when `listening`.
   */
  cursorMoved(abs: number): void {
    const t = this.timeOf(abs);
    const ls = this.listeners;
    for (let i = ls.length - 1; i >= 0; i--) ls[i]!(t);
  }

  /** The series highlighted now, or null. */
  get highlighted(): SeriesRef | null {
    return this.focused;
  }

  /**
   * Highlights the series of `channel` (a CLI channel name; a trailing `@prev`, the step before,
   * names the same series), or clears the highlight with null. Returns the chart highlighted, or
   * null when no time chart plots the channel (the previous highlight is cleared either way).
   */
  highlight(channel: string | null): TimeChartId | null {
    const prev = this.focused;
    if (prev) {
      this.charts.chart(prev.id).setSeries(null, FOCUS);
      this.mark(prev, false);
      this.focused = null;
    }
    if (channel === null) return null;
    const ref = seriesOfChannel(channel.replace(/@prev$/, ''));
    if (!ref) return null;
    this.charts.show(ref.id);
    this.charts.chart(ref.id).setSeries(ref.series, FOCUS);
    this.mark(ref, true);
    this.focused = ref;
    this.charts.figure(ref.id).scrollIntoView?.({ block: 'start', behavior: 'smooth' });
    return ref.id;
  }

  private mark(ref: SeriesRef, on: boolean): void {
    const fig = this.charts.figure(ref.id);
    fig.classList.toggle('tm-focus', on);
    // uPlot's legend rows: one per series, x first (its row is the time).
    const row = fig.querySelectorAll('.u-legend .u-series')[ref.series];
    row?.classList.toggle('tm-focus-series', on);
  }
}
