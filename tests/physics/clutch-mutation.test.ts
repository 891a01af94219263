/**
 * packages/car-physics-engine/src/physics/clutch.ts against hand-computed engine speeds and
 * clutch torques (issue 26, mutation testing; see docs/tests.md#mutation-testing).
 *
 * The clutch's stages are called in the step's order (stageEngineDrive, clutchBeforeWheels,
 * the wheel solve written here as the driven wheels' end spins, clutchAfterWheels,
 * clutchEndStep) on a test car in round numbers: the engine curve (1000, 300), (3000, 400),
 * (5000, 350), (6000, 300) N·m, idle 1000 rpm, engine braking 50 N·m to the 6000 rpm redline,
 * I_e = 0.2 kg·m² (I_e/dt = 200 N·m·s at dt = 1 ms); first gear 3 × 4 (G = 12), η = 0.8;
 * clutch capacity 700 N·m, shift 0.2 s; rear-wheel drive, I_w = 0.9 kg·m². With K = 60/(2π):
 *
 * - slipping, the engine alone: I_e·(ω′ − ω_e)/dt = τ_e(ω′) − σ·C·clamp((ω′·K − idle)/1500, 0, 1),
 *   linear on each segment of the curve, so solved here in closed form on the segment;
 * - locked: the clutch asks τ_c = τ_e + (∂τ_e/∂ω⁻ − I_e/dt)·(G·ω̄′ − ω_e) of its capacity, and
 *   the wheels get G·(η·τ_e − I_e/dt·(ω_e′ − ω_e));
 * - the locked try's wheels: I_k = I_w + share·G²·Î, Î = I_e − η·min(∂τ_e/∂ω, 0)·dt, and start
 *   spins shifted by J_k·(ω_e − G·ω̄)/(G·I_k).
 */
import { describe, expect, it } from 'vitest';
import {
  LAUNCH_BAND_RPM,
  clutchAfterWheels,
  clutchBeforeWheels,
  clutchEndStep,
  engineSpins,
  openClutch,
  stageEngineDrive,
  startEngine,
} from '../../packages/car-physics-engine/src/physics/clutch';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { car, segmentedEngine, start } from './helpers';

const K = 60 / (2 * Math.PI);
const IE_DT = 200;
const G = 12;

function clutchCar(patch: ParamPatch = {}): CarConfig {
  return car('corvette', {
    ...patch,
    engine: { ...segmentedEngine(0.2), ...patch.engine },
    wheels: { radiusM: 0.3, massKg: 20 },
    gearbox: {
      ratios: [3, 2],
      differentialRatio: 4,
      reverseRatio: 2.5,
      efficiency: 0.8,
      clutchMaxTorqueNm: 700,
      shiftTimeS: 0.2,
      autoShift: false,
      ...patch.gearbox,
    },
    drivetrain: { layout: 'rwd', ...patch.drivetrain },
    model: { drive: 'engine', wheels: 'slip', ...patch.model },
  });
}

interface Run {
  s: CarState;
  x: StepContext;
  /** clutchAfterWheels's answer: true when the locked try did not hold. */
  slipped: boolean;
  /** The driven wheels' inertia and start spin in the locked try. */
  tryInertia: number;
  tryOmega0: number;
}

/**
 * One step of the clutch: engine at `rpm`, driven wheels at `wheel0` rad/s, the wheel solve
 * ending them at `wheel1` rad/s. `cut` scales the drive after stageEngineDrive (the aids' trim).
 */
