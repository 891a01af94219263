/**
 * The tyre: longitudinal force from slip ratio, lateral force from slip angle, their
 * combination, and the implicit wheel-spin update.
 *
 * Both forces are linear in slip and saturate at μ·W (docs/model.md#errata-and-sources, erratum 1:
 * the
 * lecture's `max(6000, C·s)` is meant as a clamp that scales with load). With the demands
 * written as fractions of the friction limit,
 *
 *   s_x = C_t·σ / μ,   s_y = C_a·α / μ,
 *
 * the lecture's independent model is F_x = μ·W·clamp(s_x, −1, 1), F_y = −μ·W·clamp(s_y, −1, 1),
 * and the friction circle (when on) scales the demand vector back to the circle instead:
 * F = μ·W·s / max(1, |s|) with |s| = √(s_x² + s_y²), so that |F| ≤ μ·W in every direction.
 */

/**
 * Longitudinal tyre force, N, for a longitudinal demand `sx`, a lateral demand `sy` (both as
 * fractions of μ·W), a load `loadN` and friction `mu`.
 */
export function longForceN(
  sx: number,
  sy: number,
  loadN: number,
  mu: number,
  circle: boolean,
): number {
  if (circle) {
    const m = Math.sqrt(sx * sx + sy * sy);
    // Stryker disable next-line EqualityOperator: at |s| = 1 both branches give μW·s_x (divided by m = 1 or not)
    return m > 1 ? (mu * loadN * sx) / m : mu * loadN * sx;
  }
  // Stryker disable next-line EqualityOperator: at s_x = ±1 the clamp returns ±1, which is s_x itself
  return mu * loadN * (sx > 1 ? 1 : sx < -1 ? -1 : sx);
}

/**
 * Lateral secant stiffness K, N/rad, so that the lateral force is F_y = −K·α. It equals the
 * linear stiffness C_a·W while the tyre grips and falls as 1/|s| once it saturates:
 * K = C_a·W / max(1, |s|), with |s| the combined demand (or |s_y| without the circle).
 */
export function lateralStiffnessNPerRad(
  corneringStiffness: number,
  loadN: number,
  demand: number,
): number {
  // Stryker disable next-line EqualityOperator: at demand = 1 dividing by demand or by 1 gives the same K
  return (corneringStiffness * loadN) / (demand > 1 ? demand : 1);
}

/** Inputs and outputs of one wheel's spin update (reused; see `solveWheelOmega`). */
export interface WheelSolve {
  /** Wheel spin at the start of the step, rad/s. */
  omegaRadps: number;
  /** Contact-patch speed along the wheel's heading, m/s. */
  groundSpeedMps: number;
  /** Denominator of the slip ratio, max(|groundSpeed|, floor), m/s. */
  slipDenomMps: number;
  /** Vertical load, N. */
  loadN: number;
  /** Lateral demand s_y of this wheel (fraction of μ·W). */
  lateralDemand: number;
  /** Drive torque on the wheel, N·m (signed). */
  driveNm: number;
  /** Brake torque available, N·m (≥ 0; opposes the spin, never reverses it). */
  brakeNm: number;
  /** Wheel radius r, m. */
  radiusM: number;
  /** The spin inertia over the step, I_w/dt, kg·m²/s. */
  inertiaPerStep: number;
  /** The lecture tyre's slip gain a = C_t/(max(|v|, floor)·μ), so that s_x = a·(ω·r − v), s/m. */
  slipGain: number;
  /** Friction coefficient μ; friction circle on. */
  mu: number;
  circle: boolean;
  /**
   * The Magic Formula tyre past its peak turns its force towards the sliding velocity
   * (slide.ts): the friction circle is on and the lateral model has tyre forces.
   */
  slideBlend: boolean;
  /** The contact patch's velocity across the wheel (its own, not the axle centre's), m/s. */
  patchLatMps: number;
  /** Time step, s. */
  dt: number;
  /** Out: the wheel's spin at the end of the step, rad/s. */
  omegaOutRadps: number;
  /** Out: the longitudinal tyre force at that spin, N. */
  forceN: number;
  /** Out: the tyre's demand as a fraction of μ·W (combined with the lateral one on the circle). */
  demand: number;

  /** Out: ∂F_x/∂(ω·r) at the solution, N per m/s (0 where the tyre slides straight on). */
  slopeNPerMps: number;
  /** Out: the tyre force and ∂F_x/∂(ω·r) were the wheel held at ω = 0, N and N per m/s. */
  forceAtRestN: number;
  slopeAtRestNPerMps: number;
  /** Out: true when the brake holds the wheel at ω = 0. */
  held: boolean;

