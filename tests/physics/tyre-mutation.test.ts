/**
 * packages/car-physics-engine/src/physics/tyre.ts against closed forms (issue 26, mutation
 * testing; see docs/tests.md#mutation-testing).
 *
 * The lecture tyre, F_x = μ·W·s_x/max(1, |s|) on the friction circle or μ·W·clamp(s_x, −1, 1)
 * without it, s_x = a·(ω·r − v), and one wheel's backward-Euler spin,
 *   I/dt·(ω' − ω) = τ_drive − r·F_x(ω') − τ_b·Sign(ω'),
 * solved here by hand: in closed form where the tyre grips (F_x linear in ω) or slides straight
 * on (F_x = ±μ·W), and by bisection on the formula above on the circle with a lateral share.
 * In round numbers: r = 0.3 m, I/dt = 900 N·m·s (I_w = 0.9 kg·m², dt = 1 ms), a = 0.5 s/m,
 * μ = 1, W = 4000 N (μ·W·a = 2000 N per m/s).
 */
import { describe, expect, it } from 'vitest';
import {
  type WheelSolve,
  lateralStiffnessNPerRad,
  longForceN,
  solveWheelOmega,
} from '../../packages/car-physics-engine/src/physics/tyre';
import { wheelSolve } from './helpers';

const R = 0.3;
const I_DT = 900;
const ROLL = 20 / R;

interface Wheel {
  v: number;
  om: number;
  drive: number;
  brake?: number;
  a?: number;
  load?: number;
  mu?: number;
  sy?: number;
  circle?: boolean;
  iOverDt?: number;
}

/** A WheelSolve record with everything the lecture tyre does not read set to NaN. */
function wheel(t: Wheel): WheelSolve {
  return wheelSolve({
    omegaRadps: t.om,
    groundSpeedMps: t.v,
    loadN: t.load ?? 4000,
    lateralDemand: t.sy ?? 0,
    driveNm: t.drive,
    brakeNm: t.brake ?? 0,
    radiusM: R,
    inertiaPerStep: t.iOverDt ?? I_DT,
    slipGain: t.a ?? 0.5,
    mu: t.mu ?? 1,
    circle: t.circle ?? false,
    dt: 0.001,
  });
}

/** The lecture tyre's force at slip velocity u, written out here. */
function force(t: Wheel, u: number): number {
  const fmax = (t.mu ?? 1) * (t.load ?? 4000);
  const sx = (t.a ?? 0.5) * u;
  if (!(t.circle ?? false)) return fmax * Math.max(-1, Math.min(1, sx));
  return (fmax * sx) / Math.max(1, Math.hypot(sx, t.sy ?? 0));
}

/** The spin solving I/dt·(ω − ω0) + r·F(ω) + τ_b·Sign(ω) = τ_drive (ω ≠ 0), by bisection. */
function bisect(t: Wheel, lo = -1e4, hi = 1e4): number {
  const iOverDt = t.iOverDt ?? I_DT;
  const h = (w: number) =>
    iOverDt * (w - t.om) + R * force(t, w * R - t.v) + (t.brake ?? 0) * Math.sign(w) - t.drive;
  for (let i = 0; i < 200; i++) {
    const m = 0.5 * (lo + hi);
    if (h(m) > 0) hi = m;
    else lo = m;
  }
  return 0.5 * (lo + hi);
}

function solve(t: Wheel): WheelSolve {
  const w = wheel(t);
  solveWheelOmega(w);
  return w;
}

describe('longForceN and lateralStiffnessNPerRad', () => {
  it('without the circle: μ·W·clamp(s_x, −1, 1), whatever s_y', () => {
    expect(longForceN(0.5, 0.9, 4000, 0.8, false)).toBeCloseTo(1600, 12);
    expect(longForceN(1.5, 0, 4000, 0.8, false)).toBeCloseTo(3200, 12);
    expect(longForceN(-1.5, 0, 4000, 0.8, false)).toBeCloseTo(-3200, 12);
  });

  it('on the circle: μ·W·s_x/max(1, |s|)', () => {
    expect(longForceN(0.3, 0.4, 4000, 0.8, true)).toBeCloseTo(960, 12);
    // |s| = 2: the demand scaled back to the circle.
    expect(longForceN(1.2, 1.6, 4000, 0.8, true)).toBeCloseTo((3200 * 1.2) / 2, 12);
    expect(longForceN(-1.2, -1.6, 4000, 0.8, true)).toBeCloseTo((-3200 * 1.2) / 2, 12);
  });

  it('K = C_a·W/max(1, demand)', () => {
    expect(lateralStiffnessNPerRad(10, 4000, 0.5)).toBeCloseTo(40000, 9);
    expect(lateralStiffnessNPerRad(10, 4000, 2)).toBeCloseTo(20000, 9);
    expect(lateralStiffnessNPerRad(10, 4000, 1)).toBeCloseTo(40000, 9);
  });
});

