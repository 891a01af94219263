import { describe, expect, test } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { curveTorqueNm } from '../../packages/car-physics-engine/src/physics/engine';
import {
  MODEL_CHAPTERS,
  PRESETS,
  findPreset,
  presetParams,
} from '../../packages/car-physics-engine/src/physics/presets';
import { defaultParams } from '../../packages/car-physics-engine/src/physics/schema';
import { presetNotes } from '../../packages/car-physics-engine/src/physics/preset-text';
import {
  applyPatch,
  checkParamRelations,
  parseParamPatch,
} from '../../packages/car-physics-engine/src/physics/validate';
import { ScenarioRun } from '../../packages/car-physics-engine/src/sim/runner';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';

const RPM_TO_RADPS = (2 * Math.PI) / 60;

/** Peak power over the curve, W, sampled every 10 rpm up to the redline. */
function peakPowerW(id: string): { watts: number; rpm: number } {
  const p = presetParams(id);
  const cfg = compileConfig(p);
  let best = { watts: 0, rpm: 0 };
  for (let rpm = p.engine.idleRpm; rpm <= p.engine.redlineRpm; rpm += 10) {
    const w = curveTorqueNm(cfg, rpm) * rpm * RPM_TO_RADPS;
    if (w > best.watts) best = { watts: w, rpm };
  }
  return best;
}

/** Time from rest to `kmh` at full throttle, s (NaN if not reached in 30 s). */
function timeTo(id: string, kmh: number): number {
  const run = new ScenarioRun(
    parseScenario({ preset: id, duration: 30, dt: 0.002, controls: [{ t: 0, throttle: 1 }] }),
  );
  while (!run.done) {
    run.advance();
    if (run.state.vLongMps >= kmh / 3.6) return run.state.timeS;
  }
  return Number.NaN;
}

/** Largest body sideslip angle, rad, over 6 s of a steady steer at 20 m/s in third. */
function peakSideslipRad(id: string, steer: number): number {
  const run = new ScenarioRun(
    parseScenario({
      preset: id,
      duration: 6,
      dt: 0.004,
      initial: { speed: 20, gear: 3 },
      controls: [{ t: 0, throttle: 0.4, steer }],
    }),
  );
  let peak = 0;
  while (!run.done) {
    run.advance();
    const s = run.state;
    peak = Math.max(peak, Math.abs(Math.atan2(s.vLatMps, Math.abs(s.vLongMps))));
  }
  return peak;
}

