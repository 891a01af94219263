/**
 * packages/car-physics-engine/src/physics/differential.ts against closed forms (issue 26,
 * mutation testing; see docs/tests.md#mutation-testing).
 *
 * solveAxle is called directly with the tyres' coefficients written by hand into the step
 * context (what wheels.ts leaves there), so that the shared spin of a locked axle,
 *   2·I/dt·ω' + r·(F_1(ω') + F_2(ω')) = τ_in + I/dt·(ω_1 + ω_2) − τ_b·Sign(ω'),
 * can be solved here: in closed form where both tyres are linear (F = K·(ω·r − v), K = μ·W·a on
 * the lecture tyre, or the MF tyre's secant k with its offset f_c) or both saturated
 * (F = ±F_max), and by bisection on the tyre's own formula on the friction circle. In round
 * numbers: r = 0.3 m, I_w = 0.9 kg·m², dt = 1 ms (I/dt = 900 N·m·s), a = 0.5 per m/s (C_t = 10,
 * μ = 1 at 20 m/s), μ·W = 4000 N (K = 2000 N per m/s).
 */
import { describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  AXLE_LOCKED,
  AXLE_SLIPS,
  solveAxle,
} from '../../packages/car-physics-engine/src/physics/differential';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { car, start } from './helpers';

const R = 0.3;
const I_DT = 900;
const ROLL = 20 / R;

function axleCar(
  differential: 'locked' | 'limitedSlip',
  circle = false,
  preload = 100,
  ratio = 0.3,
): CarConfig {
  return car('corvette', {
    wheels: { radiusM: R, massKg: 20 },
    drivetrain: {
      layout: 'rwd',
      differential,
      lsdPreloadNm: preload,
      lsdLockingRatio: ratio,
    },
    model: { frictionCircle: circle },
  });
}

interface Tyre {
  v: number;
  om: number;
  drive: number;
  brake?: number;
  /** Lecture tyre: a, μ·W, s_y. */
  a?: number;
  fmax?: number;
  sy?: number;
  /** MF tyre: f_c, k, cap. */
  fc?: number;
  k?: number;
  cap?: number;
}

function setUp(
  cfg: CarConfig,
  axle: number,
  t1: Tyre,
  t2: Tyre,
  mf = false,
  relax = false,
): { s: CarState; x: StepContext } {
  const s = start(cfg);
  const x = createStepContext();
  x.dt = 0.001;
  x.mfTyre = mf;
  x.relax = relax;
  const k1 = 2 * axle;
  for (const [k, t] of [
    [k1, t1],
    [k1 + 1, t2],
  ] as const) {
    x.wheelInertia[k] = 0.9;
    x.groundSpeed[k] = t.v;
    x.omega0[k] = t.om;
    x.driveNm[k] = t.drive;
    x.brakeNm[k] = t.brake ?? 0;
    x.aSlip[k] = t.a ?? 0.5;
    x.fmaxN[k] = t.fmax ?? 4000;
    x.sySlip[k] = t.sy ?? 0;
    x.lateralDemand[k] = t.sy ?? 0;
    x.mfFc[k] = t.fc ?? 0;
    x.mfK[k] = t.k ?? 2000;
    x.mfCap[k] = t.cap ?? 4000;
  }
  x.pairOn.fill(7);
  x.pairDen.fill(7);
  return { s, x };
}

/** The lecture tyre's force at slip velocity u (tyre.ts), written out here. */
function lectureForce(t: Tyre, u: number, circle: boolean): number {
  const sx = (t.a ?? 0.5) * u;
  const sy = circle ? (t.sy ?? 0) : 0;
  const fmax = t.fmax ?? 4000;
  if (!circle) return fmax * Math.max(-1, Math.min(1, sx));
  return (fmax * sx) / Math.max(1, Math.hypot(sx, sy));
}

/** The shared spin solving the axle's equation without brakes, by bisection. */
function bisect(t1: Tyre, t2: Tyre, circle: boolean, iOverDt = I_DT): number {
  const rhs = t1.drive + t2.drive + iOverDt * (t1.om + t2.om);
  const h = (w: number) =>
    2 * iOverDt * w +
    R * (lectureForce(t1, w * R - t1.v, circle) + lectureForce(t2, w * R - t2.v, circle)) -
    rhs;
  let lo = -1e4;
  let hi = 1e4;
  for (let i = 0; i < 200; i++) {
    const m = 0.5 * (lo + hi);
    if (h(m) > 0) hi = m;
    else lo = m;
  }
  return 0.5 * (lo + hi);
}

