/**
 * The Magic Formula tyre's relaxation of the slip angle per axle, and its low-speed carcass
 * damping (the model: magic-formula.ts mfWheel; docs/model.md#the-magic-formula-tyre).
 *
 * Numbers go in and out through module records (`relaxIn`, `damping`, the context's latRelax):
 * numbers passed to a call that is not inlined are boxed.
 */
import * as config from './config';
import * as magicFormula from './magic-formula';
import type { MfCurve } from './magic-formula';
import * as detMath from './det-math';

// Imports bound once to module constants (see step.ts).
const { DET_IO, atanIO: detAtanIO } = detMath;
const { GRAVITY_MPS2 } = config;
const { mfSlopeRatio, MF_IO } = magicFormula;

/**
 * relaxAxle's inputs: [0] q = tan α' at the start; [1] the axle's rolling speed, m/s; [2] σ, m;
 * [3] the slip floor, m/s; [4] dt, s; [5] Σ D and [6] Σ F_z of the axle, N.
 */
export const relaxIn = new Float64Array(7);

/**
 * carcassDamping's record: [0] out, N per m/s; in [1] D, N; [2] F_z, N; [3] σ, m; [4] the
 * wheel's rolling speed and [5] the slip floor, m/s.
 */
export const damping = new Float64Array(6);

/**
 * The relaxation of one axle's slip angle over a step, into out[at] (q_c), out[at + 1]
 * (g, s/m) and out[4 + at/2] (the axle's carcass damping), so that q' = q_c + g·v_across'.
 * q = tan α' is the transient slip (the contact point's); σ_e = σ·g'(α')/(B·C·(1 + q²)) is the
 * carcass's relaxation length at that slip (dy/dq of the deflection y = σ·g(α')/(B·C)).
 */
export function relaxAxle(curve: MfCurve, at: number, out: Float64Array): void {
  const q = relaxIn[0]!;
  const along = relaxIn[1]!;
  const sigma = relaxIn[2]!;
  const floor = relaxIn[3]!;
  const dt = relaxIn[4]!;
  DET_IO[0] = q;
  detAtanIO();
  MF_IO.slopeAt = DET_IO[0]!;
  mfSlopeRatio(curve);
  const se = (sigma * MF_IO.slopeRatio) / (1 + q * q);
  // Stryker disable next-line EqualityOperator: at along = ±0 only the sign of |along| = 0 changes, which adds and compares as 0 (dt·|v|, the damping's fade)
  const av = along < 0 ? -along : along;
  // At least the no-relaxation denominator dt·max(|v|, floor): σ → 0 gives that tyre back.
  const den0 = se + dt * av;
  const den1 = dt * floor;
  // Stryker disable next-line EqualityOperator: at den0 = den1 both branches are the same number
  const den = den0 > den1 ? den0 : den1;
  out[at] = (se * q) / den;
  out[at + 1] = dt / den;
  damping[1] = relaxIn[5]!;
  damping[2] = relaxIn[6]!;
  damping[3] = sigma;
  damping[4] = av;
  damping[5] = floor;
  carcassDamping(curve);
  out[4 + (at >> 1)] = damping[0]!;
}

/**
 * Low-speed carcass damping, N per m/s: the carcass is a spring of stiffness k = B·C·D/σ (its
 * slip stiffness over the relaxation length), on which the wheel's share of the car, F_z/g,
 * would rock for seconds after every stop with nothing but the step's numerical damping. Like
 * MF-Tyre's low-speed damping (Pacejka, "Tire and Vehicle Dynamics", §8.7) it is added below a
 * speed, here the slip floor, at its critical value 2·√(k·F_z/g) at rest, fading to 0 at the
 * floor, so that it never touches the tyre at speed; and never above B·C·D/floor, the damper the
 * tyre without relaxation is at rest (so that σ → 0 stays finite). In and out through `damping`.
 */
export function carcassDamping(curve: MfCurve): void {
  const frictionN = damping[1]!;
  const loadN = damping[2]!;
  const sigma = damping[3]!;
  const speed = damping[4]!;
  const floor = damping[5]!;
  const fade = 1 - speed / floor;
  // Stryker disable next-line EqualityOperator: at fade = 0 the damping below is 0·min(critical, B·C·D/floor) = 0, the minimum being finite (the floor is ≥ 0.05 m/s)
  if (fade <= 0) {
    damping[0] = 0;
    return;
  }
  // Never more than the no-relaxation tyre's own damper at rest, B·C·D/floor (the limit σ → 0).
  const slip = (curve.b * curve.c * frictionN) / floor;
  const critical =
    2 * Math.sqrt(((curve.b * curve.c * frictionN) / sigma) * (loadN / GRAVITY_MPS2));
  // Stryker disable next-line EqualityOperator: at critical = slip both branches are the same number
  damping[0] = fade * (critical < slip ? critical : slip);
}
