/**
 * What a lab test can tell its caller while it runs, besides its outcome: how far it has got
 * (a fraction of its simulated time or of its search's iterations, for the page's progress
 * bar) and the path of its representative run (for watching it on the track). Both are
 * optional: the CLI passes none, the page's worker both (src/lab/lab-job.ts). Neither changes
 * a result: a test does the same steps with or without them.
 */
import type { CarState } from 'car-physics-engine';

/** A test's progress: `fraction` in [0, 1], non-decreasing over the run. */
export type LabProgress = (fraction: number) => void;

/**
 * The path of a test's representative run (the one its results describe: the clean lane
 * change at the speed found, the largest left sine with dwell, …), sampled every `dtS`.
 */
export interface LabTrajectory {
  /** Sample interval, s. */
  dtS: number;
  /** Centre of gravity, m (world x east, y north, the test's own coordinates). */
  xM: number[];
  yM: number[];
  /** Heading, rad, counter-clockwise from east. */
  headingRad: number[];
  /** Front wheel angle δ, rad. */
  steerRad: number[];
}

/** Sample interval of a trajectory, s (50 per second: smooth at any playback speed). */
export const TRACE_DT_S = 0.02;

/** Records a run's path every TRACE_DT_S of simulated time. */
export class LabTrace {
  private xM: number[] = [];
  private yM: number[] = [];
  private headingRad: number[] = [];
  private steerRad: number[] = [];
  private nextS = 0;

  /** Forgets what was recorded (a test starting its representative run again). */
  clear(): void {
    this.xM = [];
    this.yM = [];
    this.headingRad = [];
    this.steerRad = [];
    this.nextS = 0;
  }

  /** Offers the state at time `tS` of the run (s from its start); kept every TRACE_DT_S. */
  add(tS: number, s: Readonly<CarState>): void {
    if (tS + 1e-9 < this.nextS) return;
    this.nextS += TRACE_DT_S;
    this.xM.push(Math.round(s.xM * 1e4) / 1e4);
    this.yM.push(Math.round(s.yM * 1e4) / 1e4);
    this.headingRad.push(Math.round(s.headingRad * 1e5) / 1e5);
    this.steerRad.push(Math.round(s.steerAngleRad * 1e5) / 1e5);
  }

  /** Samples recorded. */
  get length(): number {
    return this.xM.length;
  }

  /** What was recorded. */
  done(): LabTrajectory {
    return {
      dtS: TRACE_DT_S,
      xM: this.xM,
      yM: this.yM,
      headingRad: this.headingRad,
      steerRad: this.steerRad,
    };
  }
}

/** What a test may report while it runs. */
export interface LabRunHooks {
  readonly progress?: LabProgress;
  readonly trace?: LabTrace;
}

/** No hooks (the CLI's runs). */
export const NO_HOOKS: LabRunHooks = {};

/**
 * A progress sink that passes on only a non-decreasing fraction in [0, 1], and only when it
 * has moved by `minStep` since the last one passed (so that a long run sends some 50
 * messages, not one per step).
 */
export function throttledProgress(out: LabProgress, minStep = 0.02): LabProgress {
  let last = 0;
  return (f) => {
    const x = f > 1 ? 1 : f > 0 ? f : 0;
    if (x - last < minStep) return;
    last = x;
    out(x);
  };
}