describe('presets', () => {
  test('the required presets exist, with unique ids and documented sources', () => {
    const ids = PRESETS.map((p) => p.id);
    expect(new Set(ids).size).toBe(ids.length);
    for (const id of ['corvette', 'lecture-basic', 'hatchback', 'rally-gravel']) {
      expect(ids).toContain(id);
    }
    for (const p of PRESETS) {
      expect(p.name.length).toBeGreaterThan(0);
      expect(presetNotes(p.id).description.length).toBeGreaterThan(20);
      expect(presetNotes(p.id).source.length).toBeGreaterThan(40);
    }
  });

  test('every preset is a valid patch on the defaults', () => {
    for (const p of PRESETS) {
      const clean = parseParamPatch(p.patch, `preset ${p.id}`);
      const params = applyPatch(defaultParams(), clean);
      expect(() => checkParamRelations(params)).not.toThrow();
      expect(presetParams(p.id)).toEqual(params);
    }
  });

  test('the corvette is the defaults, and lecture-basic keeps its meaning', () => {
    expect(presetParams('corvette')).toEqual(defaultParams());
    expect(findPreset('lecture-basic')?.patch).toEqual({
      model: {
        drive: 'constantForce',
        wheels: 'rolling',
        brakes: 'constantForce',
        weightTransfer: false,
        lateral: 'kinematic',
        drag: true,
        rollingResistance: true,
        frictionCircle: false,
        tyre: 'lecture',
      },
    });
  });

  test('the hatchback is light and front-wheel drive', () => {
    const p = presetParams('hatchback');
    expect(p.drivetrain.layout).toBe('fwd');
    expect(p.chassis.massKg).toBeLessThan(1100);
    // Front-heavy: the front axle carries W·c/L, more than half.
    expect(
      p.chassis.cgToRearAxleM / (p.chassis.cgToFrontAxleM + p.chassis.cgToRearAxleM),
    ).toBeGreaterThan(0.55);
  });

  test('the rally car is all-wheel drive on a low-μ surface with soft tyre curves', () => {
    const p = presetParams('rally-gravel');
    const street = presetParams('corvette');
    expect(p.drivetrain.layout).toBe('awd');
    expect(p.tyres.frictionCoefficient).toBeLessThanOrEqual(0.6);
    // Peak at a larger slip than on tarmac: μ / C is the slip where the force saturates.
    const peakSlip = (q: typeof p): number =>
      q.tyres.frictionCoefficient / q.tyres.tractionStiffness;
    const peakAngle = (q: typeof p): number =>
      q.tyres.frictionCoefficient / q.tyres.corneringStiffnessFront;
    expect(peakSlip(p)).toBeGreaterThan(2 * peakSlip(street));
    expect(peakAngle(p)).toBeGreaterThan(2 * peakAngle(street));
  });

  // The source strings quote published figures; the curves must honour them.
  test.each([
    // id, peak torque N·m at rpm, published power W at rpm
    ['hatchback', 153, 3500, 82_000, 5800],
    ['rally-gravel', 407, 4000, 224_000, 6000],
  ] as const)('%s: torque curve matches the published peaks', (id, nm, nmRpm, watts, wRpm) => {
    const cfg = compileConfig(presetParams(id));
    expect(curveTorqueNm(cfg, nmRpm)).toBe(nm);
    const curve = presetParams(id).engine.torqueCurve;
    expect(Math.max(...curve.map((pt) => pt[1]))).toBe(nm);
    expect(curveTorqueNm(cfg, wRpm) * wRpm * RPM_TO_RADPS).toBeCloseTo(watts, -3);
    const peak = peakPowerW(id);
    expect(peak.watts).toBeLessThan(watts * 1.02);
    expect(Math.abs(peak.rpm - wRpm)).toBeLessThanOrEqual(300);
  });

  test('the hatchback accelerates like the real car (0–100 km/h ≈ 8–9 s, published 8.2 s)', () => {
    const t = timeTo('hatchback', 100);
    expect(t).toBeGreaterThan(7);
    expect(t).toBeLessThan(10.5);
  });

  test('on gravel the rally car slides more than the corvette under the same input', () => {
    for (const steer of [0.1, 0.3]) {
      expect(peakSideslipRad('rally-gravel', steer)).toBeGreaterThan(
        1.5 * peakSideslipRad('corvette', steer),
      );
    }
  });
});

describe('model chapters', () => {
  test('the ladder starts at lecture-basic, passes the full (default) model and ends on the MF tyre', () => {
    expect(MODEL_CHAPTERS[0]!.model).toEqual(presetParams('lecture-basic').model);
    const full = MODEL_CHAPTERS.findIndex((c) => c.id === 'friction-circle');
    expect(MODEL_CHAPTERS[full]!.model).toEqual(defaultParams().model);
    expect(MODEL_CHAPTERS[MODEL_CHAPTERS.length - 1]!.model).toEqual({
      ...defaultParams().model,
      tyre: 'magicFormula',
    });
  });

  test('each chapter is valid and switches something on relative to the one before', () => {
    for (const [i, ch] of MODEL_CHAPTERS.entries()) {
      expect(() => parseParamPatch({ model: ch.model })).not.toThrow();
      if (i === 0) continue;
      const before = MODEL_CHAPTERS[i - 1]!.model;
      const diff = Object.keys(ch.model).filter(
        (k) => ch.model[k as keyof typeof ch.model] !== before[k as keyof typeof before],
      );
      expect(diff.length).toBeGreaterThan(0);
    }
    expect(new Set(MODEL_CHAPTERS.map((c) => c.id)).size).toBe(MODEL_CHAPTERS.length);
  });
});
