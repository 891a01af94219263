/**
 * Step stage 6: the body's velocity by a linearly implicit step, the end-of-step forces and
 * wheel spins, and the new pose (lecture: basic linear dynamics, curves at low and high speed;
 * docs/model.md#errata-and-sources, errata 6 and 10).
 */
import * as config from './config';
import type { CarConfig } from './config';
import * as rotations from './rotation';
import type { CarState } from './state';
import type { StepContext } from './step-context';
import * as detMath from './det-math';

// Imports bound once to module constants (see step.ts).
const { DET_IO, sinCosIO: detSinCosIO } = detMath;
const { RL, WHEEL_COUNT, copyWheels } = config;
const { trig, rotation } = rotations;

/**
 * Speeds below this (m/s, and rad/s for spins) are set to exactly zero at the end of a step.
 * Below the slip speed floor the tyre acts as a viscous damper, so a braked car's speed decays
 * geometrically and would otherwise never reach rest (and would end in subnormal numbers,
 * which are slow). 1e-9 m/s is far below anything visible, and even a 10 t car at dt = 0.1 ms
 * starts from rest under any force above 0.1 N.
 */
export const REST_EPS = 1e-9;

/**
 * Linearly implicit Euler for the body: (M + dt·S)·Δ = dt·f, with f the forces and yaw moment
 * on the body and S their stiffness against the body velocity (v_long, v_lat, r), into
 * x.dvx, x.dvy, x.dyr. Each wheel's slip velocity along its heading is e·(v_long, v_lat, r) with
 * e = (cos δ, sin δ, x·sin δ − y·cos δ) (δ = 0 at the rear); across an axle it is
 * (−sin δ, cos δ, x·cos δ) at the axle centre. S is a sum of c·e·eᵀ terms with c ≥ 0, so
 * M + dt·S is symmetric positive definite: never singular, and the tyres damp the slip at any
 * dt (the implicit step of a damper never makes energy). A braked wheel that the solve would
 * turn backwards is held instead (the brake is Coulomb friction) and the body solved again: at
 * most one pass per wheel.
 */
