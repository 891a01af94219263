/**
 * The lab's theory (src/lab/theory.ts; issue 26, mutation testing) in closed form, from the
 * preset's numbers by hand: static axle loads, the axles' cornering stiffness (lecture tyre
 * C_a·W, Magic Formula 2·B·C·μ(F_z)·F_z per axle), the bicycle model's understeer gradient,
 * yaw-rate gain and steer, road loads, the coast-down's equivalent mass, the brakes' capacity,
 * the top speed (the quadratic's root for a constant force; a brute-force scan of every gear
 * for the engine), and the bicycle model's steer response against the closed-form steady state
 * and an independent, finer integration.
 */
import { describe, expect, it } from 'vitest';
import { GRAVITY_MPS2 } from '../../packages/car-physics-engine/src/physics/config';
import { RADPS_TO_RPM, engineTorqueNm } from '../../packages/car-physics-engine/src/physics/engine';
import {
  DEG,
  axleCorneringStiffnessNPerRad,
  bicycleSteerResponse,
  brakeCapacityG,
  equivalentMassKg,
  roadLoadCoefficients,
  staticAxleLoadsN,
  steerForLateralRad,
  theoreticalTopSpeed,
  understeerGradientDegPerG,
  understeerGradientRadPerMps2,
  yawRateGainPerS,
} from '../../src/lab/theory';
import { cfgOf, labSetup } from './helpers';

const g = GRAVITY_MPS2;
const rel = (a: number, b: number) => Math.abs(a - b) / Math.abs(b);

// The hatchback: 940 kg, b = 0.94 m, c = 1.46 m (L = 2.4 m), lecture tyre C_a 16 / 19 per
// radian, wheels 25 kg of radius 0.28 m, brakes 3000 N·m, C_drag 0.49, C_rr 3.7.
const hatch = () => cfgOf(labSetup('hatchback'));

describe('the bicycle model’s numbers', () => {
  it('static axle loads W·c/L and W·b/L', () => {
    const w = staticAxleLoadsN(hatch());
    expect(w.front).toBeCloseTo((940 * g * 1.46) / 2.4, 9);
    expect(w.rear).toBeCloseTo((940 * g * 0.94) / 2.4, 9);
  });

  it('lecture tyre: C = C_a·W per axle, so K = (1/C_af − 1/C_ar)/g', () => {
    const c = axleCorneringStiffnessNPerRad(hatch());
    expect(c.front).toBeCloseTo((16 * 940 * g * 1.46) / 2.4, 6);
    expect(c.rear).toBeCloseTo((19 * 940 * g * 0.94) / 2.4, 6);
    const k = (1 / 16 - 1 / 19) / g;
    expect(understeerGradientRadPerMps2(hatch())).toBeCloseTo(k, 12);
    expect(understeerGradientDegPerG(hatch())).toBeCloseTo((1 / 16 - 1 / 19) * (180 / Math.PI), 10);
    expect(DEG).toBe(180 / Math.PI);
  });

  it('an oversteering car has a negative gradient', () => {
    const cfg = cfgOf(
      labSetup('hatchback', { tyres: { corneringStiffnessFront: 20, corneringStiffnessRear: 10 } }),
    );
    expect(understeerGradientRadPerMps2(cfg)).toBeCloseTo((1 / 20 - 1 / 10) / g, 12);
  });

  it('Magic Formula tyre: 2·B·C·μ(F_z)·F_z per axle at the wheel’s static load', () => {
    const mf = (patch: Record<string, number>) =>
      cfgOf(labSetup('hatchback', { model: { tyre: 'magicFormula' }, tyres: patch }));
    // No load sensitivity: μ is 0.9 at any load.
    const flat = axleCorneringStiffnessNPerRad(mf({ loadSensitivity: 0 }));
    const wf = (940 * g * 1.46) / 2.4;
    const wr = (940 * g * 0.94) / 2.4;
    expect(flat.front).toBeCloseTo(2 * 20 * 1.3 * 0.9 * (wf / 2), 6);
    expect(flat.rear).toBeCloseTo(2 * 20 * 1.3 * 0.9 * (wr / 2), 6);
    // μ(F_z) = μ·(1 − k·(F_z − F_n)/F_n), F_z the wheel's load (half the axle's).
    const mu = (fz: number) => 0.9 * (1 - (0.1 * (fz - 4000)) / 4000);
    const sens = axleCorneringStiffnessNPerRad(mf({ loadSensitivity: 0.1 }));
    expect(sens.front).toBeCloseTo(2 * 20 * 1.3 * mu(wf / 2) * (wf / 2), 6);
    expect(sens.rear).toBeCloseTo(2 * 20 * 1.3 * mu(wr / 2) * (wr / 2), 6);
  });

  it('yaw-rate gain v/(L + K·v²) and steer a·(L/v² + K)', () => {
    const k = (1 / 16 - 1 / 19) / g;
    for (const v of [5, 22.2, 40]) {
      expect(yawRateGainPerS(hatch(), v)).toBeCloseTo(v / (2.4 + k * v * v), 12);
      expect(steerForLateralRad(hatch(), v, 4)).toBeCloseTo(4 * (2.4 / (v * v) + k), 12);
    }
  });
});

