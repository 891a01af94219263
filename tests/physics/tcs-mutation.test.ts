/**
 * packages/car-physics-engine/src/physics/tcs.ts against hand-computed drive torques (issue 26, mutation testing; see
 * docs/tests.md#mutation-testing).
 *
 * stageTcs is called directly with a step context written by hand, on the lecture tyre without
 * the friction circle, so that the module's want,
 *   σ* = Sign(τ)·f·σ_p, σ_p = μ/C_t,  F_x(σ*) = μ·W·clamp((C_t/μ)·σ*, ±1),
 *   ω* = (v + σ*·max(|v|, v_floor))/r,  τ_want = Sign(τ)·(I_w/dt·(ω* − ω) + r·F_x + τ_b·Sign(ω*)),
 * capped at the torque the wheel has, and the trim T' = min(|T|, max_k τ_want,k/share_k) are
 * worked out here in round numbers, never read back from the model:
 *   r = 0.3 m, wheel mass 20 kg (I_w = 0.9 kg·m², I_w/dt = 900 N·m·s at dt = 1 ms), μ = 1,
 *   C_t = 10 (σ_p = 0.1), f = 0.8 (σ* = ±0.08), so F_x(σ*) = ±0.8·W.
 * Forward at v = 20 m/s: ω* = 20·1.08/0.3 = 72 rad/s; a free-rolling wheel (ω = 200/3) wants
 * 900·16/3 + 0.3·0.8·W = 4800 + 0.24·W (+ its brake): 5760 N·m at W = 4000 N.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { stageTcs } from '../../packages/car-physics-engine/src/physics/tcs';
import { car, start } from './helpers';

const R = 0.3;
const I_DT = 900;
const V = 20;
/** A free-rolling wheel's spin at V, rad/s. */
const ROLL = V / R;
/** The forward target spin at V: (20 + 0.08·20)/0.3, rad/s. */
const OM_T = 72;

function tcsCar(patch: ParamPatch = {}, tyres: ParamPatch['tyres'] = {}): CarConfig {
  return car('corvette', {
    wheels: { radiusM: R, massKg: 20 },
    tyres: { frictionCoefficient: 1, tractionStiffness: 10, ...tyres },
    aids: { tcs: true, tcsSlipFactor: 0.8, ...patch.aids },
    model: { frictionCircle: false, ...patch.model },
    drivetrain: { layout: 'rwd', differential: 'open', ...patch.drivetrain },
  });
}

interface Wheel {
  /** Contact patch speed along the wheel, m/s. */
  v: number;
  /** Spin at the start of the step, rad/s. */
  om: number;
  /** Load, N. */
  w: number;
  /** Brake torque already on it, N·m. */
  b?: number;
}

const rolling = (w = 4000, b = 0): Wheel => ({ v: V, om: ROLL, w, b });

/**
 * A car with wheels FL, FR, RL, RR as given (undriven ones free rolling at V unless given),
 * the total drive torque `total` split by the config's shares, the throttle `throttle`.
 */
function setUp(
  cfg: CarConfig,
  total: number,
  wheels: Partial<Record<0 | 1 | 2 | 3, Wheel>>,
  throttle = 1,
): { s: CarState; x: StepContext } {
  const s = start(cfg);
  const x = createStepContext();
  x.dt = 0.001;
  x.mfTyre = false;
  x.throttle = throttle;
  x.wheelTorque = total;
  s.tcsActive = 0;
  for (let k = 0; k < 4; k++) {
    const wh = wheels[k as 0 | 1 | 2 | 3] ?? rolling();
    x.groundSpeed[k] = wh.v;
    s.wheelOmegaRadps[k] = wh.om;
    s.wheelLoadN[k] = wh.w;
    x.frictionN[k] = wh.w;
    x.brakeNm[k] = wh.b ?? 0;
    x.driveNm[k] = total * cfg.driveShare[k]!;
  }
  return { s, x };
}

/** The spin at which a forward wheel at V with load W and brake B wants `want` N·m. */
const spinForWant = (want: number, w = 4000, b = 0): number => OM_T - (want - 0.24 * w - b) / I_DT;

let open: CarConfig;
let locked: CarConfig;
let lockedAwd: CarConfig;
let unitTarget: CarConfig;