export function stageBodySolve(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const m = p.chassis.massKg;
  const iz = p.chassis.yawInertiaKgM2;
  const b = p.chassis.cgToFrontAxleM;
  const c = p.chassis.cgToRearAxleM;
  const dt = x.dt;
  const { cosD, sinD, kf, kr, pullF, pullR, errF, errR, dragX, dragY, rolling } = x;
  const { longC, wheelResp, ex2, brakeNm } = x;
  const { pairOn, pairDen } = x;
  const r = p.wheels.radiusM;
  const dynamic = x.dynamic;
  const longF = x.forceLong;
  const latF = x.forceLat;
  let dvx = 0;
  let dvy = 0;
  let dyr = 0;
  // Stryker disable next-line UpdateOperator: more passes of the same solve: the loop still ends on the first pass that holds nothing (at most four wheels and two pairs can be held), on the same Δ
  for (let pass = 0; pass <= WHEEL_COUNT; pass++) {
    let sumX = 0;
    let sumY = 0;
    let yawMoment = 0;
    let s00 = kf * sinD * sinD;
    let s01 = -kf * sinD * cosD;
    let s02 = -kf * sinD * b * cosD;
    let s11 = kf * cosD * cosD + kr + (pullF + pullR);
    let s12 = kf * b * cosD * cosD - kr * c + (pullF * b - pullR * c);
    let s22 = kf * b * b * cosD * cosD + kr * c * c + (pullF * b * b + pullR * c * c);
    for (let k = 0; k < WHEEL_COUNT; k++) {
      const fx = longF[k]!;
      const fy = latF[k]!;
      const front = k < RL;
      const wx = cfg.wheelXM[k]!;
      const wy = cfg.wheelYM[k]!;
      const ca = front ? cosD : 1;
      const sa = front ? sinD : 0;
      const bx = fx * ca - fy * sa;
      const by = fx * sa + fy * ca;
      sumX += bx;
      sumY += by;
      // τ = x·F_y − y·F_x at each contact patch (docs/model.md#errata-and-sources, erratum 6:
      // b·cos δ·F_lat,front
      // − c·F_lat,rear, plus the track terms of the wheels' own forces).
      const e2 = wx * sa - wy * ca;
      yawMoment += wx * by - wy * bx;
      ex2[k] = e2;
      const cl = longC[k]!;
      s00 += cl * ca * ca;
      s01 += cl * ca * sa;
      s02 += cl * ca * e2;
      s11 += cl * sa * sa;
      s12 += cl * sa * e2;
      s22 += cl * e2 * e2;
    }
    // An axle held together by its differential: its two tyres share one spin, which takes
    // back g·(Σ k_i·e_i)(Σ k_i·e_i)ᵀ, g = r²/(2·I_w/dt + r²·Σ k_i) (differential.ts).
    for (let a = 0; a < 2; a++) {
      if (pairOn[a] === 0) continue;
      const k1 = 2 * a;
      const k2 = k1 + 1;
      const g = (r * r) / pairDen[a]!;
      const ca = a === 0 ? cosD : 1;
      const sa = a === 0 ? sinD : 0;
      const q1 = longC[k1]!;
      const q2 = longC[k2]!;
      const u0 = (q1 + q2) * ca;
      const u1 = (q1 + q2) * sa;
      const u2 = q1 * ex2[k1]! + q2 * ex2[k2]!;
      s00 -= g * u0 * u0;
      s01 -= g * u0 * u1;
      s02 -= g * u0 * u2;
      s11 -= g * u1 * u1;
      s12 -= g * u1 * u2;
      s22 -= g * u2 * u2;
    }
    if (x.centreHeld) {
      // A centre differential holding the axles together: +G·u·uᵀ, u = Σ σ_k·q_k·e_k
      // (centre-differential.ts).
      const q = x.centreQ;
      let u0 = 0;
      let u1 = 0;
      let u2 = 0;
      for (let k = 0; k < WHEEL_COUNT; k++) {
        const qk = q[k]!;
        u0 += qk * (k < RL ? cosD : 1);
        u1 += qk * (k < RL ? sinD : 0);
        u2 += qk * ex2[k]!;
      }
      const g = x.centreGain;
      s00 += g * u0 * u0;
      s01 += g * u0 * u1;
      s02 += g * u0 * u2;
      s11 += g * u1 * u1;
      s12 += g * u1 * u2;
      s22 += g * u2 * u2;
    }
    const f0 = sumX + dragX + rolling;
    const f1 = sumY + dragY - (pullF * errF + pullR * errR);
    const f2 = yawMoment - (pullF * b * errF - pullR * c * errR);
    const a00 = m + dt * s00;
    const a01 = dt * s01;
    const a02 = dt * s02;
    const a11 = m + dt * s11;
    const a12 = dt * s12;
    const a22 = iz + dt * s22;
    const b0 = dt * f0;
    const b1 = dt * f1;
    const b2 = dt * f2;
    if (!dynamic) {
      dvx = b0 / a00;
    } else {
      const c00 = a11 * a22 - a12 * a12;
      const c01 = a02 * a12 - a01 * a22;
      const c02 = a01 * a12 - a02 * a11;
      const c11 = a00 * a22 - a02 * a02;
      const c12 = a01 * a02 - a00 * a12;
      const c22 = a00 * a11 - a01 * a01;
      const inv = 1 / (a00 * c00 + a01 * c01 + a02 * c02);
      dvx = (c00 * b0 + c01 * b1 + c02 * b2) * inv;
      dvy = (c01 * b0 + c11 * b1 + c12 * b2) * inv;
      dyr = (c02 * b0 + c12 * b1 + c22 * b2) * inv;
    }
    if (x.brake === 0 && x.handbrake === 0) break;
    if (x.centreHeld) {
      // A centre holding the axles together (centre-differential.ts): holding one braked wheel
      // would move one carrier alone, so if the solve would turn any braked wheel backwards the
      // whole drivetrain is held at ω = 0, all four wheels at once (as a braked pair is).
      x.dvx = dvx;
      x.dvy = dvy;
      x.dyr = dyr;
      if (!holdCentre(s, cfg, x)) break;
      continue;
    }
    // Stryker disable next-line BooleanLiteral: more passes of the same solve: a pass that holds nothing solves the same system again to the same Δ, until the cap of WHEEL_COUNT + 1 passes
    let changed = false;
    // Stryker disable next-line EqualityOperator: the pass at k = 4 reads undefined (`undefined === 0` false, NaN comparisons false): nothing is held, and writes to index 4 are ignored
    for (let k = 0; k < WHEEL_COUNT; k++) {
      const resp = wheelResp[k]!;
      // Stryker disable next-line ConditionalExpression: a wheel with no response cannot be turned by the body: next = ω + 0·δv = ω, never reversed
      if (resp === 0 || brakeNm[k]! === 0) continue;
      const om = s.wheelOmegaRadps[k]!;
      const dv = (k < RL ? cosD * dvx + sinD * dvy : dvx) + ex2[k]! * dyr;
      const next = om + resp * dv;
      if (om > 0 ? next < 0 : om < 0 ? next > 0 : false) {
        holdWheel(s, x, k);
        wheelResp[k] = 0;
        changed = true;
      }
    }
    // Stryker disable next-line EqualityOperator: the pass at a = 2 reads pairOn[2], undefined, whose comparisons are false: nothing is held
    for (let a = 0; a < 2; a++) {
      // A braked pair that the solve would turn backwards is held, both wheels at once.
      const k1 = 2 * a;
      const k2 = k1 + 1;
      if (pairOn[a] === 0 || brakeNm[k1]! + brakeNm[k2]! === 0) continue;
      const om = s.wheelOmegaRadps[k1]!;
      const dv1 = (a === 0 ? cosD * dvx + sinD * dvy : dvx) + ex2[k1]! * dyr;
      const dv2 = (a === 0 ? cosD * dvx + sinD * dvy : dvx) + ex2[k2]! * dyr;
      const next = om + (r * (longC[k1]! * dv1 + longC[k2]! * dv2)) / pairDen[a]!;
      if (om > 0 ? next < 0 : om < 0 ? next > 0 : false) {
        holdWheel(s, x, k1);
        holdWheel(s, x, k2);
        pairOn[a] = 0;
        changed = true;
      }
    }
    // Stryker disable next-line ConditionalExpression: more passes of the same solve: a pass that holds nothing solves the same system again to the same Δ, until the pass cap
    if (!changed) break;
  }
  x.dvx = dvx;
  x.dvy = dvy;
  x.dyr = dyr;
}

