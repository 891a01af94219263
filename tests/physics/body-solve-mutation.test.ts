/**
 * packages/car-physics-engine/src/physics/body-solve.ts against its equations solved here
 * (issue 26, mutation testing; see docs/tests.md#mutation-testing).
 *
 * The body's linearly implicit step (M + dt·S)·Δ = dt·f, Δ = (Δv_long, Δv_lat, Δr), is built
 * here from the module's definitions and solved by Gaussian elimination (not the code's
 * cofactors): S = k_f·n_F·n_Fᵀ + k_r·n_R·n_Rᵀ with the axles' lateral directions
 * n_F = (−sin δ, cos δ, b·cos δ), n_R = (0, 1, −c), the blend's pulls along (0, 1, b) and
 * (0, 1, −c), each wheel's c_k·e_k·e_kᵀ with e_k = (cos δ_k, sin δ_k, x_k·sin δ_k − y_k·cos δ_k),
 * an axle pair's −g·(Σ k·e)(Σ k·e)ᵀ with g = r²/D, and a held centre's +G·u·uᵀ, u = Σ q_k·e_k;
 * f = (Σ F_x', dragX + rolling; Σ F_y' + dragY − Σ pull·err; Σ (x·F_y' − y·F_x') − Σ pull·x·err)
 * with each front force turned by δ. The end of the step and the integration are checked
 * against their closed forms: F − c·δv and ω + resp·δv per wheel, a body brake as Coulomb
 * friction, the kinematic yaw rate v·sin δ/L, the exact turn of the body frame.
 */
import { describe, expect, it } from 'vitest';
import {
  REST_EPS,
  stageBodySolve,
  stageEndForces,
  stageIntegrate,
} from '../../packages/car-physics-engine/src/physics/body-solve';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { car, start } from './helpers';

/** A car with round numbers: m = 1500 kg, I_z = 2500, b = 1.2, c = 1.4, track 1.6, r = 0.3. */
function bodyCar(wheels: 'slip' | 'rolling' = 'slip'): CarConfig {
  return car('corvette', {
    chassis: {
      massKg: 1500,
      yawInertiaKgM2: 2500,
      cgToFrontAxleM: 1.2,
      cgToRearAxleM: 1.4,
      trackWidthM: 1.6,
    },
    wheels: { radiusM: 0.3, massKg: 20 },
    tyres: { slipSpeedFloorMps: 0.5 },
    model: { wheels },
  });
}

/** x = A⁻¹·y for a 3×3 A by Gaussian elimination with partial pivoting. */
function solve3(a: number[][], y: number[]): number[] {
  const m = a.map((row, i) => [...row, y[i]!]);
  for (let col = 0; col < 3; col++) {
    let piv = col;
    for (let i = col + 1; i < 3; i++) if (Math.abs(m[i]![col]!) > Math.abs(m[piv]![col]!)) piv = i;
    [m[col], m[piv]] = [m[piv]!, m[col]!];
    for (let i = col + 1; i < 3; i++) {
      const f = m[i]![col]! / m[col]![col]!;
      for (let j = col; j < 4; j++) m[i]![j] = m[i]![j]! - f * m[col]![j]!;
    }
  }
  const out = [0, 0, 0];
  for (let i = 2; i >= 0; i--) {
    let v = m[i]![3]!;
    for (let j = i + 1; j < 3; j++) v -= m[i]![j]! * out[j]!;
    out[i] = v / m[i]![i]!;
  }
  return out;
}

const outer = (u: number[], w = 1): number[][] => u.map((a) => u.map((b) => w * a * b));
const add = (a: number[][], b: number[][]): number[][] =>
  a.map((row, i) => row.map((v, j) => v + b[i]![j]!));

interface Body {
  delta: number;
  fx: number[];
  fy: number[];
  c: number[];
  kf?: number;
  kr?: number;
  pullF?: number;
  pullR?: number;
  errF?: number;
  errR?: number;
  dragX?: number;
  dragY?: number;
  rolling?: number;
  /** Axle pairs: their denominators D (0: none). */
  pairDen?: [number, number];
  centre?: { q: number[]; gain: number };
}

/** The expected Δ of the linearly implicit step, from the definitions above. */
function expected(cfg: CarConfig, o: Body, dt: number): number[] {
  const p = cfg.params.chassis;
  const b = p.cgToFrontAxleM;
  const c = p.cgToRearAxleM;
  const cd = Math.cos(o.delta);
  const sd = Math.sin(o.delta);
  let S = outer([-sd, cd, b * cd], o.kf ?? 0);
  S = add(S, outer([0, 1, -c], o.kr ?? 0));
  S = add(S, outer([0, 1, b], o.pullF ?? 0));
  S = add(S, outer([0, 1, -c], o.pullR ?? 0));
  const e: number[][] = [];
  let f0 = (o.dragX ?? 0) + (o.rolling ?? 0);
  let f1 = (o.dragY ?? 0) - ((o.pullF ?? 0) * (o.errF ?? 0) + (o.pullR ?? 0) * (o.errR ?? 0));
  let f2 = -((o.pullF ?? 0) * b * (o.errF ?? 0) - (o.pullR ?? 0) * c * (o.errR ?? 0));
  for (let k = 0; k < 4; k++) {
    const x = cfg.wheelXM[k]!;
    const y = cfg.wheelYM[k]!;
    const ca = k < 2 ? cd : 1;
    const sa = k < 2 ? sd : 0;
    e.push([ca, sa, x * sa - y * ca]);
    S = add(S, outer(e[k]!, o.c[k]!));
    const bx = o.fx[k]! * ca - o.fy[k]! * sa;
    const by = o.fx[k]! * sa + o.fy[k]! * ca;
    f0 += bx;
    f1 += by;
    f2 += x * by - y * bx;
  }
  const r = cfg.params.wheels.radiusM;
  for (let a = 0; a < 2; a++) {
    const den = o.pairDen?.[a] ?? 0;
    if (den === 0) continue;
    const u = [0, 1, 2].map(
      (i) => o.c[2 * a]! * e[2 * a]![i]! + o.c[2 * a + 1]! * e[2 * a + 1]![i]!,
    );
    S = add(S, outer(u, -(r * r) / den));
  }
  if (o.centre) {
    const u = [0, 1, 2].map((i) => o.centre!.q.reduce((sum, q, k) => sum + q * e[k]![i]!, 0));
    S = add(S, outer(u, o.centre.gain));
  }
  const M = [
    [p.massKg, 0, 0],
    [0, p.massKg, 0],
    [0, 0, p.yawInertiaKgM2],
  ];
  const A = add(
    M,
    S.map((row) => row.map((v) => dt * v)),
  );
  return solve3(A, [dt * f0, dt * f1, dt * f2]);
}

/** The stage's Δv_x, Δv_y and Δr against the elimination's (expected above), to 12 digits. */
function expectDeltas(x: StepContext, want: number[]): void {
  expect(x.dvx).toBeCloseTo(want[0]!, 12);
  expect(x.dvy).toBeCloseTo(want[1]!, 12);
  expect(x.dyr).toBeCloseTo(want[2]!, 12);
}

