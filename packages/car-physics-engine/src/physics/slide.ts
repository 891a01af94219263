/**
 * The direction of a sliding tyre's force (docs/model.md#a-sliding-tyre).
 *
 * A contact patch that slides rubs against the road, and friction pushes against the patch's
 * sliding velocity: in Pacejka's brush model ("Tire and Vehicle Dynamics", ch. 3) the whole
 * patch slides from the peak of the force on, and the force of an isotropic tread then points
 * straight against the slip velocity (ω·r − v_x, v_y) of the wheel. The combined-slip laws of
 * both tyres (the lecture tyre's friction circle on (C_t·σ, C_a·α), the Magic Formula's
 * normalised slips (σ/σ_p, α/α_p)) weight the two slips by their own stiffnesses instead, which
 * is right in the adhesion region and wrong in a slide: a locked wheel would still push
 * sideways along its own axis, so steering would still turn a car whose four wheels are locked.
 *
 * So past the peak the force's direction is blended from the combined-slip law's towards the
 * sliding direction, with the weight
 *
 *   w = smoothstep((ρ − 1) / (SLIDE_FULL − 1)),   ρ = the combined slip over the peak's,
 *
 * 0 at the peak (ρ = 1: below it nothing changes, bit for bit), 1 from SLIDE_FULL times the
 * peak's slip on (a locked wheel, ρ ≈ 6–20, and a wheel spinning far past its peak). The
 * blend is smooth in ρ, so the force is continuous in the slips; the force's magnitude is the
 * combined-slip law's, so |F| ≤ μ(F_z)·F_z still holds. The blend takes a doubling of the slip
 * rather than switching at the peak, where the brush model puts it, so that the force does not
 * turn abruptly at the peak.
 */

/**
 * The combined slip, in multiples of the peak's, from which a tyre's force points fully
 * against its sliding velocity.
 */
export const SLIDE_FULL = 2;

/** The weight of the sliding direction at combined slip ρ (in peaks), 0…1: 0 up to the peak. */
export function slideWeight(rho: number): number {
  // Stryker disable next-line EqualityOperator: at ρ = 1, u = 0 and the smoothstep 0·0·3 is the 0 returned here
  if (!(rho > 1)) return 0;
  // Stryker disable next-line ArithmeticOperator: SLIDE_FULL − 1 = 1, and x/1 = x·1 exactly
  const u = (rho - 1) / (SLIDE_FULL - 1);
  // Stryker disable next-line EqualityOperator: at u = 1 the smoothstep is 1·1·(3 − 2) = 1
  return u >= 1 ? 1 : u * u * (3 - 2 * u);
}
