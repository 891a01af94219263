/**
 * The determinism drives in Node (issue 21, docs/model.md#determinism): each drive's digest equals
 * its pinned one; the drives do what they are there for (each feature acts, the random drive
 * spins); and the digest can fail: one ulp of one control at one step, or one bit of one
 * number, changes it. The other engines' tests (quickjs, chromium, firefox) compare the same
 * bundle's digests with the same pins.
 */
import { describe, expect, it } from 'vitest';
import type { CarState, Controls } from '../../packages/car-physics-engine/src/physics/state';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import {
  DETERMINISM_DRIVES,
  type DeterminismDrive,
  DoubleHasher,
  driveConfig,
  driveDigests,
  hashState,
  runDrive,
} from '../../src/sim/determinism-drives';
import { EXPECTED_DIGESTS } from './expected-digests';

function drive(id: string): DeterminismDrive {
  const d = DETERMINISM_DRIVES.find((x) => x.id === id);
  if (!d) throw new Error(`no drive ${id}`);
  return d;
}

/** The largest value of `f` over every step of drive `id`. */
function most(id: string, f: (s: CarState) => number): number {
  let m = -Infinity;
  runDrive(drive(id), (s) => {
    m = Math.max(m, f(s));
  });
  return m;
}

/** The next double above `v` (v > 0). */
function nextUp(v: number): number {
  const b = new DataView(new ArrayBuffer(8));
  b.setFloat64(0, v);
  b.setBigUint64(0, b.getBigUint64(0) + 1n);
  return b.getFloat64(0);
}

describe('determinism drives in Node', () => {
  it('give the pinned digest for every drive', () => {
    expect(driveDigests()).toEqual(EXPECTED_DIGESTS);
  });

  it('give the same digests when run again after other drives (no state left in modules)', () => {
    const d = drive('random-steer-spins');
    const first = runDrive(d).digest;
    runDrive(drive('mf-relaxation'));
    runDrive(drive('aids-limited-slip'));
    expect(runDrive(d).digest).toBe(first);
  });

  it('change when one control moves by one ulp at one step', () => {
    for (const id of ['corvette-blend', 'random-steer-spins']) {
      const d = drive(id);
      const nudged: DeterminismDrive = {
        ...d,
        script: () => {
          const inner = d.script();
          return (i: number, c: Controls) => {
            inner(i, c);
            if (i === 2500) c.throttle = nextUp(c.throttle);
          };
        },
      };
      // The nudge reaches the step: the applied throttle differs by exactly one ulp.
      const applied = (dr: DeterminismDrive): number => {
        let t = NaN;
        runDrive(dr, (s, i) => {
          if (i === 2500) t = s.throttle;
        });
        return t;
      };
      const plain = applied(d);
      expect(plain).toBeGreaterThan(0);
      expect(applied(nudged)).toBe(nextUp(plain));
      expect(runDrive(nudged).digest).not.toBe(EXPECTED_DIGESTS[id]);
    }
  });

  it('hash every bit: 0 and −0 differ, one bit of one wheel differs, NaNs are all one', () => {
    const digest = (...vs: number[]): string => {
      const h = new DoubleHasher();
      for (const v of vs) h.add(v);
      return h.hex();
    };
    expect(digest(0)).not.toBe(digest(-0));
    expect(digest(1, 2)).not.toBe(digest(2, 1));
    expect(digest(1)).not.toBe(digest(1, 0));
    expect(digest(1)).not.toBe(digest(nextUp(1)));
    expect(digest(NaN)).toBe(digest(-NaN));
    expect(digest(0)).toMatch(/^[0-9a-f]{16}$/);

    const cfg = driveConfig(drive('corvette-blend'));
    const s = createState(cfg);
    const keys = Object.keys(s).sort();
    const of = (st: CarState): string => {
      const h = new DoubleHasher();
      hashState(h, st, keys);
      return h.hex();
    };
    const before = of(s);
    s.wheelOmegaRadps[3] = nextUp(1);
    const a = of(s);
    s.wheelOmegaRadps[3] = 1;
    expect(a).not.toBe(before);
    expect(of(s)).not.toBe(a);
  });

  it('exercise what each drive is for', () => {
    // Past the peak: every scripted drive slides (its body's slip angle over 45° at speed).
    const slip = (s: CarState): number =>
      Math.hypot(s.vLongMps, s.vLatMps) > 3 ? Math.abs(Math.atan2(s.vLatMps, s.vLongMps)) : 0;
    expect(most('corvette-blend', slip)).toBeGreaterThan(Math.PI / 4);
    expect(most('magic-formula', slip)).toBeGreaterThan(Math.PI / 4);
    // The random-steer drive spins: the car ends up sliding backwards.
    expect(most('random-steer-spins', slip)).toBeGreaterThan((3 * Math.PI) / 4);
    // The automatic and the driver's shift.
    expect(most('corvette-blend', (s) => s.gear)).toBeGreaterThanOrEqual(3);
    // Every aid acts in the aids drive, none in the plain one.
    for (const f of ['absActive', 'tcsActive', 'escActive'] as const) {
      expect(most('aids-limited-slip', (s) => s[f])).toBeGreaterThan(0.5);
      expect(most('corvette-blend', (s) => s[f])).toBe(0);
    }
    // The limited-slip differential splits the rear torque unequally.
    expect(
      most('aids-limited-slip', (s) => Math.abs(s.driveTorqueNm[2]! - s.driveTorqueNm[3]!)),
    ).toBeGreaterThan(1);
    // Relaxation carries a transient slip; all-wheel drive drives the front wheels.
    expect(most('mf-relaxation', (s) => Math.abs(s.relaxedSlipTan[0]!))).toBeGreaterThan(0);
    expect(most('magic-formula', (s) => Math.abs(s.relaxedSlipTan[0]!))).toBe(0);
    expect(most('awd-locked-centre', (s) => s.driveTorqueNm[0]!)).toBeGreaterThan(10);
    expect(most('corvette-blend', (s) => Math.abs(s.driveTorqueNm[0]!))).toBe(0);
    // The kinematic model has no slip angles.
    expect(most('kinematic', (s) => Math.abs(s.slipAngleFrontRad))).toBe(0);
  });
});