function run(
  cfg: CarConfig,
  o: { gear?: number; rpm: number; wheel0: number; wheel1: number; throttle: number },
  shiftLeft = 0,
  cut = 1,
): Run {
  const s = start(cfg);
  s.gear = o.gear ?? 1;
  s.engineOmegaRadps = o.rpm / K;
  s.clutchShiftS = shiftLeft;
  s.wheelOmegaRadps.fill(o.wheel0);
  const x = createStepContext();
  x.dt = 0.001;
  x.throttle = o.throttle;
  x.wheelInertia.fill(cfg.wheelInertiaKgM2);
  x.omega0.fill(o.wheel0);
  stageEngineDrive(s, cfg, x);
  for (let k = 0; k < 4; k++) x.driveNm[k] = x.driveNm[k]! * cut;
  clutchBeforeWheels(cfg, x);
  const tryInertia = x.wheelInertia[2]!;
  const tryOmega0 = x.omega0[2]!;
  s.wheelOmegaRadps.fill(o.wheel1);
  const slipped = clutchAfterWheels(s, cfg, x);
  clutchEndStep(s, cfg, x);
  return { s, x, slipped, tryInertia, tryOmega0 };
}

describe('clutch.ts: which engine spins', () => {
  it('engine inertia > 0 with the engine drive and slip wheels', () => {
    expect(engineSpins(clutchCar())).toBe(true);
    expect(engineSpins(clutchCar({ engine: { inertiaKgM2: 0 } }))).toBe(false);
    expect(engineSpins(clutchCar({ model: { drive: 'constantForce' } }))).toBe(false);
    expect(engineSpins(clutchCar({ model: { wheels: 'rolling' } }))).toBe(false);
    expect(LAUNCH_BAND_RPM).toBe(1500);
  });
});

describe('startEngine and openClutch', () => {
  it('the engine starts at the rpm the wheels impose, at least idle', () => {
    const cfg = clutchCar();
    const s = start(cfg);
    s.gear = 1;
    s.wheelOmegaRadps.set([99, 99, 20, 24]);
    s.clutchShiftS = 0.1;
    s.clutchSlipRpm = 5;
    startEngine(s, cfg);
    expect(s.engineOmegaRadps).toBeCloseTo(22 * G, 12);
    expect(s.clutchShiftS).toBe(0);
    expect(s.clutchSlipRpm).toBe(0);
    s.wheelOmegaRadps.fill(1);
    startEngine(s, cfg);
    expect(s.engineOmegaRadps).toBeCloseTo(1000 / K, 12);
    s.gear = 0;
    s.wheelOmegaRadps.fill(50);
    startEngine(s, cfg);
    expect(s.engineOmegaRadps).toBeCloseTo(1000 / K, 12);
  });

  it('a shift opens the clutch for the shift time', () => {
    const cfg = clutchCar({ gearbox: { shiftTimeS: 0.35 } });
    const s = start(cfg);
    openClutch(s, cfg);
    expect(s.clutchShiftS).toBe(0.35);
  });
});

describe('stageEngineDrive: the locked try’s drive and inertia', () => {
  it('τ_e(ω_e)·G·η shared by the driven wheels; I_k = I_w + ½·G²·I_e on a rising curve', () => {
    const cfg = clutchCar();
    const s = start(cfg);
    s.gear = 1;
    s.engineOmegaRadps = 2000 / K;
    s.clutchShiftS = 0;
    const x = createStepContext();
    x.dt = 0.001;
    x.throttle = 1;
    x.wheelInertia.fill(0.9);
    stageEngineDrive(s, cfg, x);
    expect(x.wheelTorque).toBeCloseTo(350 * G * 0.8, 9);
    expect([...x.driveNm].map((v) => +v.toFixed(9))).toEqual([0, 0, 1680, 1680]);
    expect(x.clutchOn).toBe(true);
    expect(x.wheelInertia[0]).toBe(0.9);
    expect(x.wheelInertia[2]).toBeCloseTo(0.9 + 0.5 * 144 * 0.2, 12);
  });

  it('on a falling curve the slope adds: Î = I_e − η·∂τ/∂ω·dt', () => {
    const cfg = clutchCar();
    const s = start(cfg);
    s.gear = 1;
    s.engineOmegaRadps = 4000 / K;
    const x = createStepContext();
    x.dt = 0.001;
    x.throttle = 1;
    x.wheelInertia.fill(0.9);
    stageEngineDrive(s, cfg, x);
    // ∂τ/∂ω = −0.025·K N·m per rad/s.
    const iHat = 0.2 + 0.8 * 0.025 * K * 0.001;
    expect(x.wheelInertia[2]).toBeCloseTo(0.9 + 0.5 * 144 * iHat, 12);
    expect(x.wheelTorque).toBeCloseTo(375 * G * 0.8, 9);
  });

  it('neutral, or the clutch fully open at a shift’s start: no drive, no try', () => {
    const cfg = clutchCar();
    for (const [gear, left] of [
      [0, 0],
      [1, 0.2],
    ] as const) {
      const s = start(cfg);
      s.gear = gear;
      s.engineOmegaRadps = 2000 / K;
      s.clutchShiftS = left;
      const x = createStepContext();
      x.throttle = 1;
      x.wheelInertia.fill(0.9);
      x.driveNm.fill(5);
      stageEngineDrive(s, cfg, x);
      expect(x.wheelTorque).toBe(0);
      expect([...x.driveNm]).toEqual([0, 0, 0, 0]);
      expect([...x.wheelInertia]).toEqual([0.9, 0.9, 0.9, 0.9]);
      expect(x.clutchOn).toBe(true);
    }
  });
});

