/**
 * The step steer (src/lab/step-steer.ts, ISO 7401; issue 26, mutation testing), worked out by
 * hand from the steps each run drove (the trace hook): the schedule (2 s straight, then the road
 * wheels turned at 400°/s ÷ 16 = 25°/s, the ramp evaluated at each step's midpoint, held 4 s),
 * the steady values over the last second, the response time to 90 % of the steady yaw rate
 * (interpolated, from the instant the steer reaches half its value), the overshoot, the series,
 * the search for the steer that gives 4 m/s² (the bicycle model's angle, then scaled by
 * 4 m/s² over the lateral acceleration reached, at most four runs, clamped at full lock), the
 * refusals, and the theory: the bicycle model's gain v/(L + K·v²) with the lecture tyre's
 * K = (1/C_a,f − 1/C_a,r)/g, and its response to the same ramp integrated here by RK4 with
 * a finer step.
 */
import { describe, expect, it } from 'vitest';
import { GRAVITY_MPS2 } from '../../packages/car-physics-engine/src/physics/config';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import {
  STEP_BEFORE_S,
  STEP_HOLD_S,
  STEP_SPEED_MPS,
  STEP_STEER_RATE_RADPS,
  runStepSteer,
} from '../../src/lab/step-steer';
import { LabError } from '../../src/lab/types';
import { cfgOf, labSetup } from './helpers';
import { recordingHooks, six, type StepRow } from './recording-hooks';

const DEG = 180 / Math.PI;
const RATE = (25 * Math.PI) / 180;
const V = 80 / 3.6;

function fly(preset: string, patch: ParamPatch = {}, dt = 0.001) {
  const setup = labSetup(preset, patch, dt);
  const cfg = cfgOf(setup);
  const rec = recordingHooks();
  const out = runStepSteer(setup, cfg, rec.hooks);
  return { out, rows: rec.rows, runs: rec.runs.filter((r) => r.length > 0), cfg, setup };
}

/** One run's schedule and measurements by hand from its rows. */
function byHand(rows: StepRow[], dt: number, delta: number) {
  const ramp = delta / RATE;
  const total = 2 + ramp + 4;
  const t50 = 2 + ramp / 2;
  const last = rows.filter((r) => r.t > total - 1);
  const mean = (xs: number[]) => xs.reduce((s, x) => s + x, 0) / xs.length;
  const m = Math.round(1 / dt);
  const steady = mean(rows.slice(-m).map((r) => r.yawRate));
  let response = NaN;
  let peak = 0;
  for (let i = 0; i < rows.length; i++) {
    const r = rows[i]!;
    if (r.t < t50) continue;
    if (Number.isNaN(response) && r.yawRate >= 0.9 * steady) {
      const prev = rows[i - 1]!;
      response = prev.t + ((0.9 * steady - prev.yawRate) / (r.yawRate - prev.yawRate)) * dt - t50;
    }
    peak = Math.max(peak, r.yawRate);
  }
  return {
    ramp,
    total,
    t50,
    n: Math.round(total / dt),
    steadyYaw: mean(last.map((r) => r.yawRate)),
    steadyAy: mean(last.map((r) => r.ay)),
    response,
    overshoot: Math.max(0, ((peak - steady) / steady) * 100),
    steer: (t: number) => {
      const tm = t - dt / 2 - 2;
      return tm <= 0 ? 0 : tm >= ramp ? delta : (delta * tm) / ramp;
    },
  };
}

/** The bicycle model's yaw rate after the same ramp, RK4 at h, and its response time, overshoot. */
function bicycle(setup: ReturnType<typeof labSetup>, delta: number, h: number) {
  const p = setup.params;
  const { massKg: m, yawInertiaKgM2: iz, cgToFrontAxleM: b, cgToRearAxleM: c } = p.chassis;
  const w = m * GRAVITY_MPS2;
  const cf = p.tyres.corneringStiffnessFront * ((w * c) / (b + c));
  const cr = p.tyres.corneringStiffnessRear * ((w * b) / (b + c));
  const ramp = delta / RATE;
  const f = (t: number, beta: number, r: number): [number, number] => {
    const d = t >= ramp ? delta : (delta * t) / ramp;
    const ff = cf * (d - beta - (b * r) / V);
    const fr = cr * ((c * r) / V - beta);
    return [(ff + fr) / (m * V) - r, (b * ff - c * fr) / iz];
  };
  const n = Math.round((ramp + 4) / h);
  const yaw = [0];
  let beta = 0;
  let r = 0;
  for (let i = 0; i < n; i++) {
    const t = i * h;
    const k1 = f(t, beta, r);
    const k2 = f(t + h / 2, beta + (h / 2) * k1[0], r + (h / 2) * k1[1]);
    const k3 = f(t + h / 2, beta + (h / 2) * k2[0], r + (h / 2) * k2[1]);
    const k4 = f(t + h, beta + h * k3[0], r + h * k3[1]);
    beta += (h / 6) * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    r += (h / 6) * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
    yaw.push(r);
  }
  const m1 = Math.round(1 / h);
  const steady = yaw.slice(-m1).reduce((s, x) => s + x, 0) / m1;
  let response = NaN;
  let peak = 0;
  for (let i = 1; i < yaw.length; i++) {
    if (i * h < ramp / 2) continue;
    if (Number.isNaN(response) && yaw[i]! >= 0.9 * steady) {
      response =
        (i - 1) * h + ((0.9 * steady - yaw[i - 1]!) / (yaw[i]! - yaw[i - 1]!)) * h - ramp / 2;
    }
    peak = Math.max(peak, yaw[i]!);
  }
  return { response, overshoot: Math.max(0, ((peak - steady) / steady) * 100), steady };
}

