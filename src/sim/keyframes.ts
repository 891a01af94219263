/**
 * Snapshots of a car's state every `everySteps` physics steps of a recording, so that a replay
 * can jump to any step by restoring the nearest snapshot at or before it and re-simulating the
 * rest (at most `everySteps` − 1 steps: with the default 1000 steps of 1 ms, a second of
 * simulation, about a millisecond of work). Every car that follows a recording (the driver's,
 * each shadow) keeps its own, on the same step indices.
 *
 * Step index k counts the steps of the recording: the state "at k" is the state after k steps
 * (k = 0 is the start state). A snapshot is the state's numbers packed into one Float64Array
 * (its number fields and the elements of its Float64Array fields, in the order of the first
 * state offered): 72 numbers, about 0.8 KB with the array's own, where a cloned state took
 * 2.2 KB, so an hour of keyframes is 2.8 MB per car (npm run bench). Saving allocates one array per snapshot, and only the
 * first time a snapshot index is reached; later saves at the same index overwrite it in place and keep the
 * later snapshots (a replay re-simulates the same steps, so they stay true); a drive taken over
 * at a step forgets those after it with `truncate`.
 */
import type { CarState } from 'car-physics-engine';

/** Where a state's numbers go in a snapshot: each field, with its length (0: a number). */
interface Layout {
  readonly keys: readonly string[];
  readonly lengths: readonly number[];
  readonly size: number;
}

function layoutOf(state: CarState): Layout {
  const keys: string[] = [];
  const lengths: number[] = [];
  let size = 0;
  for (const [key, v] of Object.entries(state)) {
    if (typeof v === 'number') {
      keys.push(key);
      lengths.push(0);
      size += 1;
    } else if (v instanceof Float64Array) {
      keys.push(key);
      lengths.push(v.length);
      size += v.length;
    } else throw new TypeError(`Keyframes: state field ${key} is not a number or a Float64Array`);
  }
  return { keys, lengths, size };
}

/** Default spacing of the snapshots, steps (1 s at the page's 1 ms step). */
export const KEYFRAME_STEPS = 1000;

/** The snapshots of one car. */
export class Keyframes {
  private readonly frames: Float64Array[] = [];
  private layout: Layout | null = null;
  /** Snapshots valid: indices 0 … count − 1 (× everySteps). */
  private count = 0;

  /** @param everySteps spacing of the snapshots, steps (≥ 1). */
  constructor(readonly everySteps = KEYFRAME_STEPS) {
    if (!(everySteps >= 1) || !Number.isInteger(everySteps))
      throw new RangeError(`Keyframes: everySteps is ${everySteps}; it must be an integer ≥ 1`);
  }

  /** The step index of the last snapshot kept, or −1 when none is. */
  get lastStep(): number {
    return (this.count - 1) * this.everySteps;
  }

  /**
   * Offers the state after `stepIndex` steps: kept when the index is a snapshot index and
   * follows on from the last one kept, or overwrites an earlier one in place (the later ones
   * stay; `truncate` drops them).
   */
  offer(stepIndex: number, state: CarState): void {
    if (stepIndex % this.everySteps !== 0) return;
    const i = stepIndex / this.everySteps;
    if (i > this.count) return;
    const layout = (this.layout ??= layoutOf(state));
    let f = this.frames[i];
    if (f === undefined) {
      f = new Float64Array(layout.size);
      this.frames[i] = f;
    }
    const s = state as unknown as Record<string, number | Float64Array>;
    const { keys, lengths } = layout;
    let j = 0;
    for (let k = 0; k < keys.length; k++) {
      const v = s[keys[k]!]!;
      const n = lengths[k]!;
      if (n === 0) f[j++] = v as number;
      else for (let e = 0; e < n; e++) f[j++] = (v as Float64Array)[e]!;
    }
    if (i === this.count) this.count = i + 1;
  }

  /**
   * The step index of the last snapshot at or before `stepIndex` (−1 when there is none: no
   * snapshot has been offered yet).
   */
  before(stepIndex: number): number {
    if (this.count === 0) return -1;
    const i = Math.min(this.count - 1, Math.floor(Math.max(0, stepIndex) / this.everySteps));
    return i * this.everySteps;
  }

  /** Writes the snapshot at `stepIndex` (a snapshot index kept) into `out`. */
  restore(stepIndex: number, out: CarState): void {
    const i = stepIndex / this.everySteps;
    const f = Number.isInteger(i) && i < this.count ? this.frames[i] : undefined;
    if (f === undefined || this.layout === null)
      throw new RangeError(`Keyframes: no snapshot at step ${stepIndex}`);
    const o = out as unknown as Record<string, number | Float64Array>;
    const { keys, lengths } = this.layout;
    let j = 0;
    for (let k = 0; k < keys.length; k++) {
      const n = lengths[k]!;
      if (n === 0) o[keys[k]!] = f[j++]!;
      else {
        const a = o[keys[k]!] as Float64Array;
        for (let e = 0; e < n; e++) a[e] = f[j++]!;
      }
    }
  }

  /** Forgets every snapshot after `stepIndex` (a drive taken over from there goes another way). */
  truncate(stepIndex: number): void {
    this.count = Math.min(this.count, Math.floor(Math.max(0, stepIndex) / this.everySteps) + 1);
  }

  /** Forgets every snapshot. */
  clear(): void {
    this.count = 0;
  }
}
