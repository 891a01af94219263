/**
 * The number-theoretic facts that det-reduce.ts's equivalence marks rest on (issue 26,
 * tests/physics/equivalent-mutants.md), each computed here from π alone:
 *  - no double comes nearer than 2^−61.54 to a multiple of π/2 at any scale: for every 53-bit
 *    integer M and every shift s from −40 to 1100, M·2^s·(2/π) is at least 2^−61.54 from the
 *    nearest integer. So the Payne–Hanek product x·(2/π) never has 62 equal bits (all zeros,
 *    or all ones) in a row below its top chunk, in any window the reduction looks at (the marks
 *    need s from −32 to 998): such a run would put the fraction shifted to start there nearer an
 *    integer than that;
 *  - in no binade does x·(2/π)'s fraction come within 2^(q0−69) of a boundary of the
 *    reduction's first two chunks, 2^(q0−24) and 2^(q0−48) (or 1 minus them), where a carry
 *    from the chunks a recompute adds could change how many leading chunks are zero;
 *  - the reduction's own table of 2/π (det-reduce.ts TWO_OVER_PI) is those bits of 2/π.
 *
 * Method (Kahan and McDonald's, as in J.-M. Muller, "Elementary Functions", ch. 11): for one
 * real α, the least ||M·α|| over 1 ≤ M < 2^53 is ||q·α|| for the largest continued-fraction
 * denominator q of α below 2^53 (a best approximation: for M below the next denominator no M
 * does better). α = frac(2^s·2/π) comes from π by Machin's formula, to 1600 bits in BigInt,
 * nothing from the code under test. The search must find the published hardest double,
 * 6381956970095103·2^797 (x mod π/2 ≈ 4.687e−19), as its worst case.
 */
import { describe, expect, it } from 'vitest';
import { TWO_OVER_PI } from '../../packages/car-physics-engine/src/physics/det-reduce';
import { piFixed } from './machin';

const P = 1600n; // fraction bits of π and 2/π
const L = 256n; // fraction bits kept of each α

/** ⌊2/π·2^P⌋, from π by Machin's formula (./machin.ts). */
function twoOverPi(): bigint {
  return (1n << (2n * P + 1n)) / piFixed(P);
}

/** The largest continued-fraction denominator q < 2^53 of A/2^L, and ||q·A/2^L||·2^L. */
function bestBelow2p53(a: bigint): { q: bigint; dist: bigint } {
  const den0 = 1n << L;
  let num = a;
  let den = den0;
  // Convergents h/k of num/den, from h₋₁/k₋₁ = 1/0 and h₋₂/k₋₂ = 0/1.
  let h1 = 1n;
  let h2 = 0n;
  let k1 = 0n;
  let k2 = 1n;
  const limit = 1n << 53n;
  while (den !== 0n) {
    const t = num / den;
    const h = t * h1 + h2;
    const k = t * k1 + k2;
    if (k >= limit) break;
    [h2, h1, k2, k1] = [h1, h, k1, k];
    [num, den] = [den, num - t * den];
  }
  const d = k1 * a - h1 * den0;
  return { q: k1, dist: d < 0n ? -d : d };
}

/**
 * min over 0 ≤ x < n of (a·x + b) mod m, for n ≥ 1, in O(log m) steps (a Euclid-like
 * recursion). Between wraps the sequence moves by a step of one sign, so its least value is at
 * a run's first element (step a ≤ m/2: b, or (b − k·m) mod a after the k-th wrap) or at a run's
 * last (step −c, c = m − a < m/2: the last element, or (b + j·m) mod c before the j-th wrap):
 * the same problem with the modulus a or c, at most m/2.
 */
function minMod(n: bigint, m: bigint, a0: bigint, b0: bigint): bigint {
  const a = ((a0 % m) + m) % m;
  const b = ((b0 % m) + m) % m;
  if (a === 0n || n === 1n) return b;
  if (2n * a <= m) {
    const wraps = (a * (n - 1n) + b) / m;
    if (wraps === 0n) return b;
    const r = minMod(wraps, a, -m, b - m);
    return r < b ? r : b;
  }
  const c = m - a;
  const last = (((b - c * (n - 1n)) % m) + m) % m;
  const t = c * n - 1n - b; // the j-th run ends at x = ⌊(b + j·m)/c⌋ ≤ n − 1 while j·m ≤ t
  if (t < 0n) return last;
  const r = minMod(t / m + 1n, c, m, b);
  return r < last ? r : last;
}

