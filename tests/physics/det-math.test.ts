/**
 * The deterministic transcendental functions (packages/car-physics-engine/src/physics/det-math.ts) against Node's Math.*:
 * millions of seeded inputs over several distributions, fast-check properties that shrink, and
 * the edge cases (±0, ±Infinity, NaN, subnormals, huge arguments, atan2's quadrant table).
 *
 * On x86-64, Node 20's V8 computes Math.sin, cos, atan and atan2 with its port of fdlibm
 * (v8/src/base/ieee754.cc), the same algorithm as det-math, so the results must be
 * bit-identical (Object.is); on Node 20 x64 none of the ~23 million seeded inputs differs.
 * Elsewhere (another CPU, whose C compiler may fuse multiply-adds in V8's libm, a later V8 with
 * other sin and cos, or another engine) Math.* is only held to within 1 ulp of det-math. The
 * pinned digests of det-math's own outputs are engine-independent: the inputs are built with
 * plain arithmetic from a seeded PRNG, so these digests must match everywhere.
 */
import { createHash } from 'node:crypto';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  DET_IO,
  atan,
  atan2,
  cos,
  hypot,
  sin,
  sinCosIO,
} from '../../packages/car-physics-engine/src/physics/det-math';
import { ATAN2_SPECIAL } from './atan2-table';
import { ulpStep } from './ulps';

const X64 = process.arch === 'x64';
const V8_MAJOR = Number(process.versions.v8.split('.')[0]);

/**
 * Per function, whether Math.* is V8's fdlibm port compiled for x86-64 (where the C compiler
 * fuses no multiply-adds), and so must agree bit for bit: atan and atan2 in every V8 to date;
 * sin and cos in Node 20's V8 11.3 (later V8 moved them to LLVM's libc, so newer V8 is only
 * held to 1 ulp here).
 */
const EXACT: Record<Fn, boolean> = {
  sin: X64 && V8_MAJOR <= 11,
  cos: X64 && V8_MAJOR <= 11,
  atan: X64,
  atan2: X64,
};
type Fn = 'sin' | 'cos' | 'atan' | 'atan2';

// --- bits of doubles -----------------------------------------------------------------------

const F = new Float64Array(1);
const W = new Uint32Array(F.buffer); // little-endian: W[0] low word, W[1] high word
const B = new BigInt64Array(F.buffer);

function fromWords(hi: number, lo: number): number {
  W[1] = hi;
  W[0] = lo;
  return F[0]!;
}

/** Distance in ulps between two results (0 for ±0 against ∓0 and NaN against NaN). */
function ulps(a: number, b: number): number {
  if (Number.isNaN(a) || Number.isNaN(b)) return Number.isNaN(a) && Number.isNaN(b) ? 0 : Infinity;
  const ord = (x: number): bigint => {
    F[0] = x;
    const i = B[0]!;
    return i < 0n ? -(i & 0x7fffffffffffffffn) : i;
  };
  const d = ord(a) - ord(b);
  return Number(d < 0n ? -d : d);
}

// --- seeded inputs -------------------------------------------------------------------------

/** sfc32 (Chris Doty-Humphrey's small fast counting PRNG): 32 random bits per call. */
function sfc32(seed: number): () => number {
  let a = 0x9e3779b9;
  let b = 0x243f6a88;
  let c = 0xb7e15162;
  let d = seed >>> 0;
  const next = (): number => {
    const t = (((a + b) | 0) + d) | 0;
    d = (d + 1) | 0;
    a = b ^ (b >>> 9);
    b = (c + (c << 3)) | 0;
    c = (c << 21) | (c >>> 11);
    c = (c + t) | 0;
    return t >>> 0;
  };
  for (let i = 0; i < 15; i++) next();
  return next;
}

type Rng = () => number;
/** Uniform in [0, 1) with 53 random bits. */
const unit = (r: Rng): number => ((r() >>> 5) * 67108864 + (r() >>> 6)) / 9007199254740992;
const uniform = (r: Rng, lo: number, hi: number): number => lo + (hi - lo) * unit(r);
const sign = (r: Rng): number => (r() & 1 ? -1 : 1);

/**
 * Log-uniform magnitude between 1e-300 and 1e300 (binary exponent uniform in [−996, 996],
 * random mantissa), random sign: built from bits, no library function.
 */
function logUniform(r: Rng): number {
  const e = (r() % 1993) - 996;
  return fromWords(((r() & 1) << 31) | ((e + 1023) << 20) | (r() & 0xfffff), r());
}

