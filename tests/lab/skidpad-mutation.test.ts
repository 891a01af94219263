/**
 * The skidpad (src/lab/skidpad.ts, ISO 4138 on a 40 m radius; issue 26, mutation testing),
 * worked out by hand from the steps the run drove (the trace hook): the speed held at
 * √(a_target·R) on the target's schedule, the 0.25 s filters of a_y and δ (started at the first
 * level and at the bicycle model's steer L/R·… + K·a), the Ackermann angle of the path flown
 * atan((v_y + b·r)/v_x) − atan((v_y − c·r)/v_x), the distance from the circle about (0, 40),
 * each steady point's last second, which points count (a whole second, within 0.3 m, within
 * 2 % of its level, below 85 % of the limit), the least-squares lines through them, the
 * highest filtered a_y within 1 m of the circle and the steer there, the series every 0.1 s,
 * the progress, why the run ended, and the theory with the lecture tyre's K = (1/C_a,f −
 * 1/C_a,r)/g.
 */
import { describe, expect, it } from 'vitest';
import { GRAVITY_MPS2 } from '../../packages/car-physics-engine/src/physics/config';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import { runSkidpad, skidpadTargetMps2, SKIDPAD_CENTRE_M } from '../../src/lab/skidpad';
import { LabError } from '../../src/lab/types';
import { cfgOf, labSetup } from './helpers';
import { recordingHooks, six, type StepRow } from './recording-hooks';

const g = GRAVITY_MPS2;
const DEG = 180 / Math.PI;
const R = 40;
const LEVELS = [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4];

function fly(preset: string, patch: ParamPatch, dt = 0.002) {
  const setup = labSetup(preset, patch, dt);
  const cfg = cfgOf(setup);
  const rec = recordingHooks();
  const out = runSkidpad(setup, cfg, rec.hooks);
  return { out, rows: rec.rows, progress: rec.progress, setup, cfg, dt };
}

/** The least-squares slope of y on x. */
function slope(x: number[], y: number[]): number {
  const n = x.length;
  const mx = x.reduce((s, v) => s + v, 0) / n;
  const my = y.reduce((s, v) => s + v, 0) / n;
  let sxy = 0;
  let sxx = 0;
  for (let i = 0; i < n; i++) {
    sxy += (x[i]! - mx) * (y[i]! - my);
    sxx += (x[i]! - mx) ** 2;
  }
  return sxy / sxx;
}