describe('the locked clutch', () => {
  it('holds: the engine follows G·ω̄′, the wheels get G·(η·τ_e − I_e/dt·Δω_e)', () => {
    const cfg = clutchCar();
    const w0 = 2000 / (G * K);
    const r = run(cfg, { rpm: 2000, wheel0: w0, wheel1: 17.5, throttle: 1 });
    expect(r.slipped).toBe(false);
    // No lead: the start spins stay, the inertia is the try's.
    expect(r.tryOmega0).toBeCloseTo(w0, 12);
    expect(r.tryInertia).toBeCloseTo(15.3, 12);
    expect(r.s.engineOmegaRadps).toBeCloseTo(17.5 * G, 12);
    const dWe = 17.5 * G - 2000 / K;
    expect(r.x.wheelTorque).toBeCloseTo(G * (0.8 * 350 - IE_DT * dWe), 6);
    expect(r.s.clutchShiftS).toBe(0);
  });

  it('an engine ahead of the gearbox shares its lead out as start spin', () => {
    const cfg = clutchCar();
    // Engine at 2100 rpm, gearbox at 2000: lead (2100 − 2000)/(K·G) rad/s of wheel spin.
    const w0 = 2000 / (G * K);
    const r = run(cfg, { rpm: 2100, wheel0: w0, wheel1: 2100 / (G * K), throttle: 1 });
    const j = 0.5 * 144 * 0.2;
    const lead = 100 / K / G;
    expect(r.tryOmega0).toBeCloseTo(w0 + (j * lead) / (0.9 + j), 12);
    expect(r.slipped).toBe(false);
  });

  it('the aids’ trim scales the engine’s torque and its slope in the try', () => {
    const cfg = clutchCar();
    const w0 = 4000 / (G * K);
    const r = run(cfg, { rpm: 4000, wheel0: w0, wheel1: w0, throttle: 1 }, 0, 0.5);
    const iHat = 0.2 + 0.8 * 0.5 * 0.025 * K * 0.001;
    expect(r.tryInertia).toBeCloseTo(0.9 + 0.5 * 144 * iHat, 12);
    expect(r.slipped).toBe(false);
    // Locked, the wheels get G·η·trim·τ_e (no change of engine speed).
    expect(r.x.wheelTorque).toBeCloseTo(G * 0.8 * 0.5 * 375, 6);
  });

  it('a trim below 0 counts as 0', () => {
    const cfg = clutchCar();
    const w0 = 2000 / (G * K);
    const r = run(cfg, { rpm: 2000, wheel0: w0, wheel1: w0, throttle: 1 }, 0, -0.5);
    expect(r.x.wheelTorque).toBeCloseTo(0, 9);
  });
});