function setUp(cfg: CarConfig, o: Body): { s: CarState; x: StepContext } {
  const s = start(cfg);
  const x = createStepContext();
  x.dt = 0.01;
  x.dynamic = true;
  x.cosD = Math.cos(o.delta);
  x.sinD = Math.sin(o.delta);
  x.kf = o.kf ?? 0;
  x.kr = o.kr ?? 0;
  x.pullF = o.pullF ?? 0;
  x.pullR = o.pullR ?? 0;
  x.errF = o.errF ?? 0;
  x.errR = o.errR ?? 0;
  x.dragX = o.dragX ?? 0;
  x.dragY = o.dragY ?? 0;
  x.rolling = o.rolling ?? 0;
  x.brake = 0;
  x.handbrake = 0;
  for (let k = 0; k < 4; k++) {
    x.forceLong[k] = o.fx[k]!;
    x.forceLat[k] = o.fy[k]!;
    x.longC[k] = o.c[k]!;
    x.wheelResp[k] = 0;
    x.brakeNm[k] = 0;
  }
  x.pairOn.fill(0);
  for (let a = 0; a < 2; a++) {
    const den = o.pairDen?.[a] ?? 0;
    x.pairOn[a] = den === 0 ? 0 : 1;
    x.pairDen[a] = den;
  }
  x.centreHeld = o.centre !== undefined;
  if (o.centre) {
    x.centreQ.set(o.centre.q);
    x.centreGain = o.centre.gain;
  }
  return { s, x };
}

/** A number fills all four wheels; an array sets them. */
type PerWheel = number | readonly number[];
const put = (a: Float64Array, v: PerWheel): void => {
  if (typeof v === 'number') a.fill(v);
  else a.set(v);
};
/** Brake torques of 0 but wheel k's. */
const brakeAt = (k: number, nm: number): number[] => [0, 1, 2, 3].map((n) => (n === k ? nm : 0));

interface Braking {
  brakeNm: PerWheel;
  resp?: PerWheel;
  om?: PerWheel;
  v?: PerWheel;
  rest?: PerWheel;
  restSlope?: PerWheel;
  centreP?: PerWheel;
  relax?: boolean;
}

/** setUp with the brake on: torques, responses, spins, ground speeds, rest forces, …. */
function braked(cfg: CarConfig, o: Body, b: Braking): { s: CarState; x: StepContext } {
  const r = setUp(cfg, o);
  r.x.brake = 1;
  if (b.relax !== undefined) r.x.relax = b.relax;
  put(r.x.brakeNm, b.brakeNm);
  if (b.resp !== undefined) put(r.x.wheelResp, b.resp);
  if (b.om !== undefined) put(r.s.wheelOmegaRadps, b.om);
  if (b.v !== undefined) put(r.x.groundSpeed, b.v);
  if (b.rest !== undefined) put(r.x.restForce, b.rest);
  if (b.restSlope !== undefined) put(r.x.restSlope, b.restSlope);
  if (b.centreP !== undefined) put(r.x.centreP, b.centreP);
  return r;
}

const turning: Body = {
  delta: 0.1,
  fx: [300, 250, 900, 850],
  fy: [-2500, -2300, -2000, -1900],
  c: [8000, 7000, 9000, 9500],
  kf: 60000,
  kr: 80000,
  dragX: -400,
  dragY: -30,
  rolling: -150,
};

describe('stageBodySolve: (M + dt·S)·Δ = dt·f', () => {
  it('a turning car: the tyres’ forces and stiffnesses, drag and rolling resistance', () => {
    const cfg = bodyCar();
    const { s, x } = setUp(cfg, turning);
    stageBodySolve(s, cfg, x);
    const want = expected(cfg, turning, 0.01);
    expectDeltas(x, want);
    // e_k's yaw component, left for the later stages.
    for (let k = 0; k < 4; k++) {
      const sa = k < 2 ? Math.sin(0.1) : 0;
      const ca = k < 2 ? Math.cos(0.1) : 1;
      expect(x.ex2[k]).toBeCloseTo(cfg.wheelXM[k]! * sa - cfg.wheelYM[k]! * ca, 14);
    }
  });

  it('steering the other way, and the blend’s pulls on both axles', () => {
    const cfg = bodyCar();
    const o: Body = {
      ...turning,
      delta: -0.25,
      pullF: 20000,
      pullR: 15000,
      errF: 0.02,
      errR: -0.03,
    };
    const { s, x } = setUp(cfg, o);
    stageBodySolve(s, cfg, x);
    const want = expected(cfg, o, 0.01);
    expectDeltas(x, want);
  });

  it('axle pairs take back g·(Σ k·e)(Σ k·e)ᵀ, front and rear', () => {
    const cfg = bodyCar();
    for (const pairDen of [
      [0, 4000],
      [3000, 0],
      [3500, 5000],
    ] as [number, number][]) {
      const o: Body = { ...turning, pairDen };
      const { s, x } = setUp(cfg, o);
      stageBodySolve(s, cfg, x);
      const want = expected(cfg, o, 0.01);
      expectDeltas(x, want);
    }
  });

  it('a held centre adds G·u·uᵀ, u = Σ q_k·e_k', () => {
    const cfg = bodyCar();
    const o: Body = { ...turning, centre: { q: [0.3, 0.25, -0.4, -0.35], gain: 2000 } };
    const { s, x } = setUp(cfg, o);
    stageBodySolve(s, cfg, x);
    const want = expected(cfg, o, 0.01);
    expectDeltas(x, want);
  });

  it('kinematic: only the longitudinal equation, Δv = dt·f_x/(m + dt·s_xx)', () => {
    const cfg = bodyCar();
    const { s, x } = setUp(cfg, turning);
    x.dynamic = false;
    stageBodySolve(s, cfg, x);
    const cd = Math.cos(0.1);
    const sd = Math.sin(0.1);
    let f0 = -400 - 150;
    let s00 = 60000 * sd * sd;
    for (let k = 0; k < 4; k++) {
      const ca = k < 2 ? cd : 1;
      const sa = k < 2 ? sd : 0;
      f0 += turning.fx[k]! * ca - turning.fy[k]! * sa;
      s00 += turning.c[k]! * ca * ca;
    }
    expect(x.dvx).toBeCloseTo((0.01 * f0) / (1500 + 0.01 * s00), 12);
    expect(x.dvy).toBe(0);
    expect(x.dyr).toBe(0);
  });
});

