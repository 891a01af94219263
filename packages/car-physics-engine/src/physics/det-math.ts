/**
 * Deterministic transcendental functions: `atan`, `atan2`, `sin` and `cos` in plain IEEE 754
 * arithmetic, so that the physics step gives bit-identical results in every JS engine and on
 * every CPU (issue 21).
 *
 * Why: ECMAScript leaves `Math.sin`, `Math.cos`, `Math.atan`, `Math.atan2` (and `**`,
 * `Math.pow`, `Math.exp`, `Math.log`, ...) "implementation-approximated": engines may use
 * different libraries, a C library may take a different code path on another CPU, and a
 * compiler may fuse multiply-adds where the CPU has them. Even V8 changes: after Node 20's V8
 * 11.3 it moved `Math.sin` and `Math.cos` from its fdlibm port to LLVM's libc
 * (v8/src/base/ieee754.cc). Only + − × ÷ and `Math.sqrt` are exactly rounded everywhere. Box2D
 * v3.1 and Rapier's enhanced determinism solve this the same way, with their own software
 * functions.
 *
 * Source: a port of fdlibm 5.3 (Sun Microsystems' freely distributable libm, "Developed at
 * SunSoft ... Permission to use, copy, modify, and distribute this software is freely granted,
 * provided that this notice is preserved"): s_atan.c, e_atan2.c, s_sin.c, s_cos.c, k_sin.c,
 * k_cos.c, e_rem_pio2.c and k_rem_pio2.c, as V8 adapted them in v8/src/base/ieee754.cc (which
 * Node 20 on x86-64 runs for `Math.*`, so these functions agree with it bit for bit). The
 * algorithms, the branch thresholds and every coefficient are fdlibm's (the hexadecimal words in
 * the comments are fdlibm's intended bit patterns); the code is written anew in TypeScript.
 * Accuracy is fdlibm's: an error below 1 ulp (fdlibm: "nearly rounded").
 *
 * Rules this file keeps, for determinism and for the step's budget:
 *  - only + − × ÷, comparisons, integer bit operations, `Math.abs` and `Math.floor` (exact
 *    operations); no library transcendental and no reliance on fused multiply-add (JS has none);
 *  - the high and low 32-bit words of a double (fdlibm's GET_HIGH_WORD and friends) are read and
 *    written in line through one module-level Float64Array and an Int32Array view of the same
 *    bytes. The word order is detected once at load (every platform JS runs on today is
 *    little-endian; the detection only keeps a big-endian one correct);
 *  - no allocation per call. A double passed to or returned from a call that V8 does not inline
 *    is boxed on the heap, and V8 may leave even a tiny function uninlined (at a call site that
 *    was rare when it optimized the caller), so no double crosses a call inside this module: the
 *    exported functions are small wrappers that write their arguments into the module-level
 *    `IO` array, call the implementation, and read the result back from `IO`; the
 *    implementations pass doubles to one another through `IO` and `Y` and return only small
 *    integers (Smis) or nothing. Whether an implementation is inlined or called is left to
 *    TurboFan: either way nothing is allocated. Only the wrapper's own argument and result are
 *    boxed if the caller does not inline the wrapper (or is not optimized), as for any function
 *    taking and returning a double.
 *
 * @module
 */

import * as words from './det-words';
import * as reduce from './det-reduce';

// Imports bound once to module constants (see step.ts).
const { F64, I32, HI, IO, Y } = words;
const { remPio2 } = reduce;

// ---------------------------------------------------------------------------------------------
// sin, cos (s_sin.c, s_cos.c with k_sin.c, k_cos.c)

/**
 * sin x (q = 0) or cos x (q = 1) of x = IO[0], into IO[0]; or both (q = 2): sin x into IO[0]
 * and cos x into IO[1], from one argument reduction (each bit for bit what q = 0 and q = 1
 * give). s_sin.c and s_cos.c share their structure: with n from the reduction (0 for
 * |x| ≲ π/4), sin x is ±sin y or ±cos y of the reduced y by n mod 4 (0: sin y, 1: cos y,
 * 2: −sin y, 3: −cos y), and cos x takes n + 1. The kernels k_sin.c and k_cos.c are written out
 * here, so that no double crosses a call.
 *
 * fdlibm's coefficients are written in place, with their names and bit patterns in the
 * comments, and the polynomials are evaluated in fdlibm's order, one Horner step a line.
 */
