import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { loadSensitiveMu } from '../../packages/car-physics-engine/src/physics/magic-formula';
import { defaultParams } from '../../packages/car-physics-engine/src/physics/schema';
import {
  DEG_PER_RAD,
  chartReference,
  latForcePerLoad,
  longForcePerLoad,
  sampleTyreCurves,
} from '../../src/telemetry/reference';

describe('chart reference values', () => {
  it('static loads: W_f = c/L·m·g, W_r = b/L·m·g (defaults: b = 1.3, c = 1.35, 1500 kg)', () => {
    const ref = chartReference(defaultParams());
    expect(ref.weightN).toBeCloseTo(1500 * 9.81, 9);
    expect(ref.staticFrontN).toBeCloseTo((1.35 / 2.65) * 1500 * 9.81, 9); // 7496.0 N
    expect(ref.staticRearN).toBeCloseTo((1.3 / 2.65) * 1500 * 9.81, 9); // 7218.4 N
    expect(ref.staticFrontN + ref.staticRearN).toBeCloseTo(ref.weightN, 9);
  });

  it('tyre peaks: σ = μ/C_t, α = μ/C_a front and rear', () => {
    const p = defaultParams();
    p.tyres.frictionCoefficient = 1.5;
    p.tyres.tractionStiffness = 30;
    p.tyres.corneringStiffnessFront = 20;
    p.tyres.corneringStiffnessRear = 25;
    const ref = chartReference(p);
    expect(ref.peakSlipRatio).toBeCloseTo(0.05, 15);
    expect(ref.peakSlipAngleFrontRad).toBeCloseTo(0.075, 15);
    expect(ref.peakSlipAngleRearRad).toBeCloseTo(0.06, 15);
    expect(ref.accelRangeG).toBe(2);
    expect(ref.redlineRpm).toBe(p.engine.redlineRpm);
    expect(ref.gearCount).toBe(6);
  });

  it('the curves are the clamped linear tyre law, saturating at the peak', () => {
    const p = defaultParams(); // μ = 1, C_t = 22, C_a = 26 / 28
    expect(longForcePerLoad(p, 0.02)).toBeCloseTo(0.44, 12);
    expect(longForcePerLoad(p, -0.02)).toBeCloseTo(-0.44, 12);
    expect(longForcePerLoad(p, 1 / 22)).toBeCloseTo(1, 12);
    expect(longForcePerLoad(p, 0.3)).toBe(1);
    expect(longForcePerLoad(p, 0.99 / 22)).toBeLessThan(1);
    // F_y = −C_a·W·α while it grips, −μ·W·sign(α) beyond the peak.
    expect(latForcePerLoad(p, 26, 0.01)).toBeCloseTo(-0.26, 12);
    expect(latForcePerLoad(p, 26, 0.2)).toBeCloseTo(-1, 12);
    expect(latForcePerLoad(p, 28, -0.2)).toBeCloseTo(1, 12);
  });

  it('samples the curves symmetrically over ±span × peak', () => {
    const p = defaultParams();
    const ref = chartReference(p);
    const n = 5;
    const a = [0, 1, 2, 3, 4].map(() => new Float64Array(n));
    sampleTyreCurves(p, ref, 4, a[0]!, a[1]!, a[2]!, a[3]!, a[4]!);
    const [lx, ly, ax, af, ar] = a;
    expect(Array.from(lx!)).toEqual(
      [-4 / 22, -2 / 22, 0, 2 / 22, 4 / 22].map((v) => expect.closeTo(v, 12)),
    );
    expect(Array.from(ly!)).toEqual([-1, -1, 0, 1, 1]);
    const aMaxDeg = 4 * (1 / 26) * DEG_PER_RAD; // the front peak is the wider one
    expect(ax![4]).toBeCloseTo(aMaxDeg, 12);
    expect(af![3]).toBeCloseTo(-1, 12); // 2 × the front peak: saturated
    expect(ar![2]).toBeCloseTo(0, 15);
    expect(ar![0]).toBeCloseTo(1, 12);
  });
});

