/**
 * Traction control (beyond the lecture; `aids.tcs`), a part of the aids stage (aids.ts).
 *
 * For each driven wheel, the drive torque that, with its brake, ends this step at the target
 * slip ratio σ* = Sign(τ)·f·σ_p (σ_p the tyre's peak slip, f = `aids.tcsSlipFactor`), from the
 * wheel's backward-Euler step (slip-target.ts):
 *
 *   τ_want = τ_net(σ*) + τ_brake·Sign(ω*),   τ_net = I_w·(ω* − ω)/dt + r·F_x(ω*),
 *
 * capped at the torque the engine gives it now (TCS only ever takes torque away; a wheel below
 * its target keeps all of it). The engine's torque is then trimmed to the least total T' that
 * still gives every driven wheel its want through the differentials' fixed split (each wheel
 * gets T'·share): T' = min(|T|, max_k τ_want,k / share_k). A wheel that would still get more
 * than it wants (the one that spins alone on an open or limited-slip axle) is braked by the
 * difference, which an open differential then passes to the other wheel (a brake-based TCS).
 * A locked axle turns as one, so its two wants are pooled (each wheel half the sum) and it is
 * never braked. A car whose wheels stay below the target is left as it is: no trim, no brake.
 */
import * as config from './config';
import type { CarConfig } from './config';
import * as slipTarget from './slip-target';
import type { CarState } from './state';
import type { StepContext } from './step-context';

// Imports bound once to module constants (see step.ts).
const { WHEEL_COUNT } = config;
const { SLIP_IO, netTorqueForSlip, writePeakSlip } = slipTarget;

/** Per wheel: the drive torque it wants (in the drive's direction, N·m), the sign of ω*. */
const want = new Float64Array(WHEEL_COUNT);
const spinSign = new Float64Array(WHEEL_COUNT);

