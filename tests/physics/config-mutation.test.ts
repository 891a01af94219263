/**
 * packages/car-physics-engine/src/physics/config.ts against the parameters it compiles (issue
 * 26, mutation testing; see docs/tests.md#mutation-testing): the wheelbase b + c, the weight m·g,
 * a wheel's spin inertia ½·m_w·r² (a disc), the contact patches at (b, ±t/2) and (−c, ±t/2), the
 * drive shares of each layout, the torque curve's columns, the gears' overall ratios
 * (−reverse, neutral 0, forward) × the final drive, and the Magic Formula curves from the tyre's
 * coefficients with their peaks where C·atan ψ = π/2. Cars are compiled inside the tests, not
 * while the file loads (Stryker's static mutants, stryker-js #6144).
 */
import { describe, expect, it } from 'vitest';
import {
  FL,
  FR,
  GRAVITY_MPS2,
  RL,
  RR,
  WHEEL_COUNT,
  WHEEL_NAMES,
  compileConfig,
  copyWheels,
} from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import {
  applyPatch,
  parseParamPatch,
} from '../../packages/car-physics-engine/src/physics/validate';

const compile = (patch: ParamPatch) =>
  compileConfig(applyPatch(presetParams('corvette'), parseParamPatch(patch)));

/** The slip of a curve's peak: ψ(x) = tan(π/(2C)), by bisection. */
function peakOf(b: number, c: number, e: number, xMax: number): number {
  const target = Math.tan(Math.PI / (2 * c));
  let lo = 0;
  let hi = xMax;
  for (let i = 0; i < 200; i++) {
    const m = 0.5 * (lo + hi);
    const psi = b * m - e * (b * m - Math.atan(b * m));
    if (psi > target) hi = m;
    else lo = m;
  }
  return 0.5 * (lo + hi);
}

describe('compileConfig', () => {
  it('the geometry and the masses', () => {
    const cfg = compile({
      chassis: { massKg: 1500, cgToFrontAxleM: 1.2, cgToRearAxleM: 1.4, trackWidthM: 1.6 },
      wheels: { radiusM: 0.3, massKg: 20 },
    });
    expect(cfg.wheelbaseM).toBeCloseTo(2.6, 14);
    expect(cfg.weightN).toBeCloseTo(1500 * 9.81, 9);
    expect(GRAVITY_MPS2).toBe(9.81);
    expect(cfg.wheelInertiaKgM2).toBeCloseTo(0.9, 14);
    expect([...cfg.wheelXM]).toEqual([1.2, 1.2, -1.4, -1.4]);
    expect([...cfg.wheelYM]).toEqual([0.8, -0.8, 0.8, -0.8]);
  });

  it('the drive shares: rear, front, and all four by the front share', () => {
    expect([...compile({ drivetrain: { layout: 'rwd' } }).driveShare]).toEqual([0, 0, 0.5, 0.5]);
    expect([...compile({ drivetrain: { layout: 'fwd' } }).driveShare]).toEqual([0.5, 0.5, 0, 0]);
    const awd = compile({ drivetrain: { layout: 'awd', frontTorqueShare: 0.3 } }).driveShare;
    expect(awd[0]).toBeCloseTo(0.15, 15);
    expect(awd[1]).toBeCloseTo(0.15, 15);
    expect(awd[2]).toBeCloseTo(0.35, 15);
    expect(awd[3]).toBeCloseTo(0.35, 15);
  });

  it('the torque curve, the gears and their overall ratios', () => {
    const cfg = compile({
      engine: {
        torqueCurve: [
          [1000, 300],
          [4000, 420],
          [6500, 380],
        ],
      },
      gearbox: { ratios: [3.2, 2.1, 1.4], reverseRatio: 2.9, differentialRatio: 3.5 },
    });
    expect([...cfg.curveRpm]).toEqual([1000, 4000, 6500]);
    expect([...cfg.curveNm]).toEqual([300, 420, 380]);
    expect([...cfg.ratios]).toEqual([3.2, 2.1, 1.4]);
    expect(cfg.gearCount).toBe(3);
    const want = [-2.9 * 3.5, 0, 3.2 * 3.5, 2.1 * 3.5, 1.4 * 3.5];
    expect(cfg.overallRatioByGear.length).toBe(5);
    want.forEach((w, i) => expect(cfg.overallRatioByGear[i]).toBeCloseTo(w, 14));
  });

  it('the Magic Formula curves from the tyre’s coefficients, the slip ranges 1 and π/2', () => {
    const cfg = compile({
      tyres: { mfLongB: 11, mfLongC: 1.65, mfLongE: 0.5, mfLatB: 9, mfLatC: 1.35, mfLatE: -0.4 },
    });
    expect([cfg.mfLong.b, cfg.mfLong.c, cfg.mfLong.e]).toEqual([11, 1.65, 0.5]);
    expect([cfg.mfLat.b, cfg.mfLat.c, cfg.mfLat.e]).toEqual([9, 1.35, -0.4]);
    expect(cfg.mfLong.peakSlip).toBeCloseTo(peakOf(11, 1.65, 0.5, 1), 7);
    expect(cfg.mfLat.peakSlip).toBeCloseTo(peakOf(9, 1.35, -0.4, Math.PI / 2), 7);
    // A curve that rises through its range peaks at the range's end: 1 and π/2.
    const flat = compile({
      tyres: { mfLongB: 1, mfLongC: 1.1, mfLongE: 1, mfLatB: 1, mfLatC: 1.1, mfLatE: 1 },
    });
    expect(flat.mfLong.peakSlip).toBeCloseTo(1, 7);
    expect(flat.mfLat.peakSlip).toBeCloseTo(Math.PI / 2, 7);
  });
});

describe('the wheels’ names and copyWheels', () => {
  it('FL, FR, RL, RR are 0…3 of four; copyWheels copies all four', () => {
    expect(WHEEL_NAMES).toEqual(['FL', 'FR', 'RL', 'RR']);
    expect([FL, FR, RL, RR, WHEEL_COUNT]).toEqual([0, 1, 2, 3, 4]);
    const dst = new Float64Array(4);
    copyWheels(dst, Float64Array.of(1, 2, 3, 4));
    expect([...dst]).toEqual([1, 2, 3, 4]);
  });
});
