/**
 * The Magic Formula tyre's relaxation length: slip builds up over a rolling distance
 * (σ_e·dq/dt = v_across − |v|·q), the steady state is that of the tyre without it, and the tyre
 * works down to rest: a parked car stays still, and a stopping car rocks back by no more than
 * its carcass deflects and then stands still.
 */
import { describe, expect, it } from 'vitest';
import { mfShape } from '../../packages/car-physics-engine/src/physics/magic-formula';
import { car, controls, drive, held, start } from './helpers';

const L = 2.65;

const relaxed = (sigma: number, lateral: 'dynamic' | 'blend' = 'dynamic') =>
  car('corvette', {
    model: { tyre: 'magicFormula', lateral },
    tyres: { relaxationLengthM: sigma },
  });

describe('relaxation length', () => {
  it('builds the rear slip over a rolling distance: σ_e·dq/dt = v_across − v·q', () => {
    const sigma = 0.4;
    const cfg = relaxed(sigma);
    const t = cfg.params.tyres;
    const s = held(start(cfg, { speedMps: 15, gear: 0 }), 15);
    const dt = 0.001;
    // The carcass's relaxation length at slip q = tan α': σ·g'(α')/(B·C·(1 + q²)), g the
    // normalised curve, differentiated numerically here.
    const g = (x: number) => mfShape(t.mfLatB, t.mfLatC, t.mfLatE, x);
    const sigmaAt = (q: number) => {
      const a = Math.atan(Math.abs(q));
      const slope = (g(a + 1e-6) - g(a - 1e-6)) / 2e-6;
      return (sigma * Math.max(0, slope)) / (t.mfLatB * t.mfLatC * (1 + q * q));
    };
    let worst = 0;
    let scale = 0;
    let minRatio = 1;
    for (let i = 0; i < 3000; i++) {
      const q = s.relaxedSlipTan[1]!;
      const v = s.vLongMps; // the rolling speed the step freezes
      drive(s, cfg, controls({ steer: 0.1 * Math.sin(i * 0.004) }), dt, dt);
      const q1 = s.relaxedSlipTan[1]!;
      // The rear axle's velocity across the wheels at the end of the step (before the step's
      // last turn of the body frame, which moves it by r·Δr·dt², negligible here).
      const across = s.vLatMps - cfg.params.chassis.cgToRearAxleM * s.yawRateRadps;
      const se = sigmaAt(q);
      minRatio = Math.min(minRatio, se / sigma);
      // Backward Euler of the lag.
      const lhs = (se * (q1 - q)) / dt;
      const rhs = across - v * q1;
      worst = Math.max(worst, Math.abs(lhs - rhs));
      scale = Math.max(scale, Math.abs(rhs));
    }
    expect(scale).toBeGreaterThan(0.01);
    expect(worst / scale).toBeLessThan(1e-3);
    // Slips large enough that σ_e is not just σ: the test sees the carcass nonlinearity.
    expect(minRatio).toBeLessThan(0.95);
  });

  it('leaves the steady state as it is and changes only the transient', () => {
    const v = 20;
    const run = (sigma: number) => {
      const cfg = relaxed(sigma);
      const s = held(start(cfg, { speedMps: v, gear: 0 }), v);
      const rs: number[] = [];
      drive(s, cfg, controls({ steer: 0.02 }), 3, 0.001, (st) => void rs.push(st.yawRateRadps));
      return rs;
    };
    const off = run(0);
    const on = run(0.5);
    const final = off[off.length - 1]!;
    expect(Math.abs(on[on.length - 1]! / final - 1)).toBeLessThan(1e-5);
    // The lag lasts about σ/v = 25 ms and is felt: the yaw rates part by > 1 % of r_ss early on.
    const early = Math.max(...off.slice(0, 200).map((r, i) => Math.abs(r - on[i]!)));
    expect(early).toBeGreaterThan(0.01 * final);
    // The steady yaw rate is a bicycle model's, not the kinematic one (the car responds).
    expect(final).toBeLessThan((v * Math.sin(0.02 * 0.6)) / L);
  });

  it('keeps a parked car exactly still', () => {
    const cfg = relaxed(0.3, 'blend');
    const s = start(cfg);
    drive(s, cfg, controls({ steer: 1 }), 60);
    expect([s.xM, s.yM, s.headingRad, s.vLongMps, s.vLatMps]).toEqual([0, 0, 0, 0, 0]);
  });

  for (const brake of [1, 0.2]) {
    it(`stops and stands still, rocking back less than the carcass deflects (brake ${brake})`, () => {
      const sigma = 0.3;
      const cfg = relaxed(sigma, 'blend');
      const t = cfg.params.tyres;
      const s = start(cfg, { speedMps: 15, gear: 0 });
      let stopX = NaN;
      let stopT = NaN;
      let back = 0;
      drive(s, cfg, controls({ brake }), 12, 0.001, (st) => {
        if (Number.isNaN(stopX) && st.vLongMps <= 1e-3) {
          stopX = st.xM;
          stopT = st.timeS;
        }
        if (!Number.isNaN(stopX)) back = Math.max(back, Math.abs(st.xM - stopX));
      });
      // The carcass deflects at most D/k = σ/(B·C) (force at its peak over its stiffness).
      expect(back).toBeLessThan(sigma / (t.mfLongB * t.mfLongC));
      expect(stopT).toBeLessThan(11);
      expect(s.vLongMps).toBe(0);
      expect(s.vLatMps).toBe(0);
    });
  }
});
