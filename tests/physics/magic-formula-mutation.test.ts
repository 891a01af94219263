/**
 * packages/car-physics-engine/src/physics/magic-formula.ts against closed forms (issue 26,
 * mutation testing; see docs/tests.md#mutation-testing).
 *
 * Curves compiled here from round coefficients (longitudinal B = 10, C = 1.9, E = 0.97;
 * lateral B = 8, C = 1.3, E = −0.5) and checked against the formula written out with Math:
 * g(x) = sin(C·atan(B·x − E·(B·x − atan B·x))), its peak where C·atan ψ = π/2, the secants
 * G = D·g(ρ·x_p)/(ρ·x_p) of the normalised combined slip ρ, the slope ratio g'(x)/(B·C), the
 * load-sensitive μ, and one wheel's spin on the tyre's secant,
 *   I/dt·(ω' − ω) = τ − r·clamp(f_c + k·(ω'·r − v), ±cap) − τ_b·Sign(ω'),
 * solved here in closed form (it is linear in ω' between the caps).
 */
import { beforeEach, describe, expect, it, vi } from 'vitest';
import {
  MF_IO,
  MF_LAT_SLIP_MAX_RAD,
  MF_LONG_SLIP_MAX,
  MF_TABLE_RHO_MAX,
  type MfCurve,
  compileMfCurve,
  loadSensitiveMu,
  mfPureForceN,
  mfSecants,
  mfShape,
  mfSlopeRatio,
  mfWheel,
} from '../../packages/car-physics-engine/src/physics/magic-formula';
import { slideWeight } from '../../packages/car-physics-engine/src/physics/slide';
import type { WheelSolve } from '../../packages/car-physics-engine/src/physics/tyre';
import { wheelSolve } from './helpers';
import { ulpStep } from './ulps';

const g = (b: number, c: number, e: number, x: number): number =>
  Math.sin(c * Math.atan(b * x - e * (b * x - Math.atan(b * x))));

/** g'(x) by its closed form. */
const dg = (b: number, c: number, e: number, x: number): number => {
  const bx = b * x;
  const psi = bx - e * (bx - Math.atan(bx));
  return (c * Math.cos(c * Math.atan(psi)) * b * (1 - e + e / (1 + bx * bx))) / (1 + psi * psi);
};

/** The slip of the peak: ψ(x) = tan(π/(2C)), by bisection (ψ rises for E ≤ 1). */
function peakOf(b: number, c: number, e: number): number {
  const target = Math.tan(Math.PI / (2 * c));
  let lo = 0;
  let hi = 100;
  for (let i = 0; i < 200; i++) {
    const m = 0.5 * (lo + hi);
    const psi = b * m - e * (b * m - Math.atan(b * m));
    if (psi > target) hi = m;
    else lo = m;
  }
  return 0.5 * (lo + hi);
}

// Compiled in each test, not at import: code run while the test file loads is a "static"
// mutant to Stryker, which its vitest runner activates too late (stryker-js issue #6144).
let LON: MfCurve;
let LAT: MfCurve;
beforeEach(() => {
  LON = compileMfCurve(10, 1.9, 0.97, 1);
  LAT = compileMfCurve(8, 1.3, -0.5, MF_LAT_SLIP_MAX_RAD);
});

describe('the curve, its peak and its table', () => {
  it('the ranges searched for the peak: a slip ratio of 1 (locked), a slip angle of π/2', () => {
    expect(MF_LONG_SLIP_MAX).toBe(1);
    expect(MF_LAT_SLIP_MAX_RAD).toBe(Math.PI / 2);
  });

  it('mfShape is sin(C·atan(B·x − E·(B·x − atan B·x))), odd in x', () => {
    for (const x of [0, 0.01, 0.1, 0.3, 1, -0.2]) {
      expect(mfShape(10, 1.9, 0.97, x)).toBeCloseTo(g(10, 1.9, 0.97, x), 13);
      expect(mfShape(8, 1.3, -0.5, x)).toBeCloseTo(g(8, 1.3, -0.5, x), 13);
    }
  });

  it('finds the peak where C·atan ψ = π/2, with the value 1 there', () => {
    expect(LON.peakSlip).toBeCloseTo(peakOf(10, 1.9, 0.97), 7);
    expect(LAT.peakSlip).toBeCloseTo(peakOf(8, 1.3, -0.5), 7);
    expect(LON.peakValue).toBeCloseTo(1, 12);
    expect(LAT.peakValue).toBeCloseTo(1, 12);
    expect([LON.b, LON.c, LON.e]).toEqual([10, 1.9, 0.97]);
  });

  it('a peak beyond the range: the range’s end stands for it, with its value', () => {
    // C = 1.1, E = 1, B = 1: C·atan(atan x) = π/2 at x = tan(π/2.2) ≈ 6.96, beyond 1.
    const c = compileMfCurve(1, 1.1, 1, 1);
    expect(peakOf(1, 1.1, 1)).toBeGreaterThan(6);
    expect(c.peakSlip).toBeCloseTo(1, 7);
    expect(c.peakValue).toBeCloseTo(g(1, 1.1, 1, 1), 7);
    // A peak in the range's first step (B large): found there, not at its end.
    const steep = compileMfCurve(2000, 1.9, 0.5, 1);
    expect(steep.peakSlip).toBeCloseTo(peakOf(2000, 1.9, 0.5), 9);
  });

  it('the secant table: h(ρ) = g(ρ·x_p)/(ρ·x_p) and dh/dρ, from B·C at ρ = 0', () => {
    const t = LON.secantTable;
    const xp = LON.peakSlip;
    const step = MF_TABLE_RHO_MAX / 4096;
    expect(t.length).toBe(2 * 4097);
    expect(t[0]).toBeCloseTo(19, 12);
    expect(t[1]).toBe(0);
    for (const i of [1, 7, 256, 1000, 4096]) {
      const x = i * step * xp;
      expect(t[2 * i]).toBeCloseTo(g(10, 1.9, 0.97, x) / x, 9);
      const dh = ((dg(10, 1.9, 0.97, x) * x - g(10, 1.9, 0.97, x)) / (x * x)) * xp;
      expect(t[2 * i + 1]).toBeCloseTo(dh, 7);
    }
  });
});

