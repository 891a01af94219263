import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PathTrail, pathDelta } from '../../src/sim/path-delta';

/** A car at time t, position (x, y), moving at v forward. */
const pt = (timeS: number, xM: number, yM: number, v: number) => ({
  timeS,
  xM,
  yM,
  vLongMps: v,
  vLatMps: 0,
});

/** The driver on a straight line east at `v` m/s, sampled at 100 Hz for `seconds`. */
function straight(v: number, seconds: number, headingRad = 0): PathTrail {
  const trail = new PathTrail(4000);
  const c = Math.cos(headingRad);
  const s = Math.sin(headingRad);
  for (let k = 0; k <= seconds * 100; k++) {
    const t = k / 100;
    trail.push(pt(t, 10 + v * t * c, -5 + v * t * s, v));
  }
  return trail;
}

describe('PathTrail on a straight path', () => {
  it('a car d metres behind is −d m and −d/v s; ahead, +d m and +d/(its speed) s', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 2, max: 60, noNaN: true }),
        fc.double({ min: -25, max: 25, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: 1, max: 60, noNaN: true }),
        (v, d, side, heading, vCar) => {
          const seconds = 8;
          const trail = straight(v, seconds, heading);
          const c = Math.cos(heading);
          const s = Math.sin(heading);
          // The driver is at v·8 along the line; the car d further, `side` to the left.
          const along = v * seconds + d;
          const x = 10 + along * c - side * s;
          const y = -5 + along * s + side * c;
          const out = pathDelta();
          trail.project({ xM: x, yM: y, vLongMps: vCar, vLatMps: 0 }, out);
          const tol = 1e-9 * (1 + v * seconds);
          expect(out.deltaM).toBeCloseTo(d, 6);
          expect(Math.abs(out.deltaM - d)).toBeLessThan(tol * 10);
          // Behind: when the driver was there; ahead: how long ago the car was at the driver.
          expect(out.deltaS).toBeCloseTo(d <= 0 ? d / v : d / vCar, 6);
          expect(out.offsetM).toBeCloseTo(Math.abs(side), 6);
        },
      ),
    );
  });

  it('is NaN with fewer than two points, and ignores a car at rest piling up points', () => {
    const trail = new PathTrail(10);
    const out = pathDelta();
    trail.project(pt(0, 1, 1, 0), out);
    expect(out.deltaM).toBeNaN();
    for (let k = 0; k < 100; k++) trail.push(pt(k / 100, 0, 0, 0));
    expect(trail.length).toBe(1);
    trail.push(pt(1, 1, 0, 1));
    trail.project(pt(0, 0.5, 0, 1), out);
    expect(out.deltaM).toBeCloseTo(-0.5, 12);
    // The driver left (0, 0) at t = 0.99 (the last time it was there), reached (1, 0) at 1.
    expect(out.deltaS).toBeCloseTo(-0.005, 12);
  });
});

describe('PathTrail on a circle', () => {
  it('a car θ behind on the circle is −R·θ m and −θ/ω s (to the polyline’s chord error)', () => {
    const R = 40;
    const omega = 0.5; // rad/s: 20 m/s
    const trail = new PathTrail(3001);
    for (let k = 0; k <= 1000; k++) {
      const t = k / 100;
      const a = omega * t;
      trail.push(pt(t, R * Math.cos(a), R * Math.sin(a), R * omega));
    }
    const now = omega * 10;
    for (const theta of [0.05, 0.3, 1, 2.5, 4.5]) {
      const a = now - theta;
      const out = pathDelta();
      trail.project(pt(0, R * Math.cos(a), R * Math.sin(a), R * omega), out);
      // Chords of 0.005 rad: the polyline is shorter than the arc by a factor 1 − Δ²/24.
      expect(out.deltaM).toBeCloseTo(-R * theta, 2);
      expect(out.deltaS).toBeCloseTo(-theta / omega, 4);
      expect(out.offsetM).toBeLessThan(R * (1 - Math.cos(0.0025)) + 1e-9);
    }
  });

  it('keeps to the nearest lap by continuity where the path passes the same place twice', () => {
    // Two laps of a circle: 2π R·2 m; the car follows the driver 10 m behind.
    const R = 20;
    const v = 10;
    const trail = new PathTrail(6000);
    const lap = (2 * Math.PI * R) / v;
    const out = pathDelta();
    for (let k = 0; k <= Math.round(2 * lap * 100); k++) {
      const t = k / 100;
      const a = (v * t) / R;
      trail.push(pt(t, R * Math.cos(a), R * Math.sin(a), v));
      if (t < 2) continue;
      const b = (v * t - 10) / R;
      trail.project(pt(0, R * Math.cos(b), R * Math.sin(b), v), out);
      expect(out.deltaM).toBeGreaterThan(-10.1);
      expect(out.deltaM).toBeLessThan(-9.9);
    }
  });
});
