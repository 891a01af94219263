/**
 * Mutation tests of det-math.ts, det-reduce.ts, det-words.ts and rotation.ts (issue 26): a few
 * thousand chosen inputs, each test well under a second, against expectations that do not come
 * from the code under test:
 *  - Node's Math.* (V8's own C port of fdlibm): bit for bit where that is fdlibm compiled for
 *    x86-64 (Node 20's V8 11.x, as tests/physics/det-math.test.ts explains), else within 1 ulp;
 *  - the argument reduction x − n·π/2 against an exact computation with BigInt (π from Machin's
 *    formula to 1500 bits), for medium and huge arguments, and bit for bit against fdlibm 5.3's
 *    own C on 79 arguments that reach its rarer branches (tests/physics/fdlibm-rem-pio2.ts);
 *  - identities: sin² + cos² = 1 within a few ulps, odd/even symmetry to the bit, exact values
 *    at 0, atan2's table with signed zeros, hypot's Pythagorean triples;
 *  - the words of a double against node:os's endianness and powers of two built by doubling.
 */
import { endianness } from 'node:os';
import { describe, expect, it, vi } from 'vitest';
import {
  DET_IO,
  atan,
  atan2,
  atan2IO,
  atanIO,
  cos,
  cosIO,
  hypot,
  sin,
  sinCosIO,
  sinIO,
} from '../../packages/car-physics-engine/src/physics/det-math';
import { remPio2 } from '../../packages/car-physics-engine/src/physics/det-reduce';
import { IO, Y } from '../../packages/car-physics-engine/src/physics/det-words';
import { rotation, trig, trigCosSin } from '../../packages/car-physics-engine/src/physics/rotation';
import { ATAN2_SPECIAL } from './atan2-table';
import { FDLIBM_REM_PIO2 } from './fdlibm-rem-pio2';
import { piFixed } from './machin';
import { ulpStep } from './ulps';

const EXACT = process.arch === 'x64' && Number(process.versions.v8.split('.')[0]) <= 11;
const EXACT_ATAN = process.arch === 'x64';

// --- bits of doubles -----------------------------------------------------------------------

const F = new Float64Array(1);
const W = new Uint32Array(F.buffer);
const B = new BigInt64Array(F.buffer);
const LE = endianness() === 'LE';

function fromWords(hi: number, lo: number): number {
  W[LE ? 1 : 0] = hi >>> 0;
  W[LE ? 0 : 1] = lo >>> 0;
  return F[0]!;
}

/** 2^k for −1022 ≤ k ≤ 1023, by doubling or halving 1 (exact). */
function pow2d(k: number): number {
  let p = 1;
  for (let i = 0; i < k; i++) p *= 2;
  for (let i = 0; i > k; i--) p /= 2;
  return p;
}

function ord(x: number): bigint {
  F[0] = x;
  const i = B[0]!;
  return i < 0n ? -(i & 0x7fffffffffffffffn) : i;
}

/** Distance in ulps (0 for NaN against NaN; +0 and −0 are 0 apart). */
function ulps(a: number, b: number): number {
  if (a !== a || b !== b) return a !== a && b !== b ? 0 : Infinity;
  const d = ord(a) - ord(b);
  return Number(d < 0n ? -d : d);
}

/** det against Math: the same bits (signed zeros too) where Math is fdlibm on x64, else 1 ulp. */
function agree(det: number, ref: number, exact: boolean): boolean {
  if (exact) return Object.is(det, ref);
  return ulps(det, ref) <= 1;
}

// --- seeded inputs -------------------------------------------------------------------------

let seed = 0x2545f491;
function rnd32(): number {
  seed ^= seed << 13;
  seed ^= seed >>> 17;
  seed ^= seed << 5;
  return seed >>> 0;
}
const unit = (): number => (rnd32() * 4294967296 + rnd32()) / 18446744073709551616;
const uni = (lo: number, hi: number): number => lo + (hi - lo) * unit();