describe('solveWheelOmega: no brake', () => {
  it('gripping: ω = (τ + I/dt·ω0 + r·K·v)/(I/dt + r²·K), K = μ·W·a', () => {
    for (const circle of [false, true]) {
      const t: Wheel = { v: 20, om: ROLL, drive: 300, circle, sy: 0.3 };
      const w = solve(t);
      const om = (300 + I_DT * ROLL + R * 2000 * 20) / (I_DT + R * R * 2000);
      expect(w.omegaOutRadps).toBeCloseTo(om, 9);
      const u = om * R - 20;
      expect(w.forceN).toBeCloseTo(2000 * u, 6);
      expect(w.slopeNPerMps).toBeCloseTo(2000, 9);
      expect(w.held).toBe(false);
      expect(w.forceAtRestN).toBe(0);
      expect(w.slopeAtRestNPerMps).toBe(0);
      // The demand: |s| on the circle, the lateral one alone without it.
      expect(w.demand).toBeCloseTo(circle ? Math.hypot(0.5 * u, 0.3) : 0.3, 12);
    }
  });

  it('sliding straight on: ω = (τ + I/dt·ω0 ∓ r·μ·W)/(I/dt), the slope 0', () => {
    for (const circle of [false, true]) {
      for (const drive of [20000, -20000]) {
        const t: Wheel = { v: 20, om: ROLL, drive, circle };
        const w = solve(t);
        const f = drive > 0 ? 4000 : -4000;
        const om = (drive + I_DT * ROLL - R * f) / I_DT;
        expect(w.omegaOutRadps).toBeCloseTo(om, 9);
        expect(w.forceN).toBe(f);
        expect(w.slopeNPerMps).toBe(0);
        const sx = 0.5 * (om * R - 20);
        expect(w.demand).toBeCloseTo(circle ? Math.abs(sx) : 0, 12);
      }
    }
  });

  it('a negative lateral demand: |s_y| without the circle', () => {
    const w = solve({ v: 20, om: ROLL, drive: 300, sy: -0.4 });
    expect(w.demand).toBeCloseTo(0.4, 15);
  });

  it('on the circle with a lateral share, sliding: the root of I/dt·(ω − ω0) + r·μW·s_x/|s| = τ', () => {
    for (const [drive, sy, om0] of [
      [3000, 0.6, ROLL],
      [-3000, 0.6, ROLL],
      [9000, 1.5, ROLL],
      [1500, 0.9, ROLL + 3],
      [-800, 0.99, ROLL - 2],
    ] as const) {
      const t: Wheel = { v: 20, om: om0, drive, sy, circle: true };
      const w = solve(t);
      const om = bisect(t);
      expect(w.omegaOutRadps).toBeCloseTo(om, 9);
      const sx = 0.5 * (om * R - 20);
      const m = Math.hypot(sx, sy);
      expect(w.forceN).toBeCloseTo((4000 * sx) / Math.max(1, m), 6);
      expect(w.demand).toBeCloseTo(m, 9);
      // ∂F/∂u on the circle: μW·a·s_y²/|s|³ (μW·a inside it); taken at Newton's last
      // iterate, within 1e-7 of the root.
      expect(w.slopeNPerMps).toBeCloseTo(m > 1 ? (4000 * 0.5 * sy * sy) / m ** 3 : 2000, 4);
    }
  });

  it('reversing on the circle with a lateral share, no brake: the root below 0', () => {
    for (const [drive, sy] of [
      [-3000, 0.6],
      [-9000, 1.5],
      [400, 0.9],
    ] as const) {
      const t: Wheel = { v: -20, om: -ROLL, drive, sy, circle: true };
      const w = solve(t);
      const om = bisect(t);
      expect(om).toBeLessThan(0);
      expect(w.omegaOutRadps).toBeCloseTo(om, 9);
    }
  });

  it('a light wheel (I/dt = 9) on the circle: the tyre dominates, the root still found', () => {
    for (const [drive, sy, om0] of [
      [900, 0.8, ROLL],
      [-900, 0.8, ROLL],
      [2000, 0.3, ROLL + 30],
      [-1500, 1.1, ROLL - 30],
      [600, 0.05, ROLL + 5],
      [1200, 0.5, 0],
    ] as const) {
      const t: Wheel = { v: 20, om: om0, drive, sy, circle: true, iOverDt: 9 };
      const w = solve(t);
      expect(w.omegaOutRadps).toBeCloseTo(bisect(t), 8);
    }
  });
});