function trig(q: number): void {
  let x = IO[0]!;
  F64[0] = x;
  let ix = I32[HI]! & 0x7fffffff; // the high word of |x|
  let y = 0; // the tail of the reduced argument
  let iy = 0; // k_sin.c's iy: whether there is a tail
  let n = 0;
  if (ix > 0x3fe921fb) {
    // |x| ≳ π/4: reduce (below, the kernels alone)
    if (ix >= 0x7ff00000) {
      IO[0] = x - x; // Inf or NaN: NaN
      IO[1] = x - x;
      return;
    }
    n = remPio2();
    x = Y[0]!;
    y = Y[1]!;
    iy = 1;
    F64[0] = x;
    ix = I32[HI]! & 0x7fffffff;
  }
  const z = x * x;
  // Which kernels: sin y where n + q is even, cos y where it is odd; both for q = 2.
  // Stryker disable next-line ArithmeticOperator: n − q has the parity of n + q, and only the parity is used
  const odd = (n + q) & 1;
  let ks = 0;
  let kc = 0;
  // Stryker disable next-line ConditionalExpression: computing the sine kernel where it is not used changes nothing: ks is read only where n + q is even or q = 2
  if (q === 2 || odd === 0) {
    // __kernel_sin(x, y, iy): sin(x + y) for |x| ≲ π/4. sin(x)/x − (1 + S1·x² + … + S6·x¹²)
    // is within 2^−58 on [0, π/4]; sin(x + y) ≈ sin x + (1 − x²/2)·y.
    if (ix < 0x3e400000) {
      ks = x; // |x| < 2^−27: sin x = x (keeps −0)
    } else {
      const v = z * x;
      let p = 1.58969099521155010221e-10; // S6: 0x3DE5D93A, 0x5ACFD57C
      p = -2.50507602534068634195e-8 + z * p; // S5: 0xBE5AE5E6, 0x8A2B9CEB
      p = 2.75573137070700676789e-6 + z * p; // S4: 0x3EC71DE3, 0x57B1FE7D
      p = -1.98412698298579493134e-4 + z * p; // S3: 0xBF2A01A0, 0x19C161D5
      p = 8.33333333332248946124e-3 + z * p; // S2: 0x3F811111, 0x1110F8A6
      const s1 = -1.66666666666666324348e-1; // S1: 0xBFC55555, 0x55555549
      ks = iy === 0 ? x + v * (s1 + z * p) : x - (z * (0.5 * y - v * p) - y - v * s1);
    }
  }
  // Stryker disable next-line ConditionalExpression: computing the cosine kernel where it is not used changes nothing: kc is read only where n + q is odd or q = 2
  if (q === 2 || odd === 1) {
    // Stryker disable next-line ConditionalExpression,EqualityOperator: below 2^−27·(1 + 2^−20) the polynomial rounds to 1 as well (x²/2 < 2^−54 and x·y smaller); checked on 40,000 arguments there and reduced ones
    if (ix < 0x3e400000) {
      kc = 1; // __kernel_cos, |x| < 2^−27: cos x = 1
    } else {
      // __kernel_cos(x, y): cos(x + y) for |x| ≲ π/4. cos(x) − (1 − x²/2 + C1·x⁴ + … + C6·x¹⁴)
      // is within 2^−58 on [0, π/4]; cos(x + y) ≈ cos x − x·y.
      let p = -1.13596475577881948265e-11; // C6: 0xBDA8FAE9, 0xBE8838D4
      p = 2.0875723212981748279e-9 + z * p; // C5: 0x3E21EE9E, 0xBDB4B1C4
      p = -2.75573143513906633035e-7 + z * p; // C4: 0xBE927E4F, 0x809C52AD
      p = 2.48015872894767294178e-5 + z * p; // C3: 0x3EFA01A0, 0x19CB1590
      p = -1.38888888888741095749e-3 + z * p; // C2: 0xBF56C16C, 0x16C15177
      p = z * (4.16666666666666019037e-2 + z * p); // C1: 0x3FA55555, 0x5555554C
      if (ix < 0x3fd33333) {
        kc = 1 - (0.5 * z - (z * p - x * y)); // |x| < 0.3
      } else {
        // Subtract qx ≈ |x|/4 (exactly) from both parts for accuracy: 0.28125 above
        // |x| = 0.78125, else |x|/4 with the low word cleared (INSERT_WORDS(qx, ix − 0x00200000,
        // 0)), which is |x|/4 truncated to 20 bits after its leading one: |x|/4 is in
        // [0.075, 0.2], so that is a multiple of 2^−24 below 1/8 and of 2^−23 above. Computed
        // exactly with a power-of-two scale and Math.floor instead of through the words, whose
        // two 32-bit stores and 64-bit load stall the CPU's store forwarding.
        let qx = 0.28125;
        if (ix <= 0x3fe90000) {
          // Stryker disable next-line EqualityOperator: x ≠ 0 here (|x| ≥ 0.3), so x ≤ 0 and x < 0 agree
          const v = (x < 0 ? -x : x) * 0.25;
          // Stryker disable next-line ConditionalExpression,EqualityOperator: either scale gives an exact qx (a multiple of 2^−24 or 2^−23), and 1 − qx and 0.5·z − qx (Sterbenz: their ratio 2|x| is in [0.6, 1.57]) are exact either way; the same bits on 600,000 arguments
          qx = v < 0.125 ? Math.floor(v * 16777216) / 16777216 : Math.floor(v * 8388608) / 8388608;
        }
        const iz = 0.5 * z - qx;
        const a = 1 - qx;
        kc = a - (iz - (z * p - x * y));
      }
    }
  }
  if (q === 2) {
    IO[0] = n & 2 ? -((n & 1) === 0 ? ks : kc) : (n & 1) === 0 ? ks : kc;
    const m = n + 1;
    IO[1] = m & 2 ? -((m & 1) === 0 ? ks : kc) : (m & 1) === 0 ? ks : kc;
  } else {
    const m = n + q;
    const r = odd === 0 ? ks : kc;
    IO[0] = m & 2 ? -r : r;
  }
}

