/**
 * Drawing between fixed steps ("Fix Your Timestep"): the car's pose at `alpha` ∈ [0, 1) between
 * the state of the step before and the state now (FixedStepLoop gives alpha).
 */

/** Where a car is drawn: position (m), heading (rad, not wrapped) and front wheel angle (rad). */
export interface Pose {
  /** World x (east) of the centre of gravity, m. */
  xM: number;
  /** World y (north) of the centre of gravity, m. */
  yM: number;
  /** Heading, rad, counter-clockwise from world +x; continuous (never wrapped), as the state's. */
  headingRad: number;
  /** Front wheel angle δ, rad (+ is left), as the state's steerAngleRad. */
  steerAngleRad: number;
}

/** A pose at the origin. */
export function createPose(): Pose {
  return { xM: 0, yM: 0, headingRad: 0, steerAngleRad: 0 };
}

/** Copies the pose of `s` (a car's state, or another pose) into `out`. */
export function poseOf(s: Readonly<Pose>, out: Pose): Pose {
  out.xM = s.xM;
  out.yM = s.yM;
  out.headingRad = s.headingRad;
  out.steerAngleRad = s.steerAngleRad;
  return out;
}

/**
 * `out` = prev + alpha·(next − prev), component by component. The heading is continuous (the
 * state never wraps it), so this never turns the long way round. Allocates nothing.
 */
export function lerpPose(
  prev: Readonly<Pose>,
  next: Readonly<Pose>,
  alpha: number,
  out: Pose,
): Pose {
  out.xM = prev.xM + alpha * (next.xM - prev.xM);
  out.yM = prev.yM + alpha * (next.yM - prev.yM);
  out.headingRad = prev.headingRad + alpha * (next.headingRad - prev.headingRad);
  out.steerAngleRad = prev.steerAngleRad + alpha * (next.steerAngleRad - prev.steerAngleRad);
  return out;
}
