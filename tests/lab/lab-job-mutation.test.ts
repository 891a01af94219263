/**
 * The lab's job protocol (src/lab/lab-job.ts; issue 26, mutation testing): every refusal of
 * parseLabJobRequest with its sentence, runOne's report with the path of its run (or skipped:
 * a LabError's message, another error as "the run failed: …"), runLabJob's messages in order
 * (progress before each run, the report after it, then done; one error for a bad request, with
 * its job number or −1), and the warm-up's count.
 */
import { describe, expect, it } from 'vitest';
import {
  MAX_LAB_SETUPS,
  WARM_TESTS,
  parseLabJobRequest,
  runLabJob,
  runOne,
  warmLab,
  type LabJobMessage,
} from '../../src/lab/lab-job';
import { TRACE_DT_S } from '../../src/lab/run-hooks';
import { labSetup } from './helpers';

/** A quick setup: the lecture's car at 10 ms. */
const quick = () => labSetup('lecture-basic', {}, 0.01);
const job = (over: Record<string, unknown> = {}) => ({
  kind: 'run',
  jobId: 7,
  tests: ['braking'],
  setups: [{ label: 'A', setup: quick() }],
  ...over,
});

describe('parseLabJobRequest', () => {
  it('accepts a run and says what is wrong with anything else', () => {
    const ok = job();
    expect(parseLabJobRequest(ok)).toBe(ok);
    const cases: [unknown, string][] = [
      [null, 'the lab was sent something other than a run'],
      [[], 'the lab was sent something other than a run'],
      ['run', 'the lab was sent something other than a run'],
      [{ ...job(), kind: 'warm' }, 'the lab was sent something other than a run'],
      [job({ jobId: '7' }), 'the run has no job number'],
      [job({ jobId: NaN }), 'the run has no job number'],
      [job({ jobId: Infinity }), 'the run has no job number'],
      [job({ tests: 'braking' }), 'choose at least one test'],
      [job({ tests: [] }), 'choose at least one test'],
      [job({ tests: ['braking', 'slalom'] }), 'unknown test "slalom"'],
      [job({ setups: {} }), 'choose at least one setup'],
      [job({ setups: [] }), 'choose at least one setup'],
      [
        job({ setups: Array.from({ length: 5 }, () => ({ label: 'A', setup: quick() })) }),
        'choose at most 4 setups',
      ],
      [job({ setups: [null] }), 'a setup of the run is not a setup'],
      [job({ setups: [{ label: 1, setup: quick() }] }), 'a setup of the run is not a setup'],
      [job({ setups: [{ label: 'A', setup: [] }] }), 'a setup of the run is not a setup'],
      [
        job({ setups: [{ label: 'A', setup: { ...quick(), presetId: 3 } }] }),
        'setup "A" has no car',
      ],
      [
        job({ setups: [{ label: 'A', setup: { ...quick(), params: null } }] }),
        'setup "A" has no car',
      ],
      [
        job({ setups: [{ label: 'A', setup: { ...quick(), dtS: '0.01' } }] }),
        'setup "A" has no valid time step',
      ],
      [
        job({ setups: [{ label: 'A', setup: { ...quick(), dtS: 0 } }] }),
        'setup "A" has no valid time step',
      ],
      [
        job({ setups: [{ label: 'A', setup: { ...quick(), dtS: NaN } }] }),
        'setup "A" has no valid time step',
      ],
      [
        job({ setups: [{ label: 'A', setup: { ...quick(), dtS: 0.0501 } }] }),
        'setup "A" has no valid time step',
      ],
    ];
    for (const [data, why] of cases) expect(parseLabJobRequest(data)).toBe(why);
    expect(MAX_LAB_SETUPS).toBe(4);
    // The limits themselves are allowed: four setups, a step of 0.05 s.
    const four = job({
      setups: Array.from({ length: 4 }, () => ({ label: 'A', setup: { ...quick(), dtS: 0.05 } })),
    });
    expect(parseLabJobRequest(four)).toBe(four);
  });
});

