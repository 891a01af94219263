/**
 * Closed forms that no other physics test checks, each chosen so that a bug a mutation run
 * found fails it: left/right load transfer in a steady corner, the slip angles and yaw rate
 * of a reversing car, the friction circle while braking or driving in a corner, the brake
 * bias at the tyres, and the torque curve's interpolation and flat ends.
 *
 * The expectations are derived here from the equations of the README, not read back from the
 * model. Every tolerance is justified next to it, against the value the named bug would give.
 * All of them use the default (lecture) tyre, whose closed forms these are.
 */
import { describe, expect, it } from 'vitest';
import {
  RADPS_TO_RPM,
  curveTorqueNm,
  engineTorqueNm,
} from '../../packages/car-physics-engine/src/physics/engine';
import type { Controls, InitialState } from '../../packages/car-physics-engine/src/physics/state';
import { G, car, controls, drive, held, start } from './helpers';

const DYNAMIC = { model: { lateral: 'dynamic' as const } };

describe('lateral load transfer in a steady corner', () => {
  // Roll moment per axle: (W_right − W_left)·t/2 = m_axle·a_lat·h, so
  //   W_right − W_left = 2·W_axle·a_lat·h/(g·t),
  // with a_lat = v_long·r in a steady turn (a_lat > 0 to the left: a left turn loads the right).
  // At 20 m/s and steer 0.05 (a_lat ≈ 4.33 m/s²) each front wheel moves 1054 N. The measured
  // relative error is ~1e-7 (a_lat is constant to 1e-15 m/s², so the loads' one-step lag is
  // invisible); the tolerance is 1e-4. Dividing by the wheelbase instead of the track scales
  // the transfer by t/L = 0.59 (625 N per front wheel), an error of 41 %.
  for (const steer of [0.05, -0.05]) {
    it(`moves W_axle·a_lat·h/(g·t) to the outer wheels of each axle (steer ${steer})`, () => {
      const cfg = car('corvette', DYNAMIC);
      const { cgHeightM: h, trackWidthM: t } = cfg.params.chassis;
      const v = 20;
      const s = held(start(cfg, { speedMps: v, gear: 0 }), v);
      drive(s, cfg, controls({ steer }), 5);
      const before = s.accelLatMps2;
      drive(s, cfg, controls({ steer }), 0.5);
      // Steady: the lateral acceleration has stopped changing.
      expect(Math.abs(s.accelLatMps2 - before)).toBeLessThan(1e-6);
      const aLat = s.vLongMps * s.yawRateRadps;
      expect(Math.abs(aLat)).toBeGreaterThan(4);
      expect(Math.abs(aLat)).toBeLessThan(4.6);
      expect(Math.sign(aLat)).toBe(Math.sign(steer));
      const w = s.wheelLoadN;
      const axles: [number, number][] = [
        [w[0]!, w[1]!],
        [w[2]!, w[3]!],
      ];
      for (const [left, right] of axles) {
        const expected = (2 * (left + right) * aLat * h) / (G * t);
        expect(Math.abs((right - left) / expected - 1)).toBeLessThan(1e-4);
        // A left turn (a_lat > 0) loads the right wheels.
        expect(Math.sign(right - left)).toBe(Math.sign(steer));
      }
      // Per front wheel, about 1054 N (the wheelbase bug gives 625 N).
      expect(Math.abs(w[1]! - w[0]!) / 2).toBeGreaterThan(1000);
    });
  }
});

