/**
 * The fixed-timestep loop ("Fix Your Timestep", Glenn Fiedler): real time is accumulated and
 * the physics is stepped at its fixed dt; what is left over (less than one step) becomes the
 * interpolation factor alpha for drawing between the last two states.
 *
 * Two guards keep the page alive whatever the clock does:
 *  - the clamp: a frame longer than `maxFrameS` (a hidden tab, a debugger pause, a 2 s hitch)
 *    counts as `maxFrameS` of simulated time, so the car never jumps;
 *  - the bail-out: at most `maxStepsPerFrame` steps are taken per frame; a backlog beyond that
 *    is dropped (the simulation runs slower than real time) instead of spiralling, where each
 *    slow frame would ask for more steps and so make the next frame slower still.
 *
 * The loop has no clock of its own: it is handed timestamps (requestAnimationFrame's, or a
 * fake clock in tests), so it is deterministic and needs no DOM.
 */

/** Options of a FixedStepLoop. */
export interface LoopOptions {
  /** Fixed physics step, s. Default 0.001 (the model's DEFAULT_DT_S). */
  dtS: number;
  /**
   * Longest real frame time counted, s; longer frames are clamped to this.
   * Recommended range [1/30, 0.25]. Default 0.1.
   */
  maxFrameS: number;
  /**
   * Most physics steps taken in one frame; a backlog beyond this is dropped. Must be at least
   * one frame's worth (1/60 s / dtS) or the simulation cannot keep up with real time.
   * Default: the steps of 0.05 s (50 at 1 kHz).
   */
  maxStepsPerFrame: number;
  /** Simulated time of one single-step frame (`stepFrame`), s. Default 1/60. */
  singleStepS: number;
}

/** The defaults for a step of `dtS` seconds. */
export function defaultLoopOptions(dtS = 0.001): LoopOptions {
  return {
    dtS,
    maxFrameS: 0.1,
    maxStepsPerFrame: Math.max(1, Math.round(0.05 / dtS)),
    singleStepS: 1 / 60,
  };
}

/**
 * A physics step callback: advance the simulation by `dtS` seconds (the loop's `options.dtS`,
 * handed over as a number kept boxed: passing it on costs nothing, see `FixedStepLoop`).
 */
export type StepFn = (dtS: number) => void;

// Tolerance on "one whole step is due", s: absorbs the rounding of summed frame times, so
// that 16.666… ms frames at a 1 ms step give 16 or 17 steps, never 16 and a 0.9999999 alpha.
const DUE_EPS_S = 1e-9;

/**
 * Accumulates real time and steps a simulation at a fixed dt. Allocates nothing per frame or
 * step: V8 passes a number to a function it does not inline as a heap object, and a double
 * read from a field (options.dtS) would be boxed anew for every `step(dt)` (16 B a step), so
 * the loop hands out dt from an array that holds a non-number too, where V8 keeps it boxed.
 */
export class FixedStepLoop {
  /**
   * The options in force: the constructor's, filled in from defaultLoopOptions(dtS) and checked
   * (dtS > 0, maxFrameS ≥ dtS, maxStepsPerFrame ≥ 1; a RangeError otherwise). Fixed for the
   * loop's life.
   */
  readonly options: Readonly<LoopOptions>;
  /** [options.dtS] as a heap number (the null it starts with keeps the array's elements boxed). */
  private readonly dtKept: (number | null)[] = [null];
  /** Real time owed to the simulation, s, in [0, dtS) after every frame. */
  private accumulatorS = 0;
  private lastMs = Number.NaN;
  private pausedFlag = false;
  private alphaValue = 0;

  /** Steps taken in the last frame (or single step). */
  stepsLastFrame = 0;
  /** Frames seen (calls of `frame`, paused or not). */
  frames = 0;
  /** Physics steps taken in total. */
  totalSteps = 0;
  /** Frames whose real time was clamped to maxFrameS. */
  clampedFrames = 0;
  /** Frames that hit maxStepsPerFrame and dropped a backlog. */
  bailouts = 0;
  /** Real time dropped by the clamp and the bail-out together, s. */
  droppedS = 0;

  constructor(options: Partial<LoopOptions> = {}) {
    const o = { ...defaultLoopOptions(options.dtS), ...options };
    if (!(o.dtS > 0)) throw new RangeError(`dtS must be > 0 s, got ${o.dtS}`);
    if (!(o.maxFrameS >= o.dtS)) {
      throw new RangeError(`maxFrameS must be ≥ dtS (${o.dtS} s), got ${o.maxFrameS}`);
    }
    if (!(o.maxStepsPerFrame >= 1)) {
      throw new RangeError(`maxStepsPerFrame must be ≥ 1, got ${o.maxStepsPerFrame}`);
    }
    this.options = o;
    this.dtKept[0] = o.dtS;
  }

  /** Interpolation factor between the previous and the current state, in [0, 1). */
  get alpha(): number {
    return this.alphaValue;
  }

  /** Whether the simulation is paused (frames pass, no steps are taken). */
  get paused(): boolean {
    return this.pausedFlag;
  }

  /** Pauses or resumes; resuming never replays the paused time. */
  setPaused(paused: boolean): void {
    this.pausedFlag = paused;
    this.accumulatorS = 0;
  }

  /**
   * Forgets the last timestamp, so the next frame counts no elapsed time. Call when the clock
   * stopped for reasons that should not advance the simulation (the tab was hidden).
   */
  resync(): void {
    this.lastMs = Number.NaN;
  }

  /** Drops the accumulated time and the interpolation (after a reset of the state). */
  clear(): void {
    this.accumulatorS = 0;
    this.alphaValue = 0;
  }