describe('mfSecants: G = D·h(ρ)', () => {
  const D = 5000;
  const run = (sigma: number, alpha: number, circle: boolean): typeof MF_IO => {
    MF_IO.sigma = sigma;
    MF_IO.alpha = alpha;
    MF_IO.peakN = D;
    mfSecants(LON, LAT, circle);
    return MF_IO;
  };

  it('pure slip: F_x = D·g(σ), F_y = −D·g(α), inside the table and beyond it', () => {
    for (const circle of [true, false]) {
      // σ up to 20 peaks (past the table's 16), α up to 3 peaks.
      for (const sigma of [0.001, 0.05, 0.2, 1, 20 * LON.peakSlip, -0.3]) {
        const io = run(sigma, 0, circle);
        expect(io.gx * sigma).toBeCloseTo(D * g(10, 1.9, 0.97, sigma), 6);
        const rho = Math.abs(sigma) / LON.peakSlip;
        expect(io.rho).toBeCloseTo(rho, 12);
        // The other curve: at ρ on the circle, at its own zero slip (B·C·D) without it.
        const xa = rho * LAT.peakSlip;
        expect(io.gy).toBeCloseTo(circle ? (D * g(8, 1.3, -0.5, xa)) / xa : D * 10.4, 3);
      }
      for (const alpha of [0.01, 0.1, 0.5, -0.2]) {
        const io = run(0, alpha, circle);
        expect(io.gy * alpha).toBeCloseTo(D * g(8, 1.3, -0.5, alpha), 6);
        const xl = (Math.abs(alpha) / LAT.peakSlip) * LON.peakSlip;
        expect(io.gx).toBeCloseTo(circle ? (D * g(10, 1.9, 0.97, xl)) / xl : D * 19, 3);
      }
    }
  });

  it('combined on the circle: both curves at ρ = √(σ*² + α*²)', () => {
    for (const [sigma, alpha] of [
      [0.05, 0.05],
      [0.3, -0.1],
      [-0.02, 0.4],
      [0.9, 1.2],
    ] as const) {
      const io = run(sigma, alpha, true);
      const sn = sigma / LON.peakSlip;
      const an = alpha / LAT.peakSlip;
      const rho = Math.hypot(sn, an);
      expect(io.rho).toBeCloseTo(rho, 12);
      const xl = rho * LON.peakSlip;
      const xa = rho * LAT.peakSlip;
      expect(io.gx).toBeCloseTo((D * g(10, 1.9, 0.97, xl)) / xl, 3);
      expect(io.gy).toBeCloseTo((D * g(8, 1.3, -0.5, xa)) / xa, 3);
    }
  });

  it('without the circle: each curve on its own slip, ρ the larger normalised slip', () => {
    for (const [sigma, alpha] of [
      [0.05, 0.3],
      [-0.3, 0.02],
      [0.1, -0.4],
    ] as const) {
      const io = run(sigma, alpha, false);
      expect(io.gx * sigma).toBeCloseTo(D * g(10, 1.9, 0.97, sigma), 6);
      expect(io.gy * alpha).toBeCloseTo(D * g(8, 1.3, -0.5, alpha), 6);
      const sn = Math.abs(sigma / LON.peakSlip);
      const an = Math.abs(alpha / LAT.peakSlip);
      expect(io.rho).toBeCloseTo(Math.max(sn, an), 12);
    }
  });

  it('zero slip: both secants B·C·D', () => {
    const io = run(0, 0, true);
    expect(io.gx).toBeCloseTo(D * 19, 9);
    expect(io.gy).toBeCloseTo(D * 10.4, 9);
    expect(io.rho).toBe(0);
  });
});

describe('mfSlopeRatio, loadSensitiveMu and mfPureForceN', () => {
  it('the slope ratio g′(|x|)/(B·C): 1 at 0, 0 at and past the peak', () => {
    for (const x of [0, 0.01, 0.05, -0.05, LON.peakSlip, 0.5]) {
      MF_IO.slopeAt = x;
      mfSlopeRatio(LON);
      const want = Math.max(0, dg(10, 1.9, 0.97, Math.abs(x)) / 19);
      expect(MF_IO.slopeRatio).toBeCloseTo(want, 9);
    }
    MF_IO.slopeAt = 0.3;
    mfSlopeRatio(LON);
    expect(MF_IO.slopeRatio).toBe(0);
    for (const x of [0.02, 0.1]) {
      MF_IO.slopeAt = x;
      mfSlopeRatio(LAT);
      expect(MF_IO.slopeRatio).toBeCloseTo(dg(8, 1.3, -0.5, x) / 10.4, 9);
    }
  });

  it('μ(F_z) = μ·max(0.2, 1 − k·(F_z − F_z0)/F_z0), and the pure force with it', () => {
    expect(loadSensitiveMu(1.2, 0.1, 4000, 6000)).toBeCloseTo(1.2 * 0.95, 12);
    expect(loadSensitiveMu(1.2, 0.1, 4000, 2000)).toBeCloseTo(1.2 * 1.05, 12);
    expect(loadSensitiveMu(1.2, 0.5, 4000, 40000)).toBeCloseTo(1.2 * 0.2, 12);
    expect(loadSensitiveMu(1.2, 0, 4000, 9000)).toBeCloseTo(1.2, 12);
    expect(mfPureForceN(LON, 1.2, 0.1, 4000, 6000, 0.05)).toBeCloseTo(
      1.2 * 0.95 * 6000 * g(10, 1.9, 0.97, 0.05),
      6,
    );
  });
});

interface MfWheelIn {
  v: number;
  om: number;
  drive: number;
  brake?: number;
  alpha?: number;
  d?: number;
  circle?: boolean;
  /** Relaxation: length σ, m, and the transient slip at the step's start. */
  relax?: number;
  q?: number;
  damp?: number;
  slide?: boolean;
  patchLat?: number;
}

