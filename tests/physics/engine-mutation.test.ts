/**
 * packages/car-physics-engine/src/physics/engine.ts and torques.ts against hand-computed
 * torques (issue 26, mutation testing; see docs/tests.md#mutation-testing).
 *
 * A test engine in round numbers: the curve (1000, 300), (3000, 400), (5000, 350),
 * (6000, 300) N·m, idle 1000 rpm, redline 6000 (the limiter's band 5900…6000), engine braking
 * 50 N·m; so, from the module's equation,
 *   τ = u·τ_max(max(idle, rpm))·limiter − (1 − u)·τ_eb·clamp((rpm − idle)/(redline − idle), 0, 1),
 *   limiter = clamp((redline − max(idle, rpm))/100, 0, 1),
 * and its slope ∂τ/∂rpm taken on the segment the rpm is in. Stage 3 (torques.ts): the wheels'
 * drive τ·x_g·x_d·η shared by driveShare, the lecture's constant force u·F·r, and the brakes
 * split by the front bias with the handbrake on the rear.
 */
import { describe, expect, it, vi } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  LIMITER_BAND_RPM,
  RADPS_TO_RPM,
  createEngineEval,
  curveTorqueNm,
  engineTorqueNm,
  evalEngineTorque,
  evalEngineTorqueSlope,
  overallRatio,
} from '../../packages/car-physics-engine/src/physics/engine';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import { createStepContext } from '../../packages/car-physics-engine/src/physics/step-context';
import { stageTorques } from '../../packages/car-physics-engine/src/physics/torques';
import { car, segmentedEngine, start } from './helpers';

function engineCar(patch: ParamPatch = {}): CarConfig {
  return car('corvette', {
    ...patch,
    engine: { ...segmentedEngine(0), ...patch.engine },
  });
}

function slope(cfg: CarConfig, rpm: number, u: number): [number, number] {
  const io = createEngineEval();
  io.coupledRpm = rpm;
  io.throttle = u;
  evalEngineTorqueSlope(cfg, io);
  return [io.torqueNm, io.slopeNmPerRpm];
}

describe('engine.ts: constants', () => {
  it('rad/s → rpm is 60/(2π); the limiter’s band 100 rpm', () => {
    expect(RADPS_TO_RPM * 2 * Math.PI).toBeCloseTo(60, 12);
    expect(LIMITER_BAND_RPM).toBe(100);
  });
});

describe('curveTorqueNm: the curve, linear between points, held beyond its ends', () => {
  it('at, between and beyond the points', () => {
    const cfg = engineCar();
    for (const [rpm, nm] of [
      [0, 300],
      [1000, 300],
      [2000, 350],
      [3000, 400],
      [3500, 387.5],
      [4999, 350.025],
      [5000, 350],
      [5500, 325],
      [6000, 300],
      [9000, 300],
    ] as const) {
      expect(curveTorqueNm(cfg, rpm), `${rpm} rpm`).toBeCloseTo(nm, 9);
    }
  });

  it('a curve of many points: the bisection finds every segment', () => {
    // 13 points on τ = 100 + rpm/10: linear everywhere between 500 and 6500.
    const pts: [number, number][] = [];
    for (let i = 0; i < 13; i++) pts.push([500 + 500 * i, 150 + 50 * i]);
    const cfg = engineCar({ engine: { torqueCurve: pts } });
    for (let rpm = 520; rpm < 6500; rpm += 237) {
      expect(curveTorqueNm(cfg, rpm), `${rpm} rpm`).toBeCloseTo(100 + rpm / 10, 9);
    }
    // Two points only.
    const two = engineCar({
      engine: {
        torqueCurve: [
          [2000, 100],
          [4000, 300],
        ],
      },
    });
    expect(curveTorqueNm(two, 3000)).toBeCloseTo(200, 12);
    expect(curveTorqueNm(two, 1000)).toBe(100);
    expect(curveTorqueNm(two, 5000)).toBe(300);
  });
});

