/**
 * Small rotations of the body-frame velocity, and the step's cached steering trigonometry.
 *
 * `trig` holds [δ, cos δ, sin δ] of the last steering angle, and [cos θ, sin θ, θ] of the last
 * rotation: numbers go in and out through it, because a number passed to or returned from a
 * call that is not inlined is boxed on the heap.
 */
import * as detMath from './det-math';

// Imports bound once to module constants (see step.ts).
const { DET_IO, sinCosIO: detSinCosIO } = detMath;

/** [δ, cos δ, sin δ, cos θ, sin θ, θ]. */
export const trig = Float64Array.of(0, 1, 0, 1, 0, 0);

/**
 * cos θ and sin θ of θ = trig[5] into trig[3], trig[4]. A step turns the body by
 * |θ| = |r|·dt, mostly below 1e-3 rad, where the series to θ⁴ and θ⁵ is exact to double
 * precision (the next terms are below 1e-18) and much cheaper than the library calls.
 */
export function rotation(): void {
  const th = trig[5]!;
  // Stryker disable next-line EqualityOperator: at θ = ±1e-3 exactly the series gives det-math's cos and sin to the bit (0.9999995000000417, ±0.0009999998333333417), so either side may take it
  if (th < 1e-3 && th > -1e-3) {
    const t2 = th * th;
    trig[3] = 1 - t2 * (0.5 - t2 / 24);
    trig[4] = th * (1 - t2 * (1 / 6 - t2 / 120));
  } else {
    trigCosSin(5, 3);
  }
}

/**
 * cos and sin of trig[from] into trig[to] and trig[to + 1], by det-math.ts through its record
 * (deterministic in every engine; no double crosses a call).
 */
export function trigCosSin(from: number, to: number): void {
  const dio = DET_IO;
  dio[0] = trig[from]!;
  detSinCosIO();
  trig[to] = dio[1]!;
  trig[to + 1] = dio[0]!;
}
