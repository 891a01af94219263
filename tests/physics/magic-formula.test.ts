/**
 * The Magic Formula tyre against closed forms: its curve, combined slip and load sensitivity
 * (module level), locked-wheel braking at the sliding value D·g(1), and the linear range's
 * axle cornering stiffness B·C·D against the linear bicycle model.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  MF_IO,
  compileMfCurve,
  loadSensitiveMu,
  mfSecants,
  mfShape,
} from '../../packages/car-physics-engine/src/physics/magic-formula';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { G, car, controls, drive, held, start } from './helpers';

const L = 2.65;

/** The sliding value of a pure curve at x = 1: sin(C·atan(B − E·(B − atan B))). */
function slidingValue(b: number, c: number, e: number): number {
  return Math.sin(c * Math.atan(b - e * (b - Math.atan(b))));
}

/** Combined forces (F_x, F_y) of one tyre at slips (σ, α) under friction limit D. */
function combined(sigma: number, alpha: number, d: number, circle = true): [number, number] {
  const cfg = car('corvette', { model: { tyre: 'magicFormula' } });
  MF_IO.sigma = sigma;
  MF_IO.alpha = alpha;
  MF_IO.peakN = d;
  mfSecants(cfg.mfLong, cfg.mfLat, circle);
  return [MF_IO.gx * sigma, -MF_IO.gy * alpha];
}

describe('Magic Formula curve and combined slip', () => {
  const cfg = car('corvette', { model: { tyre: 'magicFormula' } });
  const t = cfg.params.tyres;

  it('finds the peak where C·atan(B·x − E·(B·x − atan B·x)) = π/2', () => {
    for (const curve of [cfg.mfLong, cfg.mfLat]) {
      const bx = curve.b * curve.peakSlip;
      const phi = curve.c * Math.atan(bx - curve.e * (bx - Math.atan(bx)));
      expect(phi).toBeCloseTo(Math.PI / 2, 6);
      expect(curve.peakValue).toBeCloseTo(1, 10);
    }
    // A curve that still rises at the end of the range (C near 1, E = 1) has its peak there.
    const flat = compileMfCurve(10, 1.1, 1, 1);
    expect(flat.peakSlip).toBeCloseTo(1, 6);
  });

  it('reproduces each pure curve when the other slip is zero', () => {
    const d = 4000;
    for (const x of [0.01, 0.05, 0.1, 0.2, 0.5, 1]) {
      expect(combined(x, 0, d)[0]).toBeCloseTo(d * mfShape(t.mfLongB, t.mfLongC, t.mfLongE, x), 6);
      expect(combined(-x, 0, d)[0]).toBeCloseTo(
        -d * mfShape(t.mfLongB, t.mfLongC, t.mfLongE, x),
        6,
      );
      expect(combined(0, x, d)[1]).toBeCloseTo(-d * mfShape(t.mfLatB, t.mfLatC, t.mfLatE, x), 6);
    }
  });

  it('reads its curves from tables that match the closed form, inside and beyond them', () => {
    // ρ up to 40 (past the table's 16); the step's secant G/D = g(ρ·x_p)/(ρ·x_p).
    for (let i = 1; i <= 4000; i++) {
      const rho = i * 0.01 + 0.001 * Math.sin(i);
      for (const [curve, alpha] of [
        [cfg.mfLong, false],
        [cfg.mfLat, true],
      ] as const) {
        const x = rho * curve.peakSlip;
        const [fx, fy] = alpha ? combined(0, x, 1) : combined(x, 0, 1);
        const want = mfShape(curve.b, curve.c, curve.e, x);
        expect(Math.abs((alpha ? -fy : fx) - want)).toBeLessThan(1e-9);
      }
    }
  });

  it('never exceeds D in any direction, and is continuous in the slip direction', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1.5, max: 1.5, noNaN: true }),
        (sigma, alpha) => {
          const [fx, fy] = combined(sigma, alpha, 1000);
          expect(Math.hypot(fx, fy)).toBeLessThanOrEqual(1000 * (1 + 1e-12));
          // A small turn of the slip vector moves the force a little.
          const [gx, gy] = combined(
            sigma * Math.cos(1e-4) - alpha * Math.sin(1e-4),
            sigma * Math.sin(1e-4) + alpha * Math.cos(1e-4),
            1000,
          );
          expect(Math.hypot(gx - fx, gy - fy)).toBeLessThan(5);
        },
      ),
      { seed: 3, numRuns: 300 },
    );
    // Combined slip costs grip: at the longitudinal peak with a lateral slip, F_x is smaller.
    expect(combined(cfg.mfLong.peakSlip, 0.05, 1000)[0]).toBeLessThan(
      combined(cfg.mfLong.peakSlip, 0, 1000)[0],
    );
  });

  it('makes a loaded tyre grip less per newton: μ(F_z) = μ·max(0.2, 1 − k·(F_z − F_z0)/F_z0)', () => {
    expect(loadSensitiveMu(1, 0.2, 4000, 4000)).toBe(1);
    expect(loadSensitiveMu(1, 0.2, 4000, 6000)).toBeCloseTo(0.9, 12);
    expect(loadSensitiveMu(1, 0.2, 4000, 2000)).toBeCloseTo(1.1, 12);
    expect(loadSensitiveMu(1, 0.5, 4000, 40000)).toBeCloseTo(0.2, 12);
    expect(loadSensitiveMu(1.3, 0, 4000, 9000)).toBe(1.3);
  });
});

