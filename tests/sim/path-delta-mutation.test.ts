/**
 * The path delta case by case (src/sim/path-delta.ts; issue 26, mutation testing): the trail's
 * capacity check, its ring (points dropped, distance carried on), a car at rest (the last
 * point's time moves on; the 1e-6 m spacing at its bound), and projections on paths built by
 * hand, each answer worked out on paper: on a straight path of 1 m points (inside, on a
 * corner, ahead at the other car's speed and past the 50 m extension, behind at the first
 * segment's speed, both below the 0.5 m/s floor), a hairpin whose two passes are 1 m either
 * side of the car (the hint decides), the hint's window (its edge, a hint off the path, NaN),
 * and the pruned search against a brute-force nearest distance on seeded random paths. Then
 * the window's edges (a nearer pass just outside either end, the nearest one segment inside
 * it, a corner at its far end), a trail shorter than its ring, a car ahead on the heading, a
 * block that comes near or straight at the car, a wrapped ring with a hint, a corner whose
 * legs round differently, a pass exactly 2 m farther, and a V whose legs are equally near.
 */
import { describe, expect, it } from 'vitest';
import { PathTrail, type PathDelta, pathDelta } from '../../src/sim/path-delta';

const car = (xM: number, yM: number, vLongMps = 0, vLatMps = 0) => ({ xM, yM, vLongMps, vLatMps });

/** A trail through the points (x, y, t). */
function trail(pts: readonly (readonly [number, number, number])[], capacity = 1000): PathTrail {
  const tr = new PathTrail(capacity);
  for (const [xM, yM, timeS] of pts) tr.push({ xM, yM, timeS });
  return tr;
}
/** Points (k, 0) at t = k / 2 (2 m/s), k = 0 … n. */
const straight = (n: number, capacity = 1000) =>
  trail(
    Array.from({ length: n + 1 }, (_, k) => [k, 0, k / 2] as const),
    capacity,
  );

function project(tr: PathTrail, c: ReturnType<typeof car>, hint = Number.NaN): PathDelta {
  const out = pathDelta();
  out.alongM = hint;
  tr.project(c, out);
  return out;
}
const near = (got: PathDelta, want: Partial<PathDelta>, digits = 9) => {
  for (const [k, v] of Object.entries(want)) {
    if (Number.isNaN(v)) expect(got[k as keyof PathDelta], k).toBeNaN();
    else expect(got[k as keyof PathDelta], k).toBeCloseTo(v as number, digits);
  }
};

