/**
 * packages/car-physics-engine/src/physics/step.ts, the step's orchestration of its stages
 * (issue 26, mutation testing; see docs/tests.md#mutation-testing), against invariants and
 * closed forms, never against digests:
 *  - a car at rest with nothing pressed stays at rest;
 *  - on the lecture's basic model (preset lecture-basic: constant drive force, rolling wheels,
 *    kinematic turning) a coasting car loses dt·(C_d·v² + C_rr·v)/m a step (explicit forward
 *    speed, x advancing by the new speed), a driven one gains dt·throttle·F/m on top, and a
 *    steered one yaws at r = v·sin δ / L, δ = steer·δ_max;
 *  - the controls are clamped (a value past a bound gives the bound's state, bit for bit; NaN
 *    gives 0), the gear request applies at the end and a gear past the box is cut to it;
 *  - a yawing body turns its velocity by r·dt in the body frame (on ice, the tyres nearly off);
 *  - each model switch gives its own branch: kinematic keeps v_lat at 0, the blend turns at
 *    the kinematic rate at 1 m/s where the dynamic model does not, the Magic Formula tyre's
 *    relaxation only with a relaxation length, the aids only on slipping wheels, a locked
 *    differential ties its wheels, a locked centre ties the axles only on all-wheel drive, an
 *    engine with inertia revs on its own in neutral only when it drives slipping wheels.
 * Cars are built inside the tests (Stryker's static mutants, stryker-js #6144).
 */
import { describe, expect, it, vi } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  snapshotScalar,
  writeSnapshot,
} from '../../packages/car-physics-engine/src/physics/snapshot';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState, Controls } from '../../packages/car-physics-engine/src/physics/state';
import { lastStepContext, step } from '../../packages/car-physics-engine/src/physics/step';
import { car, controls, segmentedEngine, start } from './helpers';

const DT = 0.001;

function run(s: CarState, cfg: CarConfig, c: Partial<Controls>, n: number, dt = DT): CarState {
  const cc = controls(c);
  for (let i = 0; i < n; i++) step(s, cc, cfg, dt);
  return s;
}

/** Two cars from the same start, one step each under `a` and `b`: the same state, bit for bit? */
function sameStep(cfg: CarConfig, a: Partial<Controls>, b: Partial<Controls>, speed = 20): void {
  const sa = run(start(cfg, { speedMps: speed, gear: 2 }), cfg, a, 3);
  const sb = run(start(cfg, { speedMps: speed, gear: 2 }), cfg, b, 3);
  expect([...writeSnapshot(sa)]).toEqual([...writeSnapshot(sb)]);
}

describe('a car at rest', () => {
  it('stays at rest with nothing pressed (the default car and the lecture basic one)', () => {
    for (const preset of ['corvette', 'lecture-basic']) {
      const cfg = car(preset);
      const s = run(start(cfg), cfg, {}, 200);
      for (const v of [s.vLongMps, s.vLatMps, s.yawRateRadps, s.xM, s.yM, s.headingRad])
        expect(Math.abs(v), preset).toBeLessThan(1e-12);
      for (const w of s.wheelOmegaRadps) expect(Math.abs(w), preset).toBeLessThan(1e-12);
      expect(s.timeS).toBeCloseTo(0.2, 12);
    }
  });
});

