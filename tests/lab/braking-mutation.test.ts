/**
 * The braking test (src/lab/braking.ts; issue 26, mutation testing). On the lecture's
 * constant-force brakes with drag off the stop has a closed form: m·dv/dt = −(F_b + B·v), so
 * the distance from v0 to rest is d = (m/B)·(v0 − (F_b/B)·ln(1 + B·v0/F_b)), and with no road
 * load at all d = m·v0²/(2·F_b), the v²/(2a) of a constant deceleration. The stop (the Coulomb
 * brake's exact 0, or interpolated to v = 0 within the last step), the series, the refusals and
 * the theory (at most μ·g or the brakes' F/W) are worked out by hand from the steps the run
 * drove (the trace hook).
 */
import { describe, expect, it } from 'vitest';
import { GRAVITY_MPS2 } from '../../packages/car-physics-engine/src/physics/config';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import { runBraking } from '../../src/lab/braking';
import { LabError } from '../../src/lab/types';
import { cfgOf, labSetup } from './helpers';
import { recordingHooks, six } from './recording-hooks';

const g = GRAVITY_MPS2;
const V0 = 100 / 3.6;

function fly(preset: string, patch: ParamPatch, dt: number) {
  const setup = labSetup(preset, patch, dt);
  const rec = recordingHooks();
  const out = runBraking(setup, cfgOf(setup), rec.hooks);
  return { out, rows: rec.rows, setup };
}

/** The stop by hand: the brakes are Coulomb friction, so the last step ends at exactly 0. */
function stopOf(rows: { v: number; x: number }[]): number {
  const last = rows.at(-1)!;
  expect(last.v).toBe(0);
  expect(rows.at(-2)!.v).toBeGreaterThan(0);
  return last.x;
}

describe('runBraking on constant-force brakes', () => {
  it('no road load: stops in v0²/(2·F_b/m), at 0 in the last step', () => {
    // F_b = 6000 N, m = 1000 kg: 6 m/s², d = 27.78²/12 = 64.3 m.
    const dt = 0.003;
    const { out, rows } = fly(
      'lecture-basic',
      {
        model: { drag: false, rollingResistance: false },
        brakes: { constantForceN: 6000 },
        chassis: { massKg: 1000 },
        tyres: { frictionCoefficient: 1.2 },
      },
      dt,
    );
    rows.forEach((r, i) => expect(r.t).toBeCloseTo((i + 1) * dt, 12));
    const d = stopOf(rows);
    const r = out.results as Record<string, number>;
    expect(r.stopFrom100M).toBe(d);
    expect(r.stopFrom100M).toBeCloseTo((1000 * V0 * V0) / (2 * 6000), 1);
    expect(r.meanDecelG).toBeCloseTo((V0 * V0) / (2 * d) / g, 12);
    // The brakes give 6000/(1000·g) = 0.61 g, less than μ = 1.2.
    const cap = 6000 / (1000 * g);
    expect(out.theory).toEqual({
      stopFrom100M: expect.closeTo((V0 * V0) / (2 * cap * g), 9),
      meanDecelG: expect.closeTo(cap, 12),
      frictionLimitG: 1.2,
      brakeCapacityG: expect.closeTo(cap, 12),
    });
    // The series: t = 0 at 100 km/h, then every 0.02 s (here 7 steps) and the last.
    const all = [{ t: 0, v: V0, x: 0, ax: 0 }, ...rows];
    const every = Math.round(0.02 / dt);
    const kept = all.filter((_, i) => i % every === 0 || i === all.length - 1);
    expect(out.series).toEqual({
      stop: {
        tS: kept.map((k) => six(k.t)),
        speedKmh: kept.map((k) => six(k.v * 3.6)),
        distanceM: kept.map((k) => six(k.x)),
        decelG: kept.map((k, i) => (i === 0 ? 0 : six(-k.ax / g))),
      },
    });
    expect(kept.at(-2)!.ax).toBeLessThan(-5);
  });

  it('rolling resistance B: d = (m/B)·(v0 − (F_b/B)·ln(1 + B·v0/F_b))', () => {
    const { out } = fly(
      'lecture-basic',
      {
        model: { drag: false },
        aero: { rollingResistance: 200 },
        brakes: { constantForceN: 3000 },
        chassis: { massKg: 1000 },
      },
      0.001,
    );
    const d = (1000 / 200) * (V0 - (3000 / 200) * Math.log(1 + (200 * V0) / 3000));
    expect(out.results.stopFrom100M as number).toBeCloseTo(d, 1);
    // The brakes give 3000/(1000·g) = 0.31 g, less than μ: the limit.
    expect(out.theory.meanDecelG).toBeCloseTo(3000 / (1000 * g), 12);
  });

  it('brakes too weak to stop in 60 s: no result, the run lasts 60 s', () => {
    const { out, rows } = fly(
      'lecture-basic',
      {
        model: { drag: false, rollingResistance: false },
        brakes: { constantForceN: 100 },
        chassis: { massKg: 10000 },
      },
      0.01,
    );
    expect(rows).toHaveLength(6000);
    expect(rows.at(-1)!.v).toBeCloseTo(V0 - (100 / 10000) * 60, 3);
    expect(out.results).toEqual({ stopFrom100M: null, meanDecelG: null });
  });
});