describe('reversing in the dynamic model', () => {
  // Linear bicycle model with slip angles taken against |v_long| (README: atan2(…, |v_long|)):
  // steady state, α_f − α_r = (−v·δ + L·r)/|v| and the axles carry m·(c/L)·v·r and m·(b/L)·v·r,
  // so r = v·δ/(L + K·v·|v|), K = (m/L)·(c/C_f − b/C_r), C_f = C_af·W_f, C_r = C_ar·W_r (N/rad).
  // Forwards this is the familiar v·δ/(L + K·v²); backwards K·v·|v| < 0: the understeering car
  // oversteers in reverse (its steered axle trails), and r is 1.3 % above the kinematic v·δ/L.
  // And α_r = −F_r/C_r = −a_lat/(C_ar·g) with a_lat = v·r.
  //
  // Measured while coasting in neutral from −10 m/s: r within 0.21 % of the closed form, α_r
  // within 0.33 %. What is left is the deceleration (≈ 0.1 m/s²) moving 30 N off the front axle:
  // 0.4 % of each axle's stiffness, but 11 % of the small difference c/C_f − b/C_r, so 0.12 % in
  // r, plus small-angle terms (δ = 0.03 rad). Tolerances: 0.5 % on r, which excludes the
  // neutral-steer v·δ/L (1.2 % off) and the forward formula with K·v² (2.2 % off); 1 % on α_r.
  // The bug of atan2(…, v_long) instead of |v_long| puts |α_r| near 1.66 rad, against the
  // 0.004 rad here: the bound is 0.01 rad at every step, from the first (and |α_f| ≤ |δ|).
  for (const steer of [0.05, -0.05]) {
    it(`keeps the slip angles small and yaws at v·δ/(L + K·v·|v|) (steer ${steer})`, () => {
      const cfg = car('corvette', DYNAMIC);
      const { massKg: m, cgToFrontAxleM: b, cgToRearAxleM: c } = cfg.params.chassis;
      const { corneringStiffnessFront: caf, corneringStiffnessRear: car_ } = cfg.params.tyres;
      const L = b + c;
      const cf = (caf * m * G * c) / L;
      const cr = (car_ * m * G * b) / L;
      const k = (m / L) * (c / cf - b / cr);
      const delta = steer * cfg.params.steering.maxAngleRad;
      const s = start(cfg, { speedMps: -10, gear: 0 });
      let maxRear = 0;
      let maxFront = 0;
      let worstR = 0;
      let worstAlpha = 0;
      let samples = 0;
      drive(s, cfg, controls({ steer }), 6, 0.001, (st) => {
        maxRear = Math.max(maxRear, Math.abs(st.slipAngleRearRad));
        maxFront = Math.max(maxFront, Math.abs(st.slipAngleFrontRad));
        // Settled after 1 s (the yaw and side-slip modes decay in ~0.1 s); sampled every 0.25 s.
        const n = Math.round(st.timeS * 1000);
        if (n < 1000 || n % 250 !== 0) return;
        samples++;
        const v = st.vLongMps;
        const r = (v * delta) / (L + k * v * Math.abs(v));
        // A reversing car yaws the other way from a forward one with the same steer.
        expect(Math.sign(st.yawRateRadps)).toBe(-Math.sign(steer));
        worstR = Math.max(worstR, Math.abs(st.yawRateRadps / r - 1));
        const alphaR = -(v * st.yawRateRadps) / (car_ * G);
        worstAlpha = Math.max(worstAlpha, Math.abs(st.slipAngleRearRad / alphaR - 1));
      });
      expect(samples).toBe(21);
      expect(s.vLongMps).toBeLessThan(-9);
      expect(maxRear).toBeLessThan(0.01);
      // The front's largest is the first step's: the wheels turned by δ on a car going straight.
      expect(maxFront).toBeLessThan(Math.abs(delta) * 1.01);
      expect(worstR).toBeLessThan(5e-3);
      expect(worstAlpha).toBeLessThan(1e-2);
    });
  }
});

