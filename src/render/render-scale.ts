/**
 * Dynamic resolution for the driving view, then slower charts: when the page cannot keep up
 * with the display, the view's backing store is drawn at fewer pixels and the browser scales
 * it up to the element's size; at the lowest resolution, the next levels halve and quarter
 * the telemetry charts' redraw rate (`chartRate`), which the driving view needs more than the
 * charts do. The 2-D canvas is rasterised in software on the page's main thread when there is no
 * GPU (and in part even with one), at a cost that follows the pixel count: at 4× CPU
 * throttling on a 1400 × 900 desktop that raster is about 40 % of the main thread
 * (docs/tests.md#benchmarks). Drawing at 0.7 of the resolution halves it.
 *
 * The controller watches the intervals between frames (a frame over 25 ms is a long one: a
 * dropped frame at 60 Hz). It steps one level down
 *
 *  - at once, on a long frame that comes within `LONG_WINDOW` frames of the previous one (a
 *    stutter every second or two; a lone long frame is jitter), or within
 *    `CHEAP_LONG_WINDOW` where the step keeps the view's size and only slows the charts
 *    (it costs nothing, so it is taken for a page that drops one frame in two hundred);
 *  - at once, on any long frame within `RELAPSE_FRAMES` frames of a step up (the raise did not
 *    hold: a failed try costs one dropped frame, not a window of them), and then doubles the
 *    wait before the next try (up to 16×), so a page at the edge settles instead of
 *    flickering between two levels;
 *  - at the end of a window of `WINDOW` frames whose mean interval is longer than that of
 *    `LOW_FPS`.
 *
 * When a step down is due (but for a relapse) and the frames since the last judgement ran
 * below `FAR_TOO_SLOW_FPS`, or more than `FAR_TOO_BUSY_SHARE` of the recent frames kept
 * the main thread busy past `VIEW_RAISE_BUSY_MS` (see below), it steps two levels: a page
 * that far behind needs the pixels halved twice, and each change of the view's size costs
 * dropped frames of its own. With the ladder held at each scale on the benchmark's drive, at
 * 4× CPU throttling the page at full resolution dropped one or two frames a second while four
 * frames in five were that busy; with the view at 0.7 it was every second frame; at 1×, one
 * frame in a hundred. `npm run bench:browser` reports the share ("% over 8 ms") at the level
 * where the ladder settles.
 *
 * A stretch of `RAISE_FRAMES` frames at the display's rate (a mean interval within
 * `FAST_FRAME_MS`: a browser's frames jitter) and without a long frame steps one level up: a
 * page that drops one frame in a few hundred (the target is under 1 %) stays where it is
 * rather than try a level that drops more. A step up that grows the view (about twice the
 * pixels) also needs room in the frames: at most `VIEW_RAISE_BUSY_SHARE` of the stretch's
 * frames may keep the main thread busy for more than `VIEW_RAISE_BUSY_MS` (./frame-busy.ts;
 * frames not measured do not count). A page that holds 60 fps with little to spare would
 * drop frames at the larger size, and each try costs about four (a new backing store, the
 * HUD's glyphs and the ground drawn again at the new size, then the step back): at 4× CPU
 * throttling the page at half resolution is busy 8 ms a frame on average, with every tenth
 * frame over 13 ms; at 1× 3–4 ms, with nine frames in ten under 6 ms (both viewports).
 *
 * After a step down it waits `DOWN_HOLD` frames (the new size shows in a frame or two);
 * after a step up `UP_HOLD` frames (the frame that grows the canvas may be long itself); at
 * the start `WINDOW` frames (the page's first frames compile and mount). It allocates
 * nothing per frame.
 */

/** One level of the page's quality. */
export interface QualityLevel {
  /** The view's backing store as a fraction of CSS px × devicePixelRatio, (0, 1]. */
  readonly scale: number;
  /** The share of the telemetry charts' redraw rate, (0, 1]. */
  readonly chartRate: number;
}

/**
 * The quality levels, best first. Each step of the view's scale about halves its pixels:
 * few steps, because each change of the view's size costs a new backing store, and the
 * first drawing into it took 40–60 ms at 4× CPU throttling (about three dropped frames);
 * the charts' rate costs nothing to change.
 */
export const QUALITY_LEVELS: readonly QualityLevel[] = [
  { scale: 1, chartRate: 1 },
  { scale: 0.7, chartRate: 1 },
  { scale: 0.5, chartRate: 1 },
  { scale: 0.5, chartRate: 0.5 },
  { scale: 0.5, chartRate: 0.25 },
];

/** Frames per evaluation window of the mean rate; also the hold at the start. */
export const WINDOW = 30;
/** Below this frame rate over a window, step down. */
export const LOW_FPS = 52;
/** Below this frame rate when a step down is due, step two levels. */
export const FAR_TOO_SLOW_FPS = 40;
/** Two long frames (over 25 ms) closer than this many frames step down. */
export const LONG_WINDOW = 120;
/** The same where the step down keeps the view's size (it only slows the charts). */
export const CHEAP_LONG_WINDOW = 240;
/** Frames of a stretch at the display's rate before trying one level up. */
export const RAISE_FRAMES = 300;
/** The mean frame interval of such a stretch at most (60 Hz with some jitter), ms. */
export const FAST_FRAME_MS = 17.5;
/** After a step up, a long frame within this many frames is a relapse: down at once. */
export const RELAPSE_FRAMES = 240;
/** Frames not judged after a step down. */
export const DOWN_HOLD = 8;
/** Frames not judged after a step up. */
export const UP_HOLD = 3;
/** A step up that grows the view wants frames busy at most this long, ms (half a 60 Hz frame). */
export const VIEW_RAISE_BUSY_MS = 8;
/** The share of a stretch's measured frames that may be busier before the view grows. */
export const VIEW_RAISE_BUSY_SHARE = 0.1;
/**
 * When a step down is due and more than this share of the recent frames (a running mean
 * over about `WINDOW` frames; at least `WINDOW` measured since the last change or gap) were
 * busier than `VIEW_RAISE_BUSY_MS`, it steps two levels.
 */
