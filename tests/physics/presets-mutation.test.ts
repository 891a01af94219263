/**
 * Mutation tests of presets.ts and preset-text.ts (issue 26): each preset's numbers against
 * what its notes (PRESET_NOTES, the sources it cites) say they are, with the hand arithmetic the
 * notes give (860 + 80 kg, the wheelbase b + c, the share of weight on the front c/L, power at
 * the rated rpm, the clutch at 1.5 × the peak torque, the brakes against μ·m·g·r); the model
 * chapters against what each one says it adds and the JSDoc's claims (the first is the
 * "lecture-basic" preset's model, the friction circle's the default one, the last adds the
 * Magic Formula tyre); names and notes non-empty and naming the car they describe.
 *
 * The presets are data built when their module loads, which Stryker 9.6.1's vitest runner does
 * not switch a mutant on for under --testFiles (stryker-js issue #6144), so every test imports
 * the modules afresh inside its own body.
 */
import { describe, expect, it, vi } from 'vitest';

async function fresh(): Promise<{
  presets: typeof import('../../packages/car-physics-engine/src/physics/presets');
  notes: typeof import('../../packages/car-physics-engine/src/physics/preset-text');
  schema: typeof import('../../packages/car-physics-engine/src/physics/schema');
}> {
  vi.resetModules();
  const presets = await import('../../packages/car-physics-engine/src/physics/presets');
  const notes = await import('../../packages/car-physics-engine/src/physics/preset-text');
  const schema = await import('../../packages/car-physics-engine/src/physics/schema');
  return { presets, notes, schema };
}

const G = 9.81;

/** The torque at rpm on a curve of [rpm, N·m] points (only at its points). */
function at(curve: readonly (readonly number[])[], rpm: number): number | undefined {
  return curve.find((p) => p[0] === rpm)?.[1];
}

/** kW at rpm from N·m. */
const kw = (nm: number, rpm: number): number => (nm * rpm * 2 * Math.PI) / 60 / 1000;

/** The chapter-1 switches as the lecture-basic preset's description lists them. */
const CHAPTER_1 = {
  drive: 'constantForce',
  wheels: 'rolling',
  brakes: 'constantForce',
  weightTransfer: false,
  lateral: 'kinematic',
  drag: true,
  rollingResistance: true,
  frictionCircle: false,
  tyre: 'lecture',
};

