/**
 * packages/car-physics-engine/src/physics/slip-angles.ts against its formulas worked out by
 * hand (issue 26, mutation testing; see docs/tests.md#mutation-testing).
 *
 * Each contact patch moves at (v_x − r·y, v_y + r·x) in the body frame, turned by δ at the
 * front into the wheel's heading and across it; the axles' slip angles are
 * α = atan2(v_across, max(|v_along|, floor)) (erratum 5 in the wheel's frame), or with the MF
 * tyre's relaxation α = atan(q_c + g·v_across) with q_c = σ_e·q/den, g = dt/den,
 * den = max(σ_e + dt·|v_along|, dt·floor), σ_e = σ·g′(atan q)/(B·C)/(1 + q²); the blend's dynamic share is a
 * smoothstep of the fastest patch's speed over blendSpeedMps; the lecture tyre's lateral demands
 * are C_a·α/(μ·g_k).
 */
import {
  atan as detAtan,
  atan2 as detAtan2,
} from '../../packages/car-physics-engine/src/physics/det-math';
import { describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import { MF_IO, mfSlopeRatio } from '../../packages/car-physics-engine/src/physics/magic-formula';
import {
  stagePatches,
  stageSlipAngles,
} from '../../packages/car-physics-engine/src/physics/slip-angles';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { car, start } from './helpers';

function saCar(tyre: 'lecture' | 'magicFormula' = 'lecture'): CarConfig {
  return car('corvette', {
    chassis: { cgToFrontAxleM: 1.2, cgToRearAxleM: 1.4, trackWidthM: 1.6 },
    tyres: {
      frictionCoefficient: 0.9,
      slipSpeedFloorMps: 0.5,
      corneringStiffnessFront: 5,
      corneringStiffnessRear: 6,
    },
    steering: { blendSpeedMps: 10 },
    model: { tyre },
  });
}

function moving(delta: number, vx: number, vy: number, yr: number): StepContext {
  const x = createStepContext();
  x.dt = 0.001;
  x.dynamic = true;
  x.blend = false;
  x.relax = false;
  x.vx = vx;
  x.vy = vy;
  x.yr = yr;
  x.cosD = Math.cos(delta);
  x.sinD = Math.sin(delta);
  return x;
}

describe('stagePatches', () => {
  it('each patch’s speed along and across its wheel, and the fastest patch’s squared speed', () => {
    const cfg = saCar();
    for (const yr of [0.6, -0.6]) {
      const x = moving(0.2, 12, -1.5, yr);
      stagePatches(cfg, x);
      let fastest = 0;
      for (let k = 0; k < 4; k++) {
        const cx = 12 - yr * cfg.wheelYM[k]!;
        const cy = -1.5 + yr * cfg.wheelXM[k]!;
        const c = k < 2 ? Math.cos(0.2) : 1;
        const s = k < 2 ? Math.sin(0.2) : 0;
        expect(x.groundSpeed[k]).toBeCloseTo(cx * c + cy * s, 13);
        expect(x.patchLat[k]).toBeCloseTo(cy * c - cx * s, 13);
        fastest = Math.max(fastest, cx * cx + cy * cy);
      }
      expect(x.patchSq).toBeCloseTo(fastest, 11);
    }
  });
});

describe('stageSlipAngles', () => {
  it('α = atan2(v_across, max(|v_along|, floor)) at each axle centre; demands C_a·α/(μ·g)', () => {
    const cfg = saCar();
    for (const [delta, vx, vy, yr] of [
      [0.2, 12, -1.5, 0.6],
      [-0.1, -8, 0.7, -0.3],
      [0.3, 0.2, 0.1, 0.05],
    ] as const) {
      const s = start(cfg);
      s.wheelGrip.set([0.6, 0.5, 0.8, 0.7]);
      const x = moving(delta, vx, vy, yr);
      stageSlipAngles(s, cfg, x);
      const fy = vy + yr * 1.2;
      const along = vx * Math.cos(delta) + fy * Math.sin(delta);
      const across = -vx * Math.sin(delta) + fy * Math.cos(delta);
      const dF = Math.max(Math.abs(along), 0.5);
      const dR = Math.max(Math.abs(vx), 0.5);
      const aF = Math.atan2(across, dF);
      const aR = Math.atan2(vy - yr * 1.4, dR);
      expect(x.alphaF).toBeCloseTo(aF, 14);
      expect(x.alphaR).toBeCloseTo(aR, 14);
      expect(x.frontLat).toBeCloseTo(across, 14);
      expect(x.rearLat).toBeCloseTo(vy - yr * 1.4, 14);
      expect(x.denomF).toBeCloseTo(dF, 14);
      expect(x.denomR).toBeCloseTo(dR, 14);
      expect(x.share).toBe(1);
      const grip = [0.6, 0.5, 0.8, 0.7];
      for (let k = 0; k < 4; k++) {
        const cy = k < 2 ? 5 * aF : 6 * aR;
        expect(x.lateralDemand[k]).toBeCloseTo(cy / (0.9 * grip[k]!), 12);
      }
    }
  });

  it('kinematic: no slip angles, the floors as denominators, a share of 1', () => {
    const cfg = saCar();
    const s = start(cfg);
    const x = moving(0.2, 12, -1.5, 0.6);
    x.dynamic = false;
    x.blend = true;
    stageSlipAngles(s, cfg, x);
    expect([x.alphaF, x.alphaR, x.frontLat, x.rearLat]).toEqual([0, 0, 0, 0]);
    expect([x.denomF, x.denomR, x.share]).toEqual([0.5, 0.5, 1]);
    expect([...x.lateralDemand]).toEqual([0, 0, 0, 0]);
  });

  it('the blend’s share: a smoothstep of the fastest patch’s speed over 10 m/s', () => {
    const cfg = saCar();
    for (const [patch, want] of [
      [3, 0.3 * 0.3 * (3 - 0.6)],
      [10, 1],
      [25, 1],
    ] as const) {
      const s = start(cfg);
      const x = moving(0, 1, 0, 0);
      x.blend = true;
      x.patchSq = patch * patch;
      stageSlipAngles(s, cfg, x);
      expect(x.share).toBeCloseTo(want, 14);
    }
  });

  it('with relaxation: α = atan(q_c + g·v_across) per axle, its damping written', () => {
    const cfg = saCar('magicFormula');
    const s = start(cfg);
    s.relaxedSlipTan.set([0.03, -0.02]);
    s.wheelLoadN.set([4000, 3800, 3600, 3400]);
    const x = moving(0.1, 0.4, 0.1, 0.2);
    x.relax = true;
    x.sigma = 0.4;
    x.frictionN.set([4200, 4000, 3800, 3600]);
    stageSlipAngles(s, cfg, x);
    const fy = 0.1 + 0.2 * 1.2;
    const along = 0.4 * Math.cos(0.1) + fy * Math.sin(0.1);
    const across = -0.4 * Math.sin(0.1) + fy * Math.cos(0.1);
    const lat = cfg.mfLat;
    const bcd = (fz: number) => lat.b * lat.c * fz;
    for (const [a, q, v, vAcross, fr, load] of [
      [0, 0.03, along, across, 8200, 7800],
      [1, -0.02, 0.4, 0.1 - 0.2 * 1.4, 7400, 7000],
    ] as const) {
      // The relaxing length of q = tan α′: σ·g′(α′)/(B·C)·dα′/dq (relaxation.ts).
      MF_IO.slopeAt = Math.atan(q);
      mfSlopeRatio(lat);
      const se = (0.4 * MF_IO.slopeRatio) / (1 + q * q);
      const den = Math.max(se + 0.001 * Math.abs(v), 0.001 * 0.5);
      const qc = (se * q) / den;
      const g = 0.001 / den;
      expect(x.latRelax[2 * a]).toBeCloseTo(qc, 12);
      expect(x.latRelax[2 * a + 1]).toBeCloseTo(g, 12);
      expect(a === 0 ? x.alphaF : x.alphaR).toBeCloseTo(Math.atan(qc + g * vAcross), 12);
      // The carcass damping below the floor: (1 − |v|/floor)·min(2·√(B·C·D/σ · W/g), B·C·D/floor).
      const damp =
        (1 - Math.abs(v) / 0.5) *
        Math.min(2 * Math.sqrt((bcd(fr) / 0.4) * (load / 9.81)), bcd(fr) / 0.5);
      expect(x.latRelax[4 + a]).toBeCloseTo(damp, 6);
    }
  });
});

describe('stageSlipAngles without relaxation, to the bit', () => {
  it('α is det-math’s atan2(v_across, d) itself, not atan of a relaxed slip with σ = 0', () => {
    // The relaxed slip with σ = 0 would be atan((dt/(dt·d))·v_across): the same angle in exact
    // arithmetic, not always in doubles; the cases are picked where the two differ.
    const cfg = saCar();
    let checked = 0;
    for (let i = 1; i <= 40; i++) {
      const x = moving(0.1, 3 + 0.37 * i, 0.2 + 0.05 * i, 0.1);
      stageSlipAngles(start(cfg), cfg, x);
      const relaxedF = detAtan((x.dt / (x.dt * x.denomF)) * x.frontLat);
      const relaxedR = detAtan((x.dt / (x.dt * x.denomR)) * x.rearLat);
      const aF = detAtan2(x.frontLat, x.denomF);
      const aR = detAtan2(x.rearLat, x.denomR);
      expect(x.alphaF).toBe(aF);
      expect(x.alphaR).toBe(aR);
      if (relaxedF !== aF || relaxedR !== aR) checked++;
    }
    expect(checked).toBeGreaterThan(0);
  });
});