function sinCosInputs(): number[] {
  seed = 0x2545f491;
  const xs: number[] = [0, -0, 1e-300, -5e-324, 2 ** -27, -(2 ** -27), 2 ** -28, 1, -1];
  xs.push(0.3, 0.78125, -0.78125, Math.PI / 4, -Math.PI / 4, 0.7853981633974483);
  for (const [lo, hi, n] of [
    [2 ** -30, 2 ** -20, 30],
    [2 ** -20, 0.3, 60],
    [0.3, 0.78125, 150],
    [0.78125, 0.7853981633974483, 40],
    [0.78539816339744, 2.356194490192345, 120],
    [2.356194490192345, 100, 200],
    [100, 823549.6, 200],
  ] as const) {
    for (let i = 0; i < n; i++) {
      const x = lo + (hi - lo) * unit() ** 2;
      xs.push(x, -x);
    }
  }
  // Near the multiples k·π/2 (the reductions' second and third steps, and the exact |x|
  // = π/2 branch) and near the end of the Cody–Waite range.
  for (const k of [1, 2, 3, 4, 5, 7, 10, 16, 31, 32, 33, 100, 1000, 12345, 99999, 524287]) {
    for (let d = -3; d <= 3; d++) {
      const x = ulpStep(k * (Math.PI / 2), d);
      xs.push(x, -x);
    }
  }
  xs.push(823549.6, 823550.0, 2 ** 20, 2 ** 20 + 0.5);
  // Huge: every binary exponent from 2^19 to 2^1023, two random mantissas each.
  for (let e = 1042; e <= 2046; e++) {
    for (let j = 0; j < 2; j++) {
      const x = fromWords((e << 20) | (rnd32() & 0xfffff), rnd32());
      xs.push(j ? -x : x);
    }
  }
  // Integers and powers of ten (exact mantissas with trailing zeros: zero chunks of |x|).
  for (let e = 20; e < 1023; e += 7) xs.push(pow2d(e), -pow2d(e) * 1.5);
  for (let e = 6; e <= 308; e++) xs.push(Number(`1e${e}`));
  // The hardest double for the reduction (x mod π/2 ≈ 4.7e-19) and its neighbours.
  for (let d = -2; d <= 2; d++) xs.push(ulpStep(5.319372648326541e255, d));
  xs.push(Number.MAX_VALUE, -Number.MAX_VALUE, Infinity, -Infinity, NaN);
  return xs;
}

// --- exact arithmetic: π to 1500 bits --------------------------------------------------------

const PREC = 1500n;
/** π/2 · 2^PREC = π·2^(PREC − 1), to within a unit. */
const PIO2_FIX = piFixed(PREC - 1n);

/** x = M·2^E exactly. */
function decompose(x: number): [bigint, number] {
  F[0] = x;
  const hi = W[LE ? 1 : 0]!;
  const lo = W[LE ? 0 : 1]!;
  const be = (hi >>> 20) & 0x7ff;
  let m = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  if (be !== 0) m |= 1n << 52n;
  return [m, (be === 0 ? 1 : be) - 1075];
}

/** The fixed-point number v · 2^−PREC, rounded to the nearest double. */
function fixToDouble(v: bigint): number {
  const neg = v < 0n;
  let a = neg ? -v : v;
  if (a === 0n) return 0;
  const len = a.toString(2).length;
  let shift = len - 60;
  if (shift > 0) {
    const sticky = a & ((1n << BigInt(shift)) - 1n) ? 1n : 0n;
    a = (a >> BigInt(shift)) | sticky;
  } else shift = 0;
  const k = shift - Number(PREC); // above −1022 for every remainder here
  const r = Number(a) * pow2d(k);
  return neg ? -r : r;
}

/** x − n·π/2 exactly (as fixed point), with n the nearest integer to x/(π/2). */
function exactReduce(x: number): { n: bigint; r: bigint } {
  const [m, e] = decompose(x < 0 ? -x : x);
  const xf = e + Number(PREC) >= 0 ? m << BigInt(e + Number(PREC)) : m >> BigInt(-e - Number(PREC));
  const n = (2n * xf + PIO2_FIX) / (2n * PIO2_FIX);
  const r = xf - n * PIO2_FIX;
  return x < 0 ? { n: -n, r: -r } : { n, r };
}