describe('PathTrail: the ring', () => {
  it('wants an integer capacity of 2 or more, and says so', () => {
    for (const c of [1, 0, -3, 2.5, Number.NaN]) {
      expect(() => new PathTrail(c)).toThrow(
        new RangeError(`PathTrail: capacity is ${c}; it must be an integer ≥ 2`),
      );
    }
    expect(new PathTrail(2).capacity).toBe(2);
  });

  it('counts points and distance, drops the oldest past its capacity, and clears', () => {
    const tr = new PathTrail(3);
    expect([tr.length, tr.distanceM]).toEqual([0, 0]);
    tr.push({ xM: 0, yM: 0, timeS: 0 });
    expect([tr.length, tr.distanceM]).toEqual([1, 0]);
    tr.push({ xM: 3, yM: 4, timeS: 1 });
    expect([tr.length, tr.distanceM]).toEqual([2, 5]);
    tr.push({ xM: 3, yM: 6, timeS: 2 });
    tr.push({ xM: 4, yM: 6, timeS: 3 });
    tr.push({ xM: 4, yM: 7, timeS: 4 });
    expect([tr.length, tr.distanceM]).toEqual([3, 9]);
    tr.clear();
    expect([tr.length, tr.distanceM]).toEqual([0, 0]);
    // After a clear it starts again from distance 0 and time 0.
    tr.push({ xM: 10, yM: 10, timeS: 7 });
    tr.push({ xM: 11, yM: 10, timeS: 8 });
    expect(tr.distanceM).toBe(1);
    near(project(tr, car(10.5, 10)), { deltaM: -0.5, deltaS: -0.5, alongM: 0.5, offsetM: 0 });
  });

  it('projects on a ring that has wrapped: the oldest kept points are its start', () => {
    // Points (k, 0) at t = k for k = 0 … 7; 5 kept: k = 3 … 7.
    const tr = trail(
      Array.from({ length: 8 }, (_, k) => [k, 0, k] as const),
      5,
    );
    expect(tr.length).toBe(5);
    near(project(tr, car(4.5, 0.5)), { deltaM: -2.5, deltaS: -2.5, alongM: 4.5, offsetM: 0.5 });
    // Behind the oldest kept point (k = 3): along its segment's line at 1 m/s.
    near(project(tr, car(1, 0)), { deltaM: -6, deltaS: -6, alongM: 1, offsetM: 2 });
    near(project(tr, car(6.5, -1)), { deltaM: -0.5, deltaS: -0.5, alongM: 6.5, offsetM: 1 });
  });

  it('a car at rest adds no point: the last point’s time moves on instead', () => {
    const tr = trail([
      [0, 0, 0],
      [0, 0, 1],
      [1e-7, 0, 1.5],
    ]);
    expect(tr.length).toBe(1);
    tr.push({ xM: 1, yM: 0, timeS: 2 });
    expect(tr.length).toBe(2);
    // Along the segment from (0, 0) at 1.5 s to (1, 0) at 2 s.
    near(project(tr, car(0.5, 0)), { deltaM: -0.5, deltaS: -0.25, alongM: 0.5 });
  });

  it('a point exactly 1e-6 m from the last is not kept; a little more is', () => {
    const tr = trail([[0, 0, 0]]);
    tr.push({ xM: 1e-6, yM: 0, timeS: 1 });
    expect(tr.length).toBe(1);
    tr.push({ xM: 1.1e-6, yM: 0, timeS: 2 });
    expect(tr.length).toBe(2);
  });
});