describe('engineTorqueNm: throttle, limiter and engine braking', () => {
  it('full throttle follows the curve above idle, the idle torque below it', () => {
    const cfg = engineCar();
    expect(engineTorqueNm(cfg, 2000, 1)).toBeCloseTo(350, 9);
    expect(engineTorqueNm(cfg, 500, 1)).toBeCloseTo(300, 9);
    expect(engineTorqueNm(cfg, -3000, 1)).toBeCloseTo(300, 9);
  });

  it('the limiter: full torque to 5900 rpm, falling linearly to 0 at 6000 and beyond', () => {
    const cfg = engineCar();
    // τ_max(5900) = 350 − 50·0.9 = 305.
    expect(engineTorqueNm(cfg, 5900, 1)).toBeCloseTo(305, 9);
    // τ_max(5950) = 302.5, × 0.5.
    expect(engineTorqueNm(cfg, 5950, 1)).toBeCloseTo(151.25, 9);
    expect(engineTorqueNm(cfg, 6000, 1)).toBe(0);
    expect(engineTorqueNm(cfg, 7000, 1)).toBe(0);
  });

  it('engine braking with the throttle off: −50·(rpm − idle)/(redline − idle), 0 below idle', () => {
    const cfg = engineCar();
    expect(engineTorqueNm(cfg, 3500, 0)).toBeCloseTo(-25, 9);
    expect(engineTorqueNm(cfg, 1000, 0)).toBeCloseTo(0, 12);
    expect(engineTorqueNm(cfg, 500, 0)).toBeCloseTo(0, 12);
    expect(engineTorqueNm(cfg, 6000, 0)).toBeCloseTo(-50, 9);
    expect(engineTorqueNm(cfg, 8000, 0)).toBeCloseTo(-50, 9);
  });

  it('part throttle blends the two: u·τ_max − (1 − u)·braking', () => {
    const cfg = engineCar();
    // 3500 rpm: τ_max 387.5, braking 25: 0.4·387.5 − 0.6·25 = 140.
    expect(engineTorqueNm(cfg, 3500, 0.4)).toBeCloseTo(140, 9);
    // 5950 rpm, u = 0.5: 0.5·302.5·0.5 − 0.5·50·0.99 = 75.625 − 24.75.
    expect(engineTorqueNm(cfg, 5950, 0.5)).toBeCloseTo(75.625 - 24.75, 9);
  });
});

describe('evalEngineTorqueSlope: ∂τ/∂rpm on the segment', () => {
  it('on the curve between points: u·Δτ/Δrpm − (1 − u)·τ_eb/(redline − idle)', () => {
    const cfg = engineCar();
    let [t, d] = slope(cfg, 2000, 1);
    expect(t).toBeCloseTo(350, 9);
    expect(d).toBeCloseTo(0.05, 12);
    [, d] = slope(cfg, 4000, 1);
    expect(d).toBeCloseTo(-0.025, 12);
    [t, d] = slope(cfg, 4000, 0);
    expect(t).toBeCloseTo(-30, 9);
    expect(d).toBeCloseTo(-0.01, 12);
    [, d] = slope(cfg, 2000, 0.4);
    expect(d).toBeCloseTo(0.4 * 0.05 - 0.6 * 0.01, 12);
  });

  it('in the limiter’s band: τ_max′·limiter + τ_max·(−1/100)', () => {
    const cfg = engineCar();
    // 5950: τ_max 302.5, τ_max′ −0.05, limiter 0.5: −0.025 − 3.025.
    const [, d] = slope(cfg, 5950, 1);
    expect(d).toBeCloseTo(-0.025 - 3.025, 9);
  });

  it('beyond the redline and below idle the curve and limiter are flat', () => {
    const cfg = engineCar();
    // Past the redline the limiter is 0 (no slope), braking held (no slope).
    let [t, d] = slope(cfg, 6500, 1);
    expect(t).toBe(0);
    expect(d).toBe(0);
    [t, d] = slope(cfg, 6500, 0);
    expect(t).toBeCloseTo(-50, 9);
    expect(d).toBe(0);
    // Below idle: the curve is held at idle, braking 0.
    [t, d] = slope(cfg, 800, 1);
    expect(t).toBeCloseTo(300, 9);
    expect(d).toBe(0);
    [, d] = slope(cfg, 800, 0);
    expect(d).toBe(0);
    // Just above idle the curve's slope counts (0.05), and braking's.
    [, d] = slope(cfg, 1001, 1);
    expect(d).toBeCloseTo(0.05, 12);
    [, d] = slope(cfg, 1001, 0);
    expect(d).toBeCloseTo(-0.01, 12);
  });

  it('a limiter band that starts below idle: the curve held, the limiter still falls', () => {
    // Redline 1050: the band (950…1050) covers idle. At 900 rpm the rpm is held at idle
    // (1000), limiter 0.5, but its slope does not act below idle.
    const cfg = engineCar({ engine: { redlineRpm: 1050 } });
    let [t, d] = slope(cfg, 900, 1);
    expect(t).toBeCloseTo(150, 9);
    expect(d).toBe(0);
    // At 1020: limiter 0.3, slope −300/100 + 0.05·0.3.
    [t, d] = slope(cfg, 1020, 1);
    expect(t).toBeCloseTo(301 * 0.3, 9);
    expect(d).toBeCloseTo(-3.01 + 0.015, 9);
  });

  it('at a point of the curve, the slope of the segment it begins (xs[i] ≤ rpm < xs[i+1])', () => {
    const cfg = engineCar();
    expect(slope(cfg, 3000, 1)[1]).toBeCloseTo(-0.025, 12);
    expect(slope(cfg, 5000, 1)[1]).toBeCloseTo(-0.05, 12);
  });

  it('below idle the torque is held at idle’s, so its slope is 0 on a curve that starts lower', () => {
    // The curve from 500 rpm: τ_max′ = 0.08 there, but the engine reads it at idle.
    const cfg = engineCar({
      engine: {
        torqueCurve: [
          [500, 200],
          [3000, 400],
        ],
      },
    });
    const [t, d] = slope(cfg, 800, 1);
    expect(t).toBeCloseTo(240, 9);
    expect(d).toBe(0);
    expect(engineTorqueNm(cfg, 700, 1)).toBeCloseTo(engineTorqueNm(cfg, 900, 1), 12);
    // Above idle it is the segment's.
    expect(slope(cfg, 1200, 1)[1]).toBeCloseTo(0.08, 12);
  });

  it('the slope agrees with a central difference of the torque', () => {
    const cfg = engineCar();
    for (const u of [0, 0.3, 1]) {
      for (const rpm of [1500, 2500, 3700, 4400, 5300, 5920, 5980]) {
        const h = 0.01;
        const num = (engineTorqueNm(cfg, rpm + h, u) - engineTorqueNm(cfg, rpm - h, u)) / (2 * h);
        expect(slope(cfg, rpm, u)[1], `${rpm} rpm, u ${u}`).toBeCloseTo(num, 6);
      }
    }
  });

  it('evalEngineTorque alone writes the torque and leaves the slope', () => {
    const cfg = engineCar();
    const io = createEngineEval();
    io.coupledRpm = 3500;
    io.throttle = 0.4;
    io.slopeNmPerRpm = 7;
    evalEngineTorque(cfg, io);
    expect(io.torqueNm).toBeCloseTo(140, 9);
    expect(io.slopeNmPerRpm).toBe(7);
  });
});

