/**
 * How far ahead or behind another car is, measured along the driver's own recent path: the
 * driver's positions are kept as a polyline (a ring of points with the distance driven and the
 * time at each), the other car's position is projected onto it (the nearest point of the
 * polyline), and
 *
 *  - the distance delta is the distance along the path from the driver to that point,
 *    negative when the other car is behind (where the driver was earlier), positive ahead;
 *  - the time delta is the time the driver was at that point minus now (negative behind).
 *
 * Ahead of the driver there is no path yet: the point is projected onto the line of the last
 * segment (the driver's heading), and the time is that distance at the other car's speed (how
 * long ago it was where the driver is, as a gap to a car ahead is timed; the driver's own
 * speed would make it endless when the driver stops or spins). Behind the oldest point kept,
 * the distance and time go on along the first segment's line at the driver's speed there.
 *
 * Where the path passes the same place twice (laps), the nearest point is ambiguous: among
 * the passes (local minima of the distance) within `AMBIGUITY_M` of the nearest, the one
 * closest along the path to the last answer for the same car wins, so the delta does not jump
 * a lap.
 *
 * Pure and DOM-free; nothing allocates after construction.
 */

/**
 * Points closer than this to the last one kept are not added (a car at rest): the last point's
 * time moves on instead, m.
 */
const MIN_SPACING_M = 1e-6;
/** Nearest points this much farther than the nearest still compete on continuity, m. */
const AMBIGUITY_M = 2;
/** Segments per block of the search's pruning (see `scan`). */
const BLOCK = 32;
/** With a hint, the segments this far along the path either side of it are searched, m. */
const WINDOW_M = 50;
/**
 * The driver's last segment extends this far ahead for the search (a car ahead of the driver
 * is near that line); farther, the driver's own point is what is near, m. (Not unbounded: the
 * line would pass near far-away parts of a curving path.)
 */
const EXTEND_AHEAD_M = 50;
/** Below this speed no time is extrapolated beyond the path's ends, m/s. */
const MIN_EXTRAPOLATION_SPEED_MPS = 0.5;

/** The answer of a projection (written into the caller's object). */
export interface PathDelta {
  /** Distance along the path from the driver to the car, m (+ ahead, − behind). */
  deltaM: number;
  /** Time the driver was (or will be, ahead) at the car's place minus now, s; NaN unknown. */
  deltaS: number;
  /** Distance of the car from the path, m. */
  offsetM: number;
  /** Distance along the path (from the trail's start) of the car's place, m (continuity). */
  alongM: number;
}

/** A point of the driver's path: where and when (a CarState has these fields). */
export interface TrailPoint {
  /** Time, s. */
  timeS: number;
  /** Position, m. */
  xM: number;
  yM: number;
}

/** The other car as `project` reads it: position and body-frame velocity (a CarState). */
export interface TrailCar {
  xM: number;
  yM: number;
  vLongMps: number;
  vLatMps: number;
}

/** A fresh answer (NaN until the first projection). */
export function pathDelta(): PathDelta {
  return { deltaM: Number.NaN, deltaS: Number.NaN, offsetM: Number.NaN, alongM: Number.NaN };
}

/** The driver's recent path: a ring of points (x, y, distance driven, time). */
export class PathTrail {
  private readonly xs: Float64Array;
  private readonly ys: Float64Array;
  private readonly ss: Float64Array;
  private readonly ts: Float64Array;
  /** Scratch of `project`: each segment's distance² and projection parameter. */
  private readonly d2s: Float64Array;
  private readonly us: Float64Array;
  private head = 0;
  private count = 0;
  /** The query of `project` (read by `scan`; fields, not arguments, so they are not boxed). */
  private qx = 0;
  private qy = 0;
  private qHint = 0;
  private qS = 0;
  /** The segment `scan` picked. */
  private pickI = 0;
  /** Time now (the newest push, even if its point was not kept), s. */
  private timeNow = 0;

  /** @param capacity points kept (≥ 2); older ones are dropped. */
  constructor(readonly capacity: number) {
    if (!Number.isInteger(capacity) || capacity < 2) {
      throw new RangeError(`PathTrail: capacity is ${capacity}; it must be an integer ≥ 2`);
    }
    this.xs = new Float64Array(capacity);
    this.ys = new Float64Array(capacity);
    this.ss = new Float64Array(capacity);
    this.ts = new Float64Array(capacity);
    this.d2s = new Float64Array(capacity);
    this.us = new Float64Array(capacity);
  }

