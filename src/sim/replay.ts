/**
 * The replay of a recorded drive (docs/page.md#recording-a-drive): modes "live" (the driver's input
 * drives the car and extends the recording) and "replay" (each physics step takes its controls
 * from the recording, which is not extended; the view, telemetry and step listeners run as
 * usual). The transport: play at 0.1× to 4×, one frame forward or back, jump anywhere.
 *
 * A jump to step n restores the car from its keyframes (./keyframes: the host offers every
 * step's state, live and replaying) at the last keyframe j ≤ max(0, n − windowSteps), tells
 * the seek listeners (they restore their own state at j), and re-simulates from j to n with
 * the recorded controls through the host's step, so that the shadow cars and the telemetry's
 * window (10 s by default) follow. Keyframes not made yet (a loaded recording) are made on
 * the way: the re-simulation starts at the last one there is.
 *
 * Pure and DOM-free: the host (the App) owns the car, the view and the listeners. Playing
 * allocates nothing per step: each step's length reaches the host's step as a number kept
 * boxed (`StepLengths`).
 */
import type { CarState, Controls } from 'car-physics-engine';
import type { ControlCursor } from './control-stream';
import type { DriveRecording } from './drive-recording';
import { Keyframes } from './keyframes';

/** The replay's speeds, × real time. */
export const REPLAY_SPEEDS: readonly number[] = [0.1, 0.25, 0.5, 1, 2, 4];

/** Live driving or replaying the recording. */
export type ReplayMode = 'live' | 'replay';

/** What the replay drives: the App's car, controls, recording and step. */
export interface ReplayHost {
  /** The driver's car (restored in place by a jump). */
  readonly state: CarState;
  /** The controls the step runs with (written from the recording before each step). */
  readonly controls: Controls;
  readonly recording: DriveRecording;
  /**
   * Takes one physics step of `dtS` seconds with `controls` and runs what follows a step (the
   * view, the step listeners); the recording's position is already after it.
   */
  takeStep(dtS: number): void;
  /** Tells the seek listeners that the car is now at step `stepIndex`. */
  emitSeek(stepIndex: number): void;
  /** The car jumped: the view forgets its interpolation and trails. */
  afterJump(): void;
  /** A jump is done (the car at its target): the views redraw. */
  seeked(): void;
}

/** Options of a Replay. */
export interface ReplayOptions {
  /** Spacing of the keyframes, steps (default 1000). */
  keyframeSteps?: number;
  /** Steps re-simulated before a jump's target (the telemetry window), ≥ 0. Default 10 000. */
  windowSteps?: number;
  /** Longest real frame counted, s (as the loop's clamp). Default 0.1. */
  maxFrameS?: number;
}

/** Tolerance on "a whole step is due", s (as the loop's). */
const DUE_EPS_S = 1e-9;

/** Distinct step lengths kept before starting again (an hour at 1 ms has 21). */
const KEPT_LENGTHS = 64;

/**
 * A recording's step lengths as numbers that cost nothing to pass on. V8 hands a number to a
 * function it does not inline (the physics step, a step listener) as a heap object, so a
 * double computed in the caller, as the runner's step t_k+1 − t_k is, is boxed anew at every
 * such call (16 B a step); a number read from an array that holds other things than numbers
 * is a heap object already and is passed as it is. A drive's steps take few lengths (dt to
 * within an ulp, about three for each doubling of the time), so each is boxed once, kept
 * here, and handed out again.
 *
 * No double crosses a call here either: `at(k)` takes the step index (a small integer, never
 * boxed) and reads the kept number at the index `indexOf(k)` returns, which computes the
 * length (k + 1)·dt − k·dt as the recording does (DriveRecording.stepS) and looks it up.
 * Through `stepS` itself the length would be a double returned wherever V8 does not inline
 * it, which depends on what else it inlined there. A loaded file whose duration is not a
 * whole number of steps ends on a shorter step; on such a recording each length is its own
 * `stepS(k)`.
 */
export class StepLengths {
  /** The lengths kept; null fills the rest, so V8 keeps its elements as heap objects. */
  // Stryker disable next-line ArrayDeclaration: every slot at() reads was written by indexOf first (kept[count] = x), so an empty array gives the same numbers.
  private readonly kept: (number | null)[] = new Array<number | null>(KEPT_LENGTHS).fill(null);
  private count = 0;
  /** The recording's epoch that `dtS` and `oddEnd` were read at. */
  private epoch = Number.NaN;
  private dtS = 0;
  // Stryker disable next-line BooleanLiteral: readRecording() sets oddEnd before its first read (epoch starts at NaN, unequal to every recording's epoch).
  private oddEnd = false;

  constructor(
    private readonly recording: Pick<
      DriveRecording,
      'stepS' | 'epoch' | 'stepLengthS' | 'lengthSteps' | 'durationS'
    >,
  ) {}

