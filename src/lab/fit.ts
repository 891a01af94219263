/**
 * Small numerical helpers of the lab: least-squares fits, crossings, smoothing and the
 * thinning of series for output. Pure; they allocate freely (once per run).
 */

/**
 * Least-squares polynomial fit y ≈ Σ c_k·x^k, k = 0…degree, by the normal equations (solved by
 * Gaussian elimination with partial pivoting; x is scaled to ±1 first so that they stay well
 * conditioned). Returns the coefficients c_0…c_degree in the units of y per x^k.
 */
export function polyFit(xs: readonly number[], ys: readonly number[], degree: number): number[] {
  const n = degree + 1;
  if (xs.length < n) throw new Error(`polyFit: ${xs.length} points for degree ${degree}`);
  let scale = 0;
  for (const x of xs) scale = Math.max(scale, Math.abs(x));
  // Stryker disable next-line ConditionalExpression: scale stays 0 (`false`) only when every x is ±0 (a NaN x makes it NaN, an empty list needs degree −1 and reads nothing): degree 0 never reads u = 0/0, and for degree ≥ 1 the normal equations are singular both ways, every coefficient NaN (a zero pivot, or NaN powers); `true` (x unscaled) is killed by the fits on x of order 1e±100.
  if (scale === 0) scale = 1;
  const a: number[][] = Array.from({ length: n }, () => new Array<number>(n + 1).fill(0));
  for (let i = 0; i < xs.length; i++) {
    const u = xs[i]! / scale;
    const pw: number[] = [1];
    // Stryker disable next-line EqualityOperator: `k <= 2n` pushes one more power, u^(2n), which nothing reads (the sums read pw[0] … pw[2n − 2]); `k >= 2n` is killed.
    for (let k = 1; k < 2 * n; k++) pw.push(pw[k - 1]! * u);
    for (let r = 0; r < n; r++) {
      for (let c = 0; c < n; c++) a[r]![c]! += pw[r + c]!;
      a[r]![n]! += pw[r]! * ys[i]!;
    }
  }
  for (let col = 0; col < n; col++) {
    let piv = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(a[r]![col]!) > Math.abs(a[piv]![col]!)) piv = r;
    [a[col], a[piv]] = [a[piv]!, a[col]!];
    for (let r = 0; r < n; r++) {
      if (r === col) continue;
      const f = a[r]![col]! / a[col]![col]!;
      for (let c = col; c <= n; c++) a[r]![c]! -= f * a[col]![c]!;
    }
  }
  // scale^k by repeated multiplication: ** is approximated differently by each engine.
  const out: number[] = [];
  let power = 1;
  for (let k = 0; k < n; k++) {
    out.push(a[k]![n]! / a[k]![k]! / power);
    power *= scale;
  }
  return out;
}

/** Slope and intercept of the least-squares line y ≈ slope·x + intercept. */
export function lineFit(
  xs: readonly number[],
  ys: readonly number[],
): { slope: number; intercept: number } {
  const [intercept, slope] = polyFit(xs, ys, 1);
  return { slope: slope!, intercept: intercept! };
}

/**
 * Where a sampled quantity first reaches `level` between two samples: the fraction f in [0, 1]
 * of the way from the previous sample (value `prev`) to the current one (`cur`), by linear
 * interpolation; undefined when it does not cross there.
 */
export function crossing(prev: number, cur: number, level: number): number | undefined {
  if (prev < level && cur >= level) return (level - prev) / (cur - prev);
  return undefined;
}

/** Linear interpolation a + f·(b − a). */
export function lerp(a: number, b: number, f: number): number {
  return a + f * (b - a);
}

/** Keeps one sample every `every` (and the last), so that series stay small in the output. */
export class SeriesRecorder {
  readonly columns: Record<string, number[]> = {};
  private count = 0;
  private readonly cols: number[][];
  /** The last sample offered and not kept (every step offers one: no array per call). */
  private readonly last: Float64Array;
  private hasLast = false;

  /**
   * `names` are the columns (at most SERIES_MAX_COLUMNS), the first the abscissa; every
   * `every`-th `add` is kept.
   */
  constructor(
    names: readonly string[],
    private readonly every: number,
  ) {
    if (names.length > SERIES_MAX_COLUMNS) {
      throw new Error(`SeriesRecorder: ${names.length} columns, at most ${SERIES_MAX_COLUMNS}`);
    }
    for (const n of names) this.columns[n] = [];
    this.cols = names.map((n) => this.columns[n]!);
    this.last = new Float64Array(names.length);
  }

  /**
   * Offers one sample, the values in the order of the names (those beyond the columns are
   * ignored). Allocates only when it keeps the sample.
   */
  add(v0: number, v1: number, v2 = 0, v3 = 0, v4 = 0, v5 = 0): void {
    const l = this.last;
    const n = l.length;
    l[0] = v0;
    // Stryker disable ConditionalExpression,EqualityOperator: l is a Float64Array of n elements; the extra write of `true` (n ≤ k) or `>=` (n = k) is at index k ≥ n, out of range, which a typed array ignores (no element, no throw); `false` and `<=` are killed.
    if (n > 1) l[1] = v1;
    if (n > 2) l[2] = v2;
    if (n > 3) l[3] = v3;
    if (n > 4) l[4] = v4;
    if (n > 5) l[5] = v5;
    // Stryker restore ConditionalExpression,EqualityOperator
    // Stryker disable next-line UpdateOperator: `count--` gives −k % every for the k-th call, which is −0 exactly when k % every is 0, and −0 === 0: the same samples are kept (the count stays far inside ±2^53).
    if (this.count++ % this.every === 0) {
      this.pushLast();
      this.hasLast = false;
    } else {
      this.hasLast = true;
    }
  }

  /** The columns, with the last offered sample appended if it was not kept. */
  done(): Record<string, number[]> {
    if (this.hasLast) this.pushLast();
    this.hasLast = false;
    return this.columns;
  }

  private pushLast(): void {
    for (let i = 0; i < this.cols.length; i++) this.cols[i]!.push(round(this.last[i]!));
  }
}

/** The most columns a SeriesRecorder keeps. */
export const SERIES_MAX_COLUMNS = 6;

/** Rounds to 6 significant digits (series only; results keep full precision). */
export function round(x: number): number {
  if (!Number.isFinite(x) || x === 0) return x;
  return Number(x.toPrecision(6));
}

/** The value, or null when it is not a finite number (JSON has no NaN). */
export function finiteOrNull(x: number | undefined): number | null {
  // Stryker disable next-line ConditionalExpression: `x !== undefined` → `true` leaves Number.isFinite(undefined), which is false, so undefined still gives null; the whole test's `true` and `false` are killed.
  return x !== undefined && Number.isFinite(x) ? x : null;
}

/** Steps per `seconds` at `dt` (at least 1). */
export function stepsPer(seconds: number, dt: number): number {
  return Math.max(1, Math.round(seconds / dt));
}