const R = 0.3;
const I_DT = 900;

function mfIn(t: MfWheelIn): WheelSolve {
  return wheelSolve({
    omegaRadps: t.om,
    groundSpeedMps: t.v,
    slipDenomMps: Math.max(Math.abs(t.v), 0.5),
    driveNm: t.drive,
    brakeNm: t.brake ?? 0,
    radiusM: R,
    inertiaPerStep: I_DT,
    circle: t.circle ?? true,
    slideBlend: t.slide ?? false,
    patchLatMps: t.patchLat ?? 0,
    dt: 0.001,
    slipAngleRad: t.alpha ?? 0,
    frictionN: t.d ?? 5000,
    relaxLengthM: t.relax ?? 0,
    relaxSlip: t.q ?? 0,
    floorMps: 0.5,
    dampNsPerM: t.damp ?? 0,
  });
}

/** The secants at the step's start, as mfSecants gives them (checked above). */
function secants(sigma: number, alpha: number, d: number, circle: boolean): [number, number] {
  MF_IO.sigma = sigma;
  MF_IO.alpha = alpha;
  MF_IO.peakN = d;
  mfSecants(LON, LAT, circle);
  return [MF_IO.gx, MF_IO.gy];
}

describe('mfWheel: the spin on the tyre’s secant', () => {
  it('no relaxation: k = G_x/d, ω = (τ + I/dt·ω0 + r·k·v)/(I/dt + r²·k)', () => {
    const t: MfWheelIn = { v: 20, om: 20.4 / R, drive: 500, alpha: 0.02 };
    const w = mfIn(t);
    mfWheel(w, LON, LAT);
    const [gx, gy] = secants(0.4 / 20, 0.02, 5000, true);
    const k = gx / 20;
    const om = (500 + I_DT * t.om + R * k * 20) / (I_DT + R * R * k);
    expect(w.omegaOutRadps).toBeCloseTo(om, 9);
    expect(w.forceN).toBeCloseTo(k * (om * R - 20), 6);
    expect(w.slopeNPerMps).toBeCloseTo(k, 9);
    expect(w.mfK).toBeCloseTo(k, 9);
    expect(w.mfFc).toBe(0);
    expect(w.latSecantNPerRad).toBeCloseTo(gy, 9);
    // The cap: what the circle leaves beside the lateral force, √(D² − (G_y·α)²).
    expect(w.mfCap).toBeCloseTo(Math.sqrt(5000 ** 2 - (gy * 0.02) ** 2), 6);
    expect(w.demand).toBeCloseTo(Math.hypot(0.02 / LON.peakSlip, 0.02 / LAT.peakSlip), 9);
    expect(w.relaxGain).toBe(0);
    expect(w.relaxQc).toBe(0);
    expect(w.held).toBe(false);
  });

  it('without the circle the cap is D whatever the lateral force', () => {
    const w = mfIn({ v: 20, om: 20.4 / R, drive: 500, alpha: 0.1, circle: false });
    mfWheel(w, LON, LAT);
    expect(w.mfCap).toBe(5000);
  });

  it('a lateral force at D leaves no cap: the wheel turns free of its tyre', () => {
    // α = α_p, pure lateral at the peak: G_y·α = D (to 1e-10), so the cap is 0.
    const w = mfIn({ v: 20, om: 20 / R, drive: 300, alpha: LAT.peakSlip });
    mfWheel(w, LON, LAT);
    expect(w.mfCap).toBeCloseTo(0, 2);
    expect(w.omegaOutRadps).toBeCloseTo(20 / R + 300 / I_DT, 4);
  });

  it('past the cap it slides at ±cap: ω = (τ + I/dt·ω0 ∓ r·cap)/(I/dt), slope the secant', () => {
    for (const drive of [60000, -60000]) {
      const w = mfIn({ v: 20, om: 20 / R, drive, circle: false });
      mfWheel(w, LON, LAT);
      const f = drive > 0 ? 5000 : -5000;
      const om = (drive + (I_DT * 20) / R - R * f) / I_DT;
      expect(w.omegaOutRadps).toBeCloseTo(om, 9);
      expect(w.forceN).toBe(f);
      expect(w.slopeNPerMps).toBeCloseTo(f / (om * R - 20), 9);
    }
  });

  it('the brake holds at rest: the force there −k·v, its slope −F(0)/v', () => {
    // v = 0.1, ω0 = v/r: σ = 0 at the start, k = B·C·D/0.5 = 190000; F(0) = −19000 > D,
    // capped at −5000; h(0) = −I/dt·ω0 + r·F(0) = −300 − 1500.
    const w = mfIn({ v: 0.1, om: 0.1 / R, drive: 0, brake: 2000, circle: false });
    mfWheel(w, LON, LAT);
    expect(w.held).toBe(true);
    expect(w.omegaOutRadps).toBe(0);
    expect(w.forceAtRestN).toBeCloseTo(-5000, 9);
    expect(w.forceN).toBeCloseTo(-5000, 9);
    expect(w.slopeAtRestNPerMps).toBeCloseTo(50000, 6);
    expect(w.slopeNPerMps).toBeCloseTo(50000, 6);
    // In the linear range (v = 0.01: F(0) = −1900): the slope −F(0)/v = k.
    const lin = mfIn({ v: 0.01, om: 0.01 / R, drive: 0, brake: 2000, circle: false });
    mfWheel(lin, LON, LAT);
    expect(lin.forceAtRestN).toBeCloseTo(-1900, 6);
    expect(lin.slopeAtRestNPerMps).toBeCloseTo(190000, 3);
    // At rest exactly (v = 0): the slope is k.
    const zero = mfIn({ v: 0, om: 0, drive: 0, brake: 100, circle: false });
    mfWheel(zero, LON, LAT);
    expect(zero.held).toBe(true);
    expect(zero.slopeAtRestNPerMps).toBeCloseTo(190000, 3);
    // Reversing, exactly at h(0) = +τ_b: held too (300 + 1500 = 1800).
    const back = mfIn({ v: -0.1, om: -0.1 / R, drive: 0, brake: 1800, circle: false });
    mfWheel(back, LON, LAT);
    expect(back.held).toBe(true);
    expect(back.forceAtRestN).toBeCloseTo(5000, 9);
  });

  it('a brake too weak to hold: the linear root with τ_b against the spin, never reversed', () => {
    for (const sgn of [1, -1]) {
      // At speed, gripping: k = G_x/20.
      const t: MfWheelIn = { v: sgn * 20, om: (sgn * 20.2) / R, drive: 0, brake: 400 };
      const w = mfIn(t);
      mfWheel(w, LON, LAT);
      const k = secants(0.01, 0, 5000, true)[0] / 20;
      const om = (-sgn * 400 + I_DT * t.om + R * k * sgn * 20) / (I_DT + R * R * k);
      expect(w.held).toBe(false);
      expect(w.omegaOutRadps).toBeCloseTo(om, 9);
    }
    // Near rest, saturated: 900·ω − 1500 = 300 − τ_b: ω = 100/900 at τ_b = 1700.
    const n = mfIn({ v: 0.1, om: 0.1 / R, drive: 0, brake: 1700, circle: false });
    mfWheel(n, LON, LAT);
    expect(n.omegaOutRadps).toBeCloseTo(100 / 900, 9);
    const m = mfIn({ v: -0.1, om: -0.1 / R, drive: 0, brake: 1700, circle: false });
    mfWheel(m, LON, LAT);
    expect(m.omegaOutRadps).toBeCloseTo(-100 / 900, 9);
  });

  it('with relaxation: q′ = q_c + g·u′, the force G_x·(q_c + g·u), its tangent G_x·g + damping', () => {
    // σ = 0.5 m, q = 0.01 at 20 m/s: σ_e = σ·g'(q)/(B·C), den = σ_e + dt·20, g = dt/den.
    const t: MfWheelIn = { v: 20, om: 20.3 / R, drive: 400, relax: 0.5, q: 0.01, damp: 30 };
    const w = mfIn(t);
    mfWheel(w, LON, LAT);
    const se = (0.5 * dg(10, 1.9, 0.97, 0.01)) / 19;
    const den = se + 0.001 * 20;
    const gain = 0.001 / den;
    const qc = (se * 0.01) / den;
    expect(w.relaxGain).toBeCloseTo(gain, 12);
    expect(w.relaxQc).toBeCloseTo(qc, 12);
    const [gx] = secants(qc + gain * (t.om * R - 20), 0, 5000, true);
    const k = gx * gain + 30;
    const fc = gx * qc;
    expect(w.mfK).toBeCloseTo(k, 6);
    expect(w.mfFc).toBeCloseTo(fc, 6);
    const om = (400 + I_DT * t.om - R * fc + R * k * 20) / (I_DT + R * R * k);
    expect(w.omegaOutRadps).toBeCloseTo(om, 9);
    expect(w.forceN).toBeCloseTo(fc + k * (om * R - 20), 6);
    expect(w.slopeNPerMps).toBeCloseTo(k, 6);
  });

  it('with relaxation past the peak: σ_e = 0, the floor dt·max(|v|, floor) keeps the no-relaxation tyre', () => {
    // q past the peak: the slope ratio is 0, so den = dt·max(|v|, 0.5): at v = 0.2, dt·0.5.
    const t: MfWheelIn = { v: -0.2, om: -0.2 / R, drive: 10, relax: 0.5, q: 0.5 };
    const w = mfIn(t);
    mfWheel(w, LON, LAT);
    expect(w.relaxGain).toBeCloseTo(1 / 0.5, 12);
    expect(w.relaxQc).toBe(0);
    // And at speed the dt·|v| term: v = −30, past the peak: g = 1/30.
    const f = mfIn({ v: -30, om: -30 / R, drive: 10, relax: 0.5, q: -0.5 });
    mfWheel(f, LON, LAT);
    expect(f.relaxGain).toBeCloseTo(1 / 30, 12);
  });

  it('relaxed and saturated: the force ±cap, the slope 0; and the rest slope 0 at the cap', () => {
    // The relaxed tangent is soft (G_x·dt/(σ + dt·v)): it takes a large drive to saturate.
    const w = mfIn({ v: 20, om: 20 / R, drive: 600000, relax: 0.5, q: 0, circle: false });
    mfWheel(w, LON, LAT);
    expect(w.forceN).toBe(5000);
    expect(w.slopeNPerMps).toBe(0);
    expect(w.omegaOutRadps).toBeCloseTo((600000 + (I_DT * 20) / R - R * 5000) / I_DT, 9);
    // A short relaxation length (1 mm) keeps the tangent stiff enough to cap F(0) = −k·v.
    const b = mfIn({
      v: 0.1,
      om: 0.1 / R,
      drive: 0,
      brake: 2000,
      relax: 0.001,
      q: 0,
      circle: false,
    });
    mfWheel(b, LON, LAT);
    expect(b.held).toBe(true);
    expect(b.forceAtRestN).toBe(-5000);
    expect(b.slopeAtRestNPerMps).toBe(0);
    const bl = mfIn({
      v: -0.1,
      om: -0.1 / R,
      drive: 0,
      brake: 2000,
      relax: 0.001,
      q: 0,
      circle: false,
    });
    mfWheel(bl, LON, LAT);
    expect(bl.forceAtRestN).toBe(5000);
    expect(bl.slopeAtRestNPerMps).toBe(0);
    // Relaxed and held in its linear range: the slope at rest is k.
    const lin = mfIn({ v: 0.001, om: 0.001 / R, drive: 0, brake: 2000, relax: 0.5, q: 0 });
    mfWheel(lin, LON, LAT);
    expect(lin.held).toBe(true);
    expect(lin.slopeAtRestNPerMps).toBeCloseTo(lin.mfK, 9);
    expect(Math.abs(lin.forceAtRestN)).toBeLessThan(5000);
  });
});