describe('PathTrail.project on a straight path (1 m points at 2 m/s, 0 … 10 m)', () => {
  const tr = straight(10);

  it('fewer than two points: every field NaN', () => {
    const one = trail([[0, 0, 0]]);
    const out = { deltaM: 1, deltaS: 2, offsetM: 3, alongM: 4 };
    one.project(car(0, 0), out);
    expect(out).toEqual({
      deltaM: Number.NaN,
      deltaS: Number.NaN,
      offsetM: Number.NaN,
      alongM: Number.NaN,
    });
    new PathTrail(4).project(car(0, 0), out);
    expect(out.deltaM).toBeNaN();
    expect(pathDelta()).toEqual(out);
  });

  it('beside the path: the distance and time back to that point', () => {
    near(project(tr, car(4.3, 0.5)), { deltaM: -5.7, deltaS: -2.85, alongM: 4.3, offsetM: 0.5 });
    near(project(tr, car(9.75, -2)), { deltaM: -0.25, deltaS: -0.125, offsetM: 2 });
    near(project(tr, car(0, 1)), { deltaM: -10, deltaS: -5, alongM: 0, offsetM: 1 });
  });

  it('ahead: along the last segment’s line, timed at the other car’s own speed', () => {
    near(project(tr, car(13, 1, 3, 4)), { deltaM: 3, deltaS: 0.6, alongM: 13, offsetM: 1 });
    near(project(tr, car(12, 0, -0.3, 0.4)), { deltaM: 2, deltaS: 4 });
    // Below 0.5 m/s no time is given.
    near(project(tr, car(12, 0, 0.3, 0.39)), { deltaM: 2, deltaS: Number.NaN });
    near(project(tr, car(10.5, 0, 0, 0)), { deltaM: 0.5, deltaS: Number.NaN });
    // Beside the driver's own point (u = 1 exactly) it is on the path, not ahead: timed now,
    // even at rest.
    near(project(tr, car(10, 0.5, 0, 0)), { deltaM: 0, deltaS: 0, offsetM: 0.5 });
  });

  it('ahead by up to 50 m the line is the path; farther, the driver’s point is nearest', () => {
    // 50 m past the driver: on the extended line.
    near(project(tr, car(60, 0, 10, 0)), { deltaM: 50, deltaS: 5, offsetM: 0 });
    // 60 m past: the distance is to the driver's own point; still ahead along the line.
    near(project(tr, car(70, 0, 10, 0)), { deltaM: 60, deltaS: 6, offsetM: 60 });
  });

  it('behind the oldest point: along the first segment’s line at its speed', () => {
    near(project(tr, car(-3, 0.2)), {
      deltaM: -13,
      deltaS: -6.5,
      alongM: -3,
      offsetM: Math.hypot(3, 0.2),
    });
    // A first segment driven at 0.1 m/s (and one not driven at all): no time.
    const slow = trail([
      [0, 0, 0],
      [1, 0, 10],
      [2, 0, 10.5],
    ]);
    near(project(slow, car(-1, 0)), { deltaM: -3, deltaS: Number.NaN, alongM: -1 });
    const instant = trail([
      [0, 0, 3],
      [1, 0, 3],
      [2, 0, 4],
    ]);
    near(project(instant, car(-1, 0)), { deltaM: -3, deltaS: Number.NaN });
    // At exactly 0.5 m/s it is timed: 1 m behind at 0.5 m/s is 2 s before the first point.
    const half = trail([
      [0, 0, 0],
      [1, 0, 2],
      [2, 0, 2.5],
    ]);
    near(project(half, car(-1, 0)), { deltaM: -3, deltaS: -4.5 });
  });

  it('outside a corner: the corner point, its time', () => {
    const l = trail([
      [0, 0, 0],
      [1, 0, 1],
      [2, 0, 2],
      [2, 1, 3],
      [2, 2, 4],
    ]);
    near(project(l, car(2.5, -0.5)), {
      deltaM: -2,
      deltaS: -2,
      alongM: 2,
      offsetM: Math.SQRT1_2,
    });
    // Inside it, nearer the second leg.
    near(project(l, car(1.8, 0.6)), { deltaM: -1.4, deltaS: -1.4, alongM: 2.6, offsetM: 0.2 });
  });
});

