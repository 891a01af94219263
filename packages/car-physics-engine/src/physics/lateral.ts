/**
 * Step stage 5: the lateral tyre forces as dampers for the body solve (lecture: curves at a
 * high speed), the MF tyre's low-speed carcass damping, drag and rolling resistance, and the
 * blend's kinematic pull (docs/model.md#equations, "Blend").
 */
import * as config from './config';
import type { CarConfig } from './config';
import type { CarState } from './state';
import type { StepContext } from './step-context';
import * as tyre from './tyre';

// Imports bound once to module constants (see step.ts).
const { RL, WHEEL_COUNT } = config;
const { lateralStiffnessNPerRad } = tyre;

/**
 * In the "blend" lateral model, the time constant with which the kinematic share pulls the
 * lateral velocity and yaw rate towards the kinematic ones, s, while the tyres have the
 * friction to spare. Short against a driver's reaction, long against the default step.
 */
export const BLEND_RELAX_S = 0.05;

/**
 * Lateral tyre forces F_y = −K·α per wheel (wheel frame), scaled by the dynamic share, with
 * K = C_a·W / max(1, |s|) on the lecture tyre (tyre.ts lateralStiffnessNPerRad) or the MF
 * tyre's combined-slip secant G_y; and each axle's damper coefficient for the body solve.
 */
export function stageLateral(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const dynamic = x.dynamic;
  const mfTyre = x.mfTyre;
  const relax = x.relax;
  const share = x.share;
  const { alphaF, alphaR, frontLat, rearLat } = x;
  const { latK, latSecant, frictionN, latRelax, slideOn, slideRatio } = x;
  const loads = s.wheelLoadN;
  const demand = s.gripDemand;
  const longF = x.forceLong;
  const latF = x.forceLat;
  let kFront = 0;
  let kRear = 0;
  for (let k = 0; k < WHEEL_COUNT; k++) {
    const front = k < RL;
    const ca = front ? p.tyres.corneringStiffnessFront : p.tyres.corneringStiffnessRear;
    // K = C_a·W / max(1, |s|) on the lecture tyre (times the dynamic share), or past its peak
    // scaled by its blended lateral demand's share (x.slideRatio, slide.ts); on the
    // MF tyre, its combined-slip secant G_y.
    const kk = dynamic
      ? mfTyre
        ? share * latSecant[k]!
        : lateralStiffnessNPerRad(share * ca, loads[k]!, demand[k]!) *
          (slideOn[k] !== 0 ? slideRatio[k]! : 1)
      : 0;
    latK[k] = kk;
    latF[k] = -kk * (front ? alphaF : alphaR);
    if (front) kFront += kk;
    else kRear += kk;
  }
  if (relax && dynamic) {
    // The low-speed carcass damping goes through the tyre to the road too: per axle at most the
    // friction its tyres have left (a secant cut as for the blend's pull), then half per wheel.
    let remF = 0;
    let remR = 0;
    // Stryker disable next-line EqualityOperator: frictionN[4] is undefined, so the extra pass's friction left is NaN and `NaN > 0` adds nothing
    for (let k = 0; k < WHEEL_COUNT; k++) {
      const fx = longF[k]!;
      const fy = latF[k]!;
      const left = frictionN[k]! - Math.sqrt(fx * fx + fy * fy);
      // Stryker disable next-line EqualityOperator: a friction left of 0 adds 0
      if (left > 0) {
        if (k < RL) remF += left;
        else remR += left;
      }
    }
    let cF = share * latRelax[4]!;
    let cR = share * latRelax[5]!;
    // Stryker disable next-line EqualityOperator: |±0| is 0 either way
    const eF = frontLat < 0 ? -frontLat : frontLat;
    // Stryker disable next-line EqualityOperator: |±0| is 0 either way
    const eR = rearLat < 0 ? -rearLat : rearLat;
    if (cF * eF > remF) cF = remF / eF;
    if (cR * eR > remR) cR = remR / eR;
    latRelax[4] = cF;
    latRelax[5] = cR;
    // Stryker disable next-line EqualityOperator: the extra pass writes forceLat[4] of a 4-element typed array, which ignores it
    for (let k = 0; k < WHEEL_COUNT; k++) {
      latF[k] = latF[k]! - 0.5 * (k < RL ? cF * frontLat : cR * rearLat);
    }
  }

  // Lateral: F_y = −K·α with α = atan2(v_across, D) is written as a damper on the velocity
  // across the wheel, F_y = −K·(α/v_across)·v_across, its coefficient frozen over the step.
  // Then f = −S·v holds exactly for these forces, and the implicit step only dissipates.
  // With relaxation α' = atan(q), q = q_c + g·v_across: the secant α'/q (1 at q = 0) times g.
  const qF = latRelax[0]! + latRelax[1]! * frontLat;
  const qR = latRelax[2]! + latRelax[3]! * rearLat;
  const daF = relax
    ? (qF > 1e-12 || qF < -1e-12 ? alphaF / qF : 1) * latRelax[1]!
    : frontLat > 1e-9 || frontLat < -1e-9
      ? alphaF / frontLat
      : 1 / x.denomF;
  const daR = relax
    ? (qR > 1e-12 || qR < -1e-12 ? alphaR / qR : 1) * latRelax[3]!
    : rearLat > 1e-9 || rearLat < -1e-9
      ? alphaR / rearLat
      : 1 / x.denomR;
  x.daF = daF;
  x.daR = daR;
  x.kf = relax && dynamic ? kFront * daF + latRelax[4]! : kFront * daF;
  x.kr = relax && dynamic ? kRear * daR + latRelax[5]! : kRear * daR;
}

