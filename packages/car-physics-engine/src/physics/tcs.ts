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
  const sd = total > 0 ? 1 : -1;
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
  for (let k = 0; k < WHEEL_COUNT; k++) {
    want[k] = 0;
    spinSign[k] = 0;
    if (!(share[k]! > 0)) continue;
    // A quick bound first: the tyre force at the target is at least −F_max (at least 0 on the
    // lecture tyre, whose force has the sign of its slip), so τ_want ≥ I/dt·(ω* − ω) − r·F_max
    // + τ_brake. A wheel whose torque is below that cannot pass the target this step.
    const v = x.groundSpeed[k]!;
    const d = v > floor ? v : v < -floor ? -v : floor;
    const have = sd * driveNm[k]!;
    const omQuick = (v + target * d) / r;
    if (omQuick * sd > 0) {
      const fLow = x.mfTyre ? x.frictionN[k]! : 0;
      const low = sd * iOverDt * (omQuick - s.wheelOmegaRadps[k]!) - r * fLow + brakeNm[k]!;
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
      want[k] = w > 0 ? w : 0;
      spinning = true;
    } else {
      want[k] = have;
    }
  }
  if (!spinning) return;
  const locked = cfg.params.drivetrain.differential === 'locked';
  if (locked) {
    for (let k = 0; k < WHEEL_COUNT; k += 2) {
      if (!(share[k]! > 0)) continue;
      const pooled = 0.5 * (want[k]! + want[k + 1]!);
      want[k] = pooled;
      want[k + 1] = pooled;
    }
  }
  let need = 0;
  for (let k = 0; k < WHEEL_COUNT; k++) {
    if (!(share[k]! > 0)) continue;
    const q = want[k]! / share[k]!;
    if (q > need) need = q;
  }
  const trimmed = need < absT ? need : absT;
  let active = 1 - trimmed / absT;
  for (let k = 0; k < WHEEL_COUNT; k++) {
    if (!(share[k]! > 0)) continue;
    const dk = trimmed * share[k]!;
    driveNm[k] = sd * dk;
    const extra = dk - want[k]!;
    if (!locked && extra > 0 && spinSign[k] === sd) {
      brakeNm[k] = brakeNm[k]! + extra;
      const a = extra / dk;
      if (a > active) active = a;
    }
  }
  x.wheelTorque = sd * trimmed;
  s.tcsActive = active > 1 ? 1 : active < 0 ? 0 : active;
}
