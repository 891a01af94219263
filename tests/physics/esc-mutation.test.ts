/**
 * packages/car-physics-engine/src/physics/esc.ts against the linear bicycle model and hand-computed brake torques (issue
 * 26, mutation testing; see docs/tests.md#mutation-testing).
 *
 * The yaw reference: the steady state of the linear bicycle model is solved here as its two
 * equations (lateral force and yaw moment, small angles),
 *   m·v·r = F_f + F_r,  b·F_f = c·F_r,  F_f = C_f·(δ − (v_y + b·r)/v),  F_r = −C_r·(v_y − c·r)/v,
 * for v_y and r by Cramer's rule, with the axles' cornering stiffnesses C_f, C_r taken from the
 * tyre's own curve at the static loads W_f = (c/L)·m·g, W_r = (b/L)·m·g: C_a·W on the lecture
 * tyre, the slope at 0 of two Magic Formula tyres at W/2 each (a central difference of
 * D·sin(C·atan(B·α − E·(B·α − atan B·α))), D = μ(W/2)·W/2) on that one. The understeer gradient
 * is checked against the closed forms K = (m/L)·(c/C_f − b/C_r) and, on the lecture tyre,
 * K = (1/C_a,f − 1/C_a,r)/g.
 *
 * The brake: stageEsc is called directly with a step context written by hand, on the lecture
 * tyre without the friction circle and the wheels of abs-mutation.test.ts: r = 0.3 m, I_w =
 * 0.9 kg·m², dt = 1 ms, μ = 1, C_t = 10, ABS target 0.8·σ_p, W = 4000 N: a free-rolling wheel
 * at 20 m/s has the brake limit 900·16/3 + 0.3·3200 = 5760 N·m (the cap that keeps ESC from
 * locking it) and the grip r·μ·W = 1200 N·m (its activity is the torque over that).
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { brakeLimitNm } from '../../packages/car-physics-engine/src/physics/abs';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  ESC_IO,
  ESC_MIN_SPEED_MPS,
  stageEsc,
  writeYawReference,
} from '../../packages/car-physics-engine/src/physics/esc';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { G, car, start } from './helpers';

const R = 0.3;
const V = 20;
const LIMIT = 5760;
const GRIP = 1200;
const B = 1.2;
const C = 1.5;
const L = B + C;
const M = 1500;

function escCar(patch: ParamPatch = {}): CarConfig {
  return car('corvette', {
    chassis: { massKg: M, cgToFrontAxleM: B, cgToRearAxleM: C, ...patch.chassis },
    wheels: { radiusM: R, massKg: 20 },
    tyres: {
      frictionCoefficient: 1,
      tractionStiffness: 10,
      corneringStiffnessFront: 20,
      corneringStiffnessRear: 30,
      ...patch.tyres,
    },
    aids: {
      esc: true,
      absSlipFactor: 0.8,
      escGainNmPerRadps: 5000,
      escDeadbandRadps: 0.1,
      ...patch.aids,
    },
    model: { frictionCircle: false, ...patch.model },
  });
}

/** The axles' cornering stiffnesses C_f, C_r (N/rad) from the tyre's curve (file comment). */
function axleStiffness(cfg: CarConfig): [number, number] {
  const t = cfg.params.tyres;
  const m = cfg.params.chassis.massKg;
  const wf = (C / L) * m * G;
  const wr = (B / L) * m * G;
  if (cfg.params.model.tyre === 'lecture') {
    return [t.corneringStiffnessFront * wf, t.corneringStiffnessRear * wr];
  }
  const slope = (axleLoad: number): number => {
    const fz = axleLoad / 2;
    const mu =
      t.frictionCoefficient *
      Math.max(0.2, 1 - (t.loadSensitivity * (fz - t.nominalLoadN)) / t.nominalLoadN);
    const f = (a: number): number => {
      const ba = t.mfLatB * a;
      return mu * fz * Math.sin(t.mfLatC * Math.atan(ba - t.mfLatE * (ba - Math.atan(ba))));
    };
    const h = 1e-6;
    return (2 * (f(h) - f(-h))) / (2 * h);
  };
  return [slope(wf), slope(wr)];
}

