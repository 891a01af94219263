/**
 * The telemetry charts' redraw cycle (./charts.ts builds and owns the charts): when an update
 * starts, what it reads, and how its drawing is spread over the frames.
 *
 * Feeding (uPlot's own advice): the recorder samples on the physics step; the page calls
 * `frame()` once per animation frame. An update starts at most `redrawHz` times a second
 * (10–30 Hz; fewer when the page falls behind) and only when there is something new: it
 * reads the window once (`WindowReader`: columnar Float64Array views reused from frame to
 * frame; decimated to about one point per pixel while live, every sample while paused), then
 * draws the charts one by one, each in its own uPlot `batch` so that it draws at once and
 * can be timed, until the frame's budget (`frameBudgetMs`) is spent, the rest in the next
 * frames. Charts out of sight wait (./on-screen). The legends' numbers are rewritten a few
 * times a second only. Nothing is allocated per frame in steady state but uPlot's Path2D
 * objects; each frame that drew is timed (./timing-ring).
 */
import type uPlot from './uplot';
import type { TelemetryOptions } from './chart-options';
import type { TelemetryRecorder } from './recorder';
import { TimingRing } from './timing-ring';
import type { WindowReader } from './window-reader';

/**
 * How often the legends' numbers are rewritten, ms (divided by `frame`'s rate). Each rewrite
 * is a DOM text change to lay out and paint: at every chart update (10–15 a second) it was a
 * fifth of the main thread at 4× CPU throttling (bench/browser-bench.ts); 4 Hz reads as live.
 */
const LEGEND_INTERVAL_MS = 250;

/** A chart as the cycle draws it (./charts.ts builds them). */
export interface CycleChart {
  readonly kind: 'time' | 'curve';
  readonly u: uPlot;
  /** x range handed to setScale (mutated in place; uPlot reads it during its commit). */
  readonly xr: { min: number; max: number };
  /** The redraw done inside `u.batch`, bound once. */
  readonly update: () => void;
  /** Whether the chart is shown (hidden charts are not drawn). */
  readonly visible: boolean;
}

/** What the cycle reads and asks: the charts' parts (./charts.ts owns each). */
export interface CycleSource {
  readonly recorder: TelemetryRecorder;
  /** The window reader whose data the time charts plot. */
  readonly reader: WindowReader;
  /** The most points a read takes: Infinity (every sample) while paused, else the live budget. */
  readonly readPoints: () => number;
  /** Reads the tyre charts' operating points (the hovered sample's, or the newest). */
  readonly readOperatingPoints: () => void;
  /** Whether a chart is on screen (./on-screen). */
  readonly inSight: (c: CycleChart) => boolean;
  /** The clock, ms. */
  readonly now: () => number;
}

/** The redraw cycle of a set of charts. */
export class RedrawCycle {
  /** The last frame durations that drew (or whole redraws), ms. */
  readonly timings: TimingRing;
  /** Every chart in drawing order (an update walks it from `pos`). */
  private readonly order: CycleChart[] = [];
  private readonly minIntervalMs: number;
  private readonly frameBudgetMs: number;
  /** Next chart of the update in progress, −1 when none is in progress. */
  private pos = -1;
  private xMin = 0;
  private xMax = 1;
  private dirty = true;
  private drawnVersion = -1;
  private lastDrawMs = -Infinity;
  private inRedrawValue = false;
  private legendDueValue = true;
  private lastLegendMs = Number.NEGATIVE_INFINITY;
  private countValue = 0;

  /**
   * @param source what the updates read (the charts' recorder, reader, pause and cursor)
   * @param opts `redrawHz` (updates a second, clamped to 10–30; default 20), `frameBudgetMs`
   *   (drawing time per frame, ms; default 1), `timingSamples` (durations kept; default 600)
   */
  constructor(
    private readonly source: CycleSource,
    opts: Pick<TelemetryOptions, 'redrawHz' | 'frameBudgetMs' | 'timingSamples'>,
  ) {
    const hz = Math.min(30, Math.max(10, opts.redrawHz ?? 20));
    // 0.9: a 60 Hz frame clock lands on the interval give or take a fraction of a millisecond;
    // without the slack every third frame would often slip to every fourth.
    this.minIntervalMs = (1000 / hz) * 0.9;
    this.frameBudgetMs = Math.max(0, opts.frameBudgetMs ?? 1);
    this.timings = new TimingRing(opts.timingSamples ?? 600);
  }

