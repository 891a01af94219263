/**
 * A drive as a scenario: the controls of every physics step, kept as change records (packed,
 * src/sim/control-stream.ts), with the setup and the start state, in the CLI's scenario format
 * (packages/car-physics-engine/src/sim/scenario.ts). Because the engine is deterministic, `npm run sim` on it takes the
 * same steps with the same controls and ends where the page's car ended, bit for bit.
 *
 * How the steps map onto the format: step k runs from t_k = k·dt to t_k+1 under the controls
 * recorded for it, which the runner applies from t_k on (an event at t_k); a gear request in
 * those controls is applied by step k at its end (gearbox.ts), which the runner asks for with an
 * event at t_k+1 (it requests a gear for the step that ends at the event's time). Events at the
 * same time are merged. Times are k·dt exactly, as the runner computes them, and each step is
 * as long as the runner's (`stepS`).
 *
 * A recording also has a position, `stepCount`: the step index of the car's state. Recording
 * live, it is the length; the replay moves it back and forth over the recorded steps (the
 * recording is not extended), and "drive from here" cuts the recording there (`truncate`) and
 * goes on recording. A scenario file can be loaded (`load`): its events become records at the
 * steps the runner applies them on, so that replaying it takes the runner's steps.
 */
import { type Controls, NO_GEAR_REQUEST, type ParamPatch, type Scenario } from 'car-physics-engine';
import { type ControlEvent, type InitialState, MAX_DURATION_S } from 'car-physics-engine/model';
import { BRAKE, ControlCursor, ControlStream, HANDBRAKE, STEER, THROTTLE } from './control-stream';

/** A recording in the scenario file's shape (what `npm run sim` reads). */
export interface RecordedScenario {
  preset: string;
  params: ParamPatch;
  /** The start: a pose, or a car's whole state (physics/snapshot.ts) when it began moving. */
  initial:
    { speed: number; gear: number; x: number; y: number; heading: number } | { snapshot: number[] };
  dt: number;
  duration: number;
  controls: ControlEvent[];
}

/** The controls of a drive since its start, as change records. */
export class DriveRecording {
  private presetId = '';
  private params: ParamPatch = {};
  private initial: InitialState = { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 };
  /** The car's whole state at the start, when the recording began from a moving car, or null. */
  private snapshot: number[] | null = null;
  /** A gear a loaded file selects at t = 0 (part of its initial state), or NO_GEAR_REQUEST. */
  private initialGear = NO_GEAR_REQUEST;
  private dtS = 0.001;
  /** Steps recorded. */
  private length = 0;
  /** The step index of the car's state. */
  private position = 0;
  /** A loaded file's duration when it is not length·dt (the runner's last step ends there). */
  private endS: number | null = null;
  private readonly stream = new ControlStream();
  private readonly reader = new ControlCursor(this.stream);
  /** Bumped by start, load and truncate (a cursor made before is stale). */
  private epochValue = 0;

  /** Starts a new recording: the setup (preset and changes from it), the start state and dt. */
  start(
    presetId: string,
    params: ParamPatch,
    initial: InitialState,
    dtS: number,
    snapshot?: ArrayLike<number>,
  ): void {
    this.presetId = presetId;
    this.params = structuredClone(params);
    this.initial = { ...initial };
    this.snapshot = snapshot === undefined ? null : Array.from(snapshot);
    this.initialGear = NO_GEAR_REQUEST;
    this.dtS = dtS;
    this.length = 0;
    this.position = 0;
    this.endS = null;
    this.stream.clear();
    this.epochValue++;
  }