describe('road loads, mass and brakes', () => {
  it('road loads A = 0, B = C_rr, C = C_drag, each 0 when its switch is off', () => {
    expect(roadLoadCoefficients(hatch())).toEqual({ a: 0, b: 3.7, c: 0.49 });
    const off = (m: Record<string, boolean>) =>
      roadLoadCoefficients(cfgOf(labSetup('hatchback', { model: m })));
    expect(off({ drag: false })).toEqual({ a: 0, b: 3.7, c: 0 });
    expect(off({ rollingResistance: false })).toEqual({ a: 0, b: 0, c: 0.49 });
  });

  it('the equivalent mass adds I_w/r² per wheel in the slip model only', () => {
    // I_w = m_w·r²/2, so 4·I_w/r² = 2·m_w = 50 kg.
    expect(equivalentMassKg(hatch())).toBeCloseTo(990, 9);
    expect(equivalentMassKg(cfgOf(labSetup('hatchback', { model: { wheels: 'rolling' } })))).toBe(
      940,
    );
  });

  it('the brakes’ capacity: torque/(r·m·g), or the constant force over m·g', () => {
    expect(brakeCapacityG(hatch())).toBeCloseTo(3000 / 0.28 / (940 * g), 12);
    const cf = cfgOf(labSetup('hatchback', { model: { brakes: 'constantForce' } }));
    expect(brakeCapacityG(cf)).toBeCloseTo(6300 / (940 * g), 12);
  });
});

