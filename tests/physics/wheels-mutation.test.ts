/**
 * packages/car-physics-engine/src/physics/wheels.ts against closed forms (issue 26, mutation
 * testing; see docs/tests.md#mutation-testing).
 *
 * The wheel stage is called with a step context written by hand (what the earlier stages leave:
 * ground speeds, drive and brake torques, loads, lateral demands), on a car in round numbers:
 * r = 0.3 m, I_w = ½·20·0.3² = 0.9 kg·m² (I/dt = 900 at dt = 1 ms), C_t = 10, μ = 1, floor
 * 0.5 m/s. Each wheel's spin is then the lecture tyre's backward-Euler step in closed form where
 * the tyre grips,
 *   ω = (τ + I/dt·ω0 + r·K·v)/(I/dt + r²·K),  K = μ·W·C_t/(max(|v|, floor)·μ),
 * and the body solve's coefficients of a free wheel are c = k·(I/dt)/(I/dt + r²·k) with the
 * secant k = F/u (the tangent where u = 0), its spin's response r·k/(I/dt + r²·k) and
 * 1/(I/dt + r²·k); a held wheel shows the body k itself and no response. Rolling wheels pass
 * their drive force up to μ·W and put their brakes on the body, each share capped at μ·W.
 */
import { describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import { MF_IO, mfSecants } from '../../packages/car-physics-engine/src/physics/magic-formula';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { solveWheels, stageWheels } from '../../packages/car-physics-engine/src/physics/wheels';
import { stageEngineDrive } from '../../packages/car-physics-engine/src/physics/clutch';
import { car, segmentedEngine, start } from './helpers';

const R = 0.3;
const I_DT = 900;

function wheelCar(patch: ParamPatch = {}): CarConfig {
  return car('corvette', {
    ...patch,
    wheels: { radiusM: R, massKg: 20, ...patch.wheels },
    tyres: {
      frictionCoefficient: 1,
      tractionStiffness: 10,
      slipSpeedFloorMps: 0.5,
      ...patch.tyres,
    },
    model: { wheels: 'slip', frictionCircle: false, ...patch.model },
    drivetrain: { layout: 'rwd', differential: 'open', ...patch.drivetrain },
  });
}

interface WheelIn {
  v: number;
  om: number;
  drive?: number;
  brake?: number;
  load?: number;
  grip?: number;
  lat?: number;
}

/** A state and a context for `cfg` with the flags step.ts sets, and the wheels' inputs. */
function setUp(cfg: CarConfig, wheels: WheelIn[]): { s: CarState; x: StepContext } {
  const p = cfg.params;
  const s = start(cfg);
  const x = createStepContext();
  x.dt = 0.001;
  x.mfTyre = p.model.tyre === 'magicFormula';
  x.sigma = x.mfTyre ? p.tyres.relaxationLengthM : 0;
  x.relax = x.sigma > 0;
  x.dynamic = p.model.lateral !== 'kinematic';
  x.axleDiff = p.drivetrain.differential !== 'open';
  x.centreDiff = p.drivetrain.layout === 'awd' && p.drivetrain.centreDifferential !== 'open';
  x.clutchOn = false;
  x.slideOn.fill(1);
  x.centreHeld = true;
  wheels.forEach((w, k) => {
    x.wheelInertia[k] = cfg.wheelInertiaKgM2;
    x.groundSpeed[k] = w.v;
    x.omega0[k] = w.om;
    s.wheelOmegaRadps[k] = w.om;
    x.driveNm[k] = w.drive ?? 0;
    x.brakeNm[k] = w.brake ?? 0;
    s.wheelLoadN[k] = w.load ?? 4000;
    s.wheelGrip[k] = w.grip ?? 1;
    x.lateralDemand[k] = w.lat ?? 0;
    x.frictionN[k] = (w.load ?? 4000) * (w.grip ?? 1);
    x.patchLat[k] = 0;
  });
  return { s, x };
}

/** Four wheels alike. */
const four = (w: WheelIn): WheelIn[] => [w, w, w, w];

/** K = μ_k·W·C_t/(max(|v|, floor)·μ_k) = W·C_t/max(|v|, floor): the lecture tyre's grip. */
const gripK = (w: WheelIn): number => ((w.load ?? 4000) * 10) / Math.max(Math.abs(w.v), 0.5);

/**
 * A gripping wheel's spin after one backward-Euler step, in closed form: I/dt·(ω − ω₀) = τ − r·K·(ω·r − v)
 * (the tyre's force linear in the slip velocity with slope K, N per m/s).
 */
const gripSpin = (tauNm: number, om0: number, v: number, K: number): number =>
  (tauNm + I_DT * om0 + R * K * v) / (I_DT + R * R * K);

const rolling: WheelIn[] = [
  { v: 20, om: 20 / R, drive: 300, load: 4000 },
  { v: 19, om: 19 / R + 0.1, drive: -200, load: 3000, grip: 0.5 },
  { v: 0.2, om: 0.2 / R, drive: 40, load: 5000 },
  { v: -3, om: -3 / R, drive: 0, load: 2000, grip: 0.8 },
];

describe('solveWheels: the lecture tyre, each wheel on its own', () => {
  it('gripping: the closed-form spin, the force K·u, and the body solve’s coefficients', () => {
    const cfg = wheelCar();
    expect(cfg.wheelInertiaKgM2).toBeCloseTo(0.9, 12);
    const { s, x } = setUp(cfg, rolling);
    stageWheels(s, cfg, x);
    rolling.forEach((w, k) => {
      const K = gripK(w);
      const om = gripSpin(w.drive ?? 0, w.om, w.v, K);
      expect(s.wheelOmegaRadps[k]).toBeCloseTo(om, 9);
      const u = om * R - w.v;
      expect(x.forceLong[k]).toBeCloseTo(K * u, 5);
      // The tyre's coefficients for an axle solve: a = C_t/(max(|v|, floor)·μ_k), μ_k·W, s_y.
      const mu = w.grip ?? 1;
      expect(x.aSlip[k]).toBeCloseTo(10 / (Math.max(Math.abs(w.v), 0.5) * mu), 12);
      expect(x.fmaxN[k]).toBeCloseTo(mu * (w.load ?? 4000), 9);
      expect(x.sySlip[k]).toBe(0);
      // The secant of a linear tyre is K.
      const inv = 1 / (I_DT + R * R * K);
      expect(x.longC[k]).toBeCloseTo(K * I_DT * inv, 6);
      expect(x.wheelResp[k]).toBeCloseTo(R * K * inv, 12);
      expect(x.spinInvDen[k]).toBeCloseTo(inv, 15);
      expect(x.restForce[k]).toBe(0);
      expect(x.restSlope[k]).toBe(0);
      expect(s.gripDemand[k]).toBe(0);
    });
  });

  it('a range: only wheels from … to − 1 are solved', () => {
    const cfg = wheelCar();
    const { s, x } = setUp(cfg, rolling);
    // stageWheels sets up what every wheel's solve shares (radius, circle, dt, floor).
    stageWheels(s, cfg, x);
    s.wheelOmegaRadps.fill(-7);
    solveWheels(s, cfg, x, 1, 3);
    expect(s.wheelOmegaRadps[0]).toBe(-7);
    expect(s.wheelOmegaRadps[3]).toBe(-7);
    expect(s.wheelOmegaRadps[1]).not.toBe(-7);
    expect(s.wheelOmegaRadps[2]).not.toBe(-7);
  });

  it('a saturated tyre: the secant ±μW/u, and the demand |s| on the circle', () => {
    const cfg = wheelCar({ model: { frictionCircle: true } });
    const w: WheelIn = { v: 20, om: 20 / R, drive: 30000, lat: 0 };
    const { s, x } = setUp(cfg, four(w));
    stageWheels(s, cfg, x);
    const om = (30000 + I_DT * (20 / R) - R * 4000) / I_DT;
    expect(s.wheelOmegaRadps[0]).toBeCloseTo(om, 9);
    const u = om * R - 20;
    const k = 4000 / u;
    expect(x.longC[0]).toBeCloseTo((k * I_DT) / (I_DT + R * R * k), 9);
    expect(s.gripDemand[0]).toBeCloseTo(0.5 * u, 9);
  });

  it('on the circle the lateral demand goes to the axle solve; without it, it does not', () => {
    const w: WheelIn = { v: 20, om: 20 / R, drive: 100, lat: -0.3 };
    for (const circle of [true, false]) {
      const cfg = wheelCar({ model: { frictionCircle: circle } });
      const { s, x } = setUp(cfg, four(w));
      stageWheels(s, cfg, x);
      expect(x.sySlip[0]).toBe(circle ? -0.3 : 0);
      const om = s.wheelOmegaRadps[0]!;
      const sx = 0.5 * (om * R - 20);
      expect(s.gripDemand[0]).toBeCloseTo(circle ? Math.hypot(sx, 0.3) : 0.3, 12);
    }
  });

  it('u = 0 exactly: the tangent K (no secant 0/0)', () => {
    const cfg = wheelCar();
    const w: WheelIn = { v: 0, om: 0, drive: 0 };
    const { s, x } = setUp(cfg, four(w));
    stageWheels(s, cfg, x);
    const K = 4000 * 10 * 2;
    expect(s.wheelOmegaRadps[0]).toBe(0);
    expect(x.longC[0]).toBeCloseTo((K * I_DT) / (I_DT + R * R * K), 6);
  });

  it('|u| = 1e-9 exactly: still the tangent K, the secant F/u only beyond', () => {
    // Held wheels (ω = 0) on ground speeds ∓1e-9: u = ±1e-9 to the bit. In the linear range the
    // tangent is K = μW·a (a = C_t/(floor·μ) = 20), as at u = 0; F/u = μW·(a·1e-9)/1e-9 would be
    // K in exact arithmetic, not always in doubles, so a load where it rounds off K is picked.
    const cfg = wheelCar();
    let load = 4000;
    while ((load * (20 * 1e-9)) / 1e-9 === load * 20) load += 1;
    const wheels: WheelIn[] = [
      { v: -1e-9, om: 0, brake: 100, load },
      { v: 0, om: 0, brake: 100, load },
      { v: 1e-9, om: 0, brake: 100, load },
      { v: 0, om: 0, brake: 100, load },
    ];
    const { s, x } = setUp(cfg, wheels);
    stageWheels(s, cfg, x);
    for (let k = 0; k < 4; k++) expect(s.wheelOmegaRadps[k]).toBe(0);
    expect(x.longC[1]).toBeCloseTo(load * 20, 6);
    expect(x.longC[0]).toBe(x.longC[1]);
    expect(x.longC[2]).toBe(x.longC[3]);
  });

  it('a wheel the brake holds: the body sees k = F(0)/(−v), no spin response', () => {
    const cfg = wheelCar();
    // v = 0.2: a = 20, s_x(0) = −4, F(0) = −4000, h(0) = −600 − 1200: held by 2000.
    const w: WheelIn = { v: 0.2, om: 0.2 / R, brake: 2000 };
    const { s, x } = setUp(cfg, four(w));
    stageWheels(s, cfg, x);
    expect(s.wheelOmegaRadps[0]).toBe(0);
    expect(x.forceLong[0]).toBe(-4000);
    expect(x.restForce[0]).toBe(-4000);
    expect(x.longC[0]).toBeCloseTo(4000 / 0.2, 9);
    expect(x.wheelResp[0]).toBe(0);
    expect(x.spinInvDen[0]).toBe(0);
  });

  it('a locked clutch’s inertia on the driven wheels: I/dt from x.wheelInertia', () => {
    const cfg = wheelCar();
    const { s, x } = setUp(cfg, rolling);
    x.wheelInertia[2] = 9;
    stageWheels(s, cfg, x);
    const w = rolling[2]!;
    const K = gripK(w);
    const om = ((w.drive ?? 0) + 9000 * w.om + R * K * w.v) / (9000 + R * R * K);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    expect(x.spinInvDen[2]).toBeCloseTo(1 / (9000 + R * R * K), 15);
  });
});

describe('solveWheels: the Magic Formula tyre', () => {
  it('each wheel on the secant of its slips, its axle’s slip angle, and the MF record written', () => {
    const cfg = wheelCar({ model: { tyre: 'magicFormula', frictionCircle: true } });
    const wheels: WheelIn[] = [
      { v: 20, om: 20.2 / R, drive: 100 },
      { v: 20, om: 20.2 / R, drive: 100 },
      { v: 20, om: 20.4 / R, drive: 400 },
      { v: 20, om: 20.4 / R, drive: 400 },
    ];
    const { s, x } = setUp(cfg, wheels);
    x.sigma = 0;
    x.relax = false;
    x.alphaF = 0.03;
    x.alphaR = -0.01;
    stageWheels(s, cfg, x);
    for (const k of [0, 2]) {
      const w = wheels[k]!;
      const alpha = k < 2 ? 0.03 : -0.01;
      MF_IO.sigma = (w.om * R - 20) / 20;
      MF_IO.alpha = alpha;
      MF_IO.peakN = x.frictionN[k]!;
      mfSecants(cfg.mfLong, cfg.mfLat, true);
      const kk = MF_IO.gx / 20;
      expect(x.latSecant[k]).toBeCloseTo(MF_IO.gy, 6);
      expect(x.mfK[k]).toBeCloseTo(kk, 6);
      expect(x.mfFc[k]).toBe(0);
      const fy = MF_IO.gy * alpha;
      expect(x.mfCap[k]).toBeCloseTo(Math.sqrt(x.frictionN[k]! ** 2 - fy * fy), 6);
      const om = ((w.drive ?? 0) + I_DT * w.om + R * kk * 20) / (I_DT + R * R * kk);
      expect(s.wheelOmegaRadps[k]).toBeCloseTo(om, 9);
      expect(s.gripDemand[k]).toBeCloseTo(MF_IO.rho, 12);
      expect(x.relaxGain[k]).toBe(0);
    }
  });

  it('with relaxation: k = G_x·g + the carcass damping, and the body sees that tangent', () => {
    const cfg = wheelCar({ model: { tyre: 'magicFormula', frictionCircle: true } });
    const w: WheelIn = { v: 0.3, om: 0.3 / R + 0.5, drive: 10 };
    const { s, x } = setUp(cfg, four(w));
    x.sigma = 0.4;
    x.relax = true;
    s.relaxedSlipRatio.fill(0.01);
    stageWheels(s, cfg, x);
    // The carcass damping below the floor: (1 − v/floor)·min(2·√(B·C·D/σ · W/g), B·C·D/floor).
    const bcd = cfg.mfLong.b * cfg.mfLong.c * 4000;
    const damp = (1 - 0.3 / 0.5) * Math.min(2 * Math.sqrt((bcd / 0.4) * (4000 / 9.81)), bcd / 0.5);
    MF_IO.sigma = x.relaxQc[0]! + x.relaxGain[0]! * (w.om * R - 0.3);
    MF_IO.alpha = 0;
    MF_IO.peakN = 4000;
    mfSecants(cfg.mfLong, cfg.mfLat, true);
    const k = MF_IO.gx * x.relaxGain[0]! + damp;
    expect(x.mfK[0]).toBeCloseTo(k, 6);
    // The tangent, not the secant F/u (which f_c makes differ).
    expect(x.mfFc[0]).not.toBe(0);
    expect(x.longC[0]).toBeCloseTo((k * I_DT) / (I_DT + R * R * k), 6);
    // At speed (above the floor) no damping.
    const f = setUp(cfg, [{ v: 20, om: 20.2 / R }, { v: 20, om: 20.2 / R }, w, w]);
    f.x.sigma = 0.4;
    f.x.relax = true;
    f.s.relaxedSlipRatio.fill(0.01);
    stageWheels(f.s, cfg, f.x);
    MF_IO.sigma = f.x.relaxQc[0]! + f.x.relaxGain[0]! * 0.2;
    mfSecants(cfg.mfLong, cfg.mfLat, true);
    expect(f.x.mfK[0]).toBeCloseTo(MF_IO.gx * f.x.relaxGain[0]!, 6);
  });
});

describe('rolling wheels', () => {
  it('drive forces up to μ·W, the brakes on the body capped at μ·W each, no slip', () => {
    const cfg = wheelCar({ model: { wheels: 'rolling' } });
    const wheels: WheelIn[] = [
      { v: 20, om: 0, drive: 300, brake: 600, lat: -0.4 },
      { v: 20, om: 0, drive: -3000, brake: 6000, load: 3000, grip: 0.5 },
      { v: 20, om: 0, drive: 3000, brake: 0, load: 5000, lat: 0.2 },
      { v: 20, om: 0, drive: 900, brake: 300, load: 2000 },
    ];
    const { s, x } = setUp(cfg, wheels);
    x.bodyBrakeN = 100;
    s.slipRatio.fill(0.3);
    x.longC.fill(5);
    x.wheelResp.fill(5);
    stageWheels(s, cfg, x);
    // Limits μ·g·W: 4000, 1500, 5000, 2000.
    expect([...x.forceLong].map((f) => +f.toFixed(9))).toEqual([1000, -1500, 5000, 2000]);
    // Brakes τ/r: 2000, 20000 → 1500, 0, 1000; on top of the 100 already there.
    expect(x.bodyBrakeN).toBeCloseTo(100 + 2000 + 1500 + 0 + 1000, 9);
    expect([...s.slipRatio]).toEqual([0, 0, 0, 0]);
    expect([...s.gripDemand].map((d) => +d.toFixed(12))).toEqual([0.4, 0, 0.2, 0]);
    expect([...x.longC]).toEqual([0, 0, 0, 0]);
    expect([...x.wheelResp]).toEqual([0, 0, 0, 0]);
    expect(x.centreHeld).toBe(false);
  });

  it('on the MF tyre: the limit is D, the lateral secant at σ = 0 and ρ the demand', () => {
    const cfg = wheelCar({
      model: { wheels: 'rolling', tyre: 'magicFormula', frictionCircle: true },
    });
    const w: WheelIn = { v: 20, om: 0, drive: 30000, load: 4000 };
    const { s, x } = setUp(cfg, four(w));
    x.frictionN.set([4500, 4500, 3500, 3500]);
    x.alphaF = 0.05;
    x.alphaR = 0.02;
    stageWheels(s, cfg, x);
    expect([...x.forceLong]).toEqual([4500, 4500, 3500, 3500]);
    for (const k of [0, 1, 2, 3]) {
      MF_IO.sigma = 0;
      MF_IO.alpha = k < 2 ? 0.05 : 0.02;
      MF_IO.peakN = x.frictionN[k]!;
      mfSecants(cfg.mfLong, cfg.mfLat, true);
      expect(x.latSecant[k]).toBeCloseTo(MF_IO.gy, 9);
      expect(s.gripDemand[k]).toBeCloseTo(MF_IO.rho, 12);
    }
  });
});

describe('stageWheels', () => {
  it('clears the slide flags and the centre’s hold, starts from the state’s spins', () => {
    const cfg = wheelCar();
    const { s, x } = setUp(cfg, rolling);
    x.omega0.fill(123);
    stageWheels(s, cfg, x);
    expect([...x.slideOn]).toEqual([0, 0, 0, 0]);
    expect(x.centreHeld).toBe(false);
    expect([...x.omega0]).toEqual(rolling.map((w) => w.om));
    rolling.forEach((w, k) => {
      const K = gripK(w);
      const om = gripSpin(w.drive ?? 0, w.om, w.v, K);
      expect(s.wheelOmegaRadps[k]).toBeCloseTo(om, 9);
    });
  });

  it('a locked rear axle: both rear wheels at one spin, the fronts on their own', () => {
    const cfg = wheelCar({ drivetrain: { differential: 'locked' } });
    const wheels: WheelIn[] = [
      { v: 20, om: 20 / R, drive: 0 },
      { v: 20, om: 20 / R, drive: 0 },
      { v: 19, om: 20 / R, drive: 500 },
      { v: 21, om: 20 / R, drive: 500 },
    ];
    const { s, x } = setUp(cfg, wheels);
    stageWheels(s, cfg, x);
    // The shared spin: 2·I/dt·ω + r·K·(2·ω·r − 40) = 1000 + I/dt·2·ω0, K = 4000·10/v each.
    const k1 = 40000 / 19;
    const k2 = 40000 / 21;
    const om =
      (1000 + 2 * I_DT * (20 / R) + R * (k1 * 19 + k2 * 21)) / (2 * I_DT + R * R * (k1 + k2));
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    expect(s.wheelOmegaRadps[3]).toBeCloseTo(om, 9);
    expect(x.pairOn[1]).toBe(1);
    expect(x.pairOn[0]).toBe(0);
    expect(s.wheelOmegaRadps[0]).toBeCloseTo(20 / R, 9);
  });

  it('a limited-slip rear axle past its bound: the wheels on their own with the biased torques', () => {
    const cfg = wheelCar({
      drivetrain: { differential: 'limitedSlip', lsdPreloadNm: 100, lsdLockingRatio: 0.3 },
    });
    const wheels: WheelIn[] = [
      { v: 20, om: 20 / R },
      { v: 20, om: 20 / R },
      { v: 19, om: 20 / R, drive: 500 },
      { v: 21, om: 20 / R, drive: 500 },
    ];
    const { s, x } = setUp(cfg, wheels);
    stageWheels(s, cfg, x);
    // Bound 100 + 0.3·1000 = 400 against a locked split far wider: 700 to the slower-on-ground
    // wheel's side (the faster-turning one relative to its ground), 300 to the other.
    expect(x.driveNm[2]).toBeCloseTo(700, 9);
    expect(x.driveNm[3]).toBeCloseTo(300, 9);
    for (const k of [2, 3]) {
      const w = wheels[k]!;
      const K = gripK(w);
      const om = gripSpin(x.driveNm[k]!, w.om, w.v, K);
      expect(s.wheelOmegaRadps[k]).toBeCloseTo(om, 9);
    }
    expect(x.pairOn[1]).toBe(0);
  });

  it('a locked front axle on a front-wheel-drive car, and the MF tyre solves its wheels first', () => {
    const cfg = wheelCar({
      drivetrain: { layout: 'fwd', differential: 'locked' },
      model: { tyre: 'magicFormula' },
    });
    const wheels: WheelIn[] = [
      { v: 19, om: 20 / R, drive: 500 },
      { v: 21, om: 20 / R, drive: 500 },
      { v: 20, om: 20 / R },
      { v: 20, om: 20 / R },
    ];
    const { s, x } = setUp(cfg, wheels);
    x.sigma = 0;
    x.relax = false;
    stageWheels(s, cfg, x);
    expect(s.wheelOmegaRadps[0]).toBeCloseTo(s.wheelOmegaRadps[1]!, 12);
    expect(x.pairOn[0]).toBe(1);
    // The MF secants the pair solve used came from each wheel's own solve.
    expect(x.mfK[0]).toBeGreaterThan(0);
  });
});

const K_RPM = 60 / (2 * Math.PI);

/** The car of the clutch's cases: the engine of helpers.ts (I_e = 0.2 kg·m²), gears 3 and 2 over 4. */
function clutchCar(): CarConfig {
  return wheelCar({
    engine: segmentedEngine(0.2),
    gearbox: {
      ratios: [3, 2],
      differentialRatio: 4,
      efficiency: 0.8,
      clutchMaxTorqueNm: 700,
      autoShift: false,
    },
    model: { drive: 'engine' },
  });
}

/** First gear, the engine at 2000 rpm at full throttle, and the engine stage run on it. */
function engineAt2000(s: CarState, cfg: CarConfig, x: StepContext): void {
  s.gear = 1;
  s.engineOmegaRadps = 2000 / K_RPM;
  x.throttle = 1;
  stageEngineDrive(s, cfg, x);
}

describe('stageWheels: the wiring to the other solvers', () => {
  it('the lecture tyre sliding on the circle in a dynamic model: its demands turned (slide-demands.ts)', () => {
    // Last step's demand 3 (fully sliding), this step's lateral 0.5, the patch sliding across at
    // 2 m/s: the demand becomes a·v_across = C_t/(μ·g·max(|v|, floor))·2 = 10/20·2 = 1.
    const wheels: WheelIn[] = rolling.map((w) => ({ ...w, lat: 0.5 }));
    for (const [model, on] of [
      [{ frictionCircle: true }, true],
      [{ frictionCircle: false }, false],
      [{ frictionCircle: true, lateral: 'kinematic' as const }, false],
      [{ frictionCircle: true, tyre: 'magicFormula' as const }, false],
    ] as const) {
      const cfg = wheelCar({ model });
      const { s, x } = setUp(cfg, wheels);
      s.gripDemand.set([3, 0, 0, 0]);
      x.patchLat.set([2, 0, 0, 0]);
      stageWheels(s, cfg, x);
      expect([...x.slideOn]).toEqual(on ? [1, 0, 0, 0] : [0, 0, 0, 0]);
      if (on) expect(x.lateralDemand[0]).toBeCloseTo(1, 12);
      else expect(x.lateralDemand[0]).toBe(0.5);
    }
  });

  it('an engine behind a locked clutch: the driven wheels carry I_w + ½·G²·I_e, and it holds', () => {
    const cfg = clutchCar();
    const G = 12;
    const om0 = 2000 / (K_RPM * G);
    const v = om0 * R;
    const { s, x } = setUp(cfg, four({ v, om: om0 }));
    engineAt2000(s, cfg, x);
    expect(x.clutchOn).toBe(true);
    stageWheels(s, cfg, x);
    // τ_e(2000 rpm) = 350 N·m: each rear wheel gets ½·G·η·350 = 1680 N·m, its inertia
    // 0.9 + ½·144·0.2 = 15.3 kg·m² (the curve rises: no slope term), no lead.
    const K = (4000 * 10) / v;
    const iDt = 15300;
    const om = (1680 + iDt * om0 + R * K * v) / (iDt + R * R * K);
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(om, 9);
    expect(s.wheelOmegaRadps[3]).toBeCloseTo(om, 9);
    expect(x.clutch.locked).toBe(true);
    // The fronts roll on at their own inertia.
    expect(s.wheelOmegaRadps[0]).toBeCloseTo(om0, 9);
  });

  it('a clutch that cannot hold: the driven wheels solved again on their own with its torque', () => {
    const cfg = clutchCar();
    // The engine at 2000 rpm, the wheels at 2 m/s (the gearbox at 764 rpm): the try would have
    // to drag the engine down by far more than the clutch carries.
    const om0 = 2 / R;
    const { s, x } = setUp(cfg, four({ v: 2, om: om0 }));
    engineAt2000(s, cfg, x);
    stageWheels(s, cfg, x);
    expect(x.clutch.locked).toBe(false);
    expect([...x.wheelInertia].map((i) => +i.toFixed(12))).toEqual([0.9, 0.9, 0.9, 0.9]);
    for (const k of [2, 3]) {
      // The clutch's torque through the gearbox, and the wheel's own backward-Euler step
      // I/dt·(ω − ω0) + r·4000·clamp(5·(ω·r − 2), ±1) = τ, by bisection.
      const tau = x.driveNm[k]!;
      expect(tau).toBeGreaterThan(0);
      let lo = -1000;
      let hi = 1000;
      for (let i = 0; i < 200; i++) {
        const m = 0.5 * (lo + hi);
        const h = I_DT * (m - om0) + R * 4000 * Math.max(-1, Math.min(1, 5 * (m * R - 2))) - tau;
        if (h > 0) hi = m;
        else lo = m;
      }
      expect(s.wheelOmegaRadps[k]).toBeCloseTo(0.5 * (lo + hi), 9);
    }
  });

  it('a locked centre: the carriers end equal, the drive torque kept, the centre held', () => {
    for (const [differential, tyre] of [
      ['open', 'lecture'],
      ['locked', 'lecture'],
      ['locked', 'magicFormula'],
    ] as const) {
      const cfg = wheelCar({
        drivetrain: {
          layout: 'awd',
          centreDifferential: 'locked',
          frontTorqueShare: 0.4,
          differential,
        },
        model: { tyre },
      });
      const { s, x } = setUp(cfg, [
        { v: 20, om: 20 / R + 1, drive: 200 },
        { v: 20.5, om: 20 / R + 1, drive: 200 },
        { v: 19.5, om: 20 / R, drive: 300 },
        { v: 20, om: 20 / R, drive: 300 },
      ]);
      x.sigma = 0;
      x.relax = false;
      stageWheels(s, cfg, x);
      const w = s.wheelOmegaRadps;
      expect(0.5 * (w[0]! + w[1]!)).toBeCloseTo(0.5 * (w[2]! + w[3]!), 8);
      expect(x.driveNm[0]! + x.driveNm[1]! + x.driveNm[2]! + x.driveNm[3]!).toBeCloseTo(1000, 6);
      expect(x.centreHeld).toBe(true);
      if (differential === 'open') {
        expect([...x.pairOn]).toEqual([0, 0]);
        // Each wheel on its own at its final drive torque (the lecture tyre's closed form).
        if (tyre === 'lecture') {
          for (let k = 0; k < 4; k++) {
            const vk = [20, 20.5, 19.5, 20][k]!;
            const K = 40000 / vk;
            const om0 = k < 2 ? 20 / R + 1 : 20 / R;
            const om = gripSpin(x.driveNm[k]!, om0, vk, K);
            expect(w[k]).toBeCloseTo(om, 8);
          }
        }
      } else {
        expect(w[0]).toBeCloseTo(w[1]!, 12);
        expect(w[2]).toBeCloseTo(w[3]!, 12);
        expect([...x.pairOn]).toEqual([1, 1]);
        expect([...x.spinInvDen]).toEqual([0, 0, 0, 0]);
        if (tyre === 'magicFormula') {
          // Each axle's shared spin solves 2·I/dt·ω + r·Σ clamp(k·(ω·r − v), ±D) = τ + I/dt·Σω0
          // with the secants k = G_x/d of the start's slips (mfSecants, D = 4000, α = 0).
          for (const a of [0, 1]) {
            let lhs = 2 * I_DT * w[2 * a]!;
            let rhs = x.driveNm[2 * a]! + x.driveNm[2 * a + 1]!;
            for (const k of [2 * a, 2 * a + 1]) {
              const vk = [20, 20.5, 19.5, 20][k]!;
              const om0 = k < 2 ? 20 / R + 1 : 20 / R;
              MF_IO.sigma = (om0 * R - vk) / vk;
              MF_IO.alpha = 0;
              MF_IO.peakN = 4000;
              mfSecants(cfg.mfLong, cfg.mfLat, false);
              const kk = MF_IO.gx / vk;
              lhs += R * Math.max(-4000, Math.min(4000, kk * (w[k]! * R - vk)));
              rhs += I_DT * om0;
            }
            expect(lhs).toBeCloseTo(rhs, 5);
          }
        }
      }
    }
  });

  it('a locked centre over limited-slip axles past their bound: the axles’ wheels on their own', () => {
    const cfg = wheelCar({
      drivetrain: {
        layout: 'awd',
        centreDifferential: 'locked',
        frontTorqueShare: 0.5,
        differential: 'limitedSlip',
        lsdPreloadNm: 0,
        lsdLockingRatio: 0,
      },
    });
    const { s, x } = setUp(cfg, [
      { v: 19, om: 20 / R, drive: 250 },
      { v: 21, om: 20 / R, drive: 250 },
      { v: 19, om: 20 / R, drive: 250 },
      { v: 21, om: 20 / R, drive: 250 },
    ]);
    stageWheels(s, cfg, x);
    // A bound of 0: each axle's wheels share its torque equally and turn on their own.
    expect(x.driveNm[0]).toBeCloseTo(x.driveNm[1]!, 9);
    expect(s.wheelOmegaRadps[0]).not.toBeCloseTo(s.wheelOmegaRadps[1]!, 6);
    expect([...x.pairOn]).toEqual([0, 0]);
    expect(x.spinInvDen[0]).toBeGreaterThan(0);
    for (let k = 0; k < 4; k++) {
      const vk = [19, 21, 19, 21][k]!;
      const K = 40000 / vk;
      const om = gripSpin(x.driveNm[k]!, 20 / R, vk, K);
      expect(s.wheelOmegaRadps[k]).toBeCloseTo(om, 8);
    }
  });

  it('a locked front axle (fwd, the lecture tyre): the rears on their own, off their rest spin', () => {
    const cfg = wheelCar({ drivetrain: { layout: 'fwd', differential: 'locked' } });
    const wheels: WheelIn[] = [
      { v: 19, om: 20 / R, drive: 500 },
      { v: 21, om: 20 / R, drive: 500 },
      { v: 19.5, om: 20 / R + 2, load: 3000, grip: 0.5 },
      { v: 20.5, om: 20 / R - 2 },
    ];
    const { s, x } = setUp(cfg, wheels);
    stageWheels(s, cfg, x);
    expect(s.wheelOmegaRadps[0]).toBeCloseTo(s.wheelOmegaRadps[1]!, 12);
    expect([...x.pairOn]).toEqual([1, 0]);
    for (const k of [2, 3]) {
      const w = wheels[k]!;
      const K = gripK(w);
      const om = gripSpin(0, w.om, w.v, K);
      expect(s.wheelOmegaRadps[k]).toBeCloseTo(om, 9);
    }
    // The pair's tyre coefficients: a = C_t/(max(|v|, floor)·μ·g), μ·g·W.
    expect(x.aSlip[0]).toBeCloseTo(10 / 19, 12);
    expect(x.fmaxN[0]).toBeCloseTo(4000, 9);
  });

  it('the pair’s coefficients on a slippery wheel near rest: the floor and the surface’s μ·g', () => {
    const cfg = wheelCar({
      drivetrain: { differential: 'locked' },
      tyres: { frictionCoefficient: 0.8 },
    });
    const wheels: WheelIn[] = [
      { v: 0.1, om: 0.1 / R },
      { v: 0.1, om: 0.1 / R },
      { v: 0.1, om: 0.1 / R, drive: 5, grip: 0.5 },
      { v: -0.2, om: -0.2 / R, drive: 5 },
    ];
    const { s, x } = setUp(cfg, wheels);
    stageWheels(s, cfg, x);
    expect(x.aSlip[2]).toBeCloseTo(10 / (0.5 * 0.8 * 0.5), 12);
    expect(x.fmaxN[2]).toBeCloseTo(0.8 * 0.5 * 4000, 9);
    expect(x.aSlip[3]).toBeCloseTo(10 / (0.5 * 0.8), 12);
  });

  it('a limited-slip front axle past its bound: its wheels again on their own', () => {
    const cfg = wheelCar({
      drivetrain: {
        layout: 'fwd',
        differential: 'limitedSlip',
        lsdPreloadNm: 100,
        lsdLockingRatio: 0.3,
      },
    });
    const wheels: WheelIn[] = [
      { v: 19, om: 20 / R, drive: 500 },
      { v: 21, om: 20 / R, drive: 500 },
      { v: 20, om: 20 / R },
      { v: 20, om: 20 / R },
    ];
    const { s, x } = setUp(cfg, wheels);
    stageWheels(s, cfg, x);
    expect(x.driveNm[0]).toBeCloseTo(700, 9);
    expect(x.driveNm[1]).toBeCloseTo(300, 9);
    for (const k of [0, 1]) {
      const w = wheels[k]!;
      const K = gripK(w);
      const om = gripSpin(x.driveNm[k]!, w.om, w.v, K);
      expect(s.wheelOmegaRadps[k]).toBeCloseTo(om, 9);
    }
  });
});