describe('presets', () => {
  it('lists the four presets, "corvette" first and the default', async () => {
    const { presets } = await fresh();
    expect(presets.PRESETS.map((p) => p.id)).toEqual([
      'corvette',
      'lecture-basic',
      'hatchback',
      'rally-gravel',
    ]);
    expect(presets.DEFAULT_PRESET).toBe('corvette');
    expect(presets.DEFAULT_PRESET).toBe(presets.PRESETS[0]!.id);
    for (const p of presets.PRESETS) {
      expect(presets.findPreset(p.id)).toBe(p);
      expect(p.name.length).toBeGreaterThan(10);
    }
    expect(new Set(presets.PRESETS.map((p) => p.name)).size).toBe(4);
    expect(presets.findPreset('nope')).toBeUndefined();
    expect(presets.findPreset('')).toBeUndefined();
    expect(() => presets.presetParams('nope')).toThrow('unknown preset "nope"');
  });

  it('names each car as its notes do', async () => {
    const { presets } = await fresh();
    const name = (id: string): string => presets.findPreset(id)!.name;
    expect(name('corvette')).toContain('Corvette C5');
    expect(name('corvette')).toContain('lecture');
    expect(name('lecture-basic')).toContain('chapter 1');
    expect(name('hatchback')).toContain('Golf GTI Mk1');
    expect(name('hatchback')).toContain('front-wheel-drive');
    expect(name('rally-gravel')).toContain('Impreza WRX STi');
    expect(name('rally-gravel')).toContain('gravel');
  });

  it('corvette is the schema defaults; lecture-basic the chapter-1 model on them', async () => {
    const { presets, schema } = await fresh();
    expect(presets.presetParams('corvette')).toEqual(schema.defaultParams());
    const basic = presets.presetParams('lecture-basic');
    expect(basic.model).toEqual(CHAPTER_1);
    expect({ ...basic, model: undefined }).toEqual({ ...schema.defaultParams(), model: undefined });
    // Fresh copies each time.
    const a = presets.presetParams('corvette');
    a.gearbox.ratios[0] = 9;
    expect(presets.presetParams('corvette').gearbox.ratios[0]).toBe(2.66);
  });

  it('hatchback: the Golf GTI Mk1 numbers of its notes', async () => {
    const { presets, schema } = await fresh();
    const p = presets.presetParams('hatchback');
    const d = schema.defaultParams();
    expect(p.chassis.massKg).toBe(860 + 80);
    expect(p.chassis.cgToFrontAxleM + p.chassis.cgToRearAxleM).toBeCloseTo(2.4, 10);
    // "about 61 % of the weight on the front wheels": W_f/W = c/L.
    expect(p.chassis.cgToRearAxleM / 2.4).toBeCloseTo(0.61, 2);
    expect(p.chassis.trackWidthM).toBe(1.39);
    expect(p.chassis.widthM).toBe(1.61);
    // Yaw inertia scaled as m·L²: 2500 × (940/1500) × (2.40/2.65)² ≈ 1300 kg·m².
    expect(p.chassis.yawInertiaKgM2 / (2500 * (940 / 1500) * (2.4 / 2.65) ** 2)).toBeCloseTo(1, 1);
    expect(p.chassis.cgHeightM).not.toBe(d.chassis.cgHeightM);
    expect(p.aero).toEqual({ dragCoefficient: 0.49, rollingResistance: 3.7 });
    expect(0.5 * 0.42 * 1.8 * 1.29).toBeCloseTo(p.aero.dragCoefficient, 2);
    expect(p.tyres.frictionCoefficient).toBe(0.9);
    expect(p.tyres.tractionStiffness).toBe(20);
    expect([p.tyres.corneringStiffnessFront, p.tyres.corneringStiffnessRear]).toEqual([16, 19]);
    expect(p.wheels.radiusM).toBe(0.28);
    expect(p.wheels.massKg).toBeLessThan(d.wheels.massKg);
    // 153 N·m at 3500 rpm (the peak) and 135 N·m at 5800 rpm, which is 82 kW.
    const curve = p.engine.torqueCurve;
    expect(at(curve, 3500)).toBe(153);
    expect(Math.max(...curve.map((q) => q[1]))).toBe(153);
    expect(at(curve, 5800)).toBe(135);
    expect(kw(135, 5800)).toBeCloseTo(82, 0);
    expect(curve.length).toBe(13);
    expect(p.engine.redlineRpm).toBe(curve[curve.length - 1]![0]);
    expect(p.engine.idleRpm).toBeLessThan(d.engine.idleRpm);
    expect(p.engine.brakingTorqueNm).toBeLessThan(d.engine.brakingTorqueNm);
    expect(p.engine.constantForceN).toBeLessThan(d.engine.constantForceN);
    expect(p.gearbox.ratios).toEqual([3.45, 2.12, 1.44, 1.13, 0.91]);
    expect(p.gearbox.differentialRatio).toBe(3.94);
    expect(p.gearbox.efficiency).toBe(0.85);
    // Clutch 1.5 × the peak torque.
    expect(p.gearbox.clutchMaxTorqueNm / (1.5 * 153)).toBeCloseTo(1, 2);
    expect(p.gearbox.upshiftRpm).toBeLessThan(p.engine.redlineRpm);
    expect(p.gearbox.downshiftRpm).toBeGreaterThan(d.gearbox.downshiftRpm);
    expect(p.gearbox.reverseRatio).not.toBe(d.gearbox.reverseRatio);
    expect(p.drivetrain.layout).toBe('fwd');
    // Brake torque locks the wheels on μ 0.9 with 20 % to spare.
    const lock = 0.9 * p.chassis.massKg * G * p.wheels.radiusM;
    expect(p.brakes.maxTorqueNm / lock).toBeGreaterThan(1.2);
    expect(p.brakes.maxTorqueNm / lock).toBeLessThan(1.4);
    expect(p.brakes.constantForceN).toBeLessThan(d.brakes.constantForceN);
    expect(p.brakes.handbrakeTorqueNm).toBeLessThan(d.brakes.handbrakeTorqueNm);
    expect(p.model).toEqual(d.model);
  });

  it('rally-gravel: the Impreza WRX STi on gravel of its notes', async () => {
    const { presets, schema } = await fresh();
    const p = presets.presetParams('rally-gravel');
    const d = schema.defaultParams();
    expect(p.chassis.massKg).toBe(1480);
    expect(p.chassis.cgToFrontAxleM + p.chassis.cgToRearAxleM).toBeCloseTo(2.525, 1);
    // "about 59 % of the weight on the front".
    expect(p.chassis.cgToRearAxleM / 2.53).toBeCloseTo(0.59, 2);
    expect(p.chassis.trackWidthM).toBe(1.49);
    expect(p.chassis.widthM).toBe(1.74);
    expect(p.chassis.cgHeightM).toBe(0.55);
    expect(p.chassis.yawInertiaKgM2).toBeLessThan(d.chassis.yawInertiaKgM2);
    expect(p.aero.dragCoefficient).toBe(0.47);
    expect(0.5 * 0.35 * 2.1 * 1.29).toBeCloseTo(p.aero.dragCoefficient, 2);
    expect(p.aero.rollingResistance).toBe(14.5);
    expect(p.tyres.frictionCoefficient).toBe(0.55);
    expect(p.tyres.tractionStiffness).toBe(5.5);
    expect([p.tyres.corneringStiffnessFront, p.tyres.corneringStiffnessRear]).toEqual([4.6, 5]);
    // The slopes from where the peak lies: slope = μ / peak slip (10 %, 7°, 6.3°).
    expect(p.tyres.frictionCoefficient / p.tyres.tractionStiffness).toBeCloseTo(0.1, 2);
    expect(
      ((p.tyres.frictionCoefficient / p.tyres.corneringStiffnessFront) * 180) / Math.PI,
    ).toBeCloseTo(6.85, 1);
    expect([p.tyres.mfLongB, p.tyres.mfLongC, p.tyres.mfLongE]).toEqual([10, 1.5, 0.5]);
    expect([p.tyres.mfLatB, p.tyres.mfLatC, p.tyres.mfLatE]).toEqual([9, 1.3, -0.5]);
    expect(p.tyres.loadSensitivity).toBe(0.1);
    // F_z0 3600 N, the mean static wheel load m·g/4.
    expect(p.tyres.nominalLoadN / ((1480 * G) / 4)).toBeCloseTo(1, 1);
    expect(p.model).toEqual({ ...d.model, tyre: 'magicFormula' });
    expect(p.wheels.radiusM).toBe(0.32);
    expect(p.wheels.massKg).toBeLessThan(d.wheels.massKg);
    const curve = p.engine.torqueCurve;
    expect(at(curve, 4000)).toBe(407);
    expect(Math.max(...curve.map((q) => q[1]))).toBe(407);
    expect(at(curve, 6000)).toBe(356);
    expect(kw(356, 6000)).toBeCloseTo(224, 0);
    expect(curve.length).toBe(13);
    expect(p.engine.redlineRpm).toBe(curve[curve.length - 1]![0]);
    expect(p.engine.idleRpm).toBeLessThan(d.engine.idleRpm);
    expect(p.engine.brakingTorqueNm).toBeGreaterThan(d.engine.brakingTorqueNm);
    expect(p.gearbox.ratios).toEqual([3.636, 2.375, 1.761, 1.346, 0.971, 0.756]);
    expect(p.gearbox.reverseRatio).toBe(3.545);
    expect(p.gearbox.differentialRatio).toBe(3.9);
    expect(p.gearbox.efficiency).toBe(0.8);
    expect(p.gearbox.clutchMaxTorqueNm / (1.5 * 407)).toBeCloseTo(1, 2);
    expect(p.gearbox.upshiftRpm).toBeLessThan(p.engine.redlineRpm);
    expect(p.gearbox.downshiftRpm).toBeGreaterThan(d.gearbox.downshiftRpm);
    expect(p.drivetrain.layout).toBe('awd');
    // Brakes that lock the wheels on μ 0.55 with margin; a stronger (hydraulic) handbrake.
    const lock = 0.55 * p.chassis.massKg * G * p.wheels.radiusM;
    expect(p.brakes.maxTorqueNm / lock).toBeGreaterThan(1.2);
    expect(p.brakes.handbrakeTorqueNm).toBeGreaterThan(d.brakes.handbrakeTorqueNm);
    expect(p.brakes.constantForceN).toBeLessThan(d.brakes.constantForceN);
  });

  it('names the preset in the error of a patch that no longer validates', async () => {
    const { presets } = await fresh();
    const patch = presets.findPreset('hatchback')!.patch as Record<string, Record<string, unknown>>;
    patch.chassis!.massKg = -1;
    expect(() => presets.presetParams('hatchback')).toThrow(/preset hatchback\.chassis\.massKg/);
  });
});