  // Magic Formula tyre only (magic-formula.ts `mfWheel`).
  /** Slip angle of the wheel's axle, rad. */
  slipAngleRad: number;
  /** D = μ(F_z)·F_z, the tyre's friction limit at its load, N. */
  frictionN: number;
  /** Out: lateral secant G_y, N/rad (F_y = −G_y·α). */
  latSecantNPerRad: number;
  /** Relaxation length σ, m (0: off); the transient slip ratio at the start of the step. */
  relaxLengthM: number;
  relaxSlip: number;
  /** The slip speed floor, m/s. */
  floorMps: number;
  /** Low-speed carcass damping on the slip velocity (with relaxation), N per m/s. */
  dampNsPerM: number;
  /** Out (MF tyre): the force as clamp(mfFc + mfK·u, ±mfCap), u = ω·r − v: N, N per m/s, N. */
  mfK: number;
  mfFc: number;
  mfCap: number;
  /** Out: the transient slip's update q' = relaxQc + relaxGain·u' (u' = ω'·r − v', m/s). */
  relaxQc: number;
  relaxGain: number;
}

/**
 * One backward-Euler step of a wheel's spin (docs/model.md#errata-and-sources, errata 2, 8):
 *
 *   I_w·(ω' − ω)/dt = τ_drive − r·F_x(ω') − τ_brake·Sign(ω')
 *
 * F_x rises monotonically with ω (the slip ratio does), so the left side minus the right side
 * is strictly increasing in ω' and has exactly one root. The brake is Coulomb friction: if it
 * can hold the wheel at ω' = 0 it does (a locked wheel), otherwise it opposes the spin with its
 * full torque. Because the slip is taken at the end of the step, the update is stable for any
 * dt, however stiff the tyre (the explicit step needs λ·dt < 2 with λ = C_t·W·r²/(I_w·|v|)).
 * The root is found by a Newton iteration kept inside a bracket (bisection when it leaves it).
 *
 * Writes ω' (rad/s) to `w.omegaOutRadps`. Everything goes in and out through `w`, so that the
 * call passes no unboxed numbers (which would allocate when the call is not inlined).
 */
