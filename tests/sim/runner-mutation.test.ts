/**
 * The scenario runner and the test rig (packages/car-physics-engine/src/sim/{runner,rig}.ts;
 * issue 26, mutation testing): the number of steps and their times (whole steps of dt, one
 * short last step when the duration asks for it), when each control change and each gear
 * takes effect, what the first sample shows, which samples `runScenario` hands on, a snapshot
 * start, and the rig's held speed. The expectations are counted or computed by hand from the
 * scenario; where a drive is compared, it is with the physics step called directly.
 */
import { describe, expect, it } from 'vitest';
import { CHANNELS } from '../../packages/car-physics-engine/src/physics/channels';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  NO_GEAR_REQUEST,
  type CarState,
  type Controls,
} from '../../packages/car-physics-engine/src/physics/state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { writeSnapshot } from '../../packages/car-physics-engine/src/physics/snapshot';
import { stepHeld } from '../../packages/car-physics-engine/src/sim/rig';
import { ScenarioRun, runScenario } from '../../packages/car-physics-engine/src/sim/runner';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';

const T = CHANNELS.findIndex((c) => c.name === 't');
const GEAR = CHANNELS.findIndex((c) => c.name === 'gear');
const THROTTLE = CHANNELS.findIndex((c) => c.name === 'throttle');
const BRAKE = CHANNELS.findIndex((c) => c.name === 'brake');
const HANDBRAKE = CHANNELS.findIndex((c) => c.name === 'handbrake');
const STEER_ANGLE = CHANNELS.findIndex((c) => c.name === 'steerAngle');

/** A manual gearbox, so that only the scenario's gear events change the gear. */
const MANUAL = { gearbox: { autoShift: false } };

describe('ScenarioRun: steps and their times', () => {
  it('takes duration/dt whole steps, i·dt apart, and ends on the duration', () => {
    const run = new ScenarioRun(parseScenario({ duration: 0.02, dt: 0.004 }));
    expect(run.totalSteps).toBe(5);
    expect(run.done).toBe(false);
    const times: number[] = [];
    while (!run.done) {
      run.advance();
      times.push(run.state.timeS);
    }
    expect(run.stepIndex).toBe(5);
    expect(times).toEqual([1, 2, 3, 4, 5].map((i) => i * 0.004));
    expect(run.timeAt(3)).toBe(3 * 0.004);
    expect(run.timeAt(5)).toBe(0.02);
    expect(run.timeAt(99)).toBe(0.02);
  });

  it('adds one short last step for a remainder of more than a millionth of dt', () => {
    const run = new ScenarioRun(parseScenario({ duration: 0.0104, dt: 0.001 }));
    expect(run.totalSteps).toBe(11);
    expect(run.timeAt(10)).toBe(10 * 0.001);
    expect(run.timeAt(11)).toBe(0.0104);
    while (!run.done) run.advance();
    expect(run.state.timeS).toBe(0.0104);
    // A remainder within a millionth of dt is rounding: no extra step.
    expect(new ScenarioRun(parseScenario({ duration: 0.01 + 5e-13, dt: 0.001 })).totalSteps).toBe(
      10,
    );
    expect(new ScenarioRun(parseScenario({ duration: 0.01 + 2e-9, dt: 0.001 })).totalSteps).toBe(
      11,
    );
  });

  it('a run of no duration takes no step and is done at once', () => {
    const run = new ScenarioRun(parseScenario({ duration: 0 }));
    expect(run.totalSteps).toBe(0);
    expect(run.done).toBe(true);
    expect(run.timeAt(0)).toBe(0);
  });

  it('steps with the step lengths t_k+1 − t_k, as the physics step called directly', () => {
    const sc = parseScenario({
      initial: { speed: 15, gear: 3 },
      controls: [{ t: 0, throttle: 0.6, steer: 0.2 }],
      duration: 0.0305,
      dt: 0.002,
    });
    const run = new ScenarioRun(sc);
    while (!run.done) run.advance();
    const cfg = compileConfig(sc.params);
    const s = createState(cfg, sc.initial);
    const c: Controls = { throttle: 0.6, brake: 0, steer: 0.2, handbrake: 0 };
    for (let i = 0; i < 15; i++) step(s, c, cfg, (i + 1) * 0.002 - i * 0.002);
    step(s, c, cfg, 0.0305 - 15 * 0.002);
    expect(run.state.xM).toBe(s.xM);
    expect(run.state.yawRateRadps).toBe(s.yawRateRadps);
    expect(run.state.vLongMps).toBe(s.vLongMps);
  });
});