describe('solveAxle: a locked axle on the lecture tyre', () => {
  it('both tyres linear: ω = (τ_in + I/dt·Σω + r·ΣK·v)/(2·I/dt + r²·ΣK)', () => {
    const cfg = axleCar('locked');
    const t1: Tyre = { v: 19, om: ROLL, drive: 500 };
    const t2: Tyre = { v: 21, om: ROLL, drive: 500 };
    const { s, x } = setUp(cfg, 1, t1, t2);
    expect(solveAxle(s, cfg, x, 1)).toBe(AXLE_LOCKED);
    const om = (1000 + I_DT * 2 * ROLL + R * 2000 * 40) / (2 * I_DT + R * R * 4000);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    expect(s.wheelOmegaRadps[3]).toBeCloseTo(om, 9);
    const f1 = 2000 * (om * R - 19);
    const f2 = 2000 * (om * R - 21);
    expect(x.forceLong[2]).toBeCloseTo(f1, 6);
    expect(x.forceLong[3]).toBeCloseTo(f2, 6);
    // What each wheel takes of the input: its spin's change and its tyre; t1 + t2 = τ_in.
    const d1 = I_DT * (om - ROLL) + R * f1;
    expect(x.driveNm[2]).toBeCloseTo(d1, 6);
    expect(x.driveNm[3]).toBeCloseTo(1000 - d1, 6);
    // The body solve's pair: the secants K, the denominator 2·I/dt + r²·ΣK, on.
    expect(x.longC[2]).toBeCloseTo(2000, 6);
    expect(x.longC[3]).toBeCloseTo(2000, 6);
    expect(x.pairOn[1]).toBe(1);
    expect(x.pairDen[1]).toBeCloseTo(2 * I_DT + R * R * 4000, 6);
    expect(x.wheelResp[2]).toBe(0);
    expect(x.wheelResp[3]).toBe(0);
    // The forces at ω = 0, and their slopes there per m/s: −K·v, K (the tyres saturate at
    // −4000 there: u = −19 gives s_x = −9.5).
    expect(x.restForce[2]).toBe(-4000);
    expect(x.restForce[3]).toBe(-4000);
    expect(x.restSlope[2]).toBe(0);
    expect(x.restSlope[3]).toBe(0);
    // The front axle's record is left alone.
    expect(x.pairOn[0]).toBe(7);
    // Without the circle the grip demand is the lateral one alone.
    expect(s.gripDemand[2]).toBe(0);
  });

  it('the front axle reads wheels 0 and 1', () => {
    const cfg = axleCar('locked');
    const t1: Tyre = { v: 19, om: ROLL, drive: 300 };
    const t2: Tyre = { v: 21, om: ROLL - 1, drive: 700 };
    const { s, x } = setUp(cfg, 0, t1, t2);
    solveAxle(s, cfg, x, 0);
    const om = (1000 + I_DT * (2 * ROLL - 1) + R * 2000 * 40) / (2 * I_DT + R * R * 4000);
    expect(s.wheelOmegaRadps[0]).toBeCloseTo(om, 9);
    expect(s.wheelOmegaRadps[1]).toBeCloseTo(om, 9);
    expect(x.pairOn[0]).toBe(1);
    expect(x.pairOn[1]).toBe(7);
    const d1 = I_DT * (om - ROLL) + R * 2000 * (om * R - 19);
    expect(x.driveNm[0]).toBeCloseTo(d1, 6);
    expect(x.driveNm[1]).toBeCloseTo(1000 - d1, 6);
  });

  it('near rest: the forces at ω = 0 and their slopes in the linear range', () => {
    // v = 0.1 m/s, a = 2 (C_t over a 0.5 m/s floor at μ = 10·…): at ω = 0, s_x = −0.2, F =
    // −800, slope K·r per rad/s → restSlope = K = 8000 per m/s.
    const cfg = axleCar('locked');
    const t: Tyre = { v: 0.1, om: 0.1 / R, drive: 10, a: 2 };
    const { s, x } = setUp(cfg, 1, t, { ...t, fmax: 2000 });
    solveAxle(s, cfg, x, 1);
    expect(x.restForce[2]).toBeCloseTo(-800, 9);
    expect(x.restForce[3]).toBeCloseTo(-400, 9);
    expect(x.restSlope[2]).toBeCloseTo(8000, 9);
    expect(x.restSlope[3]).toBeCloseTo(4000, 9);
  });

  it('both tyres saturated: ω = (τ_in + I/dt·Σω ∓ r·ΣF_max)/(2·I/dt)', () => {
    const cfg = axleCar('locked');
    for (const tIn of [100000, -100000]) {
      const t: Tyre = { v: 20, om: ROLL, drive: tIn / 2 };
      const { s, x } = setUp(cfg, 1, t, t);
      solveAxle(s, cfg, x, 1);
      const f = tIn > 0 ? 4000 : -4000;
      const om = (tIn + I_DT * 2 * ROLL - R * 2 * f) / (2 * I_DT);
      expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
      expect(x.forceLong[2]).toBe(f);
      expect(x.forceLong[3]).toBe(f);
      // The secant F/u of a saturated tyre.
      expect(x.longC[2]).toBeCloseTo(f / (om * R - 20), 9);
    }
  });

  it('one tyre saturated, the other linear (a split μ): the root of the mixed equation', () => {
    const cfg = axleCar('locked');
    // Wheel 2 on ice (μ·W 400, saturated from u = 0.2), wheel 3 on grip: F_2 = 400,
    // F_3 = 2000·u linear; u = 0.3·(ω − ROLL) = 0.436 solves 1980·δ = 3000 − 120.
    const t1: Tyre = { v: 20, om: ROLL, drive: 1500, fmax: 400, a: 5 };
    const t2: Tyre = { v: 20, om: ROLL, drive: 1500 };
    const { s, x } = setUp(cfg, 1, t1, t2);
    solveAxle(s, cfg, x, 1);
    const om = bisect(t1, t2, false);
    expect(om).toBeCloseTo(ROLL + 2880 / 1980, 9);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    expect(x.forceLong[2]).toBe(400);
    expect(x.forceLong[3]).toBeCloseTo(2000 * 0.3 * (2880 / 1980), 6);
  });

  it('on the friction circle: the root of F = μ·W·s_x/max(1, |s|), and the demand |s|', () => {
    const cfg = axleCar('locked', true);
    for (const [drive, sy] of [
      [2500, 0.6],
      [6000, 0.9],
      [-3000, -0.5],
      [800, 1.2],
    ] as const) {
      const t1: Tyre = { v: 19.5, om: ROLL, drive, sy };
      const t2: Tyre = { v: 20.5, om: ROLL, drive, sy: sy / 2 };
      const { s, x } = setUp(cfg, 1, t1, t2);
      solveAxle(s, cfg, x, 1);
      const om = bisect(t1, t2, true);
      expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 8);
      expect(x.forceLong[2]).toBeCloseTo(lectureForce(t1, om * R - 19.5, true), 5);
      expect(x.forceLong[3]).toBeCloseTo(lectureForce(t2, om * R - 20.5, true), 5);
      const sx1 = 0.5 * (om * R - 19.5);
      const sx2 = 0.5 * (om * R - 20.5);
      expect(s.gripDemand[2]).toBeCloseTo(Math.hypot(sx1, sy), 8);
      expect(s.gripDemand[3]).toBeCloseTo(Math.hypot(sx2, sy / 2), 8);
    }
  });

  it('without the circle the grip demand is |s_y| of each wheel', () => {
    const cfg = axleCar('locked', false);
    const t1: Tyre = { v: 19, om: ROLL, drive: 500, sy: -0.7 };
    const t2: Tyre = { v: 21, om: ROLL, drive: 500, sy: 0.4 };
    const { s, x } = setUp(cfg, 1, t1, t2);
    solveAxle(s, cfg, x, 1);
    expect(s.gripDemand[2]).toBeCloseTo(0.7, 15);
    expect(s.gripDemand[3]).toBeCloseTo(0.4, 15);
    // And with the second wheel's demand negative.
    const b = setUp(cfg, 1, { ...t1, sy: 0.2 }, { ...t2, sy: -0.3 });
    solveAxle(b.s, cfg, b.x, 1);
    expect(b.s.gripDemand[2]).toBeCloseTo(0.2, 15);
    expect(b.s.gripDemand[3]).toBeCloseTo(0.3, 15);
    // And the lateral demand does not change the force without the circle.
    const om = (1000 + I_DT * 2 * ROLL + R * 2000 * 40) / (2 * I_DT + R * R * 4000);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
  });
});