beforeAll(() => {
  open = tcsCar();
  locked = tcsCar({ drivetrain: { differential: 'locked' } });
  lockedAwd = tcsCar({
    drivetrain: { layout: 'awd', differential: 'locked', centreDifferential: 'open' },
  });
  // f·σ_p = 1·(1/1) = 1 exactly: a target slip of 100 %.
  unitTarget = tcsCar({ aids: { tcsSlipFactor: 1 } }, { tractionStiffness: 1 });
});

describe('stageTcs: the test cars', () => {
  it('have the intended wheel inertia and drive shares', () => {
    expect(open.wheelInertiaKgM2).toBeCloseTo(0.9, 12);
    expect([...open.driveShare]).toEqual([0, 0, 0.5, 0.5]);
    expect([...lockedAwd.driveShare]).toEqual([0.25, 0.25, 0.25, 0.25]);
  });
});

describe('stageTcs: the trim, T′ = min(|T|, max τ_want/share)', () => {
  it('two free-rolling driven wheels at 20 m/s want 5760 N·m each: 20 kN·m is trimmed to 11 520', () => {
    const { s, x } = setUp(open, 20000, {});
    stageTcs(s, open, x);
    expect(x.wheelTorque).toBeCloseTo(11520, 6);
    expect(x.driveNm[2]).toBeCloseTo(5760, 6);
    expect(x.driveNm[3]).toBeCloseTo(5760, 6);
    // The undriven front wheels get nothing, and nobody is braked.
    expect(x.driveNm[0]).toBe(0);
    expect(x.driveNm[1]).toBe(0);
    expect([...x.brakeNm]).toEqual([0, 0, 0, 0]);
    // Activity: the share of the drive taken off, 1 − 11520/20000.
    expect(s.tcsActive).toBeCloseTo(0.424, 12);
  });

  it('a wheel below its target keeps all of its torque: no trim, no brake, no activity', () => {
    // 4000 N·m each, under the 5760 they could take.
    const { s, x } = setUp(open, 8000, {});
    stageTcs(s, open, x);
    expect(x.wheelTorque).toBe(8000);
    expect([...x.driveNm]).toEqual([0, 0, 4000, 4000]);
    expect([...x.brakeNm]).toEqual([0, 0, 0, 0]);
    expect(s.tcsActive).toBe(0);
    // Just over the quick bound (4800 from the spin alone) and still under 5760.
    const b = setUp(open, 11000, {});
    stageTcs(b.s, open, b.x);
    expect(b.x.wheelTorque).toBe(11000);
    expect(b.s.tcsActive).toBe(0);
  });

  it('the brake already on a wheel adds to its want (τ_b·Sign(ω*), here +)', () => {
    const { s, x } = setUp(open, 20000, { 2: rolling(4000, 500), 3: rolling(4000, 500) });
    stageTcs(s, open, x);
    expect(x.driveNm[2]).toBeCloseTo(6260, 6);
    expect(x.driveNm[3]).toBeCloseTo(6260, 6);
    expect(x.wheelTorque).toBeCloseTo(12520, 6);
    expect(x.brakeNm[2]).toBe(500);
    expect(s.tcsActive).toBeCloseTo(1 - 12520 / 20000, 12);
  });

  it('a braked wheel spinning above its target: want = 900·(72 − ω) + 960 + τ_b', () => {
    // ω = 75: 900·(−3) + 960 + 11000 = 9260 N·m, under its 10 000.
    const w: Wheel = { v: V, om: 75, w: 4000, b: 11000 };
    const { s, x } = setUp(open, 20000, { 2: w, 3: w });
    stageTcs(s, open, x);
    expect(x.driveNm[2]).toBeCloseTo(9260, 6);
    expect(x.wheelTorque).toBeCloseTo(18520, 6);
    expect(s.tcsActive).toBeCloseTo(1 - 18520 / 20000, 12);
  });

  it('a wheel whose brake alone slows it past the target wants nothing (never a negative drive)', () => {
    // ω = 100: 900·(72 − 100) + 960 = −24 240 N·m < 0 on both: all of the drive is taken off.
    const w: Wheel = { v: V, om: 100, w: 4000 };
    const { s, x } = setUp(open, 20000, { 2: w, 3: w });
    stageTcs(s, open, x);
    expect(x.wheelTorque).toBe(0);
    expect(x.driveNm[2]).toBe(0);
    expect(x.driveNm[3]).toBe(0);
    expect([...x.brakeNm]).toEqual([0, 0, 0, 0]);
    expect(s.tcsActive).toBe(1);
  });
});