function toFix(v: number): bigint {
  const [m, e] = decompose(v < 0 ? -v : v);
  const f = m << BigInt(e + Number(PREC));
  return v < 0 ? -f : f;
}

// ---------------------------------------------------------------------------------------------

describe('det-words', () => {
  it('finds the high word by the platform byte order, and pow2 writes 2^n', async () => {
    vi.resetModules();
    const w = await import('../../packages/car-physics-engine/src/physics/det-words');
    expect(w.HI).toBe(LE ? 1 : 0);
    expect(w.LO).toBe(LE ? 0 : 1);
    for (const n of [-1022, -600, -28, -1, 0, 1, 2, 24, 600, 1023]) {
      w.F64[0] = 12345.678;
      w.pow2(n);
      expect(w.F64[0]).toBe(pow2d(n));
    }
    // The high word of 1 is 0x3ff00000, the low word 0.
    w.F64[0] = 1;
    expect(w.I32[w.HI]).toBe(0x3ff00000);
    expect(w.I32[w.LO]).toBe(0);
    expect(w.IO.length).toBe(2);
    expect(w.Y.length).toBe(2);
  });
});

describe('det-reduce: x − n·π/2 against an exact reduction', () => {
  it('gives n and y[0] + y[1] to about 2^−66 of |y| for medium and huge arguments', () => {
    const xs = sinCosInputs().filter((x) => Math.abs(x) > 0.7853981633974484 && x - x === 0);
    let worst = 0;
    for (const x of xs) {
      IO[0] = x;
      const n = remPio2();
      const y0 = Y[0]!;
      const y1 = Y[1]!;
      const ex = exactReduce(x);
      const big = Math.abs(x) > 823550;
      // Below 2^19·π/2 n itself; beyond, n mod 8 (its sign as x's).
      if (big) {
        const want = Number(((ex.n % 8n) + 8n) % 8n);
        expect(((n % 8) + 8) % 8, `n(${x})`).toBe(want);
      } else {
        expect(n, `n(${x})`).toBe(Number(ex.n));
      }
      // y0 is the remainder rounded, y1 what is left.
      expect(ulps(y0, fixToDouble(ex.r)), `y0(${x})`).toBeLessThanOrEqual(1);
      const err = toFix(y0) + toFix(y1) - ex.r;
      const rel = Math.abs(fixToDouble(err) / fixToDouble(ex.r));
      worst = Math.max(worst, rel);
      expect(rel, `y0 + y1 (${x})`).toBeLessThan(2 ** -66);
      expect(Math.abs(y1)).toBeLessThanOrEqual(Math.abs(y0) * 2 ** -52);
    }
    expect(worst).toBeGreaterThan(0);
  });

  it('reduces the hardest double, 6381956970095103·2^797, to 4.687e-19', () => {
    IO[0] = 6381956970095103 * pow2d(797);
    const n = remPio2();
    const ex = exactReduce(IO[0]);
    expect(((n % 8) + 8) % 8).toBe(Number(ex.n % 8n));
    expect(ulps(Y[0]!, fixToDouble(ex.r))).toBe(0);
    expect(Y[0]).toBeCloseTo(4.687165924254628e-19, 30);
  });
});

describe('det-reduce: bit for bit with fdlibm 5.3', () => {
  it('gives fdlibm’s own n, y[0] and y[1] on the 79 arguments of its rarer branches and more', () => {
    // The rows' order is kept: a module array left by one call (the chunks past jz) must not
    // change the next, so the rows run in one sequence, as a game's steps would.
    const hex = (d: number): string => {
      F[0] = d;
      return BigInt.asUintN(64, B[0]!).toString(16).padStart(16, '0');
    };
    const wrong: string[] = [];
    for (const [xh, n, y0, y1] of FDLIBM_REM_PIO2) {
      B[0] = BigInt.asIntN(64, BigInt(`0x${xh}`));
      IO[0] = F[0]!;
      const got = `${remPio2()} ${hex(Y[0]!)} ${hex(Y[1]!)}`;
      if (got !== `${n} ${y0} ${y1}`) wrong.push(`${xh}: ${got}, fdlibm ${n} ${y0} ${y1}`);
    }
    expect(wrong).toEqual([]);
  });
});