describe('solveAxle: the brake on a locked axle', () => {
  // Near rest, v = 0.2 m/s, a = 20 per m/s (a 0.5 m/s floor): the tyres saturate at ∓4000 N
  // unless |ω·r − v| ≤ 0.05. Start spin 0.2/0.3 each: I/dt·Σω = 1200 N·m.
  const slow = (v: number, brake: number): Tyre => ({ v, om: v / R, drive: 0, brake, a: 20 });

  it('holds the pair at ω = 0 when |h(0)| ≤ τ_b: 4000 N·m against 3600', () => {
    const cfg = axleCar('locked');
    const { s, x } = setUp(cfg, 1, slow(0.2, 2000), slow(0.2, 2000));
    expect(solveAxle(s, cfg, x, 1)).toBe(AXLE_LOCKED);
    expect(s.wheelOmegaRadps[2]).toBe(0);
    expect(s.wheelOmegaRadps[3]).toBe(0);
    expect(x.forceLong[2]).toBe(-4000);
    // Held: the pair is not a unit for the body solve (its brake holds it), the drive stays.
    expect(x.pairOn[1]).toBe(0);
    expect(x.driveNm[2]).toBe(0);
    expect(x.driveNm[3]).toBe(0);
  });

  it('exactly at |h(0)| = τ_b it holds too', () => {
    const cfg = axleCar('locked');
    const { s, x } = setUp(cfg, 1, slow(0.2, 1800), slow(0.2, 1800));
    solveAxle(s, cfg, x, 1);
    expect(s.wheelOmegaRadps[2]).toBe(0);
    expect(x.pairOn[1]).toBe(0);
  });

  it('forward, a brake too weak to hold: 1800·ω − 2400 = 1200 − 3000, ω = 1/3', () => {
    const cfg = axleCar('locked');
    const { s, x } = setUp(cfg, 1, slow(0.2, 1500), slow(0.2, 1500));
    solveAxle(s, cfg, x, 1);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(1 / 3, 9);
    expect(x.forceLong[2]).toBe(-4000);
    // Each wheel takes 900·(1/3 − 2/3) − 1200 + 1500 = 0 of the input.
    expect(x.driveNm[2]).toBeCloseTo(0, 6);
    expect(x.driveNm[3]).toBeCloseTo(0, 6);
    expect(x.pairOn[1]).toBe(1);
  });

  it('reversing, the same mirrored: ω = −1/3, and the brake’s torque against the spin', () => {
    const cfg = axleCar('locked');
    const { s, x } = setUp(cfg, 1, slow(-0.2, 1500), slow(-0.2, 1500));
    solveAxle(s, cfg, x, 1);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(-1 / 3, 9);
    expect(x.forceLong[2]).toBe(4000);
    expect(x.driveNm[2]).toBeCloseTo(0, 6);
  });

  it('a brake just too weak to hold: the pair turns on slowly, never backwards', () => {
    // |h(0)| = 3600: brakes a hair below 1800 each leave a root of (3600 − τ_b)/1800 ≥ 0.
    const cfg = axleCar('locked');
    for (const brake of [1799, 1799.999, 1799.999999, 1799.99999999]) {
      const f = setUp(cfg, 1, slow(0.2, brake), slow(0.2, brake));
      solveAxle(f.s, cfg, f.x, 1);
      expect(f.s.wheelOmegaRadps[2]).toBeGreaterThanOrEqual(0);
      expect(f.s.wheelOmegaRadps[2]).toBeCloseTo((3600 - 2 * brake) / 1800, 9);
      const b = setUp(cfg, 1, slow(-0.2, brake), slow(-0.2, brake));
      solveAxle(b.s, cfg, b.x, 1);
      expect(b.s.wheelOmegaRadps[2]).toBeLessThanOrEqual(0);
    }
  });

  it('a brake on one wheel only: the split carries the brake on its wheel', () => {
    // Wheel 2 braked 1000, wheel 3 not; drive 5000 at 20 m/s, linear tyres.
    const cfg = axleCar('locked');
    const t1: Tyre = { v: 20, om: ROLL, drive: 2500, brake: 1000 };
    const t2: Tyre = { v: 20, om: ROLL, drive: 2500 };
    const { s, x } = setUp(cfg, 1, t1, t2);
    solveAxle(s, cfg, x, 1);
    // 2·900·ω + 0.3·4000·(0.3ω − 20) = 5000 + 900·2·ROLL − 1000.
    const om = (4000 + I_DT * 2 * ROLL + R * 4000 * 20) / (2 * I_DT + R * R * 4000);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    const f = 2000 * (om * R - 20);
    expect(x.driveNm[2]).toBeCloseTo(I_DT * (om - ROLL) + R * f + 1000, 6);
    expect(x.driveNm[3]).toBeCloseTo(5000 - (I_DT * (om - ROLL) + R * f + 1000), 6);
  });

  it('a brake and a reversing pair far from rest: the brake adds to the drive’s sign', () => {
    const cfg = axleCar('locked');
    const t: Tyre = { v: -20, om: -ROLL, drive: 0, brake: 500 };
    const { s, x } = setUp(cfg, 1, t, t);
    solveAxle(s, cfg, x, 1);
    // 1800·ω + 0.3·4000·(0.3ω + 20) = −1800·… : ω = (−900·2·ROLL·… ) closed form:
    // 2·900·ω + 0.3·2·2000·(0.3ω + 20) = 900·2·(−ROLL) + 1000.
    const om = (-I_DT * 2 * ROLL + 1000 - R * 4000 * 20) / (2 * I_DT + R * R * 4000);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    expect(om).toBeLessThan(0);
  });
});

