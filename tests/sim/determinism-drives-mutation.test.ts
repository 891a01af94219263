/**
 * The determinism drives' parts case by case (src/sim/determinism-drives.ts; issue 26,
 * mutation testing), cheaply (tests/determinism/node.test.ts runs the whole drives against
 * their pinned digests): the scripted controls at each phase and its edges, the random drive's
 * generator against mulberry32 written out in BigInt arithmetic mod 2³², its targets, throttle,
 * handbrake and steering ramp, DoubleHasher against both lanes and the finish written out in
 * BigInt, its NaN rule, hashState's order and refusal, and runDrive on short drives hashed
 * by hand.
 */
import { beforeEach, describe, expect, it, vi } from 'vitest';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  type CarState,
  type Controls,
  NO_GEAR_REQUEST,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import type { DeterminismDrive } from '../../src/sim/determinism-drives';
import type * as Drives from '../../src/sim/determinism-drives';

// The module is loaded afresh for each test: its drives are built when it loads, and Stryker
// 9.6.1's vitest runner switches a mutant on only after the test files' imports
// (stryker-js #6144).
let D: typeof Drives;
beforeEach(async () => {
  vi.resetModules();
  D = await import('../../src/sim/determinism-drives');
});

const M32 = 0xffffffffn;
const u32 = (x: bigint) => x & M32;
const rotl = (x: bigint, r: bigint) => u32((x << r) | (x >> (32n - r)));
const mul = (a: bigint, b: bigint) => u32(a * b);

/** mulberry32 in BigInt: the same recurrence, every product and sum taken mod 2³². */
function mulberry(seed: number): () => number {
  let a = BigInt(seed >>> 0);
  return () => {
    a = u32(a + 0x6d2b79f5n);
    let t = mul(a ^ (a >> 15n), 1n | a);
    t = u32(t + mul(t ^ (t >> 7n), 61n | t)) ^ t;
    return Number(u32(t ^ (t >> 14n))) / 4294967296;
  };
}

function fmix(h: bigint): bigint {
  h ^= h >> 16n;
  h = mul(h, 0x85ebca6bn);
  h ^= h >> 13n;
  h = mul(h, 0xc2b2ae35n);
  return h ^ (h >> 16n);
}

/** Both lanes over 32-bit words, and the digest, in BigInt. */
function referenceDigest(words: readonly number[]): string {
  let a = 0x9747b28cn;
  let b = 0x165667b1n;
  for (const w of words) {
    const k = mul(rotl(mul(BigInt(w), 0xcc9e2d51n), 15n), 0x1b873593n);
    a = u32(mul(rotl(a ^ k, 13n), 5n) + 0xe6546b64n);
    b = mul(rotl(u32(b + mul(BigInt(w), 0x85ebca77n)), 13n), 0x9e3779b1n);
  }
  const n = BigInt(words.length);
  const hex = (h: bigint) => h.toString(16).padStart(8, '0');
  return hex(fmix(a ^ n)) + hex(fmix(b ^ n));
}

/** A double's two 32-bit words, low first (NaN as the canonical quiet NaN). */
function wordsOf(v: number): [number, number] {
  if (Number.isNaN(v)) return [0, 0x7ff80000];
  const dv = new DataView(new ArrayBuffer(8));
  dv.setFloat64(0, v, true);
  return [dv.getUint32(0, true), dv.getUint32(4, true)];
}

const hashOf = (vs: readonly number[]) => {
  const h = new D.DoubleHasher();
  for (const v of vs) h.add(v);
  return h.hex();
};