describe('det-math: sin and cos', () => {
  const xs = sinCosInputs();

  it('agree with Math.sin and Math.cos on every input, through each entry point', () => {
    for (const x of xs) {
      const s = Math.sin(x);
      const c = Math.cos(x);
      expect(agree(sin(x), s, EXACT), `sin(${x})`).toBe(true);
      expect(agree(cos(x), c, EXACT), `cos(${x})`).toBe(true);
      DET_IO[0] = x;
      sinIO();
      expect(agree(DET_IO[0]!, s, EXACT), `sinIO(${x})`).toBe(true);
      DET_IO[0] = x;
      cosIO();
      expect(agree(DET_IO[0]!, c, EXACT), `cosIO(${x})`).toBe(true);
      DET_IO[0] = x;
      DET_IO[1] = 7;
      sinCosIO();
      expect(Object.is(DET_IO[0], sin(x)), `sinCos sin(${x})`).toBe(true);
      expect(Object.is(DET_IO[1], cos(x)), `sinCos cos(${x})`).toBe(true);
    }
  });

  it('keep sin² + cos² = 1, odd sin and even cos, and the exact small values', () => {
    for (const x of xs) {
      if (x - x !== 0) continue;
      const s = sin(x);
      const c = cos(x);
      expect(Math.abs(s * s + c * c - 1), `${x}`).toBeLessThan(4 * Number.EPSILON);
      expect(Object.is(sin(-x), -s), `sin odd ${x}`).toBe(true);
      expect(Object.is(cos(-x), c), `cos even ${x}`).toBe(true);
      expect(Math.abs(s)).toBeLessThanOrEqual(1);
      expect(Math.abs(c)).toBeLessThanOrEqual(1);
    }
    expect(Object.is(sin(0), 0)).toBe(true);
    expect(Object.is(sin(-0), -0)).toBe(true);
    expect(cos(0)).toBe(1);
    expect(cos(-0)).toBe(1);
    for (const x of [5e-324, -1e-300, 1e-20, 2 ** -27 * (1 - 2 ** -53)]) {
      expect(Object.is(sin(x), x)).toBe(true);
      expect(cos(x)).toBe(1);
    }
    for (const x of [Infinity, -Infinity, NaN]) {
      expect(sin(x)).toBeNaN();
      expect(cos(x)).toBeNaN();
      DET_IO[0] = x;
      sinCosIO();
      expect(DET_IO[0]).toBeNaN();
      expect(DET_IO[1]).toBeNaN();
    }
    // cos(π/2) is π/2's tail, 6.123e-17; sin(π) is π's, 1.2246e-16 (exactly as rounded).
    expect(cos(Math.PI / 2)).toBe(6.123233995736766e-17);
    expect(sin(Math.PI)).toBe(1.2246467991473532e-16);
    expect(sin(1e22)).toBe(-0.8522008497671888);
    expect(cos(1e22)).toBe(0.523214785395139);
    expect(cos(5.319372648326541e255)).toBe(-4.687165924254628e-19);
  });
});

