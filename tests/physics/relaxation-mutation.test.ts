/**
 * packages/car-physics-engine/src/physics/relaxation.ts, slide.ts and slide-demands.ts against
 * hand-computed values (issue 26, mutation testing; see docs/tests.md#mutation-testing).
 *
 * relaxAxle: the backward-Euler step of the contact point's slip, q' = q_c + g·v_across', with
 *   σ_e = σ·g'(α')/(B·C·(1 + q²)), α' = atan q,  den = max(σ_e + dt·|v|, dt·v_floor),
 *   q_c = σ_e·q/den,  g = dt/den,
 * g'(α)/(B·C) taken here by a central difference of the Magic Formula written with Math (not the
 * model's closed form). carcassDamping: fade·min(2·√((B·C·D/σ)·(F_z/g)), B·C·D/v_floor) with
 * fade = 1 − |v|/v_floor, 0 from the floor on. slideWeight: smoothstep((ρ − 1)/(2 − 1)).
 * slideDemands: s_y' = (1 − w)·s_y + w·a·v_across with a = C_t/(μ·g_k·max(|v|, v_floor)).
 */
import { describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  carcassDamping,
  damping,
  relaxAxle,
  relaxIn,
} from '../../packages/car-physics-engine/src/physics/relaxation';
import { SLIDE_FULL, slideWeight } from '../../packages/car-physics-engine/src/physics/slide';
import { slideDemands } from '../../packages/car-physics-engine/src/physics/slide-demands';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { car, start } from './helpers';

const G = 9.81;

function mfCar(): CarConfig {
  return car('corvette', {
    tyres: { mfLatB: 20, mfLatC: 1.3, mfLatE: -1, mfLongB: 10, mfLongC: 1.9, mfLongE: 0.97 },
    model: { tyre: 'magicFormula' },
  });
}

/** g'(x)/(B·C) of the lateral curve, by a central difference of sin(C·atan(ψ(x))). */
function slopeRatio(cfg: CarConfig, x: number): number {
  const { mfLatB: b, mfLatC: c, mfLatE: e } = cfg.params.tyres;
  const g = (v: number) => Math.sin(c * Math.atan(b * v - e * (b * v - Math.atan(b * v))));
  const h = 1e-7;
  return Math.max(0, (g(x + h) - g(x - h)) / (2 * h) / (b * c));
}

/** relaxAxle at q, along, σ, floor, dt, ΣD, ΣF_z into a fresh record at `at`. */
function relax(
  cfg: CarConfig,
  at: number,
  q: number,
  along: number,
  sigma: number,
  floor = 0.5,
  dt = 0.001,
  sumD = 8000,
  sumFz = 8000,
): Float64Array {
  relaxIn.set([q, along, sigma, floor, dt, sumD, sumFz]);
  const out = new Float64Array(6).fill(Number.NaN);
  relaxAxle(cfg.mfLat, at, out);
  return out;
}

