/**
 * Keyframes with a spacing of more than one step (src/sim/keyframes.ts; issue 26, mutation
 * testing): which steps are kept, `before` and `truncate` on those indices by hand, the
 * spacing's check, a state field that is neither a number nor a Float64Array, an offer
 * between two snapshot indices (whose packed position would land inside another snapshot),
 * and offers that are not kept (past the next index, or at a negative step).
 */
import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { KEYFRAME_STEPS, Keyframes } from '../../src/sim/keyframes';

const cfg = compileConfig(presetParams('corvette'));

/** A state whose numbers all depend on `n`. */
function stateFor(n: number): CarState {
  const s = createState(cfg);
  const r = s as unknown as Record<string, number | Float64Array>;
  let x = 0;
  for (const key of Object.keys(r)) {
    const v = r[key]!;
    if (typeof v === 'number') r[key] = n * 1000 + ++x;
    else for (let e = 0; e < v.length; e++) v[e] = -(n * 1000 + ++x);
  }
  return s;
}

/** How many numbers a snapshot of the state holds. */
function snapshotSize(): number {
  let n = 0;
  for (const v of Object.values(createState(cfg))) n += typeof v === 'number' ? 1 : v.length;
  return n;
}

describe('Keyframes every 10 steps', () => {
  it('keeps only the steps that are multiples of the spacing, in order', () => {
    expect(KEYFRAME_STEPS).toBe(1000);
    expect(new Keyframes().everySteps).toBe(1000);
    const kf = new Keyframes(10);
    expect(kf.lastStep).toBe(-10);
    expect(kf.before(5)).toBe(-1);
    expect(kf.before(500)).toBe(-1);
    for (let i = 0; i <= 45; i++) kf.offer(i, stateFor(i));
    expect(kf.lastStep).toBe(40);
    const out = createState(cfg);
    kf.restore(30, out);
    expect(out).toStrictEqual(stateFor(30));
    expect(() => kf.restore(35, out)).toThrow('Keyframes: no snapshot at step 35');
    expect(() => kf.restore(50, out)).toThrow('Keyframes: no snapshot at step 50');
    expect(() => kf.restore(-10, out)).toThrow('Keyframes: no snapshot at step -10');
  });

  it('before: the last snapshot at or before a step, clamped to the first and the last', () => {
    const kf = new Keyframes(10);
    for (let i = 0; i <= 40; i += 10) kf.offer(i, stateFor(i));
    expect(kf.before(0)).toBe(0);
    expect(kf.before(9)).toBe(0);
    expect(kf.before(10)).toBe(10);
    expect(kf.before(29)).toBe(20);
    expect(kf.before(-7)).toBe(0);
    expect(kf.before(1e9)).toBe(40);
  });

  it('truncate keeps the snapshots up to the one at or before the cut', () => {
    const kf = new Keyframes(10);
    for (let i = 0; i <= 60; i += 10) kf.offer(i, stateFor(i));
    kf.truncate(35);
    expect(kf.lastStep).toBe(30);
    kf.truncate(30);
    expect(kf.lastStep).toBe(30);
    kf.truncate(-4);
    expect(kf.lastStep).toBe(0);
    kf.truncate(1000);
    expect(kf.lastStep).toBe(0);
  });

  it('an offer between two snapshot indices changes no snapshot', () => {
    // With a spacing that divides the snapshot's size, an index between two snapshots would
    // pack to a whole position inside the first.
    const size = snapshotSize();
    let every = 2;
    while (size % every !== 0) every++;
    expect(every).toBeLessThan(size);
    const kf = new Keyframes(every);
    kf.offer(0, stateFor(1));
    for (let i = 1; i < every; i++) kf.offer(i, stateFor(100 + i));
    kf.offer(every, stateFor(2));
    const out = createState(cfg);
    kf.restore(0, out);
    expect(out).toStrictEqual(stateFor(1));
    kf.restore(every, out);
    expect(out).toStrictEqual(stateFor(2));
  });
});

describe('Keyframes: offers that are not kept', () => {
  it('an offer past the next snapshot index is ignored: no check, no layout taken from it', () => {
    // Only an offer at the next index (or an earlier one) is kept; one further on must leave
    // the keyframes as they were, so its state is neither checked nor used for the layout.
    const kf = new Keyframes(10);
    const odd = Object.assign(createState(cfg), { label: 'x' }) as unknown as CarState;
    expect(() => kf.offer(20, odd)).not.toThrow();
    const extra = Object.assign(stateFor(9), { extraField: 5 }) as unknown as CarState;
    kf.offer(10, extra);
    expect(kf.lastStep).toBe(-10);
    kf.offer(0, stateFor(1));
    kf.offer(20, stateFor(3));
    expect(kf.lastStep).toBe(0);
    const out = createState(cfg);
    kf.restore(0, out);
    // The layout is the first kept state's: no `extraField` written back, every field restored.
    expect(out).toStrictEqual(stateFor(1));
    kf.offer(10, stateFor(2));
    kf.restore(10, out);
    expect(out).toStrictEqual(stateFor(2));
  });

  it('an offer at a negative step keeps nothing that restore can reach', () => {
    // Step −10 is a multiple of the spacing but before the start: there is no snapshot there,
    // before or after a snapshot at 0 is kept.
    const kf = new Keyframes(10);
    kf.offer(-10, stateFor(7));
    expect(kf.lastStep).toBe(-10);
    const out = createState(cfg);
    expect(() => kf.restore(-10, out)).toThrow('Keyframes: no snapshot at step -10');
    kf.offer(0, stateFor(1));
    kf.offer(-10, stateFor(8));
    expect(() => kf.restore(-10, out)).toThrow('Keyframes: no snapshot at step -10');
    expect(() => kf.restore(-640, out)).toThrow('Keyframes: no snapshot at step -640');
    kf.restore(0, out);
    expect(out).toStrictEqual(stateFor(1));
    expect(kf.before(-10)).toBe(0);
  });
});

describe('Keyframes: checks', () => {
  it('refuses a spacing below 1 or not whole', () => {
    for (const bad of [0, -3, 1.5, Number.NaN]) {
      expect(() => new Keyframes(bad)).toThrow(
        new RangeError(`Keyframes: everySteps is ${bad}; it must be an integer ≥ 1`),
      );
    }
    expect(new Keyframes(1).everySteps).toBe(1);
  });

  it('refuses a state with a field that is neither a number nor a Float64Array', () => {
    const kf = new Keyframes(1);
    const odd = Object.assign(createState(cfg), { label: 'x' }) as unknown as CarState;
    expect(() => kf.offer(0, odd)).toThrow(
      new TypeError('Keyframes: state field label is not a number or a Float64Array'),
    );
  });
});
