/**
 * packages/car-physics-engine/src/physics/snapshot.ts on hand-built states (issue 26, mutation
 * testing; see docs/tests.md#mutation-testing): the format written out here by hand (version 1,
 * then 27 scalars and 11 arrays, 70 numbers: the order is the stored format, so a snapshot a
 * user saved stays readable), a state with a distinct number in every field written and read
 * back into another, and each of readSnapshot's refusals with its path and message, leaving the
 * state as it was. The module's lists are made while it loads, so one test loads it afresh
 * (stryker-js #6144).
 */
import { describe, expect, it, vi } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  SNAPSHOT_FIELDS,
  SNAPSHOT_LENGTH,
  SNAPSHOT_VERSION,
  readSnapshot,
  snapshotScalar,
  writeSnapshot,
} from '../../packages/car-physics-engine/src/physics/snapshot';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { ValidationError } from '../../packages/car-physics-engine/src/physics/validate';

const SCALARS = [
  'timeS',
  'xM',
  'yM',
  'headingRad',
  'vLongMps',
  'vLatMps',
  'yawRateRadps',
  'gear',
  'shiftHoldS',
  'accelLongMps2',
  'accelLatMps2',
  'engineOmegaRadps',
  'clutchShiftS',
  'clutchSlipRpm',
  'absActive',
  'tcsActive',
  'escActive',
  'engineRpm',
  'steerAngleRad',
  'throttle',
  'brake',
  'handbrake',
  'slipAngleFrontRad',
  'slipAngleRearRad',
  'driveForceN',
  'dragForceN',
  'rollingForceN',
];
const ARRAYS: [string, number][] = [
  ['wheelOmegaRadps', 4],
  ['relaxedSlipRatio', 4],
  ['relaxedSlipTan', 2],
  ['wheelGrip', 4],
  ['wheelLoadN', 4],
  ['slipRatio', 4],
  ['tyreForceLongN', 4],
  ['tyreForceLatN', 4],
  ['gripDemand', 4],
  ['brakeTorqueNm', 4],
  ['driveTorqueNm', 4],
];

const fresh = (): CarState => createState(compileConfig(presetParams('corvette')));

/** A state with a distinct number in every field (the gear a whole one), and its snapshot by hand. */
function distinct(): { s: CarState; snap: number[] } {
  const s = fresh();
  const r = s as unknown as Record<string, number | Float64Array>;
  const snap = [1];
  SCALARS.forEach((k, j) => {
    const v = k === 'gear' ? 4 : 100.5 + j;
    r[k] = v;
    snap.push(v);
  });
  ARRAYS.forEach(([k, n], j) => {
    const a = r[k] as Float64Array;
    for (let q = 0; q < n; q++) {
      a[q] = -(j * 10 + q + 0.25);
      snap.push(a[q]!);
    }
  });
  return { s, snap };
}

function caught(f: () => unknown): ValidationError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(ValidationError);
    return e as ValidationError;
  }
  throw new Error('expected a ValidationError');
}

describe('the format', () => {
  it('version 1, 70 numbers, every field named once in order', () => {
    expect(SNAPSHOT_VERSION).toBe(1);
    expect(SNAPSHOT_LENGTH).toBe(70);
    expect(SNAPSHOT_FIELDS).toEqual([...SCALARS, ...ARRAYS.map(([k]) => k)]);
  });

  it('the module loaded afresh has the same lists', async () => {
    vi.resetModules();
    const m = await import('../../packages/car-physics-engine/src/physics/snapshot');
    expect(m.SNAPSHOT_LENGTH).toBe(70);
    expect(m.SNAPSHOT_FIELDS).toEqual([...SCALARS, ...ARRAYS.map(([k]) => k)]);
    const { s, snap } = distinct();
    expect([...m.writeSnapshot(s)]).toEqual(snap);
    const t = fresh();
    m.readSnapshot(snap, t);
    expect([...m.writeSnapshot(t)]).toEqual(snap);
    expect(m.snapshotScalar(snap, 'gear')).toBe(4);
  });

  it('every state field is in it', () => {
    const s = fresh();
    expect([...SNAPSHOT_FIELDS].sort()).toEqual(Object.keys(s).sort());
  });
});

