/**
 * The lab's table of tests and its names (src/lab/lab.ts LAB_TESTS, src/lab/types.ts TEST_NAMES;
 * issue 26, mutation testing), read from modules imported afresh inside each test: both are
 * built when their module loads, which under Stryker 9.6.1's vitest runner happens before a
 * mutant is switched on for the tests (stryker-js #6144), so the tests load them again. Each
 * entry's name, the standard and measures its description names, and the functions it flies
 * and checks with; and runAll on a setup whose runs fail inside (a LabError during the run:
 * listed as skipped with its message).
 */
import { describe, expect, it, vi } from 'vitest';
import { labSetup } from './helpers';

async function fresh() {
  vi.resetModules();
  const lab = await import('../../src/lab/lab');
  const types = await import('../../src/lab/types');
  const acc = await import('../../src/lab/acceleration');
  const brk = await import('../../src/lab/braking');
  const top = await import('../../src/lab/top-speed');
  const cst = await import('../../src/lab/coast-down');
  const skd = await import('../../src/lab/skidpad');
  const stp = await import('../../src/lab/step-steer');
  const lan = await import('../../src/lab/lane-change');
  const swd = await import('../../src/lab/sine-dwell');
  return { lab, types, acc, brk, top, cst, skd, stp, lan, swd };
}

describe('LAB_TESTS and TEST_NAMES, loaded afresh', () => {
  it('the public names, in order', async () => {
    const { lab, types } = await fresh();
    const names = [
      'acceleration',
      'braking',
      'topSpeed',
      'coastDown',
      'skidpad',
      'stepSteer',
      'laneChange',
      'sineWithDwell',
    ];
    expect([...types.TEST_NAMES]).toEqual(names);
    expect([...lab.TEST_NAMES]).toEqual(names);
    expect(lab.LAB_TESTS.map((t) => t.name)).toEqual(names);
    expect(lab.labTestNames()).toBe(names.join(', '));
    expect(new types.LabError('x')).toBeInstanceOf(Error);
  });

  it('each entry flies its manoeuvre and checks the setup with its own rule', async () => {
    const { lab, acc, brk, top, cst, skd, stp, lan, swd } = await fresh();
    const t = Object.fromEntries(lab.LAB_TESTS.map((x) => [x.name, x]));
    expect([t.acceleration!.run, t.acceleration!.cannotFly]).toEqual([
      acc.runAcceleration,
      acc.cannotDrive,
    ]);
    expect([t.braking!.run, t.braking!.cannotFly]).toEqual([brk.runBraking, brk.cannotBrake]);
    expect([t.topSpeed!.run, t.topSpeed!.cannotFly]).toEqual([top.runTopSpeed, acc.cannotDrive]);
    expect([t.coastDown!.run, t.coastDown!.cannotFly]).toEqual([cst.runCoastDown, cst.cannotCoast]);
    expect([t.skidpad!.run, t.skidpad!.cannotFly]).toEqual([skd.runSkidpad, skd.cannotCorner]);
    expect([t.stepSteer!.run, t.stepSteer!.cannotFly]).toEqual([
      stp.runStepSteer,
      stp.cannotStepSteer,
    ]);
    expect([t.laneChange!.run, t.laneChange!.cannotFly]).toEqual([
      lan.runLaneChange,
      skd.cannotCorner,
    ]);
    expect([t.sineWithDwell!.run, t.sineWithDwell!.cannotFly]).toEqual([
      swd.runSineWithDwellTest,
      swd.cannotSineWithDwell,
    ]);
  });

  it('each description names the standard and what is measured', async () => {
    const { lab } = await fresh();
    const d = Object.fromEntries(lab.LAB_TESTS.map((x) => [x.name, x.description]));
    const words: Record<string, string[]> = {
      acceleration: [
        'full throttle from rest',
        'no roll-out',
        '0–100 km/h',
        '0–60 mph',
        'quarter mile',
      ],
      braking: ['full brake from 100 km/h', 'neutral', 'distance', 'mean deceleration'],
      topSpeed: ['full throttle', '0.1 km/h in 10 s'],
      coastDown: ['SAE J2263', '120 to 15 km/h', 'neutral', 'A + B·v + C·v²'],
      skidpad: ['ISO 4138', '40 m', 'max lateral g', 'understeer gradient', 'steer at the limit'],
      stepSteer: ['ISO 7401', '80 km/h', '4 m/s²', 'yaw-rate gain', 'response time', 'overshoot'],
      laneChange: ['ISO 3888-2', 'double lane change', 'throttle released', 'fastest clean entry'],
      sineWithDwell: [
        'FMVSS 126',
        '80 km/h',
        '1.5–6.5 × A',
        'yaw-rate ratios',
        'lateral displacement',
        'pass',
      ],
    };
    for (const [name, list] of Object.entries(words)) {
      for (const w of list) expect(d[name]).toContain(w);
    }
  });
});

describe('the manoeuvres’ constants, loaded afresh', () => {
  it('speeds and distances of the standards, the step steer’s rate, the lane change’s previews', async () => {
    const { acc, cst, stp, lan, skd } = await fresh();
    expect(acc.KMH_100_MPS).toBeCloseTo(27.7778, 4);
    expect(acc.MPH_60_MPS).toBeCloseTo(26.8224, 4);
    expect(acc.QUARTER_MILE_M).toBeCloseTo(402.336, 9);
    expect(cst.COAST_FROM_MPS).toBeCloseTo(33.3333, 4);
    expect(cst.COAST_TO_MPS).toBeCloseTo(4.16667, 4);
    expect(stp.STEP_SPEED_MPS).toBeCloseTo(22.2222, 4);
    // 400°/s at the steering wheel through 16:1: 25°/s = 0.436 rad/s at the road wheels.
    expect(stp.STEP_STEER_RATE_RADPS).toBeCloseTo(0.436332, 6);
    expect([...lan.LANE_PREVIEW_S]).toEqual([0.4, 0.5, 0.65, 0.8]);
    expect(skd.SKIDPAD_LOST_SIDESLIP_RAD).toBeCloseTo(0.261799, 6);
    expect(skd.SKIDPAD_CENTRE_M).toEqual({ x: 0, y: 40 });
    expect([...skd.SKIDPAD_LEVELS_G]).toEqual([0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4]);
    expect([...skd.SKIDPAD_FIT_BAND_G]).toEqual([0.1, 0.4]);
  });
});

describe('runAll', () => {
  it('lists a LabError thrown during a run as skipped, with its message', async () => {
    const { lab } = await fresh();
    // Full lock at 0.05 rad with a weak front axle: the step steer and the slowly increasing
    // steer cannot reach their lateral accelerations, which they find out only by flying.
    const setup = labSetup(
      'corvette',
      { steering: { maxAngleRad: 0.05 }, tyres: { corneringStiffnessFront: 1 } },
      0.004,
    );
    const reports = lab.runAll(setup);
    const by = Object.fromEntries(reports.map((r) => [r.test, r]));
    expect(by.stepSteer!.skipped).toMatch(
      /^stepSteer: the car settles at \d+\.\d\d m\/s², not 4 m\/s², at any steer up to 2\.86°$/,
    );
    expect(by.stepSteer!.results).toEqual({});
    expect(by.sineWithDwell!.skipped).toBe(
      'sineWithDwell: slowly increasing steer: the car never reached the fit band',
    );
    expect(by.braking!.skipped).toBeUndefined();
    expect(by.braking!.results.stopFrom100M).toBeGreaterThan(30);
  });
});