describe('mfWheel past the peak: the force turned towards the sliding velocity', () => {
  it('keeps the magnitude of (G_x·σ, G_y·α) and blends its direction by slideWeight(ρ)', () => {
    // A locked wheel (ω = 0) at 20 m/s with a slip angle of 0.1 rad, sliding sideways at 2 m/s.
    for (const [alpha, lat] of [
      [0.1, 2],
      [-0.05, -1],
      [0.02, 3],
    ] as const) {
      const t: MfWheelIn = { v: 20, om: 0, drive: 0, alpha, slide: true, patchLat: lat };
      const w = mfIn(t);
      mfWheel(w, LON, LAT);
      const [gx0, gy0] = secants(-1, alpha, 5000, true);
      const rho = Math.hypot(-1 / LON.peakSlip, alpha / LAT.peakSlip);
      const sw = slideWeight(rho);
      const fx = -gx0;
      const fy = gy0 * alpha;
      const mag = Math.hypot(fx, fy);
      const sl = Math.hypot(-20, lat);
      const dx = ((1 - sw) * fx) / mag + (sw * -20) / sl;
      const dy = ((1 - sw) * fy) / mag + (sw * lat) / sl;
      const dn = Math.hypot(dx, dy);
      expect(w.latSecantNPerRad).toBeCloseTo(Math.max(0, (mag * dy) / (dn * alpha)), 6);
      // The longitudinal secant k = G_x/d, G_x = mag·dx/(dn·σ).
      expect(w.mfK).toBeCloseTo(Math.max(0, (mag * dx) / (dn * -1)) / 20, 6);
    }
  });

  it('a slip of ~0 keeps its own secant, and below the peak nothing turns', () => {
    // Spinning free in the air (σ = 0 exactly), a slip angle past its peak.
    const t: MfWheelIn = { v: 20, om: 20 / R, drive: 0, alpha: 0.5, slide: true, patchLat: 5 };
    const w = mfIn(t);
    mfWheel(w, LON, LAT);
    expect(w.mfK).toBeCloseTo(secants(0, 0.5, 5000, true)[0] / 20, 6);
    // Below the peak the blend is off.
    const b = mfIn({ v: 20, om: 20.1 / R, drive: 0, alpha: 0.01, slide: true, patchLat: 5 });
    mfWheel(b, LON, LAT);
    expect(b.latSecantNPerRad).toBeCloseTo(secants(0.1 / 20, 0.01, 5000, true)[1], 9);
  });
});