// ---------------------------------------------------------------------------------------------
// atan, atan2 (s_atan.c, e_atan2.c)

/** s_atan.c's atanhi[3] + atanlo[3] (which rounds to atanhi[3]): atan x for |x| ≥ 2^66. */
// Stryker disable next-line ArithmeticOperator: atanhi[3] − atanlo[3] rounds to atanhi[3] as the sum does (atanlo[3] = 6.1e-17 is below half an ulp of π/2, 1.1e-16)
const ATAN_INF = 1.570796326794896558 + 6.12323399573676603587e-17; // 0x3FF921FB, 0x54442D18

/**
 * fdlibm's s_atan.c for x = IO[0], into IO[0]. Its coefficients are written in place, with
 * fdlibm's names and bit patterns in the comments (as in `trig`).
 */
function atanIO(): void {
  const x = IO[0]!;
  F64[0] = x;
  const hx = I32[HI]!; // the high word of x (fdlibm's GET_HIGH_WORD)
  const ix = hx & 0x7fffffff;
  // Stryker disable next-line EqualityOperator: at |x| of 2^−27’s high word the polynomial gives x as well: x³/3 is below a quarter of an ulp of x; checked on 40,000 arguments
  if (ix < 0x3e400000) return; // |x| < 2^−27: atan x = x, already in IO[0] (keeps −0)
  let t = x; // the reduced argument
  let hi = 0; // atan c = hi + lo for the c that x was reduced against (none: 0)
  let lo = 0;
  if (ix >= 0x3fdc0000) {
    // |x| ≥ 7/16
    // Stryker disable next-line EqualityOperator: hx = 0 (x below 2^−1022) has returned at the 2^−27 test
    const a = hx < 0 ? -x : x; // |x|
    if (ix < 0x3fe60000) {
      // 7/16 ≤ |x| < 11/16: c = 1/2
      hi = 4.63647609000806093515e-1; // atanhi[0]: 0x3FDDAC67, 0x0561BB4F
      lo = 2.26987774529616870924e-17; // atanlo[0]: 0x3C7A2B7F, 0x222F65E2
      t = (2 * a - 1) / (2 + a);
    } else if (ix < 0x3ff30000) {
      // 11/16 ≤ |x| < 19/16: c = 1
      hi = 7.85398163397448278999e-1; // atanhi[1]: 0x3FE921FB, 0x54442D18
      lo = 3.06161699786838301793e-17; // atanlo[1]: 0x3C81A626, 0x33145C07
      t = (a - 1) / (a + 1);
    } else if (ix < 0x40038000) {
      // 19/16 ≤ |x| < 39/16: c = 3/2
      hi = 9.82793723247329054082e-1; // atanhi[2]: 0x3FEF730B, 0xD281F69B
      lo = 1.39033110312309984516e-17; // atanlo[2]: 0x3C700788, 0x7AF0CBBD
      t = (a - 1.5) / (1 + 1.5 * a);
    } else if (
      // Stryker disable next-line ConditionalExpression,EqualityOperator: for |x| ≥ 2^66, ±∞ and NaN the c = ∞ reduction gives hi + lo − 1/|x|, which rounds to ATAN_INF (lo + 1/|x| < half an ulp), with the sign of x, and NaN for NaN: the same values (checked on 40,000 arguments there)
      ix < 0x44100000
    ) {
      // 39/16 ≤ |x| < 2^66: c = ∞
      hi = 1.570796326794896558; // atanhi[3]: 0x3FF921FB, 0x54442D18
      lo = 6.12323399573676603587e-17; // atanlo[3]: 0x3C91A626, 0x33145C07
      t = -1 / a;
    } else {
      // |x| ≥ 2^66, ±Infinity or NaN
      // Stryker disable next-line ArithmeticOperator,EqualityOperator: x is NaN where x + x is taken, so x − x is NaN too; hx = 0 is impossible here (|x| ≥ 2^66)
      IO[0] = x !== x ? x + x : hx > 0 ? ATAN_INF : -ATAN_INF;
      return;
    }
  }
  // atan t = t − t·(s1 + s2): the sum of aT[i]·t^(2i+2), i = 0…10, split into odd and even
  // polynomials in w = t⁴.
  const z = t * t;
  const w = z * z;
  let s1 = 1.62858201153657823623e-2; // aT[10]: 0x3F90AD3A, 0xE322DA11
  s1 = 4.97687799461593236017e-2 + w * s1; // aT[8]: 0x3FA97B4B, 0x24760DEB
  s1 = 6.66107313738753120669e-2 + w * s1; // aT[6]: 0x3FB10D66, 0xA0D03D51
  s1 = 9.09088713343650656196e-2 + w * s1; // aT[4]: 0x3FB745CD, 0xC54C206E
  s1 = 1.42857142725034663711e-1 + w * s1; // aT[2]: 0x3FC24924, 0x920083FF
  s1 = z * (3.33333333333329318027e-1 + w * s1); // aT[0]: 0x3FD55555, 0x5555550D
  let s2 = -3.6531572744216915527e-2; // aT[9]: 0xBFA2B444, 0x2C6A6C2F
  s2 = -5.83357013379057348645e-2 + w * s2; // aT[7]: 0xBFADDE2D, 0x52DEFD9A
  s2 = -7.69187620504482999495e-2 + w * s2; // aT[5]: 0xBFB3B0F2, 0xAF749A6D
  s2 = -1.1111110405462355788e-1 + w * s2; // aT[3]: 0xBFBC71C6, 0xFE231671
  s2 = w * (-1.99999999998764832476e-1 + w * s2); // aT[1]: 0xBFC99999, 0x9998EBC4
  if (hi === 0) {
    IO[0] = t - t * (s1 + s2);
  } else {
    const r = hi - (t * (s1 + s2) - lo - t);
    // Stryker disable next-line EqualityOperator: hx ≠ 0 here (|x| ≥ 7/16)
    IO[0] = hx < 0 ? -r : r;
  }
}