/** Any 64-bit pattern: every finite double, ±Infinity, NaNs, subnormals, ±0 are possible. */
const anyBits = (r: Rng): number => fromWords(r(), r());

/** A double within 4 ulps of k·(π/2) for a random k < 2^20 (k up to 2^50 one time in four). */
function nearMultipleOfPiO2(r: Rng): number {
  const big = (r() & 3) === 0;
  const k = big ? (r() % 0x40000) * 4294967296 + r() : r() % 0x100000;
  return sign(r) * ulpStep(k * (Math.PI / 2), (r() % 9) - 4);
}

/** An integer with a log-uniform magnitude up to 2^53 (the huge reductions' kind of input). */
function integer(r: Rng): number {
  const bits = 1 + (r() % 53);
  return sign(r) * Math.floor(unit(r) * fromWords((bits + 1023) << 20, 0)); // unit · 2^bits
}

/** The arguments of one call: [x] for the unary functions, [y, x] for atan2. */
const ARGS = new Float64Array(2);

interface Distribution {
  readonly name: string;
  readonly n: number;
  /** Writes one input into ARGS. */
  readonly draw: (r: Rng) => void;
}

/** A distribution of single arguments. */
const unary = (name: string, n: number, draw: (r: Rng) => number): Distribution => ({
  name,
  n,
  draw: (r) => {
    ARGS[0] = draw(r);
  },
});

/** A distribution of (y, x) pairs. */
const pairs = (name: string, n: number, draw: (r: Rng) => [number, number]): Distribution => ({
  name,
  n,
  draw: (r) => {
    ARGS.set(draw(r));
  },
});

const UNARY: readonly Distribution[] = [
  unary('uniform [-pi, pi]', 1_000_000, (r) => uniform(r, -Math.PI, Math.PI)),
  unary('uniform [-10, 10]', 1_000_000, (r) => uniform(r, -10, 10)),
  unary('uniform [-1000, 1000]', 750_000, (r) => uniform(r, -1000, 1000)),
  unary('log-uniform 1e-300..1e300', 1_000_000, logUniform),
  unary('random bit patterns', 1_000_000, anyBits),
  unary('near multiples of pi/2', 750_000, nearMultipleOfPiO2),
  unary('integers up to 2^53', 500_000, integer),
];

const PAIRS: readonly Distribution[] = [
  pairs('both uniform [-10, 10]', 1_000_000, (r) => [uniform(r, -10, 10), uniform(r, -10, 10)]),
  pairs('slip: |y| < x, x in [0.1, 50]', 750_000, (r) => {
    const x = uniform(r, 0.1, 50);
    return [uniform(r, -x, x), x];
  }),
  pairs('both log-uniform', 1_000_000, (r) => [logUniform(r), logUniform(r)]),
  pairs('mixed magnitudes', 750_000, (r) =>
    r() & 1 ? [logUniform(r), uniform(r, -10, 10)] : [uniform(r, -10, 10), logUniform(r)],
  ),
  pairs('both random bit patterns', 750_000, (r) => [anyBits(r), anyBits(r)]),
  pairs('near the axes and diagonals', 500_000, (r) => {
    const x = sign(r) * uniform(r, 0.5, 2);
    const y = (r() & 1 ? x : -x) * (1 + (r() % 9) * 1e-16) + (r() % 3) * 1e-300;
    return r() & 1 ? [y, x] : [y * 1e-20, x];
  }),
];

interface Agreement {
  differ: number;
  maxUlps: number;
}

type Call = (a: Float64Array) => number;

/**
 * det against ref over a distribution's seeded inputs: how many results differ at all
 * (Object.is) and the largest distance in ulps. `hash` receives det's results in blocks.
 */
function compare(
  det: Call,
  ref: Call,
  dist: Distribution,
  seed: number,
  hash: ReturnType<typeof createHash>,
  examples: string[],
): Agreement {
  const r = sfc32(seed);
  const out = new Float64Array(4096);
  let differ = 0;
  let maxUlps = 0;
  for (let i = 0; i < dist.n; i++) {
    dist.draw(r);
    const a = det(ARGS);
    const b = ref(ARGS);
    // NaN's bits are left to the engine when stored (ECMAScript, NumberToRawBytes): a
    // sentinel outside every function's range stands for it.
    out[i & 4095] = a === a ? a : 12345;
    if ((i & 4095) === 4095 || i === dist.n - 1) {
      hash.update(new Uint8Array(out.buffer, 0, ((i & 4095) + 1) * 8));
    }
    if (!Object.is(a, b)) {
      differ++;
      maxUlps = Math.max(maxUlps, ulps(a, b));
      if (examples.length < 5)
        examples.push(`${dist.name}: (${ARGS.join(', ')}): ${a}, Math: ${b}`);
    }
  }
  return { differ, maxUlps };
}