  /**
   * One frame at timestamp `nowMs` (milliseconds, any monotonic origin): takes the steps that
   * are due by calling `step(dtS)` and returns how many it took. The first frame after
   * construction or `resync()` only sets the clock. A clock that goes backwards counts as 0.
   */
  frame(nowMs: number, step: StepFn): number {
    this.frames++;
    const last = this.lastMs;
    this.lastMs = nowMs;
    this.stepsLastFrame = 0;
    if (this.pausedFlag || Number.isNaN(last)) return 0;
    const o = this.options;
    let elapsedS = (nowMs - last) / 1000;
    if (!(elapsedS > 0)) elapsedS = 0;
    if (elapsedS > o.maxFrameS) {
      this.clampedFrames++;
      this.droppedS += elapsedS - o.maxFrameS;
      elapsedS = o.maxFrameS;
    }
    let acc = this.accumulatorS + elapsedS;
    const dt = this.dtKept[0]!;
    let n = 0;
    while (acc >= dt - DUE_EPS_S && n < o.maxStepsPerFrame) {
      step(dt);
      acc -= dt;
      n++;
    }
    if (acc >= dt - DUE_EPS_S) {
      // Backlog: keep only the fraction of a step, so alpha stays meaningful.
      this.bailouts++;
      let keep = acc % dt;
      if (keep >= dt - DUE_EPS_S) keep = 0;
      this.droppedS += acc - keep;
      acc = keep;
    }
    if (acc < 0) acc = 0;
    this.accumulatorS = acc;
    this.alphaValue = alphaOf(acc, dt);
    this.stepsLastFrame = n;
    this.totalSteps += n;
    return n;
  }

  /**
   * Advances one frame's worth of simulated time (`singleStepS`, rounded to whole steps, at
   * least one) regardless of pause: the single-step of a paused simulation. Returns the steps.
   */
  stepFrame(step: StepFn): number {
    const o = this.options;
    const n = Math.max(1, Math.round(o.singleStepS / o.dtS));
    const dt = this.dtKept[0]!;
    for (let i = 0; i < n; i++) step(dt);
    this.accumulatorS = 0;
    this.alphaValue = 0;
    this.stepsLastFrame = n;
    this.totalSteps += n;
    return n;
  }
}

/** acc/dt, kept inside [0, 1) against rounding. */
function alphaOf(accS: number, dtS: number): number {
  const a = accS / dtS;
  if (!(a > 0)) return 0;
  return a < 1 ? a : 1 - Number.EPSILON;
}

/** Percentile `q` (0…1) of `xs[0..n)` by nearest rank; sorts `xs` in place. NaN for n = 0. */
export function percentile(xs: Float64Array, n: number, q: number): number {
  if (n <= 0) return Number.NaN;
  const v = xs.subarray(0, n).sort();
  const rank = Math.ceil(q * n) - 1;
  return v[rank < 0 ? 0 : rank >= n ? n - 1 : rank]!;
}

/**
 * Frame timing: a ring of the last `capacity` frames' main-thread work (ms) and the intervals
 * between their timestamps (ms), for the fps, percentiles and the test hook. Recording
 * allocates nothing; the statistics sort into a preallocated scratch array.
 */
export class FrameStats {
  /** How many of the last frames the ring keeps (the constructor's, default 1024). */
  readonly capacity: number;
  private readonly work: Float64Array;
  private readonly interval: Float64Array;
  private readonly scratch: Float64Array;
  private head = 0;
  private size = 0;
  private lastMs = Number.NaN;
  /** Frames recorded in total. */
  frames = 0;
  /** Sum of all frames' work, ms. */
  totalWorkMs = 0;

  constructor(capacity = 1024) {
    this.capacity = capacity;
    this.work = new Float64Array(capacity);
    this.interval = new Float64Array(capacity);
    this.scratch = new Float64Array(capacity);
  }

  /** Records a frame at timestamp `nowMs` that took `workMs` of main-thread time. */
  record(nowMs: number, workMs: number): void {
    const i = this.head;
    this.work[i] = workMs;
    this.interval[i] = Number.isNaN(this.lastMs) ? Number.NaN : nowMs - this.lastMs;
    this.lastMs = nowMs;
    this.head = (i + 1) % this.capacity;
    if (this.size < this.capacity) this.size++;
    this.frames++;
    this.totalWorkMs += workMs;
  }

  /** Forgets the interval to the next frame (after a hidden tab, so it is not counted). */
  resync(): void {
    this.lastMs = Number.NaN;
  }

  /** Frames held in the ring. */
  get count(): number {
    return this.size;
  }

  /** The work of the k-th most recent frame (k = 0: the last), ms. */
  workAgo(k: number): number {
    return this.work[(this.head - 1 - k + 2 * this.capacity) % this.capacity]!;
  }

  /** The interval before the k-th most recent frame, ms (NaN after a resync). */
  intervalAgo(k: number): number {
    return this.interval[(this.head - 1 - k + 2 * this.capacity) % this.capacity]!;
  }

  /** Frames per second over the last ~`windowMs` of intervals (0 with too few frames). */
  fps(windowMs = 1000): number {
    let sum = 0;
    let n = 0;
    for (let k = 0; k < this.size && sum < windowMs; k++) {
      const iv = this.intervalAgo(k);
      if (Number.isNaN(iv)) break;
      sum += iv;
      n++;
    }
    return sum > 0 ? (1000 * n) / sum : 0;
  }

  /** Percentile `q` of the last `n` frames' work, ms. */
  workPercentile(q: number, n = this.size): number {
    const m = Math.min(n, this.size);
    for (let k = 0; k < m; k++) this.scratch[k] = this.workAgo(k);
    return percentile(this.scratch, m, q);
  }
}