// e_atan2.c. fdlibm adds tiny = 1e-300 to the special values (π + tiny, π/2 + tiny, ...) to
// raise the inexact flag; the sums round to the constants themselves, which are returned here.
const PI_O_4 = 7.85398163397448279e-1; // 0x3FE921FB, 0x54442D18
const PI_O_2 = 1.570796326794896558; // 0x3FF921FB, 0x54442D18
const PI = 3.141592653589793116; // 0x400921FB, 0x54442D18
// fdlibm writes pi_lo as 1.2246467991473531772E-16, which ESLint's no-loss-of-precision rejects
// (it is not the double's own 20 digits); this is the same double, shortest form.
const PI_LO = 1.2246467991473532e-16; // 0x3CA1A626, 0x33145C07

/** fdlibm's e_atan2.c for y = IO[0], x = IO[1], into IO[0]. */
function atan2IO(): void {
  const y = IO[0]!;
  const x = IO[1]!;
  if (x !== x || y !== y) {
    // Stryker disable next-line ArithmeticOperator: x or y is NaN here, so x − y is NaN too
    IO[0] = x + y; // x or y is NaN
    return;
  }
  // Stryker disable next-line ConditionalExpression,BlockStatement: atan2(y, 1) by the general path is atan(|y/1|) with the sign of y, and atan is odd to the bit; ±0, ±∞ and |y| > 2^60 give atan’s own ±0, ±π/2 (the same bits on 100,000 arguments)
  if (x === 1) {
    atanIO(); // atan y: y is in IO[0]
    return;
  }
  F64[0] = x;
  const hx = I32[HI]!; // the high word of x (fdlibm's GET_HIGH_WORD)
  F64[0] = y;
  const hy = I32[HI]!;
  const ix = hx & 0x7fffffff;
  const iy = hy & 0x7fffffff;
  const m = ((hy >> 31) & 1) | ((hx >> 30) & 2); // 2·sign(x) + sign(y)
  let z: number; // the result for y > 0; its sign is y's
  if (y === 0) {
    z = m & 2 ? PI : 0; // ±0, or ±π when x < 0 or x = −0
  } else if (x === 0) {
    z = PI_O_2;
  } else if (ix === 0x7ff00000) {
    // x = ±∞: ±π/4 and ±3π/4 for y = ±∞, ±0 and ±π for finite y
    if (iy === 0x7ff00000) z = m & 2 ? 3 * PI_O_4 : PI_O_4;
    else z = m & 2 ? PI : 0;
  } else if (iy === 0x7ff00000) {
    z = PI_O_2; // y = ±∞
  } else {
    const k = (iy - ix) >> 20; // the difference of the exponents
    if (k > 60) {
      // Stryker disable next-line ArithmeticOperator: π/2 − π_lo/2 rounds to π/2 as π/2 + π_lo/2 does (6.1e-17 is below half an ulp, 1.1e-16)
      z = PI_O_2 + 0.5 * PI_LO; // |y/x| > 2^60
    } else {
      // Stryker disable next-line ConditionalExpression,EqualityOperator: for |y/x| < 2^−59 the general path gives π − (|y/x| − π_lo), which rounds to π as the shortcut’s z = 0 does (0 < π_lo − |y/x| < half an ulp of π); hx = 0 with k < −60 is impossible
      if (hx < 0 && k < -60) {
        z = 0; // 0 > |y|/x > −2^−60
      } else {
        IO[0] = Math.abs(y / x); // safe to do y/x
        atanIO();
        z = IO[0]!;
      }
      if (m & 2) z = PI - (z - PI_LO); // x < 0; fdlibm's (z − pi_lo) − π for y < 0 is −this
    }
  }
  IO[0] = m & 1 ? -z : z;
}

