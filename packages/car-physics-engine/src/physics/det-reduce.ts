/**
 * The argument reduction of det-math.ts's sin and cos: x − n·π/2 as two doubles y[0] + y[1]
 * (fdlibm's e_rem_pio2.c, Cody–Waite up to 2^19·π/2, and k_rem_pio2.c's Payne–Hanek reduction
 * beyond), in plain arithmetic. Same source, rules and licence as det-math.ts.
 */
import * as words from './det-words';

// Imports bound once to module constants (see step.ts).
const { F64, I32, HI, IO, Y, pow2 } = words;

// ---------------------------------------------------------------------------------------------
// Argument reduction x − n·π/2 (e_rem_pio2.c)

// e_rem_pio2.c: 53 bits of 2/π, and π/2 cut into three 33-bit pieces, each with its tail.
const INVPIO2 = 6.36619772367581382433e-1; // 0x3FE45F30, 0x6DC9C883
const PIO2_1 = 1.57079632673412561417; // 0x3FF921FB, 0x54400000: first 33 bits of π/2
const PIO2_1T = 6.07710050650619224932e-11; // 0x3DD0B461, 0x1A626331: π/2 − PIO2_1
const PIO2_2 = 6.0771005063039659766e-11; // 0x3DD0B461, 0x1A600000: second 33 bits
const PIO2_2T = 2.02226624879595063154e-21; // 0x3BA3198A, 0x2E037073: π/2 − (PIO2_1 + PIO2_2)
const PIO2_3 = 2.0222662487111664558e-21; // 0x3BA3198A, 0x2E000000: third 33 bits
const PIO2_3T = 8.47842766036889956997e-32; // 0x397B839A, 0x252049C1: the rest
const TWO24 = 1.6777216e7; // 0x41700000, 0x00000000: 2^24
const TWON24 = 5.9604644775390625e-8; // 0x3E700000, 0x00000000: 2^−24

/** e_rem_pio2.c: the high words of n·π/2 for n = 1…32 (where the one-step reduction cancels). */
// prettier-ignore
const NPIO2_HW = Int32Array.of(
  0x3ff921fb, 0x400921fb, 0x4012d97c, 0x401921fb, 0x401f6a7a, 0x4022d97c, 0x4025fdbb, 0x402921fb,
  0x402c463a, 0x402f6a7a, 0x4031475c, 0x4032d97c, 0x40346b9c, 0x4035fdbb, 0x40378fdb, 0x403921fb,
  0x403ab41b, 0x403c463a, 0x403dd85a, 0x403f6a7a, 0x40407e4c, 0x4041475c, 0x4042106c, 0x4042d97c,
  0x4043a28c, 0x40446b9c, 0x404534ac, 0x4045fdbb, 0x4046c6cb, 0x40478fdb, 0x404858eb, 0x404921fb,
);

/**
 * fdlibm's __ieee754_rem_pio2 for x = IO[0], π/4 < |x| < ∞ (the caller handles |x| ≤ π/4, Inf
 * and NaN): writes y[0] + y[1] = x − n·π/2 (|y| ≤ π/4 nearly) into `Y` and returns n (only
 * n mod 4 is meaningful above 2^19·π/2).
 */
export function remPio2(): number {
  const x = IO[0]!;
  F64[0] = x;
  const hx = I32[HI]!; // the high word of x (fdlibm's GET_HIGH_WORD)
  const ix = hx & 0x7fffffff;
  if (ix < 0x4002d97c) {
    // |x| < 3π/4: n = ±1, with 33 + 53 bits of π/2 (33 + 33 + 53 near π/2 itself).
    // Stryker disable next-line EqualityOperator: hx = 0 would be |x| < 2^−1042, and |x| > π/4 here
    if (hx > 0) {
      let z = x - PIO2_1;
      if (ix !== 0x3ff921fb) {
        Y[0] = z - PIO2_1T;
        Y[1] = z - Y[0]! - PIO2_1T;
      } else {
        z -= PIO2_2;
        Y[0] = z - PIO2_2T;
        Y[1] = z - Y[0]! - PIO2_2T;
      }
      return 1;
    }
    let z = x + PIO2_1;
    if (ix !== 0x3ff921fb) {
      Y[0] = z + PIO2_1T;
      Y[1] = z - Y[0]! + PIO2_1T;
    } else {
      z += PIO2_2;
      Y[0] = z + PIO2_2T;
      Y[1] = z - Y[0]! + PIO2_2T;
    }
    return -1;
  }
  if (ix > 0x413921fb) return remPio2Large(); // |x| ≳ 2^19·π/2
  // Medium size: n = nearest integer to |x|·2/π, then |x| − n·π/2 with 33 + 53 bits of π/2,
  // a second (118 bits) and third (151 bits) step when the first one cancels too much.
  const t = Math.abs(x);
  const n = (t * INVPIO2 + 0.5) | 0;
  const fn = n;
  let r = t - fn * PIO2_1;
  let w = fn * PIO2_1T; // 1st round good to 85 bits
  let y0: number;
  if (n < 32 && ix !== NPIO2_HW[n - 1]) {
    y0 = r - w; // quick check: no cancellation
  } else {
    const j = ix >> 20;
    y0 = r - w;
    F64[0] = y0;
    let i = j - ((I32[HI]! >> 20) & 0x7ff);
    if (i > 16) {
      // 2nd iteration needed, good to 118 bits
      let tt = r;
      w = fn * PIO2_2;
      r = tt - w;
      w = fn * PIO2_2T - (tt - r - w);
      y0 = r - w;
      F64[0] = y0;
      i = j - ((I32[HI]! >> 20) & 0x7ff);
      if (i > 49) {
        // 3rd iteration, 151 bits: covers all possible cases
        tt = r;
        w = fn * PIO2_3;
        r = tt - w;
        w = fn * PIO2_3T - (tt - r - w);
        y0 = r - w;
      }
    }
  }
  const y1 = r - y0 - w;
  // Stryker disable next-line EqualityOperator: hx = 0 would be |x| < 2^−1042, and |x| > 3π/4 here
  if (hx < 0) {
    Y[0] = -y0;
    Y[1] = -y1;
    return -n;
  }
  Y[0] = y0;
  Y[1] = y1;
  return n;
}

