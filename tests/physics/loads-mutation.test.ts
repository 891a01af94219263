/**
 * packages/car-physics-engine/src/physics/loads.ts against hand-computed loads (issue 26, mutation testing: these tests
 * kill the mutants that survived the rest of tests/physics; see docs/tests.md#mutation-testing).
 *
 * writeLoads and writeFrictionLimits are called directly on a car with round parameters, with
 * the last step's accelerations set by hand, so that every expected value below is worked out
 * from the lecture's equations in the comments, never read back from the model:
 *   m = 1000 kg, W = m·g = 9810 N, b = 1.0 m, c = 1.5 m, L = 2.5 m, h = 0.5 m, t = 1.6 m;
 *   static W_f = (c/L)·W = 5886 N, W_r = (b/L)·W = 3924 N;
 *   W_f = (c/L)·W − (h/L)·m·a_long = 5886 − 200·a_long, clamped to [0, W];
 *   W_left = W_axle·(1/2 − a_lat·h/(g·t)), clamped to [0, W_axle], W_right = W_axle − W_left.
 */
import { describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  writeFrictionLimits,
  writeLoads,
} from '../../packages/car-physics-engine/src/physics/loads';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { G, car, start } from './helpers';

const CHASSIS = {
  massKg: 1000,
  cgToFrontAxleM: 1.0,
  cgToRearAxleM: 1.5,
  cgHeightM: 0.5,
  trackWidthM: 1.6,
};
const W = 1000 * G;

function roundCar(weightTransfer = true, tyres: Record<string, number> = {}): CarConfig {
  return car('corvette', { chassis: CHASSIS, model: { weightTransfer }, tyres });
}

/** The loads [FL, FR, RL, RR] for the last step's accelerations aLong, aLat. */
function loadsAt(cfg: CarConfig, aLong: number, aLat: number): number[] {
  const s: CarState = start(cfg);
  s.accelLongMps2 = aLong;
  s.accelLatMps2 = aLat;
  const out = new Float64Array(4).fill(Number.NaN);
  writeLoads(s, cfg, out);
  return [...out];
}

/** Each load within 1e-9 N of its hand value (the arithmetic's rounding is ~1e-12 N). */
function expectLoads(got: number[], want: number[]): void {
  expect(got).toHaveLength(4);
  for (let k = 0; k < 4; k++) expect(Math.abs(got[k]! - want[k]!)).toBeLessThan(1e-9);
}

describe('writeLoads against the hand-computed loads', () => {
  it('the round car compiles to the intended weight and wheelbase', () => {
    const cfg = roundCar();
    expect(cfg.weightN).toBeCloseTo(9810, 9);
    expect(cfg.wheelbaseM).toBeCloseTo(2.5, 12);
  });

  it('at rest: the static split, half of each axle per wheel', () => {
    expectLoads(loadsAt(roundCar(), 0, 0), [2943, 2943, 1962, 1962]);
  });

  it('accelerating at 2 m/s²: 400 N moves from the front axle to the rear', () => {
    // W_f = 5886 − 200·2 = 5486, W_r = 9810 − 5486 = 4324.
    expectLoads(loadsAt(roundCar(), 2, 0), [2743, 2743, 2162, 2162]);
  });

  it('braking at 5 m/s²: 1000 N moves from the rear axle to the front', () => {
    // W_f = 5886 + 200·5 = 6886, W_r = 2924.
    expectLoads(loadsAt(roundCar(), -5, 0), [3443, 3443, 1462, 1462]);
  });

  it('a left turn at 0.4 g loads the right wheels: W_left = W_axle·(1/2 − 0.125)', () => {
    // a_lat·h/(g·t) = 0.4·0.5/1.6 = 0.125: left 0.375·W_axle, right 0.625·W_axle.
    expectLoads(loadsAt(roundCar(), 0, 0.4 * G), [2207.25, 3678.75, 1471.5, 2452.5]);
    // And a right turn mirrors it.
    expectLoads(loadsAt(roundCar(), 0, -0.4 * G), [3678.75, 2207.25, 2452.5, 1471.5]);
  });

  it('both at once: accelerating at 2 m/s² in a 0.4 g left turn', () => {
    // W_f = 5486: 0.375·5486 = 2057.25 and 3428.75; W_r = 4324: 1621.5 and 2702.5.
    expectLoads(loadsAt(roundCar(), 2, 0.4 * G), [2057.25, 3428.75, 1621.5, 2702.5]);
  });

  it('the wheel loads always add up to W', () => {
    for (const [aLong, aLat] of [
      [0, 0],
      [3, 2],
      [-7, -5],
      [100, 100],
      [-100, -100],
    ] as const) {
      const l = loadsAt(roundCar(), aLong, aLat);
      expect(Math.abs(l[0]! + l[1]! + l[2]! + l[3]! - W)).toBeLessThan(1e-9);
      for (const x of l) expect(x).toBeGreaterThanOrEqual(0);
    }
  });

  it('an acceleration beyond (c/h)·g lifts the front axle: 0 in front, all of W at the rear', () => {
    // W_f = 5886 − 200·a < 0 for a > 29.43 m/s².
    expectLoads(loadsAt(roundCar(), 40, 0), [0, 0, W / 2, W / 2]);
  });

  it('a deceleration beyond (b/h)·g lifts the rear axle: all of W in front, 0 at the rear', () => {
    // W_f = 5886 + 200·|a| > W for |a| > 19.62 m/s².
    expectLoads(loadsAt(roundCar(), -30, 0), [W / 2, W / 2, 0, 0]);
  });

  it('a lateral acceleration beyond g·t/(2h) lifts the inner wheels of both axles', () => {
    // a_lat·h/(g·t) > 1/2 for |a_lat| > 1.6·g: the inner wheels carry 0, the outer ones the axle.
    expectLoads(loadsAt(roundCar(), 0, 2 * G), [0, 5886, 0, 3924]);
    expectLoads(loadsAt(roundCar(), 0, -2 * G), [5886, 0, 3924, 0]);
  });

  it('a lifted front axle and a lifted inner side at once', () => {
    expectLoads(loadsAt(roundCar(), 40, 2 * G), [0, 0, 0, W]);
    expectLoads(loadsAt(roundCar(), -30, -2 * G), [W, 0, 0, 0]);
  });

  it('exactly at the limits: a wheel at 0 and its partner at the whole axle, nothing negative', () => {
    // a_lat = 1.6·g: a_lat·h/(g·t) = 0.5 to rounding.
    const l = loadsAt(roundCar(), 0, 1.6 * G);
    expect(Math.abs(l[0]!)).toBeLessThan(1e-9);
    expect(Math.abs(l[1]! - 5886)).toBeLessThan(1e-9);
    for (const x of l) expect(x).toBeGreaterThanOrEqual(0);
  });

  it('with weightTransfer off the loads are static whatever the accelerations', () => {
    const cfg = roundCar(false);
    for (const [aLong, aLat] of [
      [0, 0],
      [5, 3],
      [-30, -2 * G],
      [40, 2 * G],
    ] as const) {
      expectLoads(loadsAt(cfg, aLong, aLat), [2943, 2943, 1962, 1962]);
    }
  });
});