describe('solveWheelOmega: the brake', () => {
  // Near rest: v = 0.2 m/s, a = 20 s/m: s_x = −4 at ω = 0, F(0) = −4000 N, r·F(0) = −1200.
  // I/dt·ω0 = 900·(0.2/0.3) = 600: h(0) = −600 − 1200 − τ_drive.
  const slow = (brake: number, extra: Partial<Wheel> = {}): Wheel => ({
    v: 0.2,
    om: 0.2 / R,
    drive: 0,
    brake,
    a: 20,
    ...extra,
  });

  it('holds the wheel at ω = 0 when |h(0)| ≤ τ_b, with the force and slope there', () => {
    for (const brake of [2000, 1800]) {
      const w = solve(slow(brake));
      expect(w.held).toBe(true);
      expect(w.omegaOutRadps).toBe(0);
      expect(w.forceN).toBe(-4000);
      expect(w.forceAtRestN).toBe(-4000);
      // Saturated straight on at rest: no slope.
      expect(w.slopeAtRestNPerMps).toBe(0);
      expect(w.slopeNPerMps).toBe(0);
    }
    // Reversing, exactly at h(0) = +τ_b.
    const r = solve(slow(1800, { v: -0.2, om: -0.2 / R }));
    expect(r.held).toBe(true);
    expect(r.forceAtRestN).toBe(4000);
  });

  it('held in the linear range: the slope at rest is the grip μW·a, circle or not', () => {
    // v = 0.02: s_x(0) = −0.4, F(0) = −1600, h(0) = −60 − 480 = −540.
    for (const circle of [false, true]) {
      const w = solve(slow(600, { v: 0.02, om: 0.02 / R, circle }));
      expect(w.held).toBe(true);
      expect(w.forceAtRestN).toBeCloseTo(-1600, 9);
      expect(w.slopeAtRestNPerMps).toBeCloseTo(4000 * 20, 6);
      expect(w.slopeNPerMps).toBeCloseTo(4000 * 20, 6);
      // However hard the brake: held, the slope is the one at rest.
      const hard = solve(slow(50000, { v: 0.02, om: 0.02 / R, circle }));
      expect(hard.held).toBe(true);
      expect(hard.slopeNPerMps).toBeCloseTo(4000 * 20, 6);
    }
  });

  it('the drive counts in h(0) = −I/dt·ω0 + r·F(0) − τ: −1800 + 500 = −1300, held by 1500', () => {
    const w = solve(slow(1500, { drive: -500 }));
    expect(w.held).toBe(true);
    expect(w.omegaOutRadps).toBe(0);
    // And a drive forward beats a brake that would hold it without: −1800 − 500 = −2300.
    const d = solve(slow(2000, { drive: 500 }));
    expect(d.held).toBe(false);
    expect(d.omegaOutRadps).toBeCloseTo(300 / 900, 9);
  });

  it('reversing on the circle, straight on: F(0) = +μW (saturated), held', () => {
    const w = solve(slow(2000, { v: -0.2, om: -0.2 / R, circle: true }));
    expect(w.held).toBe(true);
    expect(w.forceAtRestN).toBe(4000);
    expect(w.slopeAtRestNPerMps).toBe(0);
    const f = solve(slow(2000, { circle: true }));
    expect(f.forceAtRestN).toBe(-4000);
  });

  it('held on the circle with a lateral share: the slope at rest μW·a·s_y²/|s|³', () => {
    // s_x(0) = −4, s_y = 3: |s| = 5.
    const w = solve(slow(2000, { circle: true, sy: 3 }));
    expect(w.held).toBe(true);
    expect(w.forceAtRestN).toBeCloseTo((4000 * -4) / 5, 9);
    expect(w.slopeAtRestNPerMps).toBeCloseTo((4000 * 20 * 9) / 125, 9);
    expect(w.slopeNPerMps).toBeCloseTo((4000 * 20 * 9) / 125, 9);
    // Without the circle the lateral share changes nothing there.
    const n = solve(slow(2000, { sy: 3 }));
    expect(n.forceAtRestN).toBe(-4000);
    expect(n.slopeAtRestNPerMps).toBe(0);
  });

  it('too weak to hold, forward: 900·ω − 1200 = 600 − τ_b, and mirrored', () => {
    const w = solve(slow(1500));
    expect(w.held).toBe(false);
    expect(w.omegaOutRadps).toBeCloseTo(300 / 900, 9);
    const r = solve(slow(1500, { v: -0.2, om: -0.2 / R }));
    expect(r.omegaOutRadps).toBeCloseTo(-300 / 900, 9);
    expect(r.forceN).toBe(4000);
  });

  it('a brake on a gripping wheel: the linear closed form with τ_b against the spin', () => {
    for (const sgn of [1, -1]) {
      const t: Wheel = { v: sgn * 20, om: sgn * ROLL, drive: sgn * 300, brake: 200 };
      const w = solve(t);
      const om = (sgn * 100 + I_DT * sgn * ROLL + R * 2000 * sgn * 20) / (I_DT + R * R * 2000);
      expect(w.omegaOutRadps).toBeCloseTo(om, 9);
      expect(w.forceAtRestN).toBe(-sgn * 4000);
    }
  });

  it('a brake with the circle and a lateral share: the root with the brake, on its side of 0', () => {
    for (const [v, drive, brake, sy] of [
      [20, 3000, 500, 0.6],
      [-20, -3000, 500, 0.6],
      [0.5, 0, 300, 0.8],
      [-0.5, 0, 300, 0.8],
      [2, 2500, 900, 1.2],
      [-2, -2500, 900, 1.2],
    ] as const) {
      const t: Wheel = { v, om: v / R, drive, brake, sy, circle: true, a: 2 };
      const w = solve(t);
      const om = v > 0 ? bisect(t, 0, 1e4) : bisect(t, -1e4, 0);
      expect(w.held).toBe(false);
      expect(Math.sign(w.omegaOutRadps)).toBe(Math.sign(v));
      expect(w.omegaOutRadps).toBeCloseTo(om, 9);
    }
  });

  it('a light braked wheel on the circle, its root near 0: never turned backwards', () => {
    for (const brake of [1190, 1199, 1199.9, 1199.99999]) {
      const t: Wheel = {
        v: 0.2,
        om: 0.2 / R,
        drive: 0,
        brake,
        a: 20,
        sy: 0.5,
        circle: true,
        iOverDt: 9,
      };
      const w = solve(t);
      expect(w.omegaOutRadps).toBeGreaterThanOrEqual(0);
      const mirrored = solve({ ...t, v: -0.2, om: -0.2 / R });
      expect(mirrored.omegaOutRadps).toBeLessThanOrEqual(0);
    }
  });
});

