/**
 * Differentials beyond the lecture's open one (`drivetrain.differential`): a locked axle, whose
 * two wheels turn as one, and a clutch-type limited-slip differential, which holds them
 * together while the torque difference that takes stays within preload + locking ratio ×
 * |input torque|, and otherwise lets them slip with that much difference.
 *
 * A locked axle is a constraint solved in the implicit step, not a stiff spring: both wheels
 * share one spin ω and one backward-Euler equation,
 *
 *   2·I_w·(ω' − ω̄)/dt = τ_in − r·(F_1(ω') + F_2(ω')) − τ_brake·Sign(ω'),
 *
 * (ω̄ the mean of the two spins at the start), monotone in ω' for both tyres (the lecture
 * tyre's force rises with slip; the MF tyre enters as its secant, clamped to its cap), so it
 * has one root, found by Newton kept in a bracket. For the body solve the pair is two tyres in
 * series with one shared spin: it adds Σ k_i·e_i·e_iᵀ − g·(Σ k_i·e_i)(Σ k_i·e_i)ᵀ to the
 * stiffness, g = r²/(2·I_w/dt + r²·Σ k_i), which is symmetric and positive semi-definite (by
 * Cauchy–Schwarz), so the step stays dissipative (body-solve.ts).
 */
import type { CarConfig } from './config';
import type { CarState } from './state';
import type { StepContext } from './step-context';

/** Results of the axle solve: the axle is held together, or its wheels go their own ways. */
export const AXLE_LOCKED = 0;
export const AXLE_SLIPS = 1;

/**
 * One wheel's longitudinal force at spin ω = io[2] (rad/s) with wheel radius r = io[3] (m), and
 * dF/dω: into io[0], io[1]. Numbers go in and out through the record, not as arguments or
 * returns, which would be boxed on the heap where the call is not inlined.
 */
const io = new Float64Array(4);

function tyreForce(x: StepContext, k: number): void {
  const om = io[2]!;
  const r = io[3]!;
  const u = om * r - x.groundSpeed[k]!;
  if (x.mfTyre) {
    const f = x.mfFc[k]! + x.mfK[k]! * u;
    const cap = x.mfCap[k]!;
    if (f > cap) {
      io[0] = cap;
      io[1] = 0;
    } else if (f < -cap) {
      io[0] = -cap;
      io[1] = 0;
    } else {
      io[0] = f;
      io[1] = x.mfK[k]! * r;
    }
    return;
  }
  // The lecture tyre: F = μ·W·s_x/max(1, |s|) on the friction circle, or clamped (tyre.ts).
  const a = x.aSlip[k]!;
  const fmax = x.fmaxN[k]!;
  const sx = a * u;
  const sy = x.sySlip[k]!;
  const sy2 = sy * sy;
  const m2 = sx * sx + sy2;
  // Stryker disable next-line ConditionalExpression: the shortcut for a tyre sliding straight on: the general branch gives μW·s_x/√(s_x²) = ±μW (√(x²) = |x| in IEEE arithmetic) and the slope μW·a·r·0/… = 0, the same numbers
  if (sy2 === 0 && !(m2 <= 1)) {
    // Stryker disable next-line EqualityOperator: sliding straight on, |s_x| > 1 here, so s_x ≠ 0
    io[0] = sx > 0 ? fmax : -fmax;
    io[1] = 0;
  } else if (m2 > 1) {
    const m = Math.sqrt(m2);
    io[0] = (fmax * sx) / m;
    io[1] = (fmax * a * r * sy2) / (m2 * m);
  } else {
    io[0] = fmax * sx;
    io[1] = fmax * a * r;
  }
}

/**
 * Solves driven axle `axle` (0 front: wheels 0, 1; 1 rear: wheels 2, 3) as one, after each
 * wheel was solved on its own (wheels.ts). Locked: both wheels get the shared spin and their
 * forces, x.pairOn[axle] = 1, and returns AXLE_LOCKED. Limited slip past its bound: writes the
 * two wheels' drive torques with the bound's difference into x.driveNm and returns AXLE_SLIPS,
 * for the caller to solve them again on their own.
 */