/** The run worked out from its rows. */
function byHand(run: ReturnType<typeof fly>) {
  const { rows, setup, cfg, dt } = run;
  const p = setup.params;
  const b = p.chassis.cgToFrontAxleM;
  const c = p.chassis.cgToRearAxleM;
  const L = b + c;
  const K = (1 / p.tyres.corneringStiffnessFront - 1 / p.tyres.corneringStiffnessRear) / g;
  const a0 = 0.08 * g;
  const kf = dt / (0.25 + dt);
  let ayF = a0;
  let deltaF = a0 * (L / (a0 * R) + K);
  let best = -Infinity;
  let steerAtBest = NaN;
  const sums = LEVELS.map(() => ({ n: 0, ay: 0, und: 0, d: 0, e: 0 }));
  const curve = {
    lateralG: [] as number[],
    steerDeg: [] as number[],
    ackermannDeg: [] as number[],
    radialErrorM: [] as number[],
    tS: [] as number[],
  };
  const every = Math.round(0.1 / dt);
  const err = (r: StepRow) => Math.hypot(r.x, r.y - R) - R;
  rows.forEach((r: StepRow, idx) => {
    const i = idx + 1;
    const t = i * dt;
    ayF += kf * (r.ay - ayF);
    deltaF += kf * (r.steer - deltaF);
    const e = err(r);
    const ack = Math.atan2(r.vLat + b * r.yawRate, r.v) - Math.atan2(r.vLat - c * r.yawRate, r.v);
    const u = t - 3;
    if (u > 0) {
      const k = Math.floor(u / 3);
      if (k < LEVELS.length && u - 3 * k > 2) {
        const s = sums[k]!;
        s.n++;
        s.ay += r.ay / g;
        s.und += r.steer - ack;
        s.d += r.steer;
        s.e = Math.max(s.e, Math.abs(e));
      }
      if (Math.abs(e) <= 1 && ayF > best) {
        best = ayF;
        steerAtBest = deltaF;
      }
    }
    if (i % every === 0) {
      curve.tS.push(six(t));
      curve.lateralG.push(six(r.ay / g));
      curve.steerDeg.push(six(r.steer * DEG));
      curve.ackermannDeg.push(six(ack * DEG));
      curve.radialErrorM.push(six(e));
    }
  });
  const done = sums.filter(
    (s, k) =>
      s.n * dt >= 0.99 &&
      s.e <= 0.3 &&
      Math.abs(s.ay / s.n / LEVELS[k]! - 1) <= 0.02 &&
      s.ay / s.n <= 0.85 * (best / g),
  );
  const x = done.map((s) => s.ay / s.n);
  const und = done.map((s) => s.und / s.n);
  const raw = done.map((s) => s.d / s.n);
  const last = rows.at(-1)!;
  return {
    K,
    L,
    best,
    steerAtBest,
    sums,
    done,
    x,
    und,
    raw,
    curve,
    every,
    lastError: err(last),
    lastSideslip: Math.atan2(last.vLat, last.v),
    gradient: done.length >= 3 ? slope(x, und) * DEG : null,
    steerGradient: done.length >= 3 ? slope(x, raw) * DEG : null,
    maxAngle: cfg.params.steering.maxAngleRad,
  };
}

function expectByHand(run: ReturnType<typeof fly>) {
  const h = byHand(run);
  const { out, rows, progress, setup, dt } = run;
  const mu = setup.params.tyres.frictionCoefficient;
  // The speed the rig holds: √(a_target·R) on the schedule.
  rows.forEach((r, i) => {
    expect(r.t).toBeCloseTo((i + 1) * dt, 12);
    if (i % 97 === 0) expect(r.v).toBeCloseTo(Math.sqrt(skidpadTargetMps2(r.t) * R), 6);
  });
  expect(out.results.maxLateralG as number).toBeCloseTo(h.best / g, 12);
  expect(out.results.steerAtLimitDeg as number).toBeCloseTo(h.steerAtBest * DEG, 10);
  if (h.gradient === null) {
    expect(out.results.understeerGradientDegPerG).toBeNull();
    expect(out.results.steerGradientDegPerG).toBeNull();
  } else {
    expect(out.results.understeerGradientDegPerG as number).toBeCloseTo(h.gradient, 9);
    expect(out.results.steerGradientDegPerG as number).toBeCloseTo(h.steerGradient!, 9);
  }
  expect(out.theory).toEqual({
    maxLateralG: mu,
    understeerGradientDegPerG: expect.closeTo(h.K * g * DEG, 12),
    steerAtLimitDeg: expect.closeTo((h.L / R + h.K * mu * g) * DEG, 12),
    ackermannDeg: expect.closeTo((h.L / R) * DEG, 12),
  });
  expect(out.series.steer).toEqual(h.curve);
  expect(out.series.steadyPoints).toEqual({
    lateralG: h.x.map(six),
    steerDeg: h.raw.map((d) => six(d * DEG)),
    understeerDeg: h.und.map((d) => six(d * DEG)),
  });
  const ticks = rows.filter((_, i) => (i + 1) % h.every === 0);
  expect(progress).toEqual(ticks.map((r) => expect.closeTo(skidpadTargetMps2(r.t) / (mu * g), 12)));
  return h;
}