/** The bicycle model's steady yaw rate at v, δ (the file's comment), rad/s. */
function bicycleYawRate(cfg: CarConfig, v: number, delta: number): number {
  const [cf, cr] = axleStiffness(cfg);
  const m = cfg.params.chassis.massKg;
  // a11·v_y + a12·r = b1, a21·v_y + a22·r = b2.
  const a11 = -(cf + cr) / v;
  const a12 = -(cf * B - cr * C) / v - m * v;
  const a21 = (-B * cf + C * cr) / v;
  const a22 = -(B * B * cf + C * C * cr) / v;
  const b1 = -cf * delta;
  const b2 = -B * cf * delta;
  return (a11 * b2 - a21 * b1) / (a11 * a22 - a12 * a21);
}

function yawReference(cfg: CarConfig, v: number, delta: number): { ref: number; k: number } {
  const x = createStepContext();
  x.vx = v;
  x.delta = delta;
  ESC_IO[0] = Number.NaN;
  writeYawReference(cfg, x);
  return { ref: ESC_IO[0]!, k: ESC_IO[1]! };
}

/**
 * The critical speed of an oversteering car (K < 0): the double within 50 ulps of √(L/−K)
 * at which L + K·v·v rounds to 0, or √(L/−K) itself if none does.
 */
function criticalSpeed(wheelbase: number, k: number): number {
  const v0 = Math.sqrt(-wheelbase / k);
  const buf = new Float64Array(1);
  const bits = new BigInt64Array(buf.buffer);
  buf[0] = v0;
  const b0 = bits[0]!;
  for (let i = -50n; i <= 50n; i++) {
    bits[0] = b0 + i;
    const v = buf[0]!;
    if (wheelbase + k * v * v === 0) return v;
  }
  return v0;
}

let under: CarConfig;
let over: CarConfig;
let mfCar: CarConfig;
let mfFrontFloor: CarConfig;
let mfFloor: CarConfig;

beforeAll(() => {
  // C_a 20/30: understeer; 30/20: oversteer.
  under = escCar();
  over = escCar({ tyres: { corneringStiffnessFront: 30, corneringStiffnessRear: 20 } });
  mfCar = escCar({
    model: { tyre: 'magicFormula' },
    tyres: { frictionCoefficient: 0.9, loadSensitivity: 0.1, nominalLoadN: 4000 },
  });
  // Static loads per tyre 4088 N (front) and 3270 N (rear). Against F_z0 = 1400 N with k = 0.5,
  // 1 − k·(F_z − F_z0)/F_z0 is 0.04 at the front (held at 0.2) and 0.33 at the rear; against
  // F_z0 = 500 N both are held at 0.2.
  mfFrontFloor = escCar({
    model: { tyre: 'magicFormula' },
    tyres: { frictionCoefficient: 0.9, loadSensitivity: 0.5, nominalLoadN: 1400 },
  });
  mfFloor = escCar({
    model: { tyre: 'magicFormula' },
    tyres: { frictionCoefficient: 0.9, loadSensitivity: 0.5, nominalLoadN: 500 },
  });
});