  /** Points kept. */
  get length(): number {
    return this.count;
  }

  /** Distance driven up to the newest point, m (0 when empty). */
  get distanceM(): number {
    return this.count === 0 ? 0 : this.ss[this.slot(this.count - 1)]!;
  }

  /** Forgets the path. */
  clear(): void {
    this.head = 0;
    this.count = 0;
    this.timeNow = 0;
  }

  /**
   * The driver is at `p` (position and time; a CarState is one). Times must not
   * decrease. Read from an object, not passed as numbers: doubles passed to a call that is not
   * inlined are boxed, and this runs on the physics step.
   */
  push(p: Readonly<TrailPoint>): void {
    const timeS = p.timeS;
    const xM = p.xM;
    const yM = p.yM;
    this.timeNow = timeS;
    let s = 0;
    if (this.count > 0) {
      const last = this.slot(this.count - 1);
      const dx = xM - this.xs[last]!;
      const dy = yM - this.ys[last]!;
      const d = Math.sqrt(dx * dx + dy * dy);
      if (!(d > MIN_SPACING_M)) {
        // Still there: the point's time is the last time the driver was there.
        this.ts[last] = timeS;
        return;
      }
      s = this.ss[last]! + d;
    }
    const h = this.head;
    this.xs[h] = xM;
    this.ys[h] = yM;
    this.ss[h] = s;
    this.ts[h] = timeS;
    this.head = h + 1 === this.capacity ? 0 : h + 1;
    if (this.count < this.capacity) this.count++;
  }

  /**
   * Projects the car at `car`'s position onto the path and writes its deltas into `out` (whose
   * `alongM` from the last call for the same car is the continuity hint; NaN for none).
   * With fewer than two points there is no path: every field NaN.
   *
   * With a hint, only the segments within WINDOW_M of it along the path are searched (a car
   * moves a fraction of a metre between samples); the whole path is searched without one, and
   * when the window's nearest segment is at its edge (the path may come nearer outside it).
   * No calls that take or return doubles in the loops (those are boxed when not inlined).
   */
  project(car: Readonly<TrailCar>, out: PathDelta): void {
    const n = this.count;
    if (n < 2) {
      out.deltaM = out.deltaS = out.offsetM = out.alongM = Number.NaN;
      return;
    }
    this.qx = car.xM;
    this.qy = car.yM;
    const hint = out.alongM;
    this.qHint = hint;
    let i0 = 0;
    let i1 = n - 1;
    // Stryker disable next-line ConditionalExpression: with a NaN hint (`true`) firstAtOrAbove(NaN) is 0, the window [0, 1] has the nearest at its edge, and the whole path is searched with no hint, as without the window; `false` is killed.
    if (hint === hint) {
      this.qS = hint - WINDOW_M;
      i0 = Math.max(0, this.firstAtOrAbove() - 1);
      this.qS = hint + WINDOW_M;
      i1 = Math.min(n - 1, this.firstAtOrAbove() + 1);
      // Stryker disable next-line ConditionalExpression,EqualityOperator,ArithmeticOperator,BlockStatement: i1 - i0 < 1 only when i0 = i1 = n - 1 (the hint 50 m or more past the end); no fallback (`false`, `i1 + i0`, `{}`; i1 >= 1 always) scans no segment and leaves the pick at i0 = n - 1 > 0, so the edge test rescans the whole path; `<= 1` adds the one-segment windows (i0 = n - 2 or i1 = 1), whose pick is at their edge (rescanned) or which are the whole path (n = 2); `true` and `>= 1` are killed.
      if (i1 - i0 < 1) {
        i0 = 0;
        i1 = n - 1;
      }
    }
    this.scan(i0, i1);
    // The nearest at the window's edge: the path may come nearer outside it.
    if ((this.pickI === i0 && i0 > 0) || (this.pickI === i1 - 1 && i1 < n - 1)) {
      this.scan(0, n - 1);
    }
    const pick = this.pickI;
    const ss = this.ss;
    const d2s = this.d2s;
    const us = this.us;
    const u = us[pick]!;
    const a = this.slot(pick);
    const b = this.slot(pick + 1);
    const s0 = ss[a]!;
    const segLen = ss[b]! - s0;
    const sNow = ss[this.slot(n - 1)]!;
    const ts = this.ts;
    let along: number;
    let timeAt: number;
    if (pick === n - 2 && u > 1) {
      // Ahead of the path: along the last segment's line, at the other car's speed.
      along = s0 + u * segLen;
      const v = Math.sqrt(car.vLongMps * car.vLongMps + car.vLatMps * car.vLatMps);
      timeAt = v >= MIN_EXTRAPOLATION_SPEED_MPS ? this.timeNow + (along - sNow) / v : Number.NaN;
    } else if (pick === 0 && u < 0) {
      // Behind the oldest point: along the first segment's line, at its speed.
      along = s0 + u * segLen;
      const dtSeg = ts[b]! - ts[a]!;
      const v = dtSeg > 0 ? segLen / dtSeg : 0;
      timeAt = v >= MIN_EXTRAPOLATION_SPEED_MPS ? ts[a]! + (u * segLen) / v : Number.NaN;
    } else {
      // Stryker disable next-line EqualityOperator: at u = 0 (`<=`) w is 0 instead of u (0 or -0, which add nothing), at u = 1 (`>=`) 1 either way; `u >= 0` and `u <= 1` are killed.
      const w = u < 0 ? 0 : u > 1 ? 1 : u;
      along = s0 + w * segLen;
      timeAt = ts[a]! + w * (ts[b]! - ts[a]!);
    }
    out.alongM = along;
    out.deltaM = along - sNow;
    out.deltaS = timeAt - this.timeNow;
    out.offsetM = Math.sqrt(d2s[pick]!);
  }