describe('scriptedControls', () => {
  const at = (i: number, from: Partial<Controls> = {}) => {
    const c = { ...neutralControls(), ...from };
    D.scriptedControls(i, c);
    return c;
  };
  const none = { gearRequest: NO_GEAR_REQUEST };

  it('launch (0 … 1999): full throttle, straight, no brake nor handbrake', () => {
    for (const i of [0, 1999]) {
      expect(at(i, { brake: 1, handbrake: 1, steer: 0.7, gearRequest: 3 })).toEqual({
        ...neutralControls(),
        ...none,
        throttle: 1,
        steer: 0,
        brake: 0,
        handbrake: 0,
      });
    }
  });

  it('weave (2000 … 3999): 0.6 throttle, a triangle of period 1000 steps between ∓0.5', () => {
    const steer = (i: number) => at(i).steer;
    expect(at(2000).throttle).toBe(0.6);
    expect(steer(2000)).toBe(-0.5);
    expect(steer(2250)).toBe(0);
    expect(steer(2499)).toBeCloseTo(0.498, 12);
    expect(steer(2500)).toBe(0.5);
    expect(steer(2750)).toBe(0);
    expect(steer(2999)).toBeCloseTo(-0.498, 12);
    expect(steer(3000)).toBe(-0.5);
    expect(steer(3999)).toBeCloseTo(-0.498, 12);
    expect([at(3999).brake, at(3999).handbrake]).toEqual([0, 0]);
  });

  it('hard left (4000 … 4999), handbrake turn (5000 … 5999), stop (6000 … 7499)', () => {
    for (const i of [4000, 4999])
      expect(at(i)).toMatchObject({ throttle: 1, steer: 0.8, brake: 0 });
    for (const i of [5000, 5999]) {
      expect(at(i)).toMatchObject({ throttle: 0, handbrake: 1, steer: -0.5, brake: 0 });
    }
    for (const i of [6000, 7499]) {
      expect(at(i, { handbrake: 1 })).toMatchObject({
        throttle: 0,
        brake: 1,
        steer: 0.3,
        handbrake: 0,
      });
    }
  });

  it('the driver’s shift to second at 7500 only, then a light throttle', () => {
    expect(at(7500)).toMatchObject({ throttle: 0.4, steer: 0, brake: 0, gearRequest: 2 });
    expect(at(7501, { gearRequest: 2 })).toMatchObject({
      throttle: 0.4,
      gearRequest: NO_GEAR_REQUEST,
    });
    expect(at(7999).gearRequest).toBe(NO_GEAR_REQUEST);
  });
});

describe('randomSteer', () => {
  it('draws target, handbrake and throttle from mulberry32 every 400 steps', () => {
    for (const seed of [20211, 1, 0, -5, 0x7fffffff]) {
      const r = mulberry(seed);
      const script = D.randomSteer(seed);
      const c = neutralControls();
      for (let i = 0; i < 1200; i++) {
        const before = c.steer;
        c.gearRequest = 4;
        script(i, c);
        expect(c.gearRequest).toBe(NO_GEAR_REQUEST);
        expect(c.brake).toBe(0);
        if (i % 400 === 0) {
          const u = r();
          const target = u < 0.5 ? -0.6 - 0.8 * u : 0.6 + 0.8 * (u - 0.5);
          const hb = r() < 0.3 ? 1 : 0;
          const thr = 0.5 + 0.5 * r();
          expect([c.handbrake, c.throttle]).toEqual([hb, thr]);
          expect(Math.abs(target)).toBeGreaterThanOrEqual(0.6);
          expect(Math.abs(target)).toBeLessThanOrEqual(1);
          // The ramp towards the target: at most 0.01 a step.
          const d = target - before;
          expect(c.steer).toBe(before + Math.max(-0.01, Math.min(0.01, d)));
        }
      }
    }
  });

  it('ramps 0.01 a step to the target and then holds it exactly', () => {
    const script = D.randomSteer(20211);
    const u = mulberry(20211)();
    const target = u < 0.5 ? -0.6 - 0.8 * u : 0.6 + 0.8 * (u - 0.5);
    const c = neutralControls();
    const steers: number[] = [];
    for (let i = 0; i < 399; i++) {
      script(i, c);
      steers.push(c.steer);
    }
    const sign = Math.sign(target);
    expect(steers[0]).toBe(0.01 * sign);
    expect(steers[1]).toBe(0.02 * sign);
    const reach = Math.ceil(Math.abs(target) / 0.01);
    expect(steers[reach + 5]).toBe(target);
    expect(steers[398]).toBe(target);
    for (let k = 1; k < steers.length; k++) {
      expect(Math.abs(steers[k]! - steers[k - 1]!)).toBeLessThanOrEqual(0.01 + 1e-15);
    }
  });

  it('reaches each seed’s first target by hand, left and right', () => {
    let left = 0;
    let right = 0;
    for (let seed = 1; seed <= 12; seed++) {
      const u = mulberry(seed)();
      const target = u < 0.5 ? -0.6 - 0.8 * u : 0.6 + 0.8 * (u - 0.5);
      if (target < 0) left++;
      else right++;
      const script = D.randomSteer(seed);
      const c = neutralControls();
      for (let i = 0; i < 399; i++) script(i, c);
      expect(c.steer).toBeCloseTo(target, 12);
    }
    expect(left).toBeGreaterThan(0);
    expect(right).toBeGreaterThan(0);
  });

  it('a steer just inside 0.01 of the target goes to it in one step, either side', () => {
    const script = D.randomSteer(20211);
    const u = mulberry(20211)();
    const target = u < 0.5 ? -0.6 - 0.8 * u : 0.6 + 0.8 * (u - 0.5);
    for (const off of [0.005, -0.005, 0.01, -0.01]) {
      const s = D.randomSteer(20211);
      const c = { ...neutralControls(), steer: target + off };
      s(0, c);
      expect(c.steer).toBeCloseTo(target, 12);
    }
    expect(script).toBeTypeOf('function');
  });
});

