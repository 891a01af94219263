/**
 * Plays a ghost (./ghost-file.ts) beside the car: its pose at a lap time, interpolated between
 * its 10 ms samples, and the live delta, the car's lap time minus the ghost's time at the
 * point of its path nearest to the car. Pure and DOM-free; allocates nothing.
 *
 * The nearest point is searched near the last match along the ghost's path (half a second
 * back, three seconds or more ahead), so that the match moves with the car round the lap and
 * never jumps to the other side of the circuit; only a lost match (a ghost loaded mid-lap)
 * searches the whole path. Within a sample interval the car is projected on the segment, so
 * that the ghost's time there is interpolated.
 */
import type { Ghost } from './ghost-file';
import { wrapAngle } from './pose-trace';

/** A pose: m, m, rad. */
export interface GhostPose {
  xM: number;
  yM: number;
  headingRad: number;
}

/**
 * Writes the ghost's pose at lap time `lapS`, s, into `out` and returns true; returns false
 * (and leaves `out`) outside [0, lapTimeS] or for a ghost without samples.
 */
export function ghostPoseAt(g: Ghost, lapS: number, out: GhostPose): boolean {
  const n = g.xM.length;
  if (n === 0 || !(lapS >= 0) || lapS > g.lapTimeS) return false;
  const f = lapS / g.sampleDtS;
  // Stryker disable next-line ArithmeticOperator: any k ≥ n − 1 takes the last pose below, so a cap of n + 1 gives the same pose.
  const k = Math.min(n - 1, Math.floor(f));
  if (k >= n - 1) {
    out.xM = g.xM[n - 1]!;
    out.yM = g.yM[n - 1]!;
    out.headingRad = g.headingRad[n - 1]!;
    return true;
  }
  const u = f - k;
  out.xM = g.xM[k]! + u * (g.xM[k + 1]! - g.xM[k]!);
  out.yM = g.yM[k]! + u * (g.yM[k + 1]! - g.yM[k]!);
  out.headingRad = g.headingRad[k]! + u * wrapAngle(g.headingRad[k + 1]! - g.headingRad[k]!);
  return true;
}

/** Squared distance from (xM, yM) to sample k, m². */
function dist2(xs: Float64Array, ys: Float64Array, k: number, xM: number, yM: number): number {
  const dx = xs[k]! - xM;
  const dy = ys[k]! - yM;
  return dx * dx + dy * dy;
}

/** How many samples back of the last match the search looks (a car that slowed or reversed a little). */
const BACK_SAMPLES = 50;
/**
 * How many samples ahead of the last match the search looks at least (3 s of the ghost's lap:
 * more than the car gains between two matches, and past any bump of the distance a wobble of
 * the path makes); it goes on while the nearest point is in the last part of the window.
 */
const AHEAD_SAMPLES = 300;

/** Finds the ghost's time at the point of its path nearest to the car (see the file comment). */
export class GhostMatcher {
  /** Sample index of the last match; −1: none, the next search is over the whole path. */
  index = 0;

  /** Starts a lap: the match goes back to the ghost's start (the car is on the line). */
  restart(): void {
    this.index = 0;
  }

  /** Forgets the match: the next search looks at the whole path (a ghost loaded mid-lap). */
  lose(): void {
    this.index = -1;
  }

  /**
   * The ghost's lap time, s, at the point of its path nearest to (xM, yM), searched from the
   * last match; NaN for a ghost with fewer than two samples.
   */
  timeAt(g: Ghost, xM: number, yM: number): number {
    const n = g.xM.length;
    if (n < 2) return Number.NaN;
    const xs = g.xM;
    const ys = g.yM;
    let i: number;
    let best: number;
    if (this.index < 0) {
      // The whole path.
      i = 0;
      best = dist2(xs, ys, 0, xM, yM);
      // Stryker disable next-line EqualityOperator: at k = n the Float64Array reads undefined, the distance is NaN and `d < best` is false; `>=` is killed.
      for (let k = 1; k < n; k++) {
        const d = dist2(xs, ys, k, xM, yM);
        if (d < best) {
          best = d;
          i = k;
        }
      }
    } else {
      const from = Math.min(this.index, n - 1);
      i = from;
      best = dist2(xs, ys, i, xM, yM);
      // A little back, in case the car fell behind the last match, then forwards through the
      // window, extended while the nearest point so far is in its last quarter.
      let end = Math.min(n, from + AHEAD_SAMPLES);
      for (let k = Math.max(0, from - BACK_SAMPLES); k < end; k++) {
        const d = dist2(xs, ys, k, xM, yM);
        if (d < best) {
          best = d;
          i = k;
        }
        // Stryker disable next-line ConditionalExpression,LogicalOperator,EqualityOperator: i never decreases in this loop, so growing the window at the first k where i is in its last quarter (`true` for k === end − 1, `||`) grows it exactly as at k = end − 1; with end = n (`true`, `<=` for end < n) the growth is capped at n, no change (checked on 12,000 random matches); `k !== end − 1` and `i >= …` are killed.
        if (k === end - 1 && end < n && i > end - AHEAD_SAMPLES / 4) {
          end = Math.min(n, end + AHEAD_SAMPLES);
        }
      }
    }
    this.index = i;
    // Project on the segment before and after sample i; keep the nearer projection.
    let tBest = i;
    let dBest = best;
    for (let side = -1; side <= 0; side++) {
      const a = i + side;
      const b = a + 1;
      // Stryker disable next-line ConditionalExpression,LogicalOperator,EqualityOperator: a segment past either end reads undefined from the Float64Array, so its u, d are NaN and `d < dBest` is false (the same as skipping it; `b > n` likewise); `a <= 0` is killed.
      if (a < 0 || b >= n) continue;
      const ex = xs[b]! - xs[a]!;
      const ey = ys[b]! - ys[a]!;
      const len2 = ex * ex + ey * ey;
      // Stryker disable next-line ConditionalExpression: a segment of no length gives u = 0/0 = NaN and d NaN, which `d < dBest` rejects as the skip does; `true` and `!==` are killed.
      if (len2 === 0) continue;
      const u = Math.min(1, Math.max(0, ((xM - xs[a]!) * ex + (yM - ys[a]!) * ey) / len2));
      const px = xs[a]! + u * ex - xM;
      const py = ys[a]! + u * ey - yM;
      const d = px * px + py * py;
      if (d < dBest) {
        dBest = d;
        tBest = a + u;
      }
    }
    return Math.min(g.lapTimeS, tBest * g.sampleDtS);
  }
}