describe('PathTrail.project: passes and the hint', () => {
  /** Out along y = 0 (x 0 … 100), across to y = 2, back along y = 2: at 1 m/s. */
  const pts: [number, number, number][] = [];
  for (let x = 0; x <= 100; x++) pts.push([x, 0, x]);
  for (let x = 100; x >= 0; x--) pts.push([x, 2, 102 + (100 - x)]);
  const hairpin = trail(pts);
  const end = 202;

  it('midway between the passes the hint picks the pass; without one the first', () => {
    near(project(hairpin, car(30, 1)), { alongM: 30, deltaM: 30 - end, offsetM: 1 });
    near(project(hairpin, car(30, 1), 31), { alongM: 30, deltaS: 30 - end });
    near(project(hairpin, car(30, 1), 170), { alongM: 172, deltaM: -30, deltaS: -30 });
    // 0.9 m off the return pass: still the outgoing one with a hint near it (within 2 m).
    near(project(hairpin, car(30, 1.1), 29), { alongM: 30, offsetM: 1.1 });
    // Without a hint the nearer pass.
    near(project(hairpin, car(30, 1.1)), { alongM: 172, offsetM: 0.9 });
  });

  it('a pass more than 2 m farther than the nearest does not compete, hint or not', () => {
    const wide: [number, number, number][] = [];
    for (let x = 0; x <= 20; x++) wide.push([x, 0, x]);
    for (let x = 20; x >= 0; x--) wide.push([x, 5, 25 + (20 - x)]);
    const tr = trail(wide);
    // Both passes inside the hint's window (the path is 45 m long). 1 m from the outgoing pass,
    // 4 m from the return one: the outgoing one, though the hint is at the other.
    near(project(tr, car(10, 1), 35), { alongM: 10, offsetM: 1 });
    // 2 m against 3 m: within 2 m of the nearest, the hint decides; without one, the nearest.
    near(project(tr, car(10, 2), 35), { alongM: 35, offsetM: 3 });
    near(project(tr, car(10, 2)), { alongM: 10, offsetM: 2 });
    near(project(tr, car(10, 3)), { alongM: 35, offsetM: 2 });
  });

  it('with a hint only its window competes: a nearer pass outside it is not taken', () => {
    const wide: [number, number, number][] = [];
    for (let x = 0; x <= 60; x++) wide.push([x, 0, x]);
    for (let x = 60; x >= 0; x--) wide.push([x, 5, 65 + (60 - x)]);
    const tr = trail(wide);
    // 1 m from the outgoing pass (along 20, outside the window [55, 155]), 4 m from the return
    // pass (along 105, inside it, away from its edges): the return pass.
    near(project(tr, car(20, 1), 105), { alongM: 105, offsetM: 4 });
    near(project(tr, car(20, 1)), { alongM: 20, offsetM: 1 });
  });

  it('the window around the hint: the nearest at its edge makes it search the whole path', () => {
    const tr = straight(200);
    // Window [hint − 50, hint + 50]: a car at 150 m with the hint at 20 m is found all the same.
    near(project(tr, car(150, 0.5), 20), { alongM: 150, offsetM: 0.5 });
    near(project(tr, car(10, 0.5), 180), { alongM: 10, offsetM: 0.5 });
    near(project(tr, car(120, 0.5), 100), { alongM: 120, offsetM: 0.5 });
  });

  it('a hint off the path’s ends searches the whole path', () => {
    const tr = straight(200);
    near(project(tr, car(120, 0.5), 1000), { alongM: 120, offsetM: 0.5 });
    near(project(tr, car(12, 0.5), -500), { alongM: 12, offsetM: 0.5 });
    near(project(tr, car(199.5, 0.5), 260), { alongM: 199.5, offsetM: 0.5 });
  });
});