  /** Number of complete updates (every visible chart drawn once) so far. */
  get count(): number {
    return this.countValue;
  }

  /** True while the cycle reads or draws (uPlot's cursor hooks fire then too). */
  get inRedraw(): boolean {
    return this.inRedrawValue;
  }

  /** Whether this update also writes the legends' numbers (every LEGEND_INTERVAL_MS). */
  get legendDue(): boolean {
    return this.legendDueValue;
  }

  /** Appends chart `c` to the drawing order. */
  add(c: CycleChart): void {
    this.order.push(c);
  }

  /** Something changed that the recorder's version does not tell (the view, the parameters). */
  markDirty(): void {
    this.dirty = true;
  }

  /** Back to the live window (after a pause): the next `frame` starts an update at once. */
  resumeLive(): void {
    this.dirty = true;
    this.lastDrawMs = -Infinity;
  }

  /**
   * Once per animation frame (the charts' `frame`, not paused): starts an update if
   * 1/(redrawHz × rate) s (less 10 %) has passed since the last began, that one is finished,
   * and the recorder has new samples (or the view changed), then draws until `frameBudgetMs`
   * is spent. Returns true if it drew something.
   * @param nowMs The frame time, ms.
   * @param rate The share of the redraw rate the page affords now, (0, 1].
   */
  frame(nowMs: number, rate: number): boolean {
    const t0 = this.source.now();
    if (this.pos < 0) {
      const r = rate > 0 && rate <= 1 ? rate : 1;
      if (nowMs - this.lastDrawMs < this.minIntervalMs / r) return false;
      if (!this.dirty && this.source.recorder.version === this.drawnVersion) return false;
      this.lastDrawMs = nowMs;
      this.legendDueValue = nowMs - this.lastLegendMs >= LEGEND_INTERVAL_MS / r;
      if (this.legendDueValue) this.lastLegendMs = nowMs;
      this.begin();
    }
    const budget = this.frameBudgetMs;
    const order = this.order;
    const source = this.source;
    let drew = false;
    while (this.pos < order.length) {
      const c = order[this.pos++]!;
      if (!c.visible || !source.inSight(c)) continue;
      this.drawEntry(c);
      drew = true;
      if (source.now() - t0 >= budget) break;
    }
    if (this.pos >= order.length) this.end();
    if (drew) this.timings.push(source.now() - t0);
    return drew;
  }

  /**
   * Reads the current window and redraws every visible chart now (no throttle, no frame
   * budget, no pause), the legends included. The duration is recorded.
   */
  redraw(): void {
    const t0 = this.source.now();
    this.legendDueValue = true;
    this.begin();
    for (const c of this.order) if (c.visible) this.drawEntry(c);
    this.end();
    this.timings.push(this.source.now() - t0);
  }

  /**
   * Reads the window and draws chart `c` alone (a chart just shown); an update in progress is
   * dropped, not counted.
   */
  drawAlone(c: CycleChart): void {
    this.begin();
    this.pos = -1;
    this.drawEntry(c);
  }

  /** Draws one chart from the update's data, in its own batch so that it draws now. */
  drawEntry(c: CycleChart): void {
    if (c.kind === 'time') {
      c.xr.min = this.xMin;
      c.xr.max = this.xMax;
    }
    this.inRedrawValue = true;
    c.u.batch(c.update);
    this.inRedrawValue = false;
  }

  /**
   * Starts an update: reads the window (every sample when paused, decimated to the chart
   * width when live), fixes the x range of the time charts and the tyre operating points.
   */
  private begin(): void {
    const source = this.source;
    const reader = source.reader;
    const recorder = source.recorder;
    this.inRedrawValue = true;
    const n = reader.read(source.readPoints());
    this.inRedrawValue = false;
    const w = recorder.windowS;
    if (n === 0) {
      this.xMin = 0;
      this.xMax = w;
    } else {
      const first = reader.firstTimeS;
      const last = reader.lastTimeS;
      // Fill from the left until the window is full, then scroll.
      if (last - first < w) {
        this.xMin = first;
        this.xMax = first + w;
      } else {
        this.xMin = last - w;
        this.xMax = last;
      }
    }
    source.readOperatingPoints();
    this.drawnVersion = recorder.version;
    this.dirty = false;
    this.pos = 0;
  }

  private end(): void {
    this.pos = -1;
    this.countValue++;
  }
}