describe('stageTcs: no trim is bit for bit no trim (all-wheel drive, shares not powers of 2)', () => {
  // With 20 % to the front the shares are 0.1 and 0.4, with 30 % 0.15 and 0.35: T·share/share
  // is not always T in floating point, so a trim T′ = max(τ_want/share) computed where none is
  // due would move the torques by an ulp and report a tiny activity.
  let awd20: CarConfig;
  let awd30: CarConfig;
  beforeAll(() => {
    awd20 = tcsCar({ drivetrain: { layout: 'awd', frontTorqueShare: 0.2 } });
    awd30 = tcsCar({ drivetrain: { layout: 'awd', frontTorqueShare: 0.3 } });
  });

  it('every wheel below its target (≤ 0.4·13 000 = 5200 of 5760 N·m): the drive as it was', () => {
    // The totals at which anything moved (one expect at the end: the loop is run per mutant).
    const moved: number[] = [];
    for (let total = 1000; total < 13000; total += 3) {
      const { s, x } = setUp(awd20, total, {});
      stageTcs(s, awd20, x);
      let same = x.wheelTorque === total && s.tcsActive === 0;
      for (let k = 0; k < 4; k++) same &&= x.driveNm[k] === total * awd20.driveShare[k]!;
      if (!same) moved.push(total);
    }
    expect(moved).toEqual([]);
  });

  it('TCS only ever adds brake: the wheel that sets the trim keeps its own, to the bit', () => {
    // 100 kN·m, 10 000 per front wheel, 40 000 per rear one, every wheel spinning with 100 N·m
    // of brake on it. FL, loaded with 1000…8000 N, wants 4800 + 0.24·W + 100 and sets
    // T′ = τ_want,FL/0.1; T′·0.1 − τ_want,FL is 0 up to rounding, which must not take brake off.
    const wrong: number[] = [];
    for (let load = 1000; load < 8000; load += 5) {
      const { s, x } = setUp(awd20, 100000, {
        0: rolling(load, 100),
        1: rolling(1000, 100),
        2: rolling(4000, 100),
        3: rolling(4000, 100),
      });
      stageTcs(s, awd20, x);
      let right = Math.abs(x.wheelTorque - (4900 + 0.24 * load) / 0.1) < 1e-6;
      right &&= Math.abs(x.brakeNm[0]! - 100) < 1e-6;
      for (let k = 0; k < 4; k++) right &&= x.brakeNm[k]! >= 100;
      if (!right) wrong.push(load);
    }
    expect(wrong).toEqual([]);
  });

  it('one wheel spinning alone: braked, and the others keep their torque exactly', () => {
    // FL at ω = 100 wants nothing; the rest, free rolling, want 5760 of at most 0.35·13 000.
    const wrong: number[] = [];
    for (let total = 1000; total < 13000; total += 7) {
      const { s, x } = setUp(awd30, total, { 0: { v: V, om: 100, w: 4000 } });
      stageTcs(s, awd30, x);
      let right = x.wheelTorque === total && s.tcsActive === 1;
      right &&= Math.abs(x.brakeNm[0]! - total * 0.15) < 1e-9;
      for (let k = 1; k < 4; k++) right &&= x.driveNm[k] === total * awd30.driveShare[k]!;
      if (!right) wrong.push(total);
    }
    expect(wrong).toEqual([]);
  });
});