/** Drag −C_drag·v·|v| on the velocity vector; rolling resistance −C_rr·v along the body. */
export function stageResistance(cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const vx = x.vx;
  const vy = x.vy;
  const speed = Math.sqrt(vx * vx + vy * vy);
  const cd = p.model.drag ? p.aero.dragCoefficient : 0;
  x.dragX = -cd * vx * speed;
  x.dragY = -cd * vy * speed;
  x.rolling = p.model.rollingResistance ? -p.aero.rollingResistance * vx : 0;
}

/**
 * The kinematic share of the blend pulls (v_lat, r) towards the lecture's kinematic turn
 * (0, v·sin δ / L), as forces across the body at the two axles that the tyres deliver:
 * F_f = −k_f·e_f, F_r = −k_r·e_r on the axles' errors e_f = v_lat + b·(r − r_k),
 * e_r = v_lat − c·(r − r_k). k_f = m·c/(L·τ), k_r = m·b/(L·τ) (times the kinematic share
 * 1 − s) relax v_lat at exactly m/τ and r at m·b·c/τ (≈ I_z/τ for a dynamic index near 1),
 * with no cross-coupling. Each axle's pull is bounded by the friction its tyres have left
 * after their own forces, Σ(μ_i·W_i − |F_i|): the secant k is cut to rem/|e| when k·|e| would
 * exceed it, as a sliding tyre's secant is. So the pull can never take the car past what its
 * tyres can give (the old unbounded relaxation stopped a spinning car at 6–8 g).
 */
export function stageBlendPull(cfg: CarConfig, x: StepContext): void {
  let pullF = 0;
  let pullR = 0;
  let errF = 0;
  let errR = 0;
  const share = x.share;
  if (x.blend && share < 1) {
    const p = cfg.params;
    const m = p.chassis.massKg;
    const b = p.chassis.cgToFrontAxleM;
    const c = p.chassis.cgToRearAxleM;
    const L = cfg.wheelbaseM;
    const vy = x.vy;
    const yk = x.yr - (x.vx * x.sinD) / L;
    errF = vy + b * yk;
    errR = vy - c * yk;
    const longF = x.forceLong;
    const latF = x.forceLat;
    const frictionN = x.frictionN;
    let remF = 0;
    let remR = 0;
    // Stryker disable next-line EqualityOperator: frictionN[4] is undefined, so the extra pass's friction left is NaN and `NaN > 0` adds nothing
    for (let k = 0; k < WHEEL_COUNT; k++) {
      const fx = longF[k]!;
      const fy = latF[k]!;
      const left = frictionN[k]! - Math.sqrt(fx * fx + fy * fy);
      // Stryker disable next-line EqualityOperator: a friction left of 0 adds 0
      if (left > 0) {
        if (k < RL) remF += left;
        else remR += left;
      }
    }
    const kin = (1 - share) / (BLEND_RELAX_S * L);
    pullF = kin * m * c;
    pullR = kin * m * b;
    // Stryker disable next-line EqualityOperator: |±0| is 0 either way
    const eF = errF < 0 ? -errF : errF;
    // Stryker disable next-line EqualityOperator: |±0| is 0 either way
    const eR = errR < 0 ? -errR : errR;
    if (pullF * eF > remF) pullF = remF / eF;
    if (pullR * eR > remR) pullR = remR / eR;
  }
  x.pullF = pullF;
  x.pullR = pullR;
  x.errF = errF;
  x.errR = errR;
}
