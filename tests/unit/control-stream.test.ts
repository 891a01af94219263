/**
 * The packed controls read back exactly: random control sequences (values on the page's
 * 1/65536 grid and arbitrary doubles, gear requests) written step by step come back bit for
 * bit from the cursor, read in order and at random steps, and after a cut and more steps.
 * A steering ramp on the grid packs into about two bytes a step.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  NO_GEAR_REQUEST,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';
import {
  CONTROL_GRID,
  ControlCursor,
  ControlStream,
  quantizeControl,
} from '../../src/sim/control-stream';

type Row = [number, number, number, number, number];

const value = fc.oneof(
  fc.integer({ min: -CONTROL_GRID, max: CONTROL_GRID }).map((q) => q / CONTROL_GRID),
  fc.double({ min: -1, max: 1, noNaN: true }),
  fc.constantFrom(0, 1, -1, 0.1),
);
const stepRow = fc.record({
  repeat: fc.integer({ min: 1, max: 40 }),
  mask: fc.integer({ min: 0, max: 15 }),
  v: fc.tuple(value, value, value, value),
  gear: fc.option(fc.integer({ min: -1, max: 6 }), { freq: 4 }),
});

/** Writes the rows into a stream as the recording does; returns the expected controls per step. */
type StepRow = typeof stepRow extends fc.Arbitrary<infer T> ? T : never;

function write(stream: ControlStream, rows: StepRow[], from: Row[]): Row[] {
  const out = from.slice();
  let cur: [number, number, number, number] = from.length
    ? [from.at(-1)![0], from.at(-1)![1], from.at(-1)![2], from.at(-1)![3]]
    : [0, 0, 0, 0];
  for (const r of rows) {
    for (let i = 0; i < r.repeat; i++) {
      const k = out.length;
      let mask = 0;
      if (i === 0) {
        for (let j = 0; j < 4; j++) {
          if (r.mask & (1 << j) && !Object.is(r.v[j], cur[j])) {
            cur[j] = r.v[j]!;
            mask |= 1 << j;
          }
        }
      }
      const gear = i === 0 && r.gear !== null ? r.gear : NO_GEAR_REQUEST;
      stream.append(k, mask, cur[0], cur[1], cur[2], cur[3], gear);
      out.push([cur[0], cur[1], cur[2], cur[3], gear]);
      cur = [...cur];
    }
  }
  return out;
}

function read(c: ControlCursor, k: number): Row {
  const o = neutralControls();
  c.controlsAt(k, o);
  return [o.throttle, o.brake, o.steer, o.handbrake, o.gearRequest ?? NO_GEAR_REQUEST];
}

describe('the packed controls', () => {
  it('read back bit for bit in order, at random steps and after a cut', () => {
    fc.assert(
      fc.property(
        fc.array(stepRow, { minLength: 1, maxLength: 60 }),
        fc.array(stepRow, { minLength: 1, maxLength: 20 }),
        fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 1, maxLength: 30 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (rows, more, seeks, cutAt) => {
          const s = new ControlStream();
          const expected = write(s, rows, []);
          const c = new ControlCursor(s);
          for (let k = 0; k < expected.length; k++) expect(read(c, k)).toEqual(expected[k]);
          for (const f of seeks) {
            const k = Math.floor(f * (expected.length - 1));
            expect(read(c, k)).toEqual(expected[k]);
          }
          // Cut at a step, then go on: the steps before the cut are as they were.
          const cut = Math.floor(cutAt * expected.length);
          s.truncateBefore(cut);
          const again = write(s, more, expected.slice(0, cut));
          const c2 = new ControlCursor(s);
          for (let k = 0; k < again.length; k++) expect(read(c2, k)).toEqual(again[k]);
        },
      ),
      { numRuns: 60, seed: 7 },
    );
  });

  it('packs a steering ramp on the grid into about two bytes a step', () => {
    const s = new ControlStream();
    const n = 100_000;
    const base = s.byteLength;
    for (let k = 0; k < n; k++) {
      // Lock to lock and back in 19 s, at most 65536/3000 ≈ 22 grid units a step, the throttle
      // held: each delta's varint (2·zigzag ≤ 88) is one byte.
      const steer = quantizeControl(Math.sin(k / 3000));
      s.append(k, k === 0 ? 15 : 4, 1, 0, steer, 0, NO_GEAR_REQUEST);
    }
    // One header byte and one varint byte per step; 4 × 9 bytes for the first record.
    expect(s.byteCount).toBeLessThanOrEqual(2 * n + 36);
    expect(s.byteLength - base).toBeLessThan(4 * n);
    const c = new ControlCursor(s);
    const o = neutralControls();
    c.controlsAt(54_321, o);
    expect(o.steer).toBe(quantizeControl(Math.sin(54_321 / 3000)));
    expect(o.throttle).toBe(1);
  });

  it('appendNext writes what append writes, with the values in next', () => {
    fc.assert(
      fc.property(fc.array(stepRow, { minLength: 1, maxLength: 30 }), (rows) => {
        const a = new ControlStream();
        write(a, rows, []);
        // The same records through next and appendNext.
        const b = new ControlStream();
        const viaNext = {
          append(k: number, mask: number, ...rest: number[]): void {
            for (let j = 0; j < 4; j++) b.next[j] = rest[j]!;
            b.appendNext(k, mask, rest[4]!);
          },
        };
        write(viaNext as unknown as ControlStream, rows, []);
        expect(b.recordCount).toBe(a.recordCount);
        expect(b.bytes.subarray(0, b.byteCount)).toEqual(a.bytes.subarray(0, a.byteCount));
      }),
      { numRuns: 100 },
    );
  });

  it('changedMask: the values in next that differ from the last record (all at first)', () => {
    const s = new ControlStream();
    expect(s.changedMask()).toBe(15);
    s.append(0, 15, 1, 0, 0.25, 0, NO_GEAR_REQUEST);
    s.next.set([1, 0, 0.25, 0]);
    expect(s.changedMask()).toBe(0);
    s.next.set([1, 0.5, -0.25, 0]);
    expect(s.changedMask()).toBe(2 | 4);
    s.next.set([0, 0, 0.25, 1]);
    expect(s.changedMask()).toBe(1 | 8);
  });

  it('refuses a record that is not after the last one', () => {
    const s = new ControlStream();
    s.append(5, 1, 0.5, 0, 0, 0, NO_GEAR_REQUEST);
    expect(() => s.append(5, 1, 0.25, 0, 0, 0, NO_GEAR_REQUEST)).toThrow(/step 5 is not after 5/);
  });
});