/**
 * The secants past the peak by docs/model.md#a-sliding-tyre: the force (G_x·σ, G_y·α) keeps
 * its magnitude and turns to the direction (1 − w)·F̂ + w·ŝ, ŝ the sliding velocity's
 * direction, w = slideWeight(ρ); a secant stays ≥ 0, and one of a slip of ~0 is left alone.
 */
function blended(sigma: number, alpha: number, u: number, sv: number, d = 5000): [number, number] {
  const [gx, gy] = secants(sigma, alpha, d, true);
  const rho = Math.hypot(sigma / LON.peakSlip, alpha / LAT.peakSlip);
  const w = slideWeight(rho);
  const fx = gx * sigma;
  const fy = gy * alpha;
  const mag = Math.hypot(fx, fy);
  const sl = Math.hypot(u, sv);
  const dx = ((1 - w) * fx) / mag + (w * u) / sl;
  const dy = ((1 - w) * fy) / mag + (w * sv) / sl;
  const dn = Math.hypot(dx, dy);
  return [
    Math.abs(sigma) > 1e-12 ? Math.max(0, (mag * dx) / (dn * sigma)) : gx,
    Math.abs(alpha) > 1e-12 ? Math.max(0, (mag * dy) / (dn * alpha)) : gy,
  ];
}

