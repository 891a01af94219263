// @vitest-environment happy-dom
import 'vitest-canvas-mock';
import fc from 'fast-check';
import uPlot from 'uplot';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { linePath } from '../../src/telemetry/line-path';

/** A Path2D that records the points it is given (moveTo starts a new run). */
class RecordingPath {
  readonly runs: [number, number][][] = [];
  moveTo(x: number, y: number): void {
    this.runs.push([[x, y]]);
  }
  lineTo(x: number, y: number): void {
    // On an empty path lineTo acts as moveTo (the canvas spec), which uPlot relies on.
    if (this.runs.length === 0) this.runs.push([]);
    this.runs[this.runs.length - 1]!.push([x, y]);
  }
  rect(): void {}
}

const WIDTH = 300;
const HEIGHT = 150;

/**
 * A uPlot chart over the data (x 0…xMax, y fixed to [-1, 1]), drawn once so that its scales
 * and bbox are set (uPlot draws in a microtask after it is made).
 */
async function chart(
  xs: Float64Array,
  ys: (number | null)[] | Float64Array,
  xMax: number,
): Promise<uPlot> {
  const host = document.createElement('div');
  document.body.appendChild(host);
  const u = new uPlot(
    {
      width: WIDTH,
      height: HEIGHT,
      series: [{}, { stroke: 'red', points: { show: false } }],
      scales: { x: { time: false, range: [0, xMax] }, y: { range: [-1, 1] } },
      axes: [{ show: false }, { show: false }],
      legend: { show: false },
      cursor: { show: false },
    },
    [xs, ys as Float64Array],
    host,
  );
  await new Promise((resolve) => setTimeout(resolve, 0));
  return u;
}

/** The points of the stroke `build` returns, Path2D recording while it runs (only then: uPlot's own drawing wants the canvas mock's). */
function pointsOf(build: () => uPlot.Series.Paths | null): [number, number][][] {
  vi.stubGlobal('Path2D', RecordingPath);
  try {
    return (build()!.stroke as unknown as RecordingPath).runs;
  } finally {
    vi.unstubAllGlobals();
  }
}

describe('linePath', () => {
  afterEach(() => {
    document.body.innerHTML = '';
  });

  it('puts each point where the linear scales put it, rounded to the canvas pixel', async () => {
    const xs = Float64Array.of(0, 1, 2, 4);
    const ys = Float64Array.of(-1, 1, 0, 0.5);
    const u = await chart(xs, ys, 4);
    const { left, top, width, height } = u.bbox;
    const px = (x: number) => Math.round(left + (x / 4) * width);
    const py = (y: number) => Math.round(top + ((1 - y) / 2) * height);
    const runs = pointsOf(() => linePath(u, 1, 0, 3));
    expect(runs).toEqual([[0, 1, 2, 3].map((i) => [px(xs[i]!), py(ys[i]!)])]);
    // The bottom-left and top of the plot: y = −1 at the bottom edge, y = 1 at the top edge.
    expect(runs[0]![0]).toEqual([Math.round(left), Math.round(top + height)]);
    expect(runs[0]![1]![1]).toBe(Math.round(top));
  });

  it('lifts the pen at a null or non-finite value and draws only the given index range', async () => {
    const xs = Float64Array.of(0, 1, 2, 3, 4, 5);
    const ys = [0, 0.5, null, 0.2, Number.NaN, 0.1];
    const u = await chart(xs, ys, 5);
    const runs = pointsOf(() => linePath(u, 1, 0, 5));
    expect(runs.map((r) => r.length)).toEqual([2, 1, 1]);
    const some = pointsOf(() => linePath(u, 1, 1, 3));
    expect(some.map((r) => r.length)).toEqual([1, 1]);
  });

  it('draws the same points as uPlot’s own linear builder, decimated or not', async () => {
    const linear = uPlot.paths.linear!();
    let decimated = 0;
    let plain = 0;
    await fc.assert(
      fc.asyncProperty(
        fc.integer({ min: 2, max: 3000 }),
        fc.array(fc.double({ min: -1.2, max: 1.2, noNaN: true }), { minLength: 8, maxLength: 64 }),
        async (n, shape) => {
          // A sorted x (uneven steps) and a y that wanders inside and a little outside the range.
          const xs = new Float64Array(n);
          const ys = new Float64Array(n);
          for (let i = 0; i < n; i++) {
            xs[i] = i + 0.5 * Math.sin(i * 1.7) * 0.9;
            ys[i] = shape[i % shape.length]! * Math.cos(i * 0.01);
          }
          const u = await chart(xs, ys, n);
          if (n - 1 >= u.bbox.width * 4) decimated++;
          else plain++;
          const ours = pointsOf(() => linePath(u, 1, 0, n - 1));
          const theirs = pointsOf(() => linear(u, 1, 0, n - 1));
          u.destroy();
          expect(ours).toEqual(theirs);
        },
      ),
      { numRuns: 60, seed: 7 },
    );
    // Both of uPlot's branches were compared (at least four points per pixel column, or not).
    expect(decimated).toBeGreaterThan(5);
    expect(plain).toBeGreaterThan(5);
  });
});