describe('writeSnapshot', () => {
  it('writes the version, the scalars and the arrays in order', () => {
    const { s, snap } = distinct();
    const out = writeSnapshot(s);
    expect(out).toBeInstanceOf(Float64Array);
    expect(out.length).toBe(70);
    expect([...out]).toEqual(snap);
  });

  it('into a given array, longer ones too, and returns it', () => {
    const { s, snap } = distinct();
    const exact = new Float64Array(70);
    expect(writeSnapshot(s, exact)).toBe(exact);
    expect([...exact]).toEqual(snap);
    const longer = new Float64Array(72).fill(-7);
    writeSnapshot(s, longer);
    expect([...longer.subarray(0, 70)]).toEqual(snap);
    expect([...longer.subarray(70)]).toEqual([-7, -7]);
  });

  it('refuses a short array', () => {
    const { s } = distinct();
    expect(() => writeSnapshot(s, new Float64Array(69))).toThrow(RangeError);
    expect(() => writeSnapshot(s, new Float64Array(69))).toThrow(
      'snapshot: the array holds 69 numbers; it needs 70',
    );
  });
});

describe('snapshotScalar', () => {
  it('reads a scalar at 1 + its place in the list', () => {
    const { snap } = distinct();
    expect(snapshotScalar(snap, 'timeS')).toBe(100.5);
    expect(snapshotScalar(snap, 'gear')).toBe(4);
    expect(snapshotScalar(snap, 'rollingForceN')).toBe(100.5 + 26);
  });
});

describe('readSnapshot', () => {
  it('a round trip gives every field back', () => {
    const { s, snap } = distinct();
    const t = fresh();
    readSnapshot(snap, t);
    const a = s as unknown as Record<string, unknown>;
    const b = t as unknown as Record<string, unknown>;
    for (const k of SCALARS) expect(b[k], k).toBe(a[k]);
    for (const [k] of ARRAYS)
      expect([...(b[k] as Float64Array)], k).toEqual([...(a[k] as Float64Array)]);
    // From a Float64Array too, written by writeSnapshot.
    const u = fresh();
    readSnapshot(writeSnapshot(s), u);
    expect([...writeSnapshot(u)]).toEqual(snap);
  });

  it('keeps the arrays of the state it writes into', () => {
    const { snap } = distinct();
    const t = fresh();
    const w = t.wheelOmegaRadps;
    readSnapshot(snap, t);
    expect(t.wheelOmegaRadps).toBe(w);
  });

  /** Reads `bad` into a fresh state and checks the error and that the state did not change. */
  function refused(bad: number[], path?: string): ValidationError {
    const t = fresh();
    const before = [...writeSnapshot(t)];
    const e = caught(() => readSnapshot(bad, t, path));
    expect([...writeSnapshot(t)]).toEqual(before);
    return e;
  }

  it('refuses another length', () => {
    const { snap } = distinct();
    const short = refused(snap.slice(0, 69));
    expect(short.path).toBe('snapshot');
    expect(short.message).toBe('snapshot: 69 numbers; a snapshot of format 1 has 70');
    const long = refused([...snap, 0], 'initial.snapshot');
    expect(long.path).toBe('initial.snapshot');
    expect(long.message).toBe('initial.snapshot: 71 numbers; a snapshot of format 1 has 70');
  });

  it('refuses another version', () => {
    const { snap } = distinct();
    snap[0] = 2;
    const e = refused(snap);
    expect(e.path).toBe('snapshot[0]');
    expect(e.message).toBe('snapshot[0]: format version 2 is not allowed; expected 1');
  });

  it('refuses a number that is not finite, first to last', () => {
    for (const [i, v] of [
      [1, NaN],
      [35, Infinity],
      [69, -Infinity],
    ] as const) {
      const { snap } = distinct();
      snap[i] = v;
      const e = refused(snap, 'p');
      expect(e.path).toBe(`p[${i}]`);
      expect(e.message).toBe(`p[${i}]: ${String(v)} is not a finite number`);
    }
  });

  it('refuses what is not a number', () => {
    const { snap } = distinct();
    const bad = [...snap] as unknown[];
    bad[5] = '3';
    const e = refused(bad as number[]);
    expect(e.path).toBe('snapshot[5]');
    expect(e.message).toBe('snapshot[5]: 3 is not a finite number');
  });

  it('refuses a gear that is not a whole number', () => {
    const { snap } = distinct();
    snap[8] = 2.5; // 1 + the gear's place, 7
    const e = refused(snap);
    expect(e.path).toBe('snapshot');
    expect(e.message).toBe('snapshot: the gear 2.5 is not a whole number');
  });
});