describe('relaxAxle', () => {
  it('at zero slip σ_e = σ: q_c = 0, g = dt/(σ + dt·|v|)', () => {
    const cfg = mfCar();
    const out = relax(cfg, 0, 0, 20, 0.5);
    expect(out[0]).toBe(0);
    expect(out[1]).toBeCloseTo(0.001 / (0.5 + 0.02), 12);
    // At speed (20 m/s ≥ the floor) no carcass damping.
    expect(out[4]).toBe(0);
    // The rear axle's slots are not touched.
    expect(out[2]).toBeNaN();
    expect(out[3]).toBeNaN();
    expect(out[5]).toBeNaN();
  });

  it('q = 0.02 (inside the peak): σ_e = σ·g′(atan q)/(B·C·(1 + q²)), q_c = σ_e·q/den', () => {
    const cfg = mfCar();
    for (const along of [20, -20]) {
      const out = relax(cfg, 2, 0.02, along, 0.5);
      const se = (0.5 * slopeRatio(cfg, Math.atan(0.02))) / (1 + 0.02 * 0.02);
      expect(se).toBeGreaterThan(0.05);
      const den = se + 0.001 * 20;
      expect(out[2]).toBeCloseTo((se * 0.02) / den, 6);
      expect(out[3]).toBeCloseTo(0.001 / den, 8);
      expect(out[5]).toBe(0);
      expect(out[0]).toBeNaN();
      expect(out[4]).toBeNaN();
    }
    // A large q inside the peak: 1 + q² matters. q = 0.06.
    const out = relax(cfg, 0, 0.06, 5, 0.5);
    const se = (0.5 * slopeRatio(cfg, Math.atan(0.06))) / (1 + 0.06 * 0.06);
    expect(se).toBeGreaterThan(0.01);
    const den = se + 0.001 * 5;
    expect(out[0]).toBeCloseTo((se * 0.06) / den, 6);
    expect(out[1]).toBeCloseTo(0.001 / den, 8);
  });

  it('a negative slip gives a negative q_c (σ_e is even in q)', () => {
    const cfg = mfCar();
    const a = relax(cfg, 0, 0.05, 15, 0.3);
    const b = relax(cfg, 0, -0.05, 15, 0.3);
    expect(b[0]).toBeCloseTo(-a[0]!, 14);
    expect(b[1]).toBeCloseTo(a[1]!, 14);
    expect(a[0]).toBeGreaterThan(0);
  });

  it('past the lateral peak σ_e = 0: the tyre without relaxation, g = 1/|v|', () => {
    const cfg = mfCar();
    // α' = atan 2 ≈ 63°, far past this curve's peak (B = 20: about 0.1 rad).
    expect(slopeRatio(cfg, Math.atan(2))).toBe(0);
    const out = relax(cfg, 0, 2, 10, 0.5);
    expect(out[0]).toBe(0);
    expect(out[1]).toBeCloseTo(1 / 10, 12);
  });

  it('the denominator is at least dt·floor: no relaxation length at rest gives g = 1/floor', () => {
    const cfg = mfCar();
    const out = relax(cfg, 0, 0, 0, 0);
    expect(out[1]).toBeCloseTo(1 / 0.5, 12);
    // Just under and over the floor's share: σ = 0, v = 0.4 → dt·0.5 wins; v = 0.6 → dt·0.6.
    expect(relax(cfg, 0, 0, 0.4, 0)[1]).toBeCloseTo(2, 12);
    expect(relax(cfg, 0, 0, 0.6, 0)[1]).toBeCloseTo(1 / 0.6, 12);
  });

  it('the time step enters g and den', () => {
    const cfg = mfCar();
    const out = relax(cfg, 0, 0, 20, 0.5, 0.5, 1 / 30);
    expect(out[1]).toBeCloseTo(1 / 30 / (0.5 + 20 / 30), 12);
  });

  it('below the floor the axle gets the carcass damping of ΣD, ΣF_z', () => {
    const cfg = mfCar();
    const out = relax(cfg, 2, 0, 0.25, 0.5, 0.5, 0.001, 8000, 8000);
    // B·C = 26: fade 0.5 · min(2·√((26·8000/0.5)·(8000/g)), 26·8000/0.5).
    const crit = 2 * Math.sqrt(((26 * 8000) / 0.5) * (8000 / G));
    expect(out[5]).toBeCloseTo(0.5 * Math.min(crit, (26 * 8000) / 0.5), 6);
  });
});

describe('carcassDamping', () => {
  function damp(cfg: CarConfig, d: number, fz: number, sigma: number, speed: number, floor = 0.5) {
    damping.set([Number.NaN, d, fz, sigma, speed, floor]);
    carcassDamping(cfg.mfLat);
    return damping[0]!;
  }

  it('at rest, the critical damping 2·√(k·m) of the carcass spring k = B·C·D/σ', () => {
    const cfg = mfCar();
    const k = (26 * 4000) / 0.5;
    expect(damp(cfg, 4000, 4000, 0.5, 0)).toBeCloseTo(2 * Math.sqrt(k * (4000 / G)), 6);
  });

  it('fades linearly to 0 at the floor, and stays 0 beyond', () => {
    const cfg = mfCar();
    const full = damp(cfg, 4000, 4000, 0.5, 0);
    expect(damp(cfg, 4000, 4000, 0.5, 0.125)).toBeCloseTo(0.75 * full, 6);
    expect(damp(cfg, 4000, 4000, 0.5, 0.5)).toBe(0);
    expect(damp(cfg, 4000, 4000, 0.5, 3)).toBe(0);
    // Another floor: 1 m/s, speed 0.25 → 0.75 as well.
    expect(damp(cfg, 4000, 4000, 0.5, 0.25, 1)).toBeCloseTo(0.75 * full, 6);
  });

  it('never above B·C·D/floor, the no-relaxation tyre’s damper', () => {
    const cfg = mfCar();
    // σ = 0.001: 2·√((26·4000/0.001)·(4000/g)) ≈ 4.1e5 > 26·4000/0.5 = 2.08e5.
    expect(damp(cfg, 4000, 4000, 0.001, 0)).toBeCloseTo((26 * 4000) / 0.5, 6);
    expect(damp(cfg, 4000, 4000, 0.001, 0.25)).toBeCloseTo((0.5 * 26 * 4000) / 0.5, 6);
  });

  it('reads D and F_z separately: D sets the spring, F_z the mass', () => {
    const cfg = mfCar();
    const k = (26 * 2000) / 0.5;
    expect(damp(cfg, 2000, 6000, 0.5, 0)).toBeCloseTo(2 * Math.sqrt(k * (6000 / G)), 6);
  });
});

describe('slideWeight: smoothstep((ρ − 1)/(SLIDE_FULL − 1))', () => {
  it('0 up to the peak (and for NaN), 1 from twice its slip, smooth between', () => {
    expect(SLIDE_FULL).toBe(2);
    for (const rho of [Number.NaN, -3, 0, 0.5, 1]) expect(slideWeight(rho)).toBe(0);
    expect(slideWeight(1.25)).toBeCloseTo(0.0625 * 2.5, 15);
    expect(slideWeight(1.5)).toBeCloseTo(0.5, 15);
    expect(slideWeight(1.75)).toBeCloseTo(0.5625 * 1.5, 15);
    for (const rho of [2, 2.5, 20, Infinity]) expect(slideWeight(rho)).toBe(1);
  });
});

