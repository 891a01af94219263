/**
 * Named starting points for the parameters. A preset is a patch on the schema's defaults
 * (the lecture's Corvette), so it names only what it changes.
 */
import { type CarParams, type ModelParams, type ParamPatch, defaultParams } from './schema';
import { applyPatch, parseParamPatch } from './validate';

export interface Preset {
  /** Identifier used by scenario files (`"preset": "corvette"`). */
  readonly id: string;
  readonly name: string;
  readonly description: string;
  /** Where the numbers come from. */
  readonly source: string;
  readonly patch: ParamPatch;
}

/** The model switches of the lecture's first chapter, basic linear dynamics. */
const CHAPTER_1_MODEL: ModelParams = {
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

export const PRESETS: readonly Preset[] = [
  {
    id: 'corvette',
    name: 'Corvette C5 (the lecture)',
    description:
      'Every chapter of the model on: engine, gearbox, slip ratio, weight transfer, blended turning.',
    source:
      'Marco Monster, "Car Physics for Games" (2003): mass, ratios, differential, efficiency, wheel radius, C_drag, C_rr and the LS1 torque curve; wheelbase 2.65 m and body width 1.87 m (73.6 in) of the real car (Chevrolet’s published C5 coupé dimensions).',
    patch: {},
  },
  {
    id: 'lecture-basic',
    name: 'Lecture chapter 1: basic linear dynamics',
    description:
      'Constant drive force × throttle, constant brake force, drag and rolling resistance, rolling wheels, kinematic turning, no weight transfer.',
    source: "The lecture's first chapter (eq. 1–6) with the Corvette's C_drag and C_rr.",
    patch: { model: { ...CHAPTER_1_MODEL } },
  },
  {
    id: 'hatchback',
    name: 'Light front-wheel-drive hatchback (Golf GTI Mk1 class)',
    description:
      'A 940 kg front-driven hatch on narrow street tyres: little power, easy wheelspin in first, understeer at the limit.',
    source:
      'Published specs of the 1983 VW Golf GTI Mk1 (1.8 l): 860 kg kerb + 80 kg driver; wheelbase 2.40 m; front track 1.39 m; body width 1.61 m; ' +
      'about 61 % of the weight on the front wheels; 112 PS (82 kW) at 5800 rpm and 153 N·m at 3500 rpm, so the curve is drawn ' +
      'through 153 N·m at 3500 and 135 N·m at 5800 (82 kW) with an estimated shape elsewhere; close-ratio 020 gearbox (code 2H) ' +
      '3.45 2.12 1.44 1.13 0.91, final drive 3.94; Cd 0.42 × A ≈ 1.8 m² → C_drag = ½·0.42·1.8·1.29 = 0.49; ' +
      'rolling resistance from a street tyre’s c_rr ≈ 0.012: c_rr·m·g = 110 N, matched by the linear model at 30 m/s → C_rr ≈ 3.7 ' +
      '(the lecture’s 12.8 is twice what this rule gives for the Corvette, as its author suspected); transverse transaxle ' +
      'without a bevel drive: efficiency 0.85 (estimate; manual transaxles are typically 0.85–0.9); 175/70 R13 tyres → ' +
      'rolling radius ≈ 0.28 m. ' +
      'Tyres: μ 0.9 for a 1980s street tyre on dry asphalt (a little under the lecture’s 1.0); a 70-series sidewall is softer ' +
      'than the Corvette’s, so C_a 16/19 per rad puts the lateral peak near 3° (front) and 2.7° (rear, stiffer: understeer); ' +
      'C_t 20 puts the traction peak near 4.5 % slip. Yaw inertia scaled from the lecture’s as m·L²: 2500 × (940/1500) × (2.40/2.65)² ≈ 1300 kg·m². ' +
      'Brake torque sized to lock the wheels on μ 0.9 with 20 % to spare (as the default does). ' +
      'Clutch capacity (with engine inertia only) 230 N·m, 1.5 × the peak torque (estimate, as the default’s 700 for the LS1).',
    patch: {
      chassis: {
        massKg: 940,
        yawInertiaKgM2: 1300,
        cgToFrontAxleM: 0.94,
        cgToRearAxleM: 1.46,
        cgHeightM: 0.52,
        trackWidthM: 1.39,
        widthM: 1.61,
      },
      aero: { dragCoefficient: 0.49, rollingResistance: 3.7 },
      tyres: {
        frictionCoefficient: 0.9,
        tractionStiffness: 20,
        corneringStiffnessFront: 16,
        corneringStiffnessRear: 19,
      },
      wheels: { radiusM: 0.28, massKg: 25 },
      engine: {
        torqueCurve: [
          [1000, 110],
          [1500, 125],
          [2000, 135],
          [2500, 143],
          [3000, 150],
          [3500, 153],
          [4000, 152],
          [4500, 149],
          [5000, 145],
          [5500, 140],
          [5800, 135],
          [6200, 122],
          [6500, 110],
        ],
        idleRpm: 900,
        redlineRpm: 6500,
        brakingTorqueNm: 25,
        constantForceN: 3100,
      },
      gearbox: {
        ratios: [3.45, 2.12, 1.44, 1.13, 0.91],
        reverseRatio: 3.17,
        differentialRatio: 3.94,
        efficiency: 0.85,
        upshiftRpm: 6000,
        downshiftRpm: 3000,
        clutchMaxTorqueNm: 230,
      },
      drivetrain: { layout: 'fwd' },
      brakes: { constantForceN: 6300, maxTorqueNm: 3000, handbrakeTorqueNm: 1500 },
    },
  },
  {
    id: 'rally-gravel',
    name: 'All-wheel-drive rally car on loose gravel (Impreza WRX STi class)',
    description:
      'A 1480 kg four-wheel-drive turbo car on gravel, on the Magic Formula tyre: low grip, tyre forces that peak at large slip and fade slowly past it, slides that the throttle and handbrake steer.',
    source:
      'Specs of the 2004 Subaru Impreza WRX STi (the base of the Group N rally cars); the power and torque were checked against ' +
      'a review, the mass, wheelbase, gear and final-drive ratios are as commonly quoted but not checked against a primary source: ' +
      '1480 kg kerb (3263 lb; a rally car ' +
      'strips the interior but adds a cage and a co-driver); wheelbase 2.525 m; track 1.49 m; body width 1.74 m (the GD STi’s wide arches, as commonly quoted); about 59 % of the weight on the front; ' +
      '300 hp (224 kW) at 6000 rpm and 407 N·m (300 lb·ft) at 4000 rpm, so the curve goes through 407 at 4000 and 356 at 6000 (224 kW), ' +
      'with the turbo’s lack of boost below 2500 rpm estimated; six-speed 3.636 2.375 1.761 1.346 0.971 0.756, reverse 3.545, ' +
      'final drive 3.90; Cd ≈ 0.35 × A ≈ 2.1 m² → C_drag = ½·0.35·2.1·1.29 ≈ 0.47; 205/65 R15 gravel tyres → radius ≈ 0.32 m; ' +
      'CG raised to 0.55 m by the gravel ride height. Gravel: loose gravel is tabulated at μ ≈ 0.4–0.7 (the schema notes 0.5), ' +
      'so μ 0.55; on a loose surface the tyre ploughs and the force keeps rising to large slip, so the slopes are set from where ' +
      'the peak lies, slope = μ / peak slip: C_t 5.5 → peak near 10 % slip, C_a 4.6 front / 5.0 rear per rad → peak near 7° ' +
      '(front) and 6.3° (rear); rolling resistance on loose gravel c_rr ≈ 0.03 (about 2.5 × asphalt’s): c_rr·m·g = 435 N, ' +
      'matched by the linear model at 30 m/s → C_rr ≈ 14.5; all-wheel drive adds a centre differential and a rear bevel drive ' +
      'to the transaxle’s losses: efficiency 0.8 (estimate). Brakes sized to lock the wheels on μ 0.55 with margin; ' +
      'a hydraulic handbrake. Magic Formula tyre (model.tyre): no published gravel fit was found, so its curves are shaped, ' +
      'not fitted, to what is reported of loose surfaces (a late, round peak and a slow fade): longitudinal B 10, C 1.5, ' +
      'E 0.5 (peak at 23 % slip, 0.87 of it when locked); lateral B 9, C 1.3 (the typical side-force shape factor of ' +
      'Bakker, Nyborg and Pacejka, SAE 870421), E −0.5 (peak near 14°); load sensitivity 0.1 about F_z0 3600 N, the mean ' +
      'static wheel load. The lecture tyre’s C_t and C_a above stay for switching back to it. ' +
      'Clutch capacity (with engine inertia only) 610 N·m, 1.5 × the peak torque (estimate).',
    patch: {
      chassis: {
        massKg: 1480,
        yawInertiaKgM2: 2250,
        cgToFrontAxleM: 1.04,
        cgToRearAxleM: 1.49,
        cgHeightM: 0.55,
        trackWidthM: 1.49,
        widthM: 1.74,
      },
      aero: { dragCoefficient: 0.47, rollingResistance: 14.5 },
      tyres: {
        frictionCoefficient: 0.55,
        tractionStiffness: 5.5,
        corneringStiffnessFront: 4.6,
        corneringStiffnessRear: 5,
        mfLongB: 10,
        mfLongC: 1.5,
        mfLongE: 0.5,
        mfLatB: 9,
        mfLatC: 1.3,
        mfLatE: -0.5,
        loadSensitivity: 0.1,
        nominalLoadN: 3600,
      },
      model: { tyre: 'magicFormula' },
      wheels: { radiusM: 0.32, massKg: 30 },
      engine: {
        torqueCurve: [
          [1000, 150],
          [1500, 190],
          [2000, 250],
          [2500, 330],
          [3000, 380],
          [3500, 400],
          [4000, 407],
          [4500, 400],
          [5000, 390],
          [5500, 375],
          [6000, 356],
          [6500, 320],
          [7000, 280],
        ],
        idleRpm: 800,
        redlineRpm: 7000,
        brakingTorqueNm: 60,
      },
      gearbox: {
        ratios: [3.636, 2.375, 1.761, 1.346, 0.971, 0.756],
        reverseRatio: 3.545,
        differentialRatio: 3.9,
        efficiency: 0.8,
        upshiftRpm: 6500,
        downshiftRpm: 3500,
        clutchMaxTorqueNm: 610,
      },
      drivetrain: { layout: 'awd' },
      brakes: { constantForceN: 8000, maxTorqueNm: 4000, handbrakeTorqueNm: 3000 },
    },
  },
];

/** The preset with this id, or undefined. */
export function findPreset(id: string): Preset | undefined {
  return PRESETS.find((p) => p.id === id);
}

/** The parameters of a preset (a fresh copy). Throws for an unknown id. */
export function presetParams(id: string): CarParams {
  const preset = findPreset(id);
  if (!preset) throw new Error(`unknown preset "${id}"`);
  return applyPatch(defaultParams(), parseParamPatch(preset.patch, `preset ${id}`));
}

/** The default preset's id. */
export const DEFAULT_PRESET = 'corvette';

/**
 * One step of the lecture's build-up: the model switches with this chapter and every one
 * before it on. Choosing the steps in order turns the basic linear model into the full one.
 */
export interface ModelChapter {
  /** Identifier (stable; used by the panel). */
  readonly id: string;
  /** Short title, after the lecture's section. */
  readonly title: string;
  /** What this step adds to the one before, in a sentence. */
  readonly adds: string;
  /** Every model switch at this step. */
  readonly model: ModelParams;
}

/**
 * The lecture's chapters as cumulative model switches, then the steps beyond the lecture. The
 * first equals the "lecture-basic" preset's model, the friction circle the default (Corvette)
 * model, and the last adds the Magic Formula tyre. Turning is kinematic from the
 * first step (the lecture's "curves at a low speed"), since the model has no straight-only
 * mode and a car that cannot steer is no use in a sandbox.
 */
export const MODEL_CHAPTERS: readonly ModelChapter[] = [
  {
    id: 'basic',
    title: 'Basic linear dynamics',
    adds: 'Traction = throttle × a constant force, drag, rolling resistance, a constant brake force; wheels just roll; kinematic turning (R = L / sin δ).',
    model: CHAPTER_1_MODEL,
  },
  {
    id: 'weight-transfer',
    title: 'Weight transfer',
    adds: 'Axle loads shift with acceleration (W_f = (c/L)·W − (h/L)·m·a), and the load sets what the tyres can transmit.',
    model: { ...CHAPTER_1_MODEL, weightTransfer: true },
  },
  {
    id: 'engine',
    title: 'Engine force',
    adds: 'Drive from the torque curve at the engine rpm through the gearbox and differential instead of a constant force.',
    model: { ...CHAPTER_1_MODEL, weightTransfer: true, drive: 'engine' },
  },
  {
    id: 'slip-ratio',
    title: 'Wheel angular velocity and slip ratio',
    adds: 'Each wheel spins up from its torques (drive − traction reaction − brake); the traction force follows the slip ratio, so wheels can spin and lock.',
    model: {
      ...CHAPTER_1_MODEL,
      weightTransfer: true,
      drive: 'engine',
      wheels: 'slip',
      brakes: 'torque',
    },
  },
  {
    id: 'high-speed-curves',
    title: 'Curves at a high speed',
    adds: 'Slip angles and lateral tyre forces turn the car above the blend speed (kinematic below it), so it can under- and oversteer.',
    model: {
      ...CHAPTER_1_MODEL,
      weightTransfer: true,
      drive: 'engine',
      wheels: 'slip',
      brakes: 'torque',
      lateral: 'blend',
    },
  },
  {
    id: 'friction-circle',
    title: 'Friction circle (beyond the lecture)',
    adds: 'Longitudinal and lateral forces share one grip limit μ·W, so braking or spinning the wheels in a turn costs cornering grip.',
    model: {
      ...CHAPTER_1_MODEL,
      weightTransfer: true,
      drive: 'engine',
      wheels: 'slip',
      brakes: 'torque',
      lateral: 'blend',
      frictionCircle: true,
    },
  },
  {
    id: 'magic-formula',
    title: 'Magic Formula tyre (beyond the lecture)',
    adds: 'Tyre forces follow Pacejka’s Magic Formula: they peak and fall beyond the peak, and a heavily loaded tyre grips less per newton, so weight transfer costs grip.',
    model: {
      ...CHAPTER_1_MODEL,
      weightTransfer: true,
      drive: 'engine',
      wheels: 'slip',
      brakes: 'torque',
      lateral: 'blend',
      frictionCircle: true,
      tyre: 'magicFormula',
    },
  },
];
