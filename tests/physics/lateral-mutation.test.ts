/**
 * packages/car-physics-engine/src/physics/lateral.ts against its formulas worked out by hand
 * (issue 26, mutation testing; see docs/tests.md#mutation-testing).
 *
 * The lateral forces F_y = −K·α per wheel with K = s·C_a·W/max(1, |s_demand|) on the lecture
 * tyre (times the sliding blend's ratio where it is on) or s·G_y on the MF tyre (s the dynamic
 * share), the axles' damper coefficients k = ΣK·∂α/∂v_across with ∂α/∂v = α/v_across (1/D at
 * v_across = 0) or, with relaxation, (α/q)·g (1·g at q = 0) plus the carcass damping capped by
 * the friction left; drag −C_d·v·|v| and rolling resistance −C_rr·v; the blend's pull
 * k_f = (1 − s)·m·c/(τ·L), k_r = (1 − s)·m·b/(τ·L) on the axles' errors, capped by the friction
 * left, Σ(μW − |F|).
 */
import { describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  BLEND_RELAX_S,
  stageBlendPull,
  stageLateral,
  stageResistance,
} from '../../packages/car-physics-engine/src/physics/lateral';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { car, start } from './helpers';

function latCar(): CarConfig {
  return car('corvette', {
    chassis: { massKg: 1500, cgToFrontAxleM: 1.2, cgToRearAxleM: 1.4 },
    tyres: { corneringStiffnessFront: 5, corneringStiffnessRear: 6 },
    aero: { dragCoefficient: 0.4, rollingResistance: 12 },
    model: { drag: true, rollingResistance: true },
  });
}

function ctx(cfg: CarConfig): { s: CarState; x: StepContext } {
  const s = start(cfg);
  const x = createStepContext();
  x.dynamic = true;
  x.mfTyre = false;
  x.relax = false;
  x.share = 1;
  x.alphaF = 0.04;
  x.alphaR = -0.02;
  x.frontLat = 0.8;
  x.rearLat = -0.4;
  x.denomF = 20;
  x.denomR = 20;
  s.wheelLoadN.set([4000, 3800, 3600, 3400]);
  s.gripDemand.set([0.5, 2, 0.9, 4]);
  x.slideOn.fill(0);
  return { s, x };
}

describe('stageLateral: the lecture tyre', () => {
  it('K = s·C_a·W/max(1, |s|), F_y = −K·α, k = ΣK·α/v_across per axle', () => {
    const cfg = latCar();
    const { s, x } = ctx(cfg);
    x.share = 0.7;
    // Stale carcass damping from a relaxed step: not read without relaxation.
    x.latRelax.set([0, 0, 0, 0, 777, 888]);
    stageLateral(s, cfg, x);
    const K = [
      (0.7 * 5 * 4000) / 1,
      (0.7 * 5 * 3800) / 2,
      (0.7 * 6 * 3600) / 1,
      (0.7 * 6 * 3400) / 4,
    ];
    for (let k = 0; k < 4; k++) {
      expect(x.latK[k]).toBeCloseTo(K[k]!, 9);
      expect(x.forceLat[k]).toBeCloseTo(-K[k]! * (k < 2 ? 0.04 : -0.02), 9);
    }
    expect(x.daF).toBeCloseTo(0.04 / 0.8, 15);
    expect(x.daR).toBeCloseTo(-0.02 / -0.4, 15);
    expect(x.kf).toBeCloseTo((K[0]! + K[1]!) * 0.05, 9);
    expect(x.kr).toBeCloseTo((K[2]! + K[3]!) * 0.05, 9);
  });

  it('a sliding wheel’s K scaled by its blended demand’s ratio', () => {
    const cfg = latCar();
    const { s, x } = ctx(cfg);
    x.slideOn.set([0, 1, 0, 1]);
    x.slideRatio.set([9, 0.5, 9, 0.25]);
    stageLateral(s, cfg, x);
    expect(x.latK[0]).toBeCloseTo(5 * 4000, 9);
    expect(x.latK[1]).toBeCloseTo(((5 * 3800) / 2) * 0.5, 9);
    expect(x.latK[3]).toBeCloseTo(((6 * 3400) / 4) * 0.25, 9);
  });

  it('no velocity across an axle: ∂α/∂v = 1/D there', () => {
    const cfg = latCar();
    for (const v of [0, 1e-9, -1e-9]) {
      const { s, x } = ctx(cfg);
      x.frontLat = v;
      x.rearLat = -v;
      stageLateral(s, cfg, x);
      expect(x.daF).toBe(1 / 20);
      expect(x.daR).toBe(1 / 20);
    }
    // Just past the threshold the secant is used.
    const { s, x } = ctx(cfg);
    x.frontLat = 2e-9;
    x.rearLat = -2e-9;
    stageLateral(s, cfg, x);
    expect(x.daF).toBeCloseTo(0.04 / 2e-9, 3);
    expect(x.daR).toBeCloseTo(-0.02 / -2e-9, 3);
  });

  it('velocities across the other way: the same secants α/v', () => {
    const cfg = latCar();
    const { s, x } = ctx(cfg);
    x.frontLat = -0.8;
    x.rearLat = 0.4;
    stageLateral(s, cfg, x);
    expect(x.daF).toBeCloseTo(0.04 / -0.8, 15);
    expect(x.daR).toBeCloseTo(-0.02 / 0.4, 15);
  });

  it('kinematic: no lateral tyre forces', () => {
    const cfg = latCar();
    const { s, x } = ctx(cfg);
    x.dynamic = false;
    stageLateral(s, cfg, x);
    expect([...x.latK]).toEqual([0, 0, 0, 0]);
    expect(x.kf).toBe(0);
    expect(x.kr).toBe(0);
  });
});

