/**
 * The coast-down (src/lab/coast-down.ts; issue 26, mutation testing) on the lecture's car, whose
 * coast has a closed form: in neutral m·dv/dt = −(B·v + C·v²), so the time from v0 to v is
 * t = (m/B)·ln((1 + B/(C·v))/(1 + B/(C·v0))) (with C = 0: v = v0·e^(−B·t/m)). The speed record
 * (every 0.1 s), the road load by central differences, the fit's least-squares conditions,
 * the series' thinning, the progress and the refusals are worked out by hand from the steps
 * the run drove (the trace hook).
 */
import { describe, expect, it } from 'vitest';
import { COAST_FROM_MPS, COAST_TO_MPS, runCoastDown } from '../../src/lab/coast-down';
import { LabError } from '../../src/lab/types';
import { cfgOf, labSetup } from './helpers';
import { recordingHooks, six } from './recording-hooks';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';

const V0 = 120 / 3.6;
const V1 = 15 / 3.6;

function fly(patch: ParamPatch, dt: number) {
  const setup = labSetup('lecture-basic', patch, dt);
  const rec = recordingHooks();
  const out = runCoastDown(setup, cfgOf(setup), rec.hooks);
  return { out, rows: rec.rows, progress: rec.progress, m: setup.params.chassis.massKg };
}

/** The record by hand: t = 0 and v0, then every `every`-th step's time and speed. */
function samples(rows: { t: number; v: number }[], every: number) {
  const ts = [0];
  const vs = [V0];
  for (let i = every; i <= rows.length; i += every) {
    ts.push(rows[i - 1]!.t);
    vs.push(rows[i - 1]!.v);
  }
  return { ts, vs };
}

/** The road load by central differences at the inner samples. */
function loads(ts: number[], vs: number[], m: number) {
  const v: number[] = [];
  const f: number[] = [];
  for (let k = 1; k + 1 < vs.length; k++) {
    v.push(vs[k]!);
    f.push((-m * (vs[k + 1]! - vs[k - 1]!)) / (ts[k + 1]! - ts[k - 1]!));
  }
  return { v, f };
}

describe('runCoastDown, a short coast (B = 200, C = 5, m = 500 kg)', () => {
  const patch = { aero: { dragCoefficient: 5, rollingResistance: 200 }, chassis: { massKg: 500 } };
  // Flown inside each test: Stryker switches a mutant on only for the tests.
  const short = () => {
    const run = fly(patch, 0.01);
    return { ...run, ...samples(run.rows, 10), r: run.out.results as Record<string, number> };
  };

  it('starts at 120 km/h, samples every 0.1 s and stops at the first sample under 15 km/h', () => {
    const { out, rows, progress, m, ts, vs, r } = short();
    expect(COAST_FROM_MPS).toBe(V0);
    expect(COAST_TO_MPS).toBe(V1);
    rows.forEach((row, i) => expect(row.t).toBeCloseTo((i + 1) * 0.01, 12));
    expect(rows.length % 10).toBe(0);
    expect(vs.at(-1)!).toBeLessThan(V1);
    expect(vs.at(-2)!).toBeGreaterThanOrEqual(V1);
    // The closed form's time to 15 km/h: 2.5·ln((1 + 40/v1)/(1 + 40/v0)) ≈ 3.9 s.
    const tEnd = (m / 200) * Math.log((1 + 200 / (5 * V1)) / (1 + 200 / (5 * V0)));
    expect(r.coastTimeS).toBe(ts.at(-1));
    expect(r.coastTimeS).toBeGreaterThan(tEnd - 0.02);
    expect(r.coastTimeS).toBeLessThan(tEnd + 0.12);
    expect(out.series.coast).toEqual({ tS: ts.map(six), speedKmh: vs.map((v) => six(v * 3.6)) });
    expect(progress).toEqual(vs.slice(1).map((v) => (V0 - v) / (V0 - V1)));
  });

  it('differentiates the record centrally and fits A + B·v + C·v² by least squares', () => {
    const { out, m, ts, vs, r } = short();
    const { v, f } = loads(ts, vs, m);
    const fit = (x: number) =>
      r.roadLoadA_N! + r.roadLoadB_NsPerM! * x + r.roadLoadC_Ns2PerM2! * x * x;
    // Least squares: the residuals are orthogonal to 1, v and v².
    for (const p of [0, 1, 2]) {
      const dot = v.reduce((s, x, i) => s + (f[i]! - fit(x)) * x ** p, 0);
      const scale = v.reduce((s, x, i) => s + Math.abs(f[i]! * x ** p), 0);
      expect(Math.abs(dot) / scale).toBeLessThan(1e-9);
    }
    expect(Math.abs(r.roadLoadB_NsPerM! / 200 - 1)).toBeLessThan(0.02);
    expect(Math.abs(r.roadLoadC_Ns2PerM2! / 5 - 1)).toBeLessThan(0.02);
    expect(r.equivalentMassKg).toBe(500);
    expect(out.series.roadLoad).toEqual({
      speedKmh: v.map((x) => six(x * 3.6)),
      forceN: f.map(six),
      fitN: v.map((x) => six(fit(x))),
    });
    expect(out.theory).toEqual({ roadLoadA_N: 0, roadLoadB_NsPerM: 200, roadLoadC_Ns2PerM2: 5 });
  });
});