export function solveAxle(s: CarState, cfg: CarConfig, x: StepContext, axle: number): number {
  const p = cfg.params;
  const r = p.wheels.radiusM;
  const k1 = 2 * axle;
  const k2 = k1 + 1;
  // Both wheels of an axle have the same drive share, so the same inertia in the solve: I_w, or
  // with a locked clutch I_w + their share of the engine's (clutch.ts, x.wheelInertia).
  const iOverDt = x.wheelInertia[k1]! / x.dt;
  const tIn = x.driveNm[k1]! + x.driveNm[k2]!;
  const tb = x.brakeNm[k1]! + x.brakeNm[k2]!;
  const w01 = x.omega0[k1]!;
  const w02 = x.omega0[k2]!;
  // h(ω) = 2·I/dt·ω + r·ΣF(ω) − (τ_in + I/dt·(ω1 + ω2)); the brake holds the pair at 0 if it can.
  const base = tIn + iOverDt * (w01 + w02);
  io[2] = 0;
  io[3] = r;
  tyreForce(x, k1);
  const f01 = io[0]!;
  x.restSlope[k1] = io[1]! / r;
  tyreForce(x, k2);
  const f02 = io[0]!;
  x.restSlope[k2] = io[1]! / r;
  const h0 = r * (f01 + f02) - base;
  let held = false;
  let om = 0;
  if (tb > 0 && h0 <= tb && h0 >= -tb) {
    held = true;
  } else {
    // Stryker disable next-line ConditionalExpression,EqualityOperator,UnaryOperator: `forward` is read only with a brake (after a `tb > 0` test) that does not hold, |h0| > τ_b: there h0 < −τ_b, h0 ≤ −τ_b and h0 < +τ_b agree
    const forward = !(tb > 0) || h0 < -tb;
    // Stryker disable next-line ConditionalExpression,EqualityOperator: without a brake τ_b = 0 (never negative), and base ± 0 is base
    const rhs = base + (tb > 0 ? (forward ? -tb : tb) : 0);
    // Bracket: |ΣF| ≤ Σ F_max (the MF cap or μ·W).
    const fm = x.mfTyre ? x.mfCap[k1]! + x.mfCap[k2]! : x.fmaxN[k1]! + x.fmaxN[k2]!;
    const two = 2 * iOverDt;
    let lo = (rhs - r * fm) / two;
    let hi = (rhs + r * fm) / two;
    // Stryker disable next-line ConditionalExpression,EqualityOperator: search cost: the clamp at 0 only narrows a bracket around a root strictly above 0 (20,000 axles, same root to 1e-8; equivalent-mutants.md)
    if (tb > 0 && forward && lo < 0) lo = 0;
    // Stryker disable next-line ConditionalExpression,EqualityOperator: search cost: the clamp at 0 only narrows a bracket around a root strictly below 0 (20,000 axles, same root to 1e-8)
    if (tb > 0 && !forward && hi > 0) hi = 0;
    // Stryker disable next-line ConditionalExpression,EqualityOperator: never true: unbraked r·ΣF_max ≥ 0; braked forward h(0) < −τ_b gives rhs > r·ΣF(0) ≥ −r·ΣF_max, so hi > 0 = lo; reversing the mirror (dead code)
    if (hi < lo) hi = lo;
    om = 0.5 * (w01 + w02);
    // Stryker disable ConditionalExpression,EqualityOperator: at om = lo or hi the clamp assigns the same value; search cost: a start above hi left unclamped is bisected at once (20,000 axles, same root)
    if (om < lo) om = lo;
    else if (om > hi) om = hi;
    // Stryker restore ConditionalExpression,EqualityOperator
    // Stryker disable next-line ArithmeticOperator: search cost: the first step's limit for the halving test (20,000 axles, same root to 1e-8)
    let lastStep = hi - lo;
    // Stryker disable next-line EqualityOperator,UpdateOperator: search cost: the iteration cap, which the tolerances reach first (20,000 axles, same root to 1e-8)
    for (let iter = 0; iter < 60; iter++) {
      io[2] = om;
      tyreForce(x, k1);
      let g = two * om + r * io[0]! - rhs;
      let slope = two + r * io[1]!;
      tyreForce(x, k2);
      g += r * io[0]!;
      slope += r * io[1]!;
      // Stryker disable next-line ConditionalExpression: g = 0 gives dOm = 0, and the converged branch below subtracts 0 and stops
      if (g === 0) break;
      // Stryker disable next-line EqualityOperator: g = 0 has stopped at the `g === 0` test
      if (g > 0) hi = om;
      else lo = om;
      const dOm = g / slope;
      // Stryker disable next-line ConditionalExpression,EqualityOperator,UnaryOperator: search cost: the tolerance's scale 1 + |ω| for ω < 0, smaller or negative (no early stop; the bracket's test ends it); 20,000 axles
      const scale = 1 + (om < 0 ? -om : om);
      // Stryker disable next-line EqualityOperator,ArithmeticOperator: search cost: a stricter Newton stop (20,000 axles, same root to 1e-8)
      if (dOm <= 1e-9 * scale && dOm >= -1e-9 * scale) {
        om -= dOm;
        break;
      }
      let next = om - dOm;
      // Stryker disable next-line LogicalOperator,ConditionalExpression,EqualityOperator,UnaryOperator: search cost: the bisection guard, weaker or stronger (its mutants that change the answer, 3,000 to 5,000 of 20,000 axles, are killed); same root to 1e-8
      if (!(next > lo && next < hi) || 2 * (dOm < 0 ? -dOm : dOm) > lastStep) {
        next = 0.5 * (lo + hi);
      }
      // Stryker disable next-line ConditionalExpression,EqualityOperator,ArithmeticOperator: search cost: the last step's size, read only by the halving test (20,000 axles, same root to 1e-8)
      lastStep = next > om ? next - om : om - next;
      om = next;
      // Stryker disable next-line ConditionalExpression,EqualityOperator,ArithmeticOperator: search cost: the bracket's stop, stricter or gone (Newton's stop or the cap ends it); 20,000 axles, same root
      if (hi - lo <= 1e-13 * scale) break;
    }
    // Stryker disable next-line ConditionalExpression,EqualityOperator: a guard that never acted: the bracket is clamped at 0 and Newton's last step is below 1e-9·(1 + |ω|); no test and none of 12,000 pairs braked within 1e-15..1e-9 of their hold crossed 0
    if (tb > 0 && (forward ? om < 0 : om > 0)) om = 0;
  }

  // Each wheel's share of the input torque that holds the pair together: what its spin, tyre
  // and brake take (t1 + t2 = τ_in); the limited-slip differential checks t1 − t2 against its
  // bound.
  io[2] = om;
  tyreForce(x, k1);
  const f1 = io[0]!;
  const d1 = io[1]!;
  tyreForce(x, k2);
  const f2 = io[0]!;
  const d2 = io[1]!;
  if (!held && p.drivetrain.differential === 'limitedSlip') {
    // Stryker disable next-line ConditionalExpression,EqualityOperator: differ only at a spin of exactly 0, which a brake that does not hold never leaves (the root is strictly on its side), and without a brake the term is ±0
    const b1 = x.brakeNm[k1]! * (om > 0 ? 1 : om < 0 ? -1 : 0);
    // Stryker disable next-line ConditionalExpression,EqualityOperator: differ only at a spin of exactly 0, which a brake that does not hold never leaves (the root is strictly on its side), and without a brake the term is ±0
    const b2 = x.brakeNm[k2]! * (om > 0 ? 1 : om < 0 ? -1 : 0);
    const t1 = iOverDt * (om - w01) + r * f1 + b1;
    const t2 = iOverDt * (om - w02) + r * f2 + b2;
    const diff = t1 - t2;
    // Stryker disable next-line EqualityOperator: |±0| is 0 either way
    const bound = p.drivetrain.lsdPreloadNm + p.drivetrain.lsdLockingRatio * (tIn < 0 ? -tIn : tIn);
    if (diff > bound || diff < -bound) {
      // The clutches slip: they carry their bound, from the faster wheel to the slower.
      // Stryker disable next-line EqualityOperator: |diff| > bound ≥ 0 here, so diff ≠ 0
      const half = 0.5 * (diff > 0 ? bound : -bound);
      x.driveNm[k1] = 0.5 * tIn + half;
      x.driveNm[k2] = 0.5 * tIn - half;
      return AXLE_SLIPS;
    }
    x.driveNm[k1] = t1;
    x.driveNm[k2] = t2;
  } else if (!held) {
    // Stryker disable next-line ConditionalExpression,EqualityOperator: differ only at a spin of exactly 0, which a brake that does not hold never leaves (the root is strictly on its side), and without a brake the term is ±0
    x.driveNm[k1] = iOverDt * (om - w01) + r * f1 + x.brakeNm[k1]! * (om > 0 ? 1 : om < 0 ? -1 : 0);
    x.driveNm[k2] = tIn - x.driveNm[k1]!;
  }

  // The pair's outputs, and its stiffness for the body solve (the secant F/u, or the tangent
  // where u = 0, as for a single wheel; the MF tyre with relaxation is affine: its tangent).
  s.wheelOmegaRadps[k1] = om;
  s.wheelOmegaRadps[k2] = om;
  x.forceLong[k1] = held ? f01 : f1;
  x.forceLong[k2] = held ? f02 : f2;
  const u1 = om * r - x.groundSpeed[k1]!;
  const u2 = om * r - x.groundSpeed[k2]!;
  const kk1 = x.relax ? d1 / r : u1 > 1e-9 || u1 < -1e-9 ? f1 / u1 : d1 / r;
  const kk2 = x.relax ? d2 / r : u2 > 1e-9 || u2 < -1e-9 ? f2 / u2 : d2 / r;
  x.longC[k1] = kk1;
  x.longC[k2] = kk2;
  x.wheelResp[k1] = 0;
  x.wheelResp[k2] = 0;
  // Were the pair held at ω = 0 later in the body solve: the forces there.
  x.restForce[k1] = f01;
  x.restForce[k2] = f02;
  if (!x.mfTyre) {
    // The lecture tyre's demand at the shared spin (on the circle, with the lateral share).
    const sx1 = x.aSlip[k1]! * u1;
    const sx2 = x.aSlip[k2]! * u2;
    const sy1 = x.sySlip[k1]!;
    const sy2 = x.sySlip[k2]!;
    if (p.model.frictionCircle) {
      s.gripDemand[k1] = Math.sqrt(sx1 * sx1 + sy1 * sy1);
      s.gripDemand[k2] = Math.sqrt(sx2 * sx2 + sy2 * sy2);
    } else {
      // Without the circle the demand is the lateral one alone (tyre.ts).
      const l1 = x.lateralDemand[k1]!;
      const l2 = x.lateralDemand[k2]!;
      s.gripDemand[k1] = l1 < 0 ? -l1 : l1;
      // Stryker disable next-line EqualityOperator: |±0| is 0 either way
      s.gripDemand[k2] = l2 < 0 ? -l2 : l2;
    }
  }
  if (held) {
    x.pairOn[axle] = 0;
    return AXLE_LOCKED;
  }
  x.pairOn[axle] = 1;
  x.pairDen[axle] = 2 * iOverDt + r * r * (kk1 + kk2);
  return AXLE_LOCKED;
}
