/**
 * The top-speed test (src/lab/top-speed.ts; issue 26, mutation testing) on the lecture's
 * constant-force car with drag switched off, whose speed from rest has a closed form: with
 * F = C_drive and a road load B·v, m·dv/dt = F − B·v, so v(t) = (F/B)·(1 − e^(−B·t/m)). The
 * run's once-a-second speeds are read from the steps it drove (the trace hook) and checked
 * against that curve; the stopping rule (a change of less than 0.1 km/h over 10 s), the
 * series, the result and the progress bar are worked out by hand from them.
 */
import { describe, expect, it } from 'vitest';
import { runTopSpeed } from '../../src/lab/top-speed';
import { LabError } from '../../src/lab/types';
import { cfgOf, labSetup } from './helpers';
import { recordingHooks, six, type StepRow } from './recording-hooks';

/** The lecture car, drag off, rolling resistance B, drive force F, mass m, at `dt`. */
function linearCar(f: number, b: number, m: number, dt: number) {
  return labSetup(
    'lecture-basic',
    {
      model: { drag: false, rollingResistance: b > 0 },
      aero: { rollingResistance: b > 0 ? b : 1 },
      engine: { constantForceN: f },
      chassis: { massKg: m },
    },
    dt,
  );
}

/** v(t) = (F/B)·(1 − e^(−B·t/m)), or F·t/m without a road load. */
function closedForm(f: number, b: number, m: number, t: number): number {
  return b > 0 ? (f / b) * (1 - Math.exp((-b * t) / m)) : (f * t) / m;
}

/** The stopping rule by hand: the first whole second k ≥ 10 whose speed differs by < 0.1. */
function settleSecond(kmh: number[]): number | undefined {
  for (let k = 10; k < kmh.length; k++) if (Math.abs(kmh[k]! - kmh[k - 10]!) < 0.1) return k;
  return undefined;
}

/** The progress bar by hand from the once-a-second speeds up to second `last`. */
function progressByHand(kmh: number[], last: number): number[] {
  const out: number[] = [];
  let first = 0;
  for (let k = 1; k <= last; k++) {
    if (k < 10) {
      out.push((0.05 * k) / 10);
      continue;
    }
    const change = Math.abs(kmh[k]! - kmh[k - 10]!);
    if (k === 10) first = Math.max(change, 0.2);
    const share = Math.log(first / Math.max(change, 0.1)) / Math.log(first / 0.1);
    out.push(0.05 + 0.95 * Math.min(1, Math.max(0, share)));
  }
  return out;
}

/** Flies the test with recording hooks; the speed (km/h) at each whole second, by step. */
function fly(
  f: number,
  b: number,
  m: number,
  dt: number,
  stepOf = (k: number) => Math.round(k / dt),
) {
  const setup = linearCar(f, b, m, dt);
  const rec = recordingHooks();
  const out = runTopSpeed(setup, cfgOf(setup), rec.hooks);
  const rows: StepRow[] = rec.rows;
  const kmh = [0];
  for (let k = 1; stepOf(k) <= rows.length; k++) kmh.push(rows[stepOf(k) - 1]!.v * 3.6);
  return { out, rows, kmh, progress: rec.progress };
}