describe('det-math: atan and atan2', () => {
  function atanInputs(): number[] {
    seed = 0x1234567;
    const xs: number[] = [0, -0, 5e-324, 2 ** -27, 2 ** -28, -(2 ** -27), 2 ** 66, 2 ** 67];
    xs.push(7 / 16, 11 / 16, 19 / 16, 39 / 16, -(7 / 16), 0.5, 1, 1.5, 2 ** 66 * (1 - 2 ** -53));
    xs.push(Number.MAX_VALUE, Infinity, -Infinity, NaN);
    for (const [lo, hi] of [
      [2 ** -30, 7 / 16],
      [7 / 16, 11 / 16],
      [11 / 16, 19 / 16],
      [19 / 16, 39 / 16],
      [39 / 16, 1e6],
      [1e6, 2 ** 66],
    ] as const) {
      for (let i = 0; i < 60; i++) {
        const x = lo * (hi / lo) ** unit();
        xs.push(x, -x);
      }
    }
    return xs;
  }

  it('atan agrees with Math.atan, is odd, and ends at ±π/2', () => {
    for (const x of atanInputs()) {
      const a = atan(x);
      expect(agree(a, Math.atan(x), EXACT_ATAN), `atan(${x})`).toBe(true);
      DET_IO[0] = x;
      atanIO();
      expect(Object.is(DET_IO[0], a)).toBe(true);
      if (x === x) expect(Object.is(atan(-x), -a), `odd ${x}`).toBe(true);
      if (x === x) expect(Math.abs(a)).toBeLessThanOrEqual(Math.PI / 2);
    }
    expect(Object.is(atan(-0), -0)).toBe(true);
    expect(atan(Infinity)).toBe(Math.PI / 2);
    expect(atan(-Infinity)).toBe(-Math.PI / 2);
    expect(atan(2 ** 70)).toBe(Math.PI / 2);
    expect(atan(-(2 ** 70))).toBe(-Math.PI / 2);
    expect(atan(1)).toBe(Math.PI / 4);
    expect(atan(NaN)).toBeNaN();
  });

  it('atan2 agrees with Math.atan2 in every quadrant and on its special table', () => {
    const P = Math.PI;
    const table: (readonly [number, number, number])[] = [
      ...ATAN2_SPECIAL,
      [-1, -1, (-3 * P) / 4],
      [1, -1, (3 * P) / 4],
      [5e-324, -1, P],
      [-5e-324, -1, -P],
      [5e-324, 1, 5e-324],
      [1, 5e-324, P / 2],
      [1e300, 1e-300, P / 2],
      [5e-324, 5e-324, P / 4],
    ];
    for (const [y, x, want] of table) {
      expect(Object.is(atan2(y, x), want), `atan2(${y}, ${x})`).toBe(true);
      IO[0] = y;
      IO[1] = x;
      atan2IO();
      expect(Object.is(IO[0], want), `atan2IO(${y}, ${x})`).toBe(true);
    }
    for (const v of [0, -0, 1, -1, Infinity, -Infinity, NaN]) {
      expect(atan2(NaN, v)).toBeNaN();
      expect(atan2(v, NaN)).toBeNaN();
    }
    seed = 0xbeef;
    const mags = [0, 5e-324, 1e-300, 2 ** -61, 0.3, 0.5, 1, 1.25, 2, 3, 1e5, 2 ** 60, 2 ** 62];
    mags.push(1e300, Infinity);
    for (let i = 0; i < 30; i++) mags.push(10 ** uni(-12, 12));
    for (const ay of mags) {
      for (const ax of mags) {
        for (const [sy, sx] of [
          [1, 1],
          [1, -1],
          [-1, 1],
          [-1, -1],
        ] as const) {
          const y = sy * ay;
          const x = sx * ax;
          const a = atan2(y, x);
          expect(agree(a, Math.atan2(y, x), EXACT_ATAN), `atan2(${y}, ${x})`).toBe(true);
          // The quadrant, and the sign of y (zeros included).
          expect(Object.is(atan2(-y, x), -a), `odd in y (${y}, ${x})`).toBe(true);
          if (x > 0) expect(Math.abs(a)).toBeLessThanOrEqual(P / 2);
          if (x < 0 && y !== 0) expect(Math.abs(a)).toBeGreaterThanOrEqual(P / 2);
        }
      }
    }
    // x = 1 is atan(y) itself.
    for (const y of [0.1, -3, 1e10, -0]) expect(Object.is(atan2(y, 1), atan(y))).toBe(true);
  });
});

