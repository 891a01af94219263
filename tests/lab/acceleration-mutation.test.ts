/**
 * The acceleration test (src/lab/acceleration.ts; issue 26, mutation testing) on the lecture's
 * constant-force car with drag off, whose run from rest has a closed form: m·dv/dt = F − B·v,
 * so v(t) = (F/B)·(1 − e^(−t/τ)) and x(t) = (F/B)·(t − τ·(1 − e^(−t/τ))), τ = m/B. The times
 * to 100 km/h and 60 mph, the quarter mile and its trap speed are interpolated by hand between
 * the steps the run drove (the trace hook) and checked against those curves; the series, the
 * progress, the run's end and the refusals too.
 */
import { describe, expect, it } from 'vitest';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import {
  KMH_100_MPS,
  MPH_60_MPS,
  QUARTER_MILE_M,
  runAcceleration,
} from '../../src/lab/acceleration';
import { LabError } from '../../src/lab/types';
import { cfgOf, labSetup } from './helpers';
import { recordingHooks, six, type StepRow } from './recording-hooks';

const KMH100 = 100 / 3.6;
const MPH60 = (60 * 1609.344) / 3600;
const QUARTER = 0.25 * 1609.344;

function linear(f: number, b: number, m: number): ParamPatch {
  return {
    model: { drag: false },
    aero: { rollingResistance: b },
    engine: { constantForceN: f },
    chassis: { massKg: m },
    // Grip to spare: the drive axle carries about half the weight, μ·W/2 > F.
    tyres: { frictionCoefficient: 2.5 },
  };
}

function fly(patch: ParamPatch, dt: number, preset = 'lecture-basic') {
  const setup = labSetup(preset, patch, dt);
  const rec = recordingHooks();
  const out = runAcceleration(setup, cfgOf(setup), rec.hooks);
  return { out, rows: rec.rows, progress: rec.progress };
}

/** The first crossing of `level` by `key` between steps (from rest at t = 0), interpolated. */
function crossAt(rows: StepRow[], key: 'v' | 'x', level: number, dt: number) {
  let prev = { t: 0, v: 0, x: 0 };
  for (const r of rows) {
    if (prev[key] < level && r[key] >= level) {
      const f = (level - prev[key]) / (r[key] - prev[key]);
      return { t: prev.t + f * dt, v: prev.v + f * (r.v - prev.v) };
    }
    prev = r;
  }
  return undefined;
}