/**
 * With a centre holding the axles: would the solve's x.dvx, x.dvy, x.dyr turn a braked wheel
 * backwards (its own response, its axle pair's, and the centre's torque change λ)? If so,
 * holds all four wheels at ω = 0 with their tyres as dampers on the ground speed, releases the
 * pairs and the centre, and returns true for the body to be solved again.
 */
function holdCentre(s: CarState, cfg: CarConfig, x: StepContext): boolean {
  const r = cfg.params.wheels.radiusM;
  const { cosD, sinD, dvx, dvy, dyr, ex2, longC, wheelResp, brakeNm, pairOn, pairDen } = x;
  const { centreQ, centreP, dvWheel } = x;
  let lam = 0;
  for (let k = 0; k < WHEEL_COUNT; k++) {
    const dv = (k < RL ? cosD * dvx + sinD * dvy : dvx) + ex2[k]! * dyr;
    dvWheel[k] = dv;
    lam += centreQ[k]! * dv;
  }
  lam *= -x.centreGain;
  let reverse = false;
  // Stryker disable next-line EqualityOperator: the pass at k = 4 reads brakeNm[4] and the spin at 4, undefined: `undefined > 0` and `undefined < 0` are false, so nothing reverses
  for (let k = 0; k < WHEEL_COUNT; k++) {
    if (brakeNm[k]! === 0) continue;
    const a = k < RL ? 0 : 1;
    const om = s.wheelOmegaRadps[k]!;
    const own =
      pairOn[a] !== 0
        ? (r * (longC[2 * a]! * dvWheel[2 * a]! + longC[2 * a + 1]! * dvWheel[2 * a + 1]!)) /
          pairDen[a]!
        : wheelResp[k]! * dvWheel[k]!;
    const next = om + own + lam * centreP[k]!;
    if (om > 0 ? next < 0 : om < 0 ? next > 0 : false) reverse = true;
  }
  // Stryker disable next-line BooleanLiteral: more passes of the same solve: holding nothing and solving again gives the same Δ, until the pass cap
  if (!reverse) return false;
  // Stryker disable next-line EqualityOperator: the pass at k = 4 writes index 4 of 4-element arrays, which typed arrays ignore
  for (let k = 0; k < WHEEL_COUNT; k++) {
    holdWheel(s, x, k);
    wheelResp[k] = 0;
  }
  pairOn[0] = 0;
  pairOn[1] = 0;
  x.centreHeld = false;
  return true;
}

/**
 * Wheel k held at ω = 0 by its brake: the tyre force there, as a damper on the ground speed
 * (its secant, or the tangent where the ground speed is 0 or the tyre relaxes).
 */
function holdWheel(s: CarState, x: StepContext, k: number): void {
  const gs = x.groundSpeed[k]!;
  s.wheelOmegaRadps[k] = 0;
  x.forceLong[k] = x.restForce[k]!;
  x.longC[k] = x.relax
    ? x.restSlope[k]!
    : gs > 1e-9 || gs < -1e-9
      ? -x.restForce[k]! / gs
      : x.restSlope[k]!;
}