// ---------------------------------------------------------------------------------------------
// Payne–Hanek reduction for |x| ≥ 2^19·π/2 (the large branch of e_rem_pio2.c, k_rem_pio2.c)

/** e_rem_pio2.c: 2/π in 24-bit chunks, 396 hex digits (the bits after the binary point). */
// prettier-ignore
export const TWO_OVER_PI = Int32Array.of(
  0xa2f983, 0x6e4e44, 0x1529fc, 0x2757d1, 0xf534dd, 0xc0db62, 0x95993c, 0x439041, 0xfe5163,
  0xabdebb, 0xc561b7, 0x246e3a, 0x424dd2, 0xe00649, 0x2eea09, 0xd1921c, 0xfe1deb, 0x1cb129,
  0xa73ee8, 0x8235f5, 0x2ebb44, 0x84e99c, 0x7026b4, 0x5f7e41, 0x3991d6, 0x398353, 0x39f49c,
  0x845f8b, 0xbdf928, 0x3b1ff8, 0x97ffde, 0x05980f, 0xef2f11, 0x8b5a0a, 0x6d1f6d, 0x367ecf,
  0x27cb09, 0xb74f46, 0x3f669e, 0x5fea2d, 0x7527ba, 0xc7ebe5, 0xf17b3d, 0x0739f7, 0x8a5292,
  0xea6bfb, 0x5fb11f, 0x8d5d08, 0x560330, 0x46fc7b, 0x6babf0, 0xcfbc20, 0x9af436, 0x1da9e3,
  0x91615e, 0xe61b08, 0x659985, 0x5f14a0, 0x68408d, 0xffd880, 0x4d7327, 0x310606, 0x1556ca,
  0x73a8c9, 0x60e27b, 0xc08c6b,
);

/** k_rem_pio2.c: π/2 cut into 24-bit pieces (each a double with its low bits zero). */
const PIO2 = Float64Array.of(
  1.57079625129699707031, // 0x3FF921FB, 0x40000000
  7.54978941586159635335e-8, // 0x3E74442D, 0x00000000
  5.39030252995776476554e-15, // 0x3CF84698, 0x80000000
  3.28200341580791294123e-22, // 0x3B78CC51, 0x60000000
  1.27065575308067607349e-29, // 0x39F01B83, 0x80000000
  1.22933308981111328932e-36, // 0x387A2520, 0x40000000
  2.73370053816464559624e-44, // 0x36E38222, 0x80000000
  2.16741683877804819444e-51, // 0x3569F31D, 0x00000000
);

// k_rem_pio2.c's local arrays (sized 20 as there), module-level so that nothing is allocated.
/** |x| in 24-bit pieces. */
const TX = new Float64Array(3);
/** The chunks of 2/π in use, as doubles. */
const FW = new Float64Array(20);
/** The 24-bit-chunked product x·(2/π), as doubles. */
const Q = new Float64Array(20);
/** The product's fraction in 24-bit integers. */
const IQ = new Int32Array(20);
/** The fraction times π/2. */
const FQ = new Float64Array(20);

/**
 * The large branch of __ieee754_rem_pio2 for x = IO[0]: |x| split into three 24-bit pieces
 * scaled by 2^−e0, then __kernel_rem_pio2 with prec = 2 (jk = 4), as fdlibm calls it. Writes
 * `Y`, returns n.
 */