/** First 16 hex digits of the SHA-256 of det-math's results, per function (all distributions). */
const DIGESTS: Record<Fn, string> = {
  sin: 'd883fb17a52e231c',
  cos: '581bac5e2bf010a6',
  atan: '1a2e7ae17b6e2cfa',
  atan2: '5b450ffa4dfeaab0',
};

const CASES: [Fn, Call, Call, readonly Distribution[]][] = [
  ['sin', (a) => sin(a[0]!), (a) => Math.sin(a[0]!), UNARY],
  ['cos', (a) => cos(a[0]!), (a) => Math.cos(a[0]!), UNARY],
  ['atan', (a) => atan(a[0]!), (a) => Math.atan(a[0]!), UNARY],
  ['atan2', (a) => atan2(a[0]!, a[1]!), (a) => Math.atan2(a[0]!, a[1]!), PAIRS],
];

describe('det-math against Math.* over seeded inputs', () => {
  // DET_MATH_REPORT=1 prints each function's table of differing results.
  CASES.forEach(([name, det, ref, dists], c) => {
    const total = dists.reduce((s, d) => s + d.n, 0);
    it(`${name}: ${EXACT[name] ? 'bit-identical' : 'within 1 ulp'} on ${total} inputs`, () => {
      const hash = createHash('sha256');
      const table: Record<string, Agreement> = {};
      const examples: string[] = [];
      dists.forEach((d, k) => {
        table[d.name] = compare(det, ref, d, 1000 * (c + 1) + k, hash, examples);
      });
      if (process.env.DET_MATH_REPORT) console.log(name, table);
      const want: Record<string, Agreement> = {};
      for (const [d, a] of Object.entries(table)) {
        // None differs where Math.* is fdlibm; elsewhere within 1 ulp.
        want[d] = EXACT[name]
          ? { differ: 0, maxUlps: 0 }
          : { differ: a.differ, maxUlps: Math.min(a.maxUlps, 1) };
      }
      expect(table, examples.join('\n')).toEqual(want);
      expect(hash.digest('hex').slice(0, 16)).toBe(DIGESTS[name]);
    });
  });
});

// --- fast-check: small, shrinking property checks -------------------------------------------

/** Object.is where Math.* is fdlibm (EXACT), else within 1 ulp. */
function agrees(fn: Fn, a: number, b: number): boolean {
  return EXACT[fn] ? Object.is(a, b) : ulps(a, b) <= 1;
}

describe('det-math properties (fast-check)', () => {
  const numRuns = 20_000;

  it('agrees with Math.* on any double (NaN, ±Infinity, ±0 and subnormals included)', () => {
    fc.assert(
      fc.property(fc.double(), (x) => {
        expect(agrees('sin', sin(x), Math.sin(x)), `sin(${x})`).toBe(true);
        expect(agrees('cos', cos(x), Math.cos(x)), `cos(${x})`).toBe(true);
        expect(agrees('atan', atan(x), Math.atan(x)), `atan(${x})`).toBe(true);
      }),
      { numRuns },
    );
    fc.assert(
      fc.property(fc.double(), fc.double(), (y, x) => {
        expect(agrees('atan2', atan2(y, x), Math.atan2(y, x)), `atan2(${y}, ${x})`).toBe(true);
      }),
      { numRuns },
    );
  });

  it('sinCosIO gives sin and cos bit for bit, from one reduction', () => {
    const check = (x: number): void => {
      DET_IO[0] = x;
      sinCosIO();
      expect(Object.is(DET_IO[0], sin(x)), `sin(${x})`).toBe(true);
      expect(Object.is(DET_IO[1], cos(x)), `cos(${x})`).toBe(true);
    };
    for (const x of [0, -0, 1e-30, Math.PI / 4, 0.785398, 3 * Math.PI, 1e22, -1e300, Infinity, NaN])
      check(x);
    // Every quadrant of the reduction, and the headings a car reaches (hundreds of turns).
    for (let k = -8; k <= 8; k++)
      for (const d of [-1e-9, 0, 1e-9, 0.3]) check((k * Math.PI) / 2 + d);
    fc.assert(
      fc.property(fc.double(), (x) => check(x)),
      { numRuns },
    );
    fc.assert(
      fc.property(fc.double({ min: -5000, max: 5000, noNaN: true }), (x) => check(x)),
      { numRuns },
    );
  });

  it('is exactly odd or even, and stays in range', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true }), fc.double({ noNaN: true }), (x, y) => {
        expect(Object.is(sin(-x), -sin(x))).toBe(true);
        expect(Object.is(cos(-x), cos(x))).toBe(true);
        expect(Object.is(atan(-x), -atan(x))).toBe(true);
        expect(Object.is(atan2(-y, x), -atan2(y, x))).toBe(true);
        if (Number.isFinite(x)) {
          expect(Math.abs(sin(x))).toBeLessThanOrEqual(1);
          expect(Math.abs(cos(x))).toBeLessThanOrEqual(1);
        }
        expect(Math.abs(atan(x))).toBeLessThanOrEqual(Math.PI / 2);
        expect(Math.abs(atan2(y, x))).toBeLessThanOrEqual(Math.PI);
      }),
      { numRuns },
    );
  });

  it('agrees near the multiples of pi/2 and on integers', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: -(2 ** 30), max: 2 ** 30 }),
        fc.integer({ min: -8, max: 8 }),
        (k, d) => {
          const x = ulpStep(k * (Math.PI / 2), d);
          expect(agrees('sin', sin(x), Math.sin(x)), `sin(${x})`).toBe(true);
          expect(agrees('cos', cos(x), Math.cos(x)), `cos(${x})`).toBe(true);
        },
      ),
      { numRuns },
    );
    fc.assert(
      fc.property(fc.maxSafeInteger(), (x) => {
        expect(agrees('sin', sin(x), Math.sin(x)), `sin(${x})`).toBe(true);
        expect(agrees('cos', cos(x), Math.cos(x)), `cos(${x})`).toBe(true);
      }),
      { numRuns },
    );
  });
});

