/**
 * Reads the recorder's rolling window out as uPlot's columnar data: for each group (one
 * chart) the time column and the group's columns, oldest first, each optionally scaled into
 * a display unit (m/s → km/h, m/s² → g, rad → °).
 *
 * Two modes:
 * - exact: every sample of the window (paused charts, where the user reads values and zooms);
 * - decimated to at most about `maxPoints` points (live charts): the window is cut into
 *   buckets of m consecutive samples and each bucket gives two points, its minimum and its
 *   maximum in the order they occurred (per column), at the times of the bucket's first and
 *   last sample; the newest sample follows exactly. Every peak of the signal survives (the
 *   envelope is what a line a pixel or two wide can show anyway), and the canvas gets a
 *   fraction of the lineTo calls, which is what a chart redraw costs. Buckets are aligned to
 *   absolute sample numbers, so a scrolling window keeps its buckets and the picture does
 *   not shimmer.
 *
 * Every column gets one preallocated Float64Array of the ring's capacity. uPlot takes its
 * point count from the arrays' length, so a group's data are views of the first n entries;
 * the views are cached for the last few lengths (a sliding window's point count only ever
 * alternates between neighbours). In steady state `read` allocates nothing and hands uPlot
 * the same arrays every time.
 */
import { channelIndex } from 'car-physics-engine';
import { TIME_CHANNEL, type TelemetryRecorder } from './recorder';

/** One column of a group: a channel and the factor into its display unit. */
export interface ColumnSpec {
  /** Channel name, as in `CHANNELS` (the CLI's column names). */
  readonly channel: string;
  /** Display value = channel value × factor. Default 1 (exact copy). */
  readonly factor?: number;
}

/** Number of lengths whose views are cached per group. */
const VIEW_SLOTS = 4;

/** Below this many points decimation is not worth it: the read is exact. */
const MIN_DECIMATED_POINTS = 16;

interface Column {
  readonly channel: number;
  readonly factor: number;
  readonly buffer: Float64Array;
}

interface Group {
  readonly columns: readonly Column[];
  enabled: boolean;
  /** Cached view sets ([x, ...columns]) and their lengths; −1 = empty slot. */
  readonly slotLen: number[];
  readonly slotData: Float64Array[][];
  /** Slot to overwrite next (the oldest). */
  nextSlot: number;
}

export class WindowReader {
  /** The time column of the last read, s (shared by every group). */
  private readonly time: Float64Array;
  /** Absolute sample number of each point of the last decimated read. */
  private readonly pointSample: Float64Array;
  private readonly groups: Group[] = [];
  private countValue = 0;
  private samplesValue = 0;
  private firstValue = 0;
  private decimatedValue = false;
  private allocationsValue = 0;

  /**
   * @param recorder The source.
   * @param groups One list of columns per group (chart); the time column is implicit.
   * @throws if a channel name is not in `CHANNELS`.
   */
  constructor(
    readonly recorder: TelemetryRecorder,
    groups: readonly (readonly ColumnSpec[])[],
  ) {
    // A decimated read has at most ⌈n/m⌉ + 1 buckets of two points plus one, never more than n.
    const cap = recorder.ring.capacity;
    this.time = new Float64Array(cap);
    this.pointSample = new Float64Array(cap);
    for (const specs of groups) {
      const columns = specs.map((s): Column => {
        const channel = channelIndex(s.channel);
        if (channel < 0) throw new Error(`unknown telemetry channel: ${s.channel}`);
        return { channel, factor: s.factor ?? 1, buffer: new Float64Array(cap) };
      });
      this.groups.push({
        columns,
        enabled: true,
        slotLen: new Array<number>(VIEW_SLOTS).fill(-1),
        slotData: new Array<Float64Array[]>(VIEW_SLOTS).fill([]),
        nextSlot: 0,
      });
    }
  }

  /** Number of groups. */
  get groupCount(): number {
    return this.groups.length;
  }

  /** Number of points of the last read (the length of `data`). */
  get count(): number {
    return this.countValue;
  }

  /** Number of samples the last read covered (= `count` unless decimated). */
  get samples(): number {
    return this.samplesValue;
  }

  /** True if the last read was decimated. */
  get decimated(): boolean {
    return this.decimatedValue;
  }

  /** Absolute sample number (`ColumnRing.totalPushed` numbering) of the first sample read. */
  get firstAbsolute(): number {
    return this.firstValue;
  }

  /**
   * Absolute sample number behind point `i` of the last read: the sample itself when exact,
   * the first or last sample of its bucket when decimated. −1 when out of range.
   */
  sampleAt(i: number): number {
    if (!(i >= 0 && i < this.countValue)) return -1;
    return this.decimatedValue ? this.pointSample[i]! : this.firstValue + i;
  }

  /** Time of the first and last sample read, s (NaN when the last read was empty). */
  get firstTimeS(): number {
    return this.countValue > 0 ? this.time[0]! : NaN;
  }

  get lastTimeS(): number {
    return this.countValue > 0 ? this.time[this.countValue - 1]! : NaN;
  }

  /** How many view sets were created so far (a test and benchmark probe: flat in steady state). */
  get viewAllocations(): number {
    return this.allocationsValue;
  }

  /** Skips (false) or reads (true) a group's columns on `read`. The time column is always read. */
  setEnabled(group: number, enabled: boolean): void {
    this.groups[group]!.enabled = enabled;
  }

  /** True if the group is read. */
  isEnabled(group: number): boolean {
    return this.groups[group]!.enabled;
  }

