/**
 * π in exact integer arithmetic, for the tests that check the argument reduction against an
 * exact one (det-math-mutation.test.ts, rem-pio2-bound.test.ts): Machin's formula
 * π = 16·atan(1/5) − 4·atan(1/239), each arctangent by its series in BigInt with 32 guard bits.
 * Nothing here comes from the code under test.
 */

/** atan(1/k)·2^bits, to within a few units, by its series. */
function arctanInv(k: bigint, bits: bigint): bigint {
  let term = (1n << bits) / k;
  let sum = term;
  const k2 = k * k;
  for (let n = 1n; term !== 0n; n++) {
    term /= k2;
    sum += (n & 1n ? -term : term) / (2n * n + 1n);
  }
  return sum;
}

/** π·2^p, to within a unit (p ≥ 0 bits after the point). */
export function piFixed(p: bigint): bigint {
  const bits = p + 32n;
  return (16n * arctanInv(5n, bits) - 4n * arctanInv(239n, bits)) >> 32n;
}
