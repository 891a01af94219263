/**
 * The straight-line tests of the lab against independent expectations: acceleration and
 * braking against a plain scenario run of the same inputs (packages/car-physics-engine/src/sim/runner.ts), the coast-down's
 * fit against the road loads the model is given (aero.*), the top speed against the balance of
 * drive force and road load.
 */
import { describe, expect, it } from 'vitest';
import {
  runAcceleration,
  KMH_100_MPS,
  MPH_60_MPS,
  QUARTER_MILE_M,
} from '../../src/lab/acceleration';
import { runBraking } from '../../src/lab/braking';
import { runCoastDown } from '../../src/lab/coast-down';
import { runTest, LabError } from '../../src/lab/lab';
import { runTopSpeed } from '../../src/lab/top-speed';
import { channelIndex } from '../../packages/car-physics-engine/src/physics/channels';
import { GRAVITY_MPS2 } from '../../packages/car-physics-engine/src/physics/config';
import { runScenario } from '../../packages/car-physics-engine/src/sim/runner';
import { cfgOf, labSetup, straightScenario } from './helpers';

const T = channelIndex('t');
const X = channelIndex('x');
const V = channelIndex('vLong');

/** The samples of a scenario run as [t, x, vLong] rows. */
function record(scenario: Parameters<typeof runScenario>[0]): number[][] {
  const rows: number[][] = [];
  runScenario(scenario, 1, (s) => rows.push([s[T]!, s[X]!, s[V]!]));
  return rows;
}

/** Time (and the other columns) where column `col` first reaches `level`, interpolated. */
function when(rows: number[][], col: number, level: number): number[] | undefined {
  for (let i = 1; i < rows.length; i++) {
    const a = rows[i - 1]!;
    const b = rows[i]!;
    if (a[col]! < level && b[col]! >= level) {
      const f = (level - a[col]!) / (b[col]! - a[col]!);
      return a.map((x, k) => x + f * (b[k]! - x));
    }
  }
  return undefined;
}

describe('acceleration', () => {
  it.each(['corvette', 'hatchback', 'lecture-basic'])(
    'matches a plain full-throttle scenario run from rest (%s)',
    (preset) => {
      const setup = labSetup(preset);
      const lab = runAcceleration(setup, cfgOf(setup)).results;
      const rows = record(straightScenario(setup, 0, 1, [{ t: 0, throttle: 1 }], 30));
      const quarter = when(rows, 1, QUARTER_MILE_M)!;
      expect(lab.zeroTo100KmhS).toBeCloseTo(when(rows, 2, KMH_100_MPS)![0]!, 9);
      expect(lab.zeroTo60MphS).toBeCloseTo(when(rows, 2, MPH_60_MPS)![0]!, 9);
      expect(lab.quarterMileS).toBeCloseTo(quarter[0]!, 9);
      expect(lab.quarterMileTrapKmh).toBeCloseTo(quarter[2]! * 3.6, 9);
    },
  );
});

describe('braking', () => {
  it.each(['corvette', 'rally-gravel', 'lecture-basic'])(
    'matches a plain full-brake scenario run from 100 km/h in neutral (%s)',
    (preset) => {
      const setup = labSetup(preset);
      const lab = runBraking(setup, cfgOf(setup));
      const rows = record(straightScenario(setup, KMH_100_MPS, 0, [{ t: 0, brake: 1 }], 10));
      const stop = rows.find((r) => r[2]! <= 0)!;
      expect(lab.results.stopFrom100M).toBeCloseTo(stop[1]!, 9);
      const d = lab.results.stopFrom100M as number;
      expect(lab.results.meanDecelG).toBeCloseTo(KMH_100_MPS ** 2 / (2 * d) / GRAVITY_MPS2, 12);
    },
  );

  it('stops no harder than μ·g plus what drag and rolling resistance add', () => {
    const setup = labSetup('corvette');
    const lab = runBraking(setup, cfgOf(setup));
    const mu = setup.params.tyres.frictionCoefficient;
    expect(lab.theory.meanDecelG).toBe(Math.min(mu, lab.theory.brakeCapacityG!));
    expect(lab.results.meanDecelG as number).toBeLessThan(mu + 0.05);
    expect(lab.results.meanDecelG as number).toBeGreaterThan(0.8 * mu);
  });

  it('refuses a car without brakes, saying why', () => {
    const setup = labSetup('corvette', { brakes: { maxTorqueNm: 0 } });
    expect(() => runTest('braking', setup)).toThrow(LabError);
    expect(() => runTest('braking', setup)).toThrow(/no brakes: brakes.maxTorqueNm is 0/);
  });
});

describe('coast-down (SAE J2263)', () => {
  it.each(['corvette', 'hatchback', 'rally-gravel', 'lecture-basic'])(
    'recovers aero.* within 3 %, A near 0 (%s)',
    (preset) => {
      const setup = labSetup(preset);
      const lab = runCoastDown(setup, cfgOf(setup));
      const { rollingResistance, dragCoefficient } = setup.params.aero;
      const r = lab.results as Record<string, number>;
      expect(Math.abs(r.roadLoadB_NsPerM! / rollingResistance - 1)).toBeLessThan(0.03);
      expect(Math.abs(r.roadLoadC_Ns2PerM2! / dragCoefficient - 1)).toBeLessThan(0.03);
      // A: within 3 % of the road load at the lowest speed of the fit (15 km/h).
      const v = 15 / 3.6;
      expect(Math.abs(r.roadLoadA_N!)).toBeLessThan(
        0.03 * (rollingResistance * v + dragCoefficient * v * v),
      );
      expect(lab.theory).toEqual({
        roadLoadA_N: 0,
        roadLoadB_NsPerM: rollingResistance,
        roadLoadC_Ns2PerM2: dragCoefficient,
      });
    },
  );

  it('needs the wheels’ inertia in the equivalent mass: without it B and C come out low', () => {
    const setup = labSetup('corvette');
    const cfg = cfgOf(setup);
    const lab = runCoastDown(setup, cfg).results as Record<string, number>;
    const m = setup.params.chassis.massKg;
    expect(lab.equivalentMassKg).toBeCloseTo(
      m + (4 * cfg.wheelInertiaKgM2) / setup.params.wheels.radiusM ** 2,
      9,
    );
    // The fit scales with the mass: with m alone it would miss by the wheels' share (9 %).
    const ratio = m / lab.equivalentMassKg!;
    expect(
      Math.abs((lab.roadLoadC_Ns2PerM2! * ratio) / setup.params.aero.dragCoefficient - 1),
    ).toBeGreaterThan(0.05);
  });
});

describe('top speed', () => {
  it.each(['corvette', 'hatchback', 'lecture-basic'])(
    'settles within 1 % of where drive force meets road load, in the same gear (%s)',
    (preset) => {
      const setup = labSetup(preset);
      const lab = runTopSpeed(setup, cfgOf(setup));
      expect(lab.results.settled).toBe(true);
      expect(
        Math.abs((lab.results.topSpeedKmh as number) / lab.theory.topSpeedKmh! - 1),
      ).toBeLessThan(0.01);
      expect(lab.results.topSpeedGear).toBe(lab.theory.topSpeedGear);
    },
  );
});