describe('runSkidpad worked out by hand from its run', () => {
  it('the Corvette: seven steady points, the limit near μ·g, ended more than 2 m off the radius', () => {
    const run = fly('corvette', {});
    const h = expectByHand(run);
    expect(SKIDPAD_CENTRE_M).toEqual({ x: 0, y: 40 });
    expect(h.done).toHaveLength(7);
    expect(h.best / g).toBeGreaterThan(0.9);
    expect(Math.abs(h.lastError)).toBeGreaterThan(2);
    expect(run.out.results.endedBecause).toBe('more than 2 m off the radius');
    // The start: on the circle at 0.08 g, turning at v0/R.
    expect(run.rows[0]!.v).toBeCloseTo(Math.sqrt(0.08 * g * R), 6);
    expect(run.rows[0]!.yawRate).toBeCloseTo(Math.sqrt(0.08 * g * R) / R, 2);
  });

  it('a hatchback at μ 0.25: three steady points below 85 % of its limit, ended at full lock', () => {
    const run = fly('hatchback', { tyres: { frictionCoefficient: 0.25 } });
    const h = expectByHand(run);
    expect(h.done).toHaveLength(3);
    // The fourth level (0.25 g) is held on the circle but is above 85 % of the limit.
    expect(h.sums[3]!.n).toBeGreaterThan(0);
    expect(run.out.results.endedBecause).toBe('full lock held for 1 s');
    const tail = run.rows.slice(-Math.round(1 / run.dt));
    for (const r of tail) expect(Math.abs(r.steer)).toBeGreaterThanOrEqual(h.maxAngle * (1 - 1e-9));
  });

  it('μ 0.12: no steady point, no gradient', () => {
    const run = fly('corvette', { tyres: { frictionCoefficient: 0.12 } });
    const h = expectByHand(run);
    expect(h.done).toHaveLength(0);
    expect(run.out.results.understeerGradientDegPerG).toBeNull();
  });

  it('an oversteering car (C_a,r = 3): a negative gradient', () => {
    const run = fly('corvette', { tyres: { corneringStiffnessRear: 3 } });
    const h = expectByHand(run);
    expect(h.gradient!).toBeLessThan(-10);
  });

  it('μ 2.5: past (1.5/μ + 0.2)·g = 0.8 g, the limit near 2.3 g', () => {
    const run = fly('corvette', { tyres: { frictionCoefficient: 2.5 } }, 0.004);
    const h = expectByHand(run);
    expect(h.best / g).toBeGreaterThan(2);
    expect(run.out.results.endedBecause).toBe('more than 2 m off the radius');
  });

  it('μ 0.06, below the start level 0.08 g: the limit is what it holds after the 3 s', () => {
    const run = fly('corvette', { tyres: { frictionCoefficient: 0.06 } }, 0.004);
    const h = expectByHand(run);
    expect(h.best / g).toBeLessThan(0.06);
    expect(h.done).toHaveLength(0);
  });

  it('a strongly oversteering heavy-tailed car spins: ended by sideslip beyond 15°', () => {
    const run = fly(
      'corvette',
      { tyres: { corneringStiffnessRear: 2 }, chassis: { yawInertiaKgM2: 8000 } },
      0.004,
    );
    const h = expectByHand(run);
    expect(Math.abs(h.lastSideslip)).toBeGreaterThan((15 * Math.PI) / 180);
    expect(Math.abs(h.lastError)).toBeLessThanOrEqual(2);
    expect(run.out.results.endedBecause).toBe('sideslip beyond 15°');
  });

  it('refuses the kinematic lateral model, saying why', () => {
    const setup = labSetup('lecture-basic');
    expect(() => runSkidpad(setup, cfgOf(setup))).toThrow(LabError);
    expect(() => runSkidpad(setup, cfgOf(setup))).toThrow(
      'skidpad: model.lateral "kinematic" turns the car on its wheelbase geometry, without slip angles or a grip limit; switch to "blend" or "dynamic"',
    );
  });
});
