/**
 * packages/car-physics-engine/src/physics/state.ts on hand-built configs and states (issue 26,
 * mutation testing; see docs/tests.md#mutation-testing): the released controls, the default
 * start, the static axle loads W_f = (c/L)·W and W_r = (b/L)·W split left and right (lecture
 * eq. 7–8), copyState's copy in place (the same arrays, their values) and the kinetic energy
 * ½·m·|v|² + ½·I_z·r² (+ ½·I_w·Σω² with slipping wheels, + ½·I_e·ω_e² with an engine with
 * inertia) worked out by hand.
 */
import { describe, expect, it, vi } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  type CarState,
  DEFAULT_INITIAL,
  NO_GEAR_REQUEST,
  copyState,
  kineticEnergyJ,
  neutralControls,
  writeStaticLoads,
} from '../../packages/car-physics-engine/src/physics/state';

/** A config with only what kineticEnergyJ reads. */
function energyConfig(wheels: string, drive: string, engineInertia: number): CarConfig {
  return {
    params: {
      chassis: { massKg: 1000, yawInertiaKgM2: 2000 },
      model: { wheels, drive },
      engine: { inertiaKgM2: engineInertia },
    },
    wheelInertiaKgM2: 1.5,
  } as unknown as CarConfig;
}

/** A state with only what kineticEnergyJ reads. */
function energyState(): CarState {
  return {
    vLongMps: 3,
    vLatMps: 4,
    yawRateRadps: 0.5,
    wheelOmegaRadps: new Float64Array([1, 2, 3, 4]),
    engineOmegaRadps: 100,
  } as unknown as CarState;
}

describe('controls and the start', () => {
  it('neutralControls releases everything and asks for no gear, in a fresh object', () => {
    const c = neutralControls();
    expect(c).toEqual({ throttle: 0, brake: 0, steer: 0, handbrake: 0, gearRequest: -1000 });
    expect(NO_GEAR_REQUEST).toBe(-1000);
    expect(neutralControls()).not.toBe(c);
  });

  it('the default start: at rest at the origin heading east in first gear', () => {
    expect(DEFAULT_INITIAL).toEqual({ speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 });
  });

  it('the module loaded afresh inside the test has the same constants', async () => {
    // Module-level values are made while the module loads; under --testFiles Stryker switches a
    // mutant on only after the test files have loaded (stryker-js #6144), so load it again.
    vi.resetModules();
    const m = await import('../../packages/car-physics-engine/src/physics/state');
    expect(m.NO_GEAR_REQUEST).toBe(-1000);
    expect(m.neutralControls().gearRequest).toBe(-1000);
    expect(m.DEFAULT_INITIAL).toEqual({ speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 });
  });
});

describe('writeStaticLoads', () => {
  it('W_f = c/L·W and W_r = b/L·W, half on each wheel', () => {
    // b = 1 m, c = 3 m, L = 4 m, W = 8000 N: front 6000 N, rear 2000 N.
    const cfg = {
      params: { chassis: { cgToFrontAxleM: 1, cgToRearAxleM: 3 } },
      weightN: 8000,
      wheelbaseM: 4,
    } as unknown as CarConfig;
    const out = new Float64Array(4).fill(-1);
    writeStaticLoads(cfg, out);
    expect([...out]).toEqual([3000, 3000, 1000, 1000]);
  });
});

describe('copyState', () => {
  it("copies every scalar and every array's values into the same arrays", () => {
    const srcArr = new Float64Array([1, 2, 3, 4]);
    const src = { timeS: 2, gear: 3, wheelOmegaRadps: srcArr, extra: 7 } as unknown as CarState;
    const dstArr = new Float64Array(4);
    const dst = { timeS: 0, gear: 1, wheelOmegaRadps: dstArr } as unknown as CarState;
    copyState(dst, src);
    expect(dst.timeS).toBe(2);
    expect(dst.gear).toBe(3);
    expect((dst as unknown as { extra: number }).extra).toBe(7);
    expect(dst.wheelOmegaRadps).toBe(dstArr);
    expect([...dstArr]).toEqual([1, 2, 3, 4]);
    // The copy shares no array with the source.
    srcArr[0] = 9;
    expect(dstArr[0]).toBe(1);
  });
});

describe('kineticEnergyJ', () => {
  // ½·1000·(3² + 4²) = 12500, ½·2000·0.5² = 250, ½·1.5·(1 + 4 + 9 + 16) = 22.5,
  // ½·0.2·100² = 1000.
  it('translation and yaw only, with rolling wheels', () => {
    expect(kineticEnergyJ(energyState(), energyConfig('rolling', 'engine', 0.2))).toBeCloseTo(
      12750,
      9,
    );
  });

  it("slipping wheels add their spin's energy", () => {
    expect(kineticEnergyJ(energyState(), energyConfig('slip', 'engine', 0))).toBeCloseTo(
      12772.5,
      9,
    );
  });

  it('an engine with inertia adds ½·I_e·ω_e², only when the engine drives', () => {
    expect(kineticEnergyJ(energyState(), energyConfig('slip', 'engine', 0.2))).toBeCloseTo(
      13772.5,
      9,
    );
    expect(kineticEnergyJ(energyState(), energyConfig('slip', 'constantForce', 0.2))).toBeCloseTo(
      12772.5,
      9,
    );
  });

  it('each term is a square (signs do not matter)', () => {
    const s = energyState();
    s.vLongMps = -3;
    s.vLatMps = -4;
    s.yawRateRadps = -0.5;
    s.wheelOmegaRadps.set([-1, -2, -3, -4]);
    s.engineOmegaRadps = -100;
    expect(kineticEnergyJ(s, energyConfig('slip', 'engine', 0.2))).toBeCloseTo(13772.5, 9);
  });
});
