/**
 * packages/car-physics-engine/src/physics/centre-differential.ts against closed forms (issue 26,
 * mutation testing; see docs/tests.md#mutation-testing).
 *
 * solveCentre is called directly with axle solvers written here, so that the root it finds can
 * be worked out by hand. A linear axle, each wheel's spin ω_k' = ω_k + m·τ_k, has carriers
 *   ω̄_F' = ω̄_F + m·τ_f/2,  ω̄_R' = ω̄_R + m·(τ_in − τ_f)/2,
 * so the locked centre's front torque is τ_f = τ_in/2 − (ω̄_F − ω̄_R)/m, each front wheel gets
 * (τ_f − τ_f0)/2 more than it had and each rear wheel as much less. A limited-slip centre holds
 * while |τ_f − τ_f0| ≤ preload + ratio·|τ_in|, and otherwise carries that bound. The body
 * solve's coefficients are the module comment's p_k, q_k (open axle: half of x.spinInvDen and
 * x.wheelResp; an axle solved as one: 1/D and r·k_k/D), signed + front, − rear, and
 * G = 1/(½·Σ p_k).
 */
import { describe, expect, it } from 'vitest';
import {
  type AxleSolver,
  solveCentre,
} from '../../packages/car-physics-engine/src/physics/centre-differential';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { car, start } from './helpers';

const R = 0.3;

function awd(kind: 'locked' | 'limitedSlip', preload = 20, ratio = 0.01, share = 0.4): CarConfig {
  return car('corvette', {
    wheels: { radiusM: R, massKg: 20 },
    drivetrain: {
      layout: 'awd',
      centreDifferential: kind,
      frontTorqueShare: share,
      centreLsdPreloadNm: preload,
      centreLsdLockingRatio: ratio,
    },
  });
}

/** Each wheel's spin ω_k' = ω_k + m_k·τ_k (+ cubic·τ_k³), from x.omega0 and x.driveNm. */
function axleSolver(m: number[], cubic = 0, calls?: number[]): AxleSolver {
  return (s: CarState, _cfg: CarConfig, x: StepContext, axle: number) => {
    calls?.push(axle);
    for (let k = 2 * axle; k <= 2 * axle + 1; k++) {
      const t = x.driveNm[k]!;
      s.wheelOmegaRadps[k] = x.omega0[k]! + m[k]! * t + cubic * t * t * t;
    }
  };
}

/** A context with drive torques `drive`, start spins `om`, friction limits `fr`, I_w 0.9. */
function setUp(
  cfg: CarConfig,
  drive: number[],
  om: number[],
  fr = [4000, 4000, 4000, 4000],
  brake = [0, 0, 0, 0],
): { s: CarState; x: StepContext } {
  const s = start(cfg);
  const x = createStepContext();
  x.dt = 0.001;
  for (let k = 0; k < 4; k++) {
    x.driveNm[k] = drive[k]!;
    x.omega0[k] = om[k]!;
    x.frictionN[k] = fr[k]!;
    x.brakeNm[k] = brake[k]!;
    x.wheelInertia[k] = 0.9;
    x.pairOn[k >> 1] = 0;
    x.spinInvDen[k] = 0.5;
    x.wheelResp[k] = 0.2;
    x.longC[k] = 1000;
  }
  x.centreHeld = false;
  return { s, x };
}

const carrier = (s: CarState, a: number): number =>
  0.5 * (s.wheelOmegaRadps[2 * a]! + s.wheelOmegaRadps[2 * a + 1]!);