describe('runTopSpeed on a car with a linear road load', () => {
  it('samples the speed once a second, follows v = (F/B)(1 − e^(−Bt/m)) and stops at the first 10-s change under 0.1 km/h', () => {
    // F = 2000 N, B = 200 N·s/m, m = 500 kg: v∞ = 10 m/s = 36 km/h, τ = m/B = 2.5 s.
    const { out, rows, kmh, progress } = fly(2000, 200, 500, 0.01);
    for (let k = 1; k < kmh.length; k++) {
      expect(Math.abs(kmh[k]! / 3.6 - closedForm(2000, 200, 500, k))).toBeLessThan(0.01);
    }
    const k = settleSecond(kmh)!;
    // 36·(1 − e^(−4))·e^(−(k−10)/2.5) < 0.1 from k − 10 = 2.5·ln 353 ≈ 14.7, k = 25.
    expect(k).toBe(25);
    expect(rows.length).toBe(k * 100);
    expect(rows.at(-1)!.t).toBeCloseTo(k, 9);
    expect(out.results).toEqual({ topSpeedKmh: kmh[k]!, topSpeedGear: 1, settled: true });
    expect(out.theory).toEqual({ topSpeedKmh: 36, topSpeedGear: 1 });
    const seconds = kmh.slice(0, k + 1);
    expect(out.series).toEqual({
      speed: {
        tS: seconds.map((_, i) => i),
        speedKmh: seconds.map(six),
        gear: seconds.map(() => 1),
      },
    });
    expect(progress).toEqual(progressByHand(kmh, k));
  });

  it('a weak car that gains 0.1 to 0.2 km/h in its first 10 s: never settles, runs 900 s', () => {
    // F = 10 N, B = 0.1, m = 2000 kg: about 0.18 km/h after 10 s, τ = 20000 s.
    const { out, rows, kmh, progress } = fly(10, 0.1, 2000, 0.01);
    expect(kmh[10]!).toBeGreaterThan(0.1);
    expect(kmh[10]!).toBeLessThan(0.2);
    expect(rows.length).toBe(90000);
    expect(kmh.length).toBe(901);
    expect(kmh[900]! / 3.6).toBeCloseTo(closedForm(10, 0.1, 2000, 900), 4);
    expect(out.results).toEqual({ topSpeedKmh: kmh[900]!, topSpeedGear: 1, settled: false });
    expect(out.theory).toEqual({ topSpeedKmh: 360, topSpeedGear: 1 });
    expect(out.series.speed!.tS).toHaveLength(901);
    expect(out.series.speed!.tS!.at(-1)).toBe(900);
    // The first change is below 0.2 km/h, so the bar's span starts from 0.2 (not from it).
    const expected = progressByHand(kmh, 900);
    expect(expected[9]!).toBeGreaterThan(0.05);
    expect(expected[9]!).toBeLessThan(1);
    expect(progress).toHaveLength(900);
    for (let i = 0; i < 900; i++) expect(progress[i]).toBeCloseTo(expected[i]!, 12);
  });

  it('a car that gains less than 0.1 km/h in 10 s settles at the first window, at 10 s', () => {
    // F = 10 N, m = 5000 kg: 0.002 m/s² → 0.072 km/h at 10 s.
    const { out, rows, kmh, progress } = fly(10, 0.1, 5000, 0.01);
    expect(kmh[10]!).toBeLessThan(0.1);
    expect(rows.length).toBe(1000);
    expect(out.results).toEqual({ topSpeedKmh: kmh[10]!, topSpeedGear: 1, settled: true });
    expect(out.series.speed!.tS).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
    // First change < 0.1: the span is log 2 and the bar is full at once.
    expect(progress).toEqual(progressByHand(kmh, 10));
    expect(progress.at(-1)).toBe(1);
  });

  it('without any road load: theory has no top speed, the car accelerates F/m for 900 s', () => {
    const { out, kmh } = fly(500, 0, 1000, 0.02);
    expect(kmh.length).toBe(901);
    expect(kmh[900]! / 3.6).toBeCloseTo(450, 3);
    expect(out.results.settled).toBe(false);
    expect(out.results.topSpeedKmh).toBe(kmh[900]!);
    expect(out.theory).toEqual({ topSpeedKmh: null, topSpeedGear: 1 });
  });

  it('refuses a car without drive, saying why', () => {
    const setup = linearCar(0, 200, 500, 0.01);
    expect(() => runTopSpeed(setup, cfgOf(setup))).toThrow(LabError);
    expect(() => runTopSpeed(setup, cfgOf(setup))).toThrow(
      /^topSpeed: no drive: engine\.constantForceN is 0$/,
    );
  });
});

describe('runTopSpeed’s once-a-second marks', () => {
  // F = 2000, B = 200, m = 2000: τ = 10 s, settles after about 70 s.
  it('takes a step that ends within rounding of the mark (100·dt + 1e-9·dt = 1 exactly)', () => {
    const dt = 0.0099999999999;
    expect(100 * dt + 1e-9 * dt).toBe(1);
    const { out, rows } = fly(2000, 200, 2000, dt);
    expect(out.series.speed!.speedKmh![1]).toBe(six(rows[99]!.v * 3.6));
    expect(out.series.speed!.speedKmh![1]).not.toBe(six(rows[100]!.v * 3.6));
  });

  it('takes a step at k − 1e-13 s (0.009·3000 rounds below 27)', () => {
    const dt = 0.009;
    expect(3000 * dt).toBeLessThan(27);
    const { out, rows } = fly(2000, 200, 2000, dt);
    expect(out.series.speed!.tS![27]).toBe(27);
    expect(out.series.speed!.speedKmh![27]).toBe(six(rows[2999]!.v * 3.6));
    expect(out.series.speed!.speedKmh![27]).not.toBe(six(rows[3000]!.v * 3.6));
  });

  it('waits for the next step when a step ends 5e-8 s short of the mark', () => {
    const dt = 0.0099999995;
    const { out, rows } = fly(2000, 200, 2000, dt);
    expect(out.series.speed!.speedKmh![1]).toBe(six(rows[100]!.v * 3.6));
    expect(out.series.speed!.speedKmh![1]).not.toBe(six(rows[99]!.v * 3.6));
  });
});
