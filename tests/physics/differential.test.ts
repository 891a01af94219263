/**
 * Differentials beyond the lecture's open one: a locked axle's wheels turn together at every
 * step, an open one's driven wheels get equal torque, a limited-slip one's torque difference
 * stays within preload + locking ratio × |input torque|; and what a user sees in a turn: at the
 * limit under power the open diff's unloaded inner wheel spins up while the locked one drives the
 * outer wheel; with grip at part throttle the locked axle over-drives the inner wheel (a moment
 * against the turn). A locked axle is solved as a constraint: on a straight line it is the open
 * axle at any step, and it never makes energy.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import { shiftTo } from '../../packages/car-physics-engine/src/physics/gearbox';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { car, coastingEnergyGainJ, controls, drive, start, stateNumbers } from './helpers';

/** Pedal and wheel positions in tenths (fc.double leans to tiny values: straight-line drives). */
const tenths = (min: number, max: number) =>
  fc.integer({ min: min * 10, max: max * 10 }).map((v) => v / 10);
const phase = fc.record({
  n: fc.integer({ min: 20, max: 1500 }),
  throttle: fc.oneof(fc.constant(1), tenths(0, 1)),
  brake: fc.oneof(fc.constant(0), fc.constant(0), tenths(0, 1)),
  steer: tenths(-1, 1),
  handbrake: fc.constantFrom(0, 0, 0, 1),
  gear: fc.option(fc.integer({ min: -1, max: 4 }), { freq: 4 }),
});
const driveArb = fc.record({
  tyre: fc.constantFrom('lecture' as const, 'magicFormula' as const),
  layout: fc.constantFrom('rwd' as const, 'fwd' as const),
  dt: fc.constantFrom(0.001, 1 / 60, 1 / 30),
  speedMps: fc.integer({ min: -5, max: 40 }),
  phases: fc.array(phase, { minLength: 1, maxLength: 5 }),
});
type Drive = typeof driveArb extends fc.Arbitrary<infer T> ? T : never;

/** Runs a random drive and calls `check` after every step. */
function run(d: Drive, patch: ParamPatch, check: (s: CarState, cfg: CarConfig) => void): void {
  const cfg = car('corvette', {
    ...patch,
    model: { tyre: d.tyre, lateral: 'dynamic' },
    drivetrain: { ...patch.drivetrain, layout: d.layout },
  });
  const s = start(cfg, { speedMps: d.speedMps, gear: 1 });
  for (const ph of d.phases) {
    if (ph.gear !== null) shiftTo(s, cfg, ph.gear);
    const c = controls(ph);
    for (let i = 0; i < ph.n; i++) {
      step(s, c, cfg, d.dt);
      check(s, cfg);
    }
  }
  expect(stateNumbers(s).every(Number.isFinite)).toBe(true);
}

/** The driven axle's wheel indices. */
const driven = (cfg: CarConfig): [number, number] =>
  cfg.params.drivetrain.layout === 'fwd' ? [0, 1] : [2, 3];