describe('solveAxle: a limited-slip axle', () => {
  // The turn of the first test: t1 − t2 = r·(F_1 − F_2) = 0.3·2000·2 = 1200 N·m.
  const t1: Tyre = { v: 19, om: ROLL, drive: 500 };
  const t2: Tyre = { v: 21, om: ROLL, drive: 500 };

  it('past its bound (100 + 0.3·1000 = 400): the clutches carry 400, 700 and 300 N·m', () => {
    const cfg = axleCar('limitedSlip', false, 100, 0.3);
    const { s, x } = setUp(cfg, 1, t1, t2);
    expect(solveAxle(s, cfg, x, 1)).toBe(AXLE_SLIPS);
    expect(x.driveNm[2]).toBeCloseTo(700, 9);
    expect(x.driveNm[3]).toBeCloseTo(300, 9);
  });

  it('the other way round: the faster wheel is the second', () => {
    const cfg = axleCar('limitedSlip', false, 100, 0.3);
    const { s, x } = setUp(cfg, 1, t2, t1);
    expect(solveAxle(s, cfg, x, 1)).toBe(AXLE_SLIPS);
    expect(x.driveNm[2]).toBeCloseTo(300, 9);
    expect(x.driveNm[3]).toBeCloseTo(700, 9);
  });

  it('|τ_in| sets the bound: a negative drive of 1000 gives the same 400', () => {
    const cfg = axleCar('limitedSlip', false, 100, 0.3);
    const a: Tyre = { v: 19, om: ROLL, drive: -500 };
    const b: Tyre = { v: 21, om: ROLL, drive: -500 };
    const { s, x } = setUp(cfg, 1, a, b);
    // Locked, t1 − t2 = 0.3·2000·2 = 1200 again (the spin is shared): −500 ± 200.
    expect(solveAxle(s, cfg, x, 1)).toBe(AXLE_SLIPS);
    expect(x.driveNm[2]).toBeCloseTo(-300, 9);
    expect(x.driveNm[3]).toBeCloseTo(-700, 9);
  });

  it('within its bound (1200 + 0.3·1000 = 1500) it holds as locked, with each wheel’s share', () => {
    const cfg = axleCar('limitedSlip', false, 1200, 0.3);
    const { s, x } = setUp(cfg, 1, t1, t2);
    expect(solveAxle(s, cfg, x, 1)).toBe(AXLE_LOCKED);
    const om = (1000 + I_DT * 2 * ROLL + R * 2000 * 40) / (2 * I_DT + R * R * 4000);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    const d1 = I_DT * (om - ROLL) + R * 2000 * (om * R - 19);
    const d2 = I_DT * (om - ROLL) + R * 2000 * (om * R - 21);
    expect(x.driveNm[2]).toBeCloseTo(d1, 6);
    expect(x.driveNm[3]).toBeCloseTo(d2, 6);
    expect(d1 - d2).toBeCloseTo(1200, 6);
    expect(x.pairOn[1]).toBe(1);
  });

  it('exactly at its bound (900 + 0.3·1000 = 1200 = t1 − t2) it holds, either way round', () => {
    const cfg = axleCar('limitedSlip', false, 900, 0.3);
    for (const [a, b] of [
      [t1, t2],
      [t2, t1],
    ] as const) {
      const { s, x } = setUp(cfg, 1, a, b);
      expect(solveAxle(s, cfg, x, 1)).toBe(AXLE_LOCKED);
      expect(x.pairOn[1]).toBe(1);
      expect(Math.abs(x.driveNm[2]! - x.driveNm[3]!)).toBeCloseTo(1200, 9);
    }
  });

  it('with brakes the shares carry each wheel’s brake by the spin’s sign', () => {
    const cfg = axleCar('limitedSlip', false, 5000, 0.3);
    for (const sgn of [1, -1]) {
      const a: Tyre = { v: sgn * 19, om: sgn * ROLL, drive: sgn * 500, brake: 300 };
      const b: Tyre = { v: sgn * 21, om: sgn * ROLL, drive: sgn * 500, brake: 100 };
      const { s, x } = setUp(cfg, 1, a, b);
      solveAxle(s, cfg, x, 1);
      const om = s.wheelOmegaRadps[2]!;
      expect(Math.sign(om)).toBe(sgn);
      // The shared spin solves the equation with Σ brake = 400 against it.
      expect(
        2 * I_DT * om + R * 2000 * (om * R - sgn * 19 + om * R - sgn * 21) + sgn * 400,
      ).toBeCloseTo(sgn * 1000 + I_DT * sgn * 2 * ROLL, 5);
      const d1 = I_DT * (om - sgn * ROLL) + R * 2000 * (om * R - sgn * 19) + sgn * 300;
      const d2 = I_DT * (om - sgn * ROLL) + R * 2000 * (om * R - sgn * 21) + sgn * 100;
      expect(x.driveNm[2]).toBeCloseTo(d1, 5);
      expect(x.driveNm[3]).toBeCloseTo(d2, 5);
    }
  });

  it('at rest with no brake and no drive: a spin of exactly 0 and shares of 0', () => {
    for (const cfg of [axleCar('limitedSlip', false, 100, 0.3), axleCar('locked')]) {
      const t: Tyre = { v: 0, om: 0, drive: 0 };
      const { s, x } = setUp(cfg, 1, t, t);
      expect(solveAxle(s, cfg, x, 1)).toBe(AXLE_LOCKED);
      expect(s.wheelOmegaRadps[2]).toBe(0);
      expect(x.driveNm[2]).toBe(0);
      expect(x.driveNm[3]).toBe(0);
      // No brake holds it: the pair is a unit for the body solve, with the tangent K at u = 0
      // (no secant there), and 2·I/dt + r²·2K.
      expect(x.pairOn[1]).toBe(1);
      expect(x.longC[2]).toBeCloseTo(2000, 9);
      expect(x.longC[3]).toBeCloseTo(2000, 9);
      expect(x.pairDen[1]).toBeCloseTo(2 * I_DT + R * R * 4000, 9);
    }
  });

  it('held by its brakes it does not split at all', () => {
    const cfg = axleCar('limitedSlip', false, 0, 0);
    const t: Tyre = { v: 0.2, om: 0.2 / R, drive: 0, brake: 2000, a: 20 };
    const { s, x } = setUp(cfg, 1, t, t);
    expect(solveAxle(s, cfg, x, 1)).toBe(AXLE_LOCKED);
    expect(s.wheelOmegaRadps[2]).toBe(0);
    expect(x.driveNm[2]).toBe(0);
  });
});