describe('mfWheel past the peak: more cases', () => {
  it('just past the peak (1 < ρ < 2, a partial weight), spinning or braking, sliding sideways', () => {
    // v = 20 m/s, σ = u/20; ρ between 1 and 2 so that both directions count.
    for (const [uu, alpha, lat] of [
      [5, 0.05, 1.5],
      [-5.5, -0.04, 0.8],
      [4.5, 0.1, -2],
    ] as const) {
      const om = (20 + uu) / R;
      const t: MfWheelIn = { v: 20, om, drive: 0, alpha, slide: true, patchLat: lat };
      const w = mfIn(t);
      mfWheel(w, LON, LAT);
      const u = om * R - 20;
      const sigma = u / 20;
      const rho = Math.hypot(sigma / LON.peakSlip, alpha / LAT.peakSlip);
      expect(rho).toBeGreaterThan(1);
      expect(rho).toBeLessThan(2);
      const [gx, gy] = blended(sigma, alpha, u, lat);
      expect(w.mfK).toBeCloseTo(gx / 20, 6);
      expect(w.latSecantNPerRad).toBeCloseTo(gy, 6);
      // The magnitude is kept, |(G_x·σ, G_y·α)| as before the turn, unless a secant was
      // clamped at 0 (the third case: the patch slides against the slip angle).
      const [gx0, gy0] = secants(sigma, alpha, 5000, true);
      if (gx > 0 && gy > 0) {
        expect(Math.hypot(gx * sigma, gy * alpha)).toBeCloseTo(
          Math.hypot(gx0 * sigma, gy0 * alpha),
          6,
        );
      }
    }
  });

  it('a sideways slide against the slip angle: the lateral secant clamped at 0', () => {
    // At rest on the spot (u = 0), a slip angle of 0.5 rad but the patch sliding the other way.
    const w = mfIn({ v: 0, om: 0, drive: 0, alpha: 0.5, slide: true, patchLat: -3 });
    mfWheel(w, LON, LAT);
    expect(w.latSecantNPerRad).toBe(0);
  });

  it('a relaxed slip of the other sign than its sliding velocity: the secant clamped at 0', () => {
    // Relaxation keeps σ > 0 while the wheel slips back a little (u < 0), past the lateral peak.
    const t: MfWheelIn = {
      v: 20,
      om: 19.9 / R,
      drive: 0,
      alpha: 0.5,
      relax: 0.5,
      q: 0.02,
      slide: true,
      patchLat: 0,
    };
    const w = mfIn(t);
    mfWheel(w, LON, LAT);
    expect(w.relaxQc + w.relaxGain * (t.om * R - 20)).toBeGreaterThan(0);
    expect(w.mfK).toBe(0);
  });

  it('a force exactly against its sliding velocity at half weight: no direction, secants kept', () => {
    // σ = 0 (at rest), α = 1.5·α_p (w = smoothstep(½) = ½), the patch sliding the other way:
    // ½·F̂ + ½·ŝ = 0.
    const alpha = 1.5 * LAT.peakSlip;
    const w = mfIn({ v: 0, om: 0, drive: 0, alpha, slide: true, patchLat: -1 });
    mfWheel(w, LON, LAT);
    expect(slideWeight(alpha / LAT.peakSlip)).toBe(0.5);
    expect(w.latSecantNPerRad).toBe(secants(0, alpha, 5000, true)[1]);
  });

  it('a slip angle of 0 past the longitudinal peak keeps its lateral secant', () => {
    const w = mfIn({ v: 20, om: 0, drive: 0, alpha: 0, slide: true, patchLat: 2 });
    mfWheel(w, LON, LAT);
    expect(w.latSecantNPerRad).toBeCloseTo(secants(-1, 0, 5000, true)[1], 6);
  });

  it('without the blend, or below the peak, the secants are the combined law’s, bit for bit', () => {
    const a = mfIn({ v: 20, om: 0, drive: 0, alpha: 0.1, slide: false, patchLat: 2 });
    mfWheel(a, LON, LAT);
    const [gx, gy] = secants(-1, 0.1, 5000, true);
    expect(a.latSecantNPerRad).toBe(gy);
    expect(a.mfK).toBe(gx / 20);
    const om = 20.1 / R;
    const b = mfIn({ v: 20, om, drive: 0, alpha: 0.01, slide: true, patchLat: 5 });
    mfWheel(b, LON, LAT);
    const [bx, by] = secants((om * R - 20) / 20, 0.01, 5000, true);
    expect(b.latSecantNPerRad).toBe(by);
    expect(b.mfK).toBe(bx / 20);
  });
});

describe('mfWheel: more of the brake and the cap', () => {
  it('unbraked: no force or slope at rest reported; reversing, the root below 0', () => {
    const t: MfWheelIn = { v: -20, om: -20.4 / R, drive: -500, circle: false };
    const w = mfIn(t);
    mfWheel(w, LON, LAT);
    expect(w.forceAtRestN).toBe(0);
    expect(w.slopeAtRestNPerMps).toBe(0);
    const k = secants(-0.4 / 20, 0, 5000, false)[0] / 20;
    const om = (-500 + I_DT * t.om - R * k * 20) / (I_DT + R * R * k);
    expect(om).toBeLessThan(0);
    expect(w.omegaOutRadps).toBeCloseTo(om, 9);
  });

  it('held with a drive: h(0) = −I/dt·ω0 + r·F(0) − τ; exactly at −τ_b it holds', () => {
    // −300 − 1500 + 500 = −1300: held by 1500.
    const a = mfIn({ v: 0.1, om: 0.1 / R, drive: -500, brake: 1500, circle: false });
    mfWheel(a, LON, LAT);
    expect(a.held).toBe(true);
    const b = mfIn({ v: 0.1, om: 0.1 / R, drive: 0, brake: 1800, circle: false });
    mfWheel(b, LON, LAT);
    expect(b.held).toBe(true);
    // Reversing and capped: the slope at rest −F(0)/v = 5000/0.1.
    const c = mfIn({ v: -0.1, om: -0.1 / R, drive: 0, brake: 2000, circle: false });
    mfWheel(c, LON, LAT);
    expect(c.slopeAtRestNPerMps).toBeCloseTo(50000, 6);
  });

  it('at the lateral peak the cap is 0 or more, never NaN', () => {
    for (const f of [1 - 2e-16, 1, 1 + 2e-16, 1.5, 3]) {
      const w = mfIn({ v: 20, om: 20 / R, drive: 100, alpha: f * LAT.peakSlip });
      mfWheel(w, LON, LAT);
      expect(w.mfCap).toBeGreaterThanOrEqual(0);
    }
  });
});

describe('mfSecants at the table’s end', () => {
  it('ρ = 16 exactly (the last table point): the closed form', () => {
    const sigma = 16 * LON.peakSlip;
    MF_IO.sigma = sigma;
    MF_IO.alpha = 0;
    MF_IO.peakN = 5000;
    mfSecants(LON, LAT, false);
    expect(MF_IO.rho).toBe(16);
    expect(MF_IO.gx * sigma).toBeCloseTo(5000 * g(10, 1.9, 0.97, sigma), 6);
  });
});

describe('mfWheel past the peak: a slip of exactly ±1e-12 keeps its own secant', () => {
  // The blend recomputes a secant only for |slip| > 1e-12 (docs/model.md#a-sliding-tyre); at
  // exactly 1e-12 the combined law's secant stays. Recomputed it would be mag·d/(dn·slip), with
  // d of the sliding direction's share: far from the combined law's here.
  it('σ = ±1e-12 (r = 1, d = 1, v = 0, ω0 = ±1e-12), past the lateral peak', () => {
    for (const q of [1e-12, -1e-12]) {
      const w = mfIn({ v: 0, om: q, drive: 0, alpha: 0.5, slide: true, patchLat: 5 });
      w.radiusM = 1;
      w.slipDenomMps = 1;
      mfWheel(w, LON, LAT);
      const [gx] = secants(q, 0.5, 5000, true);
      expect(w.mfK).toBeCloseTo(gx, 6);
    }
  });

  it('α = ±1e-12, past the longitudinal peak (a locked wheel at 20 m/s)', () => {
    for (const alpha of [1e-12, -1e-12]) {
      const w = mfIn({ v: 20, om: 0, drive: 0, alpha, slide: true, patchLat: 5 });
      mfWheel(w, LON, LAT);
      const [, gy] = secants(-1, alpha, 5000, true);
      expect(w.latSecantNPerRad).toBeCloseTo(gy, 6);
    }
  });
});