describe('stageTcs: a wheel that spins alone on an open axle is braked', () => {
  // The inner wheel unloaded (W = 1000 N) wants 4800 + 240 = 5040 N·m; the loaded one
  // (W = 6000 N) 4800 + 1440 = 6240, more than the 6000 it has: no trim (T′ = 12 000), and the
  // light wheel is braked by 6000 − 5040 = 960 N·m, 960/6000 = 16 % of its drive.
  for (const [light, heavy] of [
    [2, 3],
    [3, 2],
  ] as const) {
    it(`${light === 2 ? 'left' : 'right'} rear spinning: braked by 960 N·m, activity 0.16`, () => {
      const { s, x } = setUp(open, 12000, { [light]: rolling(1000), [heavy]: rolling(6000) });
      stageTcs(s, open, x);
      expect(x.wheelTorque).toBe(12000);
      expect(x.driveNm[light]).toBe(6000);
      expect(x.driveNm[heavy]).toBe(6000);
      expect(x.brakeNm[light]).toBeCloseTo(960, 6);
      expect(x.brakeNm[heavy]).toBe(0);
      expect(s.tcsActive).toBeCloseTo(0.16, 12);
    });
  }

  it('a wheel spinning far above the target alone is braked by all of its drive', () => {
    // RL at ω = 100 wants nothing (see above); RR at ω = 60 wants 900·12 + 960 = 11 760.
    const { s, x } = setUp(open, 20000, {
      2: { v: V, om: 100, w: 4000 },
      3: { v: V, om: 60, w: 4000 },
    });
    stageTcs(s, open, x);
    expect(x.wheelTorque).toBe(20000);
    expect(x.brakeNm[2]).toBe(10000);
    expect(x.brakeNm[3]).toBe(0);
    expect(s.tcsActive).toBe(1);
  });

  it('trim and brake together: the activity is the larger of the two shares', () => {
    // Both spin: RL wants 3000, RR 1000 (of 5000 each) → T′ = 6000 (40 % off); RR is braked by
    // 3000 − 1000 = 2000, 2/3 of its drive.
    const a = setUp(open, 10000, {
      2: { v: V, om: spinForWant(3000), w: 4000 },
      3: { v: V, om: spinForWant(1000), w: 4000 },
    });
    stageTcs(a.s, open, a.x);
    expect(a.x.wheelTorque).toBeCloseTo(6000, 6);
    expect(a.x.brakeNm[2]).toBeCloseTo(0, 6);
    expect(a.x.brakeNm[3]).toBeCloseTo(2000, 6);
    expect(a.s.tcsActive).toBeCloseTo(2 / 3, 9);
    // RL 3000, RR 2500: the brake's share 500/3000 is below the trim's 40 %.
    const b = setUp(open, 10000, {
      2: { v: V, om: spinForWant(3000), w: 4000 },
      3: { v: V, om: spinForWant(2500), w: 4000 },
    });
    stageTcs(b.s, open, b.x);
    expect(b.x.brakeNm[3]).toBeCloseTo(500, 6);
    expect(b.s.tcsActive).toBeCloseTo(0.4, 9);
  });
});

describe('stageTcs: a locked axle pools its wants and is never braked', () => {
  it('rear axle, light wheel 5040 and heavy wheel capped at its 6000: each gets 5520', () => {
    // Pooled (5040 + min(6240, 6000))/2 = 5520; T′ = 11 040, 1 − 11 040/12 000 = 8 % off.
    for (const [light, heavy] of [
      [2, 3],
      [3, 2],
    ] as const) {
      const { s, x } = setUp(locked, 12000, { [light]: rolling(1000), [heavy]: rolling(6000) });
      stageTcs(s, locked, x);
      expect(x.driveNm[2]).toBeCloseTo(5520, 6);
      expect(x.driveNm[3]).toBeCloseTo(5520, 6);
      expect(x.wheelTorque).toBeCloseTo(11040, 6);
      expect([...x.brakeNm]).toEqual([0, 0, 0, 0]);
      expect(s.tcsActive).toBeCloseTo(0.08, 12);
    }
  });

  it('all-wheel drive, both axles locked: the spinning front axle is not braked', () => {
    // 24 kN·m, 6000 per wheel. Front wheels (W = 1000 N) want 5040 each, rear (W = 6000 N) keep
    // their 6000: T′ = 6000/0.25 = 24 000, no trim; the front axle's 960 too much per wheel
    // stays (a locked axle is not braked).
    const { s, x } = setUp(lockedAwd, 24000, {
      0: rolling(1000),
      1: rolling(1000),
      2: rolling(6000),
      3: rolling(6000),
    });
    stageTcs(s, lockedAwd, x);
    expect(x.wheelTorque).toBe(24000);
    expect([...x.driveNm]).toEqual([6000, 6000, 6000, 6000]);
    expect([...x.brakeNm]).toEqual([0, 0, 0, 0]);
    expect(s.tcsActive).toBe(0);
  });
});

