/**
 * The manoeuvres' geometry and schedules, by hand (issue 26, mutation testing): ISO 3888-2's
 * three coned lanes for a car of a given width and the driver's centre line through them
 * (flat in the lanes, a half cosine between), and the skidpad's target lateral acceleration
 * over time (the start level, each steady point after a one-second rise, then the ramp).
 */
import { describe, expect, it } from 'vitest';
import { GRAVITY_MPS2 } from '../../packages/car-physics-engine/src/physics/config';
import { laneCentreLine, laneChangeTrack } from '../../src/lab/lane-change';
import { skidpadTargetMps2 } from '../../src/lab/skidpad';

const g = GRAVITY_MPS2;

describe('laneChangeTrack (ISO 3888-2)', () => {
  it('sizes the lanes from the car’s width', () => {
    // Width 1.8 m: lane 1 1.1·1.8 + 0.25 = 2.23 m wide, lane 3 1.8 + 1 = 2.8 m, lane 5
    // max(3, 1.3·1.8 + 0.25) = 3 m; lane 3 starts 1 m left of lane 1's left edge.
    const [a, b, c] = laneChangeTrack(1.8);
    expect([a!.x0, a!.x1]).toEqual([0, 12]);
    expect(a!.right).toBeCloseTo(-1.115, 12);
    expect(a!.left).toBeCloseTo(1.115, 12);
    expect(b!.x0).toBe(25.5);
    expect(b!.x1).toBe(36.5);
    expect(b!.right).toBeCloseTo(2.115, 12);
    expect(b!.left).toBeCloseTo(4.915, 12);
    expect(c!.x0).toBe(49);
    expect(c!.x1).toBe(61);
    expect(c!.right).toBeCloseTo(-1.115, 12);
    expect(c!.left).toBeCloseTo(1.885, 12);
    // A wide car: lane 5 is 1.3·2.5 + 0.25 = 3.5 m.
    const wide = laneChangeTrack(2.5)[2]!;
    expect(wide.left - wide.right).toBeCloseTo(3.5, 12);
  });

  it('the centre line: flat in each lane, a half cosine between', () => {
    const lanes = laneChangeTrack(1.8);
    const c0 = 0;
    const c1 = (2.115 + 4.915) / 2;
    const c2 = (-1.115 + 1.885) / 2;
    expect(laneCentreLine(lanes, -5)).toBeCloseTo(c0, 12);
    expect(laneCentreLine(lanes, 12)).toBeCloseTo(c0, 12);
    // A quarter and half of the way from lane 1 to lane 3: (1 − cos(π/4))/2 and 1/2.
    expect(laneCentreLine(lanes, 12 + 13.5 / 4)).toBeCloseTo(
      c0 + ((c1 - c0) * (1 - Math.cos(Math.PI / 4))) / 2,
      9,
    );
    expect(laneCentreLine(lanes, 12 + 13.5 / 2)).toBeCloseTo((c0 + c1) / 2, 9);
    expect(laneCentreLine(lanes, 25.5)).toBeCloseTo(c1, 12);
    expect(laneCentreLine(lanes, 30)).toBeCloseTo(c1, 12);
    expect(laneCentreLine(lanes, 36.5)).toBeCloseTo(c1, 12);
    expect(laneCentreLine(lanes, 36.5 + 12.5 / 4)).toBeCloseTo(
      c1 + ((c2 - c1) * (1 - Math.cos(Math.PI / 4))) / 2,
      9,
    );
    expect(laneCentreLine(lanes, 49)).toBeCloseTo(c2, 12);
    expect(laneCentreLine(lanes, 70)).toBeCloseTo(c2, 12);
  });
});

describe('skidpadTargetMps2', () => {
  it('holds 0.08 g while the car settles (3 s)', () => {
    expect(skidpadTargetMps2(0)).toBeCloseTo(0.08 * g, 12);
    expect(skidpadTargetMps2(3)).toBeCloseTo(0.08 * g, 12);
  });

  it('rises linearly over a second to each steady level and holds it two seconds', () => {
    // From 0.08 g to 0.1 g over 3…4 s, held to 6 s; then to 0.15 g over 6…7 s.
    expect(skidpadTargetMps2(3.5)).toBeCloseTo(0.09 * g, 12);
    expect(skidpadTargetMps2(4)).toBeCloseTo(0.1 * g, 12);
    expect(skidpadTargetMps2(5.5)).toBeCloseTo(0.1 * g, 12);
    expect(skidpadTargetMps2(6)).toBeCloseTo(0.1 * g, 12);
    expect(skidpadTargetMps2(6.5)).toBeCloseTo(0.125 * g, 12);
    expect(skidpadTargetMps2(7.25)).toBeCloseTo(0.15 * g, 12);
    // The last level, 0.4 g, from 3 + 6·3 + 1 = 22 s to 24 s.
    expect(skidpadTargetMps2(22)).toBeCloseTo(0.4 * g, 12);
    expect(skidpadTargetMps2(24)).toBeCloseTo(0.4 * g, 12);
  });

  it('then ramps at 0.04 g/s from the last level', () => {
    expect(skidpadTargetMps2(25)).toBeCloseTo(0.44 * g, 12);
    expect(skidpadTargetMps2(34)).toBeCloseTo(0.8 * g, 12);
  });
});