describe('runCoastDown’s series thinning (the lecture car: about 170 s, 1700 samples)', () => {
  it('keeps every ⌈n/400⌉-th sample of the record and of the road load', () => {
    const { out, rows, m } = fly({}, 0.02);
    const { ts, vs } = samples(rows, 5);
    const { v, f } = loads(ts, vs, m);
    const thinT = Math.ceil(ts.length / 400);
    const thin = Math.ceil(v.length / 400);
    expect(thinT).toBeGreaterThan(2);
    const pick = <T>(xs: T[], every: number) => xs.filter((_, i) => i % every === 0);
    expect(out.series.coast).toEqual({
      tS: pick(ts, thinT).map(six),
      speedKmh: pick(vs, thinT).map((x) => six(x * 3.6)),
    });
    expect(out.series.roadLoad!.speedKmh).toEqual(pick(v, thin).map((x) => six(x * 3.6)));
    expect(out.series.roadLoad!.forceN).toEqual(pick(f, thin).map(six));
  });
});

describe('runCoastDown, edge cases', () => {
  it('a coast that never reaches 15 km/h ends at 1800 s, on v0·e^(−B·t/m) (drag off)', () => {
    const patch = {
      model: { drag: false },
      aero: { rollingResistance: 0.5 },
      chassis: { massKg: 10000 },
    };
    const { out, rows } = fly(patch, 0.05);
    expect(rows.length).toBe(36000);
    const r = out.results as Record<string, number>;
    expect(r.coastTimeS).toBeCloseTo(1800, 9);
    expect(rows.at(-1)!.v).toBeCloseTo(V0 * Math.exp((-0.5 * 1800) / 10000), 5);
    expect(Math.abs(r.roadLoadB_NsPerM! / 0.5 - 1)).toBeLessThan(0.01);
    expect(out.theory).toEqual({ roadLoadA_N: 0, roadLoadB_NsPerM: 0.5, roadLoadC_Ns2PerM2: 0 });
  });

  it('drag alone (rolling resistance off) follows v = v0/(1 + C·v0·t/m)', () => {
    const patch = {
      model: { rollingResistance: false },
      aero: { dragCoefficient: 5 },
      chassis: { massKg: 500 },
    };
    const { out, rows } = fly(patch, 0.01);
    const t = (500 / 5) * (1 / V1 - 1 / V0);
    expect(rows.at(-1)!.t).toBeGreaterThan(t - 0.01);
    expect(rows.at(-1)!.t).toBeLessThan(t + 0.11);
    expect(Math.abs((out.results.roadLoadC_Ns2PerM2 as number) / 5 - 1)).toBeLessThan(0.02);
  });

  it('three inner samples: the quadratic goes through them', () => {
    // One-second steps (each a sample): 120, 44, 25.4, 16.0, 10.5 km/h.
    const { out, rows, m } = fly(
      { aero: { dragCoefficient: 5, rollingResistance: 150 }, chassis: { massKg: 500 } },
      1,
    );
    const { ts, vs } = samples(rows, 1);
    const { v, f } = loads(ts, vs, m);
    expect(v).toHaveLength(3);
    const r = out.results as Record<string, number>;
    v.forEach((x, i) =>
      expect(r.roadLoadA_N! + r.roadLoadB_NsPerM! * x + r.roadLoadC_Ns2PerM2! * x * x).toBeCloseTo(
        f[i]!,
        6,
      ),
    );
  });

  it('two inner samples: no fit (null), the series’ fit NaN', () => {
    const { out } = fly(
      { aero: { dragCoefficient: 5, rollingResistance: 200 }, chassis: { massKg: 500 } },
      1,
    );
    expect(out.results.roadLoadA_N).toBeNull();
    expect(out.results.roadLoadB_NsPerM).toBeNull();
    expect(out.results.roadLoadC_Ns2PerM2).toBeNull();
    expect(out.series.roadLoad!.fitN).toEqual([NaN, NaN]);
    expect(out.series.roadLoad!.speedKmh).toHaveLength(2);
  });

  it('refuses a car without road load, saying why; either load alone will do', () => {
    const msg =
      /^coastDown: no road load to measure: drag and rolling resistance are both off or 0$/;
    for (const patch of [
      { model: { drag: false, rollingResistance: false } },
      { model: { drag: false }, aero: { rollingResistance: 0 } },
      { model: { rollingResistance: false }, aero: { dragCoefficient: 0 } },
      { aero: { dragCoefficient: 0, rollingResistance: 0 } },
    ]) {
      const setup = labSetup('lecture-basic', patch, 0.05);
      expect(() => runCoastDown(setup, cfgOf(setup))).toThrow(LabError);
      expect(() => runCoastDown(setup, cfgOf(setup))).toThrow(msg);
    }
    const dragOnly = labSetup(
      'lecture-basic',
      { aero: { rollingResistance: 0, dragCoefficient: 5 } },
      0.05,
    );
    expect(runCoastDown(dragOnly, cfgOf(dragOnly)).results.coastTimeS).toBeGreaterThan(0);
    const rrOnly = labSetup(
      'lecture-basic',
      { aero: { rollingResistance: 200, dragCoefficient: 0 } },
      0.05,
    );
    expect(runCoastDown(rrOnly, cfgOf(rrOnly)).results.coastTimeS).toBeGreaterThan(0);
  });
});
