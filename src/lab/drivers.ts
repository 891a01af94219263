/**
 * The lab's drivers: a path-holding steering driver for a circle (the skidpad), a throttle
 * that holds a speed (the step steer's approach), and the steering gear's assumed ratio.
 * Each works on the car's state through the controls only, as a human driver would.
 */
import type { CarState, Controls } from 'car-physics-engine';
import { atan2 as detAtan2, type CarConfig, hypot, RADPS_TO_RPM } from 'car-physics-engine/model';

/**
 * The steering ratio assumed where a standard states steering-wheel rates or angles (ISO 7401,
 * FMVSS 126): 16:1 between the steering wheel and the road wheels, a typical passenger car's
 * (the model has only the road-wheel angle). The same as src/sim/sine-with-dwell.ts assumes.
 */
export const STEERING_RATIO = 16;

/** Wraps an angle to (−π, π], rad. */
export function wrapAngle(a: number): number {
  let x = a % (2 * Math.PI);
  if (x > Math.PI) x -= 2 * Math.PI;
  else if (x <= -Math.PI) x += 2 * Math.PI;
  return x;
}

/**
 * Holds the car on a circle of radius `radiusM` about (cx, cy), driving counter-clockwise
 * (turning left). The path law asks for a curvature
 *
 *   κ* = 1/R + e/ℓ² − 2ζ·ψ_e/ℓ,
 *
 * e the distance outside the circle, ψ_e the course's angle inwards from the tangent and ℓ a
 * preview length: for the car's path this is a second-order loop with natural frequency v/ℓ
 * and damping ζ. The steering then integrates towards that curvature, as a driver winds on
 * lock until the car turns as tightly as it should: dδ/dt = (L/τ)·(κ* − r/v), τ the driver's
 * time constant. So the driver finds whatever steer the car needs, understeering or not,
 * without knowing the car; at the limit it winds on to full lock.
 */
export class CircleDriver {
  /** Road-wheel angle the driver holds, rad. */
  deltaRad: number;
  /** Preview length ℓ, m; damping ζ; steering time constant τ, s. */
  previewM = 8;
  damping = 0.8;
  tauS = 0.12;

  constructor(
    readonly cfg: CarConfig,
    readonly radiusM: number,
    readonly cx: number,
    readonly cy: number,
    initialDeltaRad: number,
  ) {
    this.deltaRad = initialDeltaRad;
  }

  /** Distance outside the circle, m (negative inside). */
  radialErrorM(s: CarState): number {
    return hypot(s.xM - this.cx, s.yM - this.cy) - this.radiusM;
  }

  /**
   * Course error inwards from the tangent, rad: the direction the car moves in (heading plus
   * sideslip), so that a car sliding on the circle is on course and steady on its radius.
   */
  headingErrorRad(s: CarState): number {
    const tangent = detAtan2(s.yM - this.cy, s.xM - this.cx) + Math.PI / 2;
    return wrapAngle(s.headingRad + detAtan2(s.vLatMps, s.vLongMps) - tangent);
  }

  /** Updates the steering for the next step of `dt` s and writes it to `c.steer`. */
  drive(s: CarState, c: Controls, dt: number): void {
    const l = this.previewM;
    const v = Math.max(1, hypot(s.vLongMps, s.vLatMps));
    const want =
      1 / this.radiusM +
      this.radialErrorM(s) / (l * l) -
      (2 * this.damping * this.headingErrorRad(s)) / l;
    const have = s.yawRateRadps / v;
    const max = this.cfg.params.steering.maxAngleRad;
    this.deltaRad += ((this.cfg.wheelbaseM * dt) / this.tauS) * (want - have);
    if (this.deltaRad > max) this.deltaRad = max;
    else if (this.deltaRad < -max) this.deltaRad = -max;
    c.steer = this.deltaRad / max;
  }
}

/**
 * Holds a forward speed with the throttle: a PI controller, throttle = k_p·(v* − v) + k_i·∫(v* − v)
 * dt, clamped to 0…1 (the integral stops winding while clamped). k_p 0.5 per m/s, k_i 0.5 per m.
 */
export class SpeedHolder {
  private integral = 0;
  kp = 0.5;
  ki = 0.5;

  constructor(public targetMps: number) {}

  /** Writes the throttle for the next step of `dt` s to `c.throttle`. */
  drive(s: CarState, c: Controls, dt: number): void {
    const e = this.targetMps - s.vLongMps;
    let u = this.kp * e + this.ki * (this.integral + e * dt);
    if (u > 1) u = 1;
    else if (u < 0) u = 0;
    else this.integral += e * dt;
    c.throttle = u;
  }
}

/**
 * The gear a car runs in at a steady `speedMps`: the highest forward gear whose engine rpm is
 * at least the automatic's downshift rpm (so that the automatic keeps it), first gear if none.
 */
export function cruisingGear(cfg: CarConfig, speedMps: number): number {
  const omega = speedMps / cfg.params.wheels.radiusM;
  for (let g = cfg.gearCount; g >= 1; g--) {
    if (omega * cfg.overallRatioByGear[g + 1]! * RADPS_TO_RPM >= cfg.params.gearbox.downshiftRpm) {
      return g;
    }
  }
  return 1;
}
