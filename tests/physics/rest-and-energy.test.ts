/**
 * Behaviour at and near rest (erratum 7), and energy: with the throttle off the model never
 * makes energy.
 */
import { describe, expect, it } from 'vitest';
import type { ModelParams } from '../../packages/car-physics-engine/src/physics/schema';
import { kineticEnergyJ } from '../../packages/car-physics-engine/src/physics/state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { car, controls, drive, start } from './helpers';

const lateralModes: ModelParams['lateral'][] = ['kinematic', 'dynamic', 'blend'];
const wheelModes: ModelParams['wheels'][] = ['slip', 'rolling'];

/** A small deterministic pseudo-random sequence (xorshift32) for scripted inputs. */
function rng(seed: number): () => number {
  let x = seed >>> 0 || 1;
  return () => {
    x ^= x << 13;
    x >>>= 0;
    x ^= x >>> 17;
    x ^= x << 5;
    x >>>= 0;
    return x / 2 ** 32;
  };
}

describe('at rest', () => {
  for (const lateral of lateralModes) {
    for (const wheels of wheelModes) {
      it(`a parked car stays exactly still for a minute (${lateral}, ${wheels}), even at full lock`, () => {
        const cfg = car('corvette', { model: { lateral, wheels } });
        const s = drive(start(cfg), cfg, controls({ steer: 1 }), 60, 0.001);
        expect([s.xM, s.yM, s.headingRad, s.vLongMps, s.vLatMps, s.yawRateRadps]).toEqual([
          0, 0, 0, 0, 0, 0,
        ]);
        expect([...s.wheelOmegaRadps]).toEqual([0, 0, 0, 0]);
      });

      it(`starts, stops, reverses and stops again without creep or jitter (${lateral}, ${wheels})`, () => {
        const cfg = car('corvette', { model: { lateral, wheels }, gearbox: { autoShift: false } });
        const s = start(cfg);
        drive(s, cfg, controls({ throttle: 0.6, steer: 0.3 }), 3);
        expect(s.vLongMps).toBeGreaterThan(3);
        drive(s, cfg, controls({ brake: 1 }), 8);
        expect(s.vLongMps).toBe(0);
        s.gear = -1;
        drive(s, cfg, controls({ throttle: 0.4, steer: -0.5 }), 3);
        expect(s.vLongMps).toBeLessThan(-2);
        drive(s, cfg, controls({ brake: 1 }), 8);
        expect(s.vLongMps).toBe(0);
        // Released: it stays where it stopped.
        const at = [s.xM, s.yM, s.headingRad];
        drive(s, cfg, controls(), 30);
        expect([s.xM, s.yM, s.headingRad]).toEqual(at);
        expect([s.vLongMps, s.vLatMps, s.yawRateRadps]).toEqual([0, 0, 0]);
      });
    }
  }
});

describe('energy', () => {
  it('is never gained with the throttle off (dynamic model, any braking and steering)', () => {
    for (const seed of [1, 2, 3, 4, 5]) {
      const next = rng(seed);
      const cfg = car('corvette', { model: { lateral: 'dynamic' } });
      const s = start(cfg, { speedMps: 35, gear: seed % 2 === 0 ? 0 : 3 });
      s.vLatMps = 2 * (next() - 0.5);
      s.yawRateRadps = next() - 0.5;
      const c = controls();
      let e = kineticEnergyJ(s, cfg);
      for (let i = 0; i < 20000; i++) {
        if (i % 250 === 0) {
          c.steer = 2 * next() - 1;
          c.brake = next() < 0.3 ? next() : 0;
          c.handbrake = next() < 0.2 ? 1 : 0;
        }
        step(s, c, cfg, 0.001);
        const e2 = kineticEnergyJ(s, cfg);
        expect(e2).toBeLessThanOrEqual(e * (1 + 1e-12) + 1e-9);
        e = e2;
      }
    }
  });

  it('never speeds up with the throttle off in the kinematic model (rolling wheels)', () => {
    // Its yaw is a constraint (r = v·sin δ / L) set by the steering, not a balance of forces,
    // so the yaw's energy follows the steering wheel (and, through the tyres' lever arms, can
    // pass into the wheels' spin, or, in the blend, into the car's speed); the car's own speed
    // must still only fall. The blend makes no energy promise: see the README.
    for (const lateral of ['kinematic'] as const) {
      const next = rng(7);
      const cfg = car('corvette', { model: { lateral, wheels: 'rolling' } });
      const s = start(cfg, { speedMps: 25, gear: 0 });
      const c = controls();
      let v2 = s.vLongMps ** 2 + s.vLatMps ** 2;
      for (let i = 0; i < 20000; i++) {
        if (i % 300 === 0) {
          c.steer = 2 * next() - 1;
          c.brake = next() < 0.3 ? next() : 0;
        }
        step(s, c, cfg, 0.001);
        const now = s.vLongMps ** 2 + s.vLatMps ** 2;
        expect(now).toBeLessThanOrEqual(v2 * (1 + 1e-12) + 1e-12);
        v2 = now;
      }
      expect(v2).toBeLessThan(25 ** 2);
    }
  });
});
