/**
 * The telemetry recorder: samples the car on the fixed physics step (every step or every
 * k-th), never on render frames, into a preallocated columnar ring buffer holding every CLI
 * channel (`CHANNELS`, written by `writeSample`), so that the page's graphs and its CSV export
 * use exactly the CLI's names, order and format.
 *
 * The ring keeps `historyS` seconds (what the export writes); the charts show the last
 * `windowS` seconds of it (the rolling window, 10 s by default).
 */
import { type CarState, CHANNEL_COUNT, channelIndex, DEFAULT_DT_S } from 'car-physics-engine';
import { writeSample } from 'car-physics-engine/model';
import { TelemetryWriter } from '../sim/format';
import { ColumnRing } from './ring-buffer';

/** Column of the time channel `t` (always the first). */
export const TIME_CHANNEL = channelIndex('t');

/** Options of a recorder. Every field is optional. */
export interface RecorderOptions {
  /** The physics step the recorder is fed on, s. Default `DEFAULT_DT_S` (0.001 s). */
  dtS?: number;
  /**
   * Record every k-th step (k ≥ 1). Default: the k that brings the sample rate closest to
   * `sampleRateHz` without exceeding it, at least 1.
   */
  every?: number;
  /** Wanted sample rate when `every` is not given, Hz. Default 100. Range [1, 1/dtS]. */
  sampleRateHz?: number;
  /** Seconds of history kept for export (and the longest window), s. Default 60. Range [1, 3600]. */
  historyS?: number;
  /** Rolling window shown by the charts, s. Default 10. Range (0, historyS]. */
  windowS?: number;
}

/** Default rolling window, s. */
export const DEFAULT_WINDOW_S = 10;
/** Default history kept for export, s. */
export const DEFAULT_HISTORY_S = 60;
/** Default sample rate, Hz. */
export const DEFAULT_SAMPLE_RATE_HZ = 100;

/**
 * Records telemetry samples on the physics step. Allocates its storage once (the ring, one
 * scratch row); `record` allocates nothing.
 */
export class TelemetryRecorder {
  /** The samples: one column per channel of `CHANNELS`, in its order. */
  readonly ring: ColumnRing;
  /** A sample is taken on every `every`-th call of `record` (the first call included). */
  readonly every: number;
  /** The physics step, s. */
  readonly dtS: number;
  /** Nominal time between samples, dtS·every, s. */
  readonly sampleIntervalS: number;
  /** Seconds the ring holds, s (capacity = historyS / sampleIntervalS + 1 samples). */
  readonly historyS: number;
  private windowSValue: number;
  private pausedValue = false;
  /** Steps counted since the last sample was due (0 = this call samples). */
  private phase = 0;
  /** Bumped on every change of the content (a sample, a clear), so readers can skip work. */
  private versionValue = 0;
  private readonly row = new Float64Array(CHANNEL_COUNT);
  /** The ring's time column (read in place: a double returned from a call would be boxed). */
  private readonly timeCol: Float64Array;

  constructor(opts: RecorderOptions = {}) {
    const dt = opts.dtS ?? DEFAULT_DT_S;
    if (!(dt > 0 && Number.isFinite(dt))) throw new RangeError(`dtS must be > 0: ${dt}`);
    let every = opts.every;
    if (every === undefined) {
      const rate = opts.sampleRateHz ?? DEFAULT_SAMPLE_RATE_HZ;
      if (!(rate > 0)) throw new RangeError(`sampleRateHz must be > 0: ${rate}`);
      // Smallest k with k·dt ≥ 1/rate (a hair of tolerance so 0.01/0.001 gives 10, not 11).
      every = Math.max(1, Math.ceil(1 / (rate * dt) - 1e-9));
    }
    if (!Number.isInteger(every) || every < 1) throw new RangeError(`every must be ≥ 1: ${every}`);
    const history = opts.historyS ?? DEFAULT_HISTORY_S;
    if (!(history >= 1 && history <= 3600)) {
      throw new RangeError(`historyS must be in [1, 3600]: ${history}`);
    }
    this.dtS = dt;
    this.every = every;
    this.sampleIntervalS = dt * every;
    this.historyS = history;
    this.ring = new ColumnRing(CHANNEL_COUNT, Math.ceil(history / this.sampleIntervalS) + 1);
    this.timeCol = this.ring.columns[TIME_CHANNEL]!;
    this.windowSValue = clampWindow(opts.windowS ?? DEFAULT_WINDOW_S, history);
  }