describe('the lecture basic model by hand', () => {
  it('coasting loses dt·(C_d·v² + C_rr·v)/m a step; x advances by the new speed', () => {
    const cfg = car('lecture-basic');
    const { massKg: m } = cfg.params.chassis;
    const { dragCoefficient: cd, rollingResistance: crr } = cfg.params.aero;
    const s = start(cfg, { speedMps: 20 });
    let v = 20;
    let x = 0;
    for (let i = 0; i < 5; i++) {
      const vBefore = v;
      v += (DT * -(cd * v * v + crr * v)) / m;
      x += v * DT;
      step(s, controls(), cfg, DT);
      expect(s.vLongMps).toBeCloseTo(v, 12);
      expect(s.xM).toBeCloseTo(x, 12);
      expect(s.dragForceN).toBeCloseTo(-cd * vBefore * vBefore, 9);
      expect(s.rollingForceN).toBeCloseTo(-crr * vBefore, 9);
    }
    expect(s.yM).toBe(0);
    expect(s.headingRad).toBe(0);
    expect(s.vLatMps).toBe(0);
    expect(s.timeS).toBeCloseTo(5 * DT, 15);
    expect(s.driveForceN).toBe(0);
  });

  it('the drive force is throttle·F, clamped to 0…1, and adds dt·throttle·F/m', () => {
    const cfg = car('lecture-basic');
    const f = cfg.params.engine.constantForceN;
    const m = cfg.params.chassis.massKg;
    const { dragCoefficient: cd, rollingResistance: crr } = cfg.params.aero;
    for (const [t, applied] of [
      [0.5, 0.5],
      [1, 1],
      [2, 1],
      [-1, 0],
      [Number.NaN, 0],
    ] as const) {
      const s = start(cfg, { speedMps: 20 });
      step(s, controls({ throttle: t }), cfg, DT);
      expect(s.throttle, String(t)).toBe(applied);
      expect(s.driveForceN, String(t)).toBeCloseTo(applied * f, 9);
      expect(s.vLongMps, String(t)).toBeCloseTo(
        20 + (DT * (applied * f - cd * 400 - crr * 20)) / m,
        12,
      );
    }
  });

  it('steering turns at r = v·sin δ / L, δ = steer·δ_max clamped to ±δ_max', () => {
    const cfg = car('lecture-basic');
    const max = cfg.params.steering.maxAngleRad;
    const s = start(cfg, { speedMps: 20 });
    for (const [steer, applied] of [
      [0.5, 0.5],
      [0.5, 0.5],
      [0.2, 0.2],
      [-1, -1],
      [-3, -1],
      [1, 1],
      [2, 1],
      [0, 0],
      [Number.NaN, 0],
      [0.3, 0.3],
    ] as const) {
      step(s, controls({ steer }), cfg, DT);
      expect(s.steerAngleRad, String(steer)).toBe(applied * max);
      expect(s.yawRateRadps, String(steer)).toBeCloseTo(
        (s.vLongMps * Math.sin(applied * max)) / cfg.wheelbaseM,
        12,
      );
      expect(s.vLatMps).toBe(0);
    }
  });

  it('a control past its bound gives the bound, NaN gives 0 (brake and handbrake reported)', () => {
    const cfg = car('corvette');
    for (const [b, applied] of [
      [0.3, 0.3],
      [2, 1],
      [-1, 0],
      [Number.NaN, 0],
    ] as const) {
      const s = run(start(cfg, { speedMps: 20, gear: 2 }), cfg, { brake: b, handbrake: b }, 1);
      expect(s.brake, String(b)).toBe(applied);
      expect(s.handbrake, String(b)).toBe(applied);
    }
    sameStep(cfg, { throttle: 3 }, { throttle: 1 });
    sameStep(cfg, { throttle: -2 }, { throttle: 0 });
    sameStep(cfg, { throttle: Number.NaN }, { throttle: 0 });
    sameStep(cfg, { brake: 3 }, { brake: 1 });
    sameStep(cfg, { brake: -2 }, { brake: 0 });
    sameStep(cfg, { brake: Number.NaN }, { brake: 0 });
    sameStep(cfg, { handbrake: 3 }, { handbrake: 1 });
    sameStep(cfg, { handbrake: -2 }, { handbrake: 0 });
    sameStep(cfg, { handbrake: Number.NaN }, { handbrake: 0 });
    sameStep(cfg, { steer: 3 }, { steer: 1 });
    sameStep(cfg, { steer: -3 }, { steer: -1 });
    sameStep(cfg, { steer: Number.NaN }, { steer: 0 });
  });

  it('a brake, a throttle, a handbrake and a steer inside their ranges do act', () => {
    const cfg = car('corvette');
    const ref = run(start(cfg, { speedMps: 20, gear: 2 }), cfg, {}, 3);
    for (const c of [{ brake: 0.5 }, { handbrake: 0.5 }, { throttle: 0.5 }, { steer: 0.5 }]) {
      const s = run(start(cfg, { speedMps: 20, gear: 2 }), cfg, c, 3);
      expect([...writeSnapshot(s)], JSON.stringify(c)).not.toEqual([...writeSnapshot(ref)]);
    }
  });
});