describe('friction circle while braking or driving in a corner', () => {
  // Every tyre, every step: √(F_x² + F_y²) ≤ μ·W (the reported forces are the end-of-step
  // ones). Measured maxima: 0.99949 (braking) and 0.99988 (power-on) of μ·W at 1 ms, 0.9920 and
  // 0.9977 at 1/60 s; the bound allows 1e-6. So that it cannot pass vacuously, many steps have
  // a wheel with both components above 0.3·μ·W, and the tyres' demands s_x = C_t·σ/μ and
  // s_y = C_a·α/μ at those steps are both beyond 1: clamping each component on its own (the
  // bug) would give μ·W·√(min(1,|s_x|)² + min(1,|s_y|)²) = 1.41·μ·W there.
  const cases: [string, Partial<InitialState>, [Partial<Controls>, number][]][] = [
    [
      'full brake from a steady 20 m/s corner',
      { speedMps: 20, gear: 0 },
      [
        [{ steer: 0.1 }, 2],
        [{ steer: 0.1, brake: 1 }, 3],
      ],
    ],
    [
      'full throttle in a corner (power-on, rear wheels spinning)',
      { speedMps: 15, gear: 2 },
      [
        [{ steer: 0.1 }, 2],
        [{ steer: 0.1, throttle: 1 }, 2],
      ],
    ],
  ];
  for (const [name, init, phases] of cases) {
    for (const dt of [0.001, 1 / 60]) {
      it(`keeps every tyre inside μ·W: ${name}, dt = ${dt.toFixed(4)} s`, () => {
        const cfg = car('corvette', {
          model: { lateral: 'dynamic', frictionCircle: true },
          gearbox: { autoShift: false },
        });
        const { frictionCoefficient: mu, tractionStiffness: ct } = cfg.params.tyres;
        const ca = [
          cfg.params.tyres.corneringStiffnessFront,
          cfg.params.tyres.corneringStiffnessFront,
          cfg.params.tyres.corneringStiffnessRear,
          cfg.params.tyres.corneringStiffnessRear,
        ];
        const s = start(cfg, init);
        let worst = 0;
        let bothLarge = 0;
        let separate = 0;
        for (const [c, seconds] of phases) {
          drive(s, cfg, controls(c), seconds, dt, (st) => {
            let both = false;
            for (let k = 0; k < 4; k++) {
              const fx = st.tyreForceLongN[k]!;
              const fy = st.tyreForceLatN[k]!;
              const lim = mu * st.wheelLoadN[k]!;
              worst = Math.max(worst, Math.hypot(fx, fy) / lim);
              if (Math.abs(fx) > 0.3 * lim && Math.abs(fy) > 0.3 * lim) both = true;
              const alpha = k < 2 ? st.slipAngleFrontRad : st.slipAngleRearRad;
              const sx = Math.min(1, Math.abs((ct * st.slipRatio[k]!) / mu));
              const sy = Math.min(1, Math.abs((ca[k]! * alpha) / mu));
              separate = Math.max(separate, Math.hypot(sx, sy));
            }
            if (both) bothLarge++;
          });
        }
        expect(worst).toBeLessThanOrEqual(1 + 1e-6);
        expect(bothLarge).toBeGreaterThan(20);
        expect(separate).toBeGreaterThan(1.3);
      });
    }
  }
});

describe('brake bias at the tyres', () => {
  // A gentle stop in neutral, brake 0.2 (1000 N·m in all; the tyres stay well inside their
  // grip). Each wheel: I_w·dω/dt = −F_x·r − τ_b with dω/dt = a/r while it rolls, so per axle
  //   F_front = −b·T/r − 2·I_w·a/r²,  F_rear = −(1 − b)·T/r − 2·I_w·a/r²,
  // and the car: (m + 4·I_w/r²)·a = −T/r − C_d·v² − C_rr·v. The wheels' inertia is not a small
  // correction here (2·I_w·|a|/r² ≈ 150 N an axle, against 880–2060 N): the bare force ratio is
  // 11–12 % off b/(1 − b) at biases 0.3 and 0.7. With it, measured: each axle within 0.1 %, the
  // corrected ratio within 0.04 % (what is left is the slip ratio's ~1 %, by which ω̇ differs
  // from a/r, on the 9 % inertia term). Tolerances 0.3 % and 0.2 %; a swapped bias is off by a
  // factor (b/(1 − b))² in the ratio, an even split whatever the bias by 30 % or more on an axle.
  // The axle loads under braking follow W_f = (c/L)·W − (h/L)·m·a (the braking counterpart of
  // the launch in longitudinal.test.ts): measured 1.3e-6 relative, tolerance 1e-4.
  for (const bias of [0.3, 0.5, 0.7]) {
    it(`splits the brake force b/(1 − b) between the axles (front bias ${bias})`, () => {
      const cfg = car('corvette', { ...DYNAMIC, brakes: { frontBias: bias } });
      const { massKg: m, cgToFrontAxleM: b, cgToRearAxleM: c, cgHeightM: h } = cfg.params.chassis;
      const L = b + c;
      const r = cfg.params.wheels.radiusM;
      const iw = cfg.wheelInertiaKgM2;
      const { dragCoefficient: cd, rollingResistance: crr } = cfg.params.aero;
      const pedal = 0.2;
      const torque = pedal * cfg.params.brakes.maxTorqueNm;
      const dt = 0.001;
      const s = start(cfg, { speedMps: 20, gear: 0 });
      let vPrev = s.vLongMps;
      let samples = 0;
      let worstAxle = 0;
      let worstRatio = 0;
      let worstLoad = 0;
      let maxSlip = 0;
      drive(s, cfg, controls({ brake: pedal }), 12, dt, (st) => {
        const v = st.vLongMps;
        const measured = (v - vPrev) / dt;
        vPrev = v;
        // Rolling, after the slip has settled (~15 ms), until 3 m/s.
        if (st.timeS < 0.2 || v < 3) return v <= 0;
        samples++;
        const a = -(torque / r + cd * v * v + crr * v) / (m + (4 * iw) / (r * r));
        const inertia = (2 * iw * a) / (r * r);
        const front = st.tyreForceLongN[0]! + st.tyreForceLongN[1]!;
        const rear = st.tyreForceLongN[2]! + st.tyreForceLongN[3]!;
        const expFront = (-bias * torque) / r - inertia;
        const expRear = (-(1 - bias) * torque) / r - inertia;
        worstAxle = Math.max(
          worstAxle,
          Math.abs(front / expFront - 1),
          Math.abs(rear / expRear - 1),
        );
        const ratio = (front + inertia) / (rear + inertia);
        worstRatio = Math.max(worstRatio, Math.abs(ratio / (bias / (1 - bias)) - 1));
        const wf = st.wheelLoadN[0]! + st.wheelLoadN[1]!;
        worstLoad = Math.max(
          worstLoad,
          Math.abs(wf / ((c / L) * m * G - (h / L) * m * measured) - 1),
        );
        for (let k = 0; k < 4; k++) maxSlip = Math.max(maxSlip, Math.abs(st.slipRatio[k]!));
      });
      expect(samples).toBeGreaterThan(5000);
      // No wheel near locking: every slip ratio inside the tyre's linear range μ/C_t.
      expect(maxSlip).toBeLessThan(
        cfg.params.tyres.frictionCoefficient / cfg.params.tyres.tractionStiffness,
      );
      expect(worstAxle).toBeLessThan(3e-3);
      expect(worstRatio).toBeLessThan(2e-3);
      expect(worstLoad).toBeLessThan(1e-4);
    });
  }
});