describe('stageBodySolve: a braked wheel the solve would turn backwards is held', () => {
  // Braking in a straight line at 0.5 m/s: the rear left wheel turns slowly forward, and the
  // body's slowing (Δv < 0) would turn it backwards through its response.
  const straight: Body = {
    delta: 0,
    fx: [-3000, -3000, -3000, -1000],
    fy: [0, 0, 0, 0],
    c: [8000, 8000, 8000, 8000],
  };

  it('held at ω = 0 with its force at rest and its secant −F(0)/v, and the body solved again', () => {
    const cfg = bodyCar();
    const { s, x } = braked(cfg, straight, {
      brakeNm: 500,
      resp: [0, 0, 0, 2],
      om: [1, 1, 1, 0.01],
      v: 0.5,
      rest: [0, 0, 0, -2000],
      restSlope: [0, 0, 0, 123],
    });
    stageBodySolve(s, cfg, x);
    expect(s.wheelOmegaRadps[3]).toBe(0);
    expect(x.forceLong[3]).toBe(-2000);
    expect(x.longC[3]).toBeCloseTo(4000, 9);
    expect(x.wheelResp[3]).toBe(0);
    // The other wheels are untouched, and Δ is the solve with the held wheel's force and secant.
    expect(s.wheelOmegaRadps[0]).toBe(1);
    const want = expected(
      cfg,
      { ...straight, fx: [-3000, -3000, -3000, -2000], c: [8000, 8000, 8000, 4000] },
      0.01,
    );
    expect(x.dvx).toBeCloseTo(want[0]!, 12);
  });

  it('at a ground speed of 0, or with relaxation, its tangent at rest instead', () => {
    const cfg = bodyCar();
    for (const [gs, relax] of [
      [0, false],
      [0.5, true],
    ] as const) {
      const { s, x } = braked(cfg, straight, {
        relax: relax,
        brakeNm: 500,
        resp: [0, 0, 0, 2],
        om: [1, 1, 1, 0.01],
        v: gs,
        rest: [0, 0, 0, -2000],
        restSlope: [0, 0, 0, 123],
      });
      stageBodySolve(s, cfg, x);
      expect(x.longC[3]).toBe(123);
    }
  });

  it('reversing, mirrored; and a wheel that stays on its side, or has no brake, is not held', () => {
    const cfg = bodyCar();
    const back: Body = { ...straight, fx: straight.fx.map((f) => -f) };
    const { s, x } = setUp(cfg, back);
    x.handbrake = 1;
    x.brakeNm.fill(500);
    x.wheelResp.set([2, 0, 0, 2]);
    s.wheelOmegaRadps.set([-0.01, -1, -1, -0.01]);
    x.groundSpeed.fill(-0.5);
    x.restForce.set([2000, 0, 0, 2000]);
    x.brakeNm[0] = 0;
    stageBodySolve(s, cfg, x);
    expect(s.wheelOmegaRadps[3]).toBe(0);
    expect(x.longC[3]).toBeCloseTo(4000, 9);
    // No brake on wheel 0: it turns on.
    expect(s.wheelOmegaRadps[0]).toBe(-0.01);
    // Far from 0, the response does not reverse it.
    const f = braked(cfg, straight, { brakeNm: 500, resp: 2, om: 10 });
    stageBodySolve(f.s, cfg, f.x);
    expect([...f.s.wheelOmegaRadps]).toEqual([10, 10, 10, 10]);
    // No brake at all: no pass looks.
    const n = setUp(cfg, straight);
    n.x.wheelResp.fill(2);
    n.x.brakeNm.fill(500);
    n.s.wheelOmegaRadps.fill(0.01);
    stageBodySolve(n.s, cfg, n.x);
    expect([...n.s.wheelOmegaRadps]).toEqual([0.01, 0.01, 0.01, 0.01]);
  });

  it('a braked pair turned backwards is held, both wheels, and no longer a pair', () => {
    const cfg = bodyCar();
    const o: Body = { ...straight, pairDen: [0, 2000] };
    const { s, x } = braked(cfg, o, {
      brakeNm: [0, 0, 300, 300],
      om: [1, 1, 0.01, 0.01],
      v: 0.5,
      rest: [0, 0, -1500, -1500],
    });
    stageBodySolve(s, cfg, x);
    expect(s.wheelOmegaRadps[2]).toBe(0);
    expect(s.wheelOmegaRadps[3]).toBe(0);
    expect(x.pairOn[1]).toBe(0);
    expect(x.longC[2]).toBeCloseTo(3000, 9);
    // A front pair likewise (its wheels' directions turned by δ = 0 here).
    const f = braked(
      cfg,
      { ...straight, pairDen: [2000, 0] },
      { brakeNm: [300, 300, 0, 0], om: [0.01, 0.01, 1, 1], v: 0.5 },
    );
    stageBodySolve(f.s, cfg, f.x);
    expect(f.x.pairOn[0]).toBe(0);
    expect(f.s.wheelOmegaRadps[0]).toBe(0);
  });

  it('with a held centre, one braked wheel turned backwards holds all four', () => {
    const cfg = bodyCar();
    const o: Body = { ...straight, centre: { q: [0.1, 0.1, -0.1, -0.1], gain: 100 } };
    const { s, x } = braked(cfg, o, {
      brakeNm: [0, 0, 0, 500],
      resp: [0, 0, 0, 2],
      centreP: [0, 0, 0, 0],
      om: [1, 1, 1, 0.01],
      v: 0.5,
      rest: [-1000, -1000, -1000, -1000],
    });
    stageBodySolve(s, cfg, x);
    expect([...s.wheelOmegaRadps]).toEqual([0, 0, 0, 0]);
    expect(x.centreHeld).toBe(false);
    expect([...x.wheelResp]).toEqual([0, 0, 0, 0]);
    // Solved again with all four held: their secants 1000/0.5 and forces −1000.
    const want = expected(
      cfg,
      { ...straight, fx: [-1000, -1000, -1000, -1000], c: [2000, 2000, 2000, 2000] },
      0.01,
    );
    expect(x.dvx).toBeCloseTo(want[0]!, 12);
    // Without the reversal, the centre stays held and nothing is.
    const k = braked(cfg, o, { brakeNm: [0, 0, 0, 500], resp: [0, 0, 0, 2], om: 10 });
    stageBodySolve(k.s, cfg, k.x);
    expect(k.x.centreHeld).toBe(true);
    expect([...k.s.wheelOmegaRadps]).toEqual([10, 10, 10, 10]);
  });
});

