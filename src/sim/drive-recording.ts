/**
 * A drive as a scenario: the controls of every physics step, kept as change events, with the
 * setup and the start state, in the CLI's scenario format (src/sim/scenario.ts). Because the
 * engine is deterministic, `npm run sim` on it takes the same steps with the same controls and
 * ends where the page's car ended, bit for bit.
 *
 * How the steps map onto the format: step k runs from t_k = k·dt to t_k+1 under the controls
 * recorded for it, which the runner applies from t_k on (an event at t_k); a gear request in
 * those controls is applied by step k at its end (gearbox.ts), which the runner asks for with an
 * event at t_k+1 (it requests a gear for the step that ends at the event's time). Events at the
 * same time are merged. Times are k·dt exactly, as the runner computes them, and each step is
 * as long as the runner's (`nextStepS`).
 */
import type { Controls, InitialState } from '../physics/state';
import { NO_GEAR_REQUEST } from '../physics/state';
import type { ParamPatch } from '../physics/schema';
import { MAX_DURATION_S, type ControlEvent } from './scenario';

/** A recording in the scenario file's shape (what `npm run sim` reads). */
export interface RecordedScenario {
  preset: string;
  params: ParamPatch;
  initial: { speed: number; gear: number; x: number; y: number; heading: number };
  dt: number;
  duration: number;
  controls: ControlEvent[];
}

/** The controls of a drive since its start, as change events. */
export class DriveRecording {
  private presetId = '';
  private params: ParamPatch = {};
  private initial: InitialState = { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 };
  private dtS = 0.001;
  private steps = 0;
  private events: ControlEvent[] = [];
  private last: ControlEvent | null = null;
  private throttle = Number.NaN;
  private brake = Number.NaN;
  private steer = Number.NaN;
  private handbrake = Number.NaN;

  /** Starts a new recording: the setup (preset and changes from it), the start state and dt. */
  start(presetId: string, params: ParamPatch, initial: InitialState, dtS: number): void {
    this.presetId = presetId;
    this.params = structuredClone(params);
    this.initial = { ...initial };
    this.dtS = dtS;
    this.steps = 0;
    this.events = [];
    this.last = null;
    this.throttle = this.brake = this.steer = this.handbrake = Number.NaN;
  }

  /** Simulated time recorded, s. */
  get durationS(): number {
    return this.steps * this.dtS;
  }

  /**
   * The length of the next step, s: (k + 1)·dt − k·dt, which is the runner's (it keeps time as
   * k·dt exactly, so its steps are differences of those times, dt to within an ulp). A drive
   * that steps by this reproduces bit for bit.
   */
  get nextStepS(): number {
    const k = this.steps;
    return (k + 1) * this.dtS - k * this.dtS;
  }

  /** Steps recorded: the step index of the car's state after the last recorded step. */
  get stepCount(): number {
    return this.steps;
  }

  /** Number of change events kept. */
  get eventCount(): number {
    return this.events.length;
  }

  /**
   * Records the controls `c` of the next step (call it just before the step, with the dt given
   * to `start`). Allocates only when a control changes.
   */
  record(c: Controls): void {
    const k = this.steps;
    if (
      c.throttle !== this.throttle ||
      c.brake !== this.brake ||
      c.steer !== this.steer ||
      c.handbrake !== this.handbrake
    ) {
      const ev = this.at(k * this.dtS);
      ev.throttle = this.throttle = c.throttle;
      ev.brake = this.brake = c.brake;
      ev.steer = this.steer = c.steer;
      ev.handbrake = this.handbrake = c.handbrake;
    }
    const g = c.gearRequest;
    if (g !== undefined && g !== NO_GEAR_REQUEST) this.at((k + 1) * this.dtS).gear = g;
    this.steps = k + 1;
  }

  /** The event at time `t`: the last one if it has that time, else a new one. */
  private at(t: number): ControlEvent {
    if (this.last !== null && this.last.t === t) return this.last;
    const ev: ControlEvent = { t };
    this.events.push(ev);
    this.last = ev;
    return ev;
  }

  /**
   * The recording as a scenario object (deep-copied; safe to serialise with JSON.stringify).
   * A drive longer than the format's hour keeps its first hour.
   */
  scenario(): RecordedScenario {
    const duration = Math.min(this.durationS, MAX_DURATION_S);
    const i = this.initial;
    return {
      preset: this.presetId,
      params: structuredClone(this.params),
      initial: { speed: i.speedMps, gear: i.gear, x: i.xM, y: i.yM, heading: i.headingRad },
      dt: this.dtS,
      duration,
      controls: this.events.filter((e) => e.t <= duration).map((e) => ({ ...e })),
    };
  }
}
