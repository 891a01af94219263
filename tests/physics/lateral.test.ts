/**
 * Turning: kinematic turning against R = L/sin δ, the dynamic model against the linear
 * bicycle model, the friction limit, blending, and left/right mirror symmetry.
 */
import { describe, expect, it } from 'vitest';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { G, car, controls, drive, held, start } from './helpers';

const L = 2.65;

describe('curves at a low speed (kinematic)', () => {
  it('turns at yaw rate v·sin δ / L on a circle of radius L / sin δ', () => {
    // No drag or rolling resistance: the rig then has no speed to restore within a step, and
    // the yaw rate is exactly the kinematic one for the held speed.
    const cfg = car('lecture-basic', { model: { drag: false, rollingResistance: false } });
    const v = 10;
    const steer = 0.5;
    const delta = steer * cfg.params.steering.maxAngleRad;
    const radius = L / Math.sin(delta);
    const s = held(start(cfg, { speedMps: v }));
    let maxErr = 0;
    drive(s, cfg, controls({ steer }), 20, 0.001, (st) => {
      // Starting at the origin heading east and turning left, the centre is at (0, R).
      maxErr = Math.max(maxErr, Math.abs(Math.hypot(st.xM, st.yM - radius) - radius));
    });
    expect(s.yawRateRadps).toBeCloseTo((v * Math.sin(delta)) / L, 12);
    expect(s.vLatMps).toBe(0);
    expect(maxErr / radius).toBeLessThan(1e-3);
    expect(s.accelLatMps2).toBeCloseTo((v * v) / radius, 9);
  });
});

describe('curves at a high speed (dynamic)', () => {
  // A linear test car: static loads, no drive, no drag, speed held by the rig.
  const linear = {
    model: {
      lateral: 'dynamic' as const,
      wheels: 'rolling' as const,
      drive: 'constantForce' as const,
      weightTransfer: false,
      drag: false,
      rollingResistance: false,
    },
  };

  it('agrees with the linear bicycle model at small slip angles (understeer gradient)', () => {
    const cfg = car('corvette', linear);
    const { corneringStiffnessFront: caf, corneringStiffnessRear: car_ } = cfg.params.tyres;
    const v = 20;
    const delta = 0.01;
    const s = held(start(cfg, { speedMps: v }));
    drive(s, cfg, controls({ steer: delta / cfg.params.steering.maxAngleRad }), 8);
    // Steady state: δ = (L + K·v²)/R with K = (W_f/C_f − W_r/C_r)/(m·g/L)… = (1/C_af − 1/C_ar)/g
    // for cornering stiffness per unit load; r = v/R, a_y = v·r.
    const k = (1 / caf - 1 / car_) / G;
    const r = (v * delta) / (L + k * v * v);
    expect(Math.abs(s.yawRateRadps / r - 1)).toBeLessThan(2e-3);
    // …and it is not neutral steer, which the tolerance above can tell apart:
    expect(Math.abs(s.yawRateRadps / ((v * delta) / L) - 1)).toBeGreaterThan(0.02);
    // Axle forces in proportion to their static loads ⇒ α_f = −a_y/(C_af·g), α_r = −a_y/(C_ar·g).
    const ay = v * r;
    expect(Math.abs(s.slipAngleFrontRad / (-ay / (caf * G)) - 1)).toBeLessThan(2e-3);
    expect(Math.abs(s.slipAngleRearRad / (-ay / (car_ * G)) - 1)).toBeLessThan(2e-3);
  });

  it('never corners harder than μ·g, however hard it is steered', () => {
    const cfg = car('corvette', { model: { lateral: 'dynamic', drag: false } });
    const mu = cfg.params.tyres.frictionCoefficient;
    let maxLat = 0;
    drive(
      held(start(cfg, { speedMps: 30, gear: 4 })),
      cfg,
      controls({ steer: 1 }),
      5,
      0.001,
      (st) => {
        maxLat = Math.max(maxLat, Math.abs(st.accelLatMps2));
      },
    );
    expect(maxLat).toBeLessThanOrEqual(mu * G * 1.001);
    expect(maxLat).toBeGreaterThan(mu * G * 0.5);
  });

  it('mirrors exactly: steering right gives the left run with y, heading, v_lat and r negated', () => {
    const cfg = car('corvette', { model: { lateral: 'dynamic' } });
    const run = (sign: number): CarState[] => {
      const s = start(cfg, { speedMps: 15, gear: 2 });
      const out: CarState[] = [];
      const script: [number, number, number, number][] = [
        // seconds, throttle, brake, steer
        [1, 0.6, 0, 0.3],
        [1, 1, 0, -0.5],
        [1, 0, 0.7, 0.8],
        [1, 0.2, 0, -1],
      ];
      for (const [t, throttle, brake, steer] of script) {
        drive(s, cfg, controls({ throttle, brake, steer: sign * steer }), t);
        out.push(structuredClone(s));
      }
      return out;
    };
    const left = run(1);
    const right = run(-1);
    left.forEach((a, i) => {
      const b = right[i]!;
      const tol = 1e-6;
      expect(Math.abs(a.xM - b.xM)).toBeLessThan(tol);
      expect(Math.abs(a.yM + b.yM)).toBeLessThan(tol);
      expect(Math.abs(a.headingRad + b.headingRad)).toBeLessThan(tol);
      expect(Math.abs(a.vLongMps - b.vLongMps)).toBeLessThan(tol);
      expect(Math.abs(a.vLatMps + b.vLatMps)).toBeLessThan(tol);
      expect(Math.abs(a.yawRateRadps + b.yawRateRadps)).toBeLessThan(tol);
      expect(Math.abs(a.wheelLoadN[0]! - b.wheelLoadN[1]!)).toBeLessThan(1e-3);
      expect(Math.abs(a.wheelLoadN[2]! - b.wheelLoadN[3]!)).toBeLessThan(1e-3);
      expect(Math.abs(a.wheelOmegaRadps[2]! - b.wheelOmegaRadps[3]!)).toBeLessThan(tol);
    });
    // The script really turns the car (the mirror is not trivially of a straight line).
    expect(Math.abs(left[3]!.yM)).toBeGreaterThan(5);
  });
});

