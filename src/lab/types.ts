/**
 * The test-track lab's shared shapes: what a manoeuvre is given (a setup) and what it hands
 * back (results, theory and series, as the CLI prints them and the page plots them).
 */
import type { CarParams } from 'car-physics-engine';
import type { LabTrajectory } from './run-hooks';

/** The names of the lab's tests (a public contract: `--test NAME`, the JSON's `test`). */
export const TEST_NAMES = [
  'acceleration',
  'braking',
  'topSpeed',
  'coastDown',
  'skidpad',
  'stepSteer',
  'laneChange',
  'sineWithDwell',
] as const;

/** One of the lab's tests. */
export type TestName = (typeof TEST_NAMES)[number];

/** A car to test: its preset's id (for the record), its full parameters and the fixed step. */
export interface LabSetup {
  /** The preset the parameters started from. */
  presetId: string;
  /** The full, validated parameter set. */
  params: CarParams;
  /** Fixed step, s (the scenario's `dt`; 1 ms by default). */
  dtS: number;
}

/** A JSON value a result may hold (numbers, flags, lists of records). */
export type LabValue = number | boolean | string | null | LabValue[] | { [key: string]: LabValue };

/**
 * Curves to plot, by name: each a record of equally long columns (the first is the abscissa),
 * e.g. `{ "speed": { "tS": […], "speedKmh": […] } }`.
 */
export type LabSeries = Record<string, Record<string, number[]>>;

/** What one test hands back (the CLI adds `test`, `preset` and `params`). */
export interface LabOutcome {
  /** Measured values under the public names (null: not reached in the run). */
  results: Record<string, LabValue>;
  /** The same quantities as theory predicts them from the setup (not fitted), where one exists. */
  theory: Record<string, number | null>;
  series: LabSeries;
}

/** A test's full record, as printed: `{ test, preset, params, results, theory, series }`. */
export interface LabReport extends LabOutcome {
  test: TestName;
  preset: string;
  params: CarParams;
  /** Set instead of results when `--test all` met a test this setup cannot fly: why. */
  skipped?: string;
  /** The representative run's path (the page's worker only; not in the CLI's output). */
  trajectory?: LabTrajectory;
}

/** A test a setup cannot fly (no brakes, kinematic-only cornering, …): the message says why. */
export class LabError extends Error {}
