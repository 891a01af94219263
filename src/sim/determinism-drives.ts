/**
 * The drives of the cross-engine determinism test (issue 21, docs/model.md#determinism): each model
 * and feature of the step driven through a scripted or seeded drive, and a digest of every
 * number of the car's state after every step. The same module runs in Node, in QuickJS and in
 * the browsers (tests/determinism/), so it keeps to what every engine computes bit for bit:
 *
 * - no DOM, no Node APIs, no crypto, no clock: it is bundled into one script and evaluated
 *   where none of those exist (QuickJS has no `crypto`, the browsers no `node:crypto`);
 * - the controls come from + − × ÷ on integers and exact constants, and the random drive's
 *   numbers from a 32-bit integer generator (Math.imul): Math.sin or Math.random in a script
 *   would make the inputs, not the physics, differ between engines;
 * - the hash reads each double's IEEE 754 bits through a little-endian DataView (the byte order
 *   of a Uint32Array over a Float64Array is the CPU's) and mixes them as 32-bit words with
 *   Math.imul, whose result the language defines exactly. A word at a time, not a byte:
 *   QuickJS is an interpreter, and byte-wise FNV-1a over ~90 doubles a step cost more there
 *   than the step itself.
 *
 * Box2D's determinism test is the model: the same drives, hashed after every step, one pinned
 * digest per drive (its EXPECTED_HASH), asserted in every engine.
 */
import {
  type CarConfig,
  compileConfig,
} from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import {
  type CarState,
  type Controls,
  type InitialState,
  neutralControls,
  NO_GEAR_REQUEST,
} from '../../packages/car-physics-engine/src/physics/state';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import {
  applyPatch,
  parseParamPatch,
} from '../../packages/car-physics-engine/src/physics/validate';

/** The step length of every drive, s (the page's and the CLI's default). */
export const DRIVE_DT_S = 0.001;

/** Writes the controls of step `i` into `c`. */
export type ControlScript = (i: number, c: Controls) => void;

/** One drive: a car, where it starts, and the controls it gets at each step. */
export interface DeterminismDrive {
  /** Its name in the pinned digests. */
  readonly id: string;
  readonly preset: string;
  /** Validated like a scenario's `params` (packages/car-physics-engine/src/physics/validate.ts). */
  readonly patch: ParamPatch;
  readonly initial: Partial<InitialState>;
  /** Number of steps of DRIVE_DT_S. */
  readonly steps: number;
  /**
   * A fresh script for one run (a seeded one starts its generator anew): it writes the controls
   * of step `i` (0-based) into `c`, which holds the last step's, and clears a gear request it
   * made (a request is for one step).
   */
  readonly script: () => ControlScript;
}

/**
 * The scripted drive every model and feature gets (8 s): a launch at full throttle (wheelspin,
 * traction control, the automatic's shifts), a left–right weave at part throttle, a hard left
 * at full power (power oversteer, stability control), a handbrake turn, a full stop-brake
 * steering right (locked wheels, ABS), then a driver's shift to second and a light throttle.
 * Steering ramps are linear in the step index: exact in every engine.
 */
export function scriptedControls(i: number, c: Controls): void {
  c.gearRequest = NO_GEAR_REQUEST;
  c.handbrake = 0;
  c.brake = 0;
  if (i < 2000) {
    c.throttle = 1;
    c.steer = 0;
  } else if (i < 4000) {
    // A triangle wave, period 1 s, between −0.5 and 0.5.
    // Stryker disable next-line ArithmeticOperator: here i ≥ 2000, and i + 2000 differs from i − 2000 by 4000, a multiple of 1000, both ≥ 0: the same remainder.
    const p = (i - 2000) % 1000;
    c.throttle = 0.6;
    // Stryker disable next-line EqualityOperator: at p = 500 both branches give 0.5; `>=` is killed.
    c.steer = p < 500 ? -0.5 + p / 500 : 0.5 - (p - 500) / 500;
  } else if (i < 5000) {
    c.throttle = 1;
    c.steer = 0.8;
  } else if (i < 6000) {
    c.throttle = 0;
    c.handbrake = 1;
    c.steer = -0.5;
  } else if (i < 7500) {
    c.throttle = 0;
    c.brake = 1;
    c.steer = 0.3;
  } else {
    c.throttle = 0.4;
    c.steer = 0;
    if (i === 7500) c.gearRequest = 2;
  }
}

/** Length of the scripted drive, steps. */
const SCRIPTED_STEPS = 8000;

/**
 * A seeded random-steer drive into spins (8 s): every 0.4 s a new steering target of 0.6–1.0
 * lock to either side, reached at 1/100 per step, a new throttle of 0.5–1 and the handbrake
 * pulled for the stretch with a chance of 0.3. From 30 m/s in third the default car (seed
 * 20211) ends up sliding backwards. The generator is mulberry32 (Tommy Ettinger's, public
 * domain): 32-bit integer arithmetic only, and its numbers k / 2³² are exact doubles.
 */
export function randomSteer(seed: number): ControlScript {
  let a = seed | 0;
  const next = (): number => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  let target = 0;
  return (i, c) => {
    c.gearRequest = NO_GEAR_REQUEST;
    if (i % 400 === 0) {
      const u = next();
      target = u < 0.5 ? -0.6 - 0.8 * u : 0.6 + 0.8 * (u - 0.5);
      // Stryker disable next-line EqualityOperator: next() is k / 2³², never 0.3 (not a dyadic fraction), so `<=` is the same test; `>=` is killed.
      c.handbrake = next() < 0.3 ? 1 : 0;
      c.throttle = 0.5 + 0.5 * next();
    }
    c.brake = 0;
    const d = target - c.steer;
    // Stryker disable next-line EqualityOperator: at d = ±0.01 the clamp and d are the same number (`>=`, `<=`); the others are killed.
    c.steer += d > 0.01 ? 0.01 : d < -0.01 ? -0.01 : d;
  };
}