export const FAR_TOO_BUSY_SHARE = 0.5;
/** A frame interval over this is a long frame (a dropped frame at 60 Hz), ms. */
const LONG_FRAME_MS = 25;

/** Chooses the view's render scale and the charts' rate from the frame intervals. */
export class AdaptiveRenderScale {
  /** Index into QUALITY_LEVELS. */
  private level = 0;
  /** Adapts at all; off, the scale stays at 1. */
  enabled = true;
  private sumMs = 0;
  private n = 0;
  /** Frames judged so far, and the number of the last long one. */
  private frameNo = 0;
  private lastLongAt = Number.NEGATIVE_INFINITY;
  private fastSumMs = 0;
  private fastN = 0;
  private fastLong = 0;
  /** Frames of the stretch whose busy time was measured, and those busier than the limit. */
  private fastBusyN = 0;
  private fastBusyOver = 0;
  /**
   * The share of recent frames busier than the limit: a running mean over about `WINDOW`
   * measured frames since the last change or gap (a change of the CPU's speed shows in it).
   */
  private busyShare = 0;
  private busyN = 0;
  private holdFrames = WINDOW;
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
   * window starts again), and the main thread's busy time of a recent frame, ms (NaN when not
   * measured; ./frame-busy.ts). Returns true when the scale changed.
   */
  frame(intervalMs: number, busyMs = Number.NaN): boolean {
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
    this.frameNo++;
    this.sumMs += intervalMs;
    this.n++;
    this.fastSumMs += intervalMs;
    this.fastN++;
    if (busyMs >= 0) {
      const over = busyMs > VIEW_RAISE_BUSY_MS ? 1 : 0;
      this.fastBusyN++;
      this.fastBusyOver += over;
      this.busyN++;
      this.busyShare += (over - this.busyShare) / Math.min(this.busyN, WINDOW);
    }
    const canDown = this.level < QUALITY_LEVELS.length - 1;
    // Far too slow (a mean interval over that of FAR_TOO_SLOW_FPS since the last judgement,
    // or most recent frames far too busy): two levels at once, one size change
    // instead of two.
    const farTooBusy = this.busyN >= WINDOW && this.busyShare > FAR_TOO_BUSY_SHARE;
    const levels = farTooBusy || this.sumMs / this.n > 1000 / FAR_TOO_SLOW_FPS ? 2 : 1;
    if (intervalMs > LONG_FRAME_MS) {
      this.fastLong++;
      // A step that only slows the charts costs nothing: taken on sparser stutters.
      const cheap =
        canDown && QUALITY_LEVELS[this.level + 1]!.scale === QUALITY_LEVELS[this.level]!.scale;
      const stutter = this.frameNo - this.lastLongAt < (cheap ? CHEAP_LONG_WINDOW : LONG_WINDOW);
      this.lastLongAt = this.frameNo;
      if (canDown && this.sinceRaise < RELAPSE_FRAMES) return this.stepDown(1);
      if (canDown && stutter) return this.stepDown(levels);
    }
    if (this.n >= WINDOW) {
      const slow = this.sumMs / this.n > 1000 / LOW_FPS;
      this.sumMs = 0;
      this.n = 0;
      if (slow && canDown) return this.stepDown(levels);
    }
    if (this.fastN >= this.raiseWait) {
      const fast = this.fastSumMs / this.fastN <= FAST_FRAME_MS && this.fastLong === 0;
      const grows = this.level > 0 && QUALITY_LEVELS[this.level - 1]!.scale > this.scale;
      const room = this.fastBusyOver <= VIEW_RAISE_BUSY_SHARE * this.fastBusyN;
      this.restartStretch();
      if (fast && (room || !grows) && this.level > 0) {
        this.level--;
        this.sinceRaise = 0;
        return this.changed(UP_HOLD);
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
    this.restartStretch();
    this.holdFrames = WINDOW;
  }

  /**
   * `levels` down (as far as there are); a relapse (soon after a raise) doubles the wait
   * before the next raise.
   */
  private stepDown(levels: number): boolean {
    if (this.sinceRaise < RELAPSE_FRAMES)
      this.raiseWait = Math.min(16 * RAISE_FRAMES, 2 * this.raiseWait);
    this.sinceRaise = Number.POSITIVE_INFINITY;
    this.level = Math.min(QUALITY_LEVELS.length - 1, this.level + levels);
    return this.changed(DOWN_HOLD);
  }

  private restartStretch(): void {
    this.fastSumMs = 0;
    this.fastN = 0;
    this.fastLong = 0;
    this.fastBusyN = 0;
    this.fastBusyOver = 0;
  }

  private changed(hold: number): boolean {
    this.changes++;
    this.restartStretch();
    this.restartWindow();
    this.holdFrames = hold;
    return true;
  }

  /** A new start for the windowed judgements: the mean rate, the stutter, the busy share. */
  private restartWindow(): void {
    this.sumMs = 0;
    this.n = 0;
    this.lastLongAt = Number.NEGATIVE_INFINITY;
    this.busyShare = 0;
    this.busyN = 0;
  }
}