  /** Rolling window the charts show, s; setting clamps it to (0, historyS]. */
  get windowS(): number {
    return this.windowSValue;
  }

  set windowS(s: number) {
    const w = clampWindow(s, this.historyS);
    if (w !== this.windowSValue) {
      this.windowSValue = w;
      this.versionValue++;
    }
  }

  /** True while paused: `record` ignores every call. */
  get paused(): boolean {
    return this.pausedValue;
  }

  /** Freezes (true) or resumes (false) recording. */
  setPaused(paused: boolean): void {
    this.pausedValue = paused;
  }

  /** Changes whenever the content or the window changes. */
  get version(): number {
    return this.versionValue;
  }

  /** Number of samples held. */
  get length(): number {
    return this.ring.length;
  }

  /**
   * Call once per fixed physics step, after the step. Takes a sample on the first call and
   * on every `every`-th after it. Returns true if a sample was taken.
   *
   * - Paused: ignored (not counted).
   * - Time not advancing (`state.timeS` equal to the newest sample's): ignored, so calling
   *   twice on one state does not duplicate a row (uPlot needs strictly ascending x).
   * - Time going backwards (the car was reset): the history is cleared and this state is
   *   sampled as the first of a new run.
   */
  record(state: CarState): boolean {
    if (this.pausedValue) return false;
    const ring = this.ring;
    const n = ring.length;
    if (n > 0) {
      const last = this.timeCol[ring.slot(n - 1)]!;
      const t = state.timeS;
      if (t === last) return false;
      if (t < last) this.clear();
    }
    const take = this.phase === 0;
    this.phase = this.phase + 1 === this.every ? 0 : this.phase + 1;
    if (!take) return false;
    writeSample(state, this.row, 0);
    this.ring.pushRow(this.row, 0);
    this.versionValue++;
    return true;
  }

  /** Drops every sample; the next `record` samples. */
  clear(): void {
    this.ring.clear();
    this.phase = 0;
    this.versionValue++;
  }

  /** Newest value of the channel at column `channel` (see `channelIndex`); NaN when empty. */
  latest(channel: number): number {
    return this.ring.last(channel);
  }

  /**
   * Ordered index (0 = oldest held) of the first sample inside the rolling window, i.e. with
   * t ≥ t_newest − windowS (to a relative 1e-9 of the window, so that the float noise of the
   * summed step times does not drop the sample exactly on the edge). 0 when empty.
   */
  windowStart(): number {
    const ring = this.ring;
    const col = this.timeCol;
    const n = ring.length;
    if (n === 0) return 0;
    const w = this.windowSValue;
    const from = col[ring.slot(n - 1)]! - w - 1e-9 * w;
    // ColumnRing.lowerBound, inlined: passing the double bound to a call would box it.
    let lo = 0;
    let hi = n;
    while (lo < hi) {
      const mid = (lo + hi) >>> 1;
      if (col[ring.slot(mid)]! < from) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  /**
   * Every held sample as CSV in the CLI's format (`TelemetryWriter`: a header of the channel
   * names, then one row per sample, oldest first, numbers in their shortest exact form).
   * Allocates the text; call on demand, not per frame.
   */
  exportCsv(): string {
    const chunks: string[] = [];
    const w = new TelemetryWriter('csv', (c) => chunks.push(c));
    const n = this.ring.length;
    const row = new Float64Array(CHANNEL_COUNT);
    for (let i = 0; i < n; i++) {
      this.ring.readRow(i, row, 0);
      w.write(row);
    }
    w.end();
    return chunks.join('');
  }
}

function clampWindow(s: number, historyS: number): number {
  if (!(s > 0)) throw new RangeError(`windowS must be > 0: ${s}`);
  return s < historyS ? s : historyS;
}