describe('the tyre charts with the Magic Formula tyre', () => {
  const mfParams = () => {
    const p = defaultParams();
    p.model.tyre = 'magicFormula';
    return p;
  };

  it('mark the curve’s own peak (the compiled config’s), not the lecture tyre’s μ/C', () => {
    const p = mfParams();
    const cfg = compileConfig(p);
    const ref = chartReference(p);
    expect(ref.tyre).toBe('magicFormula');
    expect(ref.peakSlipRatio).toBe(cfg.mfLong.peakSlip);
    expect(ref.peakSlipAngleFrontRad).toBe(cfg.mfLat.peakSlip);
    expect(ref.peakSlipAngleRearRad).toBe(cfg.mfLat.peakSlip);
    expect(ref.peakSlipRatio).not.toBeCloseTo(
      p.tyres.frictionCoefficient / p.tyres.tractionStiffness,
      3,
    );
    // At the static wheel load: F/W = μ(W)·sin(C·atan(B·x − E(B·x − atan B·x))) at the peak.
    const t = p.tyres;
    const w = ref.weightN / 4;
    const mu = loadSensitiveMu(t.frictionCoefficient, t.loadSensitivity, t.nominalLoadN, w);
    const { b, c, e, peakSlip } = cfg.mfLong;
    const bx = b * peakSlip;
    expect(ref.peakForceLong).toBeCloseTo(
      mu * Math.sin(c * Math.atan(bx - e * (bx - Math.atan(bx)))),
      12,
    );
  });

  it('draw the Magic Formula curve: it rises to the peak, and falls after it', () => {
    const p = mfParams();
    p.tyres.loadSensitivity = 0; // F/W = μ·g(x) at any load: the curve is exactly the shape × μ
    const cfg = compileConfig(p);
    const ref = chartReference(p);
    const n = 401;
    const a = [0, 1, 2, 3, 4].map(() => new Float64Array(n));
    sampleTyreCurves(p, ref, 5, a[0]!, a[1]!, a[2]!, a[3]!, a[4]!);
    const [lx, ly, ax, af, ar] = a as [
      Float64Array,
      Float64Array,
      Float64Array,
      Float64Array,
      Float64Array,
    ];
    const mu = p.tyres.frictionCoefficient;
    const { b, c, e } = cfg.mfLong;
    for (const i of [0, 50, 123, 200, 260, 400]) {
      const x = lx[i]!;
      const bx = b * x;
      expect(ly[i]).toBeCloseTo(mu * Math.sin(c * Math.atan(bx - e * (bx - Math.atan(bx)))), 12);
    }
    // The maximum of the sampled curve is at the marked peak (to the sampling step), it is
    // μ there, and beyond it the force falls: at 5 × the peak slip it is clearly lower.
    let iMax = 200;
    for (let i = 200; i < n; i++) if (ly[i]! > ly[iMax]!) iMax = i;
    expect(Math.abs(lx[iMax]! - ref.peakSlipRatio)).toBeLessThanOrEqual(
      lx[201]! - lx[200]! + 1e-12,
    );
    expect(ly[iMax]).toBeCloseTo(ref.peakForceLong, 3);
    expect(ly[n - 1]).toBeLessThan(0.97 * ly[iMax]!);
    for (let i = iMax + 1; i < n; i++) expect(ly[i]).toBeLessThanOrEqual(ly[i - 1]! + 1e-12);
    // Lateral: F_y opposes α, with the same shape front and rear (no load sensitivity here).
    expect(ax[n - 1]).toBeCloseTo(5 * cfg.mfLat.peakSlip * DEG_PER_RAD, 9);
    let jMin = 200;
    for (let i = 200; i < n; i++) if (af[i]! < af[jMin]!) jMin = i;
    expect(af[jMin]).toBeCloseTo(-ref.peakForceLatFront, 3);
    expect(af[n - 1]).toBeGreaterThan(0.97 * af[jMin]!);
    expect(Array.from(ar)).toEqual(Array.from(af));
  });

  it('with load sensitivity the curves are at the static loads: the heavier axle grips less per newton', () => {
    const p = mfParams();
    p.tyres.loadSensitivity = 0.3;
    p.chassis.cgToFrontAxleM = 1.0; // the front is the heavier axle (c > b)
    p.chassis.cgToRearAxleM = 1.65;
    const ref = chartReference(p);
    expect(ref.staticFrontN).toBeGreaterThan(ref.staticRearN);
    expect(ref.peakForceLatFront).toBeLessThan(ref.peakForceLatRear);
  });

  it('the lecture tyre keeps its saturating law and μ/C peaks', () => {
    const p = defaultParams();
    const ref = chartReference(p);
    expect(ref.tyre).toBe('lecture');
    expect(ref.peakForceLong).toBe(p.tyres.frictionCoefficient);
    expect(ref.peakSlipRatio).toBeCloseTo(
      p.tyres.frictionCoefficient / p.tyres.tractionStiffness,
      15,
    );
  });
});