describe('torque curve: linear interpolation, flat beyond the ends', () => {
  // Unevenly spaced points, so that a wrong segment or a wrong end shows.
  const curve: [number, number][] = [
    [2000, 200],
    [3000, 400],
    [5000, 300],
  ];
  const cfg = car('corvette', {
    engine: { torqueCurve: curve, idleRpm: 1000, redlineRpm: 6000, brakingTorqueNm: 50 },
    gearbox: { autoShift: false },
  });
  // By hand: 200 + 200·(rpm − 2000)/1000 on the first segment, 400 − 100·(rpm − 3000)/2000 on
  // the second, 200 below 2000 and 300 above 5000.
  const byHand: [number, number][] = [
    [0, 200],
    [1500, 200],
    [2000, 200],
    [2250, 250],
    [2500, 300],
    [3000, 400],
    [3500, 375],
    [4000, 350],
    [4800, 310],
    [5000, 300],
    [5500, 300],
    [20000, 300],
  ];

  it('interpolates between the points and holds the end values beyond them', () => {
    for (const [rpm, nm] of byHand)
      expect(curveTorqueNm(cfg, rpm), `${rpm} rpm`).toBeCloseTo(nm, 9);
  });

  it('gives the engine torque of the curve at full throttle, from idle up', () => {
    // Below idle the engine turns at idle (1000 rpm): the curve's first value.
    expect(engineTorqueNm(cfg, 500, 1)).toBeCloseTo(200, 9);
    expect(engineTorqueNm(cfg, 2500, 1)).toBeCloseTo(300, 9);
    expect(engineTorqueNm(cfg, 4000, 1)).toBeCloseTo(350, 9);
    // Half throttle: half the curve, less half the engine braking τ_eb·(rpm − idle)/(redline −
    // idle) = 50·2500/5000 = 25 N·m at 3500 rpm: 187.5 − 12.5.
    expect(engineTorqueNm(cfg, 3500, 0.5)).toBeCloseTo(175, 9);
  });

  it('drives the car with τ(rpm)·x_g·x_d·n / r at the rpm its wheels impose', () => {
    const { ratios, differentialRatio: xd, efficiency: n } = cfg.params.gearbox;
    const r = cfg.params.wheels.radiusM;
    const gear = 4;
    const xg = ratios[gear - 1]!;
    const points: [number, number][] = [
      [1500, 200],
      [2500, 300],
      [4000, 350],
      [5500, 300],
    ];
    for (const [rpm, nm] of points) {
      const v = (rpm / RADPS_TO_RPM / (xg * xd)) * r;
      const s = start(cfg, { speedMps: v, gear });
      drive(s, cfg, controls({ throttle: 1 }), 0.001);
      expect(s.driveForceN / ((nm * xg * xd * n) / r) - 1, `${rpm} rpm`).toBeCloseTo(0, 9);
    }
  });
});