function remPio2Large(): number {
  const x = IO[0]!;
  F64[0] = x;
  const hx = I32[HI]!; // the high word of x (fdlibm's GET_HIGH_WORD)
  const ix = hx & 0x7fffffff;
  // z = scalbn(|x|, −e0), e0 = ilogb(x) − 23: keep x's low word (still in F64), set the
  // exponent to 2^23.
  const e0 = (ix >> 20) - 1046;
  I32[HI] = ix - (e0 << 20);
  let z = F64[0]!;
  for (let i = 0; i < 2; i++) {
    TX[i] = z | 0;
    z = (z - TX[i]!) * TWO24;
  }
  TX[2] = z;
  let nx = 3;
  // Stryker disable next-line ConditionalExpression,ArithmeticOperator: a zero piece kept (or TX[4], undefined, never 0) only adds exact +0 products to each sum of the kernel
  while (TX[nx - 1] === 0) nx--; // skip zero terms
  const n = kernelRemPio2(e0, nx);
  // Stryker disable next-line EqualityOperator: hx = 0 would be |x| < 2^−1042, and |x| > 2^19·π/2 here
  if (hx < 0) {
    Y[0] = -Y[0]!;
    Y[1] = -Y[1]!;
    return -n | 0; // | 0: −0 would be a heap number, not a small integer
  }
  return n;
}

/**
 * fdlibm's __kernel_rem_pio2(x = TX, y = Y, e0, nx, prec = 2, ipio2 = TWO_OVER_PI): the last
 * three bits of N and y = x·2^e0 − N·π/2 (|y| < π/2) for the positive x in `TX[0..nx-1]`,
 * computing only the part of x·(2/π) that is not a multiple of 8 (so the cost does not grow
 * with the exponent), with more chunks of 2/π until the fraction has enough bits.
 */