/**
 * The wheels respond to the change of their ground speed, and the forces of the step are those
 * at its end (linearised): report those, so the telemetry matches the state it shows.
 */
export function stageEndForces(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const r = p.wheels.radiusM;
  const floor = p.tyres.slipSpeedFloorMps;
  const slip = p.model.wheels === 'slip';
  const relax = x.relax;
  const { cosD, sinD, dvx, dvy, dyr } = x;
  const { ex2, longC, wheelResp, groundSpeed, relaxQc, relaxGain, dvWheel, pairOn, pairDen } = x;
  const longF = x.forceLong;
  copyWheels(x.omegaSolve, s.wheelOmegaRadps);
  copyWheels(x.forceSolve, longF);
  // Stryker disable next-line EqualityOperator: the pass at k = 4 reads undefined and writes index 4 of 4-element arrays, which typed arrays ignore
  for (let k = 0; k < WHEEL_COUNT; k++) {
    const front = k < RL;
    dvWheel[k] = (front ? cosD * dvx + sinD * dvy : dvx) + ex2[k]! * dyr;
  }
  // Stryker disable next-line EqualityOperator: the pass at a = 2 reads pairOn[2], undefined, whose comparisons are false, and writes past the 2-element arrays' end, ignored
  for (let a = 0; a < 2; a++) {
    // A pair's shared spin responds to both wheels' ground speeds; each tyre's force with it.
    if (pairOn[a] === 0) continue;
    const k1 = 2 * a;
    const k2 = k1 + 1;
    const dOm = (r * (longC[k1]! * dvWheel[k1]! + longC[k2]! * dvWheel[k2]!)) / pairDen[a]!;
    const om = s.wheelOmegaRadps[k1]! + dOm;
    s.wheelOmegaRadps[k1] = om;
    s.wheelOmegaRadps[k2] = om;
    longF[k1] = longF[k1]! + longC[k1]! * r * dOm;
    longF[k2] = longF[k2]! + longC[k2]! * r * dOm;
  }
  if (x.centreHeld) {
    // The centre's torque change λ = −G·Σ σ_k·q_k·δv_k moves the spins by σ_k·p_k·λ and the
    // forces by σ_k·q_k·λ (centre-differential.ts).
    const { centreQ, centreP } = x;
    let lam = 0;
    for (let k = 0; k < WHEEL_COUNT; k++) lam += centreQ[k]! * dvWheel[k]!;
    lam *= -x.centreGain;
    // Stryker disable next-line EqualityOperator: the pass at k = 4 writes index 4 of 4-element arrays, which typed arrays ignore
    for (let k = 0; k < WHEEL_COUNT; k++) {
      s.wheelOmegaRadps[k] = s.wheelOmegaRadps[k]! + lam * centreP[k]!;
      longF[k] = longF[k]! + lam * centreQ[k]!;
    }
  }
  // Stryker disable next-line EqualityOperator: the pass at k = 4 writes index 4 of 4-element arrays, which typed arrays ignore
  for (let k = 0; k < WHEEL_COUNT; k++) {
    const dv = dvWheel[k]!;
    longF[k] = longF[k]! - longC[k]! * dv;
    if (slip) {
      let om = s.wheelOmegaRadps[k]! + wheelResp[k]! * dv;
      if (om < REST_EPS && om > -REST_EPS) om = 0;
      s.wheelOmegaRadps[k] = om;
      const gs = groundSpeed[k]! + dv;
      // Stryker disable next-line EqualityOperator: at |v| = floor both branches give the same denominator
      s.slipRatio[k] = (om * r - gs) / (Math.abs(gs) > floor ? Math.abs(gs) : floor);
      if (relax) s.relaxedSlipRatio[k] = relaxQc[k]! + relaxGain[k]! * (om * r - gs);
    }
  }
}

/**
 * The new velocities, forces across the wheels and pose: a body brake as Coulomb friction that
 * stops the car at 0 and never reverses it (erratum 10); kinematic turning at r = v·sin δ / L,
 * or the solved lateral velocity and yaw rate with the rest of the step's turn of the body frame,
 * (r' − r)·dt, applied exactly; speeds below REST_EPS set to 0; then semi-implicit Euler for the
 * position and heading, and rolling wheels turned with the ground (ω = v/r).
 */
