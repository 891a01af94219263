/**
 * packages/car-physics-engine/src/physics/abs.ts against hand-computed brake limits (issue 26, mutation testing; see
 * docs/tests.md#mutation-testing).
 *
 * writeBrakeLimit and stageAbs are called directly with a step context written by hand, on the
 * lecture tyre without the friction circle, so that the limit of the module's comment,
 *   σ* = −Sign(v)·f·σ_p, σ_p = μ/C_t,  F_x(σ*) = μ·W·clamp((C_t/μ)·σ*, ±1),
 *   ω* = (v + σ*·max(|v|, v_floor))/r,  τ_net = (I_w/dt)·(ω* − ω) + r·F_x,
 *   τ_limit = max(0, Sign(ω*)·(τ_drive − τ_net)),
 * is worked out here in round numbers, never read back from the model:
 *   r = 0.3 m, wheel mass 20 kg (I_w = 20·0.3²/2 = 0.9 kg·m²), dt = 1 ms, μ = 1, C_t = 10
 *   (σ_p = 0.1), f = 0.8 (σ* = ∓0.08), W = 4000 N per wheel (F_x = ∓3200 N).
 * At v = 20 m/s on a free-rolling wheel (ω = v/r): ω* − ω = −0.08·20/0.3 = −16/3 rad/s,
 * τ_net = 900·(−16/3) − 0.3·3200 = −4800 − 960 = −5760 N·m, so τ_limit = τ_drive + 5760.
 */
import { describe, expect, it } from 'vitest';
import {
  ABS_MIN_SPEED_MPS,
  brakeLimitNm,
  stageAbs,
  writeBrakeLimit,
} from '../../packages/car-physics-engine/src/physics/abs';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { car, start } from './helpers';

const R = 0.3;
const LOAD = 4000;

function absCar(tractionStiffness = 10, absSlipFactor = 0.8): CarConfig {
  return car('corvette', {
    wheels: { radiusM: R, massKg: 20 },
    tyres: { frictionCoefficient: 1, tractionStiffness },
    aids: { abs: true, absSlipFactor },
    brakes: { handbrakeTorqueNm: 2500 },
    model: { frictionCircle: false },
  });
}

/** A car whose four wheels roll over the ground at `v` with spin ω = spin·v/r, each at LOAD. */
function setUp(cfg: CarConfig, v: number, spin = 1): { s: CarState; x: StepContext } {
  const s = start(cfg);
  const x = createStepContext();
  x.dt = 0.001;
  x.mfTyre = false;
  for (let k = 0; k < 4; k++) {
    x.groundSpeed[k] = v;
    x.driveNm[k] = 0;
    s.wheelOmegaRadps[k] = (spin * v) / R;
    s.wheelLoadN[k] = LOAD;
  }
  return { s, x };
}

function limitAt(cfg: CarConfig, v: number, spin = 1, drive = 0): number {
  const { s, x } = setUp(cfg, v, spin);
  x.driveNm[0] = drive;
  brakeLimitNm[0] = Number.NaN;
  writeBrakeLimit(s, cfg, x, 0);
  return brakeLimitNm[0]!;
}

describe('writeBrakeLimit against the hand-computed limit', () => {
  it('the test car has the intended wheel inertia', () => {
    expect(absCar().wheelInertiaKgM2).toBeCloseTo(0.9, 12);
  });

  it('a free-rolling wheel at 20 m/s: τ_limit = 5760 N·m', () => {
    expect(limitAt(absCar(), 20)).toBeCloseTo(5760, 6);
  });

  it('the drive torque adds to the limit, Sign(ω*)·τ_drive', () => {
    expect(limitAt(absCar(), 20, 1, 100)).toBeCloseTo(5860, 6);
    expect(limitAt(absCar(), 20, 1, -100)).toBeCloseTo(5660, 6);
  });

  it('reversing at 20 m/s mirrors it: the same limit, the drive torque with the sign of ω*', () => {
    // σ* = +0.08, F_x = +3200, ω* − ω = +16/3: τ_net = +5760, τ_limit = −(τ_drive − 5760).
    expect(limitAt(absCar(), -20)).toBeCloseTo(5760, 6);
    expect(limitAt(absCar(), -20, 1, -100)).toBeCloseTo(5860, 6);
  });

  it('a wheel spinning at 0.95·v/r: τ_limit = 5760 − 900·(0.05·20/0.3) = 2760 N·m', () => {
    expect(limitAt(absCar(), 20, 0.95)).toBeCloseTo(2760, 6);
    expect(limitAt(absCar(), -20, 0.95)).toBeCloseTo(2760, 6);
  });

  it('a locked wheel (ω = 0) gets no service brake: τ_limit = max(0, −54240) = 0', () => {
    // τ_net = 900·(18.4/0.3) − 960 = 54240 > 0.
    expect(limitAt(absCar(), 20, 0)).toBe(0);
    expect(limitAt(absCar(), -20, 0)).toBe(0);
  });

  it('at or below ABS_MIN_SPEED_MPS there is no limit (+∞), just above it there is one', () => {
    expect(ABS_MIN_SPEED_MPS).toBe(1.5);
    for (const v of [0, 1, 1.5, -1.5, -1]) expect(limitAt(absCar(), v)).toBe(Infinity);
    for (const v of [1.6, -1.6]) {
      const lim = limitAt(absCar(), v);
      expect(Number.isFinite(lim)).toBe(true);
      expect(lim).toBeGreaterThan(0);
    }
  });

  it('a target at a standing wheel (f·σ_p = 1) gives no limit: ω* = 0', () => {
    // C_t = 1, f = 1: σ_p = 1, σ* = −1, ω* = (v − v)/r = 0.
    expect(limitAt(absCar(1, 1), 20)).toBe(Infinity);
    expect(limitAt(absCar(1, 1), -20)).toBe(Infinity);
  });
});

