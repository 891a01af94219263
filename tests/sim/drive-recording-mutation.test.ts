/**
 * DriveRecording's bookkeeping and its loading of scenario files (src/sim/drive-recording.ts;
 * issue 26, mutation testing). A loaded file must take the runner's steps: its records,
 * stepped through the physics with `stepS`, are compared step by step with the runner
 * (packages/car-physics-engine/src/sim/runner.ts) on the same file, events between steps,
 * within 1e-6·dt of one, gears and an odd duration included. The rest is counted by hand:
 * positions, cuts, epochs, the file it writes (merged events, the hour's cap, deep copies).
 */
import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import {
  NO_GEAR_REQUEST,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { ScenarioRun } from '../../packages/car-physics-engine/src/sim/runner';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';
import { DriveRecording } from '../../src/sim/drive-recording';

const START = { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 };
const FILE = { preset: 'corvette', params: { gearbox: { autoShift: false } } };

/** The file's run by the runner and by the loaded recording's records, step by step. */
function compare(raw: Record<string, unknown>): DriveRecording {
  const sc = parseScenario({ ...raw, params: FILE.params });
  const rec = new DriveRecording();
  rec.load(sc, FILE);
  const run = new ScenarioRun(sc);
  expect(rec.lengthSteps).toBe(run.totalSteps);
  const cfg = compileConfig(sc.params);
  const s = createState(cfg, sc.initial);
  const c = neutralControls();
  if (rec.initialGearRequest !== NO_GEAR_REQUEST) s.gear = rec.initialGearRequest;
  expect(s.gear).toBe(run.state.gear);
  const cur = rec.cursor();
  for (let k = 0; k < rec.lengthSteps; k++) {
    cur.controlsAt(k, c);
    expect([c.throttle, c.brake, c.steer, c.handbrake]).toEqual([
      run.controls.throttle,
      run.controls.brake,
      run.controls.steer,
      run.controls.handbrake,
    ]);
    step(s, c, cfg, rec.stepS(k));
    run.advance();
    expect([k, s.gear, s.xM, s.vLongMps]).toEqual([
      k,
      run.state.gear,
      run.state.xM,
      run.state.vLongMps,
    ]);
  }
  expect(run.done).toBe(true);
  return rec;
}

describe('DriveRecording.load takes the runner’s steps', () => {
  it('events on steps, between steps and within a millionth of a step', () => {
    const dt = 0.002;
    const rec = compare({
      initial: { speed: 12, gear: 2 },
      dt,
      duration: 0.05,
      controls: [
        { t: 0, throttle: 0.5, steer: 0.1 },
        { t: 0.005, brake: 0.25 },
        { t: 0.01 + 1e-6 * dt, handbrake: 1, steer: -0.2 },
        { t: 0.01 + 1e-6 * dt, throttle: 0.75 },
        { t: 0.02 + 3e-6 * dt, handbrake: 0 },
        { t: 0.06, throttle: 1 },
      ],
    });
    expect(rec.initialGearRequest).toBe(NO_GEAR_REQUEST);
  });

  it('gears: at the start, on a step’s end, between steps, two at once, past the end', () => {
    const dt = 0.001;
    const rec = compare({
      initial: { speed: 20, gear: 4 },
      dt,
      duration: 0.02,
      controls: [
        { t: 0, gear: 3, throttle: 0.3 },
        { t: 0.004, gear: 2 },
        { t: 0.0075, gear: 4, brake: 0.5 },
        { t: 0.012, gear: 5 },
        { t: 0.012, gear: 3 },
        { t: 0.02, gear: 1 },
        { t: 0.03, gear: 2 },
      ],
    });
    expect(rec.initialGearRequest).toBe(3);
  });

  it('a gear within a millionth of a step of the start is the start gear', () => {
    const dt = 0.001;
    expect(
      compare({
        initial: { speed: 20, gear: 4 },
        dt,
        duration: 0.005,
        controls: [{ t: 1e-6 * dt, gear: 2 }],
      }).initialGearRequest,
    ).toBe(2);
    expect(
      compare({
        initial: { speed: 20, gear: 4 },
        dt,
        duration: 0.005,
        controls: [{ t: 2e-6 * dt, gear: 2 }],
      }).initialGearRequest,
    ).toBe(NO_GEAR_REQUEST);
  });

  it('an odd duration ends on a short step; the file keeps it', () => {
    const rec = compare({ dt: 0.001, duration: 0.0104, controls: [{ t: 0.0102, throttle: 1 }] });
    expect(rec.lengthSteps).toBe(11);
    expect(rec.durationS).toBe(0.0104);
    expect(rec.timeAt(11)).toBe(0.0104);
    expect(rec.timeAt(10)).toBe(10 * 0.001);
    expect(rec.stepS(10)).toBe(0.0104 - 10 * 0.001);
    expect(rec.scenario().duration).toBe(0.0104);
    // A duration within a millionth of a step of whole steps is whole steps.
    const whole = new DriveRecording();
    whole.load(parseScenario({ dt: 0.001, duration: 0.01 + 5e-13 }), FILE);
    expect(whole.lengthSteps).toBe(10);
    expect(whole.durationS).toBe(0.01 + 5e-13);
  });

  it('drops events after an odd end', () => {
    const rec = compare({
      dt: 0.001,
      duration: 0.0104,
      controls: [
        { t: 0.003, throttle: 0.5 },
        { t: 0.02, throttle: 1, gear: 2 },
      ],
    });
    expect(rec.scenario().controls.every((e) => e.t <= 0.0104)).toBe(true);
  });

  it('a file whose first change comes later starts from neutral controls at t = 0', () => {
    const rec = new DriveRecording();
    rec.load(parseScenario({ controls: [{ t: 0.0035, steer: 0.5 }], duration: 0.01 }), FILE);
    expect(rec.scenario().controls).toEqual([
      { t: 0, throttle: 0, brake: 0, steer: 0, handbrake: 0 },
      { t: 4 * 0.001, throttle: 0, brake: 0, steer: 0.5, handbrake: 0 },
    ]);
  });

  it('refuses a test rig, which is no drive', () => {
    expect(() =>
      new DriveRecording().load(parseScenario({ test: { holdSpeed: true } }), FILE),
    ).toThrow(new RangeError('DriveRecording.load: a test rig (holdSpeed) is not a drive'));
  });
});

describe('DriveRecording: positions, cuts and epochs', () => {
  /** A recording of `n` steps with throttle k/8 at step k. */
  function recorded(n: number, dt = 0.001): DriveRecording {
    const rec = new DriveRecording();
    rec.start('hatchback', { chassis: { massKg: 1000 } }, START, dt);
    const c = neutralControls();
    for (let k = 0; k < n; k++) {
      c.throttle = k / 8;
      rec.record(c);
    }
    return rec;
  }

  it('keeps the start it was given, and nothing of a loaded file’s', () => {
    const rec = new DriveRecording();
    expect(rec.scenario().preset).toBe('');
    expect(rec.initialState).toEqual(START);
    expect(rec.initialSnapshot).toBeNull();
    expect(rec.stepLengthS).toBe(0.001);
    expect(rec.byteLength).toBe(1024 + 3 * 16 * 8 + 64 * 8);
    rec.load(parseScenario({ controls: [{ t: 0, gear: 2 }], duration: 1 }), FILE);
    expect(rec.initialGearRequest).toBe(2);
    rec.start('corvette', {}, { ...START, xM: 3 }, 0.004, [1, 2, 3]);
    expect(rec.initialGearRequest).toBe(NO_GEAR_REQUEST);
    expect(rec.initialState).toEqual({ ...START, xM: 3 });
    expect(rec.initialSnapshot).toEqual([1, 2, 3]);
    expect(rec.stepLengthS).toBe(0.004);
    expect(rec.lengthSteps).toBe(0);
  });

  it('moves its position within the recording only, in whole steps', () => {
    const rec = recorded(10);
    rec.setPosition(0);
    rec.setPosition(10);
    rec.setPosition(4);
    expect(rec.stepCount).toBe(4);
    expect(rec.nextStepS).toBe(5 * 0.001 - 4 * 0.001);
    for (const bad of [-1, 11, 1.5]) {
      expect(() => rec.setPosition(bad)).toThrow(
        new RangeError(`DriveRecording: step ${bad} is outside 0…10`),
      );
    }
    expect(rec.stepCount).toBe(4);
  });

  it('recording from inside cuts there; recording at the end changes no epoch', () => {
    const rec = recorded(10);
    const e = rec.epoch;
    rec.record({ ...neutralControls(), throttle: 0.5 });
    expect(rec.epoch).toBe(e);
    expect(rec.lengthSteps).toBe(11);
    rec.setPosition(4);
    rec.record({ ...neutralControls(), throttle: 1 });
    expect(rec.epoch).toBe(e + 1);
    expect(rec.lengthSteps).toBe(5);
    expect(rec.stepCount).toBe(5);
    const c = neutralControls();
    const cur = rec.cursor();
    cur.controlsAt(3, c);
    expect(c.throttle).toBe(3 / 8);
    cur.controlsAt(4, c);
    expect(c.throttle).toBe(1);
    // A gear request left out is none.
    rec.record({ throttle: 1, brake: 0, steer: 0, handbrake: 0 });
    rec.cursor().controlsAt(5, c);
    expect(c.gearRequest).toBe(NO_GEAR_REQUEST);
  });

  it('truncate clamps to the recording, and bumps the epoch once', () => {
    const rec = recorded(10);
    const e = rec.epoch;
    rec.truncate(7.9);
    expect(rec.lengthSteps).toBe(7);
    expect(rec.stepCount).toBe(7);
    expect(rec.epoch).toBe(e + 1);
    rec.truncate(100);
    expect(rec.lengthSteps).toBe(7);
    rec.truncate(-3);
    expect(rec.lengthSteps).toBe(0);
    expect(rec.durationS).toBe(0);
  });

  it('a loaded file’s odd end stays through a cut at its end, and goes with one before it', () => {
    const rec = new DriveRecording();
    rec.load(parseScenario({ dt: 0.001, duration: 0.0104 }), FILE);
    rec.truncate(11);
    expect(rec.durationS).toBe(0.0104);
    rec.truncate(10);
    expect(rec.durationS).toBe(10 * 0.001);
    expect(rec.timeAt(10)).toBe(10 * 0.001);
  });
});

describe('DriveRecording.scenario', () => {
  it('writes each change once, a gear at the end of its step merged with that time’s change', () => {
    const rec = new DriveRecording();
    rec.start('hatchback', { chassis: { massKg: 1000 } }, { ...START, xM: 2 }, 0.5);
    const c = neutralControls();
    const steps: [number, number | undefined][] = [
      [0.5, undefined],
      [0.5, 3],
      [1, undefined],
      [1, undefined],
      [0.25, 2],
    ];
    for (const [throttle, gear] of steps) {
      c.throttle = throttle;
      c.gearRequest = gear ?? NO_GEAR_REQUEST;
      rec.record(c);
    }
    const file = rec.scenario();
    expect(file.preset).toBe('hatchback');
    expect(file.dt).toBe(0.5);
    expect(file.duration).toBe(2.5);
    expect(file.controls).toEqual([
      { t: 0, throttle: 0.5, brake: 0, steer: 0, handbrake: 0 },
      // Step 1's gear at its end (t = 1), with step 2's change.
      { t: 1, gear: 3, throttle: 1, brake: 0, steer: 0, handbrake: 0 },
      { t: 2, throttle: 0.25, brake: 0, steer: 0, handbrake: 0 },
      { t: 2.5, gear: 2 },
    ]);
    expect(file.initial).toEqual({ speed: 0, gear: 1, x: 2, y: 0, heading: 0 });
  });

  it('a loaded file’s start gear comes first; copies are deep', () => {
    const rec = new DriveRecording();
    const params = { chassis: { massKg: 1200 } };
    rec.load(parseScenario({ controls: [{ t: 0, gear: 2, throttle: 1 }], duration: 0.01 }), {
      preset: 'corvette',
      params,
    });
    const file = rec.scenario();
    expect(file.controls).toEqual([
      { t: 0, gear: 2, throttle: 1, brake: 0, steer: 0, handbrake: 0 },
    ]);
    expect(file.params).toEqual(params);
    (file.params as { chassis: { massKg: number } }).chassis.massKg = 1;
    expect(rec.scenario().params).toEqual({ chassis: { massKg: 1200 } });
    params.chassis.massKg = 2;
    expect(rec.scenario().params).toEqual({ chassis: { massKg: 1200 } });
  });

  it('a snapshot start is written as a copy', () => {
    const rec = new DriveRecording();
    const snap = [1, 2, 3];
    rec.start('corvette', {}, START, 0.001, snap);
    snap[0] = 9;
    const file = rec.scenario();
    expect(file.initial).toEqual({ snapshot: [1, 2, 3] });
    (file.initial as { snapshot: number[] }).snapshot[1] = 7;
    expect(rec.scenario().initial).toEqual({ snapshot: [1, 2, 3] });
  });

  it('a drive longer than an hour keeps its first hour', () => {
    const rec = new DriveRecording();
    rec.start('corvette', {}, START, 1);
    const c = neutralControls();
    for (let k = 0; k < 3602; k++) {
      c.throttle = k === 3599 || k === 3600 ? 0.5 : k > 3600 ? 1 : 0;
      c.gearRequest = k === 3599 ? 2 : NO_GEAR_REQUEST;
      rec.record(c);
    }
    const file = rec.scenario();
    expect(file.duration).toBe(3600);
    // Step 3599's gear lands at t = 3600, the end: kept; step 3601's change is dropped.
    expect(file.controls.at(-1)).toEqual({ t: 3600, gear: 2 });
    expect(file.controls.at(-2)).toEqual({
      t: 3599,
      throttle: 0.5,
      brake: 0,
      steer: 0,
      handbrake: 0,
    });
    expect(file.controls).toHaveLength(3);
  });
});