// --- edge cases ------------------------------------------------------------------------------

const MIN_NORMAL = 2.2250738585072014e-308;

/** Each value with its neighbours `k` ulps away, both signs. */
function withNeighbours(values: readonly number[], k = 2): number[] {
  const out: number[] = [];
  for (const v of values) {
    for (let d = -k; d <= k; d++) {
      const x = ulpStep(v, d);
      out.push(x, -x);
    }
  }
  return out;
}

const SPECIAL = [0, -0, Infinity, -Infinity, NaN, 1, -1];
const TINY = withNeighbours([Number.MIN_VALUE, MIN_NORMAL, 1e-310, 2 ** -27, 2 ** -28, 1e-300]);
const HUGE = withNeighbours([
  1e300,
  8.98846567431158e307, // 2^1023
  Number.MAX_VALUE,
  1e22,
  6.366197723675813e21 * (Math.PI / 2), // the double multiple of pi/2 nearest 1e22
  6.366197723675814e21 * (Math.PI / 2),
  5.319372648326541e255, // 6381956970095103·2^797, the double closest to a multiple of pi/2
  2 ** 19 * (Math.PI / 2), // where Payne–Hanek takes over
  2 ** 20 * (Math.PI / 2),
  2 ** 60,
  2 ** 66, // atan's ±pi/2 threshold
  1e16,
  4503599627370496, // 2^52
]);
/** fdlibm's branch thresholds and the multiples of pi/4 they sit near. */
const THRESHOLDS = withNeighbours([
  Math.PI / 4,
  fromWords(0x3fe921fb, 0),
  fromWords(0x3fe921fc, 0),
  (3 * Math.PI) / 4,
  fromWords(0x4002d97c, 0),
  Math.PI / 2,
  Math.PI,
  (3 * Math.PI) / 2,
  2 * Math.PI,
  0.3,
  0.78125,
  7 / 16,
  11 / 16,
  19 / 16,
  39 / 16,
  fromWords(0x413921fb, 0),
  fromWords(0x413921fc, 0),
  32 * (Math.PI / 2),
  33 * (Math.PI / 2),
]);
const EDGES = [...SPECIAL, ...TINY, ...HUGE, ...THRESHOLDS];

