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
 * segment (the driver's heading), and the time is that distance at the driver's speed now.
 * Behind the oldest point kept, the same along the first segment at its speed.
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
  private head = 0;
  private count = 0;
  /** Speed at the newest point, m/s. */
  private speedNow = 0;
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
    this.speedNow = 0;
    this.timeNow = 0;
  }

  /**
   * The driver is at (xM, yM) at time `timeS`, s, moving at `speedMps` (≥ 0, for the time
   * ahead of the path's end). Times must not decrease.
   */
  push(timeS: number, xM: number, yM: number, speedMps: number): void {
    this.timeNow = timeS;
    this.speedNow = Math.abs(speedMps);
    let s = 0;
    if (this.count > 0) {
      const last = this.slot(this.count - 1);
      const d = Math.hypot(xM - this.xs[last]!, yM - this.ys[last]!);
      if (!(d > MIN_SPACING_M)) {
        // Still there: the point's time is the last time the driver was there.
        this.ts[last] = timeS;
        return;
      }
      s = this.ss[last]! + d;
    }
    const p = this.head;
    this.xs[p] = xM;
    this.ys[p] = yM;
    this.ss[p] = s;
    this.ts[p] = timeS;
    this.head = p + 1 === this.capacity ? 0 : p + 1;
    if (this.count < this.capacity) this.count++;
  }

  /**
   * Projects the car at (xM, yM) onto the path and writes its deltas into `out` (whose
   * `alongM` from the last call for the same car is the continuity hint; NaN for none).
   * With fewer than two points, the deltas are the straight distance along nothing: NaN.
   */
  project(xM: number, yM: number, out: PathDelta): void {
    const n = this.count;
    if (n < 2) {
      out.deltaM = out.deltaS = out.offsetM = out.alongM = Number.NaN;
      return;
    }
    // Pass 1: the nearest distance² over every segment.
    let best = Infinity;
    for (let i = 0; i < n - 1; i++) {
      const d2 = this.segment(i, xM, yM);
      if (d2 < best) best = d2;
    }
    // Pass 2: among the passes nearly as near (segments nearer than both neighbours), the
    // one nearest along the path to the hint.
    const hint = out.alongM;
    const limit = (Math.sqrt(best) + AMBIGUITY_M) ** 2;
    let pick = -1;
    let pickCost = Infinity;
    let prev = Infinity;
    let cur = this.segment(0, xM, yM);
    for (let i = 0; i < n - 1; i++) {
      const next = i + 1 < n - 1 ? this.segment(i + 1, xM, yM) : Infinity;
      const d2 = cur;
      const localMin = d2 <= prev && d2 <= next;
      prev = cur;
      cur = next;
      if (d2 > limit || !localMin) continue;
      const cost = Number.isNaN(hint) ? d2 : Math.abs(this.along(i, xM, yM) - hint);
      if (cost < pickCost) {
        pickCost = cost;
        pick = i;
      }
    }
    const u = this.param(pick, xM, yM);
    const a = this.slot(pick);
    const b = this.slot(pick + 1);
    const s0 = this.ss[a]!;
    const segLen = this.ss[b]! - s0;
    const sNow = this.ss[this.slot(n - 1)]!;
    let along: number;
    let timeAt: number;
    if (pick === n - 2 && u > 1) {
      // Ahead of the path: along the last segment's line, at the speed now.
      along = s0 + u * segLen;
      const ahead = along - sNow;
      timeAt =
        this.speedNow >= MIN_EXTRAPOLATION_SPEED_MPS
          ? this.timeNow + ahead / this.speedNow
          : Number.NaN;
    } else if (pick === 0 && u < 0) {
      // Behind the oldest point: along the first segment's line, at its speed.
      along = s0 + u * segLen;
      const dtSeg = this.ts[b]! - this.ts[a]!;
      const v = dtSeg > 0 ? segLen / dtSeg : 0;
      timeAt = v >= MIN_EXTRAPOLATION_SPEED_MPS ? this.ts[a]! + (u * segLen) / v : Number.NaN;
    } else {
      const w = Math.min(1, Math.max(0, u));
      along = s0 + w * segLen;
      timeAt = this.ts[a]! + w * (this.ts[b]! - this.ts[a]!);
    }
    const px = this.xs[a]! + u * (this.xs[b]! - this.xs[a]!);
    const py = this.ys[a]! + u * (this.ys[b]! - this.ys[a]!);
    out.alongM = along;
    out.deltaM = along - sNow;
    out.deltaS = timeAt - this.timeNow;
    out.offsetM =
      u >= 0 && u <= 1 ? Math.hypot(xM - px, yM - py) : Math.sqrt(this.segment(pick, xM, yM));
  }

  /** Physical slot of ordered point i (0 = oldest). */
  private slot(i: number): number {
    let p = this.head - this.count + i;
    if (p < 0) p += this.capacity;
    return p;
  }

  /**
   * Position of the projection of (x, y) on the line of segment i (ordered points i, i + 1):
   * 0 at its start, 1 at its end, unclamped.
   */
  private param(i: number, x: number, y: number): number {
    const a = this.slot(i);
    const b = this.slot(i + 1);
    const ax = this.xs[a]!;
    const ay = this.ys[a]!;
    const dx = this.xs[b]! - ax;
    const dy = this.ys[b]! - ay;
    const l2 = dx * dx + dy * dy;
    return l2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / l2 : 0;
  }

  /** Distance along the path of the nearest point of segment i to (x, y), m. */
  private along(i: number, x: number, y: number): number {
    const u = Math.min(1, Math.max(0, this.param(i, x, y)));
    const a = this.slot(i);
    return this.ss[a]! + u * (this.ss[this.slot(i + 1)]! - this.ss[a]!);
  }

  /**
   * Distance² from (x, y) to segment i, the ends included; the first and last segments extend
   * beyond the path's ends (a car ahead of the driver or behind the oldest point).
   */
  private segment(i: number, x: number, y: number): number {
    let u = this.param(i, x, y);
    const last = i === this.count - 2;
    if (u > 1 && !last) u = 1;
    if (u < 0 && i !== 0) u = 0;
    const a = this.slot(i);
    const b = this.slot(i + 1);
    const px = this.xs[a]! + u * (this.xs[b]! - this.xs[a]!);
    const py = this.ys[a]! + u * (this.ys[b]! - this.ys[a]!);
    return (x - px) * (x - px) + (y - py) * (y - py);
  }
}