describe('stageAbs caps the service brake at the limit', () => {
  it('leaves brakes below the limit alone and caps those above it; absActive the largest share', () => {
    const cfg = absCar();
    const { s, x } = setUp(cfg, 20);
    x.handbrake = 0;
    x.brakeNm.set([3000, 6000, 5760, 8000]);
    stageAbs(s, cfg, x);
    // Limits 5760 each: FL under it, RL exactly at it, FR and RR capped.
    for (let k = 0; k < 4; k++) expect(x.brakeNm[k]).toBeCloseTo([3000, 5760, 5760, 5760][k]!, 6);
    // Shares taken off: FR 240/6000 = 0.04, RR 2240/8000 = 0.28.
    expect(s.absActive).toBeCloseTo(0.28, 9);
  });

  it('absActive is the largest share, not the last wheel’s', () => {
    const cfg = absCar();
    const { s, x } = setUp(cfg, 20);
    x.handbrake = 0;
    x.brakeNm.set([8000, 6000, 0, 0]);
    stageAbs(s, cfg, x);
    // FL 2240/8000 = 0.28, then FR 240/6000 = 0.04.
    expect(s.absActive).toBeCloseTo(0.28, 9);
  });

  it('no braking: no change and absActive 0, and no limit computed', () => {
    const cfg = absCar();
    const { s, x } = setUp(cfg, 20);
    x.brakeNm.fill(0);
    s.absActive = 0.5;
    brakeLimitNm.fill(Number.NaN);
    stageAbs(s, cfg, x);
    expect([...x.brakeNm]).toEqual([0, 0, 0, 0]);
    expect(s.absActive).toBe(0);
    for (let k = 0; k < 4; k++) expect(brakeLimitNm[k]).toBeNaN();
  });

  it('the handbrake is not modulated: a rear wheel keeps at least its handbrake torque', () => {
    // handbrake 1: 0.5·1·2500 = 1250 N·m per rear wheel, part of brakeNm there.
    const cfg = absCar();
    const { s, x } = setUp(cfg, 20);
    x.handbrake = 1;
    s.wheelOmegaRadps[3] = 0; // RR locked: limit 0, so the handbrake alone remains.
    x.brakeNm.set([0, 0, 1250 + 8000, 1250 + 8000]);
    stageAbs(s, cfg, x);
    expect(x.brakeNm[2]).toBeCloseTo(5760, 6); // max(5760, 1250)
    expect(x.brakeNm[3]).toBe(1250); // max(0, 1250)
    // RL: (9250 − 5760)/8000 = 0.43625; RR: (9250 − 1250)/8000 = 1.
    expect(s.absActive).toBe(1);
  });

  it('a rear wheel with the handbrake alone (no service brake) is left to it', () => {
    const cfg = absCar();
    const { s, x } = setUp(cfg, 20, 0);
    x.handbrake = 1;
    x.brakeNm.set([0, 0, 1250, 1250]);
    brakeLimitNm.fill(Number.NaN);
    stageAbs(s, cfg, x);
    expect([...x.brakeNm]).toEqual([0, 0, 1250, 1250]);
    expect(s.absActive).toBe(0);
    expect(brakeLimitNm[2]).toBeNaN();
  });

  it('the handbrake does not count on the front wheels', () => {
    // A front wheel's 1250 N·m is all service brake: locked, its limit 0 takes all of it.
    const cfg = absCar();
    const { s, x } = setUp(cfg, 20, 0);
    x.handbrake = 1;
    x.brakeNm.set([1250, 0, 0, 0]);
    stageAbs(s, cfg, x);
    expect(x.brakeNm[0]).toBe(0);
    expect(s.absActive).toBe(1);
  });

  it('the share with the handbrake on: (total − limit)/service', () => {
    const cfg = absCar();
    const { s, x } = setUp(cfg, 20);
    x.handbrake = 1;
    x.brakeNm.set([0, 0, 1250 + 8000, 0]);
    stageAbs(s, cfg, x);
    expect(x.brakeNm[2]).toBeCloseTo(5760, 6);
    expect(s.absActive).toBeCloseTo(3490 / 8000, 9);
  });

  it('half the handbrake lever: 0.5·0.5·2500 = 625 N·m kept on a locked rear wheel', () => {
    const cfg = absCar();
    const { s, x } = setUp(cfg, 20, 0);
    x.handbrake = 0.5;
    x.brakeNm.set([0, 0, 625 + 1000, 0]);
    stageAbs(s, cfg, x);
    expect(x.brakeNm[2]).toBe(625);
    expect(s.absActive).toBe(1);
  });
});
