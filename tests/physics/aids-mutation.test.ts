/**
 * packages/car-physics-engine/src/physics/aids.ts, the stage that runs the driver's aids (issue
 * 26, mutation testing; see docs/tests.md#mutation-testing), with a step context written by
 * hand on the lecture tyre without the friction circle (as tests/physics/abs-mutation.test.ts
 * and tcs-mutation.test.ts): r = 0.3 m, I_w = 0.9 kg·m², dt = 1 ms, μ = 1, C_t = 10, W = 4000 N
 * per wheel, every wheel rolling freely at 20 m/s. There a wheel's torque to end the step at
 * the aids' slip (f = 0.8: σ* = ±0.08) is 5760 N·m (those files' closed form), so ABS caps a
 * 10 000 N·m brake at 5760 N·m (activity 1 − 5760/10 000 = 0.424) and traction control trims
 * 20 000 N·m over the two driven rear wheels to 5760 N·m each (the same 0.424). Each aid acts
 * only when it is switched on and the stage is asked to run (x.aids), and the three activities
 * start each step at 0.
 */
import { describe, expect, it } from 'vitest';
import { stageAids } from '../../packages/car-physics-engine/src/physics/aids';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { car, start } from './helpers';

const R = 0.3;
const V = 20;

function aidsCar(abs: boolean, tcs: boolean, esc: boolean): CarConfig {
  return car('corvette', {
    wheels: { radiusM: R, massKg: 20 },
    tyres: { frictionCoefficient: 1, tractionStiffness: 10 },
    aids: { abs, tcs, esc, absSlipFactor: 0.8, tcsSlipFactor: 0.8, escGainNmPerRadps: 5000 },
    model: { frictionCircle: false },
    drivetrain: { layout: 'rwd', differential: 'open' },
  });
}

/**
 * Every wheel rolling at V with 4000 N; `brake` N·m on the front left, `total` N·m of drive
 * over the rears; the car going straight at V with yaw rate `yr` (0: no yaw error).
 */
function setUp(
  cfg: CarConfig,
  brake: number,
  total: number,
  yr = 0,
): { s: CarState; x: StepContext } {
  const s = start(cfg);
  const x = createStepContext();
  x.dt = 0.001;
  x.mfTyre = false;
  x.aids = true;
  x.throttle = total > 0 ? 1 : 0;
  x.wheelTorque = total;
  x.dynamic = true;
  x.vx = V;
  x.yr = yr;
  x.delta = 0;
  s.absActive = 0.7;
  s.tcsActive = 0.7;
  s.escActive = 0.7;
  for (let k = 0; k < 4; k++) {
    x.groundSpeed[k] = V;
    s.wheelOmegaRadps[k] = V / R;
    s.wheelLoadN[k] = 4000;
    x.frictionN[k] = 4000;
    x.brakeNm[k] = k === 0 ? brake : 0;
    x.driveNm[k] = total * cfg.driveShare[k]!;
  }
  return { s, x };
}

describe('stageAids', () => {
  it('asked not to run (x.aids false), it changes nothing and reports no activity', () => {
    const cfg = aidsCar(true, true, true);
    const { s, x } = setUp(cfg, 10000, 20000, 1);
    x.aids = false;
    stageAids(s, cfg, x);
    expect([...x.brakeNm]).toEqual([10000, 0, 0, 0]);
    expect([...x.driveNm]).toEqual([0, 0, 10000, 10000]);
    expect(x.wheelTorque).toBe(20000);
    expect([s.absActive, s.tcsActive, s.escActive]).toEqual([0, 0, 0]);
  });

  it('with every aid off it changes nothing and reports no activity', () => {
    const cfg = aidsCar(false, false, false);
    const { s, x } = setUp(cfg, 10000, 20000, 1);
    stageAids(s, cfg, x);
    expect([...x.brakeNm]).toEqual([10000, 0, 0, 0]);
    expect([...x.driveNm]).toEqual([0, 0, 10000, 10000]);
    expect([s.absActive, s.tcsActive, s.escActive]).toEqual([0, 0, 0]);
  });

  it('ABS alone caps the brake at 5760 N·m and leaves the drive', () => {
    const cfg = aidsCar(true, false, false);
    const { s, x } = setUp(cfg, 10000, 20000, 1);
    stageAids(s, cfg, x);
    expect(x.brakeNm[0]).toBeCloseTo(5760, 6);
    expect(s.absActive).toBeCloseTo(0.424, 9);
    expect([...x.driveNm]).toEqual([0, 0, 10000, 10000]);
    expect([x.brakeNm[1], x.brakeNm[2], x.brakeNm[3]]).toEqual([0, 0, 0]);
    expect([s.tcsActive, s.escActive]).toEqual([0, 0]);
  });

  it('traction control alone trims the drive to 5760 N·m a wheel and leaves the brake', () => {
    const cfg = aidsCar(false, true, false);
    const { s, x } = setUp(cfg, 10000, 20000, 1);
    stageAids(s, cfg, x);
    expect(x.wheelTorque).toBeCloseTo(11520, 6);
    expect(x.driveNm[2]).toBeCloseTo(5760, 6);
    expect(x.driveNm[3]).toBeCloseTo(5760, 6);
    expect(s.tcsActive).toBeCloseTo(0.424, 9);
    expect(x.brakeNm[0]).toBe(10000);
    expect([s.absActive, s.escActive]).toEqual([0, 0]);
  });

  it('stability control alone brakes a wheel against a yaw error, and only then', () => {
    const cfg = aidsCar(false, false, true);
    const { s, x } = setUp(cfg, 0, 0, 1);
    stageAids(s, cfg, x);
    expect(s.escActive).toBeGreaterThan(0);
    expect(x.brakeNm.reduce((a, b) => a + b, 0)).toBeGreaterThan(0);
    expect([s.absActive, s.tcsActive]).toEqual([0, 0]);
    const calm = setUp(cfg, 0, 0, 0);
    stageAids(calm.s, cfg, calm.x);
    expect(calm.s.escActive).toBe(0);
    expect([...calm.x.brakeNm]).toEqual([0, 0, 0, 0]);
  });

  it('all three on: each does its part', () => {
    const cfg = aidsCar(true, true, true);
    const { s, x } = setUp(cfg, 10000, 20000, 0);
    stageAids(s, cfg, x);
    expect(x.driveNm[2]).toBeCloseTo(5760, 6);
    expect(s.tcsActive).toBeCloseTo(0.424, 9);
    // The braked front wheel is undriven: its limit stays 5760 N·m.
    expect(x.brakeNm[0]).toBeCloseTo(5760, 6);
    expect(s.absActive).toBeCloseTo(0.424, 9);
    expect(s.escActive).toBe(0);
  });
});