  /**
   * Searches segments [i0, i1) (ordered; segment i joins points i and i + 1) for the car at
   * (qx, qy) with hint qHint; leaves the pick in `pickI` and the distances² in `d2s`.
   * Pass 1: each segment's distance² (the last one extends EXTEND_AHEAD_M beyond the driver,
   * along the heading, for a car ahead) and the nearest. Pass 2: among
   * the passes nearly as near (segments nearer than both neighbours), the one nearest along
   * the path to the hint.
   */
  private scan(i0: number, i1: number): void {
    const n = this.count;
    const cap = this.capacity;
    const xs = this.xs;
    const ys = this.ys;
    const ss = this.ss;
    const d2s = this.d2s;
    const us = this.us;
    const xM = this.qx;
    const yM = this.qy;
    const hint = this.qHint;
    const first = this.slot(i0);
    // Blocks of BLOCK segments: every point of a block lies within the block's length along
    // the path of its first point, so a block whose first point is farther than that length
    // (+ the extension ahead, + AMBIGUITY_M) beyond the nearest block start cannot hold the
    // nearest segment nor one that competes with it: its distances count as infinite.
    let upper = Infinity;
    // Stryker disable next-line ConditionalExpression,EqualityOperator,BlockStatement: sampling fewer block starts (or none) leaves upper at least the true minimum (or infinite): pruning only skips blocks that hold no point within the bound, so a bound or reach that is larger (or infinite: no pruning) gives the same answer by a longer search.
    for (let i = i0; i <= i1; i += BLOCK) {
      const p = this.slot(i);
      const ex = xM - xs[p]!;
      const ey = yM - ys[p]!;
      const d2 = ex * ex + ey * ey;
      // Stryker disable next-line ConditionalExpression,EqualityOperator: upper stays a sampled distance² (or ∞), never below the minimum: pruning only skips blocks that hold no point within the bound, so a bound or reach that is larger (or infinite: no pruning) gives the same answer by a longer search.
      if (d2 < upper) upper = d2;
    }
    const bound = Math.sqrt(upper) + AMBIGUITY_M;
    let best = Infinity;
    // Stryker disable next-line EqualityOperator: b0 = i1 (`<=`) makes a block of no segments, which writes nothing; `>=` is killed.
    for (let b0 = i0; b0 < i1; b0 += BLOCK) {
      // Stryker disable next-line ConditionalExpression,EqualityOperator: a block reaching to i1 (`false`, `<=` at equality) recomputes the later segments with the same formulas, and a later block pruned after it holds only points beyond the bound; `true` and `>=` are killed.
      const b1 = b0 + BLOCK < i1 ? b0 + BLOCK : i1;
      let pa = this.slot(b0);
      const ex0 = xM - xs[pa]!;
      const ey0 = yM - ys[pa]!;
      // Stryker disable next-line ArithmeticOperator: ss ≥ 0, so the sum is a larger reach: pruning only skips blocks that hold no point within the bound, so a bound or reach that is larger (or infinite: no pruning) gives the same answer by a longer search.
      let reachM = ss[this.slot(b1)]! - ss[pa]!;
      // Stryker disable next-line ConditionalExpression: every block's reach extended (`true`) is a larger reach: pruning only skips blocks that hold no point within the bound, so a bound or reach that is larger (or infinite: no pruning) gives the same answer by a longer search; `false` is killed.
      if (b1 === n - 1) reachM += EXTEND_AHEAD_M;
      // Stryker disable next-line ConditionalExpression,ArithmeticOperator,BlockStatement: never pruning (`false`), an empty block (its `continue` goes with it) and sqrt(ex0² - ey0²) (no more than the distance, or NaN, which prunes nothing) prune no more blocks: pruning only skips blocks that hold no point within the bound, so a bound or reach that is larger (or infinite: no pruning) gives the same answer by a longer search; `true`, `+ reachM` and the `/` forms are killed.
      if (Math.sqrt(ex0 * ex0 + ey0 * ey0) - reachM > bound) {
        // Stryker disable next-line EqualityOperator: d2s[b1] is written again by the next block, or (b1 = i1) never read; `>=` is killed.
        for (let i = b0; i < b1; i++) d2s[i] = Infinity;
        continue;
      }
      for (let i = b0; i < b1; i++) {
        const pb = pa + 1 === cap ? 0 : pa + 1;
        const ax = xs[pa]!;
        const ay = ys[pa]!;
        const dx = xs[pb]! - ax;
        const dy = ys[pb]! - ay;
        const l2 = dx * dx + dy * dy;
        // Stryker disable next-line ConditionalExpression,EqualityOperator: push keeps no point within 1e-6 m of the last, so l2 > 1e-12 always (`true`, `>=`); `false` and `<=` are killed.
        const u = l2 > 0 ? ((xM - ax) * dx + (yM - ay) * dy) / l2 : 0;
        // Stryker disable next-line EqualityOperator: at u = 0 both branches give 0; `>=` is killed.
        let w = u < 0 ? 0 : u;
        // Stryker disable next-line EqualityOperator: at w = 1 (`>=`) it sets w to the 1 it is; the others on this line are killed.
        if (w > 1 && (i !== n - 2 || (w - 1) * Math.sqrt(l2) > EXTEND_AHEAD_M)) w = 1;
        const ex = xM - (ax + w * dx);
        const ey = yM - (ay + w * dy);
        const d2 = ex * ex + ey * ey;
        d2s[i] = d2;
        us[i] = u;
        // Stryker disable next-line EqualityOperator: at equality `<=` sets best to the value it holds; `>=` is killed.
        if (d2 < best) best = d2;
        pa = pb;
      }
    }
    const reach = Math.sqrt(best) + AMBIGUITY_M;
    const limit = reach * reach;
    let pick = i0;
    let pickCost = Infinity;
    let pa = first;
    for (let i = i0; i < i1; i++) {
      const pb = pa + 1 === cap ? 0 : pa + 1;
      const d2 = d2s[i]!;
      const prev = i > i0 ? d2s[i - 1]! : Infinity;
      const next = i < i1 - 1 ? d2s[i + 1]! : Infinity;
      if (d2 <= limit && d2 <= prev && d2 <= next) {
        let cost = d2;
        if (hint === hint) {
          const u = us[i]!;
          // Stryker disable next-line EqualityOperator: at u = 0 (`<=`) w is 0 instead of u (0 or -0, which add nothing), at u = 1 (`>=`) 1 either way; `u >= 0` and `u <= 1` are killed.
          const w = u < 0 ? 0 : u > 1 ? 1 : u;
          const along = ss[pa]! + w * (ss[pb]! - ss[pa]!);
          // Stryker disable next-line EqualityOperator: at along = hint (`>=`) both branches give +0; `<=` is killed.
          cost = along > hint ? along - hint : hint - along;
        }
        if (cost < pickCost) {
          pickCost = cost;
          pick = i;
        }
      }
      pa = pb;
    }
    this.pickI = pick;
  }

  /** The first ordered point whose distance along the path is ≥ `qS` (count when none). */
  private firstAtOrAbove(): number {
    const s = this.qS;
    let lo = 0;
    let hi = this.count;
    while (lo < hi) {
      const mid = (lo + hi) >>> 1;
      if (this.ss[this.slot(mid)]! < s) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  /** Physical slot of ordered point i (0 = oldest). */
  private slot(i: number): number {
    let p = this.head - this.count + i;
    if (p < 0) p += this.capacity;
    return p;
  }
}
