/**
 * Named starting points for the parameters. A preset is a patch on the schema's defaults
 * (the lecture's Corvette), so it names only what it changes.
 */
import { type CarParams, type ModelParams, type ParamPatch, defaultParams } from './schema';
import { applyPatch, parseParamPatch } from './validate';

/** A named car: a patch on the schema's defaults (presetParams applies it). */
export interface Preset {
  /** Identifier used by scenario files (`"preset": "corvette"`). */
  readonly id: string;
  /** The name shown in the panel and `--list-presets`, e.g. "Corvette C5 (the lecture)". */
  readonly name: string;
  /** What it changes on the schema's defaults. Its description and sources: ./preset-text.ts. */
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

/**
 * Every preset; the first, "corvette" (its patch empty: the schema's defaults,
 * the lecture's car), is DEFAULT_PRESET. Their descriptions and sources: PRESET_NOTES.
 */
export const PRESETS: readonly Preset[] = [
  {
    id: 'corvette',
    name: 'Corvette C5 (the lecture)',
    patch: {},
  },
  {
    id: 'lecture-basic',
    name: 'Lecture chapter 1: basic linear dynamics',
    patch: { model: { ...CHAPTER_1_MODEL } },
  },
  {
    id: 'hatchback',
    name: 'Light front-wheel-drive hatchback (Golf GTI Mk1 class)',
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
 * mode and a car that cannot steer is no use in a sandbox. Built by a call marked pure, so that
 * a bundle that never reads the chapters leaves their text out (an object spread at the top
 * level could run a getter, so a bundler keeps it otherwise).
 */
export const MODEL_CHAPTERS: readonly ModelChapter[] = /* @__PURE__ */ modelChapters();

function modelChapters(): readonly ModelChapter[] {
  return [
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
}