export function solveWheelOmega(w: WheelSolve): void {
  const r = w.radiusM;
  const mu = w.mu;
  const circle = w.circle;
  const w0 = w.omegaRadps;
  const v = w.groundSpeedMps;
  const sy = circle ? w.lateralDemand : 0;
  const sy2 = sy * sy;
  const drive = w.driveNm;
  const iOverDt = w.inertiaPerStep;
  const fmax = mu * w.loadN; // μ·W, N
  const rfmax = r * fmax;
  // s_x = a·(ω·r − v), a = C_t/(d·μ);  F_x = μ·W·s_x / max(1, |s|)  (|s|² = s_x² + s_y²)
  const a = w.slipGain;
  const grip = fmax * a; // ∂F_x/∂(ω·r) while the tyre grips

  // With a brake on, h(0) = −I/dt·ω0 + r·F_x(0) − τ_drive decides: it holds the wheel if it
  // can, else it opposes the spin with its full torque (h(0) < −τ_b means ω' > 0).
  const tb = w.brakeNm;
  let om = 0;
  let target = 0;
  // Stryker disable next-line BooleanLiteral: `forward` is set again below whenever τ_b > 0 and read only after a `tb > 0` test
  let forward = true;
  w.held = false;
  w.forceAtRestN = 0;
  w.slopeAtRestNPerMps = 0;
  if (tb > 0) {
    const sx0 = -a * v;
    const m0sq = sx0 * sx0 + sy2;
    // Stryker disable next-line ConditionalExpression,EqualityOperator: √(s_x²) = |s_x| in IEEE arithmetic (|s_x(0)| ≤ C_t/μ, far from overflow; an underflowed 0 is read only as m0 > 1, false either way); |−0| = |+0|
    const m0 = sy2 === 0 ? (sx0 < 0 ? -sx0 : sx0) : Math.sqrt(m0sq);
    // Stryker disable next-line EqualityOperator: at |s| = 1 or s_x = ±1 the two branches give the same number (s_x/1, or the clamp's ±1 = s_x)
    const f0 = circle ? (m0 > 1 ? sx0 / m0 : sx0) : sx0 > 1 ? 1 : sx0 < -1 ? -1 : sx0;
    const h0 = -iOverDt * w0 + rfmax * f0 - drive;
    w.forceAtRestN = fmax * f0;
    w.slopeAtRestNPerMps = m0sq <= 1 ? grip : circle ? (grip * sy2) / (m0sq * m0) : 0;
    if (h0 <= tb && h0 >= -tb) w.held = true;
    // Stryker disable next-line EqualityOperator,UnaryOperator: `forward` is read only when the brake does not hold, i.e. |h0| > τ_b: there h0 < −τ_b, h0 ≤ −τ_b and h0 < +τ_b agree
    forward = h0 < -tb;
    target = forward ? -tb : tb;
  }
  if (w.held) {
    w.slopeNPerMps = w.slopeAtRestNPerMps;
  } else {
    // Solve h(ω) = target ⇔ I/dt·ω + r·F_x(ω) = rhs.
    const rhs = target + drive + iOverDt * w0;
    // Grip (|s| ≤ 1): F_x is linear in ω, so the root has a closed form.
    const lin = (rhs + rfmax * a * v) / (iOverDt + rfmax * a * r);
    const sxLin = a * (lin * r - v);
    // Stryker disable EqualityOperator,ConditionalExpression: search cost: at |s| = 1 exactly, or sliding straight on, the Newton branch (its residual then linear, F = ±μW) ends on the closed form's root, slope 0 (20,000 wheels)
    if (sxLin * sxLin + sy2 <= 1) {
      w.slopeNPerMps = grip;
      om = lin;
    } else if (sy2 === 0) {
      // Stryker restore EqualityOperator,ConditionalExpression
      // Sliding straight on (no lateral share): F_x = ±μ·W, again a closed form.
      w.slopeNPerMps = 0;
      // Stryker disable next-line EqualityOperator: sliding straight on, |s_x| > 1, so s_x ≠ 0
      om = (rhs - (sxLin > 0 ? rfmax : -rfmax)) / iOverDt;
    } else {
      // Sliding with a lateral share: Newton on I/dt·ω + r·μ·W·s_x/|s| = rhs, which is smooth
      // and increasing; the inertia term dominates, so from the old spin's force it takes two
      // or three steps. Kept inside the bracket |F_x| ≤ μ·W (bisection if a step leaves it).
      let lo = (rhs - rfmax) / iOverDt;
      let hi = (rhs + rfmax) / iOverDt;
      // Stryker disable ConditionalExpression,BlockStatement: search cost: a bracket not clamped at 0 by a forward or a reversing brake still holds the one root, on the brake's side of 0 (20,000 wheels, equivalent-mutants.md)
      if (tb > 0 && forward) {
        // Stryker disable next-line ConditionalExpression,EqualityOperator: search cost: the clamp of lo at 0 only narrows a bracket around a root above 0 (20,000 wheels, same root to 1e-8)
        if (lo < 0) lo = 0;
        // Stryker disable next-line ConditionalExpression,EqualityOperator: never true: h(0) < −τ_b gives rhs > r·F(0) ≥ −r·μW, so hi > 0 = lo: dead code, as differential.ts's
        if (hi < lo) hi = lo;
      } else if (tb > 0) {
        // Stryker restore ConditionalExpression,BlockStatement
        // Stryker disable next-line ConditionalExpression,EqualityOperator: search cost: the clamp of hi at 0 only narrows a bracket around a root below 0 (20,000 wheels, same root to 1e-8)
        if (hi > 0) hi = 0;
        // Stryker disable next-line ConditionalExpression,EqualityOperator: never true: h(0) > τ_b gives rhs < r·F(0) ≤ r·μW, so lo < 0 = hi: dead code, the forward case's mirror
        if (lo > hi) lo = hi;
      }
      const sxOld = a * (w0 * r - v);
      // Stryker disable next-line ArithmeticOperator: search cost: only the start's value; the bracketed Newton ends on the same root (20,000 wheels, to 1e-8)
      const mOld = Math.sqrt(sxOld * sxOld + sy2);
      // Stryker disable next-line ArithmeticOperator,ConditionalExpression,EqualityOperator: search cost: only the start's value, clamped into the bracket next (20,000 wheels, same root to 1e-8)
      om = (rhs - (rfmax * sxOld) / (mOld > 1 ? mOld : 1)) / iOverDt;
      // Stryker disable ConditionalExpression,EqualityOperator: search cost: a start outside the bracket left there is moved by the first bisection instead (20,000 wheels, same root)
      if (om < lo) om = lo;
      else if (om > hi) om = hi;
      // Stryker restore ConditionalExpression,EqualityOperator
      let slope = iOverDt;
      // Stryker disable next-line ArithmeticOperator: search cost: the first step's limit for the halving test (20,000 wheels, same root to 1e-8)
      let lastStep = hi - lo;
      // Stryker disable next-line EqualityOperator,UpdateOperator: search cost: the iteration cap, which the tolerances reach first (20,000 wheels, same root to 1e-8)
      for (let iter = 0; iter < 50; iter++) {
        const sx = a * (om * r - v);
        const m2 = sx * sx + sy2;
        let g: number;
        // Stryker disable next-line ConditionalExpression,EqualityOperator: search cost: the residual inside the circle, where the root is not (its slip is outside); same root on 20,000 wheels
        if (m2 > 1) {
          const m = Math.sqrt(m2);
          g = iOverDt * om + (rfmax * sx) / m - rhs;
          slope = iOverDt + (rfmax * a * r * sy2) / (m2 * m);
        } else {
          // Stryker disable next-line ArithmeticOperator: search cost: the residual inside the circle, where the root is not; the bracket still closes on it (20,000 wheels)
          g = iOverDt * om + rfmax * sx - rhs;
          // Stryker disable next-line ArithmeticOperator: search cost: Newton's slope inside the circle, where the root is not (20,000 wheels, same root to 1e-8)
          slope = iOverDt + rfmax * a * r;
        }
        // Stryker disable next-line ConditionalExpression: g = 0 gives dOm = 0, and the converged branch below subtracts 0 and stops
        if (g === 0) break;
        // Stryker disable next-line EqualityOperator: g = 0 has stopped at the `g === 0` test
        if (g > 0) hi = om;
        else lo = om;
        const dOm = g / slope;
        // Stryker disable next-line ArithmeticOperator,ConditionalExpression,EqualityOperator,UnaryOperator: search cost: the tolerances' scale 1 + |ω|, tighter or looser; the same root to 1e-8 on 20,000 wheels
        const scale = 1 + (om < 0 ? -om : om);
        // Newton converges quadratically and I/dt dominates the slope, so once a step is below
        // 1e-7 of the spin the root after it is exact to ~1e-14: take it and stop.
        // Stryker disable next-line ConditionalExpression,EqualityOperator,ArithmeticOperator,UnaryOperator,BlockStatement: search cost: the Newton stop, stricter or gone (the bracket's stop or the cap ends it); same root to 1e-8 on 20,000 wheels
        if (dOm <= 1e-7 * scale && dOm >= -1e-7 * scale) {
          om -= dOm;
          break;
        }
        let next = om - dOm;
        // Bisect when Newton leaves the bracket, or when it fails to halve its last step: the
        // curve's kink at the friction circle can trap Newton in a 2-cycle inside the bracket
        // (seen: 30.6 ↔ 62.7 rad/s on a braked, lifted wheel), which would end on a non-root.
        // Stryker disable next-line LogicalOperator,ConditionalExpression,EqualityOperator,UnaryOperator: search cost: the bisection guard, weaker or stronger; same root to 1e-8 on 20,000 wheels
        if (!(next > lo && next < hi) || 2 * (dOm < 0 ? -dOm : dOm) > lastStep) {
          next = 0.5 * (lo + hi);
        }
        // Stryker disable next-line EqualityOperator,ArithmeticOperator: search cost: the last step's size, read only by the halving test (20,000 wheels, same root)
        lastStep = next > om ? next - om : om - next;
        om = next;
        // Stryker disable next-line ConditionalExpression,EqualityOperator,ArithmeticOperator: search cost: the bracket's stop, stricter or gone (Newton's stop ends it); same root on 20,000 wheels
        if (hi - lo <= 1e-12 * scale) break;
      }
      w.slopeNPerMps = (slope - iOverDt) / (r * r);
    }
    // The brake never reverses a wheel: rounding may not flip the sign of the root.
    // Stryker disable next-line ConditionalExpression,EqualityOperator: a guard that never acted: the search stays on the brake's side (bracket clamped at 0), on every test and 12,000 wheels braked within 1e-15..1e-9 of their hold
    if (tb > 0 && (forward ? om < 0 : om > 0)) om = 0;
  }
  const sx = a * (om * r - v);
  w.omegaOutRadps = om;
  // longForceN(sx, sy, W, μ, circle) written out, with one square root for the force and the
  // demand (none without a lateral share: √(s_x²) = |s_x|), as the hot step wants.
  // Stryker disable next-line EqualityOperator: |−0| and |+0| differ only in the zero's sign, which compares and adds alike
  const m = sy2 === 0 ? (sx < 0 ? -sx : sx) : Math.sqrt(sx * sx + sy2);
  w.forceN = circle
    ? // Stryker disable next-line EqualityOperator: at |s| = 1 both branches give μW·s_x
      m > 1
      ? (fmax * sx) / m
      : fmax * sx
    : // Stryker disable next-line EqualityOperator: at s_x = ±1 the clamp returns ±1, which is s_x itself
      fmax * (sx > 1 ? 1 : sx < -1 ? -1 : sx);
  w.demand = circle ? m : Math.abs(w.lateralDemand);
}
