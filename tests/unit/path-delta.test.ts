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
        fc.double({ min: -15, max: 25, noNaN: true }), // on the path (≥ 16 m long) or ahead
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

describe('PathTrail beyond its ends', () => {
  it('behind the oldest point: the distance and time go on at the driver’s speed there', () => {
    const trail = straight(10, 3); // 30 m east from (10, −5)
    const out = pathDelta();
    trail.project(pt(0, 5, -5, 10), out); // 5 m behind the oldest point
    expect(out.deltaM).toBeCloseTo(-35, 9);
    expect(out.deltaS).toBeCloseTo(-3.5, 9);
    expect(out.offsetM).toBeCloseTo(5, 9);
  });

  it('far ahead (beyond the extension): the driver’s own point is the nearest, still ahead', () => {
    const trail = straight(10, 3); // the driver at (40, −5)
    const out = pathDelta();
    trail.project(pt(0, 120, -5, 20), out);
    expect(out.deltaM).toBeCloseTo(80, 9);
    expect(out.deltaS).toBeCloseTo(4, 9);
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

  it('the search near the last answer agrees with a search of the whole path', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 5, max: 50, noNaN: true }),
        fc.double({ min: 0, max: 80, noNaN: true }),
        fc.double({ min: -4, max: 4, noNaN: true }),
        (v, lagM, side) => {
          // An outward spiral (no crossings): radius 15 m growing 20 m a turn, at v m/s.
          const trail = new PathTrail(3001);
          const near = pathDelta();
          let a = 0;
          let x = 15;
          let y = 0;
          for (let k = 0; k <= 3000; k++) {
            const t = k / 100;
            const r = 15 + (10 * a) / Math.PI;
            if (k > 0) {
              a += v / 100 / r;
              x = r * Math.cos(a);
              y = r * Math.sin(a);
            }
            trail.push(pt(t, x, y, v));
            // Once the path is longer than the lag (the car is on it), every 10th point.
            if (v * t < 1.3 * lagM + 10 || k % 10 !== 0) continue;
            // The car: `lag` m of path behind, varying slowly, `side` m off it.
            const b = a - (lagM * (1 + 0.3 * Math.sin(t))) / r;
            const rb = 15 + (10 * b) / Math.PI + side;
            const car = pt(t, rb * Math.cos(b), rb * Math.sin(b), v);
            const whole = pathDelta();
            trail.project(car, near);
            trail.project(car, whole);
            expect(near.deltaM).toBeCloseTo(whole.deltaM, 9);
            expect(near.offsetM).toBeCloseTo(whole.offsetM, 9);
          }
        },
      ),
      { numRuns: 20 },
    );
  });

  it('without a hint it is the nearest point of the path (a brute-force search agrees)', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -0.6, max: 0.6, noNaN: true }), { minLength: 4, maxLength: 12 }),
        fc.double({ min: -80, max: 80, noNaN: true }),
        fc.double({ min: -80, max: 80, noNaN: true }),
        (turns, cx, cy) => {
          // A drive at 20 m/s whose yaw rate changes every 2.5 s (rad/s from `turns`).
          const trail = new PathTrail(3001);
          const xs: number[] = [];
          const ys: number[] = [];
          let x = 0;
          let y = 0;
          let h = 0;
          for (let k = 0; k <= 3000; k++) {
            if (k > 0) {
              h += turns[Math.floor(k / 250) % turns.length]! / 100;
              x += 0.2 * Math.cos(h);
              y += 0.2 * Math.sin(h);
            }
            trail.push(pt(k / 100, x, y, 20));
            xs.push(x);
            ys.push(y);
          }
          // Brute force over every segment, the segments clamped to their ends.
          let best = Infinity;
          let alongBest = 0;
          for (let i = 0; i + 1 < xs.length; i++) {
            const dx = xs[i + 1]! - xs[i]!;
            const dy = ys[i + 1]! - ys[i]!;
            const l2 = dx * dx + dy * dy;
            const raw = ((cx - xs[i]!) * dx + (cy - ys[i]!) * dy) / l2;
            const u = Math.min(1, Math.max(0, raw));
            const d = Math.hypot(cx - xs[i]! - u * dx, cy - ys[i]! - u * dy);
            if (d < best - 1e-9) {
              best = d;
              // Behind the oldest point the distance goes on along the first segment.
              alongBest = (i + (i === 0 && raw < 0 ? raw : u)) * 0.2;
            }
          }
          const out = pathDelta();
          trail.project(pt(0, cx, cy, 20), out);
          // Ahead of the driver the search may take the heading's line instead: skip those.
          fc.pre(out.deltaM <= 0);
          expect(out.offsetM).toBeCloseTo(best, 6);
          expect(out.deltaM).toBeCloseTo(alongBest - 600, 4);
        },
      ),
      { numRuns: 60 },
    );
  });
});