describe('stageTcs: the direction of the drive', () => {
  it('reversing mirrors it: −20 kN·m on wheels rolling back at 20 m/s is trimmed to −12 520', () => {
    // σ* = −0.08, ω* = −72, F_x = −3200: τ_net = 900·(−72 + 200/3) − 960 = −5760; with a
    // 500 N·m brake (Sign(ω*) = −1) the want is −(−5760 − 500) = 6260 in the drive's direction.
    const back: Wheel = { v: -V, om: -ROLL, w: 4000, b: 500 };
    const { s, x } = setUp(open, -20000, { 0: back, 1: back, 2: back, 3: back });
    stageTcs(s, open, x);
    expect(x.wheelTorque).toBeCloseTo(-12520, 6);
    expect(x.driveNm[2]).toBeCloseTo(-6260, 6);
    expect(x.driveNm[3]).toBeCloseTo(-6260, 6);
    expect(s.tcsActive).toBeCloseTo(1 - 12520 / 20000, 12);
  });

  it('reversing, one wheel spinning alone: braked (a brake is + whatever the direction)', () => {
    const { s, x } = setUp(open, -12000, {
      2: { v: -V, om: -ROLL, w: 1000 },
      3: { v: -V, om: -ROLL, w: 6000 },
    });
    stageTcs(s, open, x);
    expect(x.wheelTorque).toBe(-12000);
    expect(x.brakeNm[2]).toBeCloseTo(960, 6);
    expect(x.brakeNm[3]).toBe(0);
    expect(s.tcsActive).toBeCloseTo(0.16, 12);
  });

  it('the throttle released: the engine’s drag is left alone', () => {
    // −20 kN·m of drag on free-rolling wheels would be trimmed with the throttle on.
    for (const throttle of [0, -0.5]) {
      const { s, x } = setUp(open, -20000, {}, throttle);
      stageTcs(s, open, x);
      expect(x.wheelTorque).toBe(-20000);
      expect(x.driveNm[2]).toBe(-10000);
      expect(x.driveNm[3]).toBe(-10000);
      expect([...x.brakeNm]).toEqual([0, 0, 0, 0]);
      expect(s.tcsActive).toBe(0);
    }
    // The same drag with the throttle on (a driver pressing it in a gear against the roll) is
    // trimmed like any drive: free-rolling forward wheels, Sign(ω*) = +1 against the drive's −1:
    // want = −(−5760 + 0) = 5760 per wheel.
    const on = setUp(open, -20000, {}, 0.1);
    stageTcs(on.s, open, on.x);
    expect(on.x.wheelTorque).toBeCloseTo(-11520, 6);
  });

  it('no drive torque: nothing to do', () => {
    const { s, x } = setUp(open, 0, {});
    stageTcs(s, open, x);
    expect(x.wheelTorque).toBe(0);
    expect(s.tcsActive).toBe(0);
  });

  it('a wheel turning against the drive is never braked: its brake would push it forward', () => {
    // Rolling back at 20 m/s with the drive forward: ω* = (−20 + 1.6)/0.3 = −184/3 < 0. RL
    // (ω = −200/3) wants 900·16/3 + 960 = 5760 of its 10 000; RR (ω = −100) far more. No
    // trim, and RL, whose brake would act forward (Sign(ω*) = −1), is not braked.
    const { s, x } = setUp(open, 20000, {
      2: { v: -V, om: -ROLL, w: 4000 },
      3: { v: -V, om: -100, w: 4000 },
    });
    stageTcs(s, open, x);
    expect(x.wheelTorque).toBe(20000);
    expect([...x.brakeNm]).toEqual([0, 0, 0, 0]);
    expect(s.tcsActive).toBe(0);
  });

  it('its brake counts against the drive there: want = 5760 − τ_b', () => {
    // Both rear wheels as RL above with a 1000 N·m brake: 4760 of 5500 each.
    const w: Wheel = { v: -V, om: -ROLL, w: 4000, b: 1000 };
    const { s, x } = setUp(open, 11000, { 2: w, 3: w });
    stageTcs(s, open, x);
    expect(x.wheelTorque).toBeCloseTo(9520, 6);
    expect(x.driveNm[2]).toBeCloseTo(4760, 6);
    expect(x.brakeNm[2]).toBe(1000);
    expect(s.tcsActive).toBeCloseTo(1 - 9520 / 11000, 12);
  });

  it('a target spin of exactly 0: the brake holds no direction and adds nothing', () => {
    // f·σ_p = 1, rolling back at 20 m/s: ω* = (−20 + 20)/0.3 = 0. F_x = 1·4000·clamp(1) = 4000,
    // so at ω = −5 the want is 900·5 + 0.3·4000 = 5700, whatever the 2000 N·m brake: of 6000
    // each, T′ = 11 400.
    const w: Wheel = { v: -V, om: -5, w: 4000, b: 2000 };
    const { s, x } = setUp(unitTarget, 12000, { 2: w, 3: w });
    stageTcs(s, unitTarget, x);
    expect(x.wheelTorque).toBeCloseTo(11400, 6);
    expect(x.driveNm[2]).toBeCloseTo(5700, 6);
    expect(x.driveNm[3]).toBeCloseTo(5700, 6);
    expect(x.brakeNm[2]).toBe(2000);
    expect(s.tcsActive).toBeCloseTo(0.05, 12);
  });
});

