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
import { describe, expect, it, vi } from 'vitest';
import {
  LAUNCH_BAND_RPM,
  clutchAfterWheels,
  clutchBeforeWheels,
  clutchEndStep,
  engineSpins,
  openClutch,
  stageEngineDrive,
  startEngine,
  writeSpinningRpm,
} from '../../packages/car-physics-engine/src/physics/clutch';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { car, segmentedEngine, start } from './helpers';

// Counts the engine's evaluations (the slipping engine's search cost) and passes them through.
const evals = vi.hoisted(() => ({ n: 0 }));
vi.mock('../../packages/car-physics-engine/src/physics/engine', async (importOriginal) => {
  const real =
    await importOriginal<typeof import('../../packages/car-physics-engine/src/physics/engine')>();
  return {
    ...real,
    evalEngineTorqueSlope: (...a: Parameters<typeof real.evalEngineTorqueSlope>) => {
      evals.n++;
      real.evalEngineTorqueSlope(...a);
    },
  };
});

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
  o: {
    gear?: number;
    rpm: number;
    /** The engine's start speed in rad/s, in place of rpm (for exact products). */
    we?: number;
    wheel0: number;
    wheel1: number;
    throttle: number;
  },
  shiftLeft = 0,
  cut = 1,
): Run {
  const s = start(cfg);
  s.gear = o.gear ?? 1;
  s.engineOmegaRadps = o.we ?? o.rpm / K;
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

describe('writeSpinningRpm', () => {
  it('the engine’s rpm, and the clutch’s slip against G·ω̄ in gear; none in neutral', () => {
    const cfg = clutchCar();
    const s = start(cfg);
    s.gear = 1;
    s.engineOmegaRadps = 300;
    s.wheelOmegaRadps.set([99, 99, 20, 24]);
    writeSpinningRpm(s, cfg);
    expect(s.engineRpm).toBeCloseTo(300 * K, 9);
    expect(s.clutchSlipRpm).toBeCloseTo((300 - 22 * G) * K, 9);
    s.gear = 0;
    writeSpinningRpm(s, cfg);
    expect(s.engineRpm).toBeCloseTo(300 * K, 9);
    expect(s.clutchSlipRpm).toBe(0);
  });
});

describe('the shift’s ramp of the capacity', () => {
  const at2000 = (cfg: CarConfig, left: number): number => {
    const s = start(cfg);
    s.gear = 1;
    s.engineOmegaRadps = 2000 / K;
    s.clutchShiftS = left;
    const x = createStepContext();
    x.dt = 0.001;
    x.throttle = 1;
    x.wheelInertia.fill(0.9);
    stageEngineDrive(s, cfg, x);
    return x.wheelTorque;
  };

  it('a shift time of 0 keeps the clutch closed, whatever the clock says', () => {
    const cfg = clutchCar({ gearbox: { shiftTimeS: 0 } });
    // τ_e(2000 rpm) = 350 N·m through G = 12 and η = 0.8: the locked try's drive.
    for (const left of [0, 0.1]) expect(at2000(cfg, left)).toBeCloseTo(350 * G * 0.8, 9);
  });

  it('a clock longer than the shift time (the time shortened mid-shift) counts as fully open', () => {
    const cfg = clutchCar();
    expect(at2000(cfg, 0.3)).toBe(0);
    // The engine revs freely, as with no clutch: segment 3000–5000, τ = 475 − 0.025·ωK.
    const w0 = 3500 / K;
    const r = run(
      cfg,
      { rpm: 3500, wheel0: 2000 / (G * K), wheel1: 2000 / (G * K), throttle: 1 },
      0.3,
    );
    expect(r.s.engineOmegaRadps).toBeCloseTo((IE_DT * w0 + 475) / (IE_DT + 0.025 * K), 9);
  });

  it('the shift’s clock stops at 0, not below', () => {
    const cfg = clutchCar();
    const w0 = 2000 / (G * K);
    const r = run(cfg, { rpm: 2000, wheel0: w0, wheel1: w0, throttle: 1 }, 0.0004);
    expect(r.s.clutchShiftS).toBe(0);
  });
});

describe('the clutch fully open at a shift’s start: the engine on its own', () => {
  const cfg = clutchCar();

  it('ahead of the gearbox, on the throttle: it revs freely and does not lock', () => {
    const w0 = 3500 / K;
    const wheel = 2000 / (G * K);
    const r = run(cfg, { rpm: 3500, wheel0: wheel, wheel1: wheel, throttle: 1 }, 0.2);
    expect(r.slipped).toBe(false);
    expect(r.s.engineOmegaRadps).toBeCloseTo((IE_DT * w0 + 475) / (IE_DT + 0.025 * K), 9);
    expect(r.x.wheelTorque).toBe(0);
  });

  it('behind the gearbox, off the throttle: it slows on its engine braking alone', () => {
    const w0 = 2000 / K;
    const wheel = 3000 / (G * K);
    const r = run(cfg, { rpm: 2000, wheel0: wheel, wheel1: wheel, throttle: 0 }, 0.2);
    // 200·(ω − ω_e) = −0.01·(ωK − 1000).
    expect(r.s.engineOmegaRadps).toBeCloseTo((IE_DT * w0 + 10) / (IE_DT + 0.01 * K), 9);
  });

  it('level with the gearbox, on the throttle: it revs up and away', () => {
    // Wheels at 16 rad/s, G = 12: the gearbox at 192 rad/s, the engine too (1833 rpm).
    const r = run(cfg, { rpm: 0, we: 192, wheel0: 16, wheel1: 16, throttle: 1 }, 0.2);
    expect(r.s.engineOmegaRadps).toBeCloseTo((IE_DT * 192 + 250) / (IE_DT - 0.05 * K), 9);
  });

  it('just behind the gearbox, on the throttle: it passes it without locking (nothing grabs)', () => {
    // Engine at 191 rad/s, gearbox at 192: σ = −1. Alone it ends at (200·191 + 250)/(200 −
    // 0.05·K) ≈ 195.0 rad/s, past the gearbox. A clutch of capacity 0 carries no torque, so it
    // cannot lock the two together: the engine keeps its own speed, the wheels get nothing.
    const r = run(cfg, { rpm: 0, we: 191, wheel0: 16, wheel1: 16, throttle: 1 }, 0.2);
    const free = (IE_DT * 191 + 250) / (IE_DT - 0.05 * K);
    expect(free).toBeGreaterThan(192);
    expect(r.x.clutch.sigma).toBe(-1);
    expect(r.s.engineOmegaRadps).toBeCloseTo(free, 9);
    expect(Math.abs(r.x.wheelTorque)).toBe(0);
  });

  it('half a shift later, the same speeds lock: the clutch carries torque again', () => {
    // 0.1 s of the 0.2 s shift left: capacity 350 N·m, times the launch factor at the gearbox's
    // 192 rad/s, (192·K − 1000)/1500 ≈ 0.556, so about 194.5 N·m. The locked try asks
    // τ_c = τ_e(191) + (0 − 200)·(192 − 191), τ_e(191) = 300 + 0.05·(191·K − 1000) ≈ 341.2 N·m
    // (the curve rises there, so no slope term): 141.2 N·m, within it, so it holds.
    const r = run(cfg, { rpm: 0, we: 191, wheel0: 16, wheel1: 16, throttle: 1 }, 0.1);
    const tc = 300 + 0.05 * (191 * K - 1000) - IE_DT * 1;
    const cap = 350 * ((192 * K - 1000) / 1500);
    expect(tc).toBeLessThan(cap);
    expect(r.slipped).toBe(false);
    expect(r.s.engineOmegaRadps).toBe(192);
  });
});

describe('the slipping engine’s root, by hand', () => {
  const cfg = clutchCar();

  it('just below idle on the throttle, free: the root lies above idle (200·0.1 rad/s < 300 N·m)', () => {
    const w0 = 999 / K;
    const r = run(cfg, { gear: 0, rpm: 999, wheel0: 0, wheel1: 0, throttle: 1 });
    const om = (IE_DT * w0 + 250) / (IE_DT - 0.05 * K);
    expect(om * K).toBeGreaterThan(1000);
    expect(r.s.engineOmegaRadps).toBeCloseTo(om, 9);
  });

  it('below idle, the aids’ trim 0 and the gearbox level: no torque asked of a capacity of 0, so it holds', () => {
    // Engine and gearbox at 96 rad/s (917 rpm): the try asks τ_c = 0·τ_e − 200·0 = 0, and the
    // capacity below idle is 0: |0| ≤ 0 holds; the engine ends at idle.
    const r = run(cfg, { rpm: 0, we: 96, wheel0: 8, wheel1: 8, throttle: 1 }, 0, 0);
    expect(r.slipped).toBe(false);
    expect(r.s.engineOmegaRadps).toBeCloseTo(1000 / K, 12);
  });

  it('at 1500 rpm the clutch carries a third of 700: less than the engine’s 325 N·m, so it slips', () => {
    const w0 = 1500 / K;
    const wheel = 1500 / (G * K);
    const r = run(cfg, { rpm: 1500, wheel0: wheel, wheel1: wheel, throttle: 1 });
    expect(r.slipped).toBe(true);
    const om = (IE_DT * w0 + 250 + 700 / 1.5) / (IE_DT - 0.05 * K + (700 / 1500) * K);
    expect(r.s.engineOmegaRadps).toBeCloseTo(om, 9);
    expect(r.x.wheelTorque).toBeCloseTo((G * 0.8 * 700 * (om * K - 1000)) / 1500, 6);
  });

  it('free revving across the curve’s kink at 3000 rpm: the root on the far segment', () => {
    const w0 = 2995 / K;
    const r = run(cfg, { gear: 0, rpm: 2995, wheel0: 0, wheel1: 0, throttle: 1 });
    const om = (IE_DT * w0 + 475) / (IE_DT + 0.025 * K);
    expect(om * K).toBeGreaterThan(3000);
    expect(r.s.engineOmegaRadps).toBeCloseTo(om, 9);
  });

  it('slowing across the launch band’s edge at 2500 rpm: the root inside the band', () => {
    const w0 = 2505 / K;
    const r = run(cfg, { rpm: 2505, wheel0: 2505 / (G * K), wheel1: 10, throttle: 1 });
    expect(r.slipped).toBe(true);
    const om = (IE_DT * w0 + 250 + 700 / 1.5) / (IE_DT - 0.05 * K + (700 / 1500) * K);
    expect(om * K).toBeLessThan(2500);
    expect(r.x.clutch.engineOut).toBeCloseTo(om, 9);
  });
});

describe('a light engine (I_e/dt below 1 N·m·s, or below the clutch’s pull): far roots', () => {
  it('free revving at I_e = 0.0005 kg·m²: into the limiter, a quadratic root', () => {
    // 0.5·(ω − ω_e) = (600 − 0.05·x)·(6000 − x)/100 with x = ωK in the limiter's band (the
    // curve's last segment times the limiter): 0.05·x² − (900 + 50/K)·x + 3.6e6 + 50·x_e/K = 0.
    const cfg = clutchCar({ engine: { inertiaKgM2: 0.0005 } });
    const r = run(cfg, { gear: 0, rpm: 2000, wheel0: 0, wheel1: 0, throttle: 1 });
    const b = 900 + 50 / K;
    const c = 3.6e6 + (50 * 2000) / K;
    const x = (b - Math.sqrt(b * b - 0.2 * c)) / 0.1;
    expect(x).toBeGreaterThan(5900);
    expect(x).toBeLessThan(6000);
    expect(r.s.engineOmegaRadps * K).toBeCloseTo(x, 6);
  });

  it('off the throttle, the clutch pushing 700 N·m at I_e/dt = 0.5: the root near idle, far below', () => {
    // Engine at 3000 rpm, the locked try's gearbox at 0: it slips (capacity 0 there), σ = +1.
    // In the band: 0.5·(ω − ω_e) = −0.01·(ωK − 1000) − 700·(ωK − 1000)/1500.
    const cfg = clutchCar({ engine: { inertiaKgM2: 0.0005 } });
    const w0 = 3000 / K;
    const r = run(cfg, { rpm: 3000, wheel0: 3000 / (G * K), wheel1: 0, throttle: 0 });
    expect(r.slipped).toBe(true);
    const om = (0.5 * w0 + 10 + 700 / 1.5) / (0.5 + 0.01 * K + (700 / 1500) * K);
    expect(om * K).toBeGreaterThan(1000);
    expect(om * K).toBeLessThan(2500);
    expect(r.x.clutch.engineOut).toBeCloseTo(om, 9);
    expect(r.x.wheelTorque).toBeCloseTo((G * 0.8 * 700 * (om * K - 1000)) / 1500, 6);
    expect(r.s.engineOmegaRadps).toBeCloseTo(om, 9);
  });

  it('pulled up by the clutch at I_e/dt = 2 (its residual falls in the band): the root above it', () => {
    // Engine at 1500 rpm, the gearbox at 5000: the try asks −5 − (2 + 0.01K)·366.5 < −700, so it
    // slips with σ = −1. Above the band: 2·(ω − ω_e) + 0.01·(ωK − 1000) = 700.
    const cfg = clutchCar({ engine: { inertiaKgM2: 0.002 } });
    const w0 = 1500 / K;
    const wheel = 5000 / (G * K);
    const r = run(cfg, { rpm: 1500, wheel0: wheel, wheel1: wheel, throttle: 0 });
    expect(r.slipped).toBe(true);
    const om = (710 + 2 * w0) / (2 + 0.01 * K);
    expect(om * K).toBeGreaterThan(2500);
    expect(r.x.clutch.engineOut).toBeCloseTo(om, 9);
    // The wheels drive the engine: no efficiency charged.
    expect(r.x.wheelTorque).toBeCloseTo(-700 * G, 6);
    expect(r.s.engineOmegaRadps).toBeCloseTo(om, 9);
  });
});

describe('the slip’s direction and the end of the step', () => {
  const cfg = clutchCar();

  it('pulled up by the gearbox, which then falls below the engine: it locks there', () => {
    const wheel = 2500 / (G * K);
    const s = start(cfg);
    s.gear = 1;
    s.engineOmegaRadps = 1500 / K;
    s.wheelOmegaRadps.fill(wheel);
    const x = createStepContext();
    x.dt = 0.001;
    x.throttle = 0;
    x.wheelInertia.fill(0.9);
    x.omega0.fill(wheel);
    stageEngineDrive(s, cfg, x);
    clutchBeforeWheels(cfg, x);
    expect(clutchAfterWheels(s, cfg, x)).toBe(true);
    // The engine rose a little (≈ 1511 rpm); the gearbox ends at 1400 rpm, below it.
    expect(x.clutch.engineOut * K).toBeGreaterThan(1500);
    s.wheelOmegaRadps.fill(1400 / (G * K));
    clutchEndStep(s, cfg, x);
    expect(s.engineOmegaRadps).toBeCloseTo(1400 / K, 12);
  });

  it('a gearbox standing still takes no power (τ_c·ω_g = 0 ≥ 0): the efficiency is charged', () => {
    // Wheels from rest to 30 rad/s in the try: the engine (2000 rpm) would have to rise far, so
    // the clutch slips pulling it up (σ = −1): 200·(ω − ω_e) = −0.01·(ωK − 1000) + 700·(ωK − 1000)/1500.
    const r = run(cfg, { rpm: 2000, wheel0: 0, wheel1: 30, throttle: 0 });
    expect(r.slipped).toBe(true);
    const om = (IE_DT * (2000 / K) + 10 - 700 / 1.5) / (IE_DT + 0.01 * K - (700 / 1500) * K);
    expect(r.x.clutch.engineOut).toBeCloseTo(om, 9);
    const tc = (-700 * (om * K - 1000)) / 1500;
    expect(r.x.wheelTorque).toBeCloseTo(G * tc * 0.8, 6);
  });
});

/** The segmented engine's torque at `rpm` and throttle u (helpers.ts segmentedEngine), by hand. */
function torqueNm(rpm: number, u: number): number {
  const at = rpm > 1000 ? rpm : 1000;
  const pts: [number, number][] = [
    [1000, 300],
    [3000, 400],
    [5000, 350],
    [6000, 300],
  ];
  let curve = 300;
  if (at >= 6000) curve = 300;
  else {
    for (let i = 0; i < 3; i++) {
      const [x0, y0] = pts[i]!;
      const [x1, y1] = pts[i + 1]!;
      if (at >= x0 && at <= x1) curve = y0 + ((y1 - y0) * (at - x0)) / (x1 - x0);
    }
  }
  const limiter = Math.max(0, Math.min(1, (6000 - at) / 100));
  const braking = Math.max(0, Math.min(1, (rpm - 1000) / 5000));
  return u * curve * limiter - (1 - u) * 50 * braking;
}

describe('light engines behind a slipping clutch: the root of the engine’s equation', () => {
  // I_e/dt of 2 or 0.5 N·m·s against a clutch pull of C·K/1500 ≈ 0.64 N·m·s per rad/s: the
  // Newton slope's terms all count. The engine ends at the root of
  //   I_e/dt·(ω − ω_e) − τ_e(ω) + σ·C·clamp((ω·K − 1000)/1500, 0, 1) = 0,
  // found here by bisection (the residual rises in ω for these numbers).
  for (const [inertia, gear, rpm, w0, w1, throttle, left] of [
    [0.002, 2, 2602.0187854766846, 40.49940347671509, 9.961445331573486, 0, 0],
    [0.0005, 2, 3869.666528701782, 59.88681077957153, 49.6878719329834, 0.3755478858947754, 0],
    [0.0005, 1, 2440.920305252075, 51.75752878189087, 34.34319734573364, 0.8450602293014526, 0],
    [
      0.0005, 2, 1546.0516929626465, 52.42374122142792, 57.78096914291382, 0.13349974155426025,
      0.17290331330150366,
    ],
  ] as const) {
    it(`I_e = ${inertia}, gear ${gear}, ${Math.round(rpm)} rpm`, () => {
      const cfg = clutchCar({
        engine: { inertiaKgM2: inertia },
        gearbox: { clutchMaxTorqueNm: 100 },
      });
      const r = run(cfg, { gear, rpm, wheel0: w0, wheel1: w1, throttle }, left);
      expect(r.slipped).toBe(true);
      const iDt = inertia / 0.001;
      const we = rpm / K;
      const ramp = left > 0 ? Math.max(0, 1 - left / 0.2) : 1;
      const c = r.x.clutch.sigma * 100 * ramp;
      const res = (w: number) =>
        iDt * (w - we) -
        torqueNm(w * K, throttle) +
        c * Math.max(0, Math.min(1, (w * K - 1000) / 1500));
      let lo = 1000 / K;
      let hi = 2000;
      for (let i = 0; i < 200; i++) {
        const m = 0.5 * (lo + hi);
        if (res(m) > 0) hi = m;
        else lo = m;
      }
      expect(r.x.clutch.engineOut).toBeCloseTo(0.5 * (lo + hi), 9);
    });
  }
});

describe('the slipping engine’s search: Newton on a piecewise-linear residual', () => {
  const cfg = clutchCar();

  // One evaluation in stageEngineDrive, one at idle in slip(); then Newton from the start,
  // exact on a linear segment, lands on the root, whose own step is a rounding's: two more.
  it('free revving on one segment of the curve: four evaluations of the engine', () => {
    evals.n = 0;
    const r = run(cfg, { rpm: 0, we: 192, wheel0: 16, wheel1: 16, throttle: 1 }, 0.2);
    expect(r.s.engineOmegaRadps).toBeCloseTo((IE_DT * 192 + 250) / (IE_DT - 0.05 * K), 12);
    expect(evals.n).toBe(4);
  });

  it('slipping inside the launch band on one segment: the same four', () => {
    // The locked try (one more evaluation? no: it reuses stageEngineDrive's) asks too much at
    // 1500 rpm; the engine alone is linear on the curve's first segment and inside the band.
    evals.n = 0;
    const w0 = 1500 / K;
    const wheel = 1500 / (G * K);
    const r = run(cfg, { rpm: 1500, wheel0: wheel, wheel1: wheel, throttle: 1 });
    expect(r.slipped).toBe(true);
    const om = (IE_DT * w0 + 250 + 700 / 1.5) / (IE_DT - 0.05 * K + (700 / 1500) * K);
    expect(r.s.engineOmegaRadps).toBeCloseTo(om, 12);
    expect(evals.n).toBe(4);
  });

  it('across the curve’s kink at 3000 rpm: a step or two more, not a bisection to 1e-12', () => {
    // From 2995 rpm the first Newton step uses the lower segment's slope and overshoots or
    // falls short of the far root; from there Newton on the far segment is exact. Halving a
    // bracket of (u·max τ + |C|)/(I_e/dt) ≈ 2 rad/s to 1e-12·ω would take over 40 steps.
    evals.n = 0;
    const w0 = 2995 / K;
    const r = run(cfg, { gear: 0, rpm: 2995, wheel0: 0, wheel1: 0, throttle: 1 });
    expect(r.s.engineOmegaRadps).toBeCloseTo((IE_DT * w0 + 475) / (IE_DT + 0.025 * K), 12);
    expect(evals.n).toBeLessThanOrEqual(6);
  });
});

describe('a crossing below the launch band: no capacity, no lock', () => {
  it('the engine idling, the gearbox passing it: the engine stays at idle', () => {
    // Engine at idle (1000 rpm), off the throttle; the locked try's wheels end with the gearbox
    // at 100 rad/s (955 rpm, below idle): the try asks τ_c = 0 − 200·(100 − 1000/K) ≈ +944 N·m
    // of a capacity 700·0 (below idle), so it slips, σ = +1, and the engine alone stays at idle.
    // The wheel solve after the slip ends the gearbox at 120 rad/s: the slip crossed zero, but
    // at idle the clutch carries nothing, so it cannot lock the engine up to 120 rad/s.
    const cfg = clutchCar();
    const idle = 1000 / K;
    const s = start(cfg);
    s.gear = 1;
    s.engineOmegaRadps = idle;
    s.clutchShiftS = 0;
    s.wheelOmegaRadps.fill(100 / G);
    const x = createStepContext();
    x.dt = 0.001;
    x.throttle = 0;
    x.wheelInertia.fill(cfg.wheelInertiaKgM2);
    x.omega0.fill(100 / G);
    stageEngineDrive(s, cfg, x);
    clutchBeforeWheels(cfg, x);
    expect(clutchAfterWheels(s, cfg, x)).toBe(true);
    expect(x.clutch.sigma).toBe(1);
    s.wheelOmegaRadps.fill(120 / G);
    clutchEndStep(s, cfg, x);
    expect(s.engineOmegaRadps).toBe(idle);
  });
});