describe('stageLateral: the Magic Formula tyre', () => {
  it('K = s·G_y per wheel', () => {
    const cfg = latCar();
    const { s, x } = ctx(cfg);
    x.mfTyre = true;
    x.share = 0.5;
    x.latSecant.set([10000, 11000, 12000, 13000]);
    stageLateral(s, cfg, x);
    expect([...x.latK]).toEqual([5000, 5500, 6000, 6500]);
    expect(x.kf).toBeCloseTo(10500 * 0.05, 9);
  });

  it('with relaxation: ∂α/∂v = (α/q)·g, the carcass damping added, capped by the friction left', () => {
    const cfg = latCar();
    for (const sgn of [1, -1]) {
      for (const damp of [
        [3000, 500],
        [1e6, 1e6],
      ] as const) {
        const { s, x } = ctx(cfg);
        x.mfTyre = true;
        x.relax = true;
        x.latSecant.fill(10000);
        x.frontLat = 0.8 * sgn;
        x.rearLat = -0.4 * sgn;
        x.alphaR = -0.03 * sgn;
        // q = q_c + g·v_across: front 0.01·sgn + 0.05·0.8·sgn, rear 0.02·sgn − 0.1·0.4·sgn.
        x.latRelax.set([0.01 * sgn, 0.05, 0.02 * sgn, 0.1, damp[0], damp[1]]);
        x.forceLong.set([1000, 1500, 500, 0]);
        x.frictionN.set([4000, 4000, 4000, 4000]);
        stageLateral(s, cfg, x);
        const qF = 0.05 * sgn;
        const qR = -0.02 * sgn;
        const daF = (x.alphaF / qF) * 0.05;
        const daR = ((-0.03 * sgn) / qR) * 0.1;
        expect(x.daF).toBeCloseTo(daF, 14);
        expect(x.daR).toBeCloseTo(daR, 14);
        // Friction left per axle, after each wheel's own force.
        const fy = [0, 1, 2, 3].map((k) => -10000 * (k < 2 ? 0.04 : -0.03 * sgn));
        const left = [1000, 1500, 500, 0].map((fx, k) => 4000 - Math.hypot(fx, fy[k]!));
        const remF = left[0]! + left[1]!;
        const remR = left[2]! + left[3]!;
        const cF = Math.min(damp[0], remF / 0.8);
        const cR = Math.min(damp[1], remR / 0.4);
        expect(x.latRelax[4]).toBeCloseTo(cF, 9);
        expect(x.latRelax[5]).toBeCloseTo(cR, 9);
        for (let k = 0; k < 4; k++) {
          const c = k < 2 ? cF * 0.8 * sgn : cR * -0.4 * sgn;
          expect(x.forceLat[k]).toBeCloseTo(fy[k]! - 0.5 * c, 9);
        }
        expect(x.kf).toBeCloseTo(20000 * daF + cF, 9);
        expect(x.kr).toBeCloseTo(20000 * daR + cR, 9);
      }
    }
  });

  it('the damping cut by what the tyres have left: a nearly saturated axle', () => {
    const cfg = latCar();
    const { s, x } = ctx(cfg);
    x.mfTyre = true;
    x.relax = true;
    x.latSecant.fill(10000);
    x.latRelax.set([0, 0.05, 0, 0.1, 3000, 1e6]);
    // Front: |F| = √(3900² + 400²) > 3900: little left; one rear wheel over its limit (none left).
    x.forceLong.set([3900, 3900, 5000, 0]);
    x.frictionN.set([4000, 4000, 4000, 4000]);
    stageLateral(s, cfg, x);
    const remF = 2 * (4000 - Math.hypot(3900, 400));
    const remR = 4000 - 200;
    expect(remF).toBeGreaterThan(0);
    expect(x.latRelax[4]).toBeCloseTo(remF / 0.8, 9);
    expect(x.latRelax[5]).toBeCloseTo(remR / 0.4, 9);
    // q = 0 exactly: the secant α/q is 1 there.
    const z = ctx(cfg);
    z.x.mfTyre = true;
    z.x.relax = true;
    z.x.latSecant.fill(10000);
    z.x.latRelax.set([0, 0.05, 0, 0.1, 0, 0]);
    z.x.frontLat = 0;
    z.x.rearLat = 0;
    stageLateral(z.s, cfg, z.x);
    expect(z.x.daF).toBe(0.05);
    expect(z.x.daR).toBe(0.1);
  });

  it('relaxation in the kinematic model: no damping added', () => {
    const cfg = latCar();
    const { s, x } = ctx(cfg);
    x.mfTyre = true;
    x.relax = true;
    x.dynamic = false;
    x.latRelax.set([0.01, 0.05, 0.02, 0.1, 3000, 500]);
    stageLateral(s, cfg, x);
    expect(x.kf).toBe(0);
    expect(x.kr).toBe(0);
    expect(x.latRelax[4]).toBe(3000);
  });
});