  /** The length of step `k`, s: the recording's `stepS(k)`, bit for bit (never −0 or NaN). */
  at(k: number): number {
    return this.kept[this.indexOf(k)]!;
  }

  /** Where the length of step `k` is kept (kept now if it was not). */
  private indexOf(k: number): number {
    const rec = this.recording;
    // The step and the end change only with the epoch (a start, a load, a cut).
    // Stryker disable next-line ConditionalExpression: reading again within one epoch reads the same dt and end (they change only with the epoch); `false` is killed.
    if (rec.epoch !== this.epoch) this.readRecording();
    const dt = this.dtS;
    const x = this.oddEnd ? rec.stepS(k) : (k + 1) * dt - k * dt;
    const kept = this.kept;
    // Newest first: the lengths of the drive's present time were added last.
    // Stryker disable next-line ArithmeticOperator,ConditionalExpression,EqualityOperator: a slot is returned only where kept[i] === x (or x is written there), so a missed, stale or out-of-range search only appends x again: the same number; `i < 0` and `kept[i] !== x` are killed.
    for (let i = this.count - 1; i >= 0; i--) if (kept[i] === x) return i;
    // Stryker disable next-line ConditionalExpression,EqualityOperator: wrapping early, never or always only changes which slot receives x; that slot, holding x, is returned.
    if (this.count === KEPT_LENGTHS) this.count = 0;
    kept[this.count] = x;
    // Stryker disable next-line UpdateOperator: count-- returns the same slot, just written with x (later ones go to negative keys, also written before read).
    return this.count++;
  }

  private readRecording(): void {
    const rec = this.recording;
    this.epoch = rec.epoch;
    this.dtS = rec.stepLengthS;
    // Its time is k·dt throughout unless a loaded file's duration ends between two steps.
    // Stryker disable next-line ConditionalExpression,ArithmeticOperator: a loaded file's end (endS) is never a whole number of steps (DriveRecording.load; a cut nulls it), so oddEnd false means endS null and stepS(k) = (k + 1)·dt − k·dt: taking stepS (`true`, `/`) gives the same number; `false` and `===` are killed.
    this.oddEnd = rec.durationS !== rec.lengthSteps * rec.stepLengthS;
  }
}

/** The replay controller of one car and its recording. */
export class Replay {
  /** Snapshots of the driver's car on the recording's step indices. */
  readonly keyframes: Keyframes;
  /** The recording's step lengths, kept boxed (the host's live steps take theirs here too). */
  readonly stepLengths: StepLengths;
  /** Steps re-simulated before a jump's target, so that the telemetry's window refills. */
  windowSteps: number;
  private modeValue: ReplayMode = 'live';
  private speedValue = 1;
  private cursorValue: ControlCursor | null = null;
  // Stryker disable next-line UnaryOperator: read only once cursorValue is set, and then with the epoch it was set at.
  private cursorEpoch = -1;
  private accS = 0;
  private alphaValue = 0;
  private lastMs = Number.NaN;
  private readonly maxFrameS: number;

  constructor(
    private readonly host: ReplayHost,
    options: ReplayOptions = {},
  ) {
    this.keyframes = new Keyframes(options.keyframeSteps);
    this.stepLengths = new StepLengths(host.recording);
    this.windowSteps = options.windowSteps ?? 10_000;
    this.maxFrameS = options.maxFrameS ?? 0.1;
  }

  get mode(): ReplayMode {
    return this.modeValue;
  }

  /** Playback speed, × real time (one of REPLAY_SPEEDS). */
  get speed(): number {
    return this.speedValue;
  }

  set speed(x: number) {
    if (!REPLAY_SPEEDS.includes(x))
      throw new RangeError(
        `replay speed: ${x} is not allowed; expected one of ${REPLAY_SPEEDS.join(', ')}`,
      );
    this.speedValue = x;
  }

  /** The step index of the car (the recording's position). */
  get stepIndex(): number {
    return this.host.recording.stepCount;
  }

  /** Steps in the recording. */
  get lengthSteps(): number {
    return this.host.recording.lengthSteps;
  }

  /** Whether the car is at the end of the recording. */
  get atEnd(): boolean {
    return this.stepIndex >= this.lengthSteps;
  }

  /** Interpolation factor for drawing between the last two states, [0, 1). */
  get alpha(): number {
    return this.alphaValue;
  }

  /** A new recording starts with the car at its step 0: the keyframes start again. */
  restart(): void {
    this.keyframes.clear();
    this.keyframes.offer(0, this.host.state);
  }

  /** Offers the car's state after a step (live or replayed) to the keyframes. */
  afterStep(): void {
    this.keyframes.offer(this.host.recording.stepCount, this.host.state);
  }

  /** Enters replay mode where the car is (the end of the drive, when coming from live). */
  enter(): void {
    this.modeValue = 'replay';
    this.resync();
  }

