/**
 * Anti-lock brakes (beyond the lecture; `aids.abs`), a part of the aids stage (aids.ts).
 *
 * Each wheel's brake limit is the brake torque that ends this step with the wheel at the target
 * slip ratio σ* = −Sign(v)·f·σ_p (σ_p the tyre's peak slip, f = `aids.absSlipFactor`): from the
 * wheel's backward-Euler step (slip-target.ts),
 *
 *   τ_limit = Sign(ω*)·(τ_drive − τ_net(σ*)),   τ_net = I_w·(ω* − ω)/dt + r·F_x(ω*),
 *
 * taken from the last step's spin and this step's ground speed and loads. ABS caps the service
 * brake at it: τ_brake' = min(τ_brake, max(τ_limit, τ_handbrake)) (the handbrake is a cable and
 * is not modulated). Where the pedal asks for less than the limit nothing changes. A wheel the
 * brake had locked (ω = 0) gets τ_limit < 0 and so no service brake until it spins up to the
 * target again: it releases and re-applies as a real ABS does, but in one step, because the
 * target is computed from the same implicit wheel step the wheels stage takes.
 *
 * Below ABS_MIN_SPEED_MPS the wheels may lock (a real ABS switches off at walking pace too): the
 * slip ratio there divides by the slip speed floor, and a rolling target would creep.
 *
 * The same limit caps the stability control's wheel braking (esc.ts), so that ESC never locks a
 * wheel either, with `aids.abs` on or off.
 *
 * Measured (tests/physics/aids.test.ts; the default car from 30 m/s with brakes strong enough
 * to lock): on the Magic Formula tyre ABS stops in 45.1 m against 48.7 m locked; on the lecture
 * tyre in 45.1 m against 44.6 m (+1 %) at dt = 1 ms, +4.4 % at 10 ms and +5.4 % at 1/30 s. The
 * growth with dt is the body solve's: it takes a rolling wheel's force as a secant damper on
 * its slip velocity (wheels.ts), which over a long step gives back part of the force as the
 * car slows, where a locked wheel's sliding force has no slope to lose.
 */
import * as config from './config';
import type { CarConfig } from './config';
import * as slipTarget from './slip-target';
import type { CarState } from './state';
import type { StepContext } from './step-context';

// Imports bound once to module constants (see step.ts).
const { RL, WHEEL_COUNT } = config;
const { SLIP_IO, netTorqueForSlip, writePeakSlip } = slipTarget;

/** Below this contact-patch speed ABS leaves a wheel to its brake, m/s. */
export const ABS_MIN_SPEED_MPS = 1.5;

/** Each wheel's brake limit, N·m (≥ 0; +∞ where there is none), as last computed. */
export const brakeLimitNm = new Float64Array(WHEEL_COUNT);

/**
 * Writes wheel `k`'s brake limit of this step, for this step's drive torque x.driveNm[k], into
 * brakeLimitNm[k] (see the module's comment). Computed only for the wheels that brake, so that
 * a car that does not brake pays nothing for its aids.
 */
export function writeBrakeLimit(s: CarState, cfg: CarConfig, x: StepContext, k: number): void {
  const v = x.groundSpeed[k]!;
  if (!(v > ABS_MIN_SPEED_MPS || v < -ABS_MIN_SPEED_MPS)) {
    brakeLimitNm[k] = Infinity;
    return;
  }
  writePeakSlip(cfg, x.mfTyre);
  const target = cfg.params.aids.absSlipFactor * SLIP_IO[0]!;
  // Stryker disable next-line EqualityOperator: v = 0 has returned above (|v| > 1.5 m/s here)
  SLIP_IO[0] = v > 0 ? -target : target;
  netTorqueForSlip(s, cfg, x, k);
  const omT = SLIP_IO[2]!;
  // A target at or past a standing wheel (f·σ_p ≥ 1): no rolling target, no limit.
  // Stryker disable next-line ArithmeticOperator: v ≠ 0 here (|v| > 1.5 m/s), and a quotient has the sign of the product (|ω*| is 0 or at least an ulp of |v|/r, far from underflow)
  if (!(omT * v > 0)) {
    brakeLimitNm[k] = Infinity;
    return;
  }
  // Stryker disable next-line EqualityOperator: ω* ≠ 0 here (the line above requires ω*·v > 0)
  const lim = (omT > 0 ? 1 : -1) * (x.driveNm[k]! - SLIP_IO[1]!);
  // Stryker disable next-line EqualityOperator: they differ only at lim = ±0, giving −0 for 0, which compares and adds as 0 everywhere brakeLimitNm is read (stageAbs, esc.ts)
  brakeLimitNm[k] = lim > 0 ? lim : 0;
}

/**
 * ABS: caps each wheel's service brake at its limit; s.absActive is the largest share of a
 * wheel's service brake taken off, 0…1.
 */
export function stageAbs(s: CarState, cfg: CarConfig, x: StepContext): void {
  const hbWheel = 0.5 * x.handbrake * cfg.params.brakes.handbrakeTorqueNm;
  const brakeNm = x.brakeNm;
  let active = 0;
  // Stryker disable next-line EqualityOperator: brakeNm[4] is undefined, so the service brake is NaN and `!(service > 0)` skips the extra pass
  for (let k = 0; k < WHEEL_COUNT; k++) {
    const total = brakeNm[k]!;
    const hb = k < RL ? 0 : hbWheel;
    const service = total - hb;
    if (!(service > 0)) continue;
    writeBrakeLimit(s, cfg, x, k);
    const lim = brakeLimitNm[k]!;
    // Stryker disable next-line EqualityOperator: at lim = total the capped brake is max(total, hb) = total (hb < total here) and its share 0, so nothing changes
    if (lim >= total) continue;
    // Stryker disable next-line EqualityOperator: at lim = hb both branches are the same number
    const next = lim > hb ? lim : hb;
    brakeNm[k] = next;
    const share = (total - next) / service;
    // Stryker disable next-line EqualityOperator: at share = active it assigns an equal value
    if (share > active) active = share;
  }
  // Stryker disable next-line ConditionalExpression,EqualityOperator: every share is ≤ 1 (next ≥ hb, so total − next ≤ total − hb = service, and rounding is monotone), so the clamp never acts
  s.absActive = active > 1 ? 1 : active;
}