describe('mfWheel at its thresholds, to the bit', () => {
  // Mathematically equal branches meet at these thresholds; the code takes one of them, and its
  // documented rule says which. The cases are picked where the other branch rounds differently.
  it('at ρ = 1 exactly the slide blend is off: the secants are the combined law’s, bit for bit', () => {
    // r = 1, d = 1, v = 0, ω0 = x_p: σ = x_p and ρ = σ/x_p = 1 to the bit (α = 0).
    const make = (slide: boolean) => {
      const w = mfIn({ v: 0, om: LON.peakSlip, drive: 0, slide, patchLat: 3 });
      w.radiusM = 1;
      w.slipDenomMps = 1;
      mfWheel(w, LON, LAT);
      return w;
    };
    const off = make(false);
    const on = make(true);
    expect(on.demand).toBe(1);
    expect(on.mfK).toBe(off.mfK);
    expect(on.latSecantNPerRad).toBe(off.latSecantNPerRad);
  });

  it('at |v| = 1e-9 exactly the slope at rest is the tangent k, the secant −F(0)/v only beyond', () => {
    for (const v of [1e-9, -1e-9]) {
      const w = mfIn({ v, om: 1, drive: 0, brake: 1e5 });
      mfWheel(w, LON, LAT);
      expect(w.held).toBe(true);
      expect(w.slopeAtRestNPerMps).toBe(w.mfK);
      // Just beyond, the secant: −F(0)/v with F(0) = −k·v (no relaxation: f_c = 0).
      const b = mfIn({ v: 2 * v, om: 1, drive: 0, brake: 1e5 });
      mfWheel(b, LON, LAT);
      expect(b.slopeAtRestNPerMps).toBeCloseTo(b.mfK, 6);
      expect(b.forceAtRestN).toBeCloseTo(-b.mfK * 2 * v, 12);
    }
  });
});

/**
 * A drive torque τ > 0 with `fn(τ) === target` exactly, if one is there: bisection over the
 * doubles for the first τ with fn(τ) ≥ target (fn non-decreasing), then the doubles around it.
 */
function exactDrive(fn: (tau: number) => number, target: number, hi: number): number | undefined {
  let lo = 0;
  while (true) {
    const m = 0.5 * (lo + hi);
    if (m === lo || m === hi) break;
    if (fn(m) >= target) hi = m;
    else lo = m;
  }
  for (let n = -4; n <= 4; n++) {
    const tau = ulpStep(hi, n);
    if (fn(tau) === target) return tau;
  }
  return undefined;
}

describe('mfWheel at the lateral peak: D² − F_y² rounding below 0', () => {
  it('no longitudinal force is left: the cap 0 (not √ of a negative), the wheel spins free', () => {
    // A free-rolling wheel (σ = 0, ρ = |α|/α_p) at α within 6e-11 rad of the lateral peak: |F_y| =
    // D to rounding, so the circle leaves √(D² − F_y²) ≈ 0 for the longitudinal force, and a
    // drive of 300 N·m only spins the wheel up: ω = ω0 + τ/(I/dt). D² − F_y² rounds to a little
    // below 0 on some of these angles; there the remainder is 0 exactly, the force 0, the spin
    // the free wheel's (τ + I/dt·ω0)/(I/dt), and the slope 0/u = 0: no NaN.
    const peak = LAT.peakSlip;
    let negative = 0;
    for (const d of [5000, 2345.678, 1000]) {
      for (let j = -60; j <= 60; j++) {
        const alpha = peak + j * 1e-12;
        const w = mfIn({ v: 20, om: 20 / R, drive: 300, alpha, d });
        mfWheel(w, LON, LAT);
        expect(w.mfCap).toBeGreaterThanOrEqual(0);
        expect(w.mfCap).toBeLessThan(1e-3);
        expect(Math.abs(w.forceN)).toBeLessThan(1e-3);
        expect(w.omegaOutRadps).toBeCloseTo(20 / R + 300 / I_DT, 6);
        expect(Math.abs(w.slopeNPerMps)).toBeLessThan(1e-2);
        const fy = secants(0, alpha, d, true)[1] * alpha;
        if (d * d - fy * fy < 0) {
          negative++;
          expect(w.mfCap).toBe(0);
          expect(Math.abs(w.forceN)).toBe(0);
          expect(w.omegaOutRadps).toBeCloseTo((300 + I_DT * (20 / R)) / I_DT, 12);
          expect(Math.abs(w.slopeNPerMps)).toBe(0);
        }
      }
    }
    // The scan reaches the rounding it is about (about one angle in four here).
    expect(negative).toBeGreaterThan(20);
  });
});

