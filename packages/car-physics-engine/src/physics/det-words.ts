/**
 * The shared records of det-math.ts and det-reduce.ts: the words of a double (fdlibm's
 * EXTRACT_WORDS, INSERT_WORDS, SET_HIGH_WORD) and the in/out records through which the
 * deterministic functions pass their doubles, so that none crosses a call (det-math.ts explains
 * why).
 */
// ---------------------------------------------------------------------------------------------
// Words of a double (fdlibm's EXTRACT_WORDS / INSERT_WORDS / SET_HIGH_WORD)

/** Scratch double whose bytes `I32` views as two 32-bit words. */
export const F64 = new Float64Array(1);
export const I32 = new Int32Array(F64.buffer);
/** Index of the high (sign, exponent, top of the mantissa) word in `I32`: 1 on little-endian. */
// Stryker disable next-line ConditionalExpression: `true` gives 1, the little-endian answer, on every platform JS runs on today (the detection only matters on a big-endian one, which no test here can run on)
export const HI = new Uint8Array(Float64Array.of(1).buffer)[7] === 0x3f ? 1 : 0;
/** Index of the low word. */
export const LO = 1 - HI;

/**
 * Sets F64[0] to 2^n, for −1022 ≤ n ≤ 1023. k_rem_pio2's scalbn(z, n) is then z·F64[0], exact
 * for the normal results it needs there (|n| stays below about 500).
 */
export function pow2(n: number): void {
  I32[HI] = (n + 0x3ff) << 20;
  I32[LO] = 0;
}

/**
 * Arguments in, result out: [x] or [y, x] on the way in, the result in IO[0] on the way out
 * (see the module's comment on allocation).
 */
export const IO = new Float64Array(2);

/**
 * The two doubles of a reduced argument y[0] + y[1] = x − n·π/2 (fdlibm's y[]), written by the
 * reductions, read by `trig`.
 */
export const Y = new Float64Array(2);