describe('theoreticalTopSpeed', () => {
  it('a constant force F meets B·v + C·v² at the quadratic’s positive root', () => {
    const setup = (patch = {}) => cfgOf(labSetup('lecture-basic', patch));
    const p = labSetup('lecture-basic').params;
    const f = p.engine.constantForceN;
    const b = p.aero.rollingResistance;
    const c = p.aero.dragCoefficient;
    const top = theoreticalTopSpeed(setup());
    expect(top.gear).toBe(1);
    expect(top.speedMps).toBeCloseTo((-b + Math.sqrt(b * b + 4 * c * f)) / (2 * c), 9);
    expect(b * top.speedMps + c * top.speedMps ** 2).toBeCloseTo(f, 6);
    // Without drag: F/B; with no road load at all: no limit.
    expect(theoreticalTopSpeed(setup({ model: { drag: false } })).speedMps).toBeCloseTo(f / b, 9);
    expect(
      theoreticalTopSpeed(setup({ model: { drag: false, rollingResistance: false } })).speedMps,
    ).toBe(Number.POSITIVE_INFINITY);
    // No force and no load: no limit either (not 0/0).
    expect(
      theoreticalTopSpeed(
        setup({ engine: { constantForceN: 0 }, model: { drag: false, rollingResistance: false } }),
      ).speedMps,
    ).toBe(Number.POSITIVE_INFINITY);
  });

  it.each([
    ['corvette', {}],
    ['hatchback', {}],
    // So much drag that the best gear is the second.
    ['hatchback', { aero: { dragCoefficient: 5 } }],
  ] as const)(
    'an engine: the best gear’s highest speed where the drive force still meets the load (%s %o)',
    (preset, patch) => {
      const cfg = cfgOf(labSetup(preset, patch));
      const p = cfg.params;
      const r = p.wheels.radiusM;
      const { b, c } = roadLoadCoefficients(cfg);
      // A brute-force scan of every gear, 20 000 speeds up to its redline speed.
      let best = 0;
      let bestGear = 1;
      let step = 0;
      for (let gear = 1; gear <= cfg.gearCount; gear++) {
        const ratio = cfg.overallRatioByGear[gear + 1]!;
        const vMax = ((p.engine.redlineRpm / RADPS_TO_RPM) * r) / ratio;
        for (let i = 20000; i >= 1; i--) {
          const v = (vMax * i) / 20000;
          const force =
            (engineTorqueNm(cfg, (v / r) * ratio * RADPS_TO_RPM, 1) *
              ratio *
              p.gearbox.efficiency) /
            r;
          if (force >= b * v + c * v * v) {
            if (v > best) {
              best = v;
              bestGear = gear;
              step = vMax / 20000;
            }
            break;
          }
        }
      }
      const top = theoreticalTopSpeed(cfg);
      expect(top.gear).toBe(bestGear);
      expect(top.speedMps).toBeGreaterThanOrEqual(best - 1e-9);
      expect(top.speedMps).toBeLessThanOrEqual(best + step);
    },
  );
});

describe('bicycleSteerResponse', () => {
  /** The same linear model integrated independently: explicit midpoint at dt/50. */
  function reference(v: number, delta: number, rampS: number, durationS: number, dt: number) {
    const p = labSetup('hatchback').params;
    const cs = axleCorneringStiffnessNPerRad(hatch());
    const { massKg: m, yawInertiaKgM2: iz, cgToFrontAxleM: b, cgToRearAxleM: c } = p.chassis;
    const steer = (t: number) => Math.min(1, t / rampS) * delta;
    const d = (t: number, beta: number, r: number): [number, number] => {
      const ff = cs.front * (steer(t) - beta - (b * r) / v);
      const fr = cs.rear * ((c * r) / v - beta);
      return [(ff + fr) / (m * v) - r, (b * ff - c * fr) / iz];
    };
    const out = [0];
    let beta = 0;
    let r = 0;
    const h = dt / 50;
    for (let i = 0; i < Math.round(durationS / dt); i++) {
      for (let j = 0; j < 50; j++) {
        const t = i * dt + j * h;
        const [kb, kr] = d(t, beta, r);
        const [mb, mr] = d(t + h / 2, beta + (h / 2) * kb, r + (h / 2) * kr);
        beta += h * mb;
        r += h * mr;
      }
      out.push(r);
    }
    return out;
  }

  it('settles on the steady gain v/(L + K·v²)·δ', () => {
    const v = 22;
    const out = bicycleSteerResponse(hatch(), v, 0.02, 0.1, 5, 0.01);
    expect(out).toHaveLength(501);
    expect(out[0]).toBe(0);
    const k = (1 / 16 - 1 / 19) / g;
    expect(rel(out[500]!, (0.02 * v) / (2.4 + k * v * v))).toBeLessThan(1e-6);
  });

  it('follows the transient of a finer integration of the same equations', () => {
    const ours = bicycleSteerResponse(hatch(), 25, 0.03, 0.25, 1.5, 0.01);
    const ref = reference(25, 0.03, 0.25, 1.5, 0.01);
    expect(ours).toHaveLength(ref.length);
    const peak = Math.max(...ref.map(Math.abs));
    for (let i = 0; i < ref.length; i++) {
      expect(Math.abs(ours[i]! - ref[i]!)).toBeLessThan(1e-6 * peak);
    }
    // Still ramping at 0.1 s: well under the steady value.
    expect(ours[10]!).toBeLessThan(0.5 * ours[150]!);
  });
});