describe('PathTrail.project: the pruned search against brute force', () => {
  /** mulberry32, for seeded paths. */
  function rng(seed: number) {
    let a = seed | 0;
    return () => {
      a = (a + 0x6d2b79f5) | 0;
      let t = Math.imul(a ^ (a >>> 15), 1 | a);
      t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
      return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
    };
  }

  /**
   * The answer without a hint written out plainly: every kept segment's distance (the last one
   * extended up to 50 m ahead), the first nearest, and its distance and time along the path
   * (extrapolated ahead at the car's speed and behind at the first segment's, as documented).
   */
  function brute(
    p: readonly [number, number, number][],
    c: ReturnType<typeof car>,
  ): { deltaM: number; deltaS: number; offsetM: number; alongM: number } {
    const s = [0];
    for (let i = 1; i < p.length; i++) {
      s.push(s[i - 1]! + Math.hypot(p[i]![0] - p[i - 1]![0], p[i]![1] - p[i - 1]![1]));
    }
    let best = Infinity;
    let pick = 0;
    let pickU = 0;
    for (let i = 0; i + 1 < p.length; i++) {
      const [ax, ay] = p[i]!;
      const [bx, by] = p[i + 1]!;
      const dx = bx - ax;
      const dy = by - ay;
      const l = Math.hypot(dx, dy);
      const u = ((c.xM - ax) * dx + (c.yM - ay) * dy) / (l * l);
      const last = i + 2 === p.length;
      let w = Math.max(0, u);
      if (w > 1 && (!last || (w - 1) * l > 50)) w = 1;
      const d = Math.hypot(c.xM - ax - w * dx, c.yM - ay - w * dy);
      if (d < best) {
        best = d;
        pick = i;
        pickU = u;
      }
    }
    const n = p.length;
    const len = s[pick + 1]! - s[pick]!;
    const now = p[n - 1]![2];
    const v = Math.hypot(c.vLongMps, c.vLatMps);
    let along: number;
    let t: number;
    if (pick === n - 2 && pickU > 1) {
      along = s[pick]! + pickU * len;
      t = v >= 0.5 ? now + (along - s[n - 1]!) / v : Number.NaN;
    } else if (pick === 0 && pickU < 0) {
      along = pickU * len;
      const vs = len / (p[1]![2] - p[0]![2]);
      t = vs >= 0.5 ? p[0]![2] + (pickU * len) / vs : Number.NaN;
    } else {
      const w = Math.min(1, Math.max(0, pickU));
      along = s[pick]! + w * len;
      t = p[pick]![2] + w * (p[pick + 1]![2] - p[pick]![2]);
    }
    return { deltaM: along - s[n - 1]!, deltaS: t - now, offsetM: best, alongM: along };
  }

  it('agrees with the plain search on winding paths, dense and sparse, rings wrapped', () => {
    const r = rng(20260);
    for (let run = 0; run < 60; run++) {
      const cap = 2 + Math.floor(r() * 200);
      const n = cap + Math.floor(r() * 100);
      const tr = new PathTrail(cap);
      const p: [number, number, number][] = [];
      // Anywhere on the plane, heading anywhere: sometimes far from the origin, sometimes on it.
      let x = r() < 0.5 ? 0 : (r() - 0.5) * 400;
      let y = r() < 0.5 ? 0 : (r() - 0.5) * 400;
      let h = r() * 2 * Math.PI;
      const turn = r() * 0.6;
      const step = r() < 0.5 ? 0.05 + r() * 0.2 : 0.5 + r() * 3;
      let t = 0;
      for (let k = 0; k < n; k++) {
        h += (r() - 0.5) * turn;
        x += Math.cos(h) * step * (0.5 + r());
        y += Math.sin(h) * step * (0.5 + r());
        t += 0.02 + r() * 0.2;
        tr.push({ xM: x, yM: y, timeS: t });
        p.push([x, y, t]);
      }
      const kept = p.slice(-cap);
      for (let q = 0; q < 12; q++) {
        const [px, py] = kept[Math.floor(r() * kept.length)]!;
        const spread = [1, 5, 20, 80][q % 4]!;
        let cx = px + (r() - 0.5) * spread;
        let cy = py + (r() - 0.5) * spread;
        // Sometimes the point mirrored through the origin or an axis.
        if (q % 3 === 1) [cx, cy] = [-cx, r() < 0.5 ? cy : -cy];
        const c = car(cx, cy, (r() - 0.2) * 20, (r() - 0.5) * 4);
        const got = project(tr, c);
        const want = brute(kept, c);
        expect(got.offsetM).toBeCloseTo(want.offsetM, 9);
        expect(got.deltaM).toBeCloseTo(want.deltaM, 7);
        if (Number.isNaN(want.deltaS)) expect(got.deltaS).toBeNaN();
        else expect(got.deltaS).toBeCloseTo(want.deltaS, 7);
      }
    }
  });

  it('a dense path beside the car far from the origin: no block it holds is pruned', () => {
    // x = 10, y from −5 to 5 every 0.1 m; the car 20 m to the side, at x = −10.
    const p: [number, number, number][] = Array.from({ length: 101 }, (_, k) => [
      10,
      -5 + k / 10,
      k,
    ]);
    const tr = trail(p);
    for (const c of [car(-10, 0), car(-10, 3), car(30, -2), car(10.5, -20)]) {
      const got = project(tr, c);
      const want = brute(p, c);
      expect(got.offsetM).toBeCloseTo(want.offsetM, 9);
      expect(got.alongM).toBeCloseTo(want.alongM, 9);
    }
  });
});

