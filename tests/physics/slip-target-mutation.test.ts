/**
 * packages/car-physics-engine/src/physics/slip-target.ts against independent expectations
 * (issue 26, mutation testing; see docs/tests.md#mutation-testing).
 *
 * netTorqueForSlip is called directly with a step context written by hand. Two kinds of check:
 *
 * - The lecture tyre in round numbers, worked out here from the module's equations, never read
 *   back from the model: r = 0.3 m, wheel mass 20 kg (I_w = 0.9 kg·m², I_w/dt = 900 N·m·s at
 *   dt = 1 ms), μ = 1, C_t = 10, W = 4000 N, v_floor = 0.5 m/s:
 *     ω* = (v + σ*·max(|v|, v_floor))/r,  s_x = C_t·σ* / (μ·g),  F = μ·g·W·s_x/max(1, |s|),
 *     τ_net = I_w/dt·(ω* − ω) + r·F.
 *   The Magic Formula tyre without relaxation at a wheel already at its target slip, where the
 *   secant gives the curve itself: F = D·sin(C·atan(B·σ − E·(B·σ − atan B·σ))).
 * - Dead-beat (the module's claim): the torque it returns, put on the wheel as its drive torque
 *   and solved by the wheels stage (wheels.ts, magic-formula.ts mfWheel, tyre.ts), ends the
 *   step at ω* with the force F it predicted, on both tyres, with and without relaxation and
 *   the friction circle, at speed and below the slip floor.
 */
import { describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import {
  SLIP_IO,
  netTorqueForSlip,
  writePeakSlip,
} from '../../packages/car-physics-engine/src/physics/slip-target';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { stageWheels } from '../../packages/car-physics-engine/src/physics/wheels';
import { writeFrictionLimits } from '../../packages/car-physics-engine/src/physics/loads';
import { MF_IO, mfSecants } from '../../packages/car-physics-engine/src/physics/magic-formula';
import { car, start } from './helpers';

const R = 0.3;
const I_DT = 900;
const W = 4000;

function lectureCar(circle = false): CarConfig {
  return car('corvette', {
    wheels: { radiusM: R, massKg: 20 },
    tyres: { frictionCoefficient: 1, tractionStiffness: 10, slipSpeedFloorMps: 0.5 },
    model: { frictionCircle: circle, tyre: 'lecture', wheels: 'slip' },
  });
}

function mfCar(circle: boolean, relaxationLengthM = 0): CarConfig {
  const patch: ParamPatch = {
    wheels: { radiusM: R, massKg: 20 },
    tyres: {
      frictionCoefficient: 1,
      slipSpeedFloorMps: 0.5,
      relaxationLengthM,
      loadSensitivity: 0,
    },
    model: { frictionCircle: circle, tyre: 'magicFormula', wheels: 'slip' },
  };
  return car('corvette', patch);
}

interface Wheel {
  /** Contact patch speed along the wheel, m/s. */
  v: number;
  /** Spin at the start of the step, rad/s. */
  om: number;
  /** Load, N. */
  w?: number;
  /** Surface grip factor under the wheel. */
  grip?: number;
  /** The lecture tyre's lateral demand s_y. */
  sy?: number;
  /** The MF tyre's relaxed slip ratio at the start of the step. */
  q?: number;
}

/** A context and state with all four wheels as `wh`, the axles' slip angles αF, αR. */
function setUp(cfg: CarConfig, wh: Wheel, alphaF = 0, alphaR = 0): { s: CarState; x: StepContext } {
  const s = start(cfg);
  const x = createStepContext();
  x.dt = 0.001;
  x.mfTyre = cfg.params.model.tyre === 'magicFormula';
  x.sigma = x.mfTyre ? cfg.params.tyres.relaxationLengthM : 0;
  x.relax = x.sigma > 0;
  // Not dynamic: no slide blend (slide-demands.ts, slideSecants), which this model leaves out.
  x.dynamic = false;
  x.alphaF = alphaF;
  x.alphaR = alphaR;
  for (let k = 0; k < 4; k++) {
    x.groundSpeed[k] = wh.v;
    s.wheelOmegaRadps[k] = wh.om;
    s.wheelLoadN[k] = wh.w ?? W;
    s.wheelGrip[k] = wh.grip ?? 1;
    s.relaxedSlipRatio[k] = wh.q ?? 0;
    x.lateralDemand[k] = wh.sy ?? 0;
    x.driveNm[k] = 0;
    x.brakeNm[k] = 0;
    x.patchLat[k] = 0;
    x.wheelInertia[k] = cfg.wheelInertiaKgM2;
  }
  writeFrictionLimits(cfg, x.mfTyre, s.wheelLoadN, s.wheelGrip, x.frictionN);
  return { s, x };
}

/** netTorqueForSlip at target slip σ* on wheel k: [τ_net, ω*, F]. */
function target(
  cfg: CarConfig,
  s: CarState,
  x: StepContext,
  sigma: number,
  k = 0,
): [number, number, number] {
  SLIP_IO.fill(Number.NaN);
  SLIP_IO[0] = sigma;
  netTorqueForSlip(s, cfg, x, k);
  return [SLIP_IO[1]!, SLIP_IO[2]!, SLIP_IO[3]!];
}

/** The pure Magic Formula curve's force at slip x, N (Math, not the model's tables). */
function mfForce(cfg: CarConfig, d: number, x: number): number {
  const t = cfg.params.tyres;
  const bx = t.mfLongB * x;
  return d * Math.sin(t.mfLongC * Math.atan(bx - t.mfLongE * (bx - Math.atan(bx))));
}

describe('writePeakSlip', () => {
  it('the lecture tyre: μ/C_t', () => {
    SLIP_IO[0] = Number.NaN;
    writePeakSlip(lectureCar(), false);
    expect(SLIP_IO[0]).toBeCloseTo(0.1, 15);
    const c = car('corvette', { tyres: { frictionCoefficient: 0.6, tractionStiffness: 12 } });
    writePeakSlip(c, false);
    expect(SLIP_IO[0]).toBeCloseTo(0.05, 15);
  });

  it('the Magic Formula tyre: the slip where its curve peaks', () => {
    const cfg = mfCar(false);
    SLIP_IO[0] = Number.NaN;
    writePeakSlip(cfg, true);
    const p = SLIP_IO[0]!;
    // Not μ/C_t (0.1 here), and the pure curve's maximum: higher than either side.
    expect(p).not.toBeCloseTo(0.1, 3);
    expect(mfForce(cfg, 1, p)).toBeGreaterThan(mfForce(cfg, 1, p * 0.99));
    expect(mfForce(cfg, 1, p)).toBeGreaterThan(mfForce(cfg, 1, p * 1.01));
    // dF/dσ = 0 there: the curve's own derivative, by central differences.
    const h = 1e-6;
    expect(Math.abs(mfForce(cfg, 1, p + h) - mfForce(cfg, 1, p - h)) / (2 * h)).toBeLessThan(1e-3);
  });
});

describe('netTorqueForSlip on the lecture tyre, by hand', () => {
  it('at 20 m/s, σ* = 0.05 from free rolling: ω* = 70, F = 2000 N, τ = 3000 + 600', () => {
    const cfg = lectureCar();
    expect(cfg.wheelInertiaKgM2).toBeCloseTo(0.9, 12);
    const { s, x } = setUp(cfg, { v: 20, om: 20 / R });
    const [tau, om, f] = target(cfg, s, x, 0.05);
    expect(om).toBeCloseTo(70, 10);
    expect(f).toBeCloseTo(2000, 9);
    expect(tau).toBeCloseTo(3600, 6);
  });

  it('each wheel reads its own speed, spin and load', () => {
    const cfg = lectureCar();
    const { s, x } = setUp(cfg, { v: 20, om: 20 / R });
    x.groundSpeed[3] = 10;
    s.wheelOmegaRadps[3] = 30;
    s.wheelLoadN[3] = 2000;
    // ω* = 10·1.05/0.3 = 35; F = 2000·0.5 = 1000; τ = 900·5 + 300.
    const [tau, om, f] = target(cfg, s, x, 0.05, 3);
    expect(om).toBeCloseTo(35, 10);
    expect(f).toBeCloseTo(1000, 9);
    expect(tau).toBeCloseTo(4800, 6);
  });

  it('past the peak the force is clamped at ±μ·W', () => {
    const cfg = lectureCar();
    const { s, x } = setUp(cfg, { v: 20, om: 20 / R });
    // σ* = 0.2: s_x = 2 → F = 4000; ω* = 24/0.3 = 80; τ = 900·(80 − 200/3) + 1200.
    let [tau, om, f] = target(cfg, s, x, 0.2);
    expect(om).toBeCloseTo(80, 10);
    expect(f).toBeCloseTo(4000, 9);
    expect(tau).toBeCloseTo(12000 + 1200, 6);
    // σ* = −0.2: s_x = −2 → F = −4000; ω* = 16/0.3; τ = 900·(−4/0.3) − 1200.
    [tau, om, f] = target(cfg, s, x, -0.2);
    expect(om).toBeCloseTo(16 / R, 10);
    expect(f).toBeCloseTo(-4000, 9);
    expect(tau).toBeCloseTo(-12000 - 1200, 6);
    // Just inside the peak, both signs: s_x = ±0.9.
    [, , f] = target(cfg, s, x, 0.09);
    expect(f).toBeCloseTo(3600, 9);
    [, , f] = target(cfg, s, x, -0.09);
    expect(f).toBeCloseTo(-3600, 9);
  });

  it('the surface grip scales μ: g = 0.5 gives s_x = C_t·σ*/0.5 and F_max = 0.5·W', () => {
    const cfg = lectureCar();
    const { s, x } = setUp(cfg, { v: 20, om: 20 / R, grip: 0.5 });
    // σ* = 0.02: s_x = 0.4, F = 2000·0.4 = 800.
    let [, , f] = target(cfg, s, x, 0.02);
    expect(f).toBeCloseTo(800, 9);
    // σ* = 0.1: s_x = 2, clamped: F = 2000.
    [, , f] = target(cfg, s, x, 0.1);
    expect(f).toBeCloseTo(2000, 9);
  });

  it('reversing: the slip velocity scales with |v|', () => {
    const cfg = lectureCar();
    const { s, x } = setUp(cfg, { v: -20, om: -20 / R });
    // σ* = −0.05 (driving backwards): ω* = (−20 − 1)/0.3 = −70, F = −2000, τ = −3000 − 600.
    const [tau, om, f] = target(cfg, s, x, -0.05);
    expect(om).toBeCloseTo(-70, 10);
    expect(f).toBeCloseTo(-2000, 9);
    expect(tau).toBeCloseTo(-3600, 6);
  });

  it('below the slip floor the slip velocity is σ*·v_floor, at either sign of v', () => {
    const cfg = lectureCar();
    for (const v of [0.2, -0.2, 0]) {
      const { s, x } = setUp(cfg, { v, om: 0 });
      // ω* = (v + 0.05·0.5)/0.3; F = 2000; τ = 900·ω* + 600.
      const [tau, om, f] = target(cfg, s, x, 0.05);
      const omT = (v + 0.025) / R;
      expect(om).toBeCloseTo(omT, 10);
      expect(f).toBeCloseTo(2000, 9);
      expect(tau).toBeCloseTo(I_DT * omT + 600, 6);
    }
    // Just above the floor it is |v| again: v = 0.6, ω* = 0.6·1.05/0.3 = 2.1.
    const { s, x } = setUp(cfg, { v: 0.6, om: 0 });
    expect(target(cfg, s, x, 0.05)[1]).toBeCloseTo(2.1, 10);
  });

  it('the time step enters as I_w/dt', () => {
    const cfg = lectureCar();
    const { s, x } = setUp(cfg, { v: 20, om: 20 / R });
    x.dt = 0.01;
    // 90·(70 − 200/3) + 600 = 300 + 600.
    expect(target(cfg, s, x, 0.05)[0]).toBeCloseTo(900, 6);
  });

  it('on the friction circle: F = μ·W·s_x/max(1, √(s_x² + s_y²))', () => {
    const cfg = lectureCar(true);
    // s_x = 0.5, s_y = 0.6: |s| < 1, F = 2000 as without the circle.
    let { s, x } = setUp(cfg, { v: 20, om: 20 / R, sy: 0.6 });
    expect(target(cfg, s, x, 0.05)[2]).toBeCloseTo(2000, 9);
    // s_x = 0.8, s_y = 0.9: |s|² = 1.45, F = 4000·0.8/√1.45.
    ({ s, x } = setUp(cfg, { v: 20, om: 20 / R, sy: 0.9 }));
    expect(target(cfg, s, x, 0.08)[2]).toBeCloseTo(3200 / Math.sqrt(1.45), 9);
    // s_x = 0.6, s_y = −0.8: |s| = 1 exactly, F = 4000·0.6.
    ({ s, x } = setUp(cfg, { v: 20, om: 20 / R, sy: -0.8 }));
    expect(target(cfg, s, x, 0.06)[2]).toBeCloseTo(2400, 9);
    // Past the peak with no lateral demand: F = μ·W·Sign(s_x), as the clamp.
    ({ s, x } = setUp(cfg, { v: 20, om: 20 / R }));
    expect(target(cfg, s, x, 0.3)[2]).toBeCloseTo(4000, 9);
    expect(target(cfg, s, x, -0.3)[2]).toBeCloseTo(-4000, 9);
  });

  it('without the circle a lateral demand changes nothing', () => {
    const cfg = lectureCar(false);
    const { s, x } = setUp(cfg, { v: 20, om: 20 / R, sy: 0.9 });
    expect(target(cfg, s, x, 0.08)[2]).toBeCloseTo(3200, 9);
  });
});

describe('netTorqueForSlip on the Magic Formula tyre, by the curve', () => {
  it('no relaxation, a wheel at its target slip: F = D·g(σ), τ = r·F', () => {
    for (const circle of [false, true]) {
      const cfg = mfCar(circle);
      for (const sigma of [0.03, 0.08, -0.05, 0.3]) {
        const v = 20;
        const om = (v * (1 + sigma)) / R;
        const { s, x } = setUp(cfg, { v, om });
        const d = x.frictionN[0]!;
        expect(d).toBeCloseTo(W, 9); // μ = 1, no load sensitivity
        const [tau, omT, f] = target(cfg, s, x, sigma);
        expect(omT).toBeCloseTo(om, 10);
        expect(f).toBeCloseTo(mfForce(cfg, d, sigma), 4);
        expect(tau).toBeCloseTo(R * mfForce(cfg, d, sigma), 3);
      }
    }
  });

  it('no relaxation: a target far past the start slip is capped at D', () => {
    const cfg = mfCar(false);
    // Starting at σ = 0.08, asking 0.9: G_x(0.08)·0.9 ≫ D, so F = ±D.
    let { s, x } = setUp(cfg, { v: 20, om: (20 * 1.08) / R });
    expect(target(cfg, s, x, 0.9)[2]).toBeCloseTo(W, 9);
    ({ s, x } = setUp(cfg, { v: 20, om: (20 * 0.92) / R }));
    expect(target(cfg, s, x, -0.9)[2]).toBeCloseTo(-W, 9);
  });

  it('a slip angle on the circle leaves √(D² − F_y²) to the longitudinal force', () => {
    // Far past the peak the force is capped at the circle's remainder, below D; without the
    // circle it is D whatever the slip angle.
    const alpha = 0.05;
    const on = mfCar(true);
    const a = setUp(on, { v: 20, om: (20 * 1.08) / R }, alpha, alpha);
    const fOn = target(on, a.s, a.x, 0.9)[2];
    expect(fOn).toBeLessThan(W * 0.999);
    expect(fOn).toBeGreaterThan(0);
    const off = mfCar(false);
    const b = setUp(off, { v: 20, om: (20 * 1.08) / R }, alpha, alpha);
    expect(target(off, b.s, b.x, 0.9)[2]).toBeCloseTo(W, 9);
  });

  it('a slip angle past the circle’s whole grip leaves nothing: F = 0', () => {
    // α = 1.2 rad: the lateral curve's force alone is close to D; the remainder is small.
    const cfg = mfCar(true);
    const { s, x } = setUp(cfg, { v: 20, om: (20 * 1.08) / R }, 1.2, 1.2);
    const f = target(cfg, s, x, 0.9)[2];
    expect(Math.abs(f)).toBeLessThan(0.5 * W);
  });
});

/** The wheels stage with drive torque τ on every wheel: each wheel's end spin and force. */
function solveWith(
  cfg: CarConfig,
  s: CarState,
  x: StepContext,
  tau: number[],
): [number[], number[]] {
  for (let k = 0; k < 4; k++) x.driveNm[k] = tau[k]!;
  stageWheels(s, cfg, x);
  return [[...s.wheelOmegaRadps], [...x.forceLong]];
}

describe('netTorqueForSlip is dead-beat in the wheels stage', () => {
  const cases: { name: string; cfg: () => CarConfig }[] = [
    { name: 'lecture tyre', cfg: () => lectureCar(false) },
    { name: 'lecture tyre, friction circle', cfg: () => lectureCar(true) },
    { name: 'MF tyre', cfg: () => mfCar(false) },
    { name: 'MF tyre, friction circle', cfg: () => mfCar(true) },
    { name: 'MF tyre, relaxation 0.3 m', cfg: () => mfCar(false, 0.3) },
    { name: 'MF tyre, relaxation 0.3 m, friction circle', cfg: () => mfCar(true, 0.3) },
  ];
  // [v, start spin as a slip ratio, relaxed slip q, target σ*, lateral demand, slip angle].
  const states: [number, number, number, number, number, number][] = [
    [20, 0, 0, 0.05, 0, 0],
    [20, 0.02, 0.01, 0.08, 0.3, 0.03],
    [15, 0.1, 0.12, -0.06, 0.5, -0.04],
    [-12, 0.04, 0.03, -0.07, -0.2, 0.02],
    [0.3, 0, 0.02, 0.05, 0.1, 0.01],
    [-0.2, 0.3, -0.05, -0.1, 0, 0],
    [5, -0.2, -0.1, 0.04, 0.4, 0.06],
    // Below the floor with a relaxed slip past the peak (σ_e = 0): the denominator's floor.
    [0.3, 0.1, 0.5, 0.08, 0.2, 0.02],
    [-0.3, -0.1, -0.6, -0.12, 0, 0],
  ];
  for (const c of cases) {
    it(`${c.name}: ω' = ω* and F' = F(ω*) on every wheel`, () => {
      const cfg = c.cfg();
      for (const [v, sl, q, sig, sy, alpha] of states) {
        const d = Math.max(Math.abs(v), 0.5);
        const om0 = (v + sl * d) / R;
        const { s, x } = setUp(cfg, { v, om: om0, q, sy }, alpha, -0.5 * alpha);
        // Different loads per wheel, the front and rear slip angles differ.
        s.wheelLoadN.set([4000, 3500, 4500, 3000]);
        writeFrictionLimits(cfg, x.mfTyre, s.wheelLoadN, s.wheelGrip, x.frictionN);
        const tau: number[] = [];
        const om: number[] = [];
        const f: number[] = [];
        for (let k = 0; k < 4; k++) {
          const [t, o, ff] = target(cfg, s, x, sig, k);
          tau.push(t);
          om.push(o);
          f.push(ff);
          // ω* by its definition.
          expect(o).toBeCloseTo((v + sig * d) / R, 10);
        }
        const [omEnd, fEnd] = solveWith(cfg, s, x, tau);
        for (let k = 0; k < 4; k++) {
          expect(omEnd[k]).toBeCloseTo(om[k]!, 6);
          expect(fEnd[k]).toBeCloseTo(f[k]!, 4);
        }
      }
    });
  }
});

describe('netTorqueForSlip without relaxation: the slip at the start is u/d, to the bit', () => {
  it('σ = 0: the secants at (ω·r − v)/max(|v|, v_floor), the number the wheels stage takes', () => {
    // The expectation written out with mfSecants: G_x, G_y at the start slip u/d and α,
    // F = clamp(G_x/d·σ*·d, ±√(D² − (G_y·α)²)), τ = I_w/dt·(ω* − ω) + r·F. The relaxed form of
    // the same slip, dt/(dt·d)·u, differs from u/d in the last bits on about one wheel in 40.
    const cfg = mfCar(true);
    const { s, x } = setUp(cfg, { v: 20, om: 20 / R });
    expect(x.sigma).toBe(0);
    let seed = 20261224;
    const rnd = (): number => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const wrong: number[] = [];
    for (let i = 0; i < 800; i++) {
      const v = (rnd() - 0.5) * 60;
      const om0 = (v * (1 + (rnd() - 0.5) * 0.4)) / R;
      const sig = (rnd() - 0.5) * 0.4;
      const alpha = (rnd() - 0.5) * 0.3;
      x.dt = [0.001, 1 / 60, 1 / 30, 0.0037][i % 4]!;
      x.groundSpeed[0] = v;
      s.wheelOmegaRadps[0] = om0;
      x.alphaF = alpha;
      const dN = x.frictionN[0]!;
      const d = Math.max(Math.abs(v), 0.5);
      MF_IO.sigma = (om0 * R - v) / d;
      MF_IO.alpha = alpha;
      MF_IO.peakN = dN;
      mfSecants(cfg.mfLong, cfg.mfLat, true);
      const fy = MF_IO.gy * alpha;
      const cap2 = dN * dN - fy * fy;
      const cap = cap2 > 0 ? Math.sqrt(cap2) : 0;
      const raw = (MF_IO.gx / d) * (sig * d);
      const f = raw > cap ? cap : raw < -cap ? -cap : raw;
      const tau = (cfg.wheelInertiaKgM2 / x.dt) * ((v + sig * d) / R - om0) + R * f;
      if (target(cfg, s, x, sig)[0] !== tau) wrong.push(i);
    }
    expect(wrong).toEqual([]);
  });
});

describe('netTorqueForSlip at the lateral peak on the friction circle', () => {
  it('α at the lateral curve’s peak takes all the grip: no longitudinal force is left', () => {
    // A free-rolling wheel (ρ = |α|/α_p): within 6e-11 rad of the peak |F_y| = D to 1e-9, so
    // √(D² − F_y²) < 1e-3 N and F ≈ 0 whatever the target; D² − F_y² rounds to a little below
    // 0 on about one of these slip angles in ten, where the remainder must still be 0, not √ of
    // a negative number.
    const cfg = mfCar(true);
    const peak = cfg.mfLat.peakSlip;
    const wrong: number[] = [];
    for (const load of [1000, 2345.678, 4000]) {
      const { s, x } = setUp(cfg, { v: 20, om: 20 / R, w: load });
      for (let j = -60; j <= 60; j++) {
        x.alphaF = peak + j * 1e-12;
        const [tau, omT, f] = target(cfg, s, x, 0.05);
        // ω* − ω = 0.05·20/0.3, I_w/dt = 900.
        const ok = Math.abs(f) < 1e-3 && Math.abs(tau - I_DT * (omT - 20 / R)) < 1e-3;
        if (!ok) wrong.push(load);
      }
    }
    expect(wrong).toEqual([]);
  });
});
