/**
 * The lap's pose trace case by case (src/sim/pose-trace.ts; issue 26, mutation testing):
 * wrapAngle at and around ±π, and PoseTrace's sampling on steps built by hand (which sample
 * times fall in a step, the lap's first sample before the step, the interpolation and the
 * heading the short way round, `untilS`, the 600 s cap counted to the sample), its growth, its
 * accessors and copyFrom. Times are chosen between sample times, so no count hangs on rounding.
 */
import { describe, expect, it } from 'vitest';
import { MAX_TRACE_S, PoseTrace, TRACE_DT_S, timedPose, wrapAngle } from '../../src/sim/pose-trace';

const P = (tS: number, xM: number, yM: number, headingRad: number, speedMps: number) => ({
  tS,
  xM,
  yM,
  headingRad,
  speedMps,
});
const samples = (t: PoseTrace) =>
  Array.from({ length: t.length }, (_, k) => [t.x(k), t.y(k), t.heading(k), t.speed(k)]);
const near = (got: number[][], want: number[][]) => {
  expect(got.length).toBe(want.length);
  got.forEach((row, k) => row.forEach((v, j) => expect(v).toBeCloseTo(want[k]![j]!, 12)));
};

describe('wrapAngle', () => {
  it('keeps (−π, π], maps −π to π and wraps whole turns away', () => {
    expect(wrapAngle(0)).toBe(0);
    expect(wrapAngle(1)).toBe(1);
    expect(wrapAngle(-1)).toBe(-1);
    expect(wrapAngle(Math.PI)).toBe(Math.PI);
    expect(wrapAngle(-Math.PI)).toBe(Math.PI);
    expect(wrapAngle(Math.PI + 0.5)).toBeCloseTo(-Math.PI + 0.5, 14);
    expect(wrapAngle(-Math.PI - 0.5)).toBeCloseTo(Math.PI - 0.5, 14);
    expect(wrapAngle(2 * Math.PI + 0.25)).toBeCloseTo(0.25, 14);
    expect(wrapAngle(-2 * Math.PI - 0.25)).toBeCloseTo(-0.25, 14);
    expect(wrapAngle(-3)).toBe(-3);
    expect(wrapAngle(3)).toBe(3);
  });
});

describe('timedPose', () => {
  it('is NaN in time and place, 0 in heading and speed', () => {
    expect(timedPose()).toEqual({
      tS: Number.NaN,
      xM: Number.NaN,
      yM: Number.NaN,
      headingRad: 0,
      speedMps: 0,
    });
  });
});

describe('PoseTrace: recording state', () => {
  it('records between begin and end (or clear); begin and clear forget, end keeps', () => {
    const t = new PoseTrace(16);
    expect([t.recording, t.truncated, t.length]).toEqual([false, false, 0]);
    t.add(P(0, 0, 0, 0, 0), P(0.035, 1, 0, 0, 0));
    expect(t.length).toBe(0);
    t.begin(0);
    expect(t.recording).toBe(true);
    t.add(P(0, 0, 0, 0, 0), P(0.035, 1, 0, 0, 0));
    expect(t.length).toBe(4);
    t.end();
    expect(t.recording).toBe(false);
    expect(t.length).toBe(4);
    t.add(P(0.035, 1, 0, 0, 0), P(0.075, 2, 0, 0, 0));
    expect(t.length).toBe(4);
    t.truncated = true;
    t.begin(5);
    expect([t.length, t.truncated, t.recording]).toEqual([0, false, true]);
    t.push(1, 2, 3, 4);
    t.truncated = true;
    t.clear();
    expect([t.length, t.truncated, t.recording]).toEqual([0, false, false]);
  });

  it('a step that does not go forward in time writes nothing', () => {
    const t = new PoseTrace(16);
    t.begin(0);
    t.add(P(0.02, 0, 0, 0, 0), P(0.02, 1, 0, 0, 0));
    t.add(P(0.03, 0, 0, 0, 0), P(0.02, 1, 0, 0, 0));
    t.add(P(0.02, 0, 0, 0, 0), P(Number.NaN, 1, 0, 0, 0));
    expect(t.length).toBe(0);
  });
});