describe('stageEndForces: the forces and spins at the step’s end', () => {
  it('F − c·δv and ω + resp·δv per wheel, δv = e·Δ; the slip ratio at the new ground speed', () => {
    const cfg = bodyCar();
    const { s, x } = setUp(cfg, turning);
    stageBodySolve(s, cfg, x);
    x.wheelResp.set([0.01, 0.02, 0.03, 0.04]);
    x.groundSpeed.set([20, 20.5, 19.5, 0.2]);
    s.wheelOmegaRadps.set([66, 68, 65, 1]);
    const om0 = [...s.wheelOmegaRadps];
    stageEndForces(s, cfg, x);
    for (let k = 0; k < 4; k++) {
      const ca = k < 2 ? Math.cos(0.1) : 1;
      const sa = k < 2 ? Math.sin(0.1) : 0;
      const dv = ca * x.dvx + sa * x.dvy + x.ex2[k]! * x.dyr;
      expect(x.dvWheel[k]).toBeCloseTo(dv, 14);
      expect(x.forceLong[k]).toBeCloseTo(turning.fx[k]! - turning.c[k]! * dv, 9);
      const om = om0[k]! + x.wheelResp[k]! * dv;
      expect(s.wheelOmegaRadps[k]).toBeCloseTo(om, 12);
      const gs = x.groundSpeed[k]! + dv;
      expect(s.slipRatio[k]).toBeCloseTo((om * 0.3 - gs) / Math.max(Math.abs(gs), 0.5), 12);
      // What the solve gave, kept for the inspector.
      expect(x.omegaSolve[k]).toBe(om0[k]);
      expect(x.forceSolve[k]).toBe(turning.fx[k]);
    }
  });

  it('a spin below REST_EPS becomes 0; with relaxation the slip updates q′ = q_c + g·u′', () => {
    const cfg = bodyCar();
    const o: Body = { delta: 0, fx: [0, 0, 0, 0], fy: [0, 0, 0, 0], c: [0, 0, 0, 0] };
    const { s, x } = setUp(cfg, o);
    x.dvx = 0;
    x.dvy = 0;
    x.dyr = 0;
    x.relax = true;
    s.wheelOmegaRadps.set([REST_EPS / 2, -REST_EPS / 2, 2 * REST_EPS, -2 * REST_EPS]);
    x.groundSpeed.fill(1);
    x.relaxQc.fill(0.01);
    x.relaxGain.fill(0.5);
    stageEndForces(s, cfg, x);
    expect([...s.wheelOmegaRadps]).toEqual([0, 0, 2 * REST_EPS, -2 * REST_EPS]);
    expect(s.relaxedSlipRatio[0]).toBeCloseTo(0.01 + 0.5 * (0 - 1), 12);
    expect(s.relaxedSlipRatio[2]).toBeCloseTo(0.01 + 0.5 * (2 * REST_EPS * 0.3 - 1), 12);
  });

  it('rolling wheels keep their spins and slips (the integration turns them)', () => {
    const cfg = bodyCar('rolling');
    const { s, x } = setUp(cfg, turning);
    stageBodySolve(s, cfg, x);
    s.wheelOmegaRadps.fill(5);
    s.slipRatio.fill(0.5);
    x.wheelResp.fill(1);
    stageEndForces(s, cfg, x);
    expect([...s.wheelOmegaRadps]).toEqual([5, 5, 5, 5]);
    expect([...s.slipRatio]).toEqual([0.5, 0.5, 0.5, 0.5]);
  });

  it('a pair’s shared spin moves by r·Σ k·δv/D, and each force with it', () => {
    const cfg = bodyCar();
    const o: Body = { ...turning, pairDen: [0, 4000] };
    const { s, x } = setUp(cfg, o);
    stageBodySolve(s, cfg, x);
    s.wheelOmegaRadps.set([66, 66, 65, 65]);
    stageEndForces(s, cfg, x);
    const dv = [2, 3].map((k) => x.dvx + x.ex2[k]! * x.dyr);
    const dOm = (0.3 * (turning.c[2]! * dv[0]! + turning.c[3]! * dv[1]!)) / 4000;
    expect(s.wheelOmegaRadps[2]).toBeCloseTo(65 + dOm, 12);
    expect(s.wheelOmegaRadps[3]).toBeCloseTo(65 + dOm, 12);
    expect(x.forceLong[2]).toBeCloseTo(
      turning.fx[2]! + turning.c[2]! * 0.3 * dOm - turning.c[2]! * dv[0]!,
      9,
    );
    expect(x.forceLong[3]).toBeCloseTo(
      turning.fx[3]! + turning.c[3]! * 0.3 * dOm - turning.c[3]! * dv[1]!,
      9,
    );
  });

  it('a held centre: λ = −G·Σ q_k·δv_k moves the spins by p_k·λ and the forces by q_k·λ', () => {
    const cfg = bodyCar();
    const q = [0.3, 0.25, -0.4, -0.35];
    const pk = [0.01, 0.02, -0.03, -0.04];
    const o: Body = { ...turning, centre: { q, gain: 2000 } };
    const { s, x } = setUp(cfg, o);
    stageBodySolve(s, cfg, x);
    x.centreP.set(pk);
    s.wheelOmegaRadps.fill(60);
    stageEndForces(s, cfg, x);
    let lam = 0;
    const dv: number[] = [];
    for (let k = 0; k < 4; k++) {
      const ca = k < 2 ? Math.cos(0.1) : 1;
      const sa = k < 2 ? Math.sin(0.1) : 0;
      dv.push(ca * x.dvx + sa * x.dvy + x.ex2[k]! * x.dyr);
      lam += q[k]! * dv[k]!;
    }
    lam *= -2000;
    for (let k = 0; k < 4; k++) {
      expect(s.wheelOmegaRadps[k]).toBeCloseTo(60 + lam * pk[k]!, 12);
      expect(x.forceLong[k]).toBeCloseTo(turning.fx[k]! + lam * q[k]! - turning.c[k]! * dv[k]!, 9);
    }
  });
});