describe('det-math: hypot', () => {
  it('is √(x² + y²) within 1 ulp and exact on triples at every scale', () => {
    for (const [a, b, c] of [
      [3, 4, 5],
      [5, 12, 13],
      [20, 21, 29],
    ] as const) {
      for (const k of [0, 400, 600, 1000, -400, -600, -1000, -1060]) {
        const s = pow2d(Math.max(k, -1022)) * (k < -1022 ? pow2d(k + 1022) : 1);
        expect(hypot(a * s, -b * s), `${a},${b}·2^${k}`).toBe(c * s);
        expect(hypot(-b * s, a * s)).toBe(c * s);
      }
    }
    seed = 0x5eed;
    for (let i = 0; i < 2000; i++) {
      const x = (unit() - 0.5) * 10 ** uni(-320, 308);
      const y = (unit() - 0.5) * 10 ** uni(-320, 308);
      const h = hypot(x, y);
      expect(ulps(h, Math.hypot(x, y)), `hypot(${x}, ${y})`).toBeLessThanOrEqual(1);
    }
    // One tiny beside one huge, both ways: the larger sets the scale.
    expect(hypot(1e300, 1)).toBe(1e300);
    expect(hypot(1, 1e300)).toBe(1e300);
    expect(hypot(3e-160, 4e-160)).toBe(Math.hypot(3e-160, 4e-160));
    expect(hypot(4e-160, 3e-170)).toBe(4e-160);
    expect(hypot(3e-170, 4e-160)).toBe(4e-160);
    expect(hypot(1e200, 1e200)).toBe(Math.hypot(1e200, 1e200));
    expect(hypot(Infinity, NaN)).toBe(Infinity);
    expect(hypot(NaN, -Infinity)).toBe(Infinity);
    expect(hypot(-Infinity, 1)).toBe(Infinity);
    expect(hypot(1, Infinity)).toBe(Infinity);
    expect(hypot(NaN, 1)).toBeNaN();
    expect(hypot(1, NaN)).toBeNaN();
    expect(Object.is(hypot(-0, -0), 0)).toBe(true);
    expect(hypot(-5e-324, 0)).toBe(5e-324);
    expect(hypot(0, 5e-324)).toBe(5e-324);
  });
});

describe('rotation', () => {
  it('cos θ and sin θ by the series below 1e-3 and by det-math above', () => {
    seed = 0x77;
    const ths: number[] = [0, -0, 1e-3, -1e-3, 9.999999999999998e-4, -9.999999999999998e-4];
    ths.push(1.0000000000000002e-3, 0.5, -2, 10, 1e-9);
    for (let i = 0; i < 200; i++) ths.push(uni(-1e-3, 1e-3), uni(-0.1, 0.1));
    for (const th of ths) {
      trig[0] = 0.25;
      trig[1] = 9;
      trig[2] = 9;
      trig[5] = th;
      rotation();
      const c = trig[3]!;
      const s = trig[4]!;
      if (th < 1e-3 && th > -1e-3) {
        // The series to θ⁴ and θ⁵, written out (exact to double precision here).
        const t2 = th * th;
        expect(c, `cos ${th}`).toBe(1 - t2 * (0.5 - t2 / 24));
        expect(Object.is(s, th * (1 - t2 * (1 / 6 - t2 / 120))), `sin ${th}`).toBe(true);
      } else {
        expect(Object.is(c, cos(th)), `cos ${th}`).toBe(true);
        expect(Object.is(s, sin(th)), `sin ${th}`).toBe(true);
      }
      expect(ulps(c, Math.cos(th))).toBeLessThanOrEqual(1);
      expect(ulps(s, Math.sin(th))).toBeLessThanOrEqual(1);
      // The steering slots are not touched.
      expect([trig[0], trig[1], trig[2], trig[5]]).toEqual([0.25, 9, 9, th]);
    }
  });

  it('trigCosSin writes cos and sin of one slot into the next two', () => {
    trig.set([0.3, 0, 0, 5, 5, 5]);
    trigCosSin(0, 1);
    expect([trig[1], trig[2]]).toEqual([cos(0.3), sin(0.3)]);
    expect([trig[3], trig[4], trig[5]]).toEqual([5, 5, 5]);
    trig.set([7, 7, 7, 0, 0, -1.2]);
    trigCosSin(5, 3);
    expect([trig[3], trig[4]]).toEqual([cos(-1.2), sin(-1.2)]);
    expect([trig[0], trig[1], trig[2]]).toEqual([7, 7, 7]);
    trig.set([0, 1, 0, 1, 0, 0]);
  });
});