describe('overallRatio', () => {
  it('x_g·x_d signed: reverse negative, neutral 0, beyond the gears 0', () => {
    const cfg = engineCar({ gearbox: { ratios: [3, 2], differentialRatio: 4, reverseRatio: 2.5 } });
    expect(overallRatio(cfg, -1)).toBe(-10);
    expect(overallRatio(cfg, 0)).toBe(0);
    expect(overallRatio(cfg, 1)).toBe(12);
    expect(overallRatio(cfg, 2)).toBe(8);
    expect(overallRatio(cfg, 3)).toBe(0);
  });
});

describe('stageTorques: the drive and the brakes (lecture engine, torques.ts)', () => {
  const torqueCar = (patch: ParamPatch = {}) =>
    engineCar({
      ...patch,
      wheels: { radiusM: 0.3, massKg: 20 },
      gearbox: { ratios: [3, 2], differentialRatio: 4, reverseRatio: 2.5, efficiency: 0.8 },
      brakes: { maxTorqueNm: 4000, frontBias: 0.6, handbrakeTorqueNm: 1000, constantForceN: 9000 },
      drivetrain: { layout: 'rwd', ...patch.drivetrain },
      model: { wheels: 'slip', ...patch.model },
    });

  function run(
    cfg: CarConfig,
    gear: number,
    spin: number,
    c: { throttle?: number; brake?: number; handbrake?: number },
  ) {
    const s = start(cfg);
    s.gear = gear;
    s.wheelOmegaRadps.fill(spin);
    const x = createStepContext();
    x.spinning = false;
    x.throttle = c.throttle ?? 0;
    x.brake = c.brake ?? 0;
    x.handbrake = c.handbrake ?? 0;
    x.wheelInertia.fill(99);
    x.clutchOn = true;
    x.bodyBrakeN = 123;
    stageTorques(s, cfg, x);
    return x;
  }

  it('first gear, full throttle at 2000/12 rpm per rad/s: τ_e·12·0.8 shared by the rear wheels', () => {
    const cfg = torqueCar();
    // 2000 rpm at the crank: ω = 2000/(12·RPM).
    const x = run(cfg, 1, 2000 / (12 * RADPS_TO_RPM), { throttle: 1 });
    expect(x.wheelTorque).toBeCloseTo(350 * 12 * 0.8, 6);
    expect([...x.driveNm].map((v) => +v.toFixed(6))).toEqual([0, 0, 1680, 1680]);
    expect(x.engine.coupledRpm).toBeCloseTo(2000, 9);
    // The solve's inertias are the wheel's own, and no clutch without a spinning engine.
    expect([...x.wheelInertia]).toEqual(Array(4).fill(cfg.wheelInertiaKgM2));
    expect(x.clutchOn).toBe(false);
  });

  it('engine braking through the gears; reverse gives a negative drive', () => {
    const cfg = torqueCar();
    let x = run(cfg, 2, 3500 / (8 * RADPS_TO_RPM), { throttle: 0 });
    expect(x.wheelTorque).toBeCloseTo(-25 * 8 * 0.8, 6);
    // Reverse, backwards at 2000 rpm: (−ω)·(−10) → 2000 rpm, τ = 350·(−10)·0.8.
    x = run(cfg, -1, -2000 / (10 * RADPS_TO_RPM), { throttle: 1 });
    expect(x.wheelTorque).toBeCloseTo(-2800, 6);
    expect(x.driveNm[2]).toBeCloseTo(-1400, 6);
  });

  it('neutral: no drive at any throttle', () => {
    const cfg = torqueCar();
    const x = run(cfg, 0, 50, { throttle: 1 });
    expect(x.wheelTorque).toBe(0);
    expect([...x.driveNm]).toEqual([0, 0, 0, 0]);
  });

  it('awd shares: 0.3 to the front', () => {
    const cfg = torqueCar({ drivetrain: { layout: 'awd', frontTorqueShare: 0.3 } });
    const x = run(cfg, 1, 2000 / (12 * RADPS_TO_RPM), { throttle: 1 });
    const t = 350 * 12 * 0.8;
    const want = [0.15 * t, 0.15 * t, 0.35 * t, 0.35 * t];
    for (let k = 0; k < 4; k++) expect(x.driveNm[k]).toBeCloseTo(want[k]!, 6);
  });

  it('the engine rpm reads the driven wheels only', () => {
    const cfg = torqueCar();
    const s = start(cfg);
    s.gear = 1;
    s.wheelOmegaRadps.set([500, 500, 2000 / (12 * RADPS_TO_RPM), 2000 / (12 * RADPS_TO_RPM)]);
    const x = createStepContext();
    x.throttle = 1;
    stageTorques(s, cfg, x);
    expect(x.engine.coupledRpm).toBeCloseTo(2000, 9);
  });

  it('the constant-force drive: u·F·r with the gear’s direction', () => {
    const cfg = torqueCar({ model: { drive: 'constantForce' }, engine: { constantForceN: 5000 } });
    let x = run(cfg, 1, 10, { throttle: 0.5 });
    expect(x.wheelTorque).toBeCloseTo(0.5 * 5000 * 0.3, 9);
    expect(x.driveNm[3]).toBeCloseTo(375, 9);
    x = run(cfg, -1, 10, { throttle: 0.5 });
    expect(x.wheelTorque).toBeCloseTo(-750, 9);
    x = run(cfg, 0, 10, { throttle: 0.5 });
    expect(x.wheelTorque).toBe(0);
  });

  it('brake torques: ½·b·T·bias front, ½·b·T·(1 − bias) rear, plus ½·h·T_h on the rear', () => {
    const cfg = torqueCar();
    let x = run(cfg, 1, 10, { brake: 0.5 });
    expect([...x.brakeNm].map((v) => +v.toFixed(9))).toEqual([600, 600, 400, 400]);
    expect(x.bodyBrakeN).toBe(0);
    x = run(cfg, 1, 10, { brake: 0.5, handbrake: 0.4 });
    expect([...x.brakeNm].map((v) => +v.toFixed(9))).toEqual([600, 600, 600, 600]);
    x = run(cfg, 1, 10, { handbrake: 1 });
    expect([...x.brakeNm].map((v) => +v.toFixed(9))).toEqual([0, 0, 500, 500]);
  });

  it('constant-force brakes: a body force b·F, only the handbrake on the wheels', () => {
    const cfg = torqueCar({ model: { brakes: 'constantForce' } });
    const x = run(cfg, 1, 10, { brake: 0.5, handbrake: 1 });
    expect(x.bodyBrakeN).toBeCloseTo(4500, 9);
    expect([...x.brakeNm].map((v) => +v.toFixed(9))).toEqual([0, 0, 500, 500]);
  });

  it('a spinning engine drives through the clutch instead (its drive, clutchOn)', () => {
    const cfg = torqueCar({ engine: { inertiaKgM2: 0.2 } });
    const s = start(cfg);
    s.gear = 1;
    s.engineOmegaRadps = 2000 / RADPS_TO_RPM;
    s.wheelOmegaRadps.fill(0);
    const x = createStepContext();
    x.spinning = true;
    x.throttle = 1;
    stageTorques(s, cfg, x);
    expect(x.clutchOn).toBe(true);
    // The locked try: share·η·G·τ_e(ω_e) = 0.5·0.8·12·350 per rear wheel.
    expect(x.driveNm[2]).toBeCloseTo(1680, 6);
  });
});