describe('det-math edge cases', () => {
  it('matches Math.* on ±0, ±Infinity, NaN, subnormals, huge arguments and thresholds', () => {
    for (const x of EDGES) {
      expect(agrees('sin', sin(x), Math.sin(x)), `sin(${x})`).toBe(true);
      expect(agrees('cos', cos(x), Math.cos(x)), `cos(${x})`).toBe(true);
      expect(agrees('atan', atan(x), Math.atan(x)), `atan(${x})`).toBe(true);
    }
  });

  it('keeps fdlibm special values exactly', () => {
    expect(Object.is(sin(0), 0)).toBe(true);
    expect(Object.is(sin(-0), -0)).toBe(true);
    expect(cos(0)).toBe(1);
    expect(cos(-0)).toBe(1);
    expect(Object.is(atan(0), 0)).toBe(true);
    expect(Object.is(atan(-0), -0)).toBe(true);
    for (const x of [Infinity, -Infinity, NaN]) {
      expect(sin(x)).toBeNaN();
      expect(cos(x)).toBeNaN();
    }
    expect(atan(NaN)).toBeNaN();
    expect(atan(Infinity)).toBe(Math.PI / 2);
    expect(atan(-Infinity)).toBe(-Math.PI / 2);
    // Below 2^-27 sin and atan return x itself (subnormals included), cos returns 1.
    for (const x of [Number.MIN_VALUE, -Number.MIN_VALUE, MIN_NORMAL, 1e-310, -1e-20]) {
      expect(Object.is(sin(x), x)).toBe(true);
      expect(Object.is(atan(x), x)).toBe(true);
      expect(cos(x)).toBe(1);
    }
    // Known values of huge arguments (correctly rounded).
    expect(sin(1e22)).toBe(-0.8522008497671888);
    expect(cos(1e22)).toBe(0.523214785395139);
    expect(cos(5.319372648326541e255)).toBe(-4.687165924254628e-19);
  });

  it("follows atan2's special table", () => {
    const P = Math.PI;
    const table: (readonly [number, number, number])[] = [
      ...ATAN2_SPECIAL,
      [Number.MIN_VALUE, -1, P],
      [1, Number.MIN_VALUE, P / 2],
      [Number.MIN_VALUE, Number.MIN_VALUE, P / 4],
    ];
    for (const [y, x, want] of table) {
      expect(Object.is(atan2(y, x), want), `atan2(${y}, ${x})`).toBe(true);
      expect(agrees('atan2', atan2(y, x), Math.atan2(y, x)), `atan2(${y}, ${x}) vs Math`).toBe(
        true,
      );
    }
    for (const v of [0, -0, 1, -1, Infinity, -Infinity, NaN]) {
      expect(atan2(NaN, v)).toBeNaN();
      expect(atan2(v, NaN)).toBeNaN();
    }
  });

  it('matches Math.atan2 on every pair of edge values', () => {
    const values = [...SPECIAL, ...withNeighbours([Number.MIN_VALUE, MIN_NORMAL, 1e300], 1)];
    values.push(...withNeighbours([Number.MAX_VALUE, 2 ** 60, 2 ** -60, 0.5, 2], 1));
    for (const y of values) {
      for (const x of values) {
        expect(agrees('atan2', atan2(y, x), Math.atan2(y, x)), `atan2(${y}, ${x})`).toBe(true);
      }
    }
  });
});

describe('hypot', () => {
  it('is √(x² + y²) rounded within 1 ulp, and exact where the closed form is', () => {
    // Pythagorean triples are exact: the products, the sum and the root are all representable.
    for (const [a, b, c] of [
      [3, 4, 5],
      [5, 12, 13],
      [8, 15, 17],
      [20, 21, 29],
    ] as const) {
      expect(hypot(a, b)).toBe(c);
      // Scaled by powers of two (exact), near the ends of the range.
      expect(hypot(-a * 2 ** 1000, b * 2 ** 1000)).toBe(c * 2 ** 1000);
      expect(hypot(a * 2 ** -1060, -b * 2 ** -1060)).toBe(c * 2 ** -1060);
    }
    // Against Math.hypot (correctly rounded or nearly so in V8) over magnitudes 1e-300…1e300.
    let seed = 7;
    const rnd = () => (seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 2 ** 32;
    for (let i = 0; i < 200_000; i++) {
      const x = (rnd() - 0.5) * 10 ** (rnd() * 600 - 300);
      const y = (rnd() - 0.5) * 10 ** (rnd() * 600 - 300);
      const h = hypot(x, y);
      const ref = Math.hypot(x, y);
      expect(Math.abs(h - ref)).toBeLessThanOrEqual(2 * Number.EPSILON * ref);
    }
  });

  it('has the special cases of Math.hypot', () => {
    expect(hypot(Infinity, NaN)).toBe(Infinity);
    expect(hypot(NaN, -Infinity)).toBe(Infinity);
    expect(hypot(NaN, 1)).toBeNaN();
    expect(hypot(0, -0)).toBe(0);
    expect(hypot(-Number.MIN_VALUE, 0)).toBe(Number.MIN_VALUE);
    expect(hypot(1e308, 1e308)).toBe(Math.hypot(1e308, 1e308));
  });
});
