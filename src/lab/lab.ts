/**
 * The test-track lab: the standard manoeuvres, each flown by its driver model on any setup, and
 * measured beside what theory predicts from the setup. One pure module for the page and the
 * CLI (no DOM): `runTest(name, setup)`, `runAll(setup)`, `labCsv(reports)`.
 *
 * | test          | standard                           | module            |
 * |---------------|------------------------------------|-------------------|
 * | acceleration  | magazine practice (no roll-out)     | acceleration.ts   |
 * | braking       | 100 km/h to rest, neutral           | braking.ts        |
 * | topSpeed      | full throttle until settled         | top-speed.ts      |
 * | coastDown     | SAE J2263                           | coast-down.ts     |
 * | skidpad       | ISO 4138, constant radius 40 m      | skidpad.ts        |
 * | stepSteer     | ISO 7401, step steer at 80 km/h     | step-steer.ts     |
 * | laneChange    | ISO 3888-2, obstacle avoidance      | lane-change.ts    |
 * | sineWithDwell | FMVSS 126 (49 CFR 571.126)          | sine-dwell.ts     |
 *
 * Deterministic: the same setup gives the same numbers (every run starts from createState and
 * uses only the setup; nothing depends on time or chance).
 */
import { type CarConfig, compileConfig } from 'car-physics-engine/model';
import { cannotDrive, runAcceleration } from './acceleration';
import { cannotBrake, runBraking } from './braking';
import { cannotCoast, runCoastDown } from './coast-down';
import { runLaneChange } from './lane-change';
import { cannotSineWithDwell, runSineWithDwellTest } from './sine-dwell';
import { cannotCorner, runSkidpad } from './skidpad';
import { cannotStepSteer, runStepSteer } from './step-steer';
import { runTopSpeed } from './top-speed';
import type { LabRunHooks } from './run-hooks';
import {
  LabError,
  type LabOutcome,
  type LabReport,
  type LabSetup,
  type LabValue,
  type TestName,
} from './types';

export { LabError, TEST_NAMES } from './types';
export type { LabOutcome, LabReport, LabSetup, LabValue, TestName } from './types';

/** A manoeuvre of the lab. */
export interface LabTest {
  readonly name: TestName;
  /** One line: what is flown and after which standard. */
  readonly description: string;
  /** Why `cfg` cannot fly it, or undefined. */
  readonly cannotFly: (cfg: CarConfig) => string | undefined;
  /** Flies it; `hooks` (optional) hear its progress and trace its representative run. */
  readonly run: (setup: LabSetup, cfg: CarConfig, hooks?: LabRunHooks) => LabOutcome;
}

/** Every test of the lab, in the order of TEST_NAMES. */
export const LAB_TESTS: readonly LabTest[] = [
  {
    name: 'acceleration',
    description:
      'full throttle from rest, automatic shifting, no roll-out: 0–100 km/h, 0–60 mph, quarter mile',
    cannotFly: cannotDrive,
    run: runAcceleration,
  },
  {
    name: 'braking',
    description: 'full brake from 100 km/h in neutral to rest: distance and mean deceleration',
    cannotFly: cannotBrake,
    run: runBraking,
  },
  {
    name: 'topSpeed',
    description: 'full throttle until the speed changes by less than 0.1 km/h in 10 s',
    cannotFly: cannotDrive,
    run: runTopSpeed,
  },
  {
    name: 'coastDown',
    description: 'SAE J2263 coast-down from 120 to 15 km/h in neutral: road load A + B·v + C·v²',
    cannotFly: cannotCoast,
    run: runCoastDown,
  },
  {
    name: 'skidpad',
    description:
      'ISO 4138 constant radius 40 m: max lateral g, understeer gradient, steer at the limit',
    cannotFly: cannotCorner,
    run: runSkidpad,
  },
  {
    name: 'stepSteer',
    description:
      'ISO 7401 step steer at 80 km/h to 4 m/s²: yaw-rate gain, response time, overshoot',
    cannotFly: cannotStepSteer,
    run: runStepSteer,
  },
  {
    name: 'laneChange',
    description:
      'ISO 3888-2 double lane change, throttle released at the entry: fastest clean entry',
    cannotFly: cannotCorner,
    run: runLaneChange,
  },
  {
    name: 'sineWithDwell',
    description:
      'FMVSS 126 sine with dwell at 80 km/h, 1.5–6.5 × A both ways: yaw-rate ratios, lateral displacement, pass',
    cannotFly: cannotSineWithDwell,
    run: runSineWithDwellTest,
  },
];

