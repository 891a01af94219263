/**
 * Dynamic resolution for the driving view, then slower charts: when the page cannot keep up
 * with the display, the view's backing store is drawn at fewer pixels and the browser scales
 * it up to the element's size; at the lowest resolution, the next levels halve and quarter
 * the telemetry charts' redraw rate (`chartRate`), which the driving view needs more than the
 * charts do. The 2-D canvas is rasterised in software on the page's main thread when there is no
 * GPU (and in part even with one), at a cost that follows the pixel count: at 4× CPU
 * throttling on a 1400 × 900 desktop that raster is about 40 % of the main thread (README,
 * Benchmarks). Drawing at 0.7 of the resolution halves it.
 *
 * The controller watches the intervals between frames. Over a window of `WINDOW` frames, a
 * mean interval longer than that of `LOW_FPS`, or `LONG_FRAMES_DOWN` frames over 25 ms (a
 * page at 55 fps on average that drops every tenth frame), steps one level down, and so do
 * `LONG_WINDOW_DOWN` frames over 25 ms in a window of `LONG_WINDOW` (a page that drops one
 * frame in sixty, which a driver sees as a stutter every second); a stretch of
 * `RAISE_FRAMES` frames at the display's rate (a mean interval within `FAST_FRAME_MS` and at
 * most `RAISE_LONG_FRAMES` frames over 25 ms: a browser's frames jitter) steps one level up. A step up that is followed by a step
 * down within `RELAPSE_FRAMES` frames doubles the wait before the next try (up to 16×), so a
 * page at the edge settles instead of flickering between two levels. After every change it
 * waits `WINDOW` frames (the new size takes a frame or two to show in the intervals). It
 * allocates nothing per frame.
 */

/** One level of the page's quality. */
export interface QualityLevel {
  /** The view's backing store as a fraction of CSS px × devicePixelRatio, (0, 1]. */
  readonly scale: number;
  /** The share of the telemetry charts' redraw rate, (0, 1]. */
  readonly chartRate: number;
}

/** The quality levels, best first. */
export const QUALITY_LEVELS: readonly QualityLevel[] = [
  { scale: 1, chartRate: 1 },
  { scale: 0.85, chartRate: 1 },
  { scale: 0.7, chartRate: 1 },
  { scale: 0.6, chartRate: 1 },
  { scale: 0.5, chartRate: 1 },
  { scale: 0.5, chartRate: 0.5 },
  { scale: 0.5, chartRate: 0.25 },
];

/** Frames per evaluation window. */
export const WINDOW = 30;
/** Below this frame rate over a window, draw at fewer pixels. */
export const LOW_FPS = 52;
/** Frames over 25 ms in one window that step down even at a good mean rate. */
export const LONG_FRAMES_DOWN = 3;
/** Frames of the longer window that counts the odd dropped frame. */
export const LONG_WINDOW = 120;
/** Frames over 25 ms in a LONG_WINDOW that step down. */
export const LONG_WINDOW_DOWN = 2;
/** Frames of a stretch at the display's rate before trying one level up. */
export const RAISE_FRAMES = 180;
/** The mean frame interval of such a stretch at most (60 Hz with some jitter), ms. */
export const FAST_FRAME_MS = 17.5;
/** Frames over 25 ms that such a stretch may hold. */
export const RAISE_LONG_FRAMES = 1;
/** A drop this soon after a raise (frames) counts as a relapse. */
export const RELAPSE_FRAMES = 240;

/** Chooses the view's render scale and the charts' rate from the frame intervals. */
export class AdaptiveRenderScale {
  /** Index into QUALITY_LEVELS. */
  private level = 0;
  /** Adapts at all; off, the scale stays at 1. */
  enabled = true;
  private sumMs = 0;
  private n = 0;
  private long = 0;
  private longWinN = 0;
  private longWinLong = 0;
  private fastSumMs = 0;
  private fastN = 0;
  private fastLong = 0;
  private holdFrames = 0;
  private sinceRaise = Number.POSITIVE_INFINITY;
  private raiseWait = RAISE_FRAMES;
  /** Level changes made (for the benchmark and the debug overlay). */
  changes = 0;

  /** The current scale, (0, 1]. */
  get scale(): number {
    return this.enabled ? QUALITY_LEVELS[this.level]!.scale : 1;
  }

  /** The share of the charts' redraw rate the page affords now, (0, 1]. */
  get chartRate(): number {
    return this.enabled ? QUALITY_LEVELS[this.level]!.chartRate : 1;
  }

  /**
   * Feeds the interval since the previous frame, ms (NaN after a pause or a hidden tab: the
   * window starts again). Returns true when the scale changed.
   */
  frame(intervalMs: number): boolean {
    if (!this.enabled) return false;
    if (!(intervalMs > 0) || !Number.isFinite(intervalMs) || intervalMs > 1000) {
      this.restartWindow();
      this.restartStretch();
      return false;
    }
    this.sinceRaise++;
    if (this.holdFrames > 0) {
      this.holdFrames--;
      return false;
    }
    this.sumMs += intervalMs;
    this.n++;
    this.fastSumMs += intervalMs;
    this.fastN++;
    this.longWinN++;
    if (intervalMs > 25) {
      this.fastLong++;
      this.long++;
      this.longWinLong++;
    }
    if (this.n >= WINDOW) {
      // Judged at the end of each short window; the long one starts again every LONG_WINDOW.
      const slow =
        this.sumMs / this.n > 1000 / LOW_FPS ||
        this.long >= LONG_FRAMES_DOWN ||
        this.longWinLong >= LONG_WINDOW_DOWN;
      this.sumMs = 0;
      this.n = 0;
      this.long = 0;
      if (this.longWinN >= LONG_WINDOW) {
        this.longWinN = 0;
        this.longWinLong = 0;
      }
      if (slow && this.level < QUALITY_LEVELS.length - 1) {
        if (this.sinceRaise < RELAPSE_FRAMES)
          this.raiseWait = Math.min(16 * RAISE_FRAMES, 2 * this.raiseWait);
        this.level++;
        return this.changed();
      }
    }
    if (this.fastN >= this.raiseWait) {
      const fast =
        this.fastSumMs / this.fastN <= FAST_FRAME_MS && this.fastLong <= RAISE_LONG_FRAMES;
      this.restartStretch();
      if (fast && this.level > 0) {
        this.level--;
        this.sinceRaise = 0;
        return this.changed();
      }
    }
    return false;
  }

  /** Back to full resolution (a resize, or the user asked). */
  reset(): void {
    this.level = 0;
    this.raiseWait = RAISE_FRAMES;
    this.sinceRaise = Number.POSITIVE_INFINITY;
    this.restartWindow();
  }

  private restartStretch(): void {
    this.fastSumMs = 0;
    this.fastN = 0;
    this.fastLong = 0;
  }

  private changed(): boolean {
    this.changes++;
    this.restartStretch();
    this.restartWindow();
    this.holdFrames = WINDOW;
    return true;
  }

  private restartWindow(): void {
    this.sumMs = 0;
    this.n = 0;
    this.long = 0;
    this.longWinN = 0;
    this.longWinLong = 0;
  }
}