describe('solveAxle: a locked axle on the Magic Formula tyre’s secant', () => {
  it('linear: ω = (τ_in + I/dt·Σω − r·Σ(f_c − k·v))/(2·I/dt + r²·Σk)', () => {
    const cfg = axleCar('locked');
    const t1: Tyre = { v: 19, om: ROLL, drive: 400, fc: 100, k: 1500, cap: 5000 };
    const t2: Tyre = { v: 21, om: ROLL, drive: 600, fc: -50, k: 2500, cap: 5000 };
    const { s, x } = setUp(cfg, 1, t1, t2, true, false);
    solveAxle(s, cfg, x, 1);
    const om =
      (1000 + I_DT * 2 * ROLL - R * (100 - 1500 * 19 + -50 - 2500 * 21)) /
      (2 * I_DT + R * R * 4000);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    const f1 = 100 + 1500 * (om * R - 19);
    const f2 = -50 + 2500 * (om * R - 21);
    expect(x.forceLong[2]).toBeCloseTo(f1, 6);
    expect(x.forceLong[3]).toBeCloseTo(f2, 6);
    // No relaxation: the secants F/u (f_c makes them differ from k).
    expect(x.longC[2]).toBeCloseTo(f1 / (om * R - 19), 6);
    expect(x.longC[3]).toBeCloseTo(f2 / (om * R - 21), 6);
    expect(x.pairDen[1]).toBeCloseTo(2 * I_DT + R * R * (x.longC[2]! + x.longC[3]!), 6);
    // The forces at ω = 0: f_c − k·v, capped.
    expect(x.restForce[2]).toBeCloseTo(-5000, 9);
    expect(x.restForce[3]).toBeCloseTo(-5000, 9);
  });

  it('with relaxation the stiffness is the tangent k', () => {
    const cfg = axleCar('locked');
    const t1: Tyre = { v: 19, om: ROLL, drive: 400, fc: 100, k: 1500, cap: 5000 };
    const t2: Tyre = { v: 21, om: ROLL, drive: 600, fc: -50, k: 2500, cap: 5000 };
    const { s, x } = setUp(cfg, 1, t1, t2, true, true);
    solveAxle(s, cfg, x, 1);
    expect(x.longC[2]).toBeCloseTo(1500, 9);
    expect(x.longC[3]).toBeCloseTo(2500, 9);
  });

  it('capped at ±cap: both saturated, ω = (τ_in + I/dt·Σω ∓ r·Σcap)/(2·I/dt)', () => {
    const cfg = axleCar('locked');
    for (const tIn of [60000, -60000]) {
      const t1: Tyre = { v: 20, om: ROLL, drive: tIn / 2, fc: 0, k: 2000, cap: 3000 };
      const t2: Tyre = { v: 20, om: ROLL, drive: tIn / 2, fc: 0, k: 2000, cap: 1000 };
      const { s, x } = setUp(cfg, 1, t1, t2, true);
      solveAxle(s, cfg, x, 1);
      const sg = tIn > 0 ? 1 : -1;
      const om = (tIn + I_DT * 2 * ROLL - R * sg * 4000) / (2 * I_DT);
      expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
      expect(x.forceLong[2]).toBe(sg * 3000);
      expect(x.forceLong[3]).toBe(sg * 1000);
    }
  });

  it('one capped, one not: the root of the mixed equation', () => {
    const cfg = axleCar('locked');
    // Wheel 3 capped at 200 N; wheel 2 linear. 1800·ω + 0.3·(2000·(0.3ω − 20) + 200) =
    // 3000 + 1800·ROLL.
    const t1: Tyre = { v: 20, om: ROLL, drive: 1500, fc: 0, k: 2000, cap: 20000 };
    const t2: Tyre = { v: 20, om: ROLL, drive: 1500, fc: 0, k: 2000, cap: 200 };
    const { s, x } = setUp(cfg, 1, t1, t2, true);
    solveAxle(s, cfg, x, 1);
    const om = (3000 + 2 * I_DT * ROLL - R * 200 + R * 2000 * 20) / (2 * I_DT + R * R * 2000);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    expect(x.forceLong[3]).toBe(200);
    // The secant of the capped tyre is cap/u, the other's k.
    expect(x.longC[3]).toBeCloseTo(200 / (om * R - 20), 9);
    expect(x.longC[2]).toBeCloseTo(2000, 6);
  });

  it('the MF tyre leaves the grip demand alone (mfWheel wrote it)', () => {
    const cfg = axleCar('locked', true);
    const t: Tyre = { v: 20, om: ROLL, drive: 500, fc: 0, k: 2000, cap: 5000 };
    const { s, x } = setUp(cfg, 1, t, t, true);
    s.gripDemand.fill(0.123);
    solveAxle(s, cfg, x, 1);
    expect(s.gripDemand[2]).toBe(0.123);
  });
});