describe('the gear', () => {
  const manual = (): CarConfig => car('corvette', { gearbox: { autoShift: false } });

  it('a request applies at the end of the step; none (absent or NO_GEAR_REQUEST) keeps the gear', () => {
    const cfg = manual();
    expect(run(start(cfg, { speedMps: 10, gear: 1 }), cfg, { gearRequest: 3 }, 1).gear).toBe(3);
    expect(run(start(cfg, { speedMps: 10, gear: 1 }), cfg, {}, 1).gear).toBe(1);
    const none = start(cfg, { speedMps: 10, gear: 1 });
    step(none, { throttle: 0, brake: 0, steer: 0, handbrake: 0 }, cfg, DT);
    expect(none.gear).toBe(1);
    expect(run(start(cfg, { speedMps: 10, gear: 1 }), cfg, { gearRequest: -1000 }, 1).gear).toBe(1);
  });

  it('a gear past the box is cut to its top gear', () => {
    const cfg = manual();
    const s = start(cfg, { speedMps: 10, gear: 2 });
    s.gear = 9;
    step(s, controls(), cfg, DT);
    expect(s.gear).toBe(6);
    const top = start(cfg, { speedMps: 10, gear: 6 });
    step(top, controls(), cfg, DT);
    expect(top.gear).toBe(6);
  });
});

describe('the rotating body frame', () => {
  it('on ice a yawing car sees its velocity turn by r·dt: v_lat = −v·sin(r·dt)', () => {
    const cfg = car('corvette', {
      model: { lateral: 'dynamic', drag: false, rollingResistance: false },
    });
    const s = start(cfg, { speedMps: 10, gear: 0 });
    s.yawRateRadps = 1;
    s.wheelGrip.fill(0.001);
    step(s, controls(), cfg, 0.01);
    expect(Math.abs(s.vLatMps + 10 * Math.sin(0.01))).toBeLessThan(1e-4);
    expect(Math.hypot(s.vLongMps, s.vLatMps)).toBeCloseTo(10, 3);
    expect(s.yawRateRadps).toBeCloseTo(1, 3);
  });

  it('a sideways velocity turns too: (v_long, v_lat) by −r·dt, exactly as a rotation', () => {
    const cfg = car('corvette', {
      model: { lateral: 'dynamic', drag: false, rollingResistance: false },
    });
    const s = start(cfg, { speedMps: 10, gear: 0 });
    s.vLatMps = 3;
    s.yawRateRadps = 3;
    s.wheelGrip.fill(0.001);
    step(s, controls(), cfg, 0.01);
    const th = 0.03;
    expect(Math.abs(s.vLongMps - (10 * Math.cos(th) + 3 * Math.sin(th)))).toBeLessThan(5e-4);
    expect(Math.abs(s.vLatMps - (-10 * Math.sin(th) + 3 * Math.cos(th)))).toBeLessThan(5e-4);
  });

  it('the kinematic model does not turn the velocity: a yawing coasting car keeps the coasting closed form', () => {
    const cfg = car('lecture-basic');
    const m = cfg.params.chassis.massKg;
    const { dragCoefficient: cd, rollingResistance: crr } = cfg.params.aero;
    const s = start(cfg, { speedMps: 10 });
    s.yawRateRadps = 1;
    step(s, controls(), cfg, 0.01);
    expect(s.vLongMps).toBeCloseTo(10 + (0.01 * -(cd * 100 + crr * 10)) / m, 12);
    expect(s.vLatMps).toBe(0);
  });

  it('the kinematic model keeps v_lat at 0 even with a yaw rate; the dynamic one does not', () => {
    const kin = car('lecture-basic');
    const s = start(kin, { speedMps: 10 });
    s.yawRateRadps = 1;
    step(s, controls(), kin, 0.01);
    expect(s.vLatMps).toBe(0);
    const dyn = car('corvette', { model: { lateral: 'dynamic' } });
    const d = run(start(dyn, { speedMps: 20, gear: 3 }), dyn, { steer: 0.5 }, 100);
    expect(Math.abs(d.vLatMps)).toBeGreaterThan(0.01);
  });
});

