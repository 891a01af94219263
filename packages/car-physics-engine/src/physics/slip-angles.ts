/**
 * Step stage 2: the contact patches' speeds, the axles' slip angles (with the MF tyre's
 * relaxation when on), and the blend's dynamic share (lecture: curves at a high speed;
 * docs/model.md#errata-and-sources, errata 5 and 7).
 */
import * as config from './config';
import type { CarConfig } from './config';
import * as relaxation from './relaxation';
import type { CarState } from './state';
import type { StepContext } from './step-context';
import * as detMath from './det-math';

// Imports bound once to module constants (see step.ts).
const { DET_IO, atan2IO: detAtan2IO, atanIO: detAtanIO } = detMath;
const { FL, FR, RL, RR, WHEEL_COUNT } = config;
const { relaxAxle, relaxIn } = relaxation;

/**
 * Contact-patch speed along each wheel's heading (front wheels turned by δ) into
 * x.groundSpeed and across it into x.patchLat, and the fastest patch's speed over the ground in any direction, squared
 * (the blend's measure of how fast the car is), into x.patchSq.
 */
export function stagePatches(cfg: CarConfig, x: StepContext): void {
  const { vx, vy, yr, cosD, sinD } = x;
  const groundSpeed = x.groundSpeed;
  const patchLat = x.patchLat;
  let patchSq = 0;
  // Stryker disable next-line EqualityOperator: wheelYM[4] is undefined, so the extra patch's speed is NaN (`NaN > patchSq` false) and its writes to index 4 are ignored
  for (let k = 0; k < WHEEL_COUNT; k++) {
    const cx = vx - yr * cfg.wheelYM[k]!;
    const cy = vy + yr * cfg.wheelXM[k]!;
    groundSpeed[k] = k < RL ? cx * cosD + cy * sinD : cx;
    patchLat[k] = k < RL ? cy * cosD - cx * sinD : cy;
    const sq = cx * cx + cy * cy;
    // Stryker disable next-line EqualityOperator: at sq = patchSq it assigns an equal value
    if (sq > patchSq) patchSq = sq;
  }
  x.patchSq = patchSq;
}

/**
 * Slip angles at the axle centres: the angle between a wheel's heading and its velocity,
 * α = atan2(v_wheel,lat, max(|v_wheel,long|, floor)). For forward motion above the floor this is
 * erratum 5's α_f = atan2(v_lat + ω·b, |v_long|) − δ, α_r = atan2(v_lat − ω·c, |v_long|); in the
 * wheel's frame it needs no sign(v_long) and stays continuous through standstill.
 */
export function stageSlipAngles(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const b = p.chassis.cgToFrontAxleM;
  const c = p.chassis.cgToRearAxleM;
  const mu = p.tyres.frictionCoefficient;
  const floor = p.tyres.slipSpeedFloorMps;
  const { vx, vy, yr, cosD, sinD } = x;
  let alphaF = 0;
  let alphaR = 0;
  let frontLat = 0;
  let rearLat = 0;
  let denomF = floor;
  let denomR = floor;
  let share = 1;
  if (x.dynamic) {
    const dio = DET_IO;
    const fy = vy + yr * b;
    const fwx = vx * cosD + fy * sinD;
    frontLat = -vx * sinD + fy * cosD;
    // Stryker disable next-line EqualityOperator: at |v| = floor both branches give the same denominator
    denomF = Math.abs(fwx) > floor ? Math.abs(fwx) : floor;
    dio[0] = frontLat;
    dio[1] = denomF;
    detAtan2IO();
    alphaF = dio[0]!;
    rearLat = vy - yr * c;
    // Stryker disable next-line EqualityOperator: at |v| = floor both branches give the same denominator
    denomR = Math.abs(vx) > floor ? Math.abs(vx) : floor;
    dio[0] = rearLat;
    dio[1] = denomR;
    detAtan2IO();
    alphaR = dio[0]!;
    if (x.relax) {
      // Transient slip angles: q = tan α' relaxes towards v_across/|v| over the length σ_e
      // (magic-formula.ts mfWheel explains the model); q' = q_c + g·v_across', per axle.
      const latRelax = x.latRelax;
      const frictionN = x.frictionN;
      const loads = s.wheelLoadN;
      relaxIn[2] = x.sigma;
      relaxIn[3] = floor;
      relaxIn[4] = x.dt;
      relaxIn[0] = s.relaxedSlipTan[0]!;
      relaxIn[1] = fwx;
      relaxIn[5] = frictionN[FL]! + frictionN[FR]!;
      relaxIn[6] = loads[FL]! + loads[FR]!;
      relaxAxle(cfg.mfLat, 0, latRelax);
      dio[0] = latRelax[0]! + latRelax[1]! * frontLat;
      detAtanIO();
      alphaF = dio[0]!;
      relaxIn[0] = s.relaxedSlipTan[1]!;
      relaxIn[1] = vx;
      relaxIn[5] = frictionN[RL]! + frictionN[RR]!;
      relaxIn[6] = loads[RL]! + loads[RR]!;
      relaxAxle(cfg.mfLat, 2, latRelax);
      dio[0] = latRelax[2]! + latRelax[3]! * rearLat;
      detAtanIO();
      alphaR = dio[0]!;
    }
    if (x.blend) {
      // Smoothstep from fully kinematic at rest to fully dynamic at blendSpeedMps, in the speed
      // of the fastest contact patch: a car that slides or spins is fast at its tyres however
      // slowly it moves forward, and is left to its tyres.
      const u = Math.sqrt(x.patchSq) / p.steering.blendSpeedMps;
      // Stryker disable next-line EqualityOperator: at u = 1 the smoothstep is 1·1·(3 − 2) = 1
      share = u >= 1 ? 1 : u * u * (3 - 2 * u);
    }
  }
  // The lecture tyre's lateral demands, as fractions of μ_k·W (μ_k = μ·g_k, the surface's).
  const cyF = p.tyres.corneringStiffnessFront * alphaF;
  const cyR = p.tyres.corneringStiffnessRear * alphaR;
  const demand = x.lateralDemand;
  const grip = s.wheelGrip;
  demand[FL] = cyF / (mu * grip[FL]!);
  demand[FR] = cyF / (mu * grip[FR]!);
  demand[RL] = cyR / (mu * grip[RL]!);
  demand[RR] = cyR / (mu * grip[RR]!);
  x.alphaF = alphaF;
  x.alphaR = alphaR;
  x.frontLat = frontLat;
  x.rearLat = rearLat;
  x.denomF = denomF;
  x.denomR = denomR;
  x.share = share;
}
