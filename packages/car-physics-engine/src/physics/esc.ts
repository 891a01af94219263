/**
 * Electronic stability control (beyond the lecture; `aids.esc`), a part of the aids stage
 * (aids.ts). It brakes single wheels to bring the yaw rate back to what the steering asks for.
 *
 * The yaw rate asked for is the linear bicycle model's steady-state one (e.g. Gillespie,
 * "Fundamentals of Vehicle Dynamics", SAE 1992, ch. 6; Rajamani, "Vehicle Dynamics and
 * Control", 2nd ed., Springer 2012, §8.2):
 *
 *   r_ref = v·δ / (L + K·v²),   K = (m/L)·(c/C_f − b/C_r)  (rad per m/s²),
 *
 * b, c the CG's distances to the front and rear axles, C_f, C_r the axles' cornering stiffnesses
 * at their static loads W_f = (c/L)·m·g, W_r = (b/L)·m·g: C = C_a·W on the lecture tyre (its
 * lateral force is C_a·W·α), C = B·C·μ(W/2)·W on the Magic Formula tyre (the curve's slope at
 * zero slip, B·C·D per tyre). On the lecture tyre K = (1/C_a,f − 1/C_a,r)/g. The tyres can hold
 * at most a_y = v·r = μ·g, so |r_ref| ≤ μ·g/v (and r_ref = ±μ·g/v past an oversteering car's
 * critical speed, where L + K·v² ≤ 0).
 *
 * With the error e = r − r_ref beyond the deadband d (`aids.escDeadbandRadps`), ESC asks for a
 * yaw moment against it and brakes one wheel by τ = G·(|e| − d) (G = `aids.escGainNmPerRadps`):
 * a braked wheel at y (left +) makes the moment −y·F_x, so the left wheels turn the car left and
 * the right ones right. Too much rotation (oversteer: r·e > 0, which includes the spin after the
 * steering is centred) brakes the outer front wheel: the front axle has grip to spare and the
 * rear's, already sliding, is not spent on braking. Too little (understeer) brakes the inner
 * rear wheel. The torque is capped at the wheel's ABS limit (abs.ts), so ESC never locks it.
 * Off below ESC_MIN_SPEED_MPS, going backwards, in the kinematic model and with rolling wheels.
 *
 * The test is FMVSS 126's sine with dwell (49 CFR 571.126; src/sim/sine-with-dwell.ts).
 */
import * as abs from './abs';
import * as config from './config';
import type { CarConfig } from './config';
import type { CarState } from './state';
import type { StepContext } from './step-context';

// Imports bound once to module constants (see step.ts).
const { FL, RL, GRAVITY_MPS2 } = config;
const { brakeLimitNm, writeBrakeLimit } = abs;

/** Below this forward speed ESC stays off, m/s. */
export const ESC_MIN_SPEED_MPS = 5;

/**
 * The yaw-rate reference and the error, through a record (no boxed returns): [0] r_ref, rad/s;
 * [1] the understeer gradient K, rad per m/s², of the config `kFor` (computed once per config:
 * a config is compiled anew whenever a parameter changes).
 */
export const ESC_IO = new Float64Array(2);
let kFor: CarConfig | null = null;

/**
 * The linear bicycle model's understeer gradient K of `cfg` into ESC_IO[1] and the yaw rate
 * r_ref it asks for at forward speed `x.vx` and wheel angle `x.delta` into ESC_IO[0], limited by
 * μ·g/v (see the module's comment).
 */
export function writeYawReference(cfg: CarConfig, x: StepContext): void {
  // Stryker disable next-line ConditionalExpression: computing K on every call gives the same number (it depends on the config alone)
  if (kFor !== cfg) writeUndersteerGradient(cfg);
  const t = cfg.params.tyres;
  const v = x.vx;
  const delta = x.delta;
  const rMax = (t.frictionCoefficient * GRAVITY_MPS2) / v;
  const den = cfg.wheelbaseM + ESC_IO[1]! * v * v;
  let ref = den > 0 ? (v * delta) / den : delta > 0 ? rMax : delta < 0 ? -rMax : 0;
  // Stryker disable next-line EqualityOperator: at ref = ±rMax the clamp gives the value it clamps
  ref = ref > rMax ? rMax : ref < -rMax ? -rMax : ref;
  ESC_IO[0] = ref;
}