/** The drives, in the order of their pinned digests. */
export const DETERMINISM_DRIVES: readonly DeterminismDrive[] = [
  scripted('corvette-blend', {}),
  scripted('dynamic-lecture', { model: { lateral: 'dynamic' } }),
  scripted('kinematic', { model: { lateral: 'kinematic' } }),
  scripted('magic-formula', { model: { tyre: 'magicFormula' } }),
  scripted('mf-relaxation', {
    model: { tyre: 'magicFormula' },
    tyres: { relaxationLengthM: 0.3 },
  }),
  scripted('aids-limited-slip', {
    aids: { abs: true, tcs: true, esc: true },
    drivetrain: { differential: 'limitedSlip' },
  }),
  scripted('awd-locked-centre', { drivetrain: { layout: 'awd', centreDifferential: 'locked' } }),
  {
    id: 'random-steer-spins',
    preset: 'corvette',
    patch: {},
    initial: { speedMps: 30, gear: 3 },
    steps: 8000,
    script: () => randomSteer(20211),
  },
];

function scripted(id: string, patch: ParamPatch): DeterminismDrive {
  return {
    id,
    preset: 'corvette',
    patch,
    initial: { speedMps: 10, gear: 1 },
    steps: SCRIPTED_STEPS,
    script: () => scriptedControls,
  };
}

/**
 * A 64-bit digest of a stream of doubles: two 32-bit lanes over the same words, one
 * MurmurHash3's body (x86_32), the other xxHash32's round, each finished with MurmurHash3's
 * fmix32 and the word count. Not a cryptographic hash: it only has to tell two runs apart that
 * differ in any bit of any number, which either lane alone does but for a 2⁻³² chance.
 */
export class DoubleHasher {
  private readonly bytes = new DataView(new ArrayBuffer(8));
  private a = 0x9747b28c;
  private b = 0x165667b1;
  private words = 0;

  /** Adds one double's bits; every NaN counts as the same one (engines may pick any NaN's bits). */
  add(v: number): void {
    if (v !== v) {
      this.word(0);
      this.word(0x7ff80000);
      return;
    }
    this.bytes.setFloat64(0, v, true);
    this.word(this.bytes.getUint32(0, true));
    this.word(this.bytes.getUint32(4, true));
  }

  private word(w: number): void {
    let k = Math.imul(w, 0xcc9e2d51);
    k = (k << 15) | (k >>> 17);
    k = Math.imul(k, 0x1b873593);
    let a = this.a ^ k;
    a = (a << 13) | (a >>> 19);
    this.a = (Math.imul(a, 5) + 0xe6546b64) | 0;
    let b = (this.b + Math.imul(w, 0x85ebca77)) | 0;
    b = (b << 13) | (b >>> 19);
    this.b = Math.imul(b, 0x9e3779b1);
    this.words++;
  }

  /** The digest so far: 16 hex digits. */
  hex(): string {
    return hex32(fmix32(this.a ^ this.words)) + hex32(fmix32(this.b ^ this.words));
  }
}

function fmix32(h: number): number {
  h ^= h >>> 16;
  h = Math.imul(h, 0x85ebca6b);
  h ^= h >>> 13;
  h = Math.imul(h, 0xc2b2ae35);
  return h ^ (h >>> 16);
}

function hex32(h: number): string {
  return (h >>> 0).toString(16).padStart(8, '0');
}

/**
 * Adds every number of the state to `h`, in `keys`' order: scalars and every element of the
 * per-wheel arrays. A field of any other kind throws: a new field must not go unhashed.
 */
export function hashState(h: DoubleHasher, s: CarState, keys: readonly string[]): void {
  const rec = s as unknown as Record<string, unknown>;
  for (const key of keys) {
    const v = rec[key];
    if (typeof v === 'number') h.add(v);
    else if (v instanceof Float64Array) for (let k = 0; k < v.length; k++) h.add(v[k]!);
    else throw new Error(`state field ${key} is neither a number nor a Float64Array`);
  }
}

/** The car of a drive, compiled. */
export function driveConfig(d: DeterminismDrive): CarConfig {
  return compileConfig(applyPatch(presetParams(d.preset), parseParamPatch(d.patch)));
}

/** What a drive ends with: its digest and the final state. */
export interface DriveResult {
  readonly digest: string;
  readonly state: CarState;
}

/**
 * Runs a drive and hashes every number of the state after every step (the fields in sorted
 * order, so that the digest does not rest on property order). `each`, if given, sees the state
 * after each step (the Node tests' checks; the other engines pass none).
 */
export function runDrive(
  d: DeterminismDrive,
  each?: (s: CarState, i: number) => void,
): DriveResult {
  const cfg = driveConfig(d);
  const s = createState(cfg, d.initial);
  const keys = Object.keys(s).sort();
  const c = neutralControls();
  const h = new DoubleHasher();
  const script = d.script();
  for (let i = 0; i < d.steps; i++) {
    script(i, c);
    step(s, c, cfg, DRIVE_DT_S);
    hashState(h, s, keys);
    each?.(s, i);
  }
  if (Object.keys(s).length !== keys.length) throw new Error('the step added a state field');
  return { digest: h.hex(), state: s };
}

/** Every drive's digest by id: what each engine's test compares with the pinned ones. */
export function driveDigests(): Record<string, string> {
  const out: Record<string, string> = {};
  for (const d of DETERMINISM_DRIVES) out[d.id] = runDrive(d).digest;
  return out;
}