/** TCS on x.driveNm, x.brakeNm and x.wheelTorque; s.tcsActive 0…1 (see the module's comment). */
export function stageTcs(s: CarState, cfg: CarConfig, x: StepContext): void {
  const total = x.wheelTorque;
  // Only a drive the driver asks for: the engine's drag with the throttle released is left alone.
  if (total === 0 || !(x.throttle > 0)) return;
  // Stryker disable next-line EqualityOperator: total = 0 has returned above, so total > 0 and total >= 0 agree
  const sd = total > 0 ? 1 : -1;
  // Stryker disable next-line EqualityOperator: total = 0 has returned above, so total > 0 and total >= 0 agree
  const absT = total > 0 ? total : -total;
  const share = cfg.driveShare;
  const driveNm = x.driveNm;
  const brakeNm = x.brakeNm;
  writePeakSlip(cfg, x.mfTyre);
  const target = sd * cfg.params.aids.tcsSlipFactor * SLIP_IO[0]!;
  const r = cfg.params.wheels.radiusM;
  const floor = cfg.params.tyres.slipSpeedFloorMps;
  const iOverDt = cfg.wheelInertiaKgM2 / x.dt;
  let spinning = false;
  // Stryker disable next-line EqualityOperator: the pass at k = 4 writes want[4] and spinSign[4], past the ends of 4-element Float64Arrays (ignored), and share[4] is undefined, so it stops at the continue
  for (let k = 0; k < WHEEL_COUNT; k++) {
    want[k] = 0;
    spinSign[k] = 0;
    // Stryker disable next-line ConditionalExpression,EqualityOperator: an undriven wheel's want is never read (the loops below skip it); it can only set `spinning`, and undriven wheels exist only with driven shares of 0.5 (config.ts: rwd, fwd, awd with 0 or 1 to the front), where T·0.5/0.5 = T exactly, so the trim it starts gives x.driveNm = T·share back bit for bit
    if (!(share[k]! > 0)) continue;
    // A quick bound first: the tyre force at the target is at least −F_max (at least 0 on the
    // lecture tyre, whose force has the sign of its slip), so τ_want ≥ I/dt·(ω* − ω) − r·F_max
    // + τ_brake. A wheel whose torque is below that cannot pass the target this step.
    const v = x.groundSpeed[k]!;
    // Stryker disable next-line ConditionalExpression,EqualityOperator,UnaryOperator: shortcut: the quick bound's speed becomes v, −v or the floor, each ≤ max(|v|, floor), so Sign(τ)·ω_quick ≤ Sign(τ)·ω* and the bound is lower or skipped, never higher; where it fires the long way gives the same want and Sign(ω*) (w ≥ low in floating point, ω* computed the same way)
    const d = v > floor ? v : v < -floor ? -v : floor;
    const have = sd * driveNm[k]!;
    // Stryker disable next-line ArithmeticOperator: shortcut: v − σ*·d, or ·r for /r (r ≤ 1 m, the schema's range), give Sign(τ)·ω_quick ≤ Sign(τ)·ω*, a lower bound or none, and where the bound fires the long way gives the same want and Sign(ω*)
    const omQuick = (v + target * d) / r;
    // Stryker disable next-line ConditionalExpression,ArithmeticOperator,BlockStatement: shortcut: sd = ±1, so ω·sd and ω/sd are the same number; never taking the bound sends the wheel the long way, which gives the same want and Sign(ω*) where the bound fires (w ≥ low in floating point)
    if (omQuick * sd > 0) {
      const fLow = x.mfTyre ? x.frictionN[k]! : 0;
      // Stryker disable next-line ArithmeticOperator: shortcut: − τ_b for + τ_b lowers the bound (a brake torque is ≥ 0), and where a bound fires the long way gives the same want and Sign(ω*)
      const low = sd * iOverDt * (omQuick - s.wheelOmegaRadps[k]!) - r * fLow + brakeNm[k]!;
      // Stryker disable next-line ConditionalExpression,EqualityOperator,BlockStatement: shortcut: at low = have, or with the bound never firing, the long way gives want = have too (w ≥ low in floating point: r·F_x ≥ −r·F_max, the same ω*) and Sign(ω*) = Sign(τ)
      if (low >= have) {
        want[k] = have;
        spinSign[k] = sd;
        continue;
      }
    }
    SLIP_IO[0] = target;
    netTorqueForSlip(s, cfg, x, k);
    const omT = SLIP_IO[2]!;
    const sg = omT > 0 ? 1 : omT < 0 ? -1 : 0;
    const w = sd * (SLIP_IO[1]! + brakeNm[k]! * sg);
    spinSign[k] = sg;
    if (w < have) {
      // Stryker disable next-line EqualityOperator: at w = ±0 both give a zero want, and a want of −0 divides, compares and subtracts as 0 below
      want[k] = w > 0 ? w : 0;
      spinning = true;
    } else {
      want[k] = have;
    }
  }
  if (!spinning) return;
  const locked = cfg.params.drivetrain.differential === 'locked';
  if (locked) {
    // Stryker disable next-line EqualityOperator: share[4] is undefined, so the pass at k = 4 stops at the continue
    for (let k = 0; k < WHEEL_COUNT; k += 2) {
      // Stryker disable next-line ConditionalExpression,EqualityOperator: an undriven axle's two wants are 0, and pooled they stay 0
      if (!(share[k]! > 0)) continue;
      const pooled = 0.5 * (want[k]! + want[k + 1]!);
      want[k] = pooled;
      want[k + 1] = pooled;
    }
  }
  let need = 0;
  // Stryker disable next-line EqualityOperator: share[4] is undefined, so the pass at k = 4 stops at the continue
  for (let k = 0; k < WHEEL_COUNT; k++) {
    // Stryker disable next-line ConditionalExpression,EqualityOperator: an undriven wheel's q is 0/0 = NaN, and NaN > need is false
    if (!(share[k]! > 0)) continue;
    const q = want[k]! / share[k]!;
    // Stryker disable next-line EqualityOperator: at q = need it assigns an equal value
    if (q > need) need = q;
  }
  // Stryker disable next-line EqualityOperator: at need = |T| both branches are the same number
  const trimmed = need < absT ? need : absT;
  let active = 1 - trimmed / absT;
  // Stryker disable next-line EqualityOperator: share[4] is undefined, so the pass at k = 4 stops at the continue
  for (let k = 0; k < WHEEL_COUNT; k++) {
    // Stryker disable next-line ConditionalExpression,EqualityOperator: an undriven wheel gets Sign(τ)·T′·0, the ±0 of T's sign torques.ts and clutch.ts wrote (T·0), and extra = 0 − 0 brakes nothing
    if (!(share[k]! > 0)) continue;
    const dk = trimmed * share[k]!;
    driveNm[k] = sd * dk;
    const extra = dk - want[k]!;
    // Stryker disable next-line EqualityOperator: at extra = 0 it adds 0 to the brake, and its share 0/dk (0, or NaN at dk = 0) is not above the activity (≥ 0)
    if (!locked && extra > 0 && spinSign[k] === sd) {
      brakeNm[k] = brakeNm[k]! + extra;
      const a = extra / dk;
      // Stryker disable next-line EqualityOperator: at a = active it assigns an equal value
      if (a > active) active = a;
    }
  }
  x.wheelTorque = sd * trimmed;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: 0 ≤ active ≤ 1 always (0 ≤ T′ ≤ |T|, and extra ≤ dk as a want is ≥ 0), so the clamps never act
  s.tcsActive = active > 1 ? 1 : active < 0 ? 0 : active;
}