  /**
   * Replaces the recording by a parsed scenario file (`file` is the setup as the file gives
   * it: preset and the changes from it). Its control events become records at the steps the
   * runner applies them on; the position is 0. The file must not be a test rig (holdSpeed).
   */
  load(sc: Scenario, file: { preset: string; params: ParamPatch }): void {
    if (sc.holdSpeed)
      throw new RangeError('DriveRecording.load: a test rig (holdSpeed) is not a drive');
    this.start(file.preset, file.params, sc.initial, sc.dtS, sc.initialSnapshot);
    const dt = sc.dtS;
    const total = Math.max(0, Math.ceil(sc.durationS / dt - 1e-6));
    this.length = total;
    this.endS = total * dt === sc.durationS ? null : sc.durationS;
    const eps = 1e-6 * dt;
    const time = (i: number): number => this.timeAt(i);
    // The first step i with t ≤ time(i) + eps (the runner's applyEvents), by a guess and a count
    // up. The guess g − shift − 1, g = ceil((t − eps)/dt), is never past the answer: at i − 1 it
    // would need t ≤ time(g − 2) + eps ≤ (g − 2)·dt + 2e-6·dt (a loaded file's end is at most
    // 1e-6·dt past total·dt), while g·dt < t − eps + dt, a margin of about dt, far above the
    // rounding; a NaN t gives a NaN guess, which counts neither way. (A count-down loop,
    // `while (i > 0 && t <= time(i − 1 + shift) + eps) i--`, never ran: removed as dead code.)
    const firstStep = (t: number, shift: number): number => {
      let i = Math.max(0, Math.ceil((t - eps) / dt) - shift - 1);
      while (i <= total && t > time(i + shift) + eps) i++;
      return i;
    };
    const ctl = new Map<number, [number, number, number, number]>();
    const gears = new Map<number, number>();
    const v: [number, number, number, number] = [0, 0, 0, 0];
    for (const ev of sc.controls) {
      if (ev.throttle !== undefined) v[0] = ev.throttle;
      if (ev.brake !== undefined) v[1] = ev.brake;
      if (ev.steer !== undefined) v[2] = ev.steer;
      if (ev.handbrake !== undefined) v[3] = ev.handbrake;
      const c = firstStep(ev.t, 0);
      if (c < total) ctl.set(c, [v[0], v[1], v[2], v[3]]);
      if (ev.gear !== undefined) {
        if (ev.t <= eps) this.initialGear = ev.gear;
        else {
          const g = firstStep(ev.t, 1);
          if (g < total) gears.set(g, ev.gear);
        }
      }
    }
    const steps = [...new Set([0, ...ctl.keys(), ...gears.keys()])].sort((a, b) => a - b);
    const cur: [number, number, number, number] = [0, 0, 0, 0];
    for (const k of steps) {
      if (k >= total) continue;
      const c = ctl.get(k);
      if (c) for (let j = 0; j < 4; j++) cur[j] = c[j]!;
      // Every record of the page's own kind holds all four values (a change of any).
      const n = this.stream.next;
      for (let j = 0; j < 4; j++) n[j] = cur[j]!;
      const mask = k === 0 || c ? this.stream.changedMask() : 0;
      this.stream.appendNext(k, mask, gears.get(k) ?? NO_GEAR_REQUEST);
    }
    this.epochValue++;
  }

  /** The step, s. */
  get stepLengthS(): number {
    return this.dtS;
  }

  /** The start state. */
  get initialState(): Readonly<InitialState> {
    return this.initial;
  }

  /**
   * The car's whole state at the start (physics/snapshot.ts), when the recording began from a
   * moving car (its wheel spins and yaw), or null for a start the pose describes.
   */
  get initialSnapshot(): readonly number[] | null {
    return this.snapshot;
  }

  /** A gear a loaded file selects at t = 0 (NO_GEAR_REQUEST when none). */
  get initialGearRequest(): number {
    return this.initialGear;
  }

  /** Changes whenever the recording is started, loaded or cut. */
  get epoch(): number {
    return this.epochValue;
  }

  /** The time at the start of step `i`, s: i·dt exactly, or a loaded file's end. */
  timeAt(i: number): number {
    return this.endS !== null && i >= this.length ? this.endS : i * this.dtS;
  }

  /** Simulated time recorded, s. */
  get durationS(): number {
    return this.timeAt(this.length);
  }

  /** Steps recorded. */
  get lengthSteps(): number {
    return this.length;
  }

  /**
   * The length of step `k`, s: t_k+1 − t_k, the runner's (it keeps time as k·dt exactly, so
   * its steps are differences of those times, dt to within an ulp).
   */
  stepS(k: number): number {
    return this.timeAt(k + 1) - this.timeAt(k);
  }

