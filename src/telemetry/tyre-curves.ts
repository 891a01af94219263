/**
 * The tyre charts' data: the curves of the tyre in use (F_x/W against slip ratio, F_y/W
 * against slip angle for the front and rear axle) sampled into columns that uPlot draws, and
 * each wheel's operating point read from the recorder. Allocated once; `sample` (on a
 * parameter change) and `readOperatingPoints` (per redraw) allocate nothing.
 */
import type uPlot from 'uplot';
import { type CarParams, channelIndex } from 'car-physics-engine';
import { WHEEL_NAMES } from 'car-physics-engine/model';
import { type ChartReference, DEG_PER_RAD, sampleTyreCurves } from './reference';
import type { ColumnRing } from './ring-buffer';

/** Channel columns read for the tyre operating points, per wheel. */
const ch = (name: string): number => {
  const i = channelIndex(name);
  if (i < 0) throw new Error(`unknown telemetry channel: ${name}`);
  return i;
};
const OP_SLIP_RATIO = WHEEL_NAMES.map((w) => ch(`slipRatio${w}`));
const OP_LOAD = WHEEL_NAMES.map((w) => ch(`load${w}`));
const OP_FORCE_LONG = WHEEL_NAMES.map((w) => ch(`forceLong${w}`));
const OP_FORCE_LAT = WHEEL_NAMES.map((w) => ch(`forceLat${w}`));
const OP_SLIP_ANGLE = [
  ch('slipAngleFront'),
  ch('slipAngleFront'),
  ch('slipAngleRear'),
  ch('slipAngleRear'),
];

/** The curves and operating points of the two tyre charts. */
export class TyreCurves {
  readonly longX: Float64Array;
  readonly longY: Float64Array;
  readonly latX: Float64Array;
  readonly latFrontY: Float64Array;
  readonly latRearY: Float64Array;
  /** uPlot data of the longitudinal chart: slip ratio, F_x/W, then a (null) column per wheel. */
  readonly longData: uPlot.AlignedData;
  /** uPlot data of the lateral chart: slip angle (°), front and rear F_y/W, a column per wheel. */
  readonly latData: uPlot.AlignedData;
  /** Operating points, per wheel: slip ratio and F_x/W, slip angle (°) and F_y/W. */
  readonly opSlip = new Float64Array(4);
  readonly opLong = new Float64Array(4);
  readonly opAngle = new Float64Array(4);
  readonly opLat = new Float64Array(4);

  /** Curves of `points` points each (3…4001). */
  constructor(points: number) {
    const n = Math.min(4001, Math.max(3, Math.round(points)));
    this.longX = new Float64Array(n);
    this.longY = new Float64Array(n);
    this.latX = new Float64Array(n);
    this.latFrontY = new Float64Array(n);
    this.latRearY = new Float64Array(n);
    const nulls = (): (number | null)[] => new Array<number | null>(n).fill(null);
    this.longData = [this.longX, this.longY, nulls(), nulls(), nulls(), nulls()];
    this.latData = [this.latX, this.latFrontY, this.latRearY, nulls(), nulls(), nulls(), nulls()];
  }

  /** Samples the curves of `params` over ±`span` × the peak slips of `ref`. */
  sample(params: CarParams, ref: ChartReference, span: number): void {
    sampleTyreCurves(
      params,
      ref,
      span,
      this.longX,
      this.longY,
      this.latX,
      this.latFrontY,
      this.latRearY,
    );
  }

  /**
   * Fills the operating points from the recorder's sample number `hoverAbs` (absolute, the
   * one under the cursor), or from the newest when it is −1 or no longer held.
   */
  readOperatingPoints(ring: ColumnRing, hoverAbs: number): void {
    const n = ring.length;
    let i = n - 1;
    if (hoverAbs >= 0) {
      const k = hoverAbs - ring.firstAbsolute;
      if (k >= 0 && k < n) i = k;
    }
    if (i < 0) {
      this.opSlip.fill(NaN);
      this.opLong.fill(NaN);
      this.opAngle.fill(NaN);
      this.opLat.fill(NaN);
      return;
    }
    // Read the columns in place (ColumnRing.get would return boxed doubles).
    const p = ring.slot(i);
    const cols = ring.columns;
    for (let w = 0; w < 4; w++) {
      const load = cols[OP_LOAD[w]!]![p]!;
      const inv = load > 0 ? 1 / load : NaN;
      this.opSlip[w] = cols[OP_SLIP_RATIO[w]!]![p]!;
      this.opLong[w] = cols[OP_FORCE_LONG[w]!]![p]! * inv;
      this.opAngle[w] = cols[OP_SLIP_ANGLE[w]!]![p]! * DEG_PER_RAD;
      this.opLat[w] = cols[OP_FORCE_LAT[w]!]![p]! * inv;
    }
  }
}