describe('stageResistance', () => {
  it('drag −C_d·v·|v| along the velocity, rolling −C_rr·v_long; off when the model says so', () => {
    const cfg = latCar();
    const x = createStepContext();
    x.vx = 30;
    x.vy = -4;
    stageResistance(cfg, x);
    const v = Math.hypot(30, -4);
    expect(x.dragX).toBeCloseTo(-0.4 * 30 * v, 9);
    expect(x.dragY).toBeCloseTo(-0.4 * -4 * v, 9);
    expect(x.rolling).toBeCloseTo(-12 * 30, 9);
    const off = car('corvette', { model: { drag: false, rollingResistance: false } });
    stageResistance(off, x);
    expect(x.dragX).toBe(-0);
    expect(x.rolling).toBe(0);
  });
});

describe('stageBlendPull', () => {
  function pullCtx(cfg: CarConfig): StepContext {
    const x = createStepContext();
    x.blend = true;
    x.share = 0.25;
    x.vx = 20;
    x.vy = 0.3;
    x.yr = 0.4;
    x.sinD = Math.sin(0.05);
    x.frictionN.fill(8000);
    x.forceLong.fill(0);
    x.forceLat.fill(0);
    void cfg;
    return x;
  }

  it('k_f = (1 − s)·m·c/(τ·L), k_r = (1 − s)·m·b/(τ·L) on e = v_lat ± (b or c)·(r − v·sin δ/L)', () => {
    const cfg = latCar();
    const x = pullCtx(cfg);
    stageBlendPull(cfg, x);
    const L = 2.6;
    const yk = 0.4 - (20 * Math.sin(0.05)) / L;
    expect(x.errF).toBeCloseTo(0.3 + 1.2 * yk, 14);
    expect(x.errR).toBeCloseTo(0.3 - 1.4 * yk, 14);
    expect(BLEND_RELAX_S).toBe(0.05);
    expect(x.pullF).toBeCloseTo((0.75 * 1500 * 1.4) / (0.05 * L), 9);
    expect(x.pullR).toBeCloseTo((0.75 * 1500 * 1.2) / (0.05 * L), 9);
  });

  it('capped by the friction the axle’s tyres have left: k·|e| ≤ Σ(μW − |F|)', () => {
    const cfg = latCar();
    const x = pullCtx(cfg);
    x.forceLong.set([7000, 7500, 7900, 9000]);
    x.forceLat.set([1000, -500, 0, 0]);
    stageBlendPull(cfg, x);
    const remF = 8000 - Math.hypot(7000, 1000) + (8000 - Math.hypot(7500, 500));
    const remR = 8000 - 7900;
    expect(Math.abs(x.pullF * x.errF)).toBeCloseTo(remF, 9);
    expect(Math.abs(x.pullR * x.errR)).toBeCloseTo(remR, 9);
    // Errors of the other sign give the same magnitudes.
    const y = pullCtx(cfg);
    y.vy = -0.3;
    y.yr = -0.4;
    y.sinD = -Math.sin(0.05);
    y.forceLong.set([7000, 7500, 7900, 9000]);
    y.forceLat.set([1000, -500, 0, 0]);
    stageBlendPull(cfg, y);
    expect(y.pullF).toBeCloseTo(x.pullF, 9);
    expect(y.pullR).toBeCloseTo(x.pullR, 9);
  });

  it('no pull outside the blend or at a dynamic share of 1', () => {
    const cfg = latCar();
    for (const [blend, share] of [
      [false, 0.25],
      [true, 1],
    ] as const) {
      const x = pullCtx(cfg);
      x.blend = blend;
      x.share = share;
      x.pullF = 5;
      x.errF = 5;
      stageBlendPull(cfg, x);
      expect([x.pullF, x.pullR, x.errF, x.errR]).toEqual([0, 0, 0, 0]);
    }
  });
});

