/**
 * The aids' wheel model (beyond the lecture): what torque a wheel needs this step for its slip
 * ratio to end the step at a target, the inverse of the wheels stage (wheels.ts) for one
 * wheel. ABS (abs.ts), traction control (tcs.ts) and stability control (esc.ts) use it to
 * turn "keep the slip near the tyre's peak" into a brake or drive torque.
 *
 * The wheel's spin is one backward-Euler step (docs/model.md#errata-and-sources, errata 2 and 8;
 * tyre.ts):
 *
 *   I_w·(ω' − ω)/dt = τ_drive − r·F_x(ω') − τ_brake·Sign(ω'),
 *
 * so the net torque τ_net = τ_drive − τ_brake·Sign(ω*) that puts the wheel at ω' = ω* is
 *
 *   τ_net = I_w·(ω* − ω)/dt + r·F_x(ω*),   ω* = (v + σ*·max(|v|, floor))/r,
 *
 * with σ* the target slip ratio, v the contact patch's speed along the wheel and ω the spin at
 * the start of the step (the last step's measured state: no look-ahead). F_x(ω*) is the force
 * the wheels stage will compute at that spin: on the lecture tyre μ·W·s_x/max(1, |s|) with
 * s_x = C_t·σ* / μ and the lateral demand s_y (tyre.ts); on the Magic Formula tyre its secant
 * frozen at the start of the step, clamp(f_c + k·(ω*·r − v), ±cap) (magic-formula.ts mfWheel).
 * Taking the solver's own linearisation makes the controller dead-beat within the wheel stage
 * at any dt (a controller on the true curve would be off by the secant's change, which at
 * dt = 1/30 and low speed is more than the slip itself and makes it oscillate); what is left
 * is the body's change of speed over the step, which the next step corrects.
 *
 * I_w is the wheel's own inertia. With an engine of its own (`engine.inertiaKgM2` > 0,
 * clutch.ts) a locked clutch adds the engine's share to the driven wheels inside the wheels
 * stage, which this model does not see: traction control then trims a little late and the slip
 * settles a little under its target (measured on μ 0.5 at full throttle: mean 0.97 × the peak
 * with I_e = 0.25 kg·m², 0.94 × with 1 kg·m², never above it).
 *
 * The peaks (the slip ratio of the largest longitudinal force): the lecture tyre's force
 * clamp(C_t·σ, −μ, μ)·W saturates at σ_p = μ/C_t; the Magic Formula tyre's curve peaks at
 * `cfg.mfLong.peakSlip` (compiled from B, C, E; magic-formula.ts compileMfCurve).
 */
import * as config from './config';
import type { CarConfig } from './config';
import * as magicFormula from './magic-formula';
import * as relaxation from './relaxation';
import type { CarState } from './state';
import type { StepContext } from './step-context';

// Imports bound once to module constants (see step.ts).
const { RL } = config;
const { mfSecants, mfSlopeRatio, MF_IO } = magicFormula;
const { carcassDamping, damping } = relaxation;

/**
 * In/out record of `netTorqueForSlip` (numbers pass through it, so no call boxes one):
 * [0] in, the target slip ratio σ* (signed, −1…∞); out: [1] the net torque τ_net, N·m (signed,
 * + forward), [2] the target spin ω*, rad/s, [3] the tyre force there F_x(ω*), N.
 */
export const SLIP_IO = new Float64Array(4);

/**
 * The longitudinal peak slip ratio of the tyre model in use (> 0, unitless): μ/C_t on the
 * lecture tyre, the Magic Formula curve's peak on that tyre. Written to SLIP_IO[0].
 */
export function writePeakSlip(cfg: CarConfig, mfTyre: boolean): void {
  const t = cfg.params.tyres;
  SLIP_IO[0] = mfTyre ? cfg.mfLong.peakSlip : t.frictionCoefficient / t.tractionStiffness;
}

/**
 * The net torque that ends wheel `k`'s step at the slip ratio SLIP_IO[0] (see the module's
 * comment), for the slip-ratio wheel model. Reads the stage's context (ground speeds, loads,
 * friction limits, lateral demands and slip angles of this step) and the wheel's spin at the
 * start of the step; writes SLIP_IO[1…3]. Allocates nothing.
 */