describe('DoubleHasher', () => {
  it('is both lanes and the finish, as written out in BigInt, on any doubles', () => {
    const values = [0, -0, 1, -1.5, Math.PI, 1e-310, -1e300, Infinity, -Infinity, 2 ** 53, 0.1];
    const r = mulberry(7);
    for (let k = 0; k < 40; k++) values.push((r() - 0.5) * 10 ** Math.floor(r() * 20 - 10));
    for (let n = 0; n <= values.length; n += 7) {
      const vs = values.slice(0, n);
      expect(hashOf(vs)).toBe(referenceDigest(vs.flatMap(wordsOf)));
    }
    expect(new D.DoubleHasher().hex()).toBe(referenceDigest([]));
    expect(hashOf([])).toMatch(/^[0-9a-f]{16}$/);
  });

  it('every NaN counts as the canonical quiet NaN; 0 and −0 differ', () => {
    const dv = new DataView(new ArrayBuffer(8));
    dv.setUint32(0, 0x12345, true);
    dv.setUint32(4, 0xfff00001, true);
    const oddNaN = dv.getFloat64(0, true);
    expect(hashOf([oddNaN, 1])).toBe(hashOf([Number.NaN, 1]));
    expect(hashOf([Number.NaN])).toBe(referenceDigest([0, 0x7ff80000]));
    expect(hashOf([0])).not.toBe(hashOf([-0]));
    expect(hashOf([1, 2])).not.toBe(hashOf([2, 1]));
  });
});

describe('hashState', () => {
  it('adds scalars and every element of the arrays in the keys’ order, and refuses others', () => {
    const s = { a: 1.5, w: Float64Array.of(2, 3), z: -4 } as unknown as CarState;
    const h = new D.DoubleHasher();
    D.hashState(h, s, ['z', 'w', 'a']);
    expect(h.hex()).toBe(hashOf([-4, 2, 3, 1.5]));
    const bad = { a: 1, flag: true } as unknown as CarState;
    expect(() => D.hashState(new D.DoubleHasher(), bad, ['a', 'flag'])).toThrow(
      new Error('state field flag is neither a number nor a Float64Array'),
    );
    expect(() => D.hashState(new D.DoubleHasher(), bad, ['missing'])).toThrow(
      'state field missing is neither a number nor a Float64Array',
    );
  });
});

