/**
 * The lab's numerical helpers (src/lab/fit.ts; issue 26, mutation testing) against closed
 * forms: polynomials fitted through their own exact points come back, a least-squares line
 * through symmetric noise is the line through the means, crossings and interpolation by hand,
 * the series recorder's thinning counted out, the rounding to six digits.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  SERIES_MAX_COLUMNS,
  SeriesRecorder,
  crossing,
  finiteOrNull,
  lerp,
  lineFit,
  polyFit,
  round,
  stepsPer,
} from '../../src/lab/fit';

describe('polyFit', () => {
  it('recovers a cubic from exact points, with x far from ±1 (the scaling undone)', () => {
    // y = 2 − 3x + 0.5x² + 0.01x³ on x = 10 … 60.
    const xs = [10, 20, 30, 40, 50, 60];
    const ys = xs.map((x) => 2 - 3 * x + 0.5 * x * x + 0.01 * x * x * x);
    const c = polyFit(xs, ys, 3);
    expect(c).toHaveLength(4);
    expect(c[0]).toBeCloseTo(2, 6);
    expect(c[1]).toBeCloseTo(-3, 8);
    expect(c[2]).toBeCloseTo(0.5, 9);
    expect(c[3]).toBeCloseTo(0.01, 11);
  });

  it('recovers a quadratic on negative abscissae (the scale is the largest |x|)', () => {
    const xs = [-8, -6, -5, -3, -1, 0.5];
    const ys = xs.map((x) => -1 + 0.25 * x - 2 * x * x);
    const [c0, c1, c2] = polyFit(xs, ys, 2);
    expect(c0).toBeCloseTo(-1, 9);
    expect(c1).toBeCloseTo(0.25, 9);
    expect(c2).toBeCloseTo(-2, 9);
  });

  it('needs the pivoting: a quadratic whose first normal equation is not the largest', () => {
    // Points where Σu² > n in the second column's pivot search: x = ±1 mostly.
    const xs = [-1, -1, 1, 1, 0.1];
    const ys = xs.map((x) => 3 + 2 * x + x * x);
    const [c0, c1, c2] = polyFit(xs, ys, 2);
    expect(c0).toBeCloseTo(3, 9);
    expect(c1).toBeCloseTo(2, 9);
    expect(c2).toBeCloseTo(1, 9);
  });

  it('is the least-squares line: through the means, with the covariance’s slope', () => {
    // y = 1 + 2x with residuals +1, −1, −1, +1 (orthogonal to 1 and to x − mean).
    const xs = [0, 1, 2, 3];
    const ys = [2, 2, 4, 8];
    // Slope Σ(x−x̄)(y−ȳ)/Σ(x−x̄)² = (−1.5·−2 − 0.5·−2 + 0.5·0 + 1.5·4)/5 = 10/5 = 2;
    // intercept ȳ − 2·x̄ = 4 − 3 = 1.
    const { slope, intercept } = lineFit(xs, ys);
    expect(slope).toBeCloseTo(2, 12);
    expect(intercept).toBeCloseTo(1, 12);
  });

  it('scales x by its largest |x|: quadratics on x of order 1e-100 and 1e100', () => {
    // y = 1 + 2t − 0.5t² with t = x/s, so c_k = b_k/s^k. Unscaled, the normal equations hold
    // Σx⁴ ≈ 1e-398 (which underflows to 0) or ≈ 1e402 (which overflows to ∞), so only a fit
    // that divides x by a scale of order s can recover the coefficients.
    const t = [1, 2, 3, 4, 5];
    const ys = t.map((k) => 1 + 2 * k - 0.5 * k * k);
    for (const s of [1e-100, 1e100]) {
      const c = polyFit(
        t.map((k) => k * s),
        ys,
        2,
      );
      expect(c).toHaveLength(3);
      expect(c[0]).toBeCloseTo(1, 9);
      expect(c[1]! * s).toBeCloseTo(2, 9);
      expect(c[2]! * s * s).toBeCloseTo(-0.5, 9);
    }
  });

  it('fits a line on abscissae symmetric about 0 (Σx = 0: the pivot is the count)', () => {
    // Σx = 0, so the normal equations are diagonal: intercept = ȳ = 15/5 = 3,
    // slope = Σxy/Σx² = (−2 − 0 + 0 + 3 + 14)/10 = 1.5. The first column holds (5, 0): a
    // pivot search that picked the 0 would divide by it.
    const { slope, intercept } = lineFit([-2, -1, 0, 1, 2], [1, 0, 4, 3, 7]);
    expect(slope).toBeCloseTo(1.5, 12);
    expect(intercept).toBeCloseTo(3, 12);
    // A quadratic on the same points: Σx = Σx³ = 0, so c1 = Σxy/Σx² again, and c0, c2 solve
    // 5c0 + 10c2 = Σy = 15, 10c0 + 34c2 = Σx²y = 4 + 0 + 0 + 3 + 28 = 35: c2 = 5/14,
    // c0 = 3 − 2c2 = 16/7.
    const [c0, c1, c2] = polyFit([-2, -1, 0, 1, 2], [1, 0, 4, 3, 7], 2);
    expect(c0).toBeCloseTo(16 / 7, 12);
    expect(c1).toBeCloseTo(1.5, 12);
    expect(c2).toBeCloseTo(5 / 14, 12);
  });

  it('is the textbook least-squares line on any data (property)', () => {
    // slope = Σ(x−x̄)(y−ȳ)/Σ(x−x̄)², intercept = ȳ − slope·x̄, on small integers (exact sums).
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -99, max: 99 })), {
          minLength: 2,
          maxLength: 12,
        }),
        (pts) => {
          const xs = pts.map((p) => p[0]);
          const ys = pts.map((p) => p[1]);
          const m = xs.length;
          const mx = xs.reduce((a, b) => a + b, 0) / m;
          const my = ys.reduce((a, b) => a + b, 0) / m;
          let sxx = 0;
          let sxy = 0;
          for (let i = 0; i < m; i++) {
            sxx += (xs[i]! - mx) ** 2;
            sxy += (xs[i]! - mx) * (ys[i]! - my);
          }
          fc.pre(sxx > 1e-9);
          const { slope, intercept } = lineFit(xs, ys);
          const b = sxy / sxx;
          expect(slope).toBeCloseTo(b, 6);
          expect(intercept).toBeCloseTo(my - b * mx, 5);
        },
      ),
    );
  });

  it('fits a constant with all abscissae 0 (no scaling by zero)', () => {
    const c = polyFit([0, 0, 0], [4, 5, 6], 0);
    expect(c).toEqual([5]);
  });

  it('refuses fewer points than coefficients', () => {
    expect(() => polyFit([1, 2], [1, 2], 2)).toThrow('polyFit: 2 points for degree 2');
    expect(polyFit([1, 2, 3], [1, 4, 9], 2).map((v) => Math.round(v * 1e9) / 1e9 + 0)).toEqual([
      0, 0, 1,
    ]);
  });
});

describe('crossing and lerp', () => {
  it('gives the fraction where a rising series first reaches the level', () => {
    expect(crossing(1, 5, 2)).toBe(0.25);
    expect(crossing(1, 5, 5)).toBe(1);
    // Already at the level before: no crossing here; below at both ends, or falling: none.
    expect(crossing(2, 5, 2)).toBeUndefined();
    expect(crossing(1, 1.5, 2)).toBeUndefined();
    expect(crossing(5, 1, 2)).toBeUndefined();
  });

  it('interpolates linearly', () => {
    expect(lerp(10, 20, 0.25)).toBe(12.5);
    expect(lerp(10, 20, 0)).toBe(10);
    expect(lerp(-4, 4, 1)).toBe(4);
  });
});

describe('SeriesRecorder', () => {
  it('keeps the first of every `every` samples and the last one', () => {
    const r = new SeriesRecorder(['t', 'v'], 3);
    for (let i = 0; i < 8; i++) r.add(i, 10 * i);
    // Kept: 0, 3, 6, then the last (7) by done().
    expect(r.done()).toEqual({ t: [0, 3, 6, 7], v: [0, 30, 60, 70] });
    // done() again adds nothing.
    expect(r.done()).toEqual({ t: [0, 3, 6, 7], v: [0, 30, 60, 70] });
  });

  it('adds no duplicate when the last sample was kept', () => {
    const r = new SeriesRecorder(['t', 'v'], 3);
    for (let i = 0; i < 7; i++) r.add(i, 5 - i);
    expect(r.done()).toEqual({ t: [0, 3, 6], v: [5, 2, -1] });
  });

  it('has empty columns when nothing was offered', () => {
    expect(new SeriesRecorder(['t', 'v'], 3).done()).toEqual({ t: [], v: [] });
  });

  it('keeps every sample with every = 1', () => {
    const r = new SeriesRecorder(['a'], 1);
    r.add(1, 99);
    r.add(2, 99);
    expect(r.done()).toEqual({ a: [1, 2] });
  });

  it('keeps up to six columns in the order of the names, ignoring values beyond them', () => {
    expect(SERIES_MAX_COLUMNS).toBe(6);
    const r = new SeriesRecorder(['a', 'b', 'c', 'd', 'e', 'f'], 1);
    r.add(1, 2, 3, 4, 5, 6);
    expect(r.done()).toEqual({ a: [1], b: [2], c: [3], d: [4], e: [5], f: [6] });
    for (let n = 1; n <= 5; n++) {
      const names = ['a', 'b', 'c', 'd', 'e'].slice(0, n);
      const s = new SeriesRecorder(names, 1);
      s.add(1, 2, 3, 4, 5, 6);
      expect(s.done()).toEqual(Object.fromEntries(names.map((k, i) => [k, [i + 1]])));
    }
    expect(() => new SeriesRecorder(['a', 'b', 'c', 'd', 'e', 'f', 'g'], 1)).toThrow(
      'SeriesRecorder: 7 columns, at most 6',
    );
  });

  it('rounds what it keeps to six significant digits', () => {
    const r = new SeriesRecorder(['x', 'y'], 1);
    r.add(1 / 3, 123456789);
    expect(r.done()).toEqual({ x: [0.333333], y: [123457000] });
  });
});

describe('round, finiteOrNull, stepsPer', () => {
  it('rounds to six significant digits, leaving 0 and non-finite values', () => {
    expect(round(Math.PI)).toBe(3.14159);
    expect(round(-2 / 3)).toBe(-0.666667);
    expect(round(1e-7 / 3)).toBe(3.33333e-8);
    expect(round(0)).toBe(0);
    expect(Object.is(round(-0), -0)).toBe(true);
    expect(round(Number.POSITIVE_INFINITY)).toBe(Number.POSITIVE_INFINITY);
    expect(round(Number.NaN)).toBeNaN();
  });

  it('maps non-finite numbers and undefined to null', () => {
    expect(finiteOrNull(2.5)).toBe(2.5);
    expect(finiteOrNull(0)).toBe(0);
    expect(finiteOrNull(undefined)).toBeNull();
    expect(finiteOrNull(Number.NaN)).toBeNull();
    expect(finiteOrNull(Number.NEGATIVE_INFINITY)).toBeNull();
  });

  it('counts the steps of a time, at least one', () => {
    expect(stepsPer(0.05, 0.001)).toBe(50);
    expect(stepsPer(0.0104, 0.001)).toBe(10);
    expect(stepsPer(0.0106, 0.001)).toBe(11);
    expect(stepsPer(0.0001, 0.001)).toBe(1);
    expect(stepsPer(0, 0.001)).toBe(1);
  });
});