// ---------------------------------------------------------------------------------------------
// The exported functions

/**
 * sin x, computed in plain IEEE 754 arithmetic so that it is the same in every engine and on
 * every CPU (ECMAScript leaves `Math.sin` implementation-approximated).
 *
 * fdlibm's s_sin.c with k_sin.c, k_cos.c, e_rem_pio2.c and k_rem_pio2.c (algorithm and
 * coefficients are fdlibm's): for |x| ≤ π/4 the degree-13 kernel polynomial alone; otherwise
 * x is reduced to y = x − n·π/2 (Cody–Waite with 33-bit pieces of π/2 up to 2^19·π/2,
 * Payne–Hanek with 1584 bits of 2/π beyond) and the kernel for n mod 4 applied. Error below
 * 1 ulp; bit-identical to V8's `Math.sin` (its port of the same code) on x86-64.
 *
 * Special cases as fdlibm: sin(±0) = ±0, sin(x) = x for |x| < 2^−27 (subnormals included),
 * sin(±Infinity) = NaN, sin(NaN) = NaN. Allocates nothing.
 */
export function sin(x: number): number {
  IO[0] = x;
  trig(0);
  return IO[0]!;
}

/**
 * cos x, computed in plain IEEE 754 arithmetic so that it is the same in every engine and on
 * every CPU (ECMAScript leaves `Math.cos` implementation-approximated).
 *
 * fdlibm's s_cos.c with k_cos.c, k_sin.c, e_rem_pio2.c and k_rem_pio2.c (algorithm and
 * coefficients are fdlibm's): for |x| ≤ π/4 the degree-14 kernel polynomial alone; otherwise
 * x is reduced to y = x − n·π/2 (Cody–Waite up to 2^19·π/2, Payne–Hanek beyond) and the kernel
 * for n mod 4 applied. Error below 1 ulp; bit-identical to V8's `Math.cos` on x86-64.
 *
 * Special cases as fdlibm: cos(±0) = 1, cos(x) = 1 for |x| < 2^−27, cos(±Infinity) = NaN,
 * cos(NaN) = NaN. Allocates nothing.
 */