describe('stageTcs on the Magic Formula tyre: the want against its linearisation', () => {
  // The force at the target is the curve's secant at the start of the step times the target
  // slip (slip-target.ts): F = F_MF(σ₀)·σ*/σ₀, F_MF(σ) = D·sin(C·atan(Bσ − E·(Bσ − atan Bσ))),
  // D = μ(F_z)·F_z. A wheel at σ₀ = 2σ* gets F = F_MF(2σ*)/2, at most D/2.
  let mf: CarConfig;
  beforeAll(() => {
    mf = tcsCar({ model: { tyre: 'magicFormula' } });
  });

  it('a braked wheel at twice the target slip: want = 900·(ω* − ω) + 0.3·F_MF(2σ*)/2 + τ_b', () => {
    const t = mf.params.tyres;
    const peak = mf.mfLong.peakSlip;
    // The compiled peak against a dense scan of the curve.
    let best = 0;
    let at = 0;
    for (let i = 1; i <= 20000; i++) {
      const x = i / 20000;
      const bx = t.mfLongB * x;
      const g = Math.sin(t.mfLongC * Math.atan(bx - t.mfLongE * (bx - Math.atan(bx))));
      if (g > best) [best, at] = [g, x];
    }
    expect(Math.abs(peak - at)).toBeLessThan(1e-4);
    const sT = 0.8 * peak;
    const d = 4000;
    const bx = t.mfLongB * 2 * sT;
    const f = (d * Math.sin(t.mfLongC * Math.atan(bx - t.mfLongE * (bx - Math.atan(bx))))) / 2;
    // ω* − ω = (σ* − 2σ*)·20/0.3; the brake makes I/dt·(ω* − ω) + τ_b = 1000 N·m.
    const b = 1000 + (I_DT * sT * V) / R;
    const w: Wheel = { v: V, om: (V + 2 * sT * V) / R, w: d, b };
    const { s, x } = setUp(mf, 4000, { 2: w, 3: w });
    x.mfTyre = true;
    stageTcs(s, mf, x);
    const want = 1000 + R * f;
    expect(f).toBeLessThan(d / 2);
    expect(x.driveNm[2]).toBeCloseTo(want, 1);
    expect(x.driveNm[3]).toBeCloseTo(want, 1);
    expect(x.wheelTorque).toBeCloseTo(2 * want, 1);
    expect(s.tcsActive).toBeCloseTo(1 - want / 2000, 4);
  });

  it('a carcass still deflected backward pushes back at the target: less than I/dt·(ω* − ω)', () => {
    // Relaxation length 0.3 m, relaxed slip −σ_p/2 (before the peak, where the carcass keeps
    // its deflection). Over 1 ms at 20 m/s the patch rolls 2 cm: the relaxed slip at the end
    // of the step, (σ_e·q + dt·u*)/(σ_e + dt·|v|) with u* = σ*·20 m/s, stays < 0 for any
    // effective length σ_e above dt·u*/|q| ≈ 3 cm, and so does the force, F ∈ [−D, 0). A
    // free-rolling wheel then wants 900·(ω* − ω) + 0.3·F, less than the 900·(ω* − ω) − 1 it
    // is given: trimmed, by at most 0.3·D per wheel.
    const sT = 0.8 * mf.mfLong.peakSlip;
    const spin = I_DT * ((sT * V) / R);
    const have = spin - 1;
    const w: Wheel = { v: V, om: ROLL, w: 4000 };
    const { s, x } = setUp(mf, 2 * have, { 2: w, 3: w });
    x.mfTyre = true;
    x.sigma = 0.3;
    s.relaxedSlipRatio[2] = s.relaxedSlipRatio[3] = -mf.mfLong.peakSlip / 2;
    stageTcs(s, mf, x);
    expect(x.wheelTorque).toBeLessThan(2 * have);
    expect(x.wheelTorque).toBeGreaterThanOrEqual(2 * (spin - R * 4000));
    expect(x.driveNm[2]).toBe(x.driveNm[3]);
    expect([...x.brakeNm]).toEqual([0, 0, 0, 0]);
  });
});