describe('mfWheel at f = ±cap exactly: at the limit, not past it', () => {
  // Without the circle the cap is D = 5000 N. A wheel at rest (v = 0, ω0 = 0, σ = 0) has the
  // secant G_x = B·C·D, and the linear root ω = τ/(I/dt + r²·k), f = k·ω·r. τ is searched so
  // that f = ±D exactly: the tyre is then at its limit, not past it, and keeps its tangent k
  // and that root. (Taken as sliding it would report the slope f/u, or 0 relaxed, and the spin
  // (τ ∓ r·D)/(I/dt): the same in exact arithmetic, not in rounding.)
  const D = 5000;
  const atCap = (k: number, relax: number): void => {
    const f = (tau: number): number => k * ((tau / (I_DT + R * R * k)) * R);
    let found = 0;
    for (const sign of [1, -1]) {
      const tau = exactDrive((t) => sign * f(sign * t), D, 1e7);
      if (tau === undefined) continue;
      found++;
      const drive = sign * tau;
      const w = mfIn({ v: 0, om: 0, drive, circle: false, relax, q: 0 });
      mfWheel(w, LON, LAT);
      expect(w.mfCap).toBe(D);
      expect(w.forceN).toBe(sign * D);
      if (relax > 0) expect(w.slopeNPerMps).toBeCloseTo(k, 9);
      else expect(w.slopeNPerMps).toBe(k);
      expect(w.omegaOutRadps).toBe(drive / (I_DT + R * R * k));
    }
    expect(found).toBe(2);
  };

  it('no relaxation: k = B·C·D/d (d = 0.5 m/s), exactly 190,000', () => {
    atCap((19 * D) / 0.5, 0);
  });

  it('relaxed (σ = 0.5 m, q = 0): k = B·C·D·g, g = dt/(σ + dt·|v|) = 0.001/0.5', () => {
    atCap(19 * D * (0.001 / 0.5), 0.5);
  });
});

describe('mfWheel saturated at |u| ≤ 1e-9: the slope 0, not f/u', () => {
  it('at u = ±1e-9 exactly (a cap of one rounding, ≈ 4e-5 N, on the circle at the lateral peak)', () => {
    // At rest (v = 0, ω0 = 0) with the schema's lowest slip-speed floor, d = 0.05 m/s, and D =
    // 3000 N: k = G_x/d ≈ 3.3e5 N per m/s, so at α near the lateral peak, where the circle leaves
    // a cap of D² − F_y² one rounding above 0, the tyre saturates below a slip velocity of 1e-9
    // (k·1e-9 > cap). τ is searched so that the sliding wheel's u = ω·r, ω = (τ ∓ r·cap)/(I/dt),
    // is ±1e-9 exactly: the documented slope there is 0 (a secant f/u only beyond 1e-9).
    const d = 3000;
    const peak = LAT.peakSlip;
    const make = (alpha: number, drive: number): WheelSolve => {
      const w = mfIn({ v: 0, om: 0, drive, alpha, d });
      w.slipDenomMps = 0.05;
      w.floorMps = 0.05;
      mfWheel(w, LON, LAT);
      return w;
    };
    let found = 0;
    for (let j = -60; j <= 60; j++) {
      const alpha = peak + j * 1e-12;
      const [gx, gy] = secants(0, alpha, d, true);
      const fy = gy * alpha;
      const cap2 = d * d - fy * fy;
      if (!(cap2 > 0)) continue;
      const cap = Math.sqrt(cap2);
      expect(cap).toBeLessThan(1e-4);
      expect((gx / 0.05) * 1e-9).toBeGreaterThan(cap);
      for (const sign of [1, -1]) {
        const u = (tau: number): number => ((tau - R * cap) / I_DT) * R;
        const tau = exactDrive(u, 1e-9, 1);
        if (tau === undefined) continue;
        found++;
        const drive = sign * tau;
        const w = make(alpha, drive);
        expect(w.mfCap).toBe(cap);
        expect(w.forceN).toBe(sign * cap);
        expect(w.omegaOutRadps * R).toBe(sign * 1e-9);
        expect(w.slopeNPerMps).toBe(0);
        // One double further the slip velocity is past 1e-9: the secant f/u.
        const b = make(alpha, sign * ulpStep(tau, 1));
        const ub = b.omegaOutRadps * R;
        expect(Math.abs(ub)).toBeGreaterThan(1e-9);
        expect(b.forceN).toBe(sign * cap);
        expect(b.slopeNPerMps).toBeCloseTo(cap / Math.abs(ub), 3);
      }
    }
    expect(found).toBeGreaterThan(10);
  });

  it('at u = 0 exactly (rolling at ground speed, no cap left): the slope 0, not 0/0', () => {
    // v = 20 m/s, ω0 = v/r (ω0·r = v exactly), no drive, α where D² − F_y² ≤ 0 (no cap): the
    // linear root leaves a force of rounding only (≈ 5e-12 N) on some of these angles, which the
    // cap of 0 saturates; the sliding wheel's spin is then ω0 and u = ω0·r − v = 0 exactly.
    const peak = LAT.peakSlip;
    const w0 = 20 / R;
    expect(w0 * R).toBe(20);
    let found = 0;
    for (let j = -60; j <= 60; j++) {
      const alpha = peak + j * 1e-12;
      const [gx, gy] = secants(0, alpha, 5000, true);
      const fy = gy * alpha;
      if (5000 * 5000 - fy * fy > 0) continue;
      const k = gx / 20;
      const om = (I_DT * w0 + R * k * 20) / (I_DT + R * R * k);
      if (k * (om * R - 20) === 0) continue;
      found++;
      const w = mfIn({ v: 20, om: w0, drive: 0, alpha });
      mfWheel(w, LON, LAT);
      expect(w.mfCap).toBe(0);
      expect(Math.abs(w.forceN)).toBe(0);
      expect(w.omegaOutRadps).toBe(w0);
      expect(w.slopeNPerMps).toBe(0);
    }
    expect(found).toBeGreaterThan(5);
  });
});

describe('the module’s import-time constants, loaded afresh', () => {
  // Stryker switches a mutant of a constant computed at import on only in a fresh load
  // (stryker-js #6144): these tests load the module again inside the test.
  it('the slip angle’s range is π/2 and the table’s step 16/4096, in a fresh load', async () => {
    vi.resetModules();
    const fresh = await import('../../packages/car-physics-engine/src/physics/magic-formula');
    expect(fresh.MF_LAT_SLIP_MAX_RAD).toBe(Math.PI / 2);
    const lon = fresh.compileMfCurve(10, 1.9, 0.97, 1);
    const xp = lon.peakSlip;
    for (const i of [1, 1000, 4096]) {
      const x = ((i * 16) / 4096) * xp;
      expect(lon.secantTable[2 * i]).toBeCloseTo(g(10, 1.9, 0.97, x) / x, 9);
    }
  });
});