describe('ScenarioRun: the controls', () => {
  it('the controls of t = 0 hold from the start and show on the first state', () => {
    const sc = parseScenario({
      controls: [{ t: 0, throttle: 0.75, brake: 0.25, steer: -0.5, handbrake: 0.125 }],
    });
    const run = new ScenarioRun(sc);
    expect(run.controls).toMatchObject({ throttle: 0.75, brake: 0.25, steer: -0.5 });
    expect(run.controls.handbrake).toBe(0.125);
    expect(run.state.throttle).toBe(0.75);
    expect(run.state.brake).toBe(0.25);
    expect(run.state.handbrake).toBe(0.125);
    expect(run.state.steerAngleRad).toBe(-0.5 * sc.params.steering.maxAngleRad);
    expect(run.state.steerAngleRad).not.toBe(0);
  });

  it('starts neutral without events', () => {
    const run = new ScenarioRun(parseScenario({}));
    expect(run.controls).toEqual({
      throttle: 0,
      brake: 0,
      steer: 0,
      handbrake: 0,
      gearRequest: NO_GEAR_REQUEST,
    });
  });

  it('applies a change once its time has come (within a millionth of dt), keeping the rest', () => {
    const run = new ScenarioRun(
      parseScenario({
        controls: [
          { t: 0, throttle: 1, steer: 0.5 },
          // Within a millionth of a step of 0.005: due at step 5.
          { t: 0.005 + 5e-10, brake: 0.5 },
          // Two millionths past 0.006: not due until step 7.
          { t: 0.006 + 2e-9, steer: -0.25, handbrake: 1 },
        ],
        duration: 0.01,
      }),
    );
    const seen: [number, number, number, number][] = [];
    for (let i = 0; i < 8; i++) {
      const c = run.controls;
      seen.push([c.throttle, c.brake, c.steer, c.handbrake]);
      run.advance();
    }
    expect(seen).toEqual([
      [1, 0, 0.5, 0],
      [1, 0, 0.5, 0],
      [1, 0, 0.5, 0],
      [1, 0, 0.5, 0],
      [1, 0, 0.5, 0],
      [1, 0.5, 0.5, 0],
      [1, 0.5, 0.5, 0],
      [1, 0.5, -0.25, 1],
    ]);
  });
});

describe('ScenarioRun: gears', () => {
  it('a gear at t = 0 is the start gear; a later one shows at its time, not a step before', () => {
    const sc = parseScenario({
      params: MANUAL,
      initial: { speed: 20, gear: 4 },
      controls: [
        { t: 0, gear: 3 },
        { t: 0.003, gear: 2 },
        { t: 0.006, gear: 5 },
      ],
      duration: 0.01,
    });
    const run = new ScenarioRun(sc);
    const gears = [run.state.gear];
    const requests: number[] = [];
    while (!run.done) {
      run.advance();
      gears.push(run.state.gear);
      requests.push(run.controls.gearRequest!);
    }
    expect(gears).toEqual([3, 3, 3, 2, 2, 2, 5, 5, 5, 5, 5]);
    // A request lasts one step only.
    expect(requests.every((g) => g === NO_GEAR_REQUEST)).toBe(true);
  });

  it('a gear within a millionth of dt of the start is the start gear too', () => {
    const dt = 0.001;
    const sc = { params: MANUAL, initial: { speed: 20, gear: 4 }, duration: 0.002 };
    const at = (t: number) => new ScenarioRun(parseScenario({ ...sc, controls: [{ t, gear: 2 }] }));
    expect(at(1e-6 * dt).state.gear).toBe(2);
    // Past it: the first step's request, shown after that step.
    const later = at(2e-6 * dt);
    expect(later.state.gear).toBe(4);
    later.advance();
    expect(later.state.gear).toBe(2);
  });

  it('of gear events due by the same step, the last one wins', () => {
    const run = new ScenarioRun(
      parseScenario({
        params: MANUAL,
        initial: { speed: 20, gear: 4 },
        controls: [
          { t: 0.002, gear: 2 },
          { t: 0.002, throttle: 1 },
          { t: 0.002, gear: 5 },
          // An event without a gear after them requests none.
          { t: 0.002, brake: 0.5 },
        ],
        duration: 0.004,
      }),
    );
    expect(run.state.gear).toBe(4);
    run.advance();
    expect(run.state.gear).toBe(4);
    run.advance();
    expect(run.state.gear).toBe(5);
    expect(run.controls.throttle).toBe(1);
    expect(run.controls.brake).toBe(0.5);
  });

  it('a gear event a millionth of dt after a step’s end is requested by that step', () => {
    // The tolerance is 1e-6·dt: an event at t_3 + 1e-6·dt belongs to the step ending at t_3.
    const dt = 0.001;
    const run = new ScenarioRun(
      parseScenario({
        params: MANUAL,
        initial: { speed: 20, gear: 4 },
        controls: [
          { t: 3 * dt + 1e-6 * dt, gear: 2, throttle: 0.5 },
          { t: 6 * dt + 1e-6 * dt, steer: 0.25 },
        ],
        duration: 0.01,
      }),
    );
    const gears = [run.state.gear];
    const throttle = [run.controls.throttle];
    const steer = [run.controls.steer];
    while (!run.done) {
      run.advance();
      gears.push(run.state.gear);
      throttle.push(run.controls.throttle);
      steer.push(run.controls.steer);
    }
    expect(gears).toEqual([4, 4, 4, 2, 2, 2, 2, 2, 2, 2, 2]);
    expect(throttle).toEqual([0, 0, 0, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]);
    expect(steer).toEqual([0, 0, 0, 0, 0, 0, 0.25, 0.25, 0.25, 0.25, 0.25]);
  });

  it('the rig holds the forward speed at the initial speed', () => {
    const run = new ScenarioRun(
      parseScenario({
        initial: { speed: 25, gear: 4 },
        controls: [{ t: 0, steer: 0.3, brake: 1 }],
        test: { holdSpeed: true },
        duration: 0.2,
      }),
    );
    while (!run.done) run.advance();
    expect(run.state.vLongMps).toBe(25);
    expect(run.state.yawRateRadps).toBeGreaterThan(0.1);
    expect(run.state.accelLongMps2).toBe(-run.state.vLatMps * run.state.yawRateRadps);
  });
});