describe('stageTcs: no drive torque with the throttle on', () => {
  it('a wheel over its target with no torque to take: nothing trimmed, activity 0 (not 0/0)', () => {
    // RL at ω = 50 wants 900·(72 − 50) + 960 < 0… with T = 0 its want would be 0 of the 0 it
    // has, a trim of 0 out of |T| = 0: the stage must return before it divides by |T|.
    const { s, x } = setUp(open, 0, { 2: { v: V, om: 50, w: 4000 } });
    stageTcs(s, open, x);
    expect(x.wheelTorque).toBe(0);
    expect([...x.driveNm]).toEqual([0, 0, 0, 0]);
    expect([...x.brakeNm]).toEqual([0, 0, 0, 0]);
    expect(s.tcsActive).toBe(0);
  });
});

describe('stageTcs: a wheel exactly at its want is not spinning', () => {
  // Round binary numbers so that the want is exact: r = 0.25 m, wheel mass 32 kg (I_w = 1),
  // dt = 1/1024 s (I_w/dt = 1024), μ = 1, C_t = 8 (σ_p = 1/8), f = 0.5 (σ* = 1/16). At v = 16
  // m/s, ω* = (16 + 1)/0.25 = 68 and F_x(σ*) = 4096·(8/16) = 2048 N at W = 4096 N, r·F_x = 512.
  // FL spins at ω* with a brake of (T·0.1 − 512): its want 512 + τ_b is its drive T·0.1 to the
  // bit. Counting it as spinning would start a trim T′ = max τ_want/share where none is due, and
  // T·share/share is not always T (shares 0.1 and 0.4): the drive must stay as it was.
  let awd: CarConfig;
  beforeAll(() => {
    awd = car('corvette', {
      wheels: { radiusM: 0.25, massKg: 32 },
      tyres: { frictionCoefficient: 1, tractionStiffness: 8 },
      aids: { tcs: true, tcsSlipFactor: 0.5 },
      model: { frictionCircle: false },
      drivetrain: { layout: 'awd', frontTorqueShare: 0.2, differential: 'open' },
    });
  });

  it('on 5120…10 240 N·m the drive is left as it was, bit for bit', () => {
    expect(awd.wheelInertiaKgM2).toBe(1);
    expect([...awd.driveShare]).toEqual([0.1, 0.1, 0.4, 0.4]);
    const moved: number[] = [];
    // Totals at which a trim to max T·s/s would have moved the drive (the test's own check
    // that it reaches the case, from the shares alone).
    let reach = 0;
    for (let total = 5120; total <= 10240; total += 7) {
      const have = total * 0.1;
      const rolling16: Wheel = { v: 16, om: 64, w: 4096 };
      const { s, x } = setUp(awd, total, {
        0: { v: 16, om: 68, w: 4096, b: have - 512 },
        1: rolling16,
        2: rolling16,
        3: rolling16,
      });
      x.dt = 1 / 1024;
      // The brake makes the want exact: 512 + (have − 512) = have (Sterbenz, have ∈ [512, 1024]).
      expect(512 + (have - 512)).toBe(have);
      if (Math.max((total * 0.1) / 0.1, (total * 0.4) / 0.4) < total) reach++;
      stageTcs(s, awd, x);
      let same = x.wheelTorque === total && s.tcsActive === 0;
      for (let k = 0; k < 4; k++) same &&= x.driveNm[k] === total * awd.driveShare[k]!;
      same &&= x.brakeNm[0] === have - 512 && x.brakeNm[1] === 0 && x.brakeNm[2] === 0;
      if (!same) moved.push(total);
    }
    expect(reach).toBeGreaterThan(10);
    expect(moved).toEqual([]);
  });
});
