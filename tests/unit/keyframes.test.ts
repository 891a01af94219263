/**
 * Keyframes: every snapshot restores the state it was offered, bit for bit, across the blocks
 * it is kept in (64 snapshots to an array); an earlier index offered again is overwritten in
 * place and the later ones stay; truncate and clear forget; a number field the keyframes do
 * not name is kept too (read by its computed name).
 */
import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import {
  DEFAULT_PRESET,
  presetParams,
} from '../../packages/car-physics-engine/src/physics/presets';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { Keyframes } from '../../src/sim/keyframes';

const cfg = compileConfig(presetParams(DEFAULT_PRESET));

/** A state whose every number (fields and array elements) is distinct and depends on `n`. */
function stateFor(n: number, base: CarState = createState(cfg)): CarState {
  const s = structuredClone(base);
  const r = s as unknown as Record<string, number | Float64Array>;
  let x = 0;
  for (const key of Object.keys(r)) {
    const v = r[key]!;
    if (typeof v === 'number') r[key] = n * 1000 + ++x + 1 / 3;
    else for (let e = 0; e < v.length; e++) v[e] = -(n * 1000 + ++x) - 1 / 7;
  }
  return s;
}

describe('keyframes', () => {
  it('restores every snapshot bit for bit, across blocks', () => {
    const kf = new Keyframes(10);
    const n = 200; // > 3 blocks of 64
    for (let i = 0; i <= n * 10; i++) kf.offer(i, stateFor(i % 10 === 0 ? i / 10 : -1));
    expect(kf.lastStep).toBe(n * 10);
    const out = createState(cfg);
    for (const i of [0, 1, 63, 64, 65, 127, 128, 199, 200]) {
      kf.restore(i * 10, out);
      expect(out).toStrictEqual(stateFor(i));
    }
    expect(() => kf.restore(5, out)).toThrow(/no snapshot at step 5/);
    expect(() => kf.restore((n + 1) * 10, out)).toThrow(/no snapshot/);
  });

  it('overwrites an earlier snapshot in place, keeps the later ones; truncate forgets', () => {
    const kf = new Keyframes(1);
    for (let i = 0; i < 100; i++) kf.offer(i, stateFor(i));
    kf.offer(70, stateFor(7000));
    // Past the last kept + 1: not kept.
    kf.offer(101, stateFor(101));
    expect(kf.lastStep).toBe(99);
    const out = createState(cfg);
    kf.restore(70, out);
    expect(out).toStrictEqual(stateFor(7000));
    kf.restore(99, out);
    expect(out).toStrictEqual(stateFor(99));
    kf.truncate(64);
    expect(kf.lastStep).toBe(64);
    expect(kf.before(80)).toBe(64);
    // Offered again from there on, into the block kept.
    kf.offer(65, stateFor(6500));
    kf.restore(65, out);
    expect(out).toStrictEqual(stateFor(6500));
    kf.clear();
    expect(kf.before(10)).toBe(-1);
    expect(() => kf.restore(0, out)).toThrow(/no snapshot/);
  });

  it('keeps a number field it does not name', () => {
    const base = Object.assign(createState(cfg), { laterFieldS: 0 });
    const kf = new Keyframes(1);
    kf.offer(0, stateFor(1, base));
    const out = Object.assign(createState(cfg), { laterFieldS: 0 });
    kf.restore(0, out);
    expect(out).toStrictEqual(stateFor(1, base));
  });
});
