/**
 * The lab's job protocol between the page and its Web Worker, as pure functions (no Worker, no
 * DOM), so that it can be tested in Node:
 *
 *     page ──LabJobRequest──► worker: parseLabJobRequest, then runLabJob(request, post)
 *     worker ──progress, report, …, done (or error)──► page
 *
 * A job runs every chosen test on every chosen setup, setup by setup in the order given. Before
 * each run the worker says what it starts (`progress`, `done` runs so far); after it, the run's
 * report (`report`), with the path of its representative run (`trajectory`, for watching it).
 * While a long run goes (topSpeed, laneChange, sineWithDwell) more `progress` messages say how
 * far it has got (`fraction` of the run, in steps of at least 2 %). A test the setup cannot fly comes back as a report with `skipped` (why),
 * as `--test all` lists it; a run that fails otherwise comes back skipped too, with the error,
 * so that one failure does not lose the other runs.
 *
 * Warming: `{ kind: 'warm', setup }` makes the worker fly a few short tests (WARM_TESTS) and
 * throw their results away, so that the engine's code is compiled before a job needs it (a
 * fresh worker runs its first job about twice as slowly, compiling as it goes, and its
 * compiler threads take the CPU the page's frames need; the page sends it when the lab's
 * dialog opens). Nothing is posted back. Cancelling is the page's: it terminates
 * the worker (the runs are short, a tenth of a second each; there is nothing to clean up).
 */
import { compileConfig } from 'car-physics-engine/model';
import {
  LabError,
  type LabReport,
  type LabSetup,
  TEST_NAMES,
  type TestName,
  runTest,
  skippedReport,
} from './lab';
import { type LabProgress, LabTrace, throttledProgress } from './run-hooks';

/** A setup of a job, with the name the page shows for it. */
export interface LabJobSetup {
  /** Short name for the user ("Corvette C5", "Current setup"). */
  readonly label: string;
  readonly setup: LabSetup;
}

/** What the page asks the worker to do. */
export interface LabJobRequest {
  readonly kind: 'run';
  /** Chosen by the page; every message of the job carries it. */
  readonly jobId: number;
  readonly tests: readonly TestName[];
  readonly setups: readonly LabJobSetup[];
}

/** Asks the worker to compile its code before a job (see the module comment). */
export interface LabWarmRequest {
  readonly kind: 'warm';
  readonly setup: LabSetup;
}

/** The tests a warm-up flies: the engine, the brakes and the cornering model, briefly. */
export const WARM_TESTS: readonly TestName[] = ['acceleration', 'braking', 'stepSteer'];

/** What the worker says. */
export type LabJobMessage =
  /**
   * Run `done + 1` of `total` (`test` on setup `setupIndex`) starts (`fraction` 0) or has got
   * `fraction` (0…1) of the way.
   */
  | {
      readonly kind: 'progress';
      readonly jobId: number;
      readonly done: number;
      readonly total: number;
      readonly test: TestName;
      readonly setupIndex: number;
      readonly fraction: number;
    }
  /** A run's report (skipped: why it could not be flown). */
  | {
      readonly kind: 'report';
      readonly jobId: number;
      readonly setupIndex: number;
      readonly report: LabReport;
    }
  /** Every run is done. */
  | { readonly kind: 'done'; readonly jobId: number; readonly total: number }
  /** The request was not one the worker understands. */
  | { readonly kind: 'error'; readonly jobId: number; readonly message: string };

/** The most setups a job compares. */
export const MAX_LAB_SETUPS = 4;

const isRecord = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v);

/** The request in `data`, or a sentence saying what is wrong with it. */
export function parseLabJobRequest(data: unknown): LabJobRequest | string {
  if (!isRecord(data) || data.kind !== 'run') return 'the lab was sent something other than a run';
  const { jobId, tests, setups } = data;
  // Stryker disable next-line ConditionalExpression: Number.isFinite is false for every value that is not a number (it does not convert), so dropping the typeof test changes nothing; the other conditions' mutants are killed
  if (typeof jobId !== 'number' || !Number.isFinite(jobId)) return 'the run has no job number';
  if (!Array.isArray(tests) || tests.length === 0) return 'choose at least one test';
  for (const t of tests) {
    if (!(TEST_NAMES as readonly unknown[]).includes(t)) return `unknown test "${String(t)}"`;
  }
  if (!Array.isArray(setups) || setups.length === 0) return 'choose at least one setup';
  if (setups.length > MAX_LAB_SETUPS) return `choose at most ${MAX_LAB_SETUPS} setups`;
  for (const s of setups) {
    if (!isRecord(s) || typeof s.label !== 'string' || !isRecord(s.setup)) {
      return 'a setup of the run is not a setup';
    }
    const { presetId, params, dtS } = s.setup;
    if (typeof presetId !== 'string' || !isRecord(params)) return `setup "${s.label}" has no car`;
    if (typeof dtS !== 'number' || !(dtS > 0) || dtS > 0.05) {
      return `setup "${s.label}" has no valid time step`;
    }
  }
  return data as unknown as LabJobRequest;
}

/**
 * Runs `test` on `setup`: its report with the representative run's `trajectory`, or a skipped
 * one saying why it could not be run. `progress` hears how far it has got (throttled).
 */
export function runOne(test: TestName, setup: LabSetup, progress?: LabProgress): LabReport {
  try {
    const trace = new LabTrace();
    const hooks = { trace, ...(progress ? { progress: throttledProgress(progress) } : {}) };
    const report = runTest(test, setup, compileConfig(setup.params), hooks);
    if (trace.length > 0) report.trajectory = trace.done();
    return report;
  } catch (e) {
    const why = e instanceof Error ? e.message : String(e);
    return skippedReport(test, setup, e instanceof LabError ? why : `the run failed: ${why}`);
  }
}

/**
 * Runs the job: for every setup, every test, a `progress` before and a `report` after, then
 * `done`. A request that does not parse gets one `error`.
 */
export function runLabJob(data: unknown, post: (m: LabJobMessage) => void): void {
  if (isRecord(data) && data.kind === 'warm') {
    warmLab(data);
    return;
  }
  const req = parseLabJobRequest(data);
  if (typeof req === 'string') {
    const jobId = isRecord(data) && typeof data.jobId === 'number' ? data.jobId : -1;
    post({ kind: 'error', jobId, message: req });
    return;
  }
  const { jobId, tests, setups } = req;
  const total = tests.length * setups.length;
  let done = 0;
  setups.forEach((s, setupIndex) => {
    for (const test of tests) {
      const progress = (fraction: number): void =>
        post({ kind: 'progress', jobId, done, total, test, setupIndex, fraction });
      progress(0);
      post({ kind: 'report', jobId, setupIndex, report: runOne(test, s.setup, progress) });
      done++;
    }
  });
  post({ kind: 'done', jobId, total });
}

/**
 * A warm-up (LabWarmRequest): flies WARM_TESTS on its setup and discards the reports; returns
 * how many were flown (0 for a request without a usable setup, which is ignored).
 */
export function warmLab(data: unknown): number {
  if (!isRecord(data) || data.kind !== 'warm' || !isRecord(data.setup)) return 0;
  const { presetId, params, dtS } = data.setup;
  if (typeof presetId !== 'string' || !isRecord(params) || typeof dtS !== 'number') return 0;
  if (!(dtS > 0) || dtS > 0.05) return 0;
  const setup = data.setup as unknown as LabSetup;
  for (const t of WARM_TESTS) runOne(t, setup);
  return WARM_TESTS.length;
}
