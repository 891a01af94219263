/**
 * The cones of a lab test, where the test ran (its own coordinates, the same as the page's
 * world: x east, y north, metres), for watching a run on the track: the ISO 3888-2 lane
 * change's three coned lanes, sized for the setup's `chassis.widthM` (./lane-change.ts), and
 * the ISO 4138 skid pad's 40 m circle (./skidpad.ts). Other tests run on open ground and have
 * none. Pure; allocates once per call.
 */
import { laneChangeTrack } from './lane-change';
import { SKIDPAD_CENTRE_M, SKIDPAD_RADIUS_M } from './skidpad';
import type { LabReport } from './types';

/** Radius of a cone's base as the view draws it, m (the lanes' edges are tangent to it). */
export const CONE_BASE_M = 0.22;
/** Most distance between two cones along a lane's edge, m. */
export const LANE_CONE_SPACING_M = 3;
/** Half the width of the lane marked round the skid pad's circle, m, and the cones' spacing, °. */
export const SKIDPAD_LANE_HALF_M = 2;
export const SKIDPAD_CONE_STEP_DEG = 10;

/**
 * Cone positions for `report`'s test, x and y interleaved, m: along both edges of each lane
 * of the lane change (every LANE_CONE_SPACING_M at most, ends included, each cone just outside
 * its edge so that the edge touches its base, as ISO 3888-2 places them), or on both sides of
 * the skid pad's circle; empty for the other tests.
 */
export function labCones(report: Pick<LabReport, 'test' | 'params'>): Float64Array {
  const out: number[] = [];
  if (report.test === 'laneChange') {
    for (const lane of laneChangeTrack(report.params.chassis.widthM)) {
      const len = lane.x1 - lane.x0;
      const n = Math.max(1, Math.ceil(len / LANE_CONE_SPACING_M));
      for (let k = 0; k <= n; k++) {
        const x = lane.x0 + (len * k) / n;
        out.push(x, lane.left + CONE_BASE_M, x, lane.right - CONE_BASE_M);
      }
    }
  } else if (report.test === 'skidpad') {
    const { x, y } = SKIDPAD_CENTRE_M;
    for (let deg = 0; deg < 360; deg += SKIDPAD_CONE_STEP_DEG) {
      const a = (deg * Math.PI) / 180;
      for (const r of [
        SKIDPAD_RADIUS_M - SKIDPAD_LANE_HALF_M,
        SKIDPAD_RADIUS_M + SKIDPAD_LANE_HALF_M,
      ]) {
        out.push(x + r * Math.cos(a), y + r * Math.sin(a));
      }
    }
  }
  return Float64Array.from(out);
}