/**
 * Counts the solve's tyre evaluations: each reads its wheel's ground speed once (as do the two
 * stiffness lines at the end), so the reads are 2 (at ω = 0) + 2 per iteration + 2 + 2.
 */
function countReads(x: StepContext): { n: number } {
  const c = { n: 0 };
  const target = x.groundSpeed;
  x.groundSpeed = new Proxy(target, {
    get(t, key) {
      if (typeof key === 'string' && /^[0-9]$/.test(key)) c.n++;
      return Reflect.get(t, key, t) as unknown;
    },
  });
  return c;
}

describe('solveAxle: more closed forms', () => {
  it('reversing without a brake: ω = (τ_in + I/dt·Σω − r·ΣK·|v|)/(2·I/dt + r²·ΣK) < 0', () => {
    const cfg = axleCar('locked');
    const t1: Tyre = { v: -19, om: -ROLL, drive: -500 };
    const t2: Tyre = { v: -21, om: -ROLL, drive: -500 };
    const { s, x } = setUp(cfg, 1, t1, t2);
    solveAxle(s, cfg, x, 1);
    const om = (-1000 - I_DT * 2 * ROLL - R * 2000 * 40) / (2 * I_DT + R * R * 4000);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    expect(x.pairOn[1]).toBe(1);
  });

  it('reversing, exactly at h(0) = +τ_b the brake holds too', () => {
    const cfg = axleCar('locked');
    const t: Tyre = { v: -0.2, om: -0.2 / R, drive: 0, brake: 1800, a: 20 };
    const { s, x } = setUp(cfg, 1, t, t);
    solveAxle(s, cfg, x, 1);
    expect(s.wheelOmegaRadps[2]).toBe(0);
    expect(x.pairOn[1]).toBe(0);
  });

  it('near rest on the friction circle: the force at ω = 0 and its slope ∂F/∂u = μW·a·s_y²/|s|³', () => {
    // v = 0.1, a = 20: s_x = −2 at ω = 0, s_y = 0.5: |s|² = 4.25.
    const cfg = axleCar('locked', true);
    const t: Tyre = { v: 0.1, om: 0.1 / R, drive: 10, a: 20, sy: 0.5 };
    const { s, x } = setUp(cfg, 1, t, { ...t, sy: 1.5 });
    solveAxle(s, cfg, x, 1);
    expect(x.restForce[2]).toBeCloseTo((4000 * -2) / Math.sqrt(4.25), 9);
    expect(x.restSlope[2]).toBeCloseTo((4000 * 20 * 0.25) / 4.25 ** 1.5, 9);
    expect(x.restSlope[3]).toBeCloseTo((4000 * 20 * 2.25) / 6.25 ** 1.5, 9);
  });

  it('a light axle on the friction circle (I/dt = 9): the tyres dominate, the root still found', () => {
    const cfg = axleCar('locked', true);
    for (const [drive, sy, om0] of [
      [900, 0.8, ROLL],
      [-900, 0.8, ROLL],
      [2000, 0.3, ROLL + 30],
      [-1500, 1.1, ROLL - 30],
      [600, 0.05, ROLL + 5],
    ] as const) {
      const t1: Tyre = { v: 19.5, om: om0, drive, sy };
      const t2: Tyre = { v: 20.5, om: om0, drive, sy: sy / 2 };
      const { s, x } = setUp(cfg, 1, t1, t2);
      x.wheelInertia.fill(0.009);
      solveAxle(s, cfg, x, 1);
      const om = bisect(t1, t2, true, 9);
      expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 8);
    }
  });

  it('a wheel far off its ground speed: Newton’s step lands on the bracket’s end, bisected', () => {
    // Wheel 3 turns backwards against its ground (v = −15.49, ω0 = v/r + 0.3) under a drive of
    // 4095 N·m on wheel 2: both tyres saturated at the root, F_2 = −4000 and F_3 = +400 N.
    const cfg = axleCar('locked');
    const t1: Tyre = { v: 0.05, om: 0.05 / R, drive: 4095 };
    const t2: Tyre = { v: -15.49, om: -15.49 / R + 0.3, drive: 0, fmax: 400 };
    const { s, x } = setUp(cfg, 1, t1, t2);
    solveAxle(s, cfg, x, 1);
    const rhs = 4095 + I_DT * (t1.om + t2.om);
    const om = (rhs - R * (-4000 + 400)) / (2 * I_DT);
    expect(bisect(t1, t2, false)).toBeCloseTo(om, 9);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    expect(x.forceLong[2]).toBe(-4000);
    expect(x.forceLong[3]).toBe(400);
  });

  it('a very light axle (I/dt = 0.9) on steep tyres: the root of the piecewise-linear equation', () => {
    const cfg = axleCar('locked');
    const t1: Tyre = { v: 0.09, om: 0.3, drive: 0, a: 5 };
    const t2: Tyre = { v: 12.35, om: 12.35 / R - 18.5, drive: 184, a: 20 };
    const { s, x } = setUp(cfg, 1, t1, t2);
    x.wheelInertia.fill(0.0009);
    solveAxle(s, cfg, x, 1);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(bisect(t1, t2, false, 0.9), 9);
  });

  it('Newton on a linear axle: one step and one check (the tyres evaluated twice each)', () => {
    const cfg = axleCar('locked');
    // Linear tyres, saturated tyres, the MF tyre's secant: the equation is linear in ω.
    const cases: [Tyre, Tyre, boolean][] = [
      [{ v: 19, om: ROLL, drive: 500 }, { v: 21, om: ROLL, drive: 500 }, false],
      [{ v: 20, om: ROLL, drive: 50000 }, { v: 20, om: ROLL, drive: 50000 }, false],
      [
        { v: 19, om: ROLL, drive: 400, fc: 100, k: 1500, cap: 5000 },
        { v: 21, om: ROLL, drive: 600, fc: -50, k: 2500, cap: 5000 },
        true,
      ],
    ];
    for (const [t1, t2, mf] of cases) {
      const { s, x } = setUp(cfg, 1, t1, t2, mf);
      const reads = countReads(x);
      solveAxle(s, cfg, x, 1);
      expect(reads.n).toBeLessThanOrEqual(2 + 2 * 2 + 2 + 2);
    }
  });
});

