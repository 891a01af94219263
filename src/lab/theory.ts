/**
 * The theory the lab puts beside each measurement, computed from the setup alone (nothing is
 * fitted to a run):
 *
 *  - The linear bicycle model (Milliken & Milliken, "Race Car Vehicle Dynamics", ch. 5;
 *    Gillespie, "Fundamentals of Vehicle Dynamics", ch. 6): each axle a lateral force
 *    F = C·α, C its cornering stiffness at the static load. Steady state on a radius R:
 *    δ = L/R + K·a_y with the understeer gradient K = W_f/(g·C_f) − W_r/(g·C_r) (rad per m/s²),
 *    so the steady yaw-rate gain r/δ = v/(L + K·v²).
 *  - Axle cornering stiffness: the lecture tyre's C_a is per newton of load (tyres.
 *    corneringStiffnessFront/Rear, 1/rad), so an axle has C = C_a·W_axle (N/rad) and
 *    W/C = 1/C_a; the Magic Formula tyre's slope at zero slip is B·C·D per wheel,
 *    D = μ(F_z)·F_z at the wheel's static load (load sensitivity included).
 *  - Road loads: drag −C_drag·v·|v| and rolling resistance −C_rr·v (lecture eq. 2–3), so the
 *    coast-down's F = A + B·v + C·v² should come out as A = 0, B = C_rr, C = C_drag (each 0
 *    when its model switch is off).
 *  - Grip: a tyre gives at most μ times its load, so lateral and braking accelerations are at
 *    most μ·g (less when the brakes cannot lock the wheels).
 */
import {
  type CarConfig,
  engineTorqueNm,
  GRAVITY_MPS2,
  loadSensitiveMu,
  RADPS_TO_RPM,
} from 'car-physics-engine/model';

/** Radians to degrees. */
export const DEG = 180 / Math.PI;

/** Static axle loads W_f = (c/L)·W, W_r = (b/L)·W, N. */
export function staticAxleLoadsN(cfg: CarConfig): { front: number; rear: number } {
  const { cgToFrontAxleM: b, cgToRearAxleM: c } = cfg.params.chassis;
  return { front: (cfg.weightN * c) / cfg.wheelbaseM, rear: (cfg.weightN * b) / cfg.wheelbaseM };
}

/** Cornering stiffness of each axle at its static load (both wheels), N/rad. */
export function axleCorneringStiffnessNPerRad(cfg: CarConfig): { front: number; rear: number } {
  const p = cfg.params;
  const w = staticAxleLoadsN(cfg);
  if (p.model.tyre === 'magicFormula') {
    const t = p.tyres;
    const bc = t.mfLatB * t.mfLatC;
    const axle = (load: number): number => {
      const fz = load / 2;
      return (
        2 * bc * loadSensitiveMu(t.frictionCoefficient, t.loadSensitivity, t.nominalLoadN, fz) * fz
      );
    };
    return { front: axle(w.front), rear: axle(w.rear) };
  }
  return {
    front: p.tyres.corneringStiffnessFront * w.front,
    rear: p.tyres.corneringStiffnessRear * w.rear,
  };
}

/** The bicycle model's understeer gradient K = W_f/(g·C_f) − W_r/(g·C_r), rad per m/s². */
export function understeerGradientRadPerMps2(cfg: CarConfig): number {
  const w = staticAxleLoadsN(cfg);
  const c = axleCorneringStiffnessNPerRad(cfg);
  return (w.front / c.front - w.rear / c.rear) / GRAVITY_MPS2;
}

/** The understeer gradient in the lab's unit, degrees of road-wheel angle per g. */
export function understeerGradientDegPerG(cfg: CarConfig): number {
  return understeerGradientRadPerMps2(cfg) * GRAVITY_MPS2 * DEG;
}

/** Steady yaw-rate gain r/δ = v/(L + K·v²) at `speedMps`, 1/s. */
export function yawRateGainPerS(cfg: CarConfig, speedMps: number): number {
  return speedMps / (cfg.wheelbaseM + understeerGradientRadPerMps2(cfg) * speedMps * speedMps);
}

/** Steady road-wheel angle for lateral acceleration `ayMps2` at `speedMps`: a·(L/v² + K), rad. */
export function steerForLateralRad(cfg: CarConfig, speedMps: number, ayMps2: number): number {
  return ayMps2 * (cfg.wheelbaseM / (speedMps * speedMps) + understeerGradientRadPerMps2(cfg));
}

/**
 * Road loads F = A + B·v + C·v² as the model defines them: A = 0 N, B = C_rr (N·s/m),
 * C = C_drag (N·s²/m²).
 */
export function roadLoadCoefficients(cfg: CarConfig): { a: number; b: number; c: number } {
  const p = cfg.params;
  return {
    a: 0,
    b: p.model.rollingResistance ? p.aero.rollingResistance : 0,
    c: p.model.drag ? p.aero.dragCoefficient : 0,
  };
}

/**
 * The mass a coast-down decelerates, kg: the car plus, in the slip-wheel model, each wheel's
 * spin inertia as I_w/r² (SAE J2263's equivalent mass with the rotating parts; in the rolling-
 * wheel model the wheels carry no inertia of their own).
 */