describe('model chapters', () => {
  it('build up the model one chapter at a time, as each says it adds', async () => {
    const { presets, schema } = await fresh();
    const ch = presets.MODEL_CHAPTERS;
    expect(ch.map((c) => c.id)).toEqual([
      'basic',
      'weight-transfer',
      'engine',
      'slip-ratio',
      'high-speed-curves',
      'friction-circle',
      'magic-formula',
    ]);
    // What each chapter's "adds" names, switch by switch.
    const adds: Record<string, unknown>[] = [
      {},
      { weightTransfer: true },
      { drive: 'engine' },
      { wheels: 'slip', brakes: 'torque' },
      { lateral: 'blend' },
      { frictionCircle: true },
      { tyre: 'magicFormula' },
    ];
    let model: Record<string, unknown> = { ...CHAPTER_1 };
    for (let i = 0; i < ch.length; i++) {
      model = { ...model, ...adds[i] };
      expect(ch[i]!.model, ch[i]!.id).toEqual(model);
      expect(ch[i]!.title.length).toBeGreaterThan(5);
      expect(ch[i]!.adds.length).toBeGreaterThan(20);
    }
    expect(new Set(ch.map((c) => c.title)).size).toBe(ch.length);
    expect(ch[0]!.model).toEqual(presets.presetParams('lecture-basic').model);
    expect(ch[5]!.model).toEqual(schema.defaultParams().model);
    expect(ch[6]!.title).toContain('Magic Formula');
    expect(ch[5]!.title).toContain('Friction circle');
    expect(ch[0]!.title).toBe('Basic linear dynamics');
    expect(ch[1]!.adds).toContain('W_f = (c/L)·W − (h/L)·m·a');
  });
});