describe('solveAxle: the tyres exactly on their kinks, and the secant’s threshold', () => {
  // A tyre exactly at its limit still grips: the saturated branch starts past it, so the force
  // and the slope at ω = 0 are the linear ones there (F = μW·s_x with s_x = −a·v, slope μW·a
  // per m/s; the MF tyre's f_c + k·u at |F| = cap, slope k).
  it('the lecture tyre at |s| = 1 at rest: straight on (s_x = ±1) and with s_y (0.6² + 0.8² = 1)', () => {
    for (const circle of [false, true]) {
      const cfg = axleCar('locked', circle);
      // v = ∓2, a = 0.5: s_x(0) = ±1.
      const { s, x } = setUp(cfg, 1, { v: -2, om: 0, drive: 0 }, { v: 2, om: 0, drive: 0 });
      solveAxle(s, cfg, x, 1);
      expect(x.restForce[2]).toBeCloseTo(4000, 9);
      expect(x.restForce[3]).toBeCloseTo(-4000, 9);
      expect(x.restSlope[2]).toBeCloseTo(2000, 9);
      expect(x.restSlope[3]).toBeCloseTo(2000, 9);
    }
    const cfg = axleCar('locked', true);
    // v = ∓1.2: s_x(0) = ±0.6, s_y = 0.8, |s|² = 1 to the bit.
    const { s, x } = setUp(
      cfg,
      1,
      { v: -1.2, om: 0, drive: 0, sy: 0.8 },
      { v: 1.2, om: 0, drive: 0, sy: 0.8 },
    );
    solveAxle(s, cfg, x, 1);
    expect(x.restForce[2]).toBeCloseTo(2400, 9);
    expect(x.restForce[3]).toBeCloseTo(-2400, 9);
    expect(x.restSlope[2]).toBeCloseTo(2000, 9);
    expect(x.restSlope[3]).toBeCloseTo(2000, 9);
  });

  it('the MF tyre exactly at its cap at rest: F = ±cap, the slope still k', () => {
    const cfg = axleCar('locked');
    // f_c = 0, k = 2000, v = ∓2: f(0) = ±4000 = ±cap.
    const { s, x } = setUp(cfg, 1, { v: -2, om: 0, drive: 0 }, { v: 2, om: 0, drive: 0 }, true);
    solveAxle(s, cfg, x, 1);
    expect(x.restForce[2]).toBe(4000);
    expect(x.restForce[3]).toBe(-4000);
    expect(x.restSlope[2]).toBeCloseTo(2000, 9);
    expect(x.restSlope[3]).toBeCloseTo(2000, 9);
  });

  it('at |u| = 1e-9 exactly the stiffness is the tangent, not the secant F/u', () => {
    // A pair held at ω = 0 by its brakes, ground speeds ∓1e-9: u = ±1e-9 to the bit. With an
    // offset f_c = 10 N (no relaxation) the secant would be (10 + k·u)/u ≈ 1e10; the tangent is k.
    const cfg = axleCar('locked');
    for (const sgn of [1, -1]) {
      const t1: Tyre = { v: -sgn * 1e-9, om: 0, drive: 0, brake: 1e5, fc: 10, k: 1500 };
      const t2: Tyre = { v: sgn * 1e-9, om: 0, drive: 0, brake: 1e5, fc: 10, k: 2500 };
      const { s, x } = setUp(cfg, 1, t1, t2, true);
      solveAxle(s, cfg, x, 1);
      expect(s.wheelOmegaRadps[2]).toBe(0);
      expect(x.longC[2]).toBeCloseTo(1500, 6);
      expect(x.longC[3]).toBeCloseTo(2500, 6);
    }
  });
});
