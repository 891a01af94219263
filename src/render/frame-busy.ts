/**
 * How long the main thread is busy with a frame, ms: from the start of the animation-frame
 * callback to the first task after it. That task runs once the browser has finished the
 * frame's rendering (style, layout, paint, and the 2-D canvases' software raster), which the
 * callback's own clock does not see: at 4× CPU throttling the rendering is most of the
 * frame (docs/tests.md#benchmarks). The quality ladder (./render-scale.ts) reads it to judge
 * whether a larger view would still fit in a frame.
 *
 * The "first task after" is a message posted to a MessageChannel at the end of the callback
 * (a message, unlike a timer, is not clamped or throttled). Without MessageChannel every
 * reading is NaN: unknown.
 */
export class FrameBusyProbe {
  private channel: MessageChannel | null;
  private startMs = Number.NaN;
  private lastMs = Number.NaN;
  /** The last readings, a ring (for the test hook and the benchmark). */
  private readonly ring: Float64Array;
  private head = 0;
  private held = 0;

  /**
   * @param now The clock the frame's start is read on, ms (the App's).
   * @param Channel The MessageChannel constructor (default: the global one); null for none.
   * @param capacity Readings kept for `ago` (default 1024).
   */
  constructor(
    private readonly now: () => number,
    Channel: typeof MessageChannel | null = globalThis.MessageChannel ?? null,
    capacity = 1024,
  ) {
    this.ring = new Float64Array(Math.max(1, Math.floor(capacity)));
    this.channel = Channel ? new Channel() : null;
    if (this.channel) this.channel.port1.onmessage = this.onMessage;
  }

  /** Call at the end of the frame's callback with the clock time it began, ms. */
  mark(frameStartMs: number): void {
    if (!this.channel) return;
    this.startMs = frameStartMs;
    this.channel.port2.postMessage(null);
  }

  /** The busy time of the last frame measured since the previous call, ms; NaN if none. */
  take(): number {
    const v = this.lastMs;
    this.lastMs = Number.NaN;
    return v;
  }

  /** Readings held for `ago` (up to the capacity). */
  get count(): number {
    return this.held;
  }

  /** The k-th most recent reading (k = 0: the last), ms; NaN past `count`. */
  ago(k: number): number {
    if (!(k >= 0 && k < this.held)) return Number.NaN;
    const n = this.ring.length;
    return this.ring[(this.head - 1 - k + 2 * n) % n]!;
  }

  /** Closes the channel (it would keep a Node process alive); later marks do nothing. */
  dispose(): void {
    if (!this.channel) return;
    this.channel.port1.onmessage = null;
    this.channel.port1.close();
    this.channel.port2.close();
    this.channel = null;
    this.startMs = Number.NaN;
  }

  private readonly onMessage = (): void => {
    if (Number.isNaN(this.startMs)) return;
    const ms = this.now() - this.startMs;
    this.startMs = Number.NaN;
    this.lastMs = ms;
    this.ring[this.head] = ms;
    this.head = (this.head + 1) % this.ring.length;
    if (this.held < this.ring.length) this.held++;
  };
}
