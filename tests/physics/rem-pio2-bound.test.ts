/**
 * The number-theoretic fact that det-reduce.ts's equivalence marks rest on (issue 26,
 * tests/physics/equivalent-mutants.md): no double comes nearer than 2^−61.5 to a multiple of
 * π/2 at any scale, that is, for every 53-bit integer M and every shift s from −40 to 1100,
 * M·2^s·(2/π) is at least 2^−61.5 from the nearest integer. So the Payne–Hanek product x·(2/π)
 * can never have 62 or more equal bits (all zeros, or all ones) in a row below its top chunk,
 * in any window the reduction looks at: such a run would make the fraction that is shifted to
 * start there nearer an integer than that.
 *
 * Method (Kahan and McDonald's, as in J.-M. Muller, "Elementary Functions", ch. 11): for one
 * real α, the least ||M·α|| over 1 ≤ M < 2^53 is ||q·α|| for the largest continued-fraction
 * denominator q of α below 2^53 (a best approximation: for M below the next denominator no M
 * does better). α = frac(2^s·2/π) comes from π by Machin's formula, to 1600 bits in BigInt,
 * nothing from the code under test. The search must find the published hardest double,
 * 6381956970095103·2^797 (x mod π/2 ≈ 4.687e−19), as its worst case.
 */
import { describe, expect, it } from 'vitest';

const P = 1600n; // fraction bits of π and 2/π
const L = 256n; // fraction bits kept of each α

/** atan(1/k)·2^(P + 32), by its series. */
function arctanInv(k: bigint): bigint {
  const one = 1n << (P + 32n);
  let term = one / k;
  const k2 = k * k;
  let sum = 0n;
  for (let n = 1n; term !== 0n; n += 2n) {
    sum += (n & 2n) === 0n ? term / n : -(term / n);
    term /= k2;
  }
  return sum;
}

/** ⌊2/π·2^P⌋, from π = 16·atan(1/5) − 4·atan(1/239) (Machin). */
function twoOverPi(): bigint {
  const pi = (16n * arctanInv(5n) - 4n * arctanInv(239n)) >> 32n; // π·2^P
  return (1n << (2n * P + 1n)) / pi;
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

/** log2 of a positive BigInt over 2^L, to about 1e−12. */
function log2Over(v: bigint): number {
  const bits = v.toString(2).length;
  const top = Number(v >> BigInt(Math.max(0, bits - 53)));
  return Math.log2(top) + Math.max(0, bits - 53) - Number(L);
}

describe('det-reduce: how near a double comes to a multiple of π/2', () => {
  it('M·2^s·2/π stays 2^−61.5 from an integer for every 53-bit M and s in −40…1100', () => {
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
});
