/**
 * The path delta case by case (src/sim/path-delta.ts; issue 26, mutation testing): the trail's
 * capacity check, its ring (points dropped, distance carried on), a car at rest (the last
 * point's time moves on; the 1e-6 m spacing at its bound), and projections on paths built by
 * hand, each answer worked out on paper: on a straight path of 1 m points (inside, on a
 * corner, ahead at the other car's speed and past the 50 m extension, behind at the first
 * segment's speed, both below the 0.5 m/s floor), a hairpin whose two passes are 1 m either
 * side of the car (the hint decides), the hint's window (its edge, a hint off the path, NaN),
 * and the pruned search against a brute-force nearest distance on seeded random paths.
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

  /** The nearest distance to the kept polyline, its last segment extended up to 50 m ahead. */
  function brute(p: readonly [number, number][], x: number, y: number): number {
    let best = Infinity;
    for (let i = 0; i + 1 < p.length; i++) {
      const [ax, ay] = p[i]!;
      const [bx, by] = p[i + 1]!;
      const dx = bx - ax;
      const dy = by - ay;
      const l = Math.hypot(dx, dy);
      let u = ((x - ax) * dx + (y - ay) * dy) / (l * l);
      const last = i + 2 === p.length;
      u = Math.max(0, last ? (u > 1 + 50 / l ? 1 : u) : Math.min(1, u));
      best = Math.min(best, Math.hypot(x - ax - u * dx, y - ay - u * dy));
    }
    return best;
  }

  it('finds the nearest distance on winding paths (rings wrapped, 2 … 300 points)', () => {
    const r = rng(20260);
    for (let run = 0; run < 40; run++) {
      const cap = 2 + Math.floor(r() * 200);
      const n = cap + Math.floor(r() * 100);
      const tr = new PathTrail(cap);
      const p: [number, number][] = [];
      let x = 0;
      let y = 0;
      let h = 0;
      const turn = r() * 0.6;
      for (let k = 0; k < n; k++) {
        h += (r() - 0.5) * turn;
        x += Math.cos(h) * (0.5 + r() * 3);
        y += Math.sin(h) * (0.5 + r() * 3);
        tr.push({ xM: x, yM: y, timeS: k * 0.1 });
        p.push([x, y]);
      }
      const kept = p.slice(-cap);
      for (let q = 0; q < 10; q++) {
        const [px, py] = kept[Math.floor(r() * kept.length)]!;
        const cx = px + (r() - 0.5) * 40;
        const cy = py + (r() - 0.5) * 40;
        const got = project(tr, car(cx, cy, 5, 0));
        expect(got.offsetM).toBeCloseTo(brute(kept, cx, cy), 9);
      }
    }
  });
});