describe('stageIntegrate', () => {
  function ready(cfg: CarConfig): { s: CarState; x: StepContext } {
    const s = start(cfg);
    const x = createStepContext();
    x.dt = 0.01;
    x.dynamic = true;
    x.cosD = Math.cos(0.1);
    x.sinD = Math.sin(0.1);
    x.vx = 20;
    x.vy = 0.5;
    x.yr = 0.2;
    return { s, x };
  }

  it('a body brake is Coulomb friction: it slows by F·dt/m, stops at 0, never reverses', () => {
    const cfg = bodyCar();
    for (const [vx, dvx, want] of [
      [20, -0.1, 20 - 0.1 - (3000 * 0.01) / 1500],
      [-20, 0.1, -20 + 0.1 + (3000 * 0.01) / 1500],
      [0.01, 0, 0],
      [-0.01, 0, 0],
    ] as const) {
      const { s, x } = ready(cfg);
      x.dynamic = false;
      x.sinD = 0;
      x.vx = vx;
      x.dvx = dvx;
      x.bodyBrakeN = 3000;
      stageIntegrate(s, cfg, x);
      expect(s.vLongMps).toBeCloseTo(want, 12);
      expect(s.accelLongMps2).toBeCloseTo((want - vx) / 0.01, 9);
    }
  });

  it('kinematic: r = v·sin δ/L and a_lat = v·r, no lateral velocity', () => {
    const cfg = bodyCar();
    const { s, x } = ready(cfg);
    x.dynamic = false;
    x.dvx = 0.5;
    stageIntegrate(s, cfg, x);
    const v = 20.5;
    const r = (v * Math.sin(0.1)) / 2.6;
    expect(s.yawRateRadps).toBeCloseTo(r, 12);
    expect(s.accelLatMps2).toBeCloseTo(v * r, 9);
    expect(s.vLatMps).toBe(0);
    expect(s.headingRad).toBeCloseTo(r * 0.01, 14);
    expect(s.xM).toBeCloseTo(v * Math.cos(r * 0.01) * 0.01, 12);
    expect(s.yM).toBeCloseTo(v * Math.sin(r * 0.01) * 0.01, 12);
    expect(s.timeS).toBeCloseTo(0.01, 15);
  });

  it('dynamic: the solved velocities, turned by the rest of the yaw (r′ − r)·dt, and the lateral forces', () => {
    const cfg = bodyCar();
    const { s, x } = ready(cfg);
    x.dvx = 0.3;
    x.dvy = -0.2;
    x.dyr = 0.05;
    x.daF = 0.04;
    x.daR = 0.03;
    x.frontLat = 2;
    x.rearLat = -1;
    x.latK.set([1000, 1100, 1200, 1300]);
    stageIntegrate(s, cfg, x);
    const th = 0.05 * 0.01;
    const vx = 20.3;
    const vy = 0.3;
    expect(s.vLongMps).toBeCloseTo(vx * Math.cos(th) + vy * Math.sin(th), 12);
    expect(s.vLatMps).toBeCloseTo(-vx * Math.sin(th) + vy * Math.cos(th), 12);
    expect(s.yawRateRadps).toBeCloseTo(0.25, 14);
    expect(s.accelLatMps2).toBeCloseTo(-0.2 / 0.01, 9);
    const cd = Math.cos(0.1);
    const sd = Math.sin(0.1);
    const aF = 0.04 * (2 - sd * 0.3 + cd * -0.2 + 1.2 * cd * 0.05);
    const aR = 0.03 * (-1 - 0.2 - 1.4 * 0.05);
    expect(s.slipAngleFrontRad).toBeCloseTo(aF, 14);
    expect(s.slipAngleRearRad).toBeCloseTo(aR, 14);
    expect([...x.forceLat].map((f) => +f.toFixed(9))).toEqual(
      [1000 * aF, 1100 * aF, 1200 * aR, 1300 * aR].map((f) => +(-f).toFixed(9)),
    );
  });

  it('dynamic with relaxation: the slip angles and the lateral slips move by their tangents', () => {
    const cfg = bodyCar();
    const { s, x } = ready(cfg);
    x.relax = true;
    x.dvx = 0.3;
    x.dvy = -0.2;
    x.dyr = 0.05;
    x.alphaF = 0.01;
    x.alphaR = 0.02;
    x.daF = 0.04;
    x.daR = 0.03;
    x.frontLat = 2;
    x.rearLat = -1;
    x.latK.set([1000, 1100, 1200, 1300]);
    x.latRelax.set([0.001, 0.02, 0.002, 0.03, 100, 200]);
    stageIntegrate(s, cfg, x);
    const cd = Math.cos(0.1);
    const sd = Math.sin(0.1);
    const dF = -sd * 0.3 + cd * -0.2 + 1.2 * cd * 0.05;
    const dR = -0.2 - 1.4 * 0.05;
    expect(s.slipAngleFrontRad).toBeCloseTo(0.01 + 0.04 * dF, 14);
    expect(s.slipAngleRearRad).toBeCloseTo(0.02 + 0.03 * dR, 14);
    expect(s.relaxedSlipTan[0]).toBeCloseTo(0.001 + 0.02 * (2 + dF), 14);
    expect(s.relaxedSlipTan[1]).toBeCloseTo(0.002 + 0.03 * (-1 + dR), 14);
    const aF = 0.01 + 0.04 * dF;
    const aR = 0.02 + 0.03 * dR;
    expect(x.forceLat[0]).toBeCloseTo(-1000 * aF - 50 * (2 + dF), 9);
    expect(x.forceLat[3]).toBeCloseTo(-1300 * aR - 100 * (-1 + dR), 9);
  });

  it('speeds below REST_EPS become 0; rolling wheels turn with the ground', () => {
    const cfg = bodyCar('rolling');
    const { s, x } = ready(cfg);
    x.vx = REST_EPS / 2;
    x.vy = -REST_EPS / 2;
    x.yr = REST_EPS / 2;
    stageIntegrate(s, cfg, x);
    expect(s.vLongMps).toBe(0);
    expect(s.vLatMps).toBe(0);
    expect(s.yawRateRadps).toBe(0);
    const r = ready(cfg);
    r.x.dvx = 0;
    stageIntegrate(r.s, cfg, r.x);
    const vx = r.s.vLongMps;
    const vy = r.s.vLatMps;
    const yr = r.s.yawRateRadps;
    for (let k = 0; k < 4; k++) {
      const cx = vx - yr * cfg.wheelYM[k]!;
      const cy = vy + yr * cfg.wheelXM[k]!;
      const along = k < 2 ? cx * Math.cos(0.1) + cy * Math.sin(0.1) : cx;
      expect(r.s.wheelOmegaRadps[k]).toBeCloseTo(along / 0.3, 12);
    }
  });
});

/** δv_k = e_k·Δ for a solved context. */
function wheelDv(x: StepContext, k: number): number {
  return (k < 2 ? x.cosD * x.dvx + x.sinD * x.dvy : x.dvx) + x.ex2[k]! * x.dyr;
}