/** K of `cfg` into ESC_IO[1] (see the module's comment). */
function writeUndersteerGradient(cfg: CarConfig): void {
  const p = cfg.params;
  const t = p.tyres;
  const b = p.chassis.cgToFrontAxleM;
  const c = p.chassis.cgToRearAxleM;
  const L = cfg.wheelbaseM;
  const wf = (cfg.weightN * c) / L;
  const wr = (cfg.weightN * b) / L;
  let cf: number;
  let cr: number;
  if (p.model.tyre === 'magicFormula') {
    // μ(F_z) = μ·max(0.2, 1 − k·(F_z − F_z0)/F_z0) at each tyre's static load (magic-formula.ts
    // loadSensitiveMu, written out: a call returning a number may box it).
    const bc = cfg.mfLat.b * cfg.mfLat.c;
    const z0 = t.nominalLoadN;
    const sf = 1 - (t.loadSensitivity * (wf / 2 - z0)) / z0;
    const sr = 1 - (t.loadSensitivity * (wr / 2 - z0)) / z0;
    // Stryker disable next-line EqualityOperator: at sf = 0.2 both branches are the same number
    cf = bc * t.frictionCoefficient * (sf > 0.2 ? sf : 0.2) * wf;
    // Stryker disable next-line EqualityOperator: at sr = 0.2 both branches are the same number
    cr = bc * t.frictionCoefficient * (sr > 0.2 ? sr : 0.2) * wr;
  } else {
    cf = t.corneringStiffnessFront * wf;
    cr = t.corneringStiffnessRear * wr;
  }
  ESC_IO[1] = (p.chassis.massKg / L) * (c / cf - b / cr);
  kFor = cfg;
}

/** ESC on x.brakeNm (after ABS); s.escActive 0…1 (see the module's comment). */
export function stageEsc(s: CarState, cfg: CarConfig, x: StepContext): void {
  if (!x.dynamic || !(x.vx > ESC_MIN_SPEED_MPS)) return;
  const a = cfg.params.aids;
  writeYawReference(cfg, x);
  const yr = x.yr;
  const e = yr - ESC_IO[0]!;
  // Stryker disable next-line EqualityOperator: at e = ±0 only the sign of |e| = 0 changes, and ±0 − deadband is not > 0 either way
  const ae = e < 0 ? -e : e;
  const over = ae - a.escDeadbandRadps;
  if (!(over > 0)) return;
  // The moment asked for turns against e: left wheels (+y) for e < 0, right ones for e > 0.
  // Stryker disable next-line EqualityOperator: e ≠ 0 here (|e| > deadband ≥ 0)
  const right = e > 0 ? 1 : 0;
  const oversteer = yr * e > 0;
  const k = (oversteer ? FL : RL) + right;
  const demand = a.escGainNmPerRadps * over;
  writeBrakeLimit(s, cfg, x, k);
  const room = brakeLimitNm[k]! - x.brakeNm[k]!;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: at demand = room both branches agree; a room ≤ 0 gives a torque ≤ 0, and the next line returns on it either way
  const torque = demand < room ? demand : room > 0 ? room : 0;
  if (!(torque > 0)) return;
  x.brakeNm[k] = x.brakeNm[k]! + torque;
  const grip = cfg.params.wheels.radiusM * x.frictionN[k]!;
  const share = grip > 0 ? torque / grip : 1;
  // Stryker disable next-line EqualityOperator: at share = 1 both branches are the same number
  s.escActive = share > 1 ? 1 : share;
}