export function cos(x: number): number {
  IO[0] = x;
  trig(1);
  return IO[0]!;
}

/**
 * atan x (radians, in [−π/2, π/2]), computed in plain IEEE 754 arithmetic so that it is the
 * same in every engine and on every CPU (ECMAScript leaves `Math.atan`
 * implementation-approximated).
 *
 * fdlibm's s_atan.c (algorithm and coefficients are fdlibm's): |x| is reduced to one of
 * [0, 7/16], and t relative to 1/2, 1, 3/2 or ∞ (atan x = atan c + atan((x − c)/(1 + c·x))),
 * then an odd polynomial of degree 23 is added to the hi + lo parts of atan c. Error below
 * 1 ulp; bit-identical to V8's `Math.atan` (its port of the same code) on x86-64.
 *
 * Special cases as fdlibm: atan(±0) = ±0, atan(x) = x for |x| < 2^−27 (subnormals included),
 * atan(±Infinity) = ±π/2 (also for |x| ≥ 2^66), atan(NaN) = NaN. Allocates nothing.
 */
export function atan(x: number): number {
  IO[0] = x;
  atanIO();
  return IO[0]!;
}

/**
 * atan2(y, x): the angle of the point (x, y) from the positive x axis, in [−π, π], computed in
 * plain IEEE 754 arithmetic so that it is the same in every engine and on every CPU (ECMAScript
 * leaves `Math.atan2` implementation-approximated).
 *
 * fdlibm's e_atan2.c (algorithm and constants are fdlibm's): atan(|y/x|) by {@link atan},
 * placed in its quadrant with π and π's tail (π − (z − π_lo)); |y/x| > 2^60 gives ±π/2 and
 * x < 0 with |y/x| < 2^−60 gives ±π directly. Error below 1 ulp, as fdlibm's;
 * bit-identical to V8's `Math.atan2` (its port of the same code) on x86-64.
 *
 * Special cases, fdlibm's table (and ECMAScript's): NaN in either gives NaN; atan2(±0, +0 or
 * x > 0) = ±0; atan2(±0, −0 or x < 0) = ±π; atan2(y ≠ 0, ±0) = ±π/2; atan2(finite ±y, +∞) =
 * ±0; atan2(finite ±y, −∞) = ±π; atan2(±∞, +∞) = ±π/4; atan2(±∞, −∞) = ±3π/4; atan2(±∞,
 * finite x) = ±π/2. Allocates nothing.
 */