describe('PathTrail.project: the window’s edges, the ring’s ends, ties (worked out on paper)', () => {
  /** Points (x, y) driven at 1 m/s: each point's time is its distance along the path. */
  function walk(pts: readonly (readonly [number, number])[], capacity = 1000): PathTrail {
    const tr = new PathTrail(capacity);
    let s = 0;
    pts.forEach(([xM, yM], k) => {
      if (k > 0) s += Math.hypot(xM - pts[k - 1]![0], yM - pts[k - 1]![1]);
      tr.push({ xM, yM, timeS: s });
    });
    return tr;
  }
  const line = (x0: number, x1: number, y: number): [number, number][] =>
    Array.from({ length: Math.abs(x1 - x0) + 1 }, (_, k) => [x0 + Math.sign(x1 - x0) * k, y]);

  /** Out along y = 0 (x 0 … 60), across to y = 5 and back along it: 125 m, 122 points. */
  const wide = walk([...line(0, 60, 0), ...line(60, 0, 5)]);

  it('a nearer pass beyond the window’s far end is not taken, nor one before its near end', () => {
    // Hint 20: the window reaches 50 m past it (along 70, x = 55 on the way back), not the end.
    // 4 m from the outgoing pass (along 30), 1 m from the return pass (along 95, outside).
    near(project(wide, car(30, 4), 20), { alongM: 30, deltaM: -95, offsetM: 4 });
    // Hint 1: the window starts at the path's start; the nearest in it is its first segment.
    near(project(wide, car(0.5, 4), 1), { alongM: 0.5, deltaS: -124.5, offsetM: 4 });
    // Hint 120: the window ends at the path's end, which is its nearest (4 m); the outgoing
    // pass, 1 m away, is more than 50 m before the hint.
    near(project(wide, car(0.5, 1), 120), { alongM: 124.5, deltaM: -0.5, offsetM: 4 });
    // Without a hint: the nearest, 1 m away, each time.
    near(project(wide, car(30, 4)), { alongM: 95, offsetM: 1 });
    near(project(wide, car(0.5, 4)), { alongM: 124.5, offsetM: 1 });
    near(project(wide, car(0.5, 1)), { alongM: 0.5, offsetM: 1 });
  });

  it('the nearest pass at the window’s near end, on a segment that ends 50 m before the hint', () => {
    // y = 0 from x = 0 to 42, one 8 m segment to (50, 0) (along 50 = hint − 50 to the bit),
    // on to (80, 0), across to (80, 4.5) and back along y = 4.5 to x = 20 (144.5 m).
    const tr = walk([...line(0, 42, 0), [50, 0], [80, 0], [80, 4.5], [20, 4.5]]);
    // 1 m off the 8 m segment's middle; the return pass 3.5 m away (more than 2 m farther,
    // though at along 118.5, nearer the hint): the nearest.
    near(project(tr, car(46, 1), 100), { alongM: 46, deltaM: -98.5, deltaS: -98.5, offsetM: 1 });
    near(project(tr, car(46, 1)), { alongM: 46, offsetM: 1 });
  });

  it('the nearest pass one segment before the window’s far end', () => {
    // Along y = 2.8 from x = 0 to 100, down to (100, 0), back along y = 0 in 1 m steps.
    const tr = walk([[0, 2.8], [100, 2.8], ...line(100, 0, 0)]);
    // Hint 77: the window ends at the first point 50 m past it (along 127.8, x = 75) and
    // the segment after. 0.3 m from the return pass at along 127.3; the first pass, 2.5 m
    // away (more than 2 m farther, along 75.5, nearer the hint), does not compete.
    near(project(tr, car(75.5, 0.3), 77), { alongM: 127.3, offsetM: 0.3, deltaS: -75.5 });
  });

  it('a corner just inside the window’s far end: the window holds, a nearer pass outside it is not taken', () => {
    // Along y = 0 to (55, 0), up to (55, 10), across to (70, 10), down to (70, −2), back along
    // y = −2 to x = 40. Hint 4.5: the window ends with the segment from the first point 50 m
    // past it, (55, 0), the corner. The car outside the corner, √18 m from it; the return pass
    // along y = −2 is 1 m away but outside the window.
    const tr = walk([
      ...line(0, 55, 0),
      ...line(1, 10, 0).map(([k]) => [55, k] as [number, number]),
      [70, 10],
      [70, -2],
      [40, -2],
    ]);
    near(project(tr, car(58, -3), 4.5), { alongM: 55, deltaS: 55 - 122, offsetM: Math.sqrt(18) });
    near(project(tr, car(58, -3)), { alongM: 104, offsetM: 1 });
  });

  it('a block that starts 3 m away and comes within 1.96 m holds a competing pass', () => {
    // The car at the path's first point (0, 0), where a block of 32 segments starts (so no
    // block within 2 m of it counts as out of reach). West along y = 0 to x = −10, down to
    // (−10, −6), east to (0.1, −6), up to B = (0.1, −3), where the next block starts: 30 steps
    // of 0.035 m up to T = (0.1, −1.95) and 2 of 0.03 m east, then on east. That block starts
    // 3.0017 m from the car and is 1.11 m long, so it may come within 1.89 m: it does, at T,
    // 1.9526 m away, a pass within 2 m of the nearest (0 m), which the hint at T picks. The
    // same mirrored across y = x.
    const scene: [number, number][] = [
      ...line(0, -10, 0),
      ...Array.from({ length: 21 }, (_, k) => [-10 + k * 0.505, -6] as [number, number]),
      ...Array.from({ length: 31 }, (_, k) => [0.1, -3 + k * 0.035] as [number, number]),
      [0.13, -1.95],
      [0.16, -1.95],
      [1.16, -1.95],
      [2.16, -1.95],
      [3.16, -1.95],
    ];
    const sT = 10 + 6 + 10.1 + 3 + 1.05;
    const sEnd = sT + 0.06 + 3;
    for (const pts of [scene, scene.map(([x, y]) => [y, x] as [number, number])]) {
      const tr = walk(pts);
      near(project(tr, car(0, 0), 30), {
        alongM: sT,
        deltaM: sT - sEnd,
        deltaS: sT - sEnd,
        offsetM: Math.hypot(0.1, 1.95),
      });
      near(project(tr, car(0, 0)), { alongM: 0, offsetM: 0 });
    }
  });

  it('a pass exactly 2 m farther, at the end of a window’s last block that comes straight at the car', () => {
    // From (0, 1), 1 m from the car at (0, 0), north to (0, 21), east to (10, 21), south in
    // 3 m steps to (10, −30), west to (0, −30) and north in 1 m steps straight at the car to
    // (0, −3) (along 118, 3 m away), then east. Hint 66.5: the window ends at (0, −3), its last
    // block starts at (0, −18), 15 m before it. The start point (the car is 1 m behind it) and
    // (0, −3), exactly 2 m farther, compete; the hint is nearer (0, −3).
    const tr = walk([
      [0, 1],
      [0, 21],
      ...Array.from({ length: 18 }, (_, k) => [10, 21 - 3 * k] as [number, number]),
      ...Array.from({ length: 28 }, (_, k) => [0, -30 + k] as [number, number]),
      [1, -3],
      [20, -3],
    ]);
    near(project(tr, car(0, 0), 66.5), { alongM: 118, deltaM: -20, deltaS: -20, offsetM: 3 });
    near(project(tr, car(0, 0)), { alongM: -1, offsetM: 1 });
  });

  it('a trail shorter than its ring: the slots not yet driven are no part of the path', () => {
    // (10, 0) … (20, 0) in a ring of 1000; the car 5 m behind the start, 1 m to the side, with
    // a hint whose window reaches past the trail's end.
    const short = walk(line(10, 20, 0));
    near(project(short, car(5, 1), 5), { alongM: -5, deltaM: -15, offsetM: Math.hypot(5, 1) });
    // (10, 0) … (110, 0) every 5 m: a hint at the end, whose window's nearest is its first
    // segment (so the whole path is searched).
    const long = walk(Array.from({ length: 21 }, (_, k) => [10 + 5 * k, 0]));
    near(project(long, car(5, 1), 100), {
      alongM: -5,
      deltaM: -105,
      offsetM: Math.hypot(5, 1),
    });
  });

  it('a car on the driver’s heading 40 m ahead: the last block’s extension is searched', () => {
    // Along y = 1 from x = −32 to 40 (a block starts at (0, 1), 1 m from the car), away, and
    // back along x = 0 from y = −150 to −40 heading for the car at (0, 0).
    const tr = walk([
      ...line(-32, 40, 1),
      [40, -150],
      ...line(0, 110, 0).map(([k]) => [0, k - 150] as [number, number]),
    ]);
    // On the heading line 40 m ahead (offset 0): nearer than the pass 1 m away.
    near(project(tr, car(0, 0, 10, 0)), { deltaM: 40, deltaS: 4, offsetM: 0 });
  });

  it('on a ring that has wrapped, with a hint', () => {
    // Points (k, 0) at t = k for k = 0 … 7; 5 kept (k = 3 … 7), the ring's slots wrap after k = 4.
    const tr = trail(
      Array.from({ length: 8 }, (_, k) => [k, 0, k] as const),
      5,
    );
    near(project(tr, car(5.5, 0.5), 5), { alongM: 5.5, deltaM: -1.5, deltaS: -1.5, offsetM: 0.5 });
    near(project(tr, car(6.5, -1), 6), { alongM: 6.5, deltaS: -0.5, offsetM: 1 });
  });

  it('beside the oldest point itself it is on the path: that point’s time, however slow', () => {
    const slow = trail([
      [0, 0, 0],
      [1, 0, 10],
      [2, 0, 10.5],
    ]);
    near(project(slow, car(0, 1)), { alongM: 0, deltaM: -2, deltaS: -10.5, offsetM: 1 });
  });

  it('outside a corner the corner is nearest: its distance and time, whichever leg is picked', () => {
    // A right-angle corner at (126, 0.3), the car outside it. (The two legs' distances to the
    // corner differ in the last bits: −4.7 + (126 − −4.7) is not 126.)
    const tr = walk([
      [-10, 0.3],
      [-4.7, 0.3],
      [126, 0.3],
      [126, 4.6],
      [126, 10],
    ]);
    const sCorner = 5.3 + 130.7;
    const sEnd = sCorner + 9.7;
    near(project(tr, car(126.2, -2.7)), {
      alongM: sCorner,
      deltaM: sCorner - sEnd,
      deltaS: sCorner - sEnd,
      offsetM: Math.hypot(0.2, 3),
    });
  });

  it('a pass exactly 2 m farther than the nearest still competes', () => {
    // 1.5 m from the outgoing pass (along 55), 3.5 m from the return one (along 70).
    near(project(wide, car(55, 1.5), 70), { alongM: 70, offsetM: 3.5 });
    near(project(wide, car(55, 1.5), 56), { alongM: 55, offsetM: 1.5 });
  });

  it('equally near both legs of a V: the hint picks the leg, by the distance along to the foot', () => {
    // (−5, 5) → (−2, 2) → (0, 0) → (2, 2) → (4, 4); the car at (0, 1) is √½ m from both legs,
    // at the feet (−½, ½) (along 4.5·√2 ≈ 6.36) and (½, ½) (along 5.5·√2 ≈ 7.78). The corner
    // is at 5·√2 ≈ 7.07, the end at 9·√2.
    const v = walk([
      [-5, 5],
      [-2, 2],
      [0, 0],
      [2, 2],
      [4, 4],
    ]);
    const r2 = Math.SQRT2;
    for (const [hint, along] of [
      [0, 4.5 * r2],
      [5, 4.5 * r2],
      [6.9, 4.5 * r2],
      [7.2, 5.5 * r2],
      [7.5, 5.5 * r2],
      [9, 5.5 * r2],
      [30, 5.5 * r2],
    ] as const) {
      near(project(v, car(0, 1), hint), {
        alongM: along,
        deltaM: along - 9 * r2,
        deltaS: along - 9 * r2,
        offsetM: Math.SQRT1_2,
      });
    }
  });
});