describe('writeYawReference: the bicycle model’s steady yaw rate', () => {
  it('the lecture tyre: K = (1/C_a,f − 1/C_a,r)/g = (m/L)·(c/C_f − b/C_r)', () => {
    const kLecture = (1 / 20 - 1 / 30) / G;
    const [cf, cr] = axleStiffness(under);
    expect((M / L) * (C / cf - B / cr)).toBeCloseTo(kLecture, 15);
    expect(yawReference(under, V, 0.05).k).toBeCloseTo(kLecture, 15);
    expect(yawReference(over, V, 0.05).k).toBeCloseTo(-kLecture, 15);
  });

  for (const [name, get] of [
    ['understeering', () => under],
    ['oversteering', () => over],
    ['Magic Formula', () => mfCar],
    ['Magic Formula, the front tyres’ μ(F_z) at its floor', () => mfFrontFloor],
    ['Magic Formula, every tyre’s μ(F_z) at its floor', () => mfFloor],
  ] as const) {
    it(`${name} car: r_ref = v·δ/(L + K·v²), the two-equation solve`, () => {
      const cfg = get();
      const [cf, cr] = axleStiffness(cfg);
      const kClosed = (M / L) * (C / cf - B / cr);
      for (const [v, delta] of [
        [V, 0.02],
        [V, -0.02],
        [12, 0.04],
      ] as const) {
        const { ref, k } = yawReference(cfg, v, delta);
        expect(k).toBeCloseTo(kClosed, 9);
        const expected = bicycleYawRate(cfg, v, delta);
        expect(Math.abs(expected - (v * delta) / (L + kClosed * v * v))).toBeLessThan(1e-9);
        expect(Math.abs(ref / expected - 1)).toBeLessThan(1e-6);
        // Under the grip's limit μ·g/v here.
        expect(Math.abs(ref)).toBeLessThan((cfg.params.tyres.frictionCoefficient * G) / v);
      }
    });
  }

  it('Magic Formula: every tyre at its μ floor has C ∝ W, a neutral car (K = 0)', () => {
    expect(yawReference(mfFloor, V, 0.02).k).toBeCloseTo(0, 15);
    // and the other two are not neutral, one each way
    expect(yawReference(mfCar, V, 0.02).k).toBeGreaterThan(5e-5);
    expect(yawReference(mfFrontFloor, V, 0.02).k).toBeGreaterThan(1e-3);
  });

  it('a new config gets its own gradient (K is cached per config, never across)', () => {
    const kU = (1 / 20 - 1 / 30) / G;
    for (const [cfg, k] of [
      [under, kU],
      [over, -kU],
      [under, kU],
    ] as const) {
      expect(yawReference(cfg, V, 0.02).k).toBeCloseTo(k, 15);
    }
  });

  it('is limited by μ·g/v: a large wheel angle on an understeering car', () => {
    // 30·0.3/(2.7 + K·900) ≈ 3.1 rad/s, far past 9.81/30.
    expect(yawReference(under, 30, 0.3).ref).toBeCloseTo(G / 30, 12);
    expect(yawReference(under, 30, -0.3).ref).toBeCloseTo(-G / 30, 12);
  });

  it('past an oversteering car’s critical speed √(L/−K): ±μ·g/v with the wheel angle’s sign', () => {
    const vCrit = Math.sqrt(L / ((1 / 20 - 1 / 30) / G));
    expect(vCrit).toBeGreaterThan(39);
    expect(vCrit).toBeLessThan(41);
    const v = 50;
    expect(yawReference(over, v, 0.02).ref).toBeCloseTo(G / v, 12);
    expect(yawReference(over, v, -0.02).ref).toBeCloseTo(-G / v, 12);
    expect(yawReference(over, v, 0).ref).toBe(0);
    // At it: L + K·v² = 0. The speed is the double nearest √(L/−K) at which the sum rounds to
    // exactly 0 (C_a,f 25, C_a,r 20 has one), where the yaw rate asked for is the limit's too,
    // and 0 with the wheels straight (not 0/0).
    const at = escCar({ tyres: { corneringStiffnessFront: 25, corneringStiffnessRear: 20 } });
    const kAt = yawReference(at, V, 0).k;
    expect(kAt).toBeCloseTo((1 / 25 - 1 / 20) / G, 15);
    const vc = criticalSpeed(L, kAt);
    expect(yawReference(at, vc, 0).ref).toBe(0);
    expect(yawReference(at, vc, 0.02).ref).toBeCloseTo(G / vc, 12);
    expect(yawReference(at, vc, -0.02).ref).toBeCloseTo(-G / vc, 12);
    // Below it, the linear model's (amplified) yaw rate: 20·0.02/(2.7 − K·400).
    const k = (1 / 20 - 1 / 30) / G;
    expect(yawReference(over, V, 0.02).ref).toBeCloseTo((V * 0.02) / (L - k * V * V), 12);
  });
});

/** A car at V going straight on, its wheels free rolling at V, each at 4000 N (see above). */
function setUp(cfg: CarConfig, yr: number, delta: number): { s: CarState; x: StepContext } {
  const s = start(cfg);
  const x = createStepContext();
  x.dt = 0.001;
  x.mfTyre = false;
  x.dynamic = true;
  x.vx = V;
  x.yr = yr;
  x.delta = delta;
  s.escActive = 0;
  for (let k = 0; k < 4; k++) {
    x.groundSpeed[k] = V;
    x.driveNm[k] = 0;
    x.brakeNm[k] = 0;
    x.frictionN[k] = 4000;
    s.wheelOmegaRadps[k] = V / R;
    s.wheelLoadN[k] = 4000;
  }
  return { s, x };
}