describe('blend of kinematic and dynamic turning', () => {
  it('is the dynamic model above the blend speed and near the kinematic one at a crawl', () => {
    const patch = (lateral: 'blend' | 'dynamic' | 'kinematic') =>
      car('corvette', { model: { lateral, drag: false, rollingResistance: false } });
    const steer = { steer: 0.3 };
    const fast = (lat: 'blend' | 'dynamic') =>
      drive(held(start(patch(lat), { speedMps: 12, gear: 2 })), patch(lat), controls(steer), 3);
    expect(fast('blend').yawRateRadps).toBe(fast('dynamic').yawRateRadps);
    const cfg = patch('blend');
    const crawl = drive(held(start(cfg, { speedMps: 1 })), cfg, controls(steer), 3);
    const kin = (1 * Math.sin(0.3 * cfg.params.steering.maxAngleRad)) / L;
    expect(Math.abs(crawl.yawRateRadps / kin - 1)).toBeLessThan(0.05);
  });

  it('goes from kinematic to dynamic without a jump as the car speeds up', () => {
    const cfg = car('corvette');
    const s = start(cfg);
    let prev = 0;
    let maxJump = 0;
    drive(s, cfg, controls({ throttle: 0.25, steer: 0.1 }), 8, 0.001, (st) => {
      maxJump = Math.max(maxJump, Math.abs(st.yawRateRadps - prev));
      prev = st.yawRateRadps;
    });
    expect(s.vLongMps).toBeGreaterThan(cfg.params.steering.blendSpeedMps);
    // The yaw rate changes smoothly: no step larger than a 2 rad/s² yaw acceleration allows.
    expect(maxJump).toBeLessThan(2 * 0.001);
  });
});