describe('Magic Formula tyre on the car', () => {
  const lockUp = (loadSensitivity: number) =>
    car('corvette', {
      model: { tyre: 'magicFormula', lateral: 'dynamic', drag: false, rollingResistance: false },
      tyres: { loadSensitivity },
      brakes: { maxTorqueNm: 40000 },
    });

  /** Mean deceleration while the car slows from 25 to 5 m/s with every wheel locked. */
  function lockedDecel(loadSensitivity: number): {
    decel: number;
    cfg: ReturnType<typeof lockUp>;
    locked: boolean;
  } {
    const cfg = lockUp(loadSensitivity);
    const s = start(cfg, { speedMps: 30, gear: 0 });
    let t25 = NaN;
    let t5 = NaN;
    let locked = true;
    drive(s, cfg, controls({ brake: 1 }), 5, 0.001, (st) => {
      if (Number.isNaN(t25) && st.vLongMps <= 25) t25 = st.timeS;
      if (!Number.isNaN(t25) && st.vLongMps > 5)
        locked &&= st.wheelOmegaRadps.every((w) => w === 0);
      if (st.vLongMps <= 5) {
        t5 = st.timeS;
        return true;
      }
    });
    return { decel: 20 / (t5 - t25), cfg, locked };
  }

  it('brakes on locked wheels at its sliding value μ·g·sin(C·atan(B − E·(B − atan B)))', () => {
    const { decel, cfg, locked } = lockedDecel(0);
    const t = cfg.params.tyres;
    expect(locked).toBe(true);
    const expected = t.frictionCoefficient * G * slidingValue(t.mfLongB, t.mfLongC, t.mfLongE);
    expect(Math.abs(decel / expected - 1)).toBeLessThan(2e-3);
    // The sliding value is below the peak (the curve falls), so this is not the peak's μ·g.
    expect(expected).toBeLessThan(0.95 * t.frictionCoefficient * G);
  });

  it('loses grip to the load transfer of braking when the tyre is load sensitive', () => {
    const k = 0.3;
    const { decel, cfg } = lockedDecel(k);
    const p = cfg.params;
    const t = p.tyres;
    const m = p.chassis.massKg;
    const w = m * G;
    const { cgToFrontAxleM: b, cgToRearAxleM: c, cgHeightM: h } = p.chassis;
    // Fixed point of a = Σ μ(W_i)·W_i·g(1)/m with W_f = (c/L)·W + (h/L)·m·a (braking).
    let a = 5;
    for (let i = 0; i < 100; i++) {
      const wf = (c / L) * w + (h / L) * m * a;
      const wr = w - wf;
      const mu = (z: number) => loadSensitiveMu(t.frictionCoefficient, k, t.nominalLoadN, z);
      a =
        ((2 * mu(wf / 2) * (wf / 2) + 2 * mu(wr / 2) * (wr / 2)) *
          slidingValue(t.mfLongB, t.mfLongC, t.mfLongE)) /
        m;
    }
    expect(b + c).toBeCloseTo(L, 12);
    expect(Math.abs(decel / a - 1)).toBeLessThan(2e-3);
    expect(decel).toBeLessThan(lockedDecel(0).decel * 0.999);
  });

  // A linear test car: static loads, rolling wheels, no drive, no drag, speed held by the rig.
  const linear = (loadSensitivity: number) =>
    car('corvette', {
      model: {
        tyre: 'magicFormula',
        lateral: 'dynamic',
        wheels: 'rolling',
        drive: 'constantForce',
        weightTransfer: false,
        drag: false,
        rollingResistance: false,
      },
      tyres: { loadSensitivity },
    });

  function steady(cfg: ReturnType<typeof linear>, v: number, delta: number): CarState {
    const s = held(start(cfg, { speedMps: v }), v);
    return drive(s, cfg, controls({ steer: delta / cfg.params.steering.maxAngleRad }), 8);
  }

  it('has axle cornering stiffness B·C·D in the linear range, as the bicycle model predicts', () => {
    // Load sensitivity 0.5 makes the lighter rear axle's tyres grip more per newton than the
    // front's: a little understeer, K = (m/L)·(c/C_f − b/C_r) with C = B·C·Σμ(F_z)·F_z.
    const cfg = linear(0.5);
    const p = cfg.params;
    const t = p.tyres;
    const m = p.chassis.massKg;
    const { cgToFrontAxleM: b, cgToRearAxleM: c } = p.chassis;
    const zf = (m * G * c) / L / 2;
    const zr = (m * G * b) / L / 2;
    const mu = (z: number) =>
      loadSensitiveMu(t.frictionCoefficient, t.loadSensitivity, t.nominalLoadN, z);
    const cf = t.mfLatB * t.mfLatC * 2 * mu(zf) * zf;
    const cr = t.mfLatB * t.mfLatC * 2 * mu(zr) * zr;
    const v = 20;
    const delta = 0.005;
    const s = steady(cfg, v, delta);
    const k = (m / L) * (c / cf - b / cr);
    const r = (v * delta) / (L + k * v * v);
    expect(Math.abs(s.yawRateRadps / r - 1)).toBeLessThan(1e-3);
    // …which the tolerance tells apart from neutral steer:
    expect(Math.abs(s.yawRateRadps / ((v * delta) / L) - 1)).toBeGreaterThan(5e-3);
    // The front axle's force over its slip angle is its cornering stiffness.
    const fyFront = s.tyreForceLatN[0]! + s.tyreForceLatN[1]!;
    expect(Math.abs(-fyFront / s.slipAngleFrontRad / cf - 1)).toBeLessThan(1e-3);
  });

  it('is neutral in the linear range without load sensitivity (the same curve front and rear)', () => {
    const v = 20;
    const delta = 0.005;
    const s = steady(linear(0), v, delta);
    expect(Math.abs(s.yawRateRadps / ((v * delta) / L) - 1)).toBeLessThan(1e-3);
  });
});