describe('the drives', () => {
  it('are the eight pinned ones: the scripted drive on seven setups and the random one', () => {
    expect(D.DRIVE_DT_S).toBe(0.001);
    expect(D.DETERMINISM_DRIVES.map((d) => d.id)).toEqual([
      'corvette-blend',
      'dynamic-lecture',
      'kinematic',
      'magic-formula',
      'mf-relaxation',
      'aids-limited-slip',
      'awd-locked-centre',
      'random-steer-spins',
    ]);
    for (const d of D.DETERMINISM_DRIVES.slice(0, 7)) {
      expect([d.preset, d.steps, d.initial, d.script()]).toEqual([
        'corvette',
        8000,
        { speedMps: 10, gear: 1 },
        D.scriptedControls,
      ]);
    }
    const rnd = D.DETERMINISM_DRIVES[7]!;
    expect([rnd.preset, rnd.steps, rnd.initial, rnd.patch]).toEqual([
      'corvette',
      8000,
      { speedMps: 30, gear: 3 },
      {},
    ]);
    // A fresh generator each time, seeded 20211.
    const a = rnd.script();
    const b = rnd.script();
    const ref = D.randomSteer(20211);
    const ca = neutralControls();
    const cb = neutralControls();
    const cr = neutralControls();
    for (let i = 0; i < 801; i++) {
      a(i, ca);
      ref(i, cr);
      expect(ca).toEqual(cr);
    }
    b(0, cb);
    const first = neutralControls();
    D.randomSteer(20211)(0, first);
    expect(cb).toEqual(first);
  });

  it('each setup is the corvette with its patch', () => {
    const base = presetParams('corvette');
    const cfg = (id: string) =>
      D.driveConfig(D.DETERMINISM_DRIVES.find((d) => d.id === id)!).params;
    expect(cfg('corvette-blend')).toEqual(base);
    expect(cfg('dynamic-lecture').model.lateral).toBe('dynamic');
    expect(cfg('kinematic').model.lateral).toBe('kinematic');
    expect(cfg('magic-formula').model.tyre).toBe('magicFormula');
    expect(cfg('mf-relaxation').model.tyre).toBe('magicFormula');
    expect(cfg('mf-relaxation').tyres.relaxationLengthM).toBe(0.3);
    expect(cfg('aids-limited-slip').aids).toMatchObject({ abs: true, tcs: true, esc: true });
    expect(cfg('aids-limited-slip').drivetrain.differential).toBe('limitedSlip');
    expect(cfg('awd-locked-centre').drivetrain).toMatchObject({
      layout: 'awd',
      centreDifferential: 'locked',
    });
    expect(cfg('random-steer-spins')).toEqual(base);
  });
});

describe('runDrive', () => {
  const short = (
    steps: number,
    script: () => (i: number, c: Controls) => void,
  ): DeterminismDrive => ({
    id: 'short',
    preset: 'hatchback',
    patch: {},
    initial: { speedMps: 5, gear: 2 },
    steps,
    script,
  });

  it('hashes every field, in sorted order, after every step, and ends on the state', () => {
    const script = () => (i: number, c: Controls) => {
      c.throttle = i / 10;
      c.steer = 0.1;
    };
    const d = short(7, script);
    const seen: number[] = [];
    const r = D.runDrive(d, (_s, i) => seen.push(i));
    expect(seen).toEqual([0, 1, 2, 3, 4, 5, 6]);
    // By hand: the same steps, every number of every state hashed in sorted key order.
    const cfg = D.driveConfig(d);
    const s = createState(cfg, d.initial);
    const keys = Object.keys(s).sort();
    const c = neutralControls();
    const vs: number[] = [];
    for (let i = 0; i < 7; i++) {
      script()(i, c);
      step(s, c, cfg, 0.001);
      for (const k of keys) {
        const v = (s as unknown as Record<string, number | Float64Array>)[k]!;
        if (typeof v === 'number') vs.push(v);
        else vs.push(...v);
      }
    }
    expect(r.digest).toBe(referenceDigest(vs.flatMap(wordsOf)));
    expect(r.state).toEqual(s);
  });

  it('runs without a per-step callback, to the same digest', () => {
    const script = () => (i: number, c: Controls) => {
      c.throttle = 0.5;
      c.steer = i / 100;
    };
    const withEach = D.runDrive(short(5, script), () => {}).digest;
    expect(D.runDrive(short(5, script)).digest).toBe(withEach);
  });

  it('no steps: the empty digest and the start state', () => {
    const d = short(0, () => () => {});
    const r = D.runDrive(d);
    expect(r.digest).toBe(referenceDigest([]));
    expect(r.state).toEqual(createState(D.driveConfig(d), d.initial));
  });

  it('refuses a state that gained a field on the way', () => {
    const d = short(2, () => () => {});
    expect(() =>
      D.runDrive(d, (s) => {
        (s as unknown as Record<string, number>).extra = 1;
      }),
    ).toThrow(new Error('the step added a state field'));
  });
});