describe('slideDemands: s_y′ = (1 − w)·s_y + w·a·v_across', () => {
  // C_t = 10, μ = 1, floor 0.5 m/s: at 20 m/s, a = 0.5 per m/s.
  function setUp(rho: number[], sy: number[], lat: number[], v: number[], grip = [1, 1, 1, 1]) {
    const cfg = car('corvette', {
      tyres: { tractionStiffness: 10, frictionCoefficient: 1, slipSpeedFloorMps: 0.5 },
    });
    const s: CarState = start(cfg);
    const x: StepContext = createStepContext();
    for (let k = 0; k < 4; k++) {
      s.gripDemand[k] = rho[k]!;
      s.wheelGrip[k] = grip[k]!;
      x.lateralDemand[k] = sy[k]!;
      x.patchLat[k] = lat[k]!;
      x.groundSpeed[k] = v[k]!;
      x.slideRatio[k] = 7;
      x.slideOn[k] = 0;
    }
    slideDemands(s, cfg, x);
    return x;
  }

  it('w = 0.5 at ρ = 1.5: 0.5·0.4 + 0.5·0.5·2 = 0.7, ratio 1.75, on', () => {
    const x = setUp([1.5, 1.5, 1.5, 1.5], [0.4, 0.4, 0.4, 0.4], [2, 2, 2, 2], [20, -20, 20, 20]);
    for (let k = 0; k < 4; k++) {
      expect(x.lateralDemand[k]).toBeCloseTo(0.7, 14);
      expect(x.slideRatio[k]).toBeCloseTo(1.75, 14);
      expect(x.slideOn[k]).toBe(1);
    }
  });

  it('below the peak, or with no lateral demand, nothing is touched', () => {
    const x = setUp([1, 0.5, 3, 3], [0.4, 0.4, 1e-13, -1e-13], [2, 2, 2, 2], [20, 20, 20, 20]);
    expect([...x.lateralDemand]).toEqual([0.4, 0.4, 1e-13, -1e-13]);
    expect([...x.slideRatio]).toEqual([7, 7, 7, 7]);
    expect([...x.slideOn]).toEqual([0, 0, 0, 0]);
    // Exactly ±1e-12 counts as none too.
    const z = setUp([3, 3, 3, 3], [1e-12, -1e-12, 0, 0], [2, 2, 2, 2], [20, 20, 20, 20]);
    expect([...z.lateralDemand]).toEqual([1e-12, -1e-12, 0, 0]);
    expect([...z.slideOn]).toEqual([0, 0, 0, 0]);
    // A small demand above 1e-12 is blended (w = 1: a·v_across alone).
    const y = setUp([3, 3, 3, 3], [2e-12, -2e-12, 0.4, 0.4], [2, 2, 2, 2], [20, 20, 20, 20]);
    expect(y.lateralDemand[0]).toBeCloseTo(1, 14);
    expect(y.lateralDemand[1]).toBeCloseTo(1, 14);
    expect(y.slideOn[0]).toBe(1);
    expect(y.slideOn[1]).toBe(1);
    // ratio 1/(−2e−12) < 0 → 0.
    expect(y.slideRatio[1]).toBe(0);
  });

  it('below the slip floor a = C_t/(μ·floor); the surface grip divides it', () => {
    // v = 0.2: a = 10/0.5 = 20; v_across 0.05 → 1; w = 1 → s_y′ = 1.
    const x = setUp(
      [3, 3, 3, 3],
      [0.4, 0.4, 0.4, 0.4],
      [0.05, 0.05, 2, 2],
      [0.2, -0.2, 20, 20],
      [1, 1, 0.5, 1],
    );
    expect(x.lateralDemand[0]).toBeCloseTo(1, 12);
    expect(x.lateralDemand[1]).toBeCloseTo(1, 12);
    // Grip 0.5 at 20 m/s: a = 10/(0.5·20) = 1; v_across 2 → 2.
    expect(x.lateralDemand[2]).toBeCloseTo(2, 12);
    expect(x.lateralDemand[3]).toBeCloseTo(1, 12);
    expect(x.slideRatio[2]).toBeCloseTo(5, 12);
  });

  it('a sliding direction against the demand: the ratio is clamped at 0', () => {
    // w = 0.5: 0.5·0.4 + 0.5·0.5·(−4) = −0.8, ratio −2 → 0.
    const x = setUp([1.5, 1.5, 1.5, 1.5], [0.4, 0.4, 0.4, 0.4], [-4, 2, 2, 2], [20, 20, 20, 20]);
    expect(x.lateralDemand[0]).toBeCloseTo(-0.8, 14);
    expect(x.slideRatio[0]).toBe(0);
    expect(x.slideOn[0]).toBe(1);
  });
});