describe('evalEngineTorqueSlope at the kinks: where a held (flat) part begins, its slope 0', () => {
  // Each kink has two one-sided slopes; the module takes the flat side's at the points where a
  // part is held (the curve's ends, idle, the limiter's band edges, the redline), and the
  // segment above at the curve's inner points (tested above).
  it('at idle: no braking slope yet, and the curve’s slope (0.08 on a curve from 500 rpm) held', () => {
    const cfg = engineCar({
      engine: {
        torqueCurve: [
          [500, 200],
          [3000, 400],
        ],
      },
    });
    // u = 0.5 at 1000 rpm: braking (1000 − 1000)/5000 = 0 is held below idle.
    const [t, d] = slope(cfg, 1000, 0.5);
    expect(t).toBeCloseTo(0.5 * 240, 9);
    expect(d).toBe(0);
  });

  it('at idle inside the limiter’s band (redline 1050): the limiter’s slope does not act yet', () => {
    const cfg = engineCar({ engine: { redlineRpm: 1050 } });
    // Limiter (1050 − 1000)/100 = 0.5: τ = 300·0.5; one rpm above, −3 N·m/rpm would act.
    const [t, d] = slope(cfg, 1000, 1);
    expect(t).toBeCloseTo(150, 9);
    expect(d).toBe(0);
  });

  it('at the band’s start, 5900 rpm: the limiter still 1 and flat, the curve’s −0.05 alone', () => {
    const cfg = engineCar();
    const [t, d] = slope(cfg, 5900, 1);
    expect(t).toBeCloseTo(305, 9);
    expect(d).toBeCloseTo(-0.05, 12);
  });

  it('at the redline: the limiter at 0 and braking at 1, both flat from there on', () => {
    const cfg = engineCar();
    const [t, d] = slope(cfg, 6000, 0.5);
    expect(t).toBeCloseTo(-25, 9);
    expect(d).toBe(0);
  });

  it('at the curve’s first and last points inside the engine’s range: the held side, 0', () => {
    // The curve 1500…5000 rpm with idle 1000 and the redline 6000: above 5000 and below 1500
    // the curve is flat.
    const cfg = engineCar({
      engine: {
        torqueCurve: [
          [1500, 300],
          [3000, 400],
          [5000, 350],
        ],
      },
    });
    let [t, d] = slope(cfg, 1500, 1);
    expect(t).toBeCloseTo(300, 9);
    expect(d).toBe(0);
    [t, d] = slope(cfg, 5000, 1);
    expect(t).toBeCloseTo(350, 9);
    expect(d).toBe(0);
    // Inside, the segments' slopes.
    expect(slope(cfg, 2000, 1)[1]).toBeCloseTo(100 / 1500, 12);
    expect(slope(cfg, 4000, 1)[1]).toBeCloseTo(-0.025, 12);
  });
});

describe('engine.ts: the module constant, read from a fresh import', () => {
  it('rad/s → rpm: one turn a second is 60 rpm', async () => {
    // Evaluated while the test runs (not at this file's import), so that a changed constant
    // shows here (stryker-js #6144: a constant evaluated at import is switched on too late).
    vi.resetModules();
    const fresh = await import('../../packages/car-physics-engine/src/physics/engine');
    expect(fresh.RADPS_TO_RPM * 2 * Math.PI).toBeCloseTo(60, 12);
    expect(fresh.RADPS_TO_RPM).toBeCloseTo(9.549296585513721, 12);
  });
});