describe('ScenarioRun: a snapshot start', () => {
  it('starts from the snapshot’s state with the run’s own clock at 0', () => {
    const cfg = compileConfig(presetParams('corvette'));
    const s = createState(cfg, { speedMps: 12, gear: 2, xM: 0, yM: 0, headingRad: 0 });
    const c: Controls = { throttle: 1, brake: 0, steer: 0.4, handbrake: 0 };
    for (let i = 0; i < 300; i++) step(s, c, cfg, 0.001);
    const run = new ScenarioRun(
      parseScenario({ initial: { snapshot: Array.from(writeSnapshot(s)) } }),
    );
    expect(run.state.timeS).toBe(0);
    expect(s.timeS).toBeGreaterThan(0.29);
    expect(run.state.xM).toBe(s.xM);
    expect(run.state.yawRateRadps).toBe(s.yawRateRadps);
    expect(Array.from(run.state.wheelOmegaRadps)).toEqual(Array.from(s.wheelOmegaRadps));
  });
});

describe('runScenario: the samples', () => {
  it('hands on the first, every n-th and the last sample, each as the state then', () => {
    const sc = parseScenario({
      params: MANUAL,
      initial: { speed: 10, gear: 2 },
      controls: [
        { t: 0, throttle: 0.5 },
        { t: 0.004, gear: 3, brake: 0.5 },
      ],
      duration: 0.01,
      dt: 0.001,
    });
    const rows: number[][] = [];
    const run = runScenario(sc, 3, (r) => rows.push(Array.from(r)));
    expect(run.done).toBe(true);
    // Times i·dt exactly (9·0.001 is not the double 0.009), the last the duration.
    expect(rows.map((r) => r[T])).toEqual([0, 3 * 0.001, 6 * 0.001, 9 * 0.001, 0.01]);
    expect(rows.map((r) => r[GEAR])).toEqual([2, 2, 3, 3, 3]);
    expect(rows.map((r) => r[THROTTLE])).toEqual([0.5, 0.5, 0.5, 0.5, 0.5]);
    expect(rows.map((r) => r[BRAKE])).toEqual([0, 0, 0.5, 0.5, 0.5]);
    expect(rows[4]![HANDBRAKE]).toBe(0);
    expect(rows[0]![STEER_ANGLE]).toBe(0);
  });

  it('with every = 1 hands on each step, and the last once', () => {
    const rows: number[] = [];
    runScenario(parseScenario({ duration: 0.005, dt: 0.001 }), 1, (r) => rows.push(r[T]!));
    expect(rows).toEqual([0, 1, 2, 3, 4].map((i) => i * 0.001).concat(0.005));
  });

  it('hands on the last sample even off the n-th ones', () => {
    const rows: number[] = [];
    runScenario(parseScenario({ duration: 0.005, dt: 0.001 }), 10, (r) => rows.push(r[T]!));
    expect(rows).toEqual([0, 0.005]);
  });
});

describe('stepHeld', () => {
  it('is a step from the held speed, set back to it, with the held motion’s acceleration', () => {
    const cfg = compileConfig(presetParams('corvette'));
    const start = createState(cfg, { speedMps: 18, gear: 3, xM: 0, yM: 0, headingRad: 0 });
    const c: Controls = { throttle: 0.3, brake: 0, steer: 0.5, handbrake: 0 };
    for (let i = 0; i < 200; i++) step(start, c, cfg, 0.001);
    const held: CarState = structuredClone(start);
    const free: CarState = structuredClone(start);
    stepHeld(held, c, cfg, 0.001, 22);
    free.vLongMps = 22;
    step(free, c, cfg, 0.001);
    expect(held.vLongMps).toBe(22);
    expect(free.vLongMps).not.toBe(22);
    expect(held.xM).toBe(free.xM);
    expect(held.vLatMps).toBe(free.vLatMps);
    expect(held.yawRateRadps).toBe(free.yawRateRadps);
    expect(held.vLatMps * held.yawRateRadps).not.toBe(0);
    expect(held.accelLongMps2).toBe(-held.vLatMps * held.yawRateRadps);
  });
});
