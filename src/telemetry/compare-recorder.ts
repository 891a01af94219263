/**
 * The comparison's samples: every channel of the driver's car and of each shadow car, taken on
 * the same physics steps (every `every`-th step of the recording, 100 Hz by default), into one
 * preallocated ring per car (./ring-buffer), and per shadow its delta to the driver along the
 * driver's path (src/sim/path-delta.ts) in two more columns. The time column of every ring is
 * the driver's time, so the rows of all cars line up (a shadow restarted by a setup change
 * counts its own time from 0).
 *
 * Pure and DOM-free; `record` allocates nothing.
 */
import { type CarState, CHANNEL_COUNT } from 'car-physics-engine';
import { writeSample } from 'car-physics-engine/model';
import { type PathDelta, PathTrail, pathDelta } from '../sim/path-delta';
import { MAX_SHADOWS } from '../sim/shadow-fleet';
import { ColumnRing } from './ring-buffer';

/** Column of the distance delta, m (+ ahead), after the channels. */
export const DELTA_M_COLUMN = CHANNEL_COUNT;
/** Column of the time delta, s (+ ahead). */
export const DELTA_S_COLUMN = CHANNEL_COUNT + 1;

/** Options of a compare recorder. */
export interface CompareRecorderOptions {
  /** Sample every k-th step of the recording (k ≥ 1). Default 10 (100 Hz at 1 ms). */
  every?: number;
  /** The physics step, s. Default 0.001. */
  dtS?: number;
  /** Seconds of samples kept (the charts' window), s. Default 10. Range [1, 600]. */
  windowS?: number;
  /** Seconds of the driver's path kept for the deltas, s. Default 30. Range [1, 600]. */
  pathS?: number;
}

/** What a recorder reads of a car: its state. */
export interface ComparedCar {
  readonly state: CarState;
}

/** The samples of the driver (slot 0) and up to MAX_SHADOWS shadows (slots 1…). */
export class CompareRecorder {
  readonly every: number;
  /** Rows kept per car. */
  readonly capacity: number;
  /** Slot 0 the driver, slot k the k-th shadow; width CHANNEL_COUNT + 2. */
  readonly rings: ColumnRing[] = [];
  /** The driver's recent path. */
  readonly trail: PathTrail;
  /** The last delta of each shadow slot (index k − 1 for slot k). */
  readonly deltas: PathDelta[] = [];
  private readonly row = new Float64Array(CHANNEL_COUNT + 2);
  private versionValue = 0;

  constructor(opts: CompareRecorderOptions = {}) {
    const every = opts.every ?? 10;
    if (!Number.isInteger(every) || every < 1) {
      throw new RangeError(`CompareRecorder: every is ${every}; it must be an integer ≥ 1`);
    }
    const dt = opts.dtS ?? 0.001;
    const windowS = opts.windowS ?? 10;
    const pathS = opts.pathS ?? 30;
    if (!(windowS >= 1 && windowS <= 600)) {
      throw new RangeError(`CompareRecorder: windowS is ${windowS}; allowed 1…600 s`);
    }
    if (!(pathS >= 1 && pathS <= 600)) {
      throw new RangeError(`CompareRecorder: pathS is ${pathS}; allowed 1…600 s`);
    }
    this.every = every;
    const interval = every * dt;
    this.capacity = Math.ceil(windowS / interval) + 1;
    for (let k = 0; k <= MAX_SHADOWS; k++) {
      this.rings.push(new ColumnRing(CHANNEL_COUNT + 2, this.capacity));
      if (k > 0) this.deltas.push(pathDelta());
    }
    this.trail = new PathTrail(Math.ceil(pathS / interval) + 1);
  }

  /** Bumped on every sample and clear (readers skip work when it has not moved). */
  get version(): number {
    return this.versionValue;
  }

  /** Rows every car in slots 0…`cars` has (the newest rows line up). */
  rowsFor(cars: number): number {
    let n = this.rings[0]!.length;
    for (let k = 1; k <= cars; k++) n = Math.min(n, this.rings[k]!.length);
    return n;
  }

  /**
   * Offers the step: after `stepIndex` steps of the recording the driver is `driver` and the
   * shadows are `shadows` (at most MAX_SHADOWS); samples when the index is a multiple of
   * `every`. Allocates nothing.
   */
  record(stepIndex: number, driver: CarState, shadows: readonly ComparedCar[]): void {
    if (stepIndex % this.every !== 0) return;
    const row = this.row;
    const t = driver.timeS;
    this.trail.push(driver);
    writeSample(driver, row, 0);
    row[DELTA_M_COLUMN] = 0;
    row[DELTA_S_COLUMN] = 0;
    this.rings[0]!.pushRow(row);
    const n = Math.min(shadows.length, MAX_SHADOWS);
    for (let k = 0; k < n; k++) {
      const s = shadows[k]!.state;
      const d = this.deltas[k]!;
      const lastS = d.deltaS;
      this.trail.project(s, d);
      // The time is unknown ahead of a car at rest: the chart holds the last value.
      if (Number.isNaN(d.deltaS)) d.deltaS = Number.isNaN(lastS) ? 0 : lastS;
      writeSample(s, row, 0);
      row[0] = t;
      row[DELTA_M_COLUMN] = Number.isNaN(d.deltaM) ? 0 : d.deltaM;
      row[DELTA_S_COLUMN] = d.deltaS;
      this.rings[k + 1]!.pushRow(row);
    }
    this.versionValue++;
  }

  /** Forgets every sample and the path (a new recording, a seek). */
  clear(): void {
    for (const r of this.rings) r.clear();
    this.trail.clear();
    for (const d of this.deltas) d.deltaM = d.deltaS = d.offsetM = d.alongM = Number.NaN;
    this.versionValue++;
  }

  /** A shadow was added as the `count`-th: its slot starts empty. */
  added(count: number): void {
    this.rings[count]?.clear();
    const d = this.deltas[count - 1];
    if (d) d.deltaM = d.deltaS = d.offsetM = d.alongM = Number.NaN;
    this.versionValue++;
  }

  /** The shadow at `index` (0-based) was removed: the later slots move down one. */
  removed(index: number): void {
    const slot = index + 1;
    if (slot < 1 || slot > MAX_SHADOWS) return;
    const [ring] = this.rings.splice(slot, 1);
    ring!.clear();
    this.rings.push(ring!);
    const [d] = this.deltas.splice(index, 1);
    d!.deltaM = d!.deltaS = d!.offsetM = d!.alongM = Number.NaN;
    this.deltas.push(d!);
    this.versionValue++;
  }
}