  /**
   * Reads the recorder's current window (time and every enabled group's columns) into the
   * buffers: exactly if it has at most `maxPoints` samples (or `maxPoints` is below 16),
   * else decimated to about `maxPoints` points (min/max buckets, see the module comment).
   * Returns the number of points.
   *
   * The copy loops are written out here rather than calling ColumnRing methods: a double
   * (a factor, a value) passed to or returned from a call that is not inlined is boxed, that
   * is allocated, per call.
   */
  read(maxPoints = Infinity): number {
    const rec = this.recorder;
    const ring = rec.ring;
    const start = rec.windowStart();
    const n = ring.length - start;
    const cap = ring.capacity;
    const firstAbs = ring.firstAbsolute + start;
    // The rows [start, start + n) lie physically in [p0, p0 + len0) and then [0, n − len0).
    const p0 = n > 0 ? ring.slot(start) : 0;
    const len0 = Math.min(n, cap - p0);
    const cols = ring.columns;
    const tSrc = cols[TIME_CHANNEL]!;
    const tOut = this.time;
    const groups = this.groups;
    this.firstValue = firstAbs;
    this.samplesValue = n;

    const limit = Math.floor(maxPoints);
    if (!(n > limit) || limit < MIN_DECIMATED_POINTS) {
      for (let k = 0; k < len0; k++) tOut[k] = tSrc[p0 + k]!;
      for (let k = len0; k < n; k++) tOut[k] = tSrc[k - len0]!;
      for (let gi = 0; gi < groups.length; gi++) {
        const g = groups[gi]!;
        if (!g.enabled) continue;
        const columns = g.columns;
        for (let ci = 0; ci < columns.length; ci++) {
          const c = columns[ci]!;
          const src = cols[c.channel]!;
          const out = c.buffer;
          const f = c.factor;
          if (f === 1) {
            for (let k = 0; k < len0; k++) out[k] = src[p0 + k]!;
            for (let k = len0; k < n; k++) out[k] = src[k - len0]!;
          } else {
            for (let k = 0; k < len0; k++) out[k] = src[p0 + k]! * f;
            for (let k = len0; k < n; k++) out[k] = src[k - len0]! * f;
          }
        }
      }
      this.countValue = n;
      this.decimatedValue = false;
      return n;
    }

    // Bucket size m: about (limit − 1)/2 buckets of two points, plus the newest sample.
    const m = Math.ceil(n / Math.max(1, Math.floor((limit - 1) / 2)));
    const pLast = p0 + n - 1 < cap ? p0 + n - 1 : p0 + n - 1 - cap;
    const samp = this.pointSample;
    // Time column and sample numbers: the first and last sample of each bucket.
    let o = 0;
    for (let i = 0; i < n;) {
      const end = Math.min(n, i + m - ((firstAbs + i) % m));
      const pa = p0 + i < cap ? p0 + i : p0 + i - cap;
      const pb = p0 + end - 1 < cap ? p0 + end - 1 : p0 + end - 1 - cap;
      tOut[o] = tSrc[pa]!;
      tOut[o + 1] = tSrc[pb]!;
      samp[o] = firstAbs + i;
      samp[o + 1] = firstAbs + end - 1;
      o += 2;
      i = end;
    }
    tOut[o] = tSrc[pLast]!;
    samp[o] = firstAbs + n - 1;
    const count = o + 1;
    for (let gi = 0; gi < groups.length; gi++) {
      const g = groups[gi]!;
      if (!g.enabled) continue;
      const columns = g.columns;
      for (let ci = 0; ci < columns.length; ci++) {
        const c = columns[ci]!;
        const src = cols[c.channel]!;
        const out = c.buffer;
        const f = c.factor;
        let w = 0;
        let p = p0;
        for (let i = 0; i < n;) {
          const end = Math.min(n, i + m - ((firstAbs + i) % m));
          let lo = src[p]!;
          let hi = lo;
          let iLo = i;
          let iHi = i;
          for (let k = i; k < end; k++) {
            const v = src[p]!;
            if (v < lo) {
              lo = v;
              iLo = k;
            } else if (v > hi) {
              hi = v;
              iHi = k;
            }
            p = p + 1 === cap ? 0 : p + 1;
          }
          // In the order they happened, so that the line runs through the bucket as the signal did.
          if (iLo <= iHi) {
            out[w] = lo * f;
            out[w + 1] = hi * f;
          } else {
            out[w] = hi * f;
            out[w + 1] = lo * f;
          }
          w += 2;
          i = end;
        }
        out[w] = src[pLast]! * f;
      }
    }
    this.countValue = count;
    this.decimatedValue = true;
    return count;
  }

  /**
   * The last read as uPlot data for `group`: [time, ...columns], each a view of length
   * `count`. The same array objects are returned while `count` stays within the last few
   * lengths seen. Its content is that of the last `read` (a disabled group's columns keep
   * whatever they held).
   */
  data(group: number): Float64Array[] {
    const g = this.groups[group]!;
    const n = this.countValue;
    for (let s = 0; s < VIEW_SLOTS; s++) if (g.slotLen[s] === n) return g.slotData[s]!;
    const views = [this.time.subarray(0, n)];
    for (const c of g.columns) views.push(c.buffer.subarray(0, n));
    const s = g.nextSlot;
    g.slotLen[s] = n;
    g.slotData[s] = views;
    g.nextSlot = (s + 1) % VIEW_SLOTS;
    this.allocationsValue++;
    return views;
  }
}
