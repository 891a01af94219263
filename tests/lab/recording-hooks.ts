/**
 * Run hooks for the lab's mutation tests: a "trace" that keeps every step's state (the scalar
 * fields the tests read) and a progress sink that keeps every fraction reported, so that a
 * test can work a manoeuvre's results out by hand from the run it drove.
 */
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import type { LabRunHooks, LabTrace } from '../../src/lab/run-hooks';

/** One step of a run, as the trace hook saw it after the step. */
export interface StepRow {
  t: number;
  v: number;
  vLat: number;
  x: number;
  y: number;
  heading: number;
  yawRate: number;
  steer: number;
  throttle: number;
  brake: number;
  gear: number;
  ay: number;
  ax: number;
}

/**
 * Hooks that record every step offered to the trace (rows, since its last clear), every
 * progress (fractions), and the rows each clear threw away (runs: the tries before the last).
 */
export function recordingHooks(): {
  hooks: LabRunHooks;
  rows: StepRow[];
  progress: number[];
  runs: StepRow[][];
} {
  const rows: StepRow[] = [];
  const progress: number[] = [];
  const runs: StepRow[][] = [];
  const trace = {
    add(t: number, s: Readonly<CarState>): void {
      rows.push({
        t,
        v: s.vLongMps,
        vLat: s.vLatMps,
        x: s.xM,
        y: s.yM,
        heading: s.headingRad,
        yawRate: s.yawRateRadps,
        steer: s.steerAngleRad,
        throttle: s.throttle,
        brake: s.brake,
        gear: s.gear,
        ay: s.accelLatMps2,
        ax: s.accelLongMps2,
      });
    },
    clear(): void {
      runs.push(rows.splice(0, rows.length));
    },
  };
  return {
    hooks: { trace: trace as unknown as LabTrace, progress: (f: number) => progress.push(f) },
    rows,
    progress,
    runs,
  };
}

/** Rounds to 6 significant digits, as the lab's series are written. */
export function six(x: number): number {
  return x === 0 || !Number.isFinite(x) ? x : Number(x.toPrecision(6));
}