describe('solveWheelOmega: exactly on the friction circle (|s| = 1)', () => {
  // 0.6² + 0.8² rounds to exactly 1, so these wheels sit on the kink of F_x = μW·s_x/max(1, |s|).
  // There the force is μW·s_x from either side, and the solver reports the gripping side's slope
  // μW·a: the circle is the last point where the tyre grips (max(1, |s|) = 1).
  it('held at rest on the circle: F(0) = μW·s_x(0) and the slope at rest the grip μW·a', () => {
    // s_x(0) = −a·v = 0.6, s_y = 0.8; h(0) = −I/dt·ω0 + r·F(0) = 0.3·2400 = 720 ≤ τ_b.
    const w = solve({ v: -1.2, om: 0, drive: 0, brake: 5000, sy: 0.8, circle: true });
    expect(w.held).toBe(true);
    expect(w.forceAtRestN).toBeCloseTo(4000 * 0.6, 9);
    expect(w.slopeAtRestNPerMps).toBeCloseTo(4000 * 0.5, 9);
    expect(w.slopeNPerMps).toBeCloseTo(4000 * 0.5, 9);
  });

  it('the linear root landing on the circle: ω = τ/(I/dt + r²·μW·a) = 0.6, the slope the grip', () => {
    // r = 1, μW = 1, a = 1, I/dt = 1, v = 0, ω0 = 0, τ = 1.2: ω = 1.2/2 = 0.6, s_x = 0.6.
    const w = wheel({ v: 0, om: 0, drive: 1.2, a: 1, load: 1, sy: 0.8, circle: true, iOverDt: 1 });
    w.radiusM = 1;
    solveWheelOmega(w);
    expect(w.omegaOutRadps).toBeCloseTo(0.6, 12);
    expect(w.slopeNPerMps).toBeCloseTo(1, 9);
    expect(w.forceN).toBeCloseTo(0.6, 12);
    expect(w.demand).toBeCloseTo(1, 12);
  });
  it('a slip so small that s_x² underflows: the demand is still |s_x| (straight on, no square root)', () => {
    // ω0 = 1e-170 rad/s, v = 0: the gripping root ω = I/dt·ω0/(I/dt + r²·μW·a) and s_x = a·ω·r,
    // about 2e-172, whose square is 0 in doubles.
    const w = solve({ v: 0, om: 1e-170, drive: 0, circle: true });
    const om = (I_DT * 1e-170) / (I_DT + R * R * 2000);
    expect(w.omegaOutRadps / om).toBeCloseTo(1, 12);
    expect(w.demand / (0.5 * om * R)).toBeCloseTo(1, 12);
    expect(w.forceN / (2000 * om * R)).toBeCloseTo(1, 12);
  });
});