describe('the model switches', () => {
  it('the blend turns at the kinematic rate at 1 m/s; the dynamic model does not', () => {
    const yaw = (lateral: 'blend' | 'dynamic') => {
      const cfg = car('corvette', { model: { lateral } });
      const s = run(start(cfg, { speedMps: 1, gear: 0 }), cfg, { steer: 0.5 }, 2000);
      const kinematic =
        (s.vLongMps * Math.sin(0.5 * cfg.params.steering.maxAngleRad)) / cfg.wheelbaseM;
      return s.yawRateRadps / kinematic;
    };
    expect(Math.abs(yaw('blend') - 1)).toBeLessThan(0.005);
    expect(Math.abs(yaw('dynamic') - 1)).toBeGreaterThan(0.02);
  });

  it("the Magic Formula tyre's relaxation acts only with a relaxation length, the lecture tyre's never", () => {
    const relaxed = (tyre: 'magicFormula' | 'lecture', relaxationLengthM: number) => {
      const cfg = car('corvette', { model: { tyre }, tyres: { relaxationLengthM } });
      const s = run(start(cfg, { speedMps: 10, gear: 1 }), cfg, { throttle: 1, steer: 0.3 }, 50);
      return [...s.relaxedSlipRatio, ...s.relaxedSlipTan].map(Math.abs);
    };
    expect(Math.max(...relaxed('magicFormula', 0.3))).toBeGreaterThan(0.01);
    expect(Math.abs(relaxed('magicFormula', 0.3)[4]!)).toBeGreaterThan(0.01);
    expect(relaxed('magicFormula', 0)).toEqual([0, 0, 0, 0, 0, 0]);
    expect(relaxed('lecture', 0.3)).toEqual([0, 0, 0, 0, 0, 0]);
  });

  it('each aid acts on its own, and only on slipping wheels', () => {
    const most = (
      aids: NonNullable<ParamPatch['aids']>,
      wheels: 'slip' | 'rolling',
      c: Partial<Controls>,
      v: number,
      gear: number,
      mu: number,
    ) => {
      const cfg = car('corvette', { aids, model: { wheels }, tyres: { frictionCoefficient: mu } });
      const s = start(cfg, { speedMps: v, gear });
      const m = [0, 0, 0];
      for (let i = 0; i < 300; i++) {
        step(s, controls(c), cfg, DT);
        m[0] = Math.max(m[0]!, s.absActive);
        m[1] = Math.max(m[1]!, s.tcsActive);
        m[2] = Math.max(m[2]!, s.escActive);
      }
      return m;
    };
    const abs = most({ abs: true }, 'slip', { brake: 1 }, 20, 3, 0.3);
    expect(abs[0]).toBeGreaterThan(0.1);
    expect([abs[1], abs[2]]).toEqual([0, 0]);
    expect(most({ abs: true }, 'rolling', { brake: 1 }, 20, 3, 0.3)).toEqual([0, 0, 0]);
    const tcs = most({ tcs: true }, 'slip', { throttle: 1 }, 1, 1, 0.3);
    expect(tcs[1]).toBeGreaterThan(0.1);
    expect([tcs[0], tcs[2]]).toEqual([0, 0]);
    expect(most({ tcs: true }, 'rolling', { throttle: 1 }, 1, 1, 0.3)).toEqual([0, 0, 0]);
    const esc = most({ esc: true }, 'slip', { steer: 1 }, 30, 4, 1);
    expect(esc[2]).toBeGreaterThan(0.1);
    expect([esc[0], esc[1]]).toEqual([0, 0]);
    expect(most({ esc: true }, 'rolling', { steer: 1 }, 30, 4, 1)).toEqual([0, 0, 0]);
  });

  it('a locked differential turns its two wheels alike; an open one lets them differ', () => {
    const rears = (differential: 'open' | 'locked') => {
      const cfg = car('corvette', { drivetrain: { differential } });
      const s = run(start(cfg, { speedMps: 10, gear: 1 }), cfg, { throttle: 0.5, steer: 0.5 }, 500);
      return [s.wheelOmegaRadps[2]!, s.wheelOmegaRadps[3]!] as const;
    };
    const [l, r] = rears('locked');
    expect(l).toBeCloseTo(r, 9);
    const [ol, or] = rears('open');
    expect(Math.abs(ol - or)).toBeGreaterThan(0.5);
  });

  it('a locked centre ties the axles on all-wheel drive and does nothing on rear-wheel drive', () => {
    const drive = (layout: 'awd' | 'rwd', centreDifferential: 'open' | 'locked') => {
      const cfg = car('corvette', {
        drivetrain: { layout, centreDifferential, frontTorqueShare: 0.2 },
      });
      return run(start(cfg, { speedMps: 5, gear: 1 }), cfg, { throttle: 1 }, 300);
    };
    const axles = (s: CarState) => {
      const w = s.wheelOmegaRadps;
      return [(w[0]! + w[1]!) / 2, (w[2]! + w[3]!) / 2] as const;
    };
    const [lf, lr] = axles(drive('awd', 'locked'));
    expect(lf).toBeCloseTo(lr, 9);
    const [of, or] = axles(drive('awd', 'open'));
    expect(Math.abs(of - or)).toBeGreaterThan(0.1);
    expect([...writeSnapshot(drive('rwd', 'locked'))]).toEqual([
      ...writeSnapshot(drive('rwd', 'open')),
    ]);
  });

  it("without a spinning engine the drive is the lecture's τ(rpm)·x_g·x_d·η at the wheels' rpm", () => {
    // The segmented test engine (helpers.ts): 400 N·m at 3000 rpm falling to 350 at 5000. At
    // 20 m/s in second gear (1.78 · 3.42) the wheels impose 20/0.34·6.0876·60/2π ≈ 3420 rpm.
    const rpm = (20 / 0.34) * 1.78 * 3.42 * (60 / (2 * Math.PI));
    const torque = 400 - (50 * (rpm - 3000)) / 2000;
    const force = (torque * 1.78 * 3.42 * 0.7) / 0.34;
    for (const [wheels, inertia] of [
      ['slip', 0],
      ['rolling', 0.2],
      ['rolling', 0],
    ] as const) {
      const cfg = car('corvette', { engine: segmentedEngine(inertia), model: { wheels } });
      const s = run(start(cfg, { speedMps: 20, gear: 2 }), cfg, { throttle: 1 }, 1);
      expect(s.driveForceN, `${wheels} ${inertia}`).toBeCloseTo(force, 6);
    }
    // From rest in first gear (2.66 · 3.42) the engine is held at idle, 1000 rpm: 300 N·m.
    const still = car('corvette', { engine: segmentedEngine(0) });
    const r = run(start(still, { gear: 1 }), still, { throttle: 1 }, 1);
    expect(r.driveForceN).toBeCloseTo((300 * 2.66 * 3.42 * 0.7) / 0.34, 6);
    // Rolling wheels have no clutch even with an engine with inertia: the drive goes on
    // through the automatic's upshift (at 5500 rpm, about 21.5 m/s in first gear).
    const rolling = car('corvette', { engine: { inertiaKgM2: 0.2 }, model: { wheels: 'rolling' } });
    const t = start(rolling, { speedMps: 21, gear: 1 });
    let least = Infinity;
    for (let i = 0; i < 300; i++) {
      step(t, controls({ throttle: 1 }), rolling, DT);
      least = Math.min(least, t.driveForceN);
    }
    expect(t.gear).toBe(2);
    expect(least).toBeGreaterThan(1000);
    const cf = car('corvette', { engine: { inertiaKgM2: 0.2 }, model: { drive: 'constantForce' } });
    const s = run(start(cf, { speedMps: 20, gear: 2 }), cf, { throttle: 0.5 }, 1);
    expect(s.driveForceN).toBeCloseTo(0.5 * cf.params.engine.constantForceN, 9);
  });

  it('an engine with inertia revs on its own in neutral, only driving slipping wheels', () => {
    const rpm = (patch: ParamPatch) => {
      const cfg = car('corvette', patch);
      return run(start(cfg, { gear: 0 }), cfg, { throttle: 1 }, 100).engineRpm;
    };
    expect(rpm({ engine: { inertiaKgM2: 0.2 } })).toBeGreaterThan(2000);
    expect(rpm({ engine: { inertiaKgM2: 0 } })).toBeCloseTo(1000, 9);
    expect(rpm({ engine: { inertiaKgM2: 0.2 }, model: { drive: 'constantForce' } })).toBeCloseTo(
      1000,
      9,
    );
    expect(rpm({ engine: { inertiaKgM2: 0.2 }, model: { wheels: 'rolling' } })).toBeCloseTo(
      1000,
      9,
    );
  });
});