describe('solveCentre: a locked centre on linear axles, by hand', () => {
  it('τ_f = τ_in/2 − (ω̄_F − ω̄_R)/m: 1000 N·m, 0.4 to the front, front carrier 0.05 rad/s ahead', () => {
    const cfg = awd('locked');
    expect([...cfg.driveShare]).toEqual([0.2, 0.2, 0.3, 0.3]);
    // m = 0.001: τ_f = 500 − 50 = 450; front +25 each, rear −25 each.
    const { s, x } = setUp(cfg, [200, 200, 300, 300], [10.05, 10.05, 10, 10]);
    solveCentre(s, cfg, x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    for (let k = 0; k < 4; k++) expect(x.driveNm[k]).toBeCloseTo([225, 225, 275, 275][k]!, 7);
    expect(carrier(s, 0)).toBeCloseTo(carrier(s, 1), 10);
    // Both carriers at 10.05 + 0.001·225 = 10.275.
    expect(carrier(s, 0)).toBeCloseTo(10.275, 9);
    expect(x.centreHeld).toBe(true);
  });

  it('wheel-by-wheel differences the aids made are kept', () => {
    const cfg = awd('locked');
    // Base [150, 250, 280, 320]: τ_in = 1000, τ_f0 = 400; the same root τ_f = 450.
    const { s, x } = setUp(cfg, [150, 250, 280, 320], [10.05, 10.05, 10, 10]);
    solveCentre(s, cfg, x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    for (let k = 0; k < 4; k++) expect(x.driveNm[k]).toBeCloseTo([175, 275, 255, 295][k]!, 7);
  });

  it('unequal wheels: the root of the carriers’ equation, m = 0.001, 0.002 front and 0.003 rear', () => {
    // Front carrier: 10 + ½·(0.001·(b0 + d) + 0.002·(b1 + d)), rear 10 + ½·0.003·(b2 + b3 − 2d),
    // d = (τ_f − τ_f0)/2. Base [200, 200, 300, 300]: front 10 + 0.3 + 0.0015·d, rear 10.9 −
    // 0.003·d: d = 0.6/0.0045 = 133.33…
    const cfg = awd('locked');
    const { s, x } = setUp(cfg, [200, 200, 300, 300], [10, 10, 10, 10]);
    solveCentre(s, cfg, x, axleSolver([0.001, 0.002, 0.003, 0.003]));
    const d = 0.6 / 0.0045;
    for (let k = 0; k < 4; k++) {
      expect(x.driveNm[k]).toBeCloseTo([200 + d, 200 + d, 300 - d, 300 - d][k]!, 6);
    }
  });

  it('reversing and with a negative drive the same closed form holds', () => {
    const cfg = awd('locked');
    // τ_in = −1000 (base [−200, −200, −300, −300]), front carrier 0.05 behind: τ_f = −500 + 50.
    const { s, x } = setUp(cfg, [-200, -200, -300, -300], [-10.05, -10.05, -10, -10]);
    solveCentre(s, cfg, x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    for (let k = 0; k < 4; k++) expect(x.driveNm[k]).toBeCloseTo([-225, -225, -275, -275][k]!, 7);
  });

  it('a root outside the first bracket is still found (the bracket widens both ways)', () => {
    // No friction and no brakes: the first bracket is a point, the root of axles with
    // m = dt/I_w = 1/900; these axles are 100 times stiffer or softer, so it lies outside.
    const cfg = awd('locked', 20, 0.01, 0.5);
    for (const m of [1e-5, 0.1]) {
      for (const lead of [0.05, -0.05]) {
        const { s, x } = setUp(
          cfg,
          [250, 250, 250, 250],
          [10 + lead, 10 + lead, 10, 10],
          [0, 0, 0, 0],
        );
        solveCentre(s, cfg, x, axleSolver([m, m, m, m]));
        const tf = 500 - lead / m;
        expect(x.driveNm[0]! + x.driveNm[1]!).toBeCloseTo(tf, 5);
        expect(x.driveNm[2]! + x.driveNm[3]!).toBeCloseTo(1000 - tf, 5);
        expect(carrier(s, 0) - carrier(s, 1)).toBeCloseTo(0, 9);
      }
    }
  });

  it('reversing far outside the first bracket: it widens upwards from below 0', () => {
    // τ_in = −1000, front carrier 0.05 behind, m = 1e-5: τ_f = −500 + 5000, far above a
    // bracket around the rigid model's −455.
    const cfg = awd('locked', 20, 0.01, 0.5);
    const m = 1e-5;
    const { s, x } = setUp(cfg, [-250, -250, -250, -250], [9.95, 9.95, 10, 10], [0, 0, 0, 0]);
    solveCentre(s, cfg, x, axleSolver([m, m, m, m]));
    expect(x.driveNm[0]! + x.driveNm[1]!).toBeCloseTo(-500 + 0.05 / m, 5);
    expect(carrier(s, 0) - carrier(s, 1)).toBeCloseTo(0, 9);
  });

  it('a split μ or one wheel braked widens the bracket by its own friction or brake', () => {
    // The first test's root (τ_f = 450) with the bracket's margins from one wheel only: the
    // margin A = 1.5·r·ΣF_max + Σ τ_b of an axle counts every wheel's share with its sign +.
    const cfg = awd('locked');
    const cases: [number[], number[]][] = [
      [
        [0, 4000, 0, 0],
        [0, 0, 0, 0],
      ],
      [
        [4000, 0, 0, 0],
        [0, 0, 0, 0],
      ],
      [
        [0, 0, 0, 4000],
        [0, 0, 0, 0],
      ],
      [
        [0, 0, 4000, 0],
        [0, 0, 0, 0],
      ],
      [
        [0, 0, 0, 0],
        [1000, 0, 0, 0],
      ],
      [
        [0, 0, 0, 0],
        [0, 1000, 0, 0],
      ],
      [
        [0, 0, 0, 0],
        [0, 0, 1000, 0],
      ],
      [
        [0, 0, 0, 0],
        [0, 0, 0, 1000],
      ],
    ];
    for (const [fr, brake] of cases) {
      const calls: number[] = [];
      const { s, x } = setUp(cfg, [200, 200, 300, 300], [10.05, 10.05, 10, 10], fr, brake);
      solveCentre(s, cfg, x, axleSolver([0.001, 0.001, 0.001, 0.001], 0, calls));
      for (let k = 0; k < 4; k++) expect(x.driveNm[k]).toBeCloseTo([225, 225, 275, 275][k]!, 7);
      // The root inside the bracket and g linear: its two ends, then false position, exact.
      expect(calls.length).toBe(6);
    }
  });

  it('axles that are just the bracket’s model: found at once on the bracket’s end', () => {
    // m = dt/I_w = 1/900 per wheel, no friction and no brakes: the bracket is the root itself.
    const cfg = awd('locked', 20, 0.01, 0.5);
    const calls: number[] = [];
    const m = 1 / 900;
    const { s, x } = setUp(cfg, [250, 250, 250, 250], [10.05, 10.05, 10, 10], [0, 0, 0, 0]);
    solveCentre(s, cfg, x, axleSolver([m, m, m, m], 0, calls));
    expect(x.driveNm[0]! + x.driveNm[1]!).toBeCloseTo(500 - 0.05 * 900, 6);
    // One trial: both axles solved once.
    expect(calls).toEqual([0, 1]);
  });

  it('nonlinear axles: the carriers end equal and the torque is conserved', () => {
    const cfg = awd('locked');
    for (const lead of [3, -3, 0.2, 0]) {
      const { s, x } = setUp(cfg, [200, 200, 300, 300], [20 + lead, 20 + lead, 20, 20]);
      solveCentre(s, cfg, x, axleSolver([0.001, 0.0015, 0.002, 0.001], 1e-8));
      expect(carrier(s, 0) - carrier(s, 1)).toBeCloseTo(0, 9);
      const sum = x.driveNm[0]! + x.driveNm[1]! + x.driveNm[2]! + x.driveNm[3]!;
      expect(sum).toBeCloseTo(1000, 7);
      // Each front wheel moved by the same amount, each rear by its opposite.
      const d = x.driveNm[0]! - 200;
      expect(x.driveNm[1]! - 200).toBeCloseTo(d, 7);
      expect(x.driveNm[2]! - 300).toBeCloseTo(-d, 7);
      expect(x.driveNm[3]! - 300).toBeCloseTo(-d, 7);
    }
  });
});

describe('solveCentre: a limited-slip centre', () => {
  it('moves at most preload + ratio·|τ_in|: 20 + 0.01·1000 = 30 of the 50 the lock would', () => {
    const cfg = awd('limitedSlip', 20, 0.01);
    const { s, x } = setUp(cfg, [200, 200, 300, 300], [10.05, 10.05, 10, 10]);
    solveCentre(s, cfg, x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    for (let k = 0; k < 4; k++) expect(x.driveNm[k]).toBeCloseTo([215, 215, 285, 285][k]!, 7);
    expect(x.centreHeld).toBe(false);
    // The axles are solved at that split: front 10.05 + 0.215, rear 10 + 0.285.
    expect(carrier(s, 0)).toBeCloseTo(10.265, 9);
    expect(carrier(s, 1)).toBeCloseTo(10.285, 9);
  });

  it('the other way: the front carrier behind takes torque to the front, and |τ_in| counts', () => {
    const cfg = awd('limitedSlip', 20, 0.01);
    // Lock: τ_f = 500 + 50 = 550, moved +150 > 30: τ_f = 430.
    let { s, x } = setUp(cfg, [200, 200, 300, 300], [9.95, 9.95, 10, 10]);
    solveCentre(s, cfg, x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    expect(x.driveNm[0]! + x.driveNm[1]!).toBeCloseTo(430, 7);
    // τ_in = −1000: lock τ_f = −500 − 50 = −550 (front 0.05 ahead), moved −150: bound 30, −430.
    ({ s, x } = setUp(cfg, [-200, -200, -300, -300], [10.05, 10.05, 10, 10]));
    solveCentre(s, cfg, x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    expect(x.driveNm[0]! + x.driveNm[1]!).toBeCloseTo(-430, 7);
    expect(x.driveNm[2]! + x.driveNm[3]!).toBeCloseTo(-570, 7);
  });

  it('exactly at its bound it holds, either way (binary fractions: the root exact)', () => {
    // dt = 2⁻¹⁰ s, I_w = 1: m = dt/I_w = 2⁻¹⁰, the bracket's own model, found on its end;
    // leads of ±3/64 rad/s move τ_f by ∓48 from the even split 500, and the bound is 48.
    const cfg = awd('limitedSlip', 48, 0, 0.5);
    const m = 2 ** -10;
    for (const lead of [3 / 64, -3 / 64]) {
      const { s, x } = setUp(
        cfg,
        [250, 250, 250, 250],
        [10 + lead, 10 + lead, 10, 10],
        [0, 0, 0, 0],
      );
      x.dt = m;
      x.wheelInertia.fill(1);
      solveCentre(s, cfg, x, axleSolver([m, m, m, m]));
      expect(x.driveNm[0]! + x.driveNm[1]!).toBe(500 - lead * 1024);
      expect(x.centreHeld).toBe(true);
    }
  });

  it('within the bound it holds, as locked', () => {
    const cfg = awd('limitedSlip', 40, 0.01);
    const { s, x } = setUp(cfg, [200, 200, 300, 300], [10.05, 10.05, 10, 10]);
    solveCentre(s, cfg, x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    for (let k = 0; k < 4; k++) expect(x.driveNm[k]).toBeCloseTo([225, 225, 275, 275][k]!, 7);
    expect(x.centreHeld).toBe(true);
    // Exactly at the bound (moved 50 = 40 + 0.01·1000) it holds too.
    const e = awd('limitedSlip', 0, 0.05);
    const b = setUp(e, [200, 200, 300, 300], [10.05, 10.05, 10, 10]);
    solveCentre(b.s, e, b.x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    expect(b.x.driveNm[0]).toBeCloseTo(225, 7);
    expect(b.x.centreHeld).toBe(true);
  });
});

describe('solveCentre: the body solve’s coefficients while it holds', () => {
  it('open axles: p_k = ½·spinInvDen, q_k = ½·wheelResp, + front − rear, G = 1/(½·Σp)', () => {
    const cfg = awd('locked');
    const { s, x } = setUp(cfg, [200, 200, 300, 300], [10.05, 10.05, 10, 10]);
    x.spinInvDen.set([0.2, 0.4, 0.6, 0.8]);
    x.wheelResp.set([0.1, 0.3, 0.5, 0.7]);
    solveCentre(s, cfg, x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    expect([...x.centreP].map((v) => +v.toFixed(12))).toEqual([0.1, 0.2, -0.3, -0.4]);
    expect([...x.centreQ].map((v) => +v.toFixed(12))).toEqual([0.05, 0.15, -0.25, -0.35]);
    // ½·(0.1 + 0.2 + 0.3 + 0.4) = 0.5.
    expect(x.centreGain).toBeCloseTo(2, 12);
    expect(x.centreHeld).toBe(true);
  });

  it('an axle solved as one: p_k = 1/D, q_k = r·k_k/D', () => {
    const cfg = awd('locked');
    const { s, x } = setUp(cfg, [200, 200, 300, 300], [10.05, 10.05, 10, 10]);
    x.spinInvDen.set([0.2, 0.4, 0, 0]);
    x.wheelResp.set([0.1, 0.3, 0, 0]);
    x.pairOn[1] = 1;
    x.pairDen[1] = 4;
    x.longC.set([7, 7, 1000, 2000]);
    const { pairOn, pairDen } = x;
    // The solver leaves the pair's record as it is (the real one writes it per trial).
    solveCentre(s, cfg, x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    expect(pairOn[1]).toBe(1);
    expect(pairDen[1]).toBe(4);
    expect([...x.centreP].map((v) => +v.toFixed(12))).toEqual([0.1, 0.2, -0.25, -0.25]);
    expect([...x.centreQ].map((v) => +v.toFixed(12))).toEqual([0.05, 0.15, -75, -150]);
    // ½·(0.1 + 0.2 + 0.25 + 0.25) = 0.4.
    expect(x.centreGain).toBeCloseTo(2.5, 12);
    // The front pair solved as one instead: 1/D there, the rear open.
    const b = setUp(cfg, [200, 200, 300, 300], [10.05, 10.05, 10, 10]);
    b.x.pairOn[0] = 1;
    b.x.pairDen[0] = 5;
    b.x.longC.set([100, 300, 7, 7]);
    b.x.spinInvDen.set([0, 0, 0.6, 0.8]);
    b.x.wheelResp.set([0, 0, 0.5, 0.7]);
    solveCentre(b.s, cfg, b.x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    expect([...b.x.centreP].map((v) => +v.toFixed(12))).toEqual([0.2, 0.2, -0.3, -0.4]);
    expect([...b.x.centreQ].map((v) => +v.toFixed(12))).toEqual([6, 18, -0.25, -0.35]);
  });

  it('every wheel held by its brake (no response): not held, no gain', () => {
    const cfg = awd('locked');
    const { s, x } = setUp(cfg, [200, 200, 300, 300], [10.05, 10.05, 10, 10]);
    x.spinInvDen.fill(0);
    x.wheelResp.fill(0);
    x.centreGain = 123;
    x.centreHeld = true;
    solveCentre(s, cfg, x, axleSolver([0.001, 0.001, 0.001, 0.001]));
    expect(x.centreHeld).toBe(false);
    expect(x.centreGain).toBe(123);
  });
});