export function equivalentMassKg(cfg: CarConfig): number {
  const p = cfg.params;
  const m = p.chassis.massKg;
  if (p.model.wheels !== 'slip') return m;
  const r = p.wheels.radiusM;
  return m + (4 * cfg.wheelInertiaKgM2) / (r * r);
}

/**
 * The largest deceleration the brakes can give, in g, ignoring the tyres: the constant brake
 * force over m·g, or the total brake torque over r·m·g.
 */
export function brakeCapacityG(cfg: CarConfig): number {
  const p = cfg.params;
  const force =
    p.model.brakes === 'torque' ? p.brakes.maxTorqueNm / p.wheels.radiusM : p.brakes.constantForceN;
  return force / cfg.weightN;
}

/**
 * Top speed from the drive force and the road loads alone, m/s, and the gear it is reached in:
 * in every forward gear the highest speed from which the full-throttle force at the wheels,
 * τ(rpm)·x_g·x_d·η/r with rpm = v/r·x_g·x_d (the rev limiter included), still meets the road
 * load B·v + C·v²; the best gear wins. Tyre slip (a fraction of a per cent) is left out, as is
 * the cornering drag of a straight run (none). The constant-force drive reaches F = B·v + C·v².
 */
export function theoreticalTopSpeed(cfg: CarConfig): { speedMps: number; gear: number } {
  const p = cfg.params;
  const { b, c } = roadLoadCoefficients(cfg);
  const load = (v: number): number => b * v + c * v * v;
  const r = p.wheels.radiusM;
  if (p.model.drive === 'constantForce') {
    const f = p.engine.constantForceN;
    const v = c > 0 ? (-b + Math.sqrt(b * b + 4 * c * f)) / (2 * c) : b > 0 ? f / b : Infinity;
    return { speedMps: v, gear: 1 };
  }
  let best = { speedMps: 0, gear: 1 };
  for (let g = 1; g <= cfg.gearCount; g++) {
    const ratio = cfg.overallRatioByGear[g + 1]!;
    const force = (v: number): number =>
      (engineTorqueNm(cfg, (v / r) * ratio * RADPS_TO_RPM, 1) * ratio * p.gearbox.efficiency) / r;
    const vMax = ((p.engine.redlineRpm / RADPS_TO_RPM) * r) / ratio;
    // Scan down from the redline speed for the first speed where the force meets the load.
    const n = 2000;
    let hi = vMax;
    let found = false;
    for (let i = n; i >= 1; i--) {
      const v = (vMax * i) / n;
      if (force(v) >= load(v)) {
        // Refine between v and the speed above it.
        let lo = v;
        hi = Math.min(vMax, (vMax * (i + 1)) / n);
        for (let k = 0; k < 60; k++) {
          const mid = 0.5 * (lo + hi);
          if (force(mid) >= load(mid)) lo = mid;
          else hi = mid;
        }
        hi = lo;
        found = true;
        break;
      }
    }
    if (found && hi > best.speedMps) best = { speedMps: hi, gear: g };
  }
  return best;
}

/**
 * The linear bicycle model's response to a steer ramp from 0 to `deltaRad` over `rampS`, at a
 * constant `speedMps` (states: sideslip β and yaw rate r; RK4 at `dt`):
 *   m·v·(β' + r) = F_f + F_r,  I_z·r' = b·F_f − c·F_r,
 *   F_f = C_f·(δ − β − b·r/v),  F_r = C_r·(c·r/v − β).
 * Returns the yaw-rate samples (rad/s) at t = 0, dt, 2·dt, … up to `durationS`.
 */
export function bicycleSteerResponse(
  cfg: CarConfig,
  speedMps: number,
  deltaRad: number,
  rampS: number,
  durationS: number,
  dt: number,
): Float64Array {
  const p = cfg.params;
  const m = p.chassis.massKg;
  const iz = p.chassis.yawInertiaKgM2;
  const b = p.chassis.cgToFrontAxleM;
  const c = p.chassis.cgToRearAxleM;
  const cs = axleCorneringStiffnessNPerRad(cfg);
  const v = speedMps;
  const steer = (t: number): number => (t >= rampS ? deltaRad : (deltaRad * t) / rampS);
  const deriv = (t: number, beta: number, r: number): [number, number] => {
    const ff = cs.front * (steer(t) - beta - (b * r) / v);
    const fr = cs.rear * ((c * r) / v - beta);
    return [(ff + fr) / (m * v) - r, (b * ff - c * fr) / iz];
  };
  const n = Math.round(durationS / dt);
  const out = new Float64Array(n + 1);
  let beta = 0;
  let r = 0;
  for (let i = 0; i < n; i++) {
    const t = i * dt;
    const [k1b, k1r] = deriv(t, beta, r);
    const [k2b, k2r] = deriv(t + dt / 2, beta + (dt / 2) * k1b, r + (dt / 2) * k1r);
    const [k3b, k3r] = deriv(t + dt / 2, beta + (dt / 2) * k2b, r + (dt / 2) * k2r);
    const [k4b, k4r] = deriv(t + dt, beta + dt * k3b, r + dt * k3r);
    beta += (dt / 6) * (k1b + 2 * k2b + 2 * k3b + k4b);
    r += (dt / 6) * (k1r + 2 * k2r + 2 * k3r + k4r);
    out[i + 1] = r;
  }
  return out;
}
