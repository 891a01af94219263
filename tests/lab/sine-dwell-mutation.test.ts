/**
 * The lab's FMVSS 126 series (src/lab/sine-dwell.ts; issue 26, mutation testing): the runs'
 * records and the ratios' series against each other and against A (1.5·A … 6.5·A, left then
 * right), the plot of the largest left run against the steps it drove (the trace hook: the
 * steer 6.5·A·sin(2π·0.7·t) to the second peak, held 0.5 s, then back to 0), the progress
 * (the slowly increasing steer, 22 runs, of 24 planned), the theory 0.3·g·(L/v² + K) with the
 * lecture tyre's K, and the refusals.
 */
import { describe, expect, it } from 'vitest';
import { GRAVITY_MPS2 } from '../../packages/car-physics-engine/src/physics/config';
import { runSineWithDwellTest } from '../../src/lab/sine-dwell';
import { LabError } from '../../src/lab/types';
import { cfgOf, labSetup } from './helpers';
import { recordingHooks, six } from './recording-hooks';

const DEG = 180 / Math.PI;
const V = 80 / 3.6;
const FACTORS = [1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5];

/** FMVSS 126's steer by hand: the 0.7 Hz sine to its second peak, a 0.5 s dwell, the last quarter. */
function swd(t: number, a: number): number {
  const w = 2 * Math.PI * 0.7;
  const peak2 = 3 / (4 * 0.7);
  if (t <= 0) return 0;
  if (t <= peak2) return a * Math.sin(w * t);
  if (t <= peak2 + 0.5) return -a;
  if (t <= 1 / 0.7 + 0.5) return a * Math.sin(w * (t - 0.5));
  return 0;
}

interface Amplitude {
  factor: number;
  direction: string;
  steer: number;
  yawRatio1s: number | null;
  yawRatio175s: number | null;
  lateralDisplacementM: number | null;
  pass: boolean;
}

describe('runSineWithDwellTest', () => {
  it('flies 1.5…6.5 × A both ways, records them, plots the largest left run', () => {
    const dt = 0.002;
    const setup = labSetup('corvette', { aids: { esc: true } }, dt);
    const cfg = cfgOf(setup);
    const rec = recordingHooks();
    const out = runSineWithDwellTest(setup, cfg, rec.hooks);
    const a = (out.results.steerADeg as number) / DEG;
    const runs = out.results.amplitudes as unknown as Amplitude[];
    expect(runs.map((r) => [r.factor, r.direction])).toEqual(
      FACTORS.flatMap((f) => [
        [f, 'left'],
        [f, 'right'],
      ]),
    );
    runs.forEach((r) => expect(r.steer).toBeCloseTo(r.factor * a * DEG, 12));
    expect(out.results.pass).toBe(runs.every((r) => r.pass));
    const side = (d: string, key: 'yawRatio1s' | 'yawRatio175s') =>
      runs.filter((r) => r.direction === d).map((r) => r[key]);
    expect(out.series.ratios).toEqual({
      factor: FACTORS,
      yawRatio1sLeft: side('left', 'yawRatio1s'),
      yawRatio175sLeft: side('left', 'yawRatio175s'),
      yawRatio1sRight: side('right', 'yawRatio1s'),
      yawRatio175sRight: side('right', 'yawRatio175s'),
    });
    // Theory: 0.3·g·(L/v² + K), K = (1/C_a,f − 1/C_a,r)/g.
    const t = setup.params.tyres;
    const K = (1 / t.corneringStiffnessFront - 1 / t.corneringStiffnessRear) / GRAVITY_MPS2;
    expect(out.theory.steerADeg).toBeCloseTo(
      0.3 * GRAVITY_MPS2 * (cfg.wheelbaseM / (V * V) + K) * DEG,
      10,
    );
    // Progress: one of 2 + 2·11 = 24 per run flown (the slowly increasing steer first).
    expect(rec.progress).toEqual(Array.from({ length: 23 }, (_, k) => (k + 1) / 24));
    // The plot: the largest left run, its steps as the trace saw them.
    const rows = rec.rows;
    const n = Math.round((1 / 0.7 + 0.5 + 1.75) / dt);
    expect(rows).toHaveLength(n);
    const max = cfg.params.steering.maxAngleRad;
    rows.forEach((r, i) => {
      expect(r.t).toBeCloseTo((i + 1) * dt, 12);
      expect(r.steer).toBeCloseTo(swd(r.t, 6.5 * a), 9);
      expect(Math.abs(r.steer)).toBeLessThanOrEqual(max);
    });
    expect(Math.max(...rows.map((r) => r.steer))).toBeCloseTo(6.5 * a, 4);
    const all = [{ t: 0, steer: 0, yawRate: 0, y: 0 }, ...rows];
    const kept = all.filter((_, i) => i % 5 === 0 || i === all.length - 1);
    const s = out.series.largestLeft!;
    expect(Object.keys(s)).toEqual(['tS', 'steerDeg', 'yawRateDegps', 'lateralM']);
    expect(s.tS).toEqual(kept.map((k) => six(k.t)));
    kept.forEach((k, i) => {
      expect(s.steerDeg![i]).toBeCloseTo(six(k.steer * DEG), 4);
      expect(s.yawRateDegps![i]).toBe(six(k.yawRate * DEG));
      expect(s.lateralM![i]).toBe(six(k.y));
    });
  });

  it('refuses a kinematic car, too little grip for 0.375 g, and a car that never reaches the fit band', () => {
    const kin = labSetup('lecture-basic');
    expect(() => runSineWithDwellTest(kin, cfgOf(kin))).toThrow(
      /^sineWithDwell: model\.lateral "kinematic"/,
    );
    const slick = labSetup('corvette', { tyres: { frictionCoefficient: 0.37 } });
    expect(() => runSineWithDwellTest(slick, cfgOf(slick))).toThrow(LabError);
    expect(() => runSineWithDwellTest(slick, cfgOf(slick))).toThrow(
      "sineWithDwell: tyres.frictionCoefficient 0.37 gives at most 0.37 g; FMVSS 126's A is the steer for 0.3 g, found from a line fitted up to 0.375 g",
    );
    const stiff = labSetup(
      'corvette',
      { steering: { maxAngleRad: 0.05 }, tyres: { corneringStiffnessFront: 1 } },
      0.002,
    );
    expect(() => runSineWithDwellTest(stiff, cfgOf(stiff))).toThrow(LabError);
    expect(() => runSineWithDwellTest(stiff, cfgOf(stiff))).toThrow(
      /^sineWithDwell: slowly increasing steer: the car never reached the fit band$/,
    );
  });

  it('μ = 0.375 exactly is enough for the band (the test is μ < 0.375)', () => {
    const edge = labSetup('corvette', { tyres: { frictionCoefficient: 0.375 } }, 0.004);
    let message = '';
    try {
      runSineWithDwellTest(edge, cfgOf(edge));
    } catch (e) {
      message = (e as Error).message;
    }
    expect(message).not.toMatch(/gives at most/);
  });
});
