/**
 * Snapshots of a car's state every `everySteps` physics steps of a recording, so that a replay
 * can jump to any step by restoring the nearest snapshot at or before it and re-simulating the
 * rest (at most `everySteps` − 1 steps: with the default 1000 steps of 1 ms, a second of
 * simulation, about a millisecond of work). Every car that follows a recording (the driver's,
 * each shadow) keeps its own, on the same step indices.
 *
 * Step index k counts the steps of the recording: the state "at k" is the state after k steps
 * (k = 0 is the start state). A snapshot is the state's numbers packed one after the other
 * (its number fields and the elements of its Float64Array fields, in the order of the first
 * state offered): 69 numbers, 552 bytes, where a cloned state took 2.2 KB, so an hour of
 * keyframes is about 2.3 MB per car (npm run bench). The snapshots are kept 64 to a
 * Float64Array (35 kB at 69 numbers): saving allocates only when a snapshot index is first
 * reached and its block does not exist yet, so a drive allocates once every 64 snapshots (a
 * minute at the default spacing), not once a snapshot. Later saves at the same index overwrite
 * it in place and keep the later snapshots (a replay re-simulates the same steps, so they stay
 * true); a drive taken over at a step forgets those after it with `truncate`.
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

/**
 * Writes the state's number field `key` into `f[j]`, read by name: a read by computed name
 * (`s[key]`) boxes the double it returns (16 B a field, 0.43 kB a snapshot), a named read in
 * optimised code does not; and the number is written here rather than returned (a double
 * returned from a call V8 does not inline is boxed too). A field not named here (added to the
 * state later) is read by its computed name, boxed, as before.
 */
function writeNumberField(s: Readonly<CarState>, key: string, f: Float64Array, j: number): void {
  switch (key) {
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'timeS':
      f[j] = s.timeS;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'xM':
      f[j] = s.xM;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'yM':
      f[j] = s.yM;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'headingRad':
      f[j] = s.headingRad;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'vLongMps':
      f[j] = s.vLongMps;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'vLatMps':
      f[j] = s.vLatMps;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'yawRateRadps':
      f[j] = s.yawRateRadps;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'gear':
      f[j] = s.gear;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'shiftHoldS':
      f[j] = s.shiftHoldS;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'accelLongMps2':
      f[j] = s.accelLongMps2;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'accelLatMps2':
      f[j] = s.accelLatMps2;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'engineOmegaRadps':
      f[j] = s.engineOmegaRadps;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'clutchShiftS':
      f[j] = s.clutchShiftS;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'clutchSlipRpm':
      f[j] = s.clutchSlipRpm;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'absActive':
      f[j] = s.absActive;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'tcsActive':
      f[j] = s.tcsActive;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'escActive':
      f[j] = s.escActive;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'engineRpm':
      f[j] = s.engineRpm;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'steerAngleRad':
      f[j] = s.steerAngleRad;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'throttle':
      f[j] = s.throttle;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'brake':
      f[j] = s.brake;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'handbrake':
      f[j] = s.handbrake;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'slipAngleFrontRad':
      f[j] = s.slipAngleFrontRad;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'slipAngleRearRad':
      f[j] = s.slipAngleRearRad;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'driveForceN':
      f[j] = s.driveForceN;
      return;
    // Stryker disable next-line StringLiteral: with the label emptied the field falls to the default branch, which writes it by its computed name: the same number, only boxed (the comment above); the ConditionalExpression on this case is killed
    case 'dragForceN':
      f[j] = s.dragForceN;
      return;
    // Stryker disable next-line StringLiteral,ConditionalExpression: with the label emptied, or with this last case's body removed (falling into the default), the default branch writes the same field by its computed name: the same number, only boxed (the comment above)
    case 'rollingForceN':
      f[j] = s.rollingForceN;
      return;
    default:
      f[j] = (s as unknown as Record<string, number>)[key]!;
  }
}

/** Default spacing of the snapshots, steps (1 s at the page's 1 ms step). */
export const KEYFRAME_STEPS = 1000;

/** Snapshots per block (one Float64Array holds 64 snapshots, one after the other). */
const BLOCK_FRAMES = 64;

/** The snapshots of one car. */
export class Keyframes {
  /** The snapshots, BLOCK_FRAMES to a block: snapshot i at (i % 64)·size in block ⌊i / 64⌋. */
  private readonly blocks: Float64Array[] = [];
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
    const b = Math.floor(i / BLOCK_FRAMES);
    let f = this.blocks[b];
    if (f === undefined) {
      f = new Float64Array(BLOCK_FRAMES * layout.size);
      this.blocks[b] = f;
    }
    const { keys, lengths } = layout;
    let j = (i - b * BLOCK_FRAMES) * layout.size;
    // Stryker disable next-line EqualityOperator: at k = keys.length (`<=`) lengths[k] is undefined, not 0, and `e < undefined` is false, so the extra pass writes nothing (it reads a plain state's missing field `undefined`); `>=` is killed
    for (let k = 0; k < keys.length; k++) {
      const key = keys[k]!;
      const n = lengths[k]!;
      if (n === 0) writeNumberField(state, key, f, j++);
      else {
        const a = (state as unknown as Record<string, Float64Array>)[key]!;
        for (let e = 0; e < n; e++) f[j++] = a[e]!;
      }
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
    const b = Math.floor(i / BLOCK_FRAMES);
    const f = Number.isInteger(i) && i >= 0 && i < this.count ? this.blocks[b] : undefined;
    // Stryker disable next-line ConditionalExpression: `this.layout === null` → false: offer sets the layout before it makes a block (layoutOf throws first for a bad state), so a block found implies a layout; the other conditional forms on this line are killed
    if (f === undefined || this.layout === null)
      throw new RangeError(`Keyframes: no snapshot at step ${stepIndex}`);
    const o = out as unknown as Record<string, number | Float64Array>;
    const { keys, lengths } = this.layout;
    let j = (i - b * BLOCK_FRAMES) * this.layout.size;
    // Stryker disable next-line EqualityOperator: at k = keys.length (`<=`) lengths[k] is undefined, not 0, and `e < undefined` is false, so the extra pass writes nothing (it reads a plain state's missing field `undefined`); `>=` is killed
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