export function atan2(y: number, x: number): number {
  IO[0] = y;
  IO[1] = x;
  atan2IO();
  return IO[0]!;
}

// ---------------------------------------------------------------------------------------------
// The same functions through a record, for the physics step

/**
 * The in/out record of {@link sinIO}, {@link cosIO}, {@link atanIO} and {@link atan2IO}: the
 * argument (or y, x for atan2) in [0] (and [1]), the result out in [0]. The step calls these
 * rather than the functions above: a double passed to or returned from a call that V8 does not
 * inline is boxed on the heap, and a stage's call sites can lose their inlining when the stage
 * is reoptimised for another car (seen: 25 B a step in `npm run bench`), whereas a call that
 * passes nothing allocates nothing, inlined or not.
 */
export const DET_IO = IO;

/** DET_IO[0] = sin(DET_IO[0]) ({@link sin}). */
export function sinIO(): void {
  trig(0);
}

/** DET_IO[0] = cos(DET_IO[0]) ({@link cos}). */
export function cosIO(): void {
  trig(1);
}

/**
 * DET_IO[0] = sin x and DET_IO[1] = cos x of x = DET_IO[0], from one argument reduction: bit
 * for bit what {@link sinIO} and {@link cosIO} give, for about the cost of one of them.
 */
export function sinCosIO(): void {
  trig(2);
}

export { atanIO, atan2IO };

/** 2^600 and 2^−600, exactly (a decimal literal parses to the nearest double, which is it). */
const TWO_600 = 4.149515568880993e180;
const TWO_M600 = 2.409919865102884e-181;

/**
 * The length √(x² + y²) of the vector (x, y), from + × and `Math.sqrt` alone, so that it is the
 * same in every engine (`Math.hypot` is implementation-approximated, and engines differ in how
 * they avoid overflow). Scaled by the larger magnitude's power of two when x² + y² would
 * overflow or lose precision to underflow; exact scaling by a power of two keeps the result
 * within 1 ulp of the true length (the rounding of two products, a sum and the root).
 * ±Infinity in either gives +Infinity, else NaN in either gives NaN (as `Math.hypot`).
 */
export function hypot(x: number, y: number): number {
  // Stryker disable next-line EqualityOperator: −0 and +0 have the same square
  const ax = x < 0 ? -x : x;
  // Stryker disable next-line EqualityOperator: −0 and +0 have the same square
  const ay = y < 0 ? -y : y;
  if (ax === Infinity || ay === Infinity) return Infinity;
  // Stryker disable next-line ConditionalExpression,LogicalOperator: with a NaN (and no ∞) the general path returns NaN too: comparisons with NaN are false and the root of a NaN sum is NaN
  if (ax !== ax || ay !== ay) return NaN;
  // Stryker disable next-line EqualityOperator: at ax = ay either is the larger
  const big = ax > ay ? ax : ay;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: at big = 1e150 scaling by 2^600 is exact and every term that can move the sum stays normal, so both give the same; big = 0 scaled gives 0 too (1e-150 is killed by a test)
  if (big > 1e150 || (big < 1e-150 && big > 0)) {
    // A power of two near the larger magnitude: dividing and multiplying by it is exact.
    // Stryker disable next-line EqualityOperator: big = 1e150 does not reach this line (it needs big > 1e150 or big < 1e-150)
    const scale = big > 1e150 ? TWO_600 : TWO_M600;
    const sx = ax / scale;
    const sy = ay / scale;
    return Math.sqrt(sx * sx + sy * sy) * scale;
  }
  return Math.sqrt(ax * ax + ay * ay);
}