/** The understeering car's r_ref at V, from the closed form. */
function ref(delta: number): number {
  const k = (1 / 20 - 1 / 30) / G;
  return (V * delta) / (L + k * V * V);
}

function braked(x: StepContext): number[] {
  return [...x.brakeNm];
}

describe('stageEsc: which wheel, and how hard', () => {
  // The gain 5000 N·m per rad/s beyond the deadband 0.1 rad/s.
  const cases = [
    // [name, δ, r, the wheel braked]
    ['oversteer in a left turn: the outer (right) front', 0.05, 0.5, 1],
    ['oversteer in a right turn: the outer (left) front', -0.05, -0.5, 0],
    ['understeer in a left turn: the inner (left) rear', 0.05, 0.1, 2],
    ['understeer in a right turn: the inner (right) rear', -0.05, -0.1, 3],
    ['no rotation at all with the wheels turned left: understeer, left rear', 0.05, 0, 2],
    ['a spin after the steering is centred (r > 0): the right front', 0, 0.3, 1],
    ['a spin to the right after the steering is centred: the left front', 0, -0.3, 0],
  ] as const;
  for (const [name, delta, yr, wheel] of cases) {
    it(`${name}: τ = G·(|r − r_ref| − d), activity τ/(r·μ·W)`, () => {
      const { s, x } = setUp(under, yr, delta);
      stageEsc(s, under, x);
      const torque = 5000 * (Math.abs(yr - ref(delta)) - 0.1);
      expect(torque).toBeGreaterThan(0);
      expect(torque).toBeLessThan(GRIP);
      const want = [0, 0, 0, 0];
      want[wheel] = torque;
      const got = braked(x);
      for (let k = 0; k < 4; k++) expect(got[k]).toBeCloseTo(want[k]!, 9);
      expect(s.escActive).toBeCloseTo(torque / GRIP, 12);
    });
  }

  it('the torque is proportional to the gain', () => {
    const stiff = escCar({ aids: { escGainNmPerRadps: 2500 } });
    const { s, x } = setUp(stiff, 0.5, 0.05);
    stageEsc(s, stiff, x);
    expect(x.brakeNm[1]).toBeCloseTo(2500 * (0.5 - ref(0.05) - 0.1), 9);
  });

  it('adds to a brake already on the wheel', () => {
    const { s, x } = setUp(under, 0.1, 0.05);
    x.brakeNm[2] = 300;
    stageEsc(s, under, x);
    expect(x.brakeNm[2]).toBeCloseTo(300 + 5000 * (ref(0.05) - 0.1 - 0.1), 9);
  });

  it('a wheel with no grip (no load, either zero) reports full activity', () => {
    for (const zero of [0, -0]) {
      const { s, x } = setUp(under, 0.5, 0.05);
      x.frictionN[1] = zero;
      s.wheelLoadN[1] = zero;
      stageEsc(s, under, x);
      expect(x.brakeNm[1]).toBeGreaterThan(0);
      expect(s.escActive).toBe(1);
    }
  });
});

describe('stageEsc: capped at the ABS limit, so that it never locks a wheel', () => {
  let hard: CarConfig;
  beforeAll(() => {
    // 200 000 N·m per rad/s: far more than any wheel can take.
    hard = escCar({ aids: { escGainNmPerRadps: 200000 } });
  });

  it('a free-rolling wheel at 20 m/s is braked to its limit, 5760 N·m, and no further', () => {
    const { s, x } = setUp(hard, 0.5, 0.05);
    stageEsc(s, hard, x);
    expect(x.brakeNm[1]).toBeCloseTo(LIMIT, 6);
    expect(braked(x).filter((b) => b !== 0)).toHaveLength(1);
    expect(s.escActive).toBe(1);
  });

  it('a brake already on the wheel counts against the limit', () => {
    const { s, x } = setUp(hard, 0.5, 0.05);
    x.brakeNm[1] = 1000;
    stageEsc(s, hard, x);
    expect(x.brakeNm[1]).toBeCloseTo(LIMIT, 6);
  });

  it('a wheel braked past its limit gets nothing more, and no activity', () => {
    for (const before of [LIMIT + 10, 6000]) {
      const { s, x } = setUp(hard, 0.5, 0.05);
      x.brakeNm[1] = before;
      stageEsc(s, hard, x);
      expect(x.brakeNm[1]).toBe(before);
      expect(s.escActive).toBe(0);
    }
  });

  it('a small demand is not rounded up to the limit', () => {
    const { s, x } = setUp(under, 0.5, 0.05);
    stageEsc(s, under, x);
    expect(x.brakeNm[1]).toBeLessThan(0.2 * LIMIT);
  });
});