describe('runAcceleration on a car with a linear road load', () => {
  it('the thresholds: 100 km/h, 60 mph, a quarter mile', () => {
    expect(KMH_100_MPS).toBe(KMH100);
    expect(MPH_60_MPS).toBeCloseTo(MPH60, 14);
    expect(QUARTER_MILE_M).toBeCloseTo(QUARTER, 12);
  });

  it('times 0–100 km/h, 0–60 mph and the quarter mile between steps, on the closed form', () => {
    // F = 6000 N, B = 100 N·s/m, m = 1000 kg: v∞ = 60 m/s, τ = 10 s.
    const dt = 0.005;
    const { out, rows, progress } = fly(linear(6000, 100, 1000), dt);
    const r = out.results as Record<string, number>;
    const t100 = crossAt(rows, 'v', KMH100, dt)!;
    const t60 = crossAt(rows, 'v', MPH60, dt)!;
    const q = crossAt(rows, 'x', QUARTER, dt)!;
    expect(r.zeroTo100KmhS).toBeCloseTo(t100.t, 12);
    expect(r.zeroTo60MphS).toBeCloseTo(t60.t, 12);
    expect(r.quarterMileS).toBeCloseTo(q.t, 12);
    expect(r.quarterMileTrapKmh).toBeCloseTo(q.v * 3.6, 10);
    // The closed form: t = −τ·ln(1 − v/v∞); x(t) solved by bisection.
    expect(r.zeroTo100KmhS).toBeCloseTo(-10 * Math.log(1 - KMH100 / 60), 2);
    expect(r.zeroTo60MphS).toBeCloseTo(-10 * Math.log(1 - MPH60 / 60), 2);
    const x = (t: number) => 60 * (t - 10 * (1 - Math.exp(-t / 10)));
    let lo = 0;
    let hi = 60;
    for (let k = 0; k < 60; k++) {
      const mid = (lo + hi) / 2;
      if (x(mid) < QUARTER) lo = mid;
      else hi = mid;
    }
    expect(r.quarterMileS).toBeCloseTo(lo, 2);
    expect(r.quarterMileTrapKmh! / 3.6).toBeCloseTo(60 * (1 - Math.exp(-lo / 10)), 2);
    // The run ends at the step that passes the quarter mile.
    expect(rows.at(-1)!.x).toBeGreaterThanOrEqual(QUARTER);
    expect(rows.at(-2)!.x).toBeLessThan(QUARTER);
    rows.forEach((row, i) => expect(row.t).toBeCloseTo((i + 1) * dt, 12));
    expect(progress).toEqual(rows.map((row) => row.x / QUARTER));
    // The series: every 0.05 s (10 steps) and the last, from t = 0 at rest in first gear.
    const kept = [{ t: 0, v: 0, x: 0, gear: 1 }, ...rows].filter(
      (_, i, all) => i % 10 === 0 || i === all.length - 1,
    );
    expect(out.series).toEqual({
      speed: {
        tS: kept.map((k) => six(k.t)),
        speedKmh: kept.map((k) => six(k.v * 3.6)),
        distanceM: kept.map((k) => six(k.x)),
        gear: kept.map((k) => k.gear),
      },
    });
    expect(out.theory).toEqual({});
  });

  it('a car that tops out between 60 mph (96.6 km/h) and 100 km/h: no 0–100 time', () => {
    // F = 5400, B = 200, m = 500: v∞ = 27 m/s = 97.2 km/h, τ = 2.5 s.
    const dt = 0.005;
    const { out, rows } = fly(linear(5400, 200, 500), dt);
    const r = out.results;
    expect(r.zeroTo100KmhS).toBeNull();
    expect(r.zeroTo60MphS as number).toBeCloseTo(crossAt(rows, 'v', MPH60, dt)!.t, 12);
    expect(r.zeroTo60MphS as number).toBeCloseTo(-2.5 * Math.log(1 - MPH60 / 27), 1);
    expect(r.quarterMileS as number).toBeCloseTo(crossAt(rows, 'x', QUARTER, dt)!.t, 12);
  });

  it('a car too weak for the quarter mile in 120 s: nothing reached, the run lasts 120 s', () => {
    // F = 100 N, B = 50 N·s/m, m = 1000 kg: v∞ = 2 m/s, so x(120 s) < 240 m.
    const { out, rows } = fly(linear(100, 50, 1000), 0.02);
    expect(rows).toHaveLength(6000);
    expect(rows.at(-1)!.x).toBeLessThan(QUARTER);
    expect(out.results).toEqual({
      zeroTo100KmhS: null,
      zeroTo60MphS: null,
      quarterMileS: null,
      quarterMileTrapKmh: null,
    });
  });

  it('refuses a car without drive, saying why', () => {
    const none = labSetup('lecture-basic', { engine: { constantForceN: 0 } });
    expect(() => runAcceleration(none, cfgOf(none))).toThrow(LabError);
    expect(() => runAcceleration(none, cfgOf(none))).toThrow(
      /^acceleration: no drive: engine\.constantForceN is 0$/,
    );
    const flat = labSetup('corvette', {
      engine: {
        torqueCurve: [
          [1000, 0],
          [6000, 0],
        ],
      },
    });
    expect(() => runAcceleration(flat, cfgOf(flat))).toThrow(
      /^acceleration: no drive: the torque curve is 0 everywhere$/,
    );
    // A curve 0 at one point only drives (here it stalls from rest: nothing is reached).
    const dip = labSetup(
      'corvette',
      {
        engine: {
          torqueCurve: [
            [1000, 0],
            [3000, 300],
            [6000, 200],
          ],
        },
      },
      0.01,
    );
    expect(runAcceleration(dip, cfgOf(dip)).results.quarterMileS).toBeNull();
    // The engine's curve is not read by the constant-force drive (and the reverse).
    const cf = labSetup(
      'lecture-basic',
      {
        engine: {
          constantForceN: 1000,
          torqueCurve: [
            [1000, 0],
            [6000, 0],
          ],
        },
      },
      0.02,
    );
    expect(runAcceleration(cf, cfgOf(cf)).results.quarterMileS).not.toBeNull();
    const eng = labSetup('corvette', { engine: { constantForceN: 0 } }, 0.005);
    expect(runAcceleration(eng, cfgOf(eng)).results.quarterMileS).not.toBeNull();
  });
});