  /** Back to live driving at the current step: the recording is cut there (drive from here). */
  driveFromHere(): void {
    const k = this.stepIndex;
    this.host.recording.truncate(k);
    this.keyframes.truncate(k);
    this.modeValue = 'live';
  }

  /** Leaves replay mode without touching the recording (a reset or new setup follows). */
  leave(): void {
    this.modeValue = 'live';
  }

  /** Forgets the frame clock (after a pause, or entering replay), so no time is owed. */
  resync(): void {
    this.lastMs = Number.NaN;
    this.accS = 0;
    this.alphaValue = 0;
  }

  private cursor(): ControlCursor {
    const rec = this.host.recording;
    // Stryker disable next-line ConditionalExpression,EqualityOperator: a cursor made anew reads the same records as a kept one (controlsAt(k) reads step k wherever it stood; no epoch is −1, so the first call makes one anyway); `&&`, `cursorEpoch === epoch` and an empty block are killed.
    if (this.cursorValue === null || this.cursorEpoch !== rec.epoch) {
      this.cursorValue = rec.cursor();
      this.cursorEpoch = rec.epoch;
    }
    return this.cursorValue;
  }

  /**
   * Takes the recorded step at the car's step index (its controls and length from the
   * recording); false at the end of the recording.
   */
  stepOnce(): boolean {
    const rec = this.host.recording;
    const k = rec.stepCount;
    if (k >= rec.lengthSteps) return false;
    this.cursor().controlsAt(k, this.host.controls);
    const dt = this.stepLengths.at(k);
    rec.setPosition(k + 1);
    this.host.takeStep(dt);
    this.afterStep();
    return true;
  }

  /**
   * Plays for one frame at clock time `nowMs` (ms): takes the steps due at the replay's
   * speed. Returns the steps taken; at the end of the recording it stops (`atEnd`).
   */
  frame(nowMs: number): number {
    const last = this.lastMs;
    this.lastMs = nowMs;
    // Stryker disable next-line ConditionalExpression: last is NaN only after resync() (acc and alpha 0): the NaN elapsed time is then taken as 0, no step is due (dt ≥ MIN_DT_S = 1e-4 s > 1e-9 s), and acc and alpha stay 0; `true` is killed.
    if (Number.isNaN(last)) return 0;
    let elapsedS = (nowMs - last) / 1000;
    // Stryker disable next-line EqualityOperator: `>= 0` leaves an elapsed 0 (or −0, which adds nothing to acc ≥ +0) as it is; `<= 0` is killed.
    if (!(elapsedS > 0)) elapsedS = 0;
    // Stryker disable next-line EqualityOperator: at elapsedS = maxFrameS either branch leaves maxFrameS; `<=` is killed.
    if (elapsedS > this.maxFrameS) elapsedS = this.maxFrameS;
    const dt = this.host.recording.stepLengthS;
    let acc = this.accS + elapsedS * this.speedValue;
    let n = 0;
    while (acc >= dt - DUE_EPS_S) {
      if (!this.stepOnce()) {
        acc = 0;
        break;
      }
      acc -= dt;
      n++;
    }
    // Stryker disable next-line EqualityOperator: at acc = 0 either branch leaves 0; `>=` is killed.
    if (acc < 0) acc = 0;
    this.accS = acc;
    const a = acc / dt;
    // a < 1 here: the loop ends with acc < dt − 1e-9 s (dt ≤ 1/30 s, so a < 1 − 3e-8), or with
    // acc = 0 at the end, so no clamp below 1 is needed (one, `a < 1 ? a : 1 − ε`, was removed
    // as dead code; no digest moved).
    // Stryker disable next-line ConditionalExpression,EqualityOperator: acc ≥ 0 and dt > 0 make a ≥ 0, and at a = 0 both branches give 0 (`true`, `>=`); `false` and `<=` are killed.
    this.alphaValue = a > 0 ? a : 0;
    return n;
  }

  /**
   * Jumps to step `n` (clamped to the recording): restores the last keyframe at or before
   * n − windowSteps, tells the seek listeners, and re-simulates from there to n through the
   * host's step (so its listeners follow). Returns the keyframe step it restarted from.
   */
  seek(n: number): number {
    const rec = this.host.recording;
    const target = Math.max(0, Math.min(rec.lengthSteps, Math.round(n)));
    const j = this.keyframes.before(Math.max(0, target - this.windowSteps));
    if (j < 0)
      throw new RangeError('replay: no keyframe at step 0 (the recording was not started)');
    this.keyframes.restore(j, this.host.state);
    rec.setPosition(j);
    this.host.emitSeek(j);
    this.host.afterJump();
    while (rec.stepCount < target) this.stepOnce();
    this.resync();
    this.host.seeked();
    return j;
  }
}