describe('runStepSteer on the Corvette (one run: the bicycle model’s angle gives 4 m/s² within 1 %)', () => {
  // Flown inside each test: Stryker switches a mutant on only for the tests (not while the
  // file is collected).
  const corvette = () => {
    const run = fly('corvette');
    const r = run.out.results as Record<string, number>;
    const delta = r.steerDeg! / DEG;
    return { ...run, r, delta, h: byHand(run.rows, 0.001, delta) };
  };

  it('the constants: 80 km/h, 25°/s at the road wheels, 2 s before, 4 s held', () => {
    expect(STEP_SPEED_MPS).toBe(V);
    expect(STEP_STEER_RATE_RADPS).toBeCloseTo(RATE, 15);
    expect([STEP_BEFORE_S, STEP_HOLD_S]).toEqual([2, 4]);
  });

  it('the bicycle model’s steer for 4 m/s²: 4·(L/v² + K), K = (1/C_f − 1/C_r)/g', () => {
    const { out, runs, cfg, setup, delta } = corvette();
    const t = setup.params.tyres;
    const k = (1 / t.corneringStiffnessFront - 1 / t.corneringStiffnessRear) / GRAVITY_MPS2;
    const want = 4 * (cfg.wheelbaseM / (V * V) + k);
    expect(runs).toHaveLength(0);
    expect(delta).toBeCloseTo(want, 12);
    expect(out.theory.steerDeg).toBeCloseTo(want * DEG, 10);
    expect(out.theory.yawRateGainPerS).toBeCloseTo(V / (cfg.wheelbaseM + k * V * V), 10);
  });

  it('drives the schedule: straight 2 s, the ramp at each step’s midpoint, held; the speed held', () => {
    const { rows, h } = corvette();
    expect(rows).toHaveLength(h.n);
    rows.forEach((row, i) => {
      expect(row.t).toBeCloseTo((i + 1) * 0.001, 12);
      expect(row.steer).toBeCloseTo(h.steer(row.t), 12);
    });
    expect(rows.at(-1)!.t).toBeCloseTo(h.total, 3);
    expect(Math.abs(rows.at(-1)!.v - V)).toBeLessThan(0.1);
  });

  it('measures the steady gain and lateral acceleration over the last second, the response and overshoot', () => {
    const { r, delta, h } = corvette();
    expect(r.yawRateGainPerS).toBeCloseTo(h.steadyYaw / delta, 12);
    expect(r.steadyLateralMps2).toBeCloseTo(h.steadyAy, 12);
    expect(Math.abs(r.steadyLateralMps2! / 4 - 1)).toBeLessThanOrEqual(0.01);
    expect(r.responseTimeS).toBeCloseTo(h.response, 12);
    expect(r.responseTimeS).toBeGreaterThan(0.05);
    expect(r.overshootPct).toBeCloseTo(h.overshoot, 10);
  });

  it('the series: every 10 ms (and the last), time from t50, degrees, km/h', () => {
    const { out, rows, h } = corvette();
    const kept = rows.filter((_, i) => i % 10 === 0 || i === rows.length - 1);
    expect(out.series).toEqual({
      response: {
        tS: kept.map((x) => six(x.t - h.t50)),
        steerDeg: kept.map((x) => six(h.steer(x.t) * DEG)),
        yawRateDegps: kept.map((x) => six(x.yawRate * DEG)),
        lateralMps2: kept.map((x) => six(x.ay)),
        speedKmh: kept.map((x) => six(x.v * 3.6)),
      },
    });
  });

  it('theory: the bicycle model’s response time and overshoot for the same ramp (RK4 at 0.25 ms)', () => {
    const { out, setup, delta } = corvette();
    const bike = bicycle(setup, delta, 0.00025);
    expect(out.theory.responseTimeS!).toBeCloseTo(bike.response, 3);
    expect(out.theory.overshootPct!).toBeCloseTo(bike.overshoot, 1);
  });
});

