/**
 * The step is accurate at the default dt (convergence against a much smaller dt) and stable
 * at any dt up to the schema's 1/30 s, at the corners of the parameter ranges too.
 */
import { describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { car, coastingEnergyGainJ, controls, start, stateNumbers } from './helpers';

/**
 * 12 s of driving inside the grip limit: launch, a 0.7 g corner on part throttle, braking, a
 * corner the other way. (At the limit a drive is chaotic: whether a slide ends in a spin then
 * turns on rounding, which no step size can converge.)
 */
function scripted(cfg: CarConfig, dt: number): CarState {
  const s = start(cfg);
  const c = controls();
  const n = Math.round(12 / dt);
  for (let i = 0; i < n; i++) {
    const t = i * dt;
    c.throttle = t < 4 ? 1 : t < 7 ? 0.4 : t < 9 ? 0 : 0.5;
    c.brake = t >= 7 && t < 9 ? 0.6 : 0;
    c.steer = t < 4 ? 0 : t < 7 ? 0.08 : t < 9 ? 0 : -0.1;
    step(s, c, cfg, dt);
  }
  return s;
}

const distance = (a: CarState, b: CarState): number => Math.hypot(a.xM - b.xM, a.yM - b.yM);

describe('accuracy', () => {
  it('converges to the small-step solution at first order: the default 1 ms is within 5 cm over 12 s', () => {
    const cfg = car('corvette');
    const ref = scripted(cfg, 0.00005);
    const at = (dt: number) => scripted(cfg, dt);
    const s1 = at(0.001);
    expect(distance(s1, ref)).toBeLessThan(0.05);
    // Doubling the step doubles the error in speed (first-order implicit Euler), within a
    // margin. (The position error is a sum of parts that partly cancel, so it is not used.)
    const e1 = Math.abs(s1.vLongMps - ref.vLongMps);
    const e2 = Math.abs(at(0.002).vLongMps - ref.vLongMps);
    const e4 = Math.abs(at(0.004).vLongMps - ref.vLongMps);
    expect(e1).toBeLessThan(0.01);
    expect(e2 / e1).toBeGreaterThan(1.6);
    expect(e2 / e1).toBeLessThan(2.5);
    expect(e4 / e2).toBeGreaterThan(1.6);
    expect(e4 / e2).toBeLessThan(2.5);
  });
});

describe('stability', () => {
  it('stays close to the small-step drive at a game rate, dt = 1/60 s', () => {
    const cfg = car('corvette');
    const s = scripted(cfg, 1 / 60);
    const ref = scripted(cfg, 0.0001);
    expect(stateNumbers(s).every(Number.isFinite)).toBe(true);
    expect(Math.abs(s.vLongMps - ref.vLongMps)).toBeLessThan(0.3);
    expect(distance(s, ref)).toBeLessThan(3);
  });

  it('stays finite and bounded at the largest step, dt = 1/30 s', () => {
    const cfg = car('corvette');
    let maxSpeed = 0;
    const s = start(cfg);
    for (let i = 0; i < 30 * 60; i++) {
      const t = i / 30;
      const c = controls({ throttle: t % 10 < 6 ? 1 : 0, brake: t % 10 >= 8 ? 1 : 0 });
      c.steer = Math.sin(t);
      step(s, c, cfg, 1 / 30);
      maxSpeed = Math.max(maxSpeed, Math.hypot(s.vLongMps, s.vLatMps));
      expect(stateNumbers(s).every(Number.isFinite)).toBe(true);
    }
    expect(maxSpeed).toBeLessThan(80);
  });

  it('holds the stiff wheel spin steady at 1/60 s, where explicit Euler would diverge (erratum 8)', () => {
    const cfg = car('corvette', { model: { lateral: 'dynamic' }, gearbox: { autoShift: false } });
    const v = 5;
    const s = start(cfg, { speedMps: v, gear: 1 });
    const dt = 1 / 60;
    // The slip relaxes at λ = C_t·W·r²/(I_w·|v|); explicit Euler needs λ·dt < 2.
    const w = s.wheelLoadN[2]!;
    const lambda = (22 * w * 0.34 * 0.34) / (cfg.wheelInertiaKgM2 * v);
    expect(lambda * dt).toBeGreaterThan(2);
    const c = controls({ throttle: 0.2 });
    for (let i = 0; i < 120; i++) step(s, c, cfg, dt);
    const before = s.slipRatio[2]!;
    step(s, c, cfg, dt);
    // Settled: the slip ratio moves only as slowly as the car accelerates, without flipping.
    expect(Math.abs(s.slipRatio[2]! - before)).toBeLessThan(1e-4);
    expect(s.slipRatio[2]).toBeGreaterThan(0);
    expect(s.slipRatio[2]).toBeLessThan(0.05);
  });

  const corners: [string, ParamPatch][] = [
    [
      'light car, heavy wheels',
      { chassis: { massKg: 500 }, wheels: { massKg: 100 }, tyres: { tractionStiffness: 100 } },
    ],
    [
      'low yaw inertia, wide track',
      { chassis: { yawInertiaKgM2: 500, trackWidthM: 2.5 }, wheels: { massKg: 100 } },
    ],
    [
      'stiffest tyres, lowest slip floor, high grip',
      {
        tyres: {
          tractionStiffness: 100,
          corneringStiffnessFront: 100,
          corneringStiffnessRear: 100,
          slipSpeedFloorMps: 0.05,
          frictionCoefficient: 2.5,
        },
        wheels: { massKg: 1 },
      },
    ],
  ];
  for (const [name, patch] of corners) {
    it(`never makes energy at dt = 1/30 s at a corner of the ranges: ${name}`, () => {
      const cfg = car('corvette', { ...patch, model: { lateral: 'dynamic' } });
      expect(energyGainJ(cfg, 1 / 30)).toBe(0);
    });
    // Swept over the brake bias, dt and both tyres: bias 0.4 at 1 ms once found a Newton 2-cycle
    // in the wheel solve (220 J on a lifted, braked wheel). The one gain allowed is the work of
    // the lateral track moment (a term of the lecture's model, not of the integrator: see
    // trackMomentWorkJ); at bias 0.5 and 1/30 s it is about 0.2 J in one step.
    it(`never makes energy at any brake bias, dt or tyre: ${name}`, () => {
      let worst = 0;
      for (const tyre of ['lecture', 'magicFormula'] as const) {
        for (const dt of [1 / 30, 1 / 60, 0.001]) {
          for (let i = 0; i <= 20; i++) {
            const frontBias = i / 20;
            const brakes = { ...patch.brakes, frontBias };
            const cfg = car('corvette', { ...patch, brakes, model: { lateral: 'dynamic', tyre } });
            worst = Math.max(worst, energyGainJ(cfg, dt));
          }
        }
      }
      expect(worst).toBe(0);
    });
  }

  /**
   * The largest energy gained in one step (beyond rounding and the track moment's work) over a
   * braking, steering drive.
   */
  function energyGainJ(cfg: CarConfig, dt: number): number {
    const s = start(cfg, { speedMps: 20, gear: 0 });
    s.yawRateRadps = 0.5;
    const worst = coastingEnergyGainJ(s, cfg, dt);
    expect(stateNumbers(s).every(Number.isFinite)).toBe(true);
    return worst;
  }
});