describe('stageBodySolve: the holds, at their edges', () => {
  it('stale centre coefficients are not read while the centre does not hold', () => {
    const cfg = bodyCar();
    const { s, x } = setUp(cfg, turning);
    x.centreQ.set([0.3, 0.25, -0.4, -0.35]);
    x.centreGain = 2000;
    x.centreHeld = false;
    stageBodySolve(s, cfg, x);
    const want = expected(cfg, turning, 0.01);
    expect(x.dvy).toBeCloseTo(want[1]!, 12);
    s.wheelOmegaRadps.fill(60);
    x.centreP.set([1, 1, 1, 1]);
    stageEndForces(s, cfg, x);
    for (let k = 0; k < 4; k++) expect(s.wheelOmegaRadps[k]).toBe(60);
  });

  it('turning, each wheel braked alone 5 % on either side of its reversal: held or not', () => {
    const cfg = bodyCar();
    const o: Body = { ...turning, fx: [-900, -800, -1500, -1400] };
    const f = setUp(cfg, o);
    stageBodySolve(f.s, cfg, f.x);
    const dv0 = [0, 1, 2, 3].map((k) => wheelDv(f.x, k));
    for (let k = 0; k < 4; k++) {
      for (const margin of [0.95, 1.05]) {
        const { s, x } = braked(cfg, o, { brakeNm: brakeAt(k, 400), resp: 2 });
        const om = -margin * 2 * dv0[k]!;
        expect(om).toBeGreaterThan(0);
        s.wheelOmegaRadps.fill(50);
        s.wheelOmegaRadps[k] = om;
        x.groundSpeed.fill(20);
        x.restForce.fill(-2000);
        stageBodySolve(s, cfg, x);
        const held = margin < 1;
        expect(s.wheelOmegaRadps[k]).toBe(held ? 0 : om);
        const c = [...o.c];
        const fx = [...o.fx];
        if (held) {
          c[k] = 100;
          fx[k] = -2000;
        }
        const want = expected(cfg, { ...o, fx, c }, 0.01);
        expectDeltas(x, want);
      }
    }
  });

  it('a braked wheel at rest or one turning backwards far from 0 is not held', () => {
    const cfg = bodyCar();
    for (const om of [0, -1]) {
      for (const fx of [-3000, 3000]) {
        const o: Body = {
          delta: 0,
          fx: [fx, fx, fx, fx],
          fy: [0, 0, 0, 0],
          c: [8000, 8000, 8000, 8000],
        };
        const { s, x } = braked(cfg, o, { brakeNm: 500, resp: 2, om, rest: -1234 });
        stageBodySolve(s, cfg, x);
        expect([...x.forceLong]).toEqual([fx, fx, fx, fx]);
        expect([...x.wheelResp]).toEqual([2, 2, 2, 2]);
      }
    }
  });

  it('four wheels held one after another, each hold slowing the body enough for the next', () => {
    const cfg = bodyCar();
    const o: Body = {
      delta: 0,
      fx: [-100, -100, -100, -100],
      fy: [0, 0, 0, 0],
      c: [8000, 8000, 8000, 8000],
    };
    // Δv_long with the first n wheels held (force −3000, secant 3000/0.5 each); all the
    // wheels' δv are Δv_long here (straight, symmetric).
    const held = (n: number): number => {
      const fx = o.fx.map((f, k) => (k < n ? -3000 : f));
      const c = o.c.map((v, k) => (k < n ? 6000 : v));
      return expected(cfg, { ...o, fx, c }, 0.01)[0]!;
    };
    // Wheel n turns on under Δ_{n−1}·… but not under Δ_n: its spin between −2·δv_{n} and
    // −2·δv_{n+1}.
    const dv = [0, 1, 2, 3, 4].map(held);
    const om = [0, 1, 2, 3].map((n) => -(dv[n]! + (n === 0 ? 0.8 * dv[0]! : dv[n - 1]!)));
    const { s, x } = braked(cfg, o, { brakeNm: 500, resp: 2, om, v: 0.5, rest: -3000 });
    stageBodySolve(s, cfg, x);
    expect([...s.wheelOmegaRadps]).toEqual([0, 0, 0, 0]);
    expect(x.dvx).toBeCloseTo(dv[4]!, 12);
  });

  it('the secant of a held wheel at |v| = 1e-9 exactly: its tangent at rest', () => {
    const cfg = bodyCar();
    for (const gs of [1e-9, -1e-9]) {
      const o: Body = {
        delta: 0,
        fx: [-3000, -3000, -3000, -3000],
        fy: [0, 0, 0, 0],
        c: [8000, 8000, 8000, 8000],
      };
      const { s, x } = braked(cfg, o, {
        brakeNm: 500,
        resp: [0, 0, 0, 2],
        om: [1, 1, 1, 0.001],
        v: gs,
        rest: [0, 0, 0, -2000],
        restSlope: [0, 0, 0, 321],
      });
      stageBodySolve(s, cfg, x);
      expect(s.wheelOmegaRadps[3]).toBe(0);
      expect(x.longC[3]).toBe(321);
    }
  });

  it('braked pairs at their edges: front or rear, forward or reversing, braked or not', () => {
    const cfg = bodyCar();
    for (const sgn of [1, -1]) {
      const base: Body = {
        ...turning,
        fx: [-900, -800, -1500, -1400].map((v) => sgn * v),
        fy: turning.fy.map((v) => sgn * v),
        pairDen: [3000, 3500],
      };
      const f = setUp(cfg, base);
      stageBodySolve(f.s, cfg, f.x);
      const dv = [0, 1, 2, 3].map((k) => wheelDv(f.x, k));
      // The pair's shared spin moves by r·(k_1·δv_1 + k_2·δv_2)/D.
      const dOm = [0, 1].map(
        (a) =>
          (0.3 * (base.c[2 * a]! * dv[2 * a]! + base.c[2 * a + 1]! * dv[2 * a + 1]!)) /
          base.pairDen![a]!,
      );
      for (const a of [0, 1]) {
        // margin 1: the body stops the pair at exactly ω = 0, which does not reverse it.
        for (const margin of [0.95, 1, 1.05]) {
          const g = braked(cfg, base, { brakeNm: a === 0 ? [300, 300, 0, 0] : [0, 0, 300, 300] });
          const om = -margin * dOm[a]!;
          expect(Math.sign(om)).toBe(sgn);
          g.s.wheelOmegaRadps.fill(50 * sgn);
          g.s.wheelOmegaRadps[2 * a] = om;
          g.s.wheelOmegaRadps[2 * a + 1] = om;
          g.x.groundSpeed.fill(20 * sgn);
          g.x.restForce.fill(-2000 * sgn);
          stageBodySolve(g.s, cfg, g.x);
          const held = margin < 1;
          expect(g.x.pairOn[a]).toBe(held ? 0 : 1);
          expect(g.x.pairOn[1 - a]).toBe(1);
          expect(g.s.wheelOmegaRadps[2 * a]).toBe(held ? 0 : om);
          // Solved again with the held pair's rest forces and secants, no longer a pair.
          const c = [...base.c];
          const fx = [...base.fx];
          const pairDen: [number, number] = [3000, 3500];
          if (held) {
            c[2 * a] = 100;
            c[2 * a + 1] = 100;
            fx[2 * a] = -2000 * sgn;
            fx[2 * a + 1] = -2000 * sgn;
            pairDen[a] = 0;
          }
          const want = expected(cfg, { ...base, fx, c, pairDen }, 0.01);
          expect(g.x.dvx).toBeCloseTo(want[0]!, 12);
          expect(g.x.dvy).toBeCloseTo(want[1]!, 12);
          expect(g.x.dyr).toBeCloseTo(want[2]!, 12);
        }
      }
      // An unbraked pair is never held, whatever its response (the other pair braked).
      const u = braked(cfg, base, {
        brakeNm: [300, 300, 0, 0],
        om: [50 * sgn, 50 * sgn, -0.5 * dOm[1]!, -0.5 * dOm[1]!],
      });
      stageBodySolve(u.s, cfg, u.x);
      expect(u.x.pairOn[1]).toBe(1);
    }
  });

  it('with a held centre: λ = −G·Σ q·δv counts in each braked wheel’s next spin', () => {
    const cfg = bodyCar();
    const q = [0.3, 0.25, -0.4, -0.35];
    const pk = [0.01, 0.02, -0.03, -0.04];
    for (const pairs of [false, true]) {
      const o: Body = {
        ...turning,
        fx: [-900, -800, -1500, -1400],
        centre: { q, gain: 2000 },
        ...(pairs ? { pairDen: [0, 3500] as [number, number] } : {}),
      };
      const f = setUp(cfg, o);
      stageBodySolve(f.s, cfg, f.x);
      const dv = [0, 1, 2, 3].map((k) => wheelDv(f.x, k));
      const lam = -2000 * q.reduce((sum, qk, k) => sum + qk * dv[k]!, 0);
      const own = [0, 1, 2, 3].map((k) =>
        pairs && k >= 2 ? (0.3 * (o.c[2]! * dv[2]! + o.c[3]! * dv[3]!)) / 3500 : 2 * dv[k]!,
      );
      for (const [k, margin] of [
        [0, 0.95],
        [0, 1.05],
        [3, 0.95],
        [3, 1.05],
      ] as const) {
        const shift = own[k]! + lam * pk[k]!;
        const g = braked(cfg, o, { brakeNm: k === 0 ? [400, 0, 0, 0] : [0, 0, 0, 400], resp: 2 });
        if (pairs) {
          g.x.wheelResp[2] = 0;
          g.x.wheelResp[3] = 0;
        }
        g.x.centreP.set(pk);
        const om = [50, 50, 50, 50];
        om[k] = -margin * shift;
        if (pairs && k === 3) om[2] = om[3]!;
        g.s.wheelOmegaRadps.set(om);
        g.x.groundSpeed.fill(20 * Math.sign(om[k]!));
        g.x.restForce.fill(-1000 * Math.sign(om[k]!));
        stageBodySolve(g.s, cfg, g.x);
        const held = margin < 1;
        expect(g.x.centreHeld).toBe(!held);
        expect(g.s.wheelOmegaRadps[1]).toBe(held ? 0 : 50);
      }
    }
  });
});