describe('runStepSteer’s search for 4 m/s²', () => {
  it('scales the steer by 4 m/s² over the steady value reached, at most four runs (the rally car)', () => {
    const { out, rows, runs } = fly('rally-gravel');
    const all = [...runs, rows];
    expect(all).toHaveLength(4);
    const deltas = all.map((run) => run.at(-1)!.steer);
    for (let j = 0; j + 1 < all.length; j++) {
      const h = byHand(all[j]!, 0.001, deltas[j]!);
      expect(all[j]!).toHaveLength(h.n);
      expect(Math.abs(4 / h.steadyAy - 1)).toBeGreaterThan(0.01);
      expect(deltas[j + 1]!).toBeCloseTo(deltas[j]! * (4 / h.steadyAy), 12);
    }
    const r = out.results as Record<string, number>;
    expect(r.steerDeg).toBeCloseTo(deltas[3]! * DEG, 10);
    const h = byHand(rows, 0.001, deltas[3]!);
    expect(r.steadyLateralMps2).toBeCloseTo(h.steadyAy, 12);
    // The fourth is still more than 1 % off (3.96 m/s²) but within the 5 % a valid run needs.
    expect(Math.abs(h.steadyAy / 4 - 1)).toBeGreaterThan(0.01);
    expect(r.overshootPct).toBeCloseTo(h.overshoot, 10);
    expect(r.overshootPct).toBeGreaterThan(5);
    expect(r.responseTimeS).toBeCloseTo(h.response, 12);
  });

  it('stops at full lock and refuses a car that cannot reach 4 m/s² there, saying why', () => {
    const patch = { steering: { maxAngleRad: 0.05 }, tyres: { corneringStiffnessFront: 3 } };
    const setup = labSetup('corvette', patch, 0.001);
    const rec = recordingHooks();
    expect(() => runStepSteer(setup, cfgOf(setup), rec.hooks)).toThrow(LabError);
    // One run, at full lock (the bicycle model already asks for more).
    expect(rec.runs.filter((r) => r.length > 0)).toHaveLength(0);
    const h = byHand(rec.rows, 0.001, 0.05);
    expect(rec.rows.at(-1)!.steer).toBeCloseTo(0.05, 12);
    expect(h.steadyAy).toBeLessThan(3.8);
    const again = labSetup('corvette', patch, 0.001);
    expect(() => runStepSteer(again, cfgOf(again))).toThrow(
      `stepSteer: the car settles at ${h.steadyAy.toFixed(2)} m/s², not 4 m/s², at any steer up to ${(0.05 * DEG).toFixed(2)}°`,
    );
  });

  it('the hatchback: still rising at the end, its peak is the last sample', () => {
    const { out, rows } = fly('hatchback');
    const r = out.results as Record<string, number>;
    const h = byHand(rows, 0.001, r.steerDeg! / DEG);
    const peak = Math.max(...rows.map((x) => x.yawRate));
    expect(rows.at(-1)!.yawRate).toBe(peak);
    expect(r.overshootPct).toBeCloseTo(h.overshoot, 10);
    expect(r.overshootPct).toBeGreaterThan(0);
    expect(r.responseTimeS).toBeCloseTo(h.response, 12);
  });

  it('a car whose bicycle-model steer is negative (strong oversteer) stops at once, saying why', () => {
    // C_a,r = 8: K = (1/26 − 1/8)/g < −L/v², so 4·(L/v² + K) < 0: it steers right, a_y < 0.
    const setup = labSetup('corvette', { tyres: { corneringStiffnessRear: 8 } });
    const cfg = cfgOf(setup);
    const K = (1 / 26 - 1 / 8) / GRAVITY_MPS2;
    const delta = 4 * (cfg.wheelbaseM / (V * V) + K);
    expect(delta).toBeLessThan(0);
    const rec = recordingHooks();
    let message = '';
    try {
      runStepSteer(setup, cfg, rec.hooks);
    } catch (e) {
      expect(e).toBeInstanceOf(LabError);
      message = (e as Error).message;
    }
    // One run only: a ratio 4/a_y ≤ 0 ends the search.
    expect(rec.runs.filter((x) => x.length > 0)).toHaveLength(0);
    const h = byHand(rec.rows, 0.001, delta);
    expect(h.steadyAy).toBeLessThan(0);
    expect(message).toBe(
      `stepSteer: the car settles at ${h.steadyAy.toFixed(2)} m/s², not 4 m/s², at any steer up to ${(delta * DEG).toFixed(2)}°`,
    );
  });

  it('refuses a kinematic car and tyres that cannot hold 1.1 × 4 m/s²', () => {
    const kin = labSetup('lecture-basic');
    expect(() => runStepSteer(kin, cfgOf(kin))).toThrow(/^stepSteer: model\.lateral "kinematic"/);
    const slick = labSetup('corvette', { tyres: { frictionCoefficient: 0.44 } });
    expect(() => runStepSteer(slick, cfgOf(slick))).toThrow(LabError);
    expect(() => runStepSteer(slick, cfgOf(slick))).toThrow(
      `stepSteer: tyres.frictionCoefficient 0.44 gives at most ${(0.44 * GRAVITY_MPS2).toFixed(2)} m/s²; ISO 7401's step steer holds 4 m/s²`,
    );
    const enough = labSetup('corvette', { tyres: { frictionCoefficient: 0.45 } });
    expect(runStepSteer(enough, cfgOf(enough)).results.steadyLateralMps2).toBeGreaterThan(3.9);
  });
});