/** fdlibm's q0 for a double in [2^E, 2^(E+1)): e0 = E − 23, jv = ⌊(e0 − 3)/24⌋ (≥ 0). */
function q0Of(e: number): number {
  const e0 = e - 23;
  const jv = Math.max(0, Math.trunc((e0 - 3) / 24));
  return e0 - 24 * (jv + 1);
}

/** log2 of a positive BigInt over 2^L, to about 1e−12. */
function log2Over(v: bigint): number {
  const bits = v.toString(2).length;
  const top = Number(v >> BigInt(Math.max(0, bits - 53)));
  return Math.log2(top) + Math.max(0, bits - 53) - Number(L);
}

describe('det-reduce: how near a double comes to a multiple of π/2', () => {
  it('M·2^s·2/π stays 2^−61.54 from an integer for every 53-bit M and s in −40…1100', () => {
    const t = twoOverPi();
    const mask = (1n << L) - 1n;
    let worst = { log2: 0, s: 0, q: 0n };
    for (let s = -40; s <= 1100; s++) {
      // frac(2^s·2/π) to L bits: 2/π·2^P shifted down by P − s − L.
      const a = (t >> (P - BigInt(s) - L)) & mask;
      const { q, dist } = bestBelow2p53(a);
      const lg = log2Over(dist);
      if (lg < worst.log2) worst = { log2: lg, s, q };
    }
    // Muller's table: 6381956970095103·2^797 is the double nearest a multiple of π/2.
    expect(worst.s).toBe(797);
    expect(worst.q).toBe(6381956970095103n);
    // ||M·α|| = (x mod π/2)·2/π ≈ 4.687e−19·0.6366 ≈ 2^−61.54.
    expect(worst.log2).toBeGreaterThan(-61.6);
    expect(worst.log2).toBeLessThan(-61.5);
  });

  it('minMod is the least of (a·x + b) mod m, by brute force on 5,000 small cases', () => {
    let seed = 20261224;
    const rnd = (k: number): bigint => {
      seed = (seed * 1103515245 + 12345) % 2147483648;
      return BigInt(seed % k);
    };
    for (let i = 0; i < 5000; i++) {
      const m = 1n + rnd(400);
      const a = rnd(Number(m));
      const b = rnd(Number(m));
      const n = 1n + rnd(600);
      let best = m;
      for (let x = 0n; x < n; x++) {
        const v = (a * x + b) % m;
        if (v < best) best = v;
      }
      expect(minMod(n, m, a, b), `n ${n}, m ${m}, a ${a}, b ${b}`).toBe(best);
    }
  });

  it('no double’s x·2/π lies within 2^(q0−69) of a chunk boundary 2^(q0−24), 2^(q0−48)', () => {
    // For each binade [2^E, 2^(E+1)) of the large path, M = 2^52 + x: frac(M·α) with
    // α = frac(2^(E−52)·2/π) at L bits (M·2^−L of error, under 2^−200), and each window
    // [β − h, β + h] is hit iff min over x of (A·x + B − (β − h)) mod 2^L ≤ 2h.
    const t = twoOverPi();
    const m = 1n << L;
    const mask = m - 1n;
    const window = (e: number, beta: bigint, h: bigint): boolean => {
      const a = (t >> (P - BigInt(e - 52) - L)) & mask;
      const b = ((1n << 52n) * a - (beta - h)) & mask;
      return minMod(1n << 52n, m, a, b) <= 2n * h;
    };
    // The search finds what is there: the hardest double's fraction, 2^−61.54 from 0.
    expect(window(849, m, m >> 61n)).toBe(true);
    expect(window(849, m, m >> 62n)).toBe(false);
    const hits: string[] = [];
    for (let e = 20; e <= 1023; e++) {
      const q0 = q0Of(e);
      const h = 1n << (L - BigInt(69 - q0));
      for (const p of [24, 48]) {
        const edge = 1n << (L - BigInt(p - q0));
        if (window(e, edge, h)) hits.push(`E ${e} at 2^(q0 − ${p})`);
        if (window(e, m - edge, h)) hits.push(`E ${e} at 1 − 2^(q0 − ${p})`);
      }
    }
    expect(hits).toEqual([]);
  });

  it('det-reduce’s 66 chunks of 2/π are 2/π’s first 1,584 bits after the point', () => {
    const t = twoOverPi();
    const bits = 24n * BigInt(TWO_OVER_PI.length);
    let table = 0n;
    for (const c of TWO_OVER_PI) table = (table << 24n) | BigInt(c);
    // 2/π < 1: its bits after the point are 2/π·2^P's top bits.
    expect(TWO_OVER_PI.length).toBe(66);
    expect(table).toBe(t >> (P - bits));
  });
});
