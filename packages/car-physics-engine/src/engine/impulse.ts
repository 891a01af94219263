/**
 * An impulse on the car from outside (a game's collision): J (N·s, world frame) at a world
 * point P (m) changes the body's momentum by J and its angular momentum about the CG by
 * (P − CG) × J, at once:
 *
 *   Δv = J / m,   Δr = ((P − CG) × J)_z / I_z,
 *
 * with Δv turned into the body frame (v_long along the heading ψ, v_lat to its left). The
 * wheels keep their spin: their tyres answer the new velocity in the next step.
 */
import type { CarConfig } from '../physics/config';
import { cos, sin } from '../physics/det-math';
import type { CarState } from '../physics/state';

/** Applies the impulse (ix, iy) N·s at the world point (atX, atY) m to `s`. */
export function applyImpulse(
  s: CarState,
  cfg: CarConfig,
  ix: number,
  iy: number,
  atX: number,
  atY: number,
): void {
  const c = cfg.params.chassis;
  // det-math's cos and sin: the same bits in every engine (docs/model.md#determinism).
  const ch = cos(s.headingRad);
  const sh = sin(s.headingRad);
  // J in the body frame: along the heading and to its left.
  const jLong = ix * ch + iy * sh;
  const jLat = -ix * sh + iy * ch;
  s.vLongMps += jLong / c.massKg;
  s.vLatMps += jLat / c.massKg;
  const dx = atX - s.xM;
  const dy = atY - s.yM;
  s.yawRateRadps += (dx * iy - dy * ix) / c.yawInertiaKgM2;
}