describe('differentials', () => {
  it('open: the driven wheels get equal torque at every step', () => {
    fc.assert(
      fc.property(driveArb, (d) => {
        run(d, { drivetrain: { differential: 'open' } }, (s, cfg) => {
          const [a, b] = driven(cfg);
          expect(s.driveTorqueNm[a]).toBe(s.driveTorqueNm[b]);
        });
      }),
      { numRuns: 25, seed: 9 },
    );
  });

  it('locked: the driven wheels turn at the same speed at every step, at any dt', () => {
    fc.assert(
      fc.property(driveArb, (d) => {
        run(d, { drivetrain: { differential: 'locked' } }, (s, cfg) => {
          const [a, b] = driven(cfg);
          expect(s.wheelOmegaRadps[a]).toBe(s.wheelOmegaRadps[b]);
        });
      }),
      { numRuns: 25, seed: 10 },
    );
  });

  it('limited slip: the torque difference never exceeds preload + ratio × |input torque|', () => {
    let atBound = 0;
    let heldWithDifference = 0;
    fc.assert(
      fc.property(driveArb, (d) => {
        const preload = 80;
        const ratio = 0.2;
        run(
          d,
          {
            drivetrain: {
              differential: 'limitedSlip',
              lsdPreloadNm: preload,
              lsdLockingRatio: ratio,
            },
          },
          (s, cfg) => {
            const [a, b] = driven(cfg);
            const ta = s.driveTorqueNm[a]!;
            const tb = s.driveTorqueNm[b]!;
            const bound = preload + ratio * Math.abs(ta + tb);
            const diff = Math.abs(ta - tb);
            expect(diff).toBeLessThanOrEqual(bound * (1 + 1e-9) + 1e-9);
            if (diff > 0.999 * bound) atBound++;
            else if (diff > 1 && s.wheelOmegaRadps[a] === s.wheelOmegaRadps[b])
              heldWithDifference++;
          },
        );
      }),
      { numRuns: 25, seed: 11 },
    );
    // Both regimes happen: clutches slipping at their bound, and holding the wheels together.
    expect(atBound).toBeGreaterThan(100);
    expect(heldWithDifference).toBeGreaterThan(100);
  });

  /** A left turn in 1st gear, on the dynamic model: the rear-left wheel is the inner one. */
  const turn = (
    differential: 'open' | 'locked' | 'limitedSlip',
    throttle: number,
    steer: number,
    speedMps: number,
  ) => {
    const cfg = car('corvette', {
      model: { lateral: 'dynamic' },
      drivetrain: { differential, lsdPreloadNm: 50, lsdLockingRatio: 0.15 },
      gearbox: { autoShift: false },
    });
    const s = start(cfg, { speedMps, gear: 1 });
    drive(s, cfg, controls({ throttle, steer }), 1.5);
    return {
      innerSlip: s.slipRatio[2]!,
      innerN: s.tyreForceLongN[2]!,
      outerN: s.tyreForceLongN[3]!,
    };
  };

  it('at the limit under power: open spins the inner wheel, locked drives the outer, LSD between', () => {
    const open = turn('open', 0.5, 0.3, 9);
    const lsd = turn('limitedSlip', 0.5, 0.3, 9);
    const locked = turn('locked', 0.5, 0.3, 9);
    // The unloaded inner wheel spins up where nothing holds it to its partner.
    expect(open.innerSlip).toBeGreaterThan(2 * lsd.innerSlip);
    expect(lsd.innerSlip).toBeGreaterThan(locked.innerSlip);
    // The torque the inner wheel cannot use goes to the outer one, as far as the diff allows.
    expect(locked.outerN).toBeGreaterThan(lsd.outerN);
    expect(lsd.outerN).toBeGreaterThan(open.outerN);
  });

  it('in a part-throttle turn with grip: a locked axle pushes wide (inner tyre drives harder)', () => {
    // Both wheels turn at one speed but the inner one covers less ground: it is over-driven,
    // the outer one held back, a yaw moment against the turn. The open diff splits evenly.
    const open = turn('open', 0.3, 0.4, 8);
    const lsd = turn('limitedSlip', 0.3, 0.4, 8);
    const locked = turn('locked', 0.3, 0.4, 8);
    const sum = open.innerN + open.outerN;
    expect(Math.abs(open.innerN - open.outerN)).toBeLessThan(0.02 * sum);
    expect(locked.innerN - locked.outerN).toBeGreaterThan(0.3 * sum);
    expect(lsd.innerN - lsd.outerN).toBeGreaterThan(0.1 * sum);
    expect(lsd.innerN - lsd.outerN).toBeLessThan(locked.innerN - locked.outerN);
  });

  it('on a straight line a locked axle is the open one, at the largest step', () => {
    // Symmetric loads and ground speeds: the two wheels of an open axle already turn as one,
    // so the constraint must change nothing (up to rounding), at dt = 1/30 s as at 1 ms.
    for (const dt of [0.001, 1 / 30]) {
      const run = (differential: 'open' | 'locked') => {
        const cfg = car('corvette', { drivetrain: { differential } });
        const s = start(cfg, { speedMps: 5 });
        drive(s, cfg, controls({ throttle: 0.6 }), 6, dt);
        return s;
      };
      const open = run('open');
      const locked = run('locked');
      expect(locked.vLongMps).toBeCloseTo(open.vLongMps, 9);
      expect(locked.wheelOmegaRadps[2]).toBeCloseTo(open.wheelOmegaRadps[2]!, 9);
      expect(locked.wheelOmegaRadps[2]).toBe(locked.wheelOmegaRadps[3]);
    }
  });

  it('never makes energy with the throttle off, locked or limited slip, at any dt', () => {
    // (beyond the lateral track moment's work, a term of the lecture's model: helpers.ts)
    for (const differential of ['locked', 'limitedSlip'] as const) {
      for (const dt of [1 / 30, 1 / 60, 0.001]) {
        for (const tyre of ['lecture', 'magicFormula'] as const) {
          const cfg = car('corvette', {
            model: { lateral: 'dynamic', tyre },
            drivetrain: { differential },
          });
          const s = start(cfg, { speedMps: 20, gear: 0 });
          s.yawRateRadps = 0.5;
          // No step gains energy beyond the track moment's work (helpers.ts).
          expect(coastingEnergyGainJ(s, cfg, dt)).toBe(0);
        }
      }
    }
  });
});
