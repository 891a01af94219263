/**
 * A moment of a recorded drive for the equation inspector: the car is restored from the last
 * keyframe before step n (src/sim/keyframes.ts), re-simulated with the recorded controls and step
 * lengths to step n − 1 on a copy (the driver's car is not touched), and step n inspected
 * (moment.ts). The replay is bit-exact, so the numbers are those of the drive as it was driven.
 */
import type { CarState, Controls } from 'car-physics-engine';
import { type CarConfig, neutralControls, step } from 'car-physics-engine/model';
import type { DriveRecording } from '../sim/drive-recording';
import type { Keyframes } from '../sim/keyframes';
import { inspectStep } from './moment';
import type { InspectMoment } from './types';

/** What a recorded moment is re-simulated from. */
export interface RecordedDrive {
  readonly cfg: CarConfig;
  readonly recording: DriveRecording;
  readonly keyframes: Keyframes;
  /** A car to restore keyframes into (any state of this car; it is overwritten). */
  readonly scratch: CarState;
}

/**
 * The moment of step `n` (the step from state n − 1 to state n; 1 … recording.lengthSteps), or
 * null when the drive has no such step or no keyframe before it.
 */
export function recordedMoment(d: RecordedDrive, n: number): InspectMoment | null {
  const rec = d.recording;
  if (!(n >= 1 && n <= rec.lengthSteps) || !Number.isInteger(n)) return null;
  const j = d.keyframes.before(n - 1);
  if (j < 0) return null;
  const s = d.scratch;
  d.keyframes.restore(j, s);
  const cursor = rec.cursor();
  const c: Controls = neutralControls();
  for (let k = j; k < n - 1; k++) {
    cursor.controlsAt(k, c);
    step(s, c, d.cfg, rec.stepS(k));
  }
  cursor.controlsAt(n - 1, c);
  return inspectStep(d.cfg, s, c, rec.stepS(n - 1));
}

/** The step whose end is nearest to simulated time `timeS` (1 … lengthSteps), or 0 for none. */
export function stepAtTime(rec: DriveRecording, timeS: number): number {
  const n = rec.lengthSteps;
  if (n === 0 || !Number.isFinite(timeS)) return 0;
  let lo = 1;
  let hi = n;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (rec.timeAt(mid) < timeS) lo = mid + 1;
    else hi = mid;
  }
  // lo: the first step ending at or after timeS; the one before may be nearer.
  if (lo > 1 && timeS - rec.timeAt(lo - 1) < rec.timeAt(lo) - timeS) return lo - 1;
  return lo;
}