  /** The length of the next step from the position, s. A drive that steps by this reproduces bit for bit. */
  get nextStepS(): number {
    return this.stepS(this.position);
  }

  /**
   * The step index of the car's state: after the last recorded step while recording live, the
   * replay's position while replaying.
   */
  get stepCount(): number {
    return this.position;
  }

  /** Moves the position to step `k` (0 … lengthSteps; the replay does, after a step or seek). */
  setPosition(k: number): void {
    if (!(k >= 0 && k <= this.length) || !Number.isInteger(k))
      throw new RangeError(`DriveRecording: step ${k} is outside 0…${this.length}`);
    this.position = k;
  }

  /** Number of change records kept. */
  get eventCount(): number {
    return this.stream.recordCount;
  }

  /** Bytes the recorded controls take (the packed records' arrays). */
  get byteLength(): number {
    return this.stream.byteLength;
  }

  /** A cursor over the recorded controls (src/sim/control-stream.ts). */
  cursor(): ControlCursor {
    return new ControlCursor(this.stream);
  }

  /**
   * Records the controls `c` of the next step (call it just before the step), at the end of
   * the recording: a position inside it (after a replay) cuts it there first. Allocates only
   * when the packed arrays grow: the values go to the stream through its `next` slots, not as
   * arguments (a double passed to a call V8 does not inline is boxed, 16 B each).
   */
  record(c: Controls): void {
    if (this.position < this.length) this.truncate(this.position);
    const k = this.length;
    const g = c.gearRequest;
    const stream = this.stream;
    const n = stream.next;
    n[THROTTLE] = c.throttle;
    n[BRAKE] = c.brake;
    n[STEER] = c.steer;
    n[HANDBRAKE] = c.handbrake;
    stream.appendNext(k, stream.changedMask(), g === undefined ? NO_GEAR_REQUEST : g);
    this.length = k + 1;
    this.position = k + 1;
  }

  /**
   * Cuts the recording after `k` steps (the position becomes k): the steps from there on are
   * forgotten, so that a drive taken over at k records on from there.
   */
  truncate(k: number): void {
    const n = Math.max(0, Math.min(this.length, Math.floor(k)));
    this.stream.truncateBefore(n);
    // A loaded file's odd end is past the cut: the steps go on at k·dt.
    if (n < this.length) this.endS = null;
    this.length = n;
    this.position = n;
    this.epochValue++;
  }

  /**
   * The recording as a scenario object (deep-copied; safe to serialise with JSON.stringify).
   * A drive longer than the format's hour keeps its first hour.
   */
  scenario(): RecordedScenario {
    const duration = Math.min(this.durationS, MAX_DURATION_S);
    const i = this.initial;
    const events: ControlEvent[] = [];
    let last: ControlEvent | null = null;
    const at = (t: number): ControlEvent => {
      if (last !== null && last.t === t) return last;
      const ev: ControlEvent = { t };
      events.push(ev);
      last = ev;
      return ev;
    };
    if (this.initialGear !== NO_GEAR_REQUEST) at(0).gear = this.initialGear;
    const r = this.reader;
    r.seek(0);
    while (r.readNext()) {
      const k = r.prevStep;
      if (r.lastMask !== 0) {
        const ev = at(this.timeAt(k));
        ev.throttle = r.values[THROTTLE]!;
        ev.brake = r.values[BRAKE]!;
        ev.steer = r.values[STEER]!;
        ev.handbrake = r.values[HANDBRAKE]!;
      }
      if (r.lastGear !== NO_GEAR_REQUEST) at(this.timeAt(k + 1)).gear = r.lastGear;
    }
    return {
      preset: this.presetId,
      params: structuredClone(this.params),
      initial:
        this.snapshot !== null
          ? { snapshot: this.snapshot.slice() }
          : { speed: i.speedMps, gear: i.gear, x: i.xM, y: i.yM, heading: i.headingRad },
      dt: this.dtS,
      duration,
      controls: events.filter((e) => e.t <= duration),
    };
  }
}