export function netTorqueForSlip(s: CarState, cfg: CarConfig, x: StepContext, k: number): void {
  const p = cfg.params;
  const r = p.wheels.radiusM;
  const floor = p.tyres.slipSpeedFloorMps;
  const circle = p.model.frictionCircle;
  const v = x.groundSpeed[k]!;
  // Stryker disable next-line EqualityOperator: at v = ±0 only the sign of |v| = 0 changes, which is below the floor either way and adds as 0 (dt·|v|, the damping's fade 1 − |v|/floor)
  const av = v < 0 ? -v : v;
  // Stryker disable next-line EqualityOperator: at |v| = floor both branches are the same number
  const d = av > floor ? av : floor;
  const sigmaT = SLIP_IO[0]!;
  const uT = sigmaT * d; // target slip velocity ω*·r − v, m/s
  const omT = (v + uT) / r;
  const om0 = s.wheelOmegaRadps[k]!;
  let f: number;
  if (x.mfTyre) {
    // mfWheel's secant at the start of the step: F = clamp(f_c + k·u, ±cap).
    const dN = x.frictionN[k]!;
    const alpha = k < RL ? x.alphaF : x.alphaR;
    const sigma = x.sigma;
    let gain = 0;
    let qc = 0;
    let damp = 0;
    if (sigma > 0) {
      const q = s.relaxedSlipRatio[k]!;
      MF_IO.slopeAt = q;
      mfSlopeRatio(cfg.mfLong);
      const se = sigma * MF_IO.slopeRatio;
      const den0 = se + x.dt * av;
      const den1 = x.dt * floor;
      // Stryker disable next-line EqualityOperator: at den0 = den1 both branches are the same number
      const den = den0 > den1 ? den0 : den1;
      gain = x.dt / den;
      qc = (se * q) / den;
      MF_IO.sigma = qc + gain * (om0 * r - v);
      damping[1] = dN;
      damping[2] = s.wheelLoadN[k]!;
      damping[3] = sigma;
      damping[4] = av;
      damping[5] = floor;
      carcassDamping(cfg.mfLong);
      damp = damping[0]!;
    } else {
      MF_IO.sigma = (om0 * r - v) / d;
    }
    MF_IO.alpha = alpha;
    MF_IO.peakN = dN;
    mfSecants(cfg.mfLong, cfg.mfLat, circle);
    const kk = sigma > 0 ? MF_IO.gx * gain + damp : MF_IO.gx / d;
    const fc = MF_IO.gx * qc;
    const fy = MF_IO.gy * alpha;
    const cap2 = dN * dN - (circle ? fy * fy : 0);
    // Stryker disable next-line EqualityOperator: at D² − F_y² = ±0 the root is ±0, a zero cap like the other branch's 0 (only the sign of a zero force can change)
    const cap = cap2 > 0 ? Math.sqrt(cap2) : 0;
    f = fc + kk * uT;
    // Stryker disable next-line EqualityOperator: at f = ±cap the clamp gives the value it clamps
    f = f > cap ? cap : f < -cap ? -cap : f;
  } else {
    // The lecture tyre at s_x = C_t·σ*/μ with the lateral demand s_y (tyre.ts longForceN).
    const mu = p.tyres.frictionCoefficient * s.wheelGrip[k]!;
    const fmax = mu * s.wheelLoadN[k]!;
    const sx = (p.tyres.tractionStiffness * sigmaT) / mu;
    if (circle) {
      const sy = x.lateralDemand[k]!;
      const m2 = sx * sx + sy * sy;
      // Stryker disable next-line EqualityOperator: at |s|² = 1, √1 = 1 and F·s_x/1 = F·s_x
      f = m2 > 1 ? (fmax * sx) / Math.sqrt(m2) : fmax * sx;
    } else {
      // Stryker disable next-line EqualityOperator: at s_x = ±1 the clamp gives the value it clamps
      f = fmax * (sx > 1 ? 1 : sx < -1 ? -1 : sx);
    }
  }
  SLIP_IO[1] = (cfg.wheelInertiaKgM2 / x.dt) * (omT - om0) + r * f;
  SLIP_IO[2] = omT;
  SLIP_IO[3] = f;
}