describe('runOne', () => {
  it('the report with the path of its run, sampled every 20 ms; progress throttled', () => {
    const seen: number[] = [];
    const r = runOne('braking', quick(), (f) => seen.push(f));
    expect(r.test).toBe('braking');
    expect(r.skipped).toBeUndefined();
    expect(r.trajectory!.dtS).toBe(TRACE_DT_S);
    expect(r.trajectory!.xM.length).toBeGreaterThan(10);
    expect(r.trajectory!.xM.at(-1)).toBeCloseTo(r.results.stopFrom100M as number, 3);
    // Braking reports no progress of its own.
    expect(seen).toEqual([]);
    const top: number[] = [];
    runOne('topSpeed', quick(), (f) => top.push(f));
    expect(top.length).toBeGreaterThan(3);
    for (let i = 1; i < top.length; i++) expect(top[i]! - top[i - 1]!).toBeGreaterThanOrEqual(0.02);
  });

  it('a run without a path has none; skipped runs say why', () => {
    expect(runOne('braking', quick()).trajectory).toBeDefined();
    const kin = runOne('skidpad', quick());
    expect(kin.skipped).toMatch(/^skidpad: cannot fly this setup: model\.lateral "kinematic"/);
    expect(kin.trajectory).toBeUndefined();
    // A lane change with no clean speed flies no representative run: no trajectory.
    const stops = labSetup(
      'corvette',
      { aero: { rollingResistance: 200, dragCoefficient: 5 } },
      0.01,
    );
    const none = runOne('laneChange', stops);
    expect(none.results.maxEntrySpeedKmh).toBeNull();
    expect(none.skipped).toBeUndefined();
    expect(none.trajectory).toBeUndefined();
    const broken = runOne('braking', { ...quick(), params: {} as never });
    expect(broken.skipped).toMatch(/^the run failed: /);
    expect(broken.results).toEqual({});
  });
});

describe('runLabJob', () => {
  it('progress 0, the report, for each setup and test in order, then done', () => {
    const posted: LabJobMessage[] = [];
    const a = quick();
    const b = labSetup('lecture-basic', { brakes: { constantForceN: 5000 } }, 0.01);
    runLabJob(
      job({
        tests: ['braking', 'coastDown'],
        setups: [
          { label: 'A', setup: a },
          { label: 'B', setup: b },
        ],
      }),
      (m) => posted.push(m),
    );
    const kinds = posted.map((m) =>
      m.kind === 'progress'
        ? `p${m.done}/${m.total}:${m.test}@${m.setupIndex}:${m.fraction}`
        : m.kind === 'report'
          ? `r:${m.report.test}@${m.setupIndex}`
          : m.kind,
    );
    const starts = kinds.filter((k) => k.startsWith('p') && k.endsWith(':0'));
    expect(starts).toEqual([
      'p0/4:braking@0:0',
      'p1/4:coastDown@0:0',
      'p2/4:braking@1:0',
      'p3/4:coastDown@1:0',
    ]);
    expect(kinds.filter((k) => !k.startsWith('p'))).toEqual([
      'r:braking@0',
      'r:coastDown@0',
      'r:braking@1',
      'r:coastDown@1',
      'done',
    ]);
    expect(posted.at(-1)).toEqual({ kind: 'done', jobId: 7, total: 4 });
    expect(posted.every((m) => m.jobId === 7)).toBe(true);
    const reports = posted.filter((m) => m.kind === 'report');
    expect((reports[2] as { report: { params: unknown } }).report.params).toBe(b.params);
  });

  it('a bad request gets one error, with its job number if it has one', () => {
    const posted: LabJobMessage[] = [];
    runLabJob(job({ tests: [] }), (m) => posted.push(m));
    runLabJob({ kind: 'run', jobId: 'x' }, (m) => posted.push(m));
    runLabJob(null, (m) => posted.push(m));
    expect(posted).toEqual([
      { kind: 'error', jobId: 7, message: 'choose at least one test' },
      { kind: 'error', jobId: -1, message: 'the run has no job number' },
      { kind: 'error', jobId: -1, message: 'the lab was sent something other than a run' },
    ]);
  });

  it('a warm-up flies the warm tests and posts nothing', () => {
    const posted: LabJobMessage[] = [];
    runLabJob({ kind: 'warm', setup: quick() }, (m) => posted.push(m));
    expect(posted).toEqual([]);
    expect(WARM_TESTS).toEqual(['acceleration', 'braking', 'stepSteer']);
    expect(warmLab({ kind: 'warm', setup: quick() })).toBe(3);
    for (const bad of [
      null,
      { kind: 'run', setup: quick() },
      { kind: 'warm', setup: [] },
      { kind: 'warm', setup: { ...quick(), presetId: 1 } },
      { kind: 'warm', setup: { ...quick(), params: 'x' } },
      { kind: 'warm', setup: { ...quick(), dtS: '1' } },
      { kind: 'warm', setup: { ...quick(), dtS: '0.01' } },
      { kind: 'warm', setup: { ...quick(), dtS: 0 } },
      { kind: 'warm', setup: { ...quick(), dtS: 0.06 } },
    ]) {
      expect(warmLab(bad)).toBe(0);
    }
    expect(warmLab({ kind: 'warm', setup: { ...quick(), dtS: 0.05 } })).toBe(3);
  });
});