describe('PoseTrace: sampling', () => {
  it('writes the samples of (a.tS, b.tS] and the lap’s first, interpolated by hand', () => {
    const t = new PoseTrace(16);
    t.begin(0);
    // From t = 0 to 0.025 s: x 0 → 2.5, y 10 → 5, heading 0 → 0.5, speed 4 → 9.
    t.add(P(0, 0, 10, 0, 4), P(0.025, 2.5, 5, 0.5, 9));
    near(samples(t), [
      [0, 10, 0, 4],
      [1, 8, 0.2, 6],
      [2, 6, 0.4, 8],
    ]);
    // The next step carries on at 0.03 and 0.04 (0.025 itself is no sample time).
    t.add(P(0.025, 2.5, 5, 0.5, 9), P(0.045, 4.5, 5, 0.5, 9));
    expect(t.length).toBe(5);
    expect(t.x(3)).toBeCloseTo(3, 12);
    expect(t.x(4)).toBeCloseTo(4, 12);
  });

  it('a lap begun before the step: its first sample is the step’s start, not extrapolated', () => {
    const t = new PoseTrace(16);
    t.begin(0.995);
    t.add(P(1, 3, 4, 1, 2), P(1.02, 5, 8, 1.2, 6));
    // Samples at 0.995 (before a: a itself), 1.005 and 1.015.
    near(samples(t), [
      [3, 4, 1, 2],
      [3.5, 5, 1.05, 3],
      [4.5, 7, 1.15, 5],
    ]);
  });

  it('takes the heading the short way round across ±π', () => {
    const t = new PoseTrace(16);
    t.begin(0);
    t.add(P(0, 0, 0, 3, 0), P(0.02, 0, 0, -3, 0));
    const dh = 2 * Math.PI - 6;
    expect(t.heading(0)).toBe(3);
    expect(t.heading(1)).toBeCloseTo(3 + dh / 2, 12);
    expect(t.heading(2)).toBeCloseTo(3 + dh, 12);
  });

  it('untilS stops the samples at the lap’s end; past b.tS it changes nothing', () => {
    const t = new PoseTrace(16);
    t.begin(0);
    t.add(P(0, 0, 0, 0, 0), P(0.055, 5.5, 0, 0, 0), 0.025);
    expect(t.length).toBe(3);
    const u = new PoseTrace(16);
    u.begin(0);
    u.add(P(0, 0, 0, 0, 0), P(0.055, 5.5, 0, 0, 0), 1);
    expect(u.length).toBe(6);
  });

  it(`stops at ${MAX_TRACE_S} s of lap: the sample at ${MAX_TRACE_S} s is the last, and says so`, () => {
    const t = new PoseTrace(16);
    t.begin(0);
    t.add(P(0, 0, 0, 0, 0), P(700, 7000, 0, 0, 0));
    expect(t.length).toBe(MAX_TRACE_S / TRACE_DT_S + 1);
    expect(t.truncated).toBe(true);
    expect(t.x(t.length - 1)).toBeCloseTo(6000, 6);
    const u = new PoseTrace(16);
    u.begin(0);
    u.add(P(0, 0, 0, 0, 0), P(599.995, 0, 0, 0, 0));
    expect(u.truncated).toBe(false);
  });
});

describe('PoseTrace: storage', () => {
  it('holds 16 samples at least, grows by doubling and keeps what it held', () => {
    const t = new PoseTrace(1);
    const data = () => (t as unknown as { data: Float64Array }).data.length;
    expect(data()).toBe(16 * 4);
    for (let k = 0; k < 16; k++) t.push(k, 2 * k, 3 * k, 4 * k);
    expect(data()).toBe(16 * 4);
    t.push(16, 32, 48, 64);
    expect(data()).toBe(32 * 4);
    expect(samples(t)).toEqual(Array.from({ length: 17 }, (_, k) => [k, 2 * k, 3 * k, 4 * k]));
    expect(new PoseTrace(100) as unknown as { data: Float64Array }).toHaveProperty(
      'data.length',
      400,
    );
  });

  it('copyFrom copies the samples and the truncation, grows when needed, and does not record', () => {
    const src = new PoseTrace(16);
    for (let k = 0; k < 40; k++) src.push(k, -k, k / 2, k * 3);
    src.truncated = true;
    const dst = new PoseTrace(16);
    dst.begin(0);
    dst.copyFrom(src);
    expect(samples(dst)).toEqual(samples(src));
    expect([dst.length, dst.truncated, dst.recording]).toEqual([40, true, false]);
    // Into a larger one: no shrink, the rest of it untouched.
    const big = new PoseTrace(64);
    for (let k = 0; k < 50; k++) big.push(9, 9, 9, 9);
    big.copyFrom(src);
    expect(big.length).toBe(40);
    expect(samples(big)).toEqual(samples(src));
    expect(big.x(45)).toBe(9);
    // Exactly full: copied without a new array.
    const exact = new PoseTrace(16);
    const sixteen = new PoseTrace(16);
    for (let k = 0; k < 16; k++) sixteen.push(k, k, k, k);
    const before = (exact as unknown as { data: Float64Array }).data;
    exact.copyFrom(sixteen);
    expect((exact as unknown as { data: Float64Array }).data).toBe(before);
    expect(exact.x(15)).toBe(15);
  });
});