describe('stageEndForces and stageIntegrate at their edges', () => {
  it('a front pair’s shared spin moves too', () => {
    const cfg = bodyCar();
    const o: Body = { ...turning, pairDen: [3000, 0] };
    const { s, x } = setUp(cfg, o);
    stageBodySolve(s, cfg, x);
    s.wheelOmegaRadps.set([66, 66, 65, 65]);
    stageEndForces(s, cfg, x);
    const dOm = (0.3 * (turning.c[0]! * wheelDv(x, 0) + turning.c[1]! * wheelDv(x, 1))) / 3000;
    expect(s.wheelOmegaRadps[0]).toBeCloseTo(66 + dOm, 12);
    expect(s.wheelOmegaRadps[1]).toBeCloseTo(66 + dOm, 12);
    expect(s.wheelOmegaRadps[2]).toBe(65);
  });

  it('a spin of exactly REST_EPS is kept; without relaxation the relaxed slip is left alone', () => {
    const cfg = bodyCar();
    const o: Body = { delta: 0, fx: [0, 0, 0, 0], fy: [0, 0, 0, 0], c: [0, 0, 0, 0] };
    const { s, x } = setUp(cfg, o);
    x.dvx = 0;
    x.dvy = 0;
    x.dyr = 0;
    s.wheelOmegaRadps.set([REST_EPS, -REST_EPS, 0, 0]);
    s.relaxedSlipRatio.fill(0.123);
    x.groundSpeed.fill(1);
    stageEndForces(s, cfg, x);
    expect(s.wheelOmegaRadps[0]).toBe(REST_EPS);
    expect(s.wheelOmegaRadps[1]).toBe(-REST_EPS);
    expect([...s.relaxedSlipRatio]).toEqual([0.123, 0.123, 0.123, 0.123]);
  });

  it('speeds of exactly ±REST_EPS are kept, larger negative ones too; slip wheels keep their spins', () => {
    const cfg = bodyCar();
    const s = start(cfg);
    const x = createStepContext();
    x.dt = 0.01;
    x.dynamic = true;
    x.cosD = 1;
    x.sinD = 0;
    x.vx = REST_EPS;
    x.vy = -REST_EPS;
    x.yr = 0;
    s.wheelOmegaRadps.fill(7);
    stageIntegrate(s, cfg, x);
    expect(s.vLongMps).toBe(REST_EPS);
    expect(s.vLatMps).toBe(-REST_EPS);
    expect([...s.wheelOmegaRadps]).toEqual([7, 7, 7, 7]);
    const n = start(cfg);
    const y = createStepContext();
    y.dt = 0.01;
    y.dynamic = true;
    y.cosD = 1;
    y.sinD = 0;
    y.vx = 10;
    y.vy = -0.3;
    y.yr = -0.2;
    stageIntegrate(n, cfg, y);
    expect(n.yawRateRadps).toBe(-0.2);
    expect(n.vLatMps).toBeCloseTo(-0.3, 14);
    // The pose: heading r·dt, then x += (v_x·cos h − v_y·sin h)·dt, y += (v_x·sin h + v_y·cos h)·dt.
    const h = -0.2 * 0.01;
    expect(n.headingRad).toBeCloseTo(h, 15);
    expect(n.xM).toBeCloseTo((10 * Math.cos(h) + 0.3 * Math.sin(h)) * 0.01, 13);
    expect(n.yM).toBeCloseTo((10 * Math.sin(h) - 0.3 * Math.cos(h)) * 0.01, 13);
  });

  it('relaxed lateral forces: the rear formula on both rear wheels', () => {
    const cfg = bodyCar();
    const s = start(cfg);
    const x = createStepContext();
    x.dt = 0.01;
    x.dynamic = true;
    x.relax = true;
    x.cosD = 1;
    x.sinD = 0;
    x.vx = 20;
    x.alphaF = 0.01;
    x.alphaR = 0.02;
    x.daF = 0.04;
    x.daR = 0.03;
    x.frontLat = 2;
    x.rearLat = -1;
    x.latK.set([1000, 1100, 1200, 1300]);
    x.latRelax.set([0, 0, 0, 0, 100, 200]);
    stageIntegrate(s, cfg, x);
    expect(x.forceLat[2]).toBeCloseTo(-1200 * 0.02 - 100 * -1, 9);
    expect(x.forceLat[1]).toBeCloseTo(-1100 * 0.01 - 50 * 2, 9);
  });
});