describe('the working record and the outputs', () => {
  it('lastStepContext is the record the last step wrote: its dt and controls', () => {
    const cfg = car('lecture-basic');
    const s = start(cfg, { speedMps: 20 });
    step(s, controls({ throttle: 0.25, brake: 0.5, handbrake: 0.75, steer: 0.5 }), cfg, 0.002);
    const x = lastStepContext();
    expect(x).toBe(lastStepContext());
    expect(x.dt).toBe(0.002);
    expect(x.throttle).toBe(0.25);
    expect(x.brake).toBe(0.5);
    expect(x.handbrake).toBe(0.75);
    expect(x.delta).toBe(0.5 * cfg.params.steering.maxAngleRad);
    expect(x.cosD).toBeCloseTo(Math.cos(x.delta), 12);
    expect(x.sinD).toBeCloseTo(Math.sin(x.delta), 12);
    expect(x.dynamic).toBe(false);
    expect(x.mfTyre).toBe(false);
    expect(x.gearRequest).toBe(-1000);
    step(s, controls({ gearRequest: 2 }), cfg, 0.001);
    expect(lastStepContext().gearRequest).toBe(2);
  });

  it("the tyres' forces of the step are the state's, its drive force the wheels' torque over r", () => {
    const cfg = car('corvette');
    const s = run(start(cfg, { speedMps: 10, gear: 1 }), cfg, { throttle: 1, steer: 0.3 }, 20);
    const x = lastStepContext();
    expect([...s.tyreForceLongN]).toEqual([...x.forceLong]);
    expect([...s.tyreForceLatN]).toEqual([...x.forceLat]);
    expect([...s.brakeTorqueNm]).toEqual([...x.brakeNm]);
    expect([...s.driveTorqueNm]).toEqual([...x.driveNm]);
    expect(s.driveForceN).toBeCloseTo(x.wheelTorque / cfg.params.wheels.radiusM, 9);
    expect(Math.abs(s.tyreForceLatN[0]!)).toBeGreaterThan(1);
    expect(snapshotScalar(writeSnapshot(s), 'driveForceN')).toBe(s.driveForceN);
  });

  it("the step's range: 1 ms by default, 0.1 ms to 1/30 s (the module loaded afresh)", async () => {
    vi.resetModules();
    const m = await import('../../packages/car-physics-engine/src/physics/step');
    expect(m.DEFAULT_DT_S).toBe(0.001);
    expect(m.MIN_DT_S).toBe(0.0001);
    expect(m.MAX_DT_S).toBe(1 / 30);
  });
});
