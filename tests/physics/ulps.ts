/**
 * Stepping along the doubles, for the tests that put an input exactly on a threshold or next
 * to it (det-math's reductions near k·π/2, the Magic Formula's caps, the lab's tie searches).
 */
const F = new Float64Array(1);
const B = new BigInt64Array(F.buffer);

/** The double `k` ulps above x (k < 0: below), stepping through ±0 like the number line. */
export function ulpStep(x: number, k: number): number {
  F[0] = x;
  let i = B[0]!;
  i = i < 0n ? -(i & 0x7fffffffffffffffn) : i; // ordered integer
  i += BigInt(k);
  B[0] = i < 0n ? -i | -0x8000000000000000n : i;
  return F[0]!;
}