export function stageIntegrate(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const m = p.chassis.massKg;
  const b = p.chassis.cgToFrontAxleM;
  const c = p.chassis.cgToRearAxleM;
  const r = p.wheels.radiusM;
  const L = cfg.wheelbaseM;
  const dt = x.dt;
  const { vx, vy, yr, cosD, sinD, dvx, dvy, dyr, daF, daR, frontLat, rearLat } = x;
  const { latK, latRelax } = x;
  const latF = x.forceLat;
  let alphaF = x.alphaF;
  let alphaR = x.alphaR;

  // A body brake is Coulomb friction: it stops the car at 0, never reverses it (erratum 10).
  let vxNew = vx + dvx;
  const bodyBrakeN = x.bodyBrakeN;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: a body brake of 0 takes dv = 0, and max(|v| − 0, 0) with its sign is v again (0 for 0)
  if (bodyBrakeN > 0) {
    const dv = (bodyBrakeN * dt) / m;
    // Stryker disable next-line EqualityOperator: at v = ±dv both branches give 0
    vxNew = vxNew > dv ? vxNew - dv : vxNew < -dv ? vxNew + dv : 0;
  }
  const accelLong = (vxNew - vx) / dt;

  let vyNew = 0;
  let yrNew: number;
  let accelLat: number;
  if (!x.dynamic) {
    // Kinematic: R = L / sin δ, yaw rate = v / R (lecture, curves at a low speed).
    yrNew = (vxNew * sinD) / L;
    accelLat = vxNew * yrNew;
  } else {
    vyNew = vy + dvy;
    yrNew = yr + dyr;
    if (x.relax) {
      const dF = -sinD * dvx + cosD * dvy + b * cosD * dyr;
      const dR = dvy - c * dyr;
      alphaF += daF * dF;
      alphaR += daR * dR;
      s.relaxedSlipTan[0] = latRelax[0]! + latRelax[1]! * (frontLat + dF);
      s.relaxedSlipTan[1] = latRelax[2]! + latRelax[3]! * (rearLat + dR);
      const dampF = 0.5 * latRelax[4]! * (frontLat + dF);
      const dampR = 0.5 * latRelax[5]! * (rearLat + dR);
      // Stryker disable next-line EqualityOperator: the pass at k = 4 writes index 4 of 4-element arrays, which typed arrays ignore
      for (let k = 0; k < WHEEL_COUNT; k++) {
        latF[k] = k < RL ? -latK[k]! * alphaF - dampF : -latK[k]! * alphaR - dampR;
      }
    } else {
      alphaF = daF * (frontLat - sinD * dvx + cosD * dvy + b * cosD * dyr);
      alphaR = daR * (rearLat + dvy - c * dyr);
      // Stryker disable next-line EqualityOperator: the pass at k = 4 writes latF[4] of a 4-element array, which a typed array ignores
      for (let k = 0; k < WHEEL_COUNT; k++) latF[k] = -latK[k]! * (k < RL ? alphaF : alphaR);
    }
    accelLat = dvy / dt;
    // Turn the body-frame velocity by the rest of the step's yaw, (r' − r)·dt: exact.
    trig[5] = (yrNew - yr) * dt;
    rotation();
    const co = trig[3]!;
    const si = trig[4]!;
    const rx = vxNew * co + vyNew * si;
    vyNew = -vxNew * si + vyNew * co;
    vxNew = rx;
  }

  if (vxNew < REST_EPS && vxNew > -REST_EPS) vxNew = 0;
  if (vyNew < REST_EPS && vyNew > -REST_EPS) vyNew = 0;
  if (yrNew < REST_EPS && yrNew > -REST_EPS) yrNew = 0;

  // Position and heading (semi-implicit Euler: the new velocities move the car).
  s.vLongMps = vxNew;
  s.vLatMps = vyNew;
  s.yawRateRadps = yrNew;
  s.headingRad += yrNew * dt;
  const dio = DET_IO;
  dio[0] = s.headingRad;
  detSinCosIO();
  const sh = dio[0]!;
  const ch = dio[1]!;
  s.xM += (vxNew * ch - vyNew * sh) * dt;
  s.yM += (vxNew * sh + vyNew * ch) * dt;
  s.accelLongMps2 = accelLong;
  s.accelLatMps2 = accelLat;
  s.timeS += dt;
  s.slipAngleFrontRad = alphaF;
  s.slipAngleRearRad = alphaR;

  // Rolling wheels turn with the ground: ω = v / r (lecture, wheel angular velocity, simple).
  if (p.model.wheels === 'rolling') {
    // Stryker disable next-line EqualityOperator: the pass at k = 4 writes index 4 of 4-element arrays, which typed arrays ignore
    for (let k = 0; k < WHEEL_COUNT; k++) {
      const cx = vxNew - yrNew * cfg.wheelYM[k]!;
      const cy = vyNew + yrNew * cfg.wheelXM[k]!;
      s.wheelOmegaRadps[k] = (k < RL ? cx * cosD + cy * sinD : cx) / r;
    }
  }
}