describe('stageLateral: the damping’s cap and the secant’s threshold', () => {
  it('a large velocity across (2 m/s): the cap binds where c·|e| passes the friction left', () => {
    const cfg = latCar();
    const { s, x } = ctx(cfg);
    x.mfTyre = true;
    x.relax = true;
    x.latSecant.fill(10000);
    x.frontLat = 2;
    x.rearLat = -2;
    // 5000 N·s/m × 2 m/s passes the 7200 N (front) and 7600 N (rear) left: cut to rem/2.
    x.latRelax.set([0, 0.05, 0, 0.1, 5000, 5000]);
    x.forceLong.fill(0);
    x.frictionN.fill(4000);
    stageLateral(s, cfg, x);
    expect(x.latRelax[4]).toBeCloseTo((2 * (4000 - 400)) / 2, 9);
    expect(x.latRelax[5]).toBeCloseTo((2 * (4000 - 200)) / 2, 9);
  });

  it('a relaxed slip of exactly ±1e-12: the secant α/q taken as 1', () => {
    const cfg = latCar();
    for (const q of [1e-12, -1e-12]) {
      const { s, x } = ctx(cfg);
      x.mfTyre = true;
      x.relax = true;
      x.latSecant.fill(10000);
      x.frontLat = 0;
      x.rearLat = 0;
      x.latRelax.set([q, 0.05, q, 0.1, 0, 0]);
      stageLateral(s, cfg, x);
      expect(x.daF).toBe(0.05);
      expect(x.daR).toBe(0.1);
    }
  });
});

describe('the friction caps exactly at their limit: no cut', () => {
  // A cap binds only where c·|e| passes the friction left (rem); at c·|e| = rem exactly the
  // coefficient stays c. The cut rem/|e| would be c again in exact arithmetic but not always in
  // doubles ((c·e)/e ≠ c for about one pair in ten), so a pair where it differs is picked.
  const rounds = (c: number, e: number) => (c * e) / e !== c;
  function pick(e: number): number {
    for (let i = 0; i < 1000; i++) {
      const c = 1000 + 0.37 * i;
      if (rounds(c, e)) return c;
    }
    throw new Error('no such coefficient');
  }

  it('stageLateral: the carcass damping with exactly the friction it needs left', () => {
    const cfg = latCar();
    const { s, x } = ctx(cfg);
    x.mfTyre = true;
    x.relax = true;
    // No tyre forces (G_y = 0, F_x = 0): the friction left is each wheel's μW, one per axle.
    x.latSecant.fill(0);
    x.forceLong.fill(0);
    const eF = 0.8;
    const eR = 0.4;
    const cF = pick(eF);
    const cR = pick(eR);
    x.latRelax.set([0, 0.05, 0, 0.1, cF, cR]);
    x.frictionN.set([cF * eF, 0, cR * eR, 0]);
    stageLateral(s, cfg, x);
    expect(x.latRelax[4]).toBe(cF);
    expect(x.latRelax[5]).toBe(cR);
  });

  it('stageBlendPull: the pull with exactly the friction it needs left', () => {
    const cfg = latCar();
    const p = cfg.params;
    const m = p.chassis.massKg;
    const b = p.chassis.cgToFrontAxleM;
    const c = p.chassis.cgToRearAxleM;
    const L = cfg.wheelbaseM;
    const kin = (1 - 0.25) / (BLEND_RELAX_S * L);
    const pF = kin * m * c;
    const pR = kin * m * b;
    // Errors e = v_lat ± (b or c)·(r − v·sin δ/L) with δ = 0, r = 0: e = v_lat on both axles.
    let vy = 0;
    for (let i = 1; i < 1000 && !(rounds(pF, vy) && rounds(pR, vy)); i++) vy = 0.01 * i;
    expect(rounds(pF, vy) && rounds(pR, vy)).toBe(true);
    const x = createStepContext();
    x.blend = true;
    x.share = 0.25;
    x.vx = 20;
    x.vy = vy;
    x.yr = 0;
    x.sinD = 0;
    x.forceLong.fill(0);
    x.forceLat.fill(0);
    x.frictionN.set([pF * vy, 0, pR * vy, 0]);
    stageBlendPull(cfg, x);
    expect(x.errF).toBe(vy);
    expect(x.pullF).toBe(pF);
    expect(x.pullR).toBe(pR);
  });
});