describe('stageEsc: when it does nothing', () => {
  it('within the deadband and at its edge: no brake, no activity, no brake limit computed', () => {
    for (const [delta, yr] of [
      [0.05, ref(0.05) + 0.05],
      [0.05, ref(0.05) - 0.05],
      // r_ref(0) = 0, so the error is the deadband itself.
      [0, 0.1],
      [0, -0.1],
    ] as const) {
      const { s, x } = setUp(under, yr, delta);
      brakeLimitNm.fill(Number.NaN);
      stageEsc(s, under, x);
      expect(braked(x)).toEqual([0, 0, 0, 0]);
      expect(s.escActive).toBe(0);
      // The limit is computed only for a wheel ESC brakes (abs.ts: a car that does not brake
      // pays nothing for its aids).
      for (const lim of brakeLimitNm) expect(lim).toBeNaN();
    }
  });

  it('with the gain 0: no brake and no activity, even on a wheel with no grip', () => {
    const idle = escCar({ aids: { escGainNmPerRadps: 0 } });
    const { s, x } = setUp(idle, 0.5, 0.05);
    x.frictionN[1] = 0;
    stageEsc(s, idle, x);
    expect(braked(x)).toEqual([0, 0, 0, 0]);
    expect(s.escActive).toBe(0);
  });

  it(`at and below ${ESC_MIN_SPEED_MPS} m/s, backwards, and in the kinematic model`, () => {
    for (const [vx, dynamic] of [
      [ESC_MIN_SPEED_MPS, true],
      [1, true],
      [-V, true],
      [V, false],
    ] as const) {
      const { s, x } = setUp(under, 0.5, 0.05);
      x.vx = vx;
      x.dynamic = dynamic;
      stageEsc(s, under, x);
      expect(braked(x)).toEqual([0, 0, 0, 0]);
      expect(s.escActive).toBe(0);
    }
    // Just above the speed it acts.
    const { s, x } = setUp(under, 0.5, 0);
    x.vx = ESC_MIN_SPEED_MPS + 0.01;
    stageEsc(s, under, x);
    expect(x.brakeNm[1]).toBeGreaterThan(0);
  });
});

describe('stageEsc: oversteer is told by the signs of r and its error alone', () => {
  it('the least positive yaw rate with a positive error of 3 rad/s is oversteer: the right front', () => {
    // μ = 2 at 5.5 m/s: r_ref may reach μ·g/v = 3.57 rad/s. A hard right lock (δ = −1.5 rad)
    // asks for r_ref = 5.5·(−1.5)/(L + K·5.5²) ≈ −3.0 rad/s; the car yaws left at the least
    // double, 5e-324 rad/s, so e = r − r_ref ≈ +3.0 has the sign of r: oversteer, and the moment
    // to the right comes from the right front (a zero yaw rate would be understeer, the right rear).
    const cfg = escCar({ tyres: { frictionCoefficient: 2 } });
    const v = 5.5;
    const k = (1 / 20 - 1 / 30) / G;
    const rRef = (v * -1.5) / (L + k * v * v);
    expect(rRef).toBeLessThan(-2.9);
    expect(rRef).toBeGreaterThan((-2 * G) / v);
    for (const [yr, wheel] of [
      [Number.MIN_VALUE, 1],
      [0, 3],
    ] as const) {
      const { s, x } = setUp(cfg, yr, -1.5);
      x.vx = v;
      for (let w = 0; w < 4; w++) {
        x.groundSpeed[w] = v;
        s.wheelOmegaRadps[w] = v / R;
      }
      stageEsc(s, cfg, x);
      const got = braked(x);
      for (let w = 0; w < 4; w++) {
        if (w === wheel) expect(got[w], `wheel ${w}, r = ${yr}`).toBeGreaterThan(0);
        else expect(got[w], `wheel ${w}, r = ${yr}`).toBe(0);
      }
    }
  });
});