describe('preset notes', () => {
  it('give every preset a description and sources naming what it is', async () => {
    const { presets, notes } = await fresh();
    expect(Object.keys(notes.PRESET_NOTES)).toEqual(presets.PRESETS.map((p) => p.id));
    for (const p of presets.PRESETS) {
      const n = notes.presetNotes(p.id);
      expect(n).toBe(notes.PRESET_NOTES[p.id]);
      expect(n.description.length, p.id).toBeGreaterThan(40);
      expect(n.source.length, p.id).toBeGreaterThan(40);
    }
    const n = notes.PRESET_NOTES;
    expect(n.corvette!.source).toContain('Car Physics for Games');
    expect(n['lecture-basic']!.description).toContain('Constant drive force');
    expect(n['lecture-basic']!.source).toContain("lecture's first chapter");
    const hatch = presets.presetParams('hatchback');
    expect(n.hatchback!.description).toContain(`${hatch.chassis.massKg} kg front-driven`);
    expect(n.hatchback!.source).toContain('VW Golf GTI Mk1');
    const rally = presets.presetParams('rally-gravel');
    expect(n['rally-gravel']!.description).toContain(`${rally.chassis.massKg} kg four-wheel-drive`);
    expect(n['rally-gravel']!.description).toContain('Magic Formula');
    expect(n['rally-gravel']!.source).toContain('Subaru Impreza WRX STi');
  });

  it('presetNotes throws for an id that is not a preset', async () => {
    const { notes } = await fresh();
    expect(() => notes.presetNotes('nope')).toThrow('no preset nope');
    expect(() => notes.presetNotes('toString')).toThrow('no preset toString');
  });
});
