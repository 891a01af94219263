/**
 * A line path builder for uPlot (`series.paths`) that draws what uPlot's own `linear` builder
 * draws for our charts, without its per-point closures: the data are x-sorted number arrays
 * on linear scales, x across (`ori` 0, `dir` 1), y up.
 *
 * Why: uPlot's builder maps each point through two closures (`pixelForX`, `pixelForY`) that
 * return boxed numbers; at ~30 chart draws a second that was 3.5 MB/s of garbage, a minor
 * garbage collection every ~0.35 s, and the largest share of the charts' script at 4× CPU
 * throttling (a heap sampling profile of `npm run bench:browser`'s drive). Here each point
 * is a few arithmetic operations on locals.
 *
 * The picture is uPlot's: every point, its position rounded to the canvas pixel (`pxAlign`
 * 1); when there are at least four points per pixel column (a paused chart over a long
 * window), each column as uPlot decimates it: in, the extremes, out
 * (tests/telemetry/line-path.dom.test.ts compares the two on random data). One difference: a
 * value that is null or not finite lifts the pen here (uPlot clips a null gap away and draws
 * straight across a NaN); the recorder's channels are finite, so the charts never have one.
 */
import type uPlot from 'uplot';

/**
 * uPlot `series.paths` for a straight-line series (see the module comment). Returns the
 * stroke only: no fill, gaps clip or band.
 */
export const linePath: uPlot.Series.PathBuilder = (u, seriesIdx, idx0, idx1) => {
  const series = u.series[seriesIdx]!;
  const xs = u.scales[u.series[0]!.scale ?? 'x']!;
  const ys = u.scales[series.scale ?? 'y']!;
  const dataX = u.data[0] as ArrayLike<number>;
  const dataY = u.data[seriesIdx] as ArrayLike<number | null | undefined>;
  const stroke = new Path2D();
  const paths: uPlot.Series.Paths = { stroke, fill: null, clip: null, band: null, flags: 0 };
  const x0 = xs.min ?? 0;
  const x1 = xs.max ?? 1;
  const y0 = ys.min ?? 0;
  const y1 = ys.max ?? 1;
  if (!(x1 > x0) || !(y1 > y0) || idx1 < idx0) return paths;
  const { left, top, width, height } = u.bbox;
  const dx = x1 - x0;
  const dy = y1 - y0;
  const decimate = idx1 - idx0 >= width * 4;
  const xKey = u.series[0]!.scale ?? 'x';
  // Pixel row of a value (uPlot's valToPosV, the same order of operations so that the
  // rounding lands on the same pixel).
  const rowOf = (v: number): number => Math.round(top + height * (1 - (v - y0) / dy));
  let penDown = false;
  // The pixel column being gathered (decimation only, as uPlot does it): its x, the value
  // where the next one begins (posToVal of the next canvas pixel), and its first, lowest,
  // highest and last value.
  let colX = NaN;
  let nextColX = -Infinity;
  let inV = 0;
  let minV = 0;
  let maxV = 0;
  let outV = 0;
  for (let i = idx0; i <= idx1; i++) {
    const v = dataY[i];
    if (v == null || !Number.isFinite(v)) {
      if (decimate && penDown) flushColumn(stroke, colX, rowOf, inV, minV, maxV, outV);
      penDown = false;
      colX = NaN;
      nextColX = -Infinity;
      continue;
    }
    const xv = dataX[i]!;
    // uPlot's valToPosH, likewise (skipped while the point is before the next column).
    const x = decimate && xv < nextColX ? colX : Math.round(left + width * ((xv - x0) / dx));
    if (decimate && x === colX) {
      if (v < minV) minV = v;
      else if (v > maxV) maxV = v;
      outV = v;
      continue;
    }
    if (decimate && penDown) flushColumn(stroke, colX, rowOf, inV, minV, maxV, outV);
    if (penDown) stroke.lineTo(x, rowOf(v));
    else stroke.moveTo(x, rowOf(v));
    penDown = true;
    if (decimate) {
      colX = x;
      nextColX = u.posToVal(x + 1, xKey, true);
      inV = minV = maxV = outV = v;
    }
  }
  if (decimate && penDown) flushColumn(stroke, colX, rowOf, inV, minV, maxV, outV);
  return paths;
};

/**
 * Closes one pixel column of a decimated line (uPlot's `drawAcc`, which compares rows, not
 * values): to the rows of its lowest and highest value where they are neither the row it
 * came in on nor the one it goes out on, then out on its last.
 */
function flushColumn(
  p: Path2D,
  x: number,
  rowOf: (v: number) => number,
  inV: number,
  minV: number,
  maxV: number,
  outV: number,
): void {
  const lo = rowOf(minV);
  const hi = rowOf(maxV);
  if (lo === hi) return;
  const inRow = rowOf(inV);
  const outRow = rowOf(outV);
  if (inRow !== lo && outRow !== lo) p.lineTo(x, lo);
  if (inRow !== hi && outRow !== hi) p.lineTo(x, hi);
  p.lineTo(x, outRow);
}
