/**
 * packages/car-physics-engine/src/physics/create-state.ts against a new car worked out by hand
 * from its parameters (issue 26, mutation testing; see docs/tests.md#mutation-testing): the
 * start's pose and speed, the wheels spinning at v/r, the gear truncated and clamped to −1…n,
 * the static loads W_f = c/L·m·g and W_r = b/L·m·g halved per wheel, the engine at
 * max(idle, ω·x_g·x_d·60/2π) rpm, and every other number 0. Cars are built inside the tests.
 */
import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import {
  applyPatch,
  parseParamPatch,
} from '../../packages/car-physics-engine/src/physics/validate';

const G = 9.81;
const RPM = 60 / (2 * Math.PI);

const corvette = (patch: ParamPatch = {}) =>
  compileConfig(applyPatch(presetParams('corvette'), parseParamPatch(patch)));

/** Every scalar of a new state and the arrays' lengths (state.ts CarState). */
const ZERO_SCALARS = [
  'timeS',
  'vLatMps',
  'yawRateRadps',
  'shiftHoldS',
  'accelLongMps2',
  'accelLatMps2',
  'clutchShiftS',
  'clutchSlipRpm',
  'steerAngleRad',
  'throttle',
  'brake',
  'handbrake',
  'slipAngleFrontRad',
  'slipAngleRearRad',
  'absActive',
  'tcsActive',
  'escActive',
  'driveForceN',
  'dragForceN',
  'rollingForceN',
];
const ZERO_ARRAYS = [
  'relaxedSlipRatio',
  'slipRatio',
  'tyreForceLongN',
  'tyreForceLatN',
  'gripDemand',
  'brakeTorqueNm',
  'driveTorqueNm',
];
const ALL_FIELDS = [
  ...ZERO_SCALARS,
  ...ZERO_ARRAYS,
  'xM',
  'yM',
  'headingRad',
  'vLongMps',
  'wheelOmegaRadps',
  'gear',
  'relaxedSlipTan',
  'wheelGrip',
  'engineOmegaRadps',
  'engineRpm',
  'wheelLoadN',
].sort();

describe('createState', () => {
  it('the default start: at rest at the origin in first gear, the engine at idle', () => {
    const cfg = corvette();
    const s = createState(cfg);
    const rec = s as unknown as Record<string, unknown>;
    expect(Object.keys(s).sort()).toEqual(ALL_FIELDS);
    for (const k of ZERO_SCALARS) expect(rec[k], k).toBe(0);
    for (const k of ZERO_ARRAYS) expect([...(rec[k] as Float64Array)], k).toEqual([0, 0, 0, 0]);
    expect([...s.relaxedSlipTan]).toEqual([0, 0]);
    expect(s.xM).toBe(0);
    expect(s.yM).toBe(0);
    expect(s.headingRad).toBe(0);
    expect(s.vLongMps).toBe(0);
    expect(s.gear).toBe(1);
    expect([...s.wheelOmegaRadps]).toEqual([0, 0, 0, 0]);
    expect([...s.wheelGrip]).toEqual([1, 1, 1, 1]);
    for (const k of [...ZERO_ARRAYS, 'wheelOmegaRadps', 'wheelGrip', 'wheelLoadN'])
      expect(rec[k], k).toBeInstanceOf(Float64Array);
    // Corvette: m = 1500 kg, b = 1.3 m, c = 1.35 m, idle 1000 rpm.
    const w = 1500 * G;
    const front = (w * 1.35) / 2.65 / 2;
    const rear = (w * 1.3) / 2.65 / 2;
    expect(s.wheelLoadN[0]).toBeCloseTo(front, 9);
    expect(s.wheelLoadN[1]).toBeCloseTo(front, 9);
    expect(s.wheelLoadN[2]).toBeCloseTo(rear, 9);
    expect(s.wheelLoadN[3]).toBeCloseTo(rear, 9);
    expect(s.engineRpm).toBeCloseTo(1000, 9);
    expect(s.engineOmegaRadps).toBeCloseTo(1000 / RPM, 9);
  });

  it("a start's speed, gear and pose: wheels at v/r, the engine geared to them", () => {
    const cfg = corvette();
    const s = createState(cfg, { speedMps: 20, gear: 3, xM: 5, yM: -7, headingRad: 1.2 });
    expect(s.xM).toBe(5);
    expect(s.yM).toBe(-7);
    expect(s.headingRad).toBe(1.2);
    expect(s.vLongMps).toBe(20);
    expect(s.gear).toBe(3);
    for (const w of s.wheelOmegaRadps) expect(w).toBeCloseTo(20 / 0.34, 12);
    // Third gear 1.3, final drive 3.42: 20/0.34·4.446·60/2π ≈ 2497 rpm, above idle.
    const rpm = (20 / 0.34) * 1.3 * 3.42 * RPM;
    expect(s.engineRpm).toBeCloseTo(rpm, 6);
    expect(s.engineOmegaRadps).toBeCloseTo(rpm / RPM, 9);
    expect(s.timeS).toBe(0);
    expect(s.vLatMps).toBe(0);
  });

  it('a partial start keeps the defaults for the rest', () => {
    const s = createState(corvette(), { speedMps: 5 });
    expect(s.gear).toBe(1);
    expect(s.xM).toBe(0);
    expect(s.headingRad).toBe(0);
    expect(s.vLongMps).toBe(5);
    const g = createState(corvette(), { gear: 2 });
    expect(g.vLongMps).toBe(0);
    expect(g.gear).toBe(2);
  });

  it('the gear is truncated and clamped to −1…n', () => {
    const cfg = corvette();
    const gear = (g: number) => createState(cfg, { gear: g }).gear;
    expect(gear(2.7)).toBe(2);
    expect(gear(6)).toBe(6);
    expect(gear(99)).toBe(6);
    expect(gear(0)).toBe(0);
    expect(gear(-1)).toBe(-1);
    expect(gear(-5)).toBe(-1);
    expect(gear(-1.5)).toBe(-1);
  });

  it('an engine with inertia starts at max(idle, the wheels geared up)', () => {
    const cfg = corvette({ engine: { inertiaKgM2: 0.2 } });
    const rest = createState(cfg);
    expect(rest.engineOmegaRadps).toBeCloseTo(1000 / RPM, 9);
    expect(rest.engineRpm).toBeCloseTo(1000, 9);
    const s = createState(cfg, { speedMps: 20, gear: 3 });
    const w = (20 / 0.34) * 1.3 * 3.42;
    expect(s.engineOmegaRadps).toBeCloseTo(w, 9);
    expect(s.engineRpm).toBeCloseTo(w * RPM, 6);
    expect(s.clutchSlipRpm).toBeCloseTo(0, 9);
  });

  it('each state has arrays of its own', () => {
    const cfg = corvette();
    const a = createState(cfg);
    const b = createState(cfg);
    expect(a.wheelOmegaRadps).not.toBe(b.wheelOmegaRadps);
    expect(a.wheelLoadN).not.toBe(b.wheelLoadN);
  });
});
