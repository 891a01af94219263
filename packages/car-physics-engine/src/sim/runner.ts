/**
 * Runs a scenario on the physics, step by step, with its piecewise-constant controls.
 * Shared by the CLI and the page (a recorded drive is a scenario).
 */
import { CHANNEL_COUNT, writeSample } from '../physics/channels';
import { type CarConfig, compileConfig } from '../physics/config';
import { type CarState, type Controls, NO_GEAR_REQUEST, neutralControls } from '../physics/state';
import { createState } from '../physics/create-state';
import { shiftTo } from '../physics/gearbox';
import { readSnapshot } from '../physics/snapshot';
import { step } from '../physics/step';
import { stepHeld } from './rig';
import type { Scenario } from './scenario';

/** A scenario in progress: advance it with `advance()` until `done`. */
export class ScenarioRun {
  /** The car's compiled configuration: compileConfig(scenario.params). */
  readonly cfg: CarConfig;
  /**
   * The car's state, stepped in place by `advance()`: createState at scenario.initial, or the
   * scenario's snapshot with its clock set to 0; timeS is the run's time, i·dt.
   */
  readonly state: CarState;
  /**
   * The controls in force: neutral, then each event's fields as its time comes (events' `gear`
   * goes out as gearRequest for the one step that ends at its time, then NO_GEAR_REQUEST).
   */
  readonly controls: Controls = neutralControls();
  /** Number of steps in the whole run (the last may be shorter than dt to end on duration). */
  readonly totalSteps: number;
  /** Steps taken so far. */
  stepIndex = 0;
  private nextEvent = 0;
  /** The next event whose gear is still to be requested (gears go ahead of the rest). */
  private nextGearEvent = 0;

  constructor(
    /** The parsed scenario this run plays (parseScenario's output; not changed by the run). */
    readonly scenario: Scenario,
  ) {
    this.cfg = compileConfig(scenario.params);
    this.state = createState(this.cfg, scenario.initial);
    // A snapshot is the whole start: the run continues from it exactly.
    if (scenario.initialSnapshot !== undefined) {
      readSnapshot(scenario.initialSnapshot, this.state);
      this.state.timeS = 0; // the run's own clock (the step reads no time)
    }
    // Whole steps of dt; a remainder of more than a millionth of dt makes one last short step.
    const n = scenario.durationS / scenario.dtS;
    this.totalSteps = Math.max(0, Math.ceil(n - 1e-6));
    // A gear selected at t = 0 is part of the initial state; later ones are the driver's
    // requests, which the step that ends at their time applies at its end (gearbox.ts).
    const evs = scenario.controls;
    const t0 = 1e-6 * scenario.dtS;
    while (this.nextGearEvent < evs.length && evs[this.nextGearEvent]!.t <= t0) {
      const g = evs[this.nextGearEvent++]!.gear;
      if (g !== undefined) shiftTo(this.state, this.cfg, g);
    }
    this.applyEvents();
    // The first sample shows the controls that hold from t = 0.
    const s = this.state;
    s.throttle = this.controls.throttle;
    s.brake = this.controls.brake;
    s.handbrake = this.controls.handbrake;
    s.steerAngleRad = this.controls.steer * scenario.params.steering.maxAngleRad;
  }

  /** True once every step of the run is taken (stepIndex ≥ totalSteps). */
  get done(): boolean {
    return this.stepIndex >= this.totalSteps;
  }

  /** Time at the start of step `i`, s: i·dt exactly (no accumulated rounding), capped at the duration. */
  timeAt(i: number): number {
    return i >= this.totalSteps ? this.scenario.durationS : i * this.scenario.dtS;
  }

  /** Applies every control change due by the current time. */
  private applyEvents(): void {
    const evs = this.scenario.controls;
    const now = this.timeAt(this.stepIndex) + 1e-6 * this.scenario.dtS;
    while (this.nextEvent < evs.length && evs[this.nextEvent]!.t <= now) {
      const ev = evs[this.nextEvent++]!;
      if (ev.throttle !== undefined) this.controls.throttle = ev.throttle;
      if (ev.brake !== undefined) this.controls.brake = ev.brake;
      if (ev.steer !== undefined) this.controls.steer = ev.steer;
      if (ev.handbrake !== undefined) this.controls.handbrake = ev.handbrake;
    }
  }

  /**
   * Requests the gear of the last event due by the end of the coming step (`t1`): the step
   * applies it at its end, so the state at the event's time shows the gear selected.
   */
  private requestGear(t1: number): void {
    const evs = this.scenario.controls;
    const until = t1 + 1e-6 * this.scenario.dtS;
    let g = NO_GEAR_REQUEST;
    while (this.nextGearEvent < evs.length && evs[this.nextGearEvent]!.t <= until) {
      const gear = evs[this.nextGearEvent++]!.gear;
      if (gear !== undefined) g = gear;
    }
    this.controls.gearRequest = g;
  }

  /** Takes one step. */
  advance(): void {
    const t0 = this.timeAt(this.stepIndex);
    const t1 = this.timeAt(this.stepIndex + 1);
    this.requestGear(t1);
    if (this.scenario.holdSpeed) {
      stepHeld(this.state, this.controls, this.cfg, t1 - t0, this.scenario.initial.speedMps);
    } else {
      step(this.state, this.controls, this.cfg, t1 - t0);
    }
    this.controls.gearRequest = NO_GEAR_REQUEST;
    this.stepIndex++;
    this.state.timeS = t1;
    this.applyEvents();
  }
}

/**
 * Runs `scenario` to its end and hands every `every`-th sample (always the first, at t = 0,
 * and the last, at t = duration) to `sink`. The sample buffer is reused: copy it to keep it.
 */
export function runScenario(
  scenario: Scenario,
  every: number,
  sink: (sample: Float64Array) => void,
): ScenarioRun {
  const run = new ScenarioRun(scenario);
  const sample = new Float64Array(CHANNEL_COUNT);
  writeSample(run.state, sample, 0);
  sink(sample);
  while (!run.done) {
    run.advance();
    if (run.stepIndex % every === 0 || run.done) {
      writeSample(run.state, sample, 0);
      sink(sample);
    }
  }
  return run;
}