/** The test called `name`, or undefined. */
export function findLabTest(name: string): LabTest | undefined {
  return LAB_TESTS.find((t) => t.name === name);
}

/** The names of the tests the lab can run, comma-separated (for messages). */
export function labTestNames(): string {
  return LAB_TESTS.map((t) => t.name).join(', ');
}

/** The report of a run that could not be flown: `skipped` says why; no results. */
export function skippedReport(test: TestName, setup: LabSetup, why: string): LabReport {
  return {
    test,
    preset: setup.presetId,
    params: setup.params,
    skipped: why,
    results: {},
    theory: {},
    series: {},
  };
}

/**
 * Runs test `name` on `setup` (`hooks`: its progress and path, see ./run-hooks). Throws a
 * LabError for an unknown test or a setup it cannot fly.
 */
export function runTest(
  name: string,
  setup: LabSetup,
  cfg: CarConfig = compileConfig(setup.params),
  hooks?: LabRunHooks,
): LabReport {
  const test = findLabTest(name);
  if (!test) throw new LabError(`unknown test "${name}"; expected one of ${labTestNames()} or all`);
  const why = test.cannotFly(cfg);
  if (why) throw new LabError(`${test.name}: cannot fly this setup: ${why}`);
  const outcome = test.run(setup, cfg, hooks);
  return { test: test.name, preset: setup.presetId, params: setup.params, ...outcome };
}

/**
 * Runs every test on `setup`; a test the setup cannot fly (found before the run, or during it,
 * as a LabError) is listed with `skipped` (why) and empty results instead.
 */
export function runAll(setup: LabSetup): LabReport[] {
  const cfg = compileConfig(setup.params);
  return LAB_TESTS.map((test) => {
    const skipped = (why: string): LabReport => skippedReport(test.name, setup, why);
    const why = test.cannotFly(cfg);
    if (why) return skipped(why);
    try {
      return runTest(test.name, setup, cfg);
    } catch (e) {
      if (e instanceof LabError) return skipped(e.message);
      throw e;
    }
  });
}

function csvCell(v: LabValue | undefined): string {
  // Stryker disable next-line ConditionalExpression: without the undefined test an undefined cell reaches JSON.stringify, whose undefined Array.join writes as the same empty cell
  if (v === undefined || v === null) return '';
  if (typeof v === 'number') return String(v);
  // Stryker disable next-line ConditionalExpression,StringLiteral: without this line JSON.stringify writes true and false as the same words (its 'true'/'false' mutants are killed)
  if (typeof v === 'boolean') return v ? 'true' : 'false';
  // Stryker disable next-line ConditionalExpression: only strings reach this line (numbers, flags, null and undefined return above; labCsv passes no lists or records), so `true` keeps v as it is
  const text = typeof v === 'string' ? v : JSON.stringify(v);
  return /[",\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

/**
 * The reports as CSV: one row per test, columns `test`, `preset`, `skipped`, then every result
 * that is a number, flag or text (in the order they first appear), then the theory values as
 * `theory.NAME`. Lists (the sine with dwell's amplitudes) stay in the JSON only.
 */
export function labCsv(reports: readonly LabReport[]): string {
  const results: string[] = [];
  const theory: string[] = [];
  for (const r of reports) {
    for (const [k, v] of Object.entries(r.results)) {
      if (typeof v !== 'object' || v === null) if (!results.includes(k)) results.push(k);
    }
    for (const k of Object.keys(r.theory)) if (!theory.includes(k)) theory.push(k);
  }
  const header = ['test', 'preset', 'skipped', ...results, ...theory.map((k) => `theory.${k}`)];
  const rows = reports.map((r) =>
    [
      r.test,
      csvCell(r.preset),
      csvCell(r.skipped),
      ...results.map((k) => {
        const v = r.results[k];
        // Stryker disable next-line ConditionalExpression: a null result gives the empty cell whether it is caught here or by csvCell; the other conditions' mutants are killed
        return typeof v === 'object' && v !== null ? '' : csvCell(v);
      }),
      ...theory.map((k) => csvCell(r.theory[k])),
    ].join(','),
  );
  return `${[header.join(','), ...rows].join('\n')}\n`;
}