describe('the slipping clutch: the engine solved alone', () => {
  it('neutral, free revving: 200·(ω − ω_e) = 300 + 0.05·(ω·K − 1000)', () => {
    const cfg = clutchCar();
    const w0 = 2000 / K;
    const r = run(cfg, { gear: 0, rpm: 2000, wheel0: 5, wheel1: 5, throttle: 1 });
    const om = (IE_DT * w0 + 250) / (IE_DT - 0.05 * K);
    expect(r.slipped).toBe(false);
    expect(r.s.engineOmegaRadps).toBeCloseTo(om, 9);
    expect(r.x.wheelTorque).toBe(0);
    expect([...r.x.driveNm]).toEqual([0, 0, 0, 0]);
  });

  it('the locked try asks too much: the clutch slips at its capacity × the launch factor', () => {
    const cfg = clutchCar();
    const w0 = 2000 / (G * K);
    // The wheels' solve with the engine merged ends them at 10 rad/s: the engine would have
    // to fall 89 rad/s in a step, far more than the clutch holds.
    const r = run(cfg, { rpm: 2000, wheel0: w0, wheel1: 10, throttle: 1 });
    expect(r.slipped).toBe(true);
    // The engine: 200·(ω − ω_e) = 300 + 0.05·(ωK − 1000) − 700·(ωK − 1000)/1500.
    const om = (IE_DT * (2000 / K) + 250 + 700 / 1.5) / (IE_DT - 0.05 * K + (700 / 1500) * K);
    expect(r.s.engineOmegaRadps).toBeCloseTo(om, 9);
    const tc = (700 * (om * K - 1000)) / 1500;
    expect(r.x.wheelTorque).toBeCloseTo(G * tc * 0.8, 6);
    expect(r.x.driveNm[2]).toBeCloseTo(0.5 * G * tc * 0.8, 6);
    expect(r.x.driveNm[0]).toBe(0);
    // The wheels are solved again with their own inertia and start spins.
    const iw = cfg.wheelInertiaKgM2;
    expect(iw).toBeCloseTo(0.9, 12);
    expect([...r.x.wheelInertia]).toEqual([iw, iw, iw, iw]);
    expect(r.x.omega0[2]).toBe(w0);
  });

  it('half-way through a shift the capacity is half', () => {
    const cfg = clutchCar();
    const w0 = 2000 / (G * K);
    const r = run(cfg, { rpm: 2000, wheel0: w0, wheel1: 10, throttle: 1 }, 0.1);
    const om = (IE_DT * (2000 / K) + 250 + 350 / 1.5) / (IE_DT - 0.05 * K + (350 / 1500) * K);
    expect(r.s.engineOmegaRadps).toBeCloseTo(om, 9);
    // The shift's clock runs down by dt.
    expect(r.s.clutchShiftS).toBeCloseTo(0.099, 15);
  });

  it('above the launch band the capacity is all there: 200·(ω − ω_e) = τ_e(ω) − 700', () => {
    const cfg = clutchCar();
    const r = run(cfg, { rpm: 4000, wheel0: 0, wheel1: 0, throttle: 1 });
    expect(r.slipped).toBe(true);
    // Segment 3000–5000: τ = 400 − 0.025·(ωK − 3000).
    const om = (IE_DT * (4000 / K) + 475 - 700) / (IE_DT + 0.025 * K);
    expect(r.s.engineOmegaRadps).toBeCloseTo(om, 9);
    expect(r.x.wheelTorque).toBeCloseTo(G * 700 * 0.8, 6);
  });

  it('the wheels driving the engine: slip the other way, no efficiency charged', () => {
    const cfg = clutchCar();
    // Engine at 1500 rpm off the throttle, the gearbox at 2500: the clutch pulls the engine up.
    const w0 = 2500 / (G * K);
    const r = run(cfg, { rpm: 1500, wheel0: w0, wheel1: w0, throttle: 0 });
    expect(r.slipped).toBe(true);
    // 200·(ω − ω_e) = −0.01·(ωK − 1000) + 700·(ωK − 1000)/1500.
    const om = (IE_DT * (1500 / K) + 10 - 700 / 1.5) / (IE_DT + 0.01 * K - (700 / 1500) * K);
    expect(r.s.engineOmegaRadps).toBeCloseTo(om, 9);
    const tc = (-700 * (om * K - 1000)) / 1500;
    expect(r.x.wheelTorque).toBeCloseTo(G * tc, 6);
  });

  it('engine braking alone in neutral: 200·(ω − ω_e) = −0.01·(ω·K − 1000)', () => {
    const cfg = clutchCar();
    const r = run(cfg, { gear: 0, rpm: 1050, wheel0: 0, wheel1: 0, throttle: 0 });
    expect(r.s.engineOmegaRadps).toBeCloseTo((IE_DT * (1050 / K) + 10) / (IE_DT + 0.01 * K), 9);
  });

  it('the idle governor: an engine whose root lies below idle is held there', () => {
    const cfg = clutchCar();
    // Below idle at the start (900 rpm), at either throttle, free or behind a slipping clutch.
    for (const throttle of [0, 1]) {
      const r = run(cfg, { gear: 0, rpm: 900, wheel0: 0, wheel1: 0, throttle });
      expect(r.s.engineOmegaRadps).toBeCloseTo(1000 / K, 12);
    }
    const d = run(cfg, { rpm: 900, wheel0: 0, wheel1: 0, throttle: 0 });
    expect(d.slipped).toBe(true);
    expect(d.s.engineOmegaRadps).toBeCloseTo(1000 / K, 12);
    // At idle the clutch carries nothing.
    expect(d.x.wheelTorque).toBeCloseTo(0, 12);
  });

  it('locked to a gearbox below idle at the end of the step, the engine still ends at idle', () => {
    const cfg = clutchCar();
    // Engine at idle off the throttle, the gearbox at 1500 rpm: the locked try would pull the
    // engine up 52 rad/s in a step, so the clutch slips (σ = −1) and the engine stays at idle;
    // the wheels' second solve ends the gearbox at 900 rpm, below the engine: the slip crossed
    // zero, it locks, and the idle governor holds the engine at idle.
    const s = start(cfg);
    s.gear = 1;
    s.engineOmegaRadps = 1000 / K;
    s.wheelOmegaRadps.fill(1500 / (G * K));
    const x = createStepContext();
    x.dt = 0.001;
    x.throttle = 0;
    x.wheelInertia.fill(0.9);
    x.omega0.fill(1500 / (G * K));
    stageEngineDrive(s, cfg, x);
    clutchBeforeWheels(cfg, x);
    expect(clutchAfterWheels(s, cfg, x)).toBe(true);
    s.wheelOmegaRadps.fill(900 / (G * K));
    clutchEndStep(s, cfg, x);
    expect(s.engineOmegaRadps).toBeCloseTo(1000 / K, 12);
  });

  it('a slip that would cross zero over the step locks at the gearbox’s speed', () => {
    const cfg = clutchCar();
    const w0 = 2000 / (G * K);
    // As the slipping case, but the wheels' second solve ends them at 20 rad/s: the gearbox
    // (240 rad/s) passes the engine (≈ 204 rad/s), so the engine ends at 240.
    const s = start(cfg);
    s.gear = 1;
    s.engineOmegaRadps = 2000 / K;
    s.wheelOmegaRadps.fill(w0);
    const x = createStepContext();
    x.dt = 0.001;
    x.throttle = 1;
    x.wheelInertia.fill(0.9);
    x.omega0.fill(w0);
    stageEngineDrive(s, cfg, x);
    clutchBeforeWheels(cfg, x);
    s.wheelOmegaRadps.fill(10);
    expect(clutchAfterWheels(s, cfg, x)).toBe(true);
    s.wheelOmegaRadps.fill(20);
    clutchEndStep(s, cfg, x);
    expect(s.engineOmegaRadps).toBeCloseTo(240, 12);
  });
});