function kernelRemPio2(e0: number, nx: number): number {
  const jk = 4; // init_jk[prec = 2]: jk + 1 chunks of 2/π to start with
  const jp = jk;
  const jx = nx - 1;
  let jv = ((e0 - 3) / 24) | 0; // C's integer division truncates toward zero, as | 0 does
  // Stryker disable next-line ConditionalExpression,EqualityOperator: jv ≥ 0 always: |x| > 2^19·π/2 makes e0 ≥ −4, and (e0 − 3)/24 truncated toward 0 is then ≥ 0, so jv = 0 is the only value the clamp could set
  if (jv < 0) jv = 0;
  let q0 = e0 - 24 * (jv + 1);

  // FW[0..jx+jk] = TWO_OVER_PI[jv-jx..jv+jk] (zero before its start).
  let j = jv - jx;
  const m = jx + jk;
  for (let i = 0; i <= m; i++, j++) FW[i] = j < 0 ? 0 : TWO_OVER_PI[j]!;

  // Q[0..jk]
  for (let i = 0; i <= jk; i++) {
    let fw = 0;
    for (j = 0; j <= jx; j++) fw += TX[j]! * FW[jx + i - j]!;
    Q[i] = fw;
  }

  let jz = jk;
  let n: number;
  let ih: number;
  let z: number;
  for (;;) {
    // Distill Q[] into IQ[], reversed.
    z = Q[jz]!;
    for (let i = 0, k = jz; k > 0; i++, k--) {
      const fw = (TWON24 * z) | 0;
      IQ[i] = (z - TWO24 * fw) | 0;
      z = Q[k - 1]! + fw;
    }

    // n = the integer part mod 8, z = the fraction.
    pow2(q0);
    z *= F64[0]!; // z = scalbn(z, q0)
    z -= 8 * Math.floor(z * 0.125); // trim off the integer ≥ 8
    n = z | 0;
    z -= n;
    ih = 0;
    // Stryker disable next-line EqualityOperator: at q0 = 0 this branch shifts IQ[jz − 1] (< 2^24) by 24: n += 0, IQ unchanged, ih = IQ[jz − 1] >> 23, as the q0 === 0 branch
    if (q0 > 0) {
      // IQ[jz−1] holds bits of n
      const i = IQ[jz - 1]! >> (24 - q0);
      n += i;
      IQ[jz - 1] = IQ[jz - 1]! - (i << (24 - q0));
      ih = IQ[jz - 1]! >> (23 - q0);
    } else if (q0 === 0) {
      ih = IQ[jz - 1]! >> 23;
    } else if (z >= 0.5) {
      ih = 2;
    }

    if (ih > 0) {
      // fraction ≥ 0.5: n + 1, and the fraction becomes 1 − fraction
      n += 1;
      let carry = 0;
      // Stryker disable next-line EqualityOperator: i <= jz: the carry is 1 by then (see 'carry !== 0' below; for q0 ≥ 0 ih > 0 is a bit of IQ[jz − 1]) and IQ[jz] is rewritten before it is read
      for (let i = 0; i < jz; i++) {
        const w = IQ[i]!;
        if (carry === 0) {
          if (w !== 0) {
            carry = 1;
            IQ[i] = 0x1000000 - w;
          }
        } else {
          IQ[i] = 0xffffff - w;
        }
      }
      if (q0 === 1) IQ[jz - 1] = IQ[jz - 1]! & 0x7fffff;
      else if (q0 === 2) IQ[jz - 1] = IQ[jz - 1]! & 0x3fffff;
      if (ih === 2) {
        z = 1 - z;
        // Stryker disable next-line ConditionalExpression: true: carry = 0 here needs IQ[0..jz − 1] all 0, x·2^−q0·2/π within 2^−70 of an integer, nearer than any double comes (tests/physics/rem-pio2-bound.test.ts)
        if (carry !== 0) {
          pow2(q0);
          z -= F64[0]!; // scalbn(1, q0)
        }
      }
    }

    // Recompute with more chunks of 2/π if the fraction's leading chunks are all zero.
    if (z === 0) {
      let w = 0;
      for (let i = jz - 1; i >= jk; i--) w |= IQ[i]!;
      if (w === 0) {
        // k = number of terms needed
        let k = 1;
        while (
          // Stryker disable next-line ConditionalExpression,EqualityOperator: k < jk differs only at k = jk + 1, four zero chunks, x·2/π within 2^−69 of an integer; true reads IQ[−1], undefined, and stops there too; k = 1 (false, k > jk) adds the chunks a round at a time and stops at the same jz unless a carry moves a chunk boundary, which no double is near (tests/physics/rem-pio2-bound.test.ts)
          k <= jk &&
          IQ[jk - k] === 0
        )
          k++;
        // Stryker disable next-line ArithmeticOperator: jz − 1: FW[jx + i] and Q[i] for i = jz − 1 and jz are computed again from the same chunks of 2/π by the same sums, to the same values
        const first = jz + 1;
        for (let i = first; i <= jz + k; i++) {
          FW[jx + i] = TWO_OVER_PI[jv + i]!;
          let fw = 0;
          for (j = 0; j <= jx; j++) fw += TX[j]! * FW[jx + i - j]!;
          Q[i] = fw;
        }
        jz += k;
        continue;
      }
    }
    break;
  }

  // Chop off zero terms, or break z into 24-bit pieces if necessary.
  // Stryker disable next-line ConditionalExpression: false: a zero z kept is a zero top piece IQ[jz] at 2^q0, which only adds +0 terms and shifts FQ by one (y[1] = (0 − Σ) + FQ[0] + … rounds as FQ[0] − Σ + …)
  if (z === 0) {
    jz -= 1;
    q0 -= 24;
    // Stryker disable next-line ConditionalExpression: false: zero top pieces kept only add +0 terms and shift FQ, as z === 0 kept does above
    while (IQ[jz] === 0) {
      jz--;
      q0 -= 24;
    }
  } else {
    pow2(-q0);
    z *= F64[0]!; // z = scalbn(z, −q0)
    // Stryker disable next-line ConditionalExpression: true: below 2^24 the split gives fw = 0, a zero top piece at 2^(q0 + 24) over the same IQ[jz], as z === 0 kept does above
    if (z >= TWO24) {
      const fw = (TWON24 * z) | 0;
      IQ[jz] = z - TWO24 * fw; // the store truncates, as C's conversion to int does
      jz += 1;
      q0 += 24;
      IQ[jz] = fw;
    } else {
      IQ[jz] = z;
    }
  }

  // Integer chunks back to doubles.
  pow2(q0);
  let fw = F64[0]!; // scalbn(1, q0)
  for (let i = jz; i >= 0; i--) {
    Q[i] = fw * IQ[i]!;
    fw *= TWON24;
  }

  // FQ = PIO2[0..jp] · Q[jz..0]
  for (let i = jz; i >= 0; i--) {
    fw = 0;
    for (let k = 0; k <= jp && k <= jz - i; k++) fw += PIO2[k]! * Q[i + k]!;
    FQ[jz - i] = fw;
  }

  // Compress FQ[] into Y[0] + Y[1] (the prec 1 and 2 case).
  fw = 0;
  for (let i = jz; i >= 0; i--) fw += FQ[i]!;
  Y[0] = ih === 0 ? fw : -fw;
  fw = FQ[0]! - fw;
  for (let i = 1; i <= jz; i++) fw += FQ[i]!;
  Y[1] = ih === 0 ? fw : -fw;
  return n & 7;
}