describe('runBraking on torque brakes (the Corvette)', () => {
  it('stops at 0 where the last step ends; the theory is the brakes’ F/W just under μ·g', () => {
    const { out, rows, setup } = fly('corvette', {}, 0.002);
    const r = out.results as Record<string, number>;
    expect(r.stopFrom100M).toBe(stopOf(rows));
    const cap =
      setup.params.brakes.maxTorqueNm /
      setup.params.wheels.radiusM /
      (setup.params.chassis.massKg * g);
    // 3000 N·m / 0.34 m over 1500·g: 0.9994 g, just under μ = 1.
    expect(cap).toBeLessThan(1);
    expect(out.theory).toEqual({
      stopFrom100M: expect.closeTo((V0 * V0) / (2 * cap * g), 9),
      meanDecelG: expect.closeTo(cap, 12),
      frictionLimitG: 1,
      brakeCapacityG: expect.closeTo(cap, 12),
    });
  });
});

describe('cannotBrake', () => {
  it('refuses brakes of 0 in the model in use, and only there', () => {
    const torque0 = labSetup('corvette', { brakes: { maxTorqueNm: 0 } });
    expect(() => runBraking(torque0, cfgOf(torque0))).toThrow(LabError);
    expect(() => runBraking(torque0, cfgOf(torque0))).toThrow(
      /^braking: no brakes: brakes\.maxTorqueNm is 0 \(model\.brakes "torque"\)$/,
    );
    const force0 = labSetup('lecture-basic', { brakes: { constantForceN: 0 } });
    expect(() => runBraking(force0, cfgOf(force0))).toThrow(
      /^braking: no brakes: brakes\.constantForceN is 0 \(model\.brakes "constantForce"\)$/,
    );
    // The other model's figure is not read.
    const torqueCar = labSetup('corvette', { brakes: { constantForceN: 0 } }, 0.005);
    expect(runBraking(torqueCar, cfgOf(torqueCar)).results.stopFrom100M).not.toBeNull();
    const forceCar = labSetup('lecture-basic', { brakes: { maxTorqueNm: 0 } }, 0.005);
    expect(runBraking(forceCar, cfgOf(forceCar)).results.stopFrom100M).not.toBeNull();
  });
});

describe('runBraking’s theory on a car whose grip is the limit', () => {
  it('μ·g when the brakes could give more: v0²/(2·μ·g)', () => {
    const { out } = fly(
      'corvette',
      { brakes: { maxTorqueNm: 6000 }, tyres: { frictionCoefficient: 0.8 } },
      0.004,
    );
    expect(out.theory.meanDecelG).toBe(0.8);
    expect(out.theory.stopFrom100M).toBeCloseTo((V0 * V0) / (2 * 0.8 * g), 9);
    expect(out.results.meanDecelG as number).toBeLessThan(0.8 + 0.05);
  });
});