describe('writeFrictionLimits against μ·W and the load-sensitive μ(F_z)·F_z', () => {
  const loads = new Float64Array([2000, 4000, 6000, 60000]);
  const road = new Float64Array(4).fill(1);

  it('the lecture tyre: μ·W per wheel', () => {
    const cfg = roundCar(true, { frictionCoefficient: 1.2 });
    const out = new Float64Array(4).fill(Number.NaN);
    writeFrictionLimits(cfg, false, loads, road, out);
    expectLoads([...out], [2400, 4800, 7200, 72000]);
  });

  it('the Magic Formula tyre: μ·max(0.2, 1 − k·(F_z − F_z0)/F_z0)·F_z', () => {
    // μ = 1.2, k = 0.1, F_z0 = 4000: factors 1.05, 1, 0.95 and (1 − 1.4 < 0.2) 0.2.
    const cfg = roundCar(true, {
      frictionCoefficient: 1.2,
      loadSensitivity: 0.1,
      nominalLoadN: 4000,
    });
    const out = new Float64Array(4).fill(Number.NaN);
    writeFrictionLimits(cfg, true, loads, road, out);
    expectLoads([...out], [1.2 * 1.05 * 2000, 4800, 1.2 * 0.95 * 6000, 1.2 * 0.2 * 60000]);
  });

  it('a surface factor g_k scales each wheel’s μ: μ·g_k·W, and μ·g_k in the load-sensitive μ', () => {
    const grip = new Float64Array([0.5, 1, 1.5, 0.1]);
    const lecture = roundCar(true, { frictionCoefficient: 1.2 });
    const out = new Float64Array(4).fill(Number.NaN);
    writeFrictionLimits(lecture, false, loads, grip, out);
    expectLoads([...out], [0.6 * 2000, 1.2 * 4000, 1.8 * 6000, 0.12 * 60000]);
    const mf = roundCar(true, {
      frictionCoefficient: 1.2,
      loadSensitivity: 0.1,
      nominalLoadN: 4000,
    });
    writeFrictionLimits(mf, true, loads, grip, out);
    expectLoads([...out], [0.6 * 1.05 * 2000, 4800, 1.8 * 0.95 * 6000, 0.12 * 0.2 * 60000]);
  });

  it('the Magic Formula tyre with k = 0 is the lecture tyre', () => {
    const cfg = roundCar(true, {
      frictionCoefficient: 0.8,
      loadSensitivity: 0,
      nominalLoadN: 4000,
    });
    const out = new Float64Array(4).fill(Number.NaN);
    writeFrictionLimits(cfg, true, loads, road, out);
    expectLoads([...out], [1600, 3200, 4800, 48000]);
  });
});