describe('stageBodySolve: pairs and the centre at rest, and the centre over a front pair', () => {
  it('a braked pair at rest is not held, whichever way the body moves it', () => {
    const cfg = bodyCar();
    for (const sgn of [1, -1]) {
      const o: Body = { ...turning, fx: turning.fx.map((v) => sgn * v), pairDen: [3000, 3500] };
      const { s, x } = braked(cfg, o, { brakeNm: 300, om: [50, 50, 0, 0], rest: -1234 });
      stageBodySolve(s, cfg, x);
      expect([...x.pairOn]).toEqual([1, 1]);
      expect(x.forceLong[2]).toBe(o.fx[2]);
    }
  });

  it('with a held centre: a braked wheel at rest, or an unbraked one turned back, holds nothing', () => {
    const cfg = bodyCar();
    const q = [0.3, 0.25, -0.4, -0.35];
    for (const sgn of [1, -1]) {
      const o: Body = {
        ...turning,
        fx: turning.fx.map((v) => sgn * v),
        centre: { q, gain: 2000 },
      };
      const a = braked(cfg, o, {
        brakeNm: [0, 400, 0, 0],
        resp: 2,
        centreP: [0.01, 0.02, -0.03, -0.04],
        om: [50, 0, 50, 50],
      });
      stageBodySolve(a.s, cfg, a.x);
      expect(a.x.centreHeld).toBe(true);
      // Unbraked wheel 0 just about to turn back, braked wheel 3 far from it.
      const f = setUp(cfg, o);
      stageBodySolve(f.s, cfg, f.x);
      const b = braked(cfg, o, {
        brakeNm: [0, 0, 0, 400],
        resp: 2,
        om: [-1e-6 * Math.sign(wheelDv(f.x, 0)), 50, 50, 50 * sgn],
      });
      stageBodySolve(b.s, cfg, b.x);
      expect(b.x.centreHeld).toBe(true);
    }
  });

  it('a held centre over a front pair: the pair’s response counts for its braked wheels', () => {
    const cfg = bodyCar();
    const q = [0.3, 0.25, -0.4, -0.35];
    const pk = [0.01, 0.02, -0.03, -0.04];
    const o: Body = {
      ...turning,
      fx: [-900, -800, -1500, -1400],
      centre: { q, gain: 2000 },
      pairDen: [3000, 0],
    };
    const f = setUp(cfg, o);
    stageBodySolve(f.s, cfg, f.x);
    const dv = [0, 1, 2, 3].map((k) => wheelDv(f.x, k));
    const lam = -2000 * q.reduce((sum, qk, k) => sum + qk * dv[k]!, 0);
    // Wheel 2 responds strongly on its own (20 rad/s per m/s), unlike the front pair.
    const resp = [0, 0, 20, 2];
    const own = [0, 1, 2, 3].map((k) =>
      k < 2 ? (0.3 * (o.c[0]! * dv[0]! + o.c[1]! * dv[1]!)) / 3000 : resp[k]! * dv[k]!,
    );
    for (const [k, margin] of [
      [1, 0.95],
      [1, 1.05],
      [2, 0.95],
      [2, 1.05],
    ] as const) {
      const shift = own[k]! + lam * pk[k]!;
      const g = braked(cfg, o, { brakeNm: brakeAt(k, 400), resp, centreP: pk });
      const om = [50, 50, 50, 50];
      om[k] = -margin * shift;
      if (k === 1) om[0] = om[1]!;
      g.s.wheelOmegaRadps.set(om);
      g.x.groundSpeed.fill(20);
      g.x.restForce.fill(-1000);
      stageBodySolve(g.s, cfg, g.x);
      expect(g.x.centreHeld).toBe(margin > 1);
    }
  });

  it('speeds of exactly −REST_EPS, and yaw rates of ±REST_EPS, are kept', () => {
    const cfg = bodyCar();
    for (const sgn of [1, -1]) {
      const s = start(cfg);
      const x = createStepContext();
      x.dt = 0.01;
      x.dynamic = true;
      x.cosD = 1;
      x.sinD = 0;
      x.vx = -sgn * REST_EPS;
      x.vy = sgn * REST_EPS;
      x.yr = sgn * REST_EPS;
      stageIntegrate(s, cfg, x);
      expect(s.vLongMps).toBe(-sgn * REST_EPS);
      expect(s.yawRateRadps).toBe(sgn * REST_EPS);
    }
    // The lateral velocity alone at +REST_EPS (no yaw, so no turn of the frame).
    const s = start(cfg);
    const x = createStepContext();
    x.dt = 0.01;
    x.dynamic = true;
    x.cosD = 1;
    x.sinD = 0;
    x.vx = 1;
    x.vy = REST_EPS;
    stageIntegrate(s, cfg, x);
    expect(s.vLatMps).toBe(REST_EPS);
  });
});

describe('stageBodySolve: a braked wheel the body stops at exactly ω = 0', () => {
  // next = ω + resp·δv = 0 to the bit (ω = −resp·δv with the first pass's δv, which a brake does
  // not change): stopped, not reversed, so nothing is held and the first pass's Δ stands.
  it('each wheel on its own, forward and reversing', () => {
    const cfg = bodyCar();
    for (const sgn of [1, -1]) {
      const o: Body = {
        ...turning,
        fx: [-900, -800, -1500, -1400].map((v) => sgn * v),
        fy: turning.fy.map((v) => sgn * v),
      };
      const f = setUp(cfg, o);
      f.x.wheelResp.fill(2);
      stageBodySolve(f.s, cfg, f.x);
      for (let k = 0; k < 4; k++) {
        const om = -2 * wheelDv(f.x, k);
        expect(Math.sign(om)).toBe(sgn);
        expect(om + 2 * wheelDv(f.x, k)).toBe(0);
        const { s, x } = braked(cfg, o, { brakeNm: brakeAt(k, 400), resp: 2, om: 50 * sgn });
        s.wheelOmegaRadps[k] = om;
        x.groundSpeed.fill(20 * sgn);
        x.restForce.fill(-2000 * sgn);
        stageBodySolve(s, cfg, x);
        expect(s.wheelOmegaRadps[k]).toBe(om);
        expect(x.wheelResp[k]).toBe(2);
        expect(x.dvx).toBe(f.x.dvx);
        expect(x.dvy).toBe(f.x.dvy);
        expect(x.dyr).toBe(f.x.dyr);
      }
    }
  });

  it('with a held centre: ω + resp·δv + λ·p = 0 to the bit holds nothing', () => {
    const cfg = bodyCar();
    const q = [0.3, 0.25, -0.4, -0.35];
    const pk = [0.01, 0.02, -0.03, -0.04];
    const ran = [0, 0];
    for (const sgn of [1, -1]) {
      const o: Body = {
        ...turning,
        fx: [-900, -800, -1500, -1400].map((v) => sgn * v),
        fy: turning.fy.map((v) => sgn * v),
        centre: { q, gain: 2000 },
      };
      const f = setUp(cfg, o);
      f.x.wheelResp.fill(2);
      stageBodySolve(f.s, cfg, f.x);
      const dv = [0, 1, 2, 3].map((k) => wheelDv(f.x, k));
      let lam = 0;
      for (let k = 0; k < 4; k++) lam += q[k]! * dv[k]!;
      lam *= -2000;
      for (const k of [0, 3]) {
        const own = 2 * dv[k]!;
        const shift = lam * pk[k]!;
        // The spin whose next value ω + own + λ·p rounds to exactly 0, searched ulp by ulp.
        let om = -(own + shift);
        const step = Math.abs(om) * 2 ** -52;
        let found = false;
        for (let i = 0; i <= 64 && !found; i++) {
          for (const c of [om + i * step, om - i * step]) {
            if (c + own + shift === 0) {
              om = c;
              found = true;
              break;
            }
          }
        }
        expect(found).toBe(true);
        if (Math.sign(om) !== sgn) continue;
        const g = braked(cfg, o, {
          brakeNm: k === 0 ? [400, 0, 0, 0] : [0, 0, 0, 400],
          resp: 2,
          centreP: pk,
        });
        const oms = [50 * sgn, 50 * sgn, 50 * sgn, 50 * sgn];
        oms[k] = om;
        g.s.wheelOmegaRadps.set(oms);
        g.x.groundSpeed.fill(20 * sgn);
        g.x.restForce.fill(-1000 * sgn);
        stageBodySolve(g.s, cfg, g.x);
        expect(g.x.centreHeld).toBe(true);
        expect(g.s.wheelOmegaRadps[k]).toBe(om);
        expect(g.x.dvx).toBe(f.x.dvx);
        ran[sgn > 0 ? 0 : 1]!++;
      }
    }
    // Both ways round, forward (ω > 0) and reversing (ω < 0).
    expect(ran[0]).toBeGreaterThan(0);
    expect(ran[1]).toBeGreaterThan(0);
  });
});