describe('det-math at its branch thresholds', () => {
  /** 40 doubles whose high word is hw (random low words), both signs. */
  function atHighWord(hw: number): number[] {
    const out: number[] = [];
    for (let i = 0; i < 20; i++) {
      const x = fromWords(hw, rnd32());
      out.push(x, -x);
    }
    return out;
  }

  it('sin and cos agree with Math at the kernels’ cuts (|x| = 0.3, 0.78125, a reduced 2^−27)', () => {
    seed = 0x3fd33333;
    const xs = [...atHighWord(0x3fd33333), ...atHighWord(0x3fe90000)];
    // 2π − 7.45e-9: the reduced argument's high word is 2^−27's, where k_sin.c uses its tail.
    xs.push(-6.283185299729006, 6.283185299729006);
    for (const x of xs) {
      expect(agree(sin(x), Math.sin(x), EXACT), `sin(${x})`).toBe(true);
      expect(agree(cos(x), Math.cos(x), EXACT), `cos(${x})`).toBe(true);
    }
  });

  it('cos agrees with Math just below |x| = 0.3, where k_cos.c switches to its qx form', () => {
    // Arguments with 0.3's high word, 0x3fd33333, on which the two forms round apart.
    const xs = [0.299999961933256, 0.2999999665401886, 0.29999997137746787];
    xs.push(0.2999999771937203, 0.29999997909408, 0.2999999804185731);
    for (const x of [...xs, ...xs.map((v) => -v)]) {
      expect(agree(cos(x), Math.cos(x), EXACT), `cos(${x})`).toBe(true);
    }
  });

  it('sin and cos agree with Math where k_rem_pio2.c splits the last piece at 2^24', () => {
    // Huge-branch arguments (above 2^19·π/2) whose fraction, scaled back, reaches 2^24.
    for (const x of [-2976182.29828986, -2002269.5177119186]) {
      for (const v of [x, -x]) {
        expect(agree(sin(v), Math.sin(v), EXACT), `sin(${v})`).toBe(true);
        expect(agree(cos(v), Math.cos(v), EXACT), `cos(${v})`).toBe(true);
      }
    }
  });

  it('atan agrees with Math at the cuts 7/16, 11/16, 19/16 and 39/16', () => {
    seed = 0x3fdc0000;
    for (const hw of [0x3fdc0000, 0x3fe60000, 0x3ff30000, 0x40038000]) {
      for (const x of atHighWord(hw)) {
        expect(agree(atan(x), Math.atan(x), EXACT_ATAN), `atan(${x})`).toBe(true);
        expect(agree(atan2(x, 1), Math.atan2(x, 1), EXACT_ATAN), `atan2(${x}, 1)`).toBe(true);
      }
    }
  });

  it('hypot at the larger magnitude 1e-150 is the plain √(x² + y²), unscaled', () => {
    // Scaled only below 1e-150: here y² is subnormal and rounds, so the plain formula gives
    // 1e-150 one ulp up, where the scaled one would give 1e-150.
    const y = 9.10441970222445e-159;
    expect(hypot(1e-150, y)).toBe(Math.sqrt(1e-150 * 1e-150 + y * y));
    expect(hypot(1e-150, y)).toBe(1.0000000000000001e-150);
    expect(hypot(y, -1e-150)).toBe(1.0000000000000001e-150);
  });
});
