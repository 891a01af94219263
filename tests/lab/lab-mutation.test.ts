/**
 * The lab's table of tests, its errors and its CSV (src/lab/lab.ts; issue 26, mutation
 * testing): the names in their public order, the messages written out by hand, runTest's
 * report as the test's own outcome with the setup added, runAll's skips, and labCsv on
 * hand-made reports (columns in the order they first appear, quoting, lists left out).
 */
import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { runBraking } from '../../src/lab/braking';
import {
  LAB_TESTS,
  LabError,
  type LabReport,
  TEST_NAMES,
  findLabTest,
  labCsv,
  labTestNames,
  runAll,
  runTest,
  skippedReport,
} from '../../src/lab/lab';
import { labSetup } from './helpers';

const NAMES =
  'acceleration, braking, topSpeed, coastDown, skidpad, stepSteer, laneChange, sineWithDwell';

describe('the table of tests', () => {
  it('lists the eight tests in their public order, each found by its name', () => {
    expect(TEST_NAMES.join(', ')).toBe(NAMES);
    expect(LAB_TESTS.map((t) => t.name)).toEqual([...TEST_NAMES]);
    expect(labTestNames()).toBe(NAMES);
    for (const t of LAB_TESTS) {
      expect(findLabTest(t.name)).toBe(t);
      expect(t.description.length).toBeGreaterThan(20);
    }
    expect(findLabTest('all')).toBeUndefined();
    expect(findLabTest('')).toBeUndefined();
  });

  it('says which tests a kinematic car cannot fly', () => {
    const cfg = compileConfig(labSetup('lecture-basic').params);
    const cannot = LAB_TESTS.filter((t) => t.cannotFly(cfg) !== undefined).map((t) => t.name);
    expect(cannot).toEqual(['skidpad', 'stepSteer', 'laneChange', 'sineWithDwell']);
  });
});

describe('runTest', () => {
  it('refuses an unknown test, listing the names', () => {
    expect(() => runTest('slalom', labSetup('corvette'))).toThrow(LabError);
    expect(() => runTest('slalom', labSetup('corvette'))).toThrow(
      `unknown test "slalom"; expected one of ${NAMES} or all`,
    );
  });

  it('refuses a setup the test cannot fly, naming the test and why', () => {
    const setup = labSetup('corvette', { brakes: { maxTorqueNm: 0 } });
    expect(() => runTest('braking', setup)).toThrow(
      'braking: cannot fly this setup: no brakes: brakes.maxTorqueNm is 0 (model.brakes "torque")',
    );
  });

  it('hands back the test’s outcome with the test, the preset and the parameters', () => {
    const setup = labSetup('hatchback');
    const cfg = compileConfig(setup.params);
    const report = runTest('braking', setup);
    expect(Object.keys(report)).toEqual([
      'test',
      'preset',
      'params',
      'results',
      'theory',
      'series',
    ]);
    expect(report).toEqual({
      test: 'braking',
      preset: 'hatchback',
      params: setup.params,
      ...runBraking(setup, cfg),
    });
    expect(report.results.stopFrom100M).toBeGreaterThan(20);
  });
});

describe('runAll and skippedReport', () => {
  it('a skipped report has the reason and nothing measured', () => {
    const setup = labSetup('rally-gravel');
    expect(skippedReport('skidpad', setup, 'because')).toEqual({
      test: 'skidpad',
      preset: 'rally-gravel',
      params: setup.params,
      skipped: 'because',
      results: {},
      theory: {},
      series: {},
    });
  });

  it('runs what the setup can fly and lists the rest as skipped, with why', () => {
    // The lecture's car (kinematic turning) without brakes: four tests to fly.
    const setup = labSetup('lecture-basic', { brakes: { constantForceN: 0 } });
    const reports = runAll(setup);
    expect(reports.map((r) => r.test)).toEqual([...TEST_NAMES]);
    expect(reports.map((r) => r.skipped === undefined)).toEqual([
      true,
      false,
      true,
      true,
      false,
      false,
      false,
      false,
    ]);
    expect(reports[1]!.skipped).toBe(
      'no brakes: brakes.constantForceN is 0 (model.brakes "constantForce")',
    );
    expect(reports[4]!.skipped).toMatch(/^model\.lateral "kinematic" turns the car/);
    expect(reports[1]!.results).toEqual({});
    expect(reports[0]!.results.zeroTo100KmhS).toBeGreaterThan(1);
    expect(reports[0]!.preset).toBe('lecture-basic');
  });
});

describe('labCsv', () => {
  const base = labSetup('corvette').params;
  const report = (
    test: LabReport['test'],
    results: LabReport['results'],
    theory: LabReport['theory'],
    extra: Partial<LabReport> = {},
  ): LabReport => ({
    test,
    preset: 'corvette',
    params: base,
    results,
    theory,
    series: {},
    ...extra,
  });

  it('one row per report: results in the order they first appear, then theory.NAME', () => {
    const csv = labCsv([
      report('braking', { stop: 36.5, decel: 1.05 }, { stop: 35 }),
      report('skidpad', { maxG: 0.9, stop: null }, { maxG: 0.95, stop: null }),
    ]);
    expect(csv).toBe(
      [
        'test,preset,skipped,stop,decel,maxG,theory.stop,theory.maxG',
        'braking,corvette,,36.5,1.05,,35,',
        'skidpad,corvette,,,,0.9,,0.95',
        '',
      ].join('\n'),
    );
  });

  it('writes flags and text, quoting text with a comma, a quote or a newline', () => {
    const csv = labCsv([
      report(
        'laneChange',
        { pass: true, fail: false, note: 'plain', a: 'x,y', b: 'say "hi"', c: 'two\nlines' },
        {},
        { preset: 'my, car', skipped: 'it "cannot"' },
      ),
    ]);
    const [header, row] = csv.split(/\n(?=laneChange)/);
    expect(header).toBe('test,preset,skipped,pass,fail,note,a,b,c');
    expect(row).toBe(
      'laneChange,"my, car","it ""cannot""",true,false,plain,"x,y","say ""hi""","two\nlines"\n',
    );
  });

  it('leaves lists and records out of the columns, and empty where another report has a number', () => {
    const csv = labCsv([
      report('sineWithDwell', { runs: [1, 2], rec: { a: 1 }, n: 3 }, {}),
      report('stepSteer', { runs: 4 }, {}),
    ]);
    expect(csv).toBe(
      [
        'test,preset,skipped,n,runs',
        'sineWithDwell,corvette,,3,',
        'stepSteer,corvette,,,4',
        '',
      ].join('\n'),
    );
  });

  it('writes NaN and infinities as JavaScript does, and keeps a column that is only null', () => {
    const csv = labCsv([
      report('topSpeed', { a: Number.NaN, b: Number.POSITIVE_INFINITY, c: null }, { d: null }),
    ]);
    expect(csv).toBe('test,preset,skipped,a,b,c,theory.d\ntopSpeed,corvette,,NaN,Infinity,,\n');
  });

  it('is the header alone for no reports', () => {
    expect(labCsv([])).toBe('test,preset,skipped\n');
  });
});
