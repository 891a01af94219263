/**
 * The lab's plots (uPlot, as the telemetry's charts): one curve of a test's series per setup,
 * the setups overlaid in their colours. Which curves there are is the table PLOTS; a plot is
 * offered when at least one setup's report has its series. The setups' curves have their own
 * x values, so they are joined on one x axis (uPlot.join, gaps spanned).
 */
import uPlot from '../../telemetry/uplot';
import 'uplot/dist/uPlot.min.css';
import type { TestName } from '../../lab/lab';
import type { LabColumn } from './lab-table';

/** A plot of a test's series. */
export interface LabPlotSpec {
  readonly id: string;
  readonly test: TestName;
  /** The series' name in the report and its columns. */
  readonly series: string;
  readonly x: string;
  readonly y: string;
  readonly title: string;
  readonly xLabel: string;
  readonly yLabel: string;
}

/** Every plot the lab offers, in order (the skidpad and the step steer first). */
export const PLOTS: readonly LabPlotSpec[] = [
  {
    id: 'skidpad-steer',
    test: 'skidpad',
    series: 'steer',
    x: 'lateralG',
    y: 'steerDeg',
    title: 'Skidpad: road-wheel steer against lateral acceleration',
    xLabel: 'lateral acceleration (g)',
    yLabel: 'steer (°)',
  },
  {
    id: 'step-yaw',
    test: 'stepSteer',
    series: 'response',
    x: 'tS',
    y: 'yawRateDegps',
    title: 'Step steer: yaw rate over time',
    xLabel: 'time (s)',
    yLabel: 'yaw rate (°/s)',
  },
  {
    id: 'accel-speed',
    test: 'acceleration',
    series: 'speed',
    x: 'tS',
    y: 'speedKmh',
    title: 'Acceleration: speed over time',
    xLabel: 'time (s)',
    yLabel: 'speed (km/h)',
  },
  {
    id: 'braking-speed',
    test: 'braking',
    series: 'stop',
    x: 'tS',
    y: 'speedKmh',
    title: 'Braking: speed over time',
    xLabel: 'time (s)',
    yLabel: 'speed (km/h)',
  },
  {
    id: 'top-speed',
    test: 'topSpeed',
    series: 'speed',
    x: 'tS',
    y: 'speedKmh',
    title: 'Top speed: speed over time',
    xLabel: 'time (s)',
    yLabel: 'speed (km/h)',
  },
  {
    id: 'coast-load',
    test: 'coastDown',
    series: 'roadLoad',
    x: 'speedKmh',
    y: 'forceN',
    title: 'Coast-down: road load against speed',
    xLabel: 'speed (km/h)',
    yLabel: 'road load (N)',
  },
  {
    id: 'lane-path',
    test: 'laneChange',
    series: 'path',
    x: 'xM',
    y: 'yM',
    title: 'Lane change: path of the fastest clean run',
    xLabel: 'distance along the course (m)',
    yLabel: 'sideways (m)',
  },
  {
    id: 'sine-yaw',
    test: 'sineWithDwell',
    series: 'largestLeft',
    x: 'tS',
    y: 'yawRateDegps',
    title: 'Sine with dwell: yaw rate of the largest run to the left',
    xLabel: 'time (s)',
    yLabel: 'yaw rate (°/s)',
  },
];

/** The setups' colours, in the order of the pickers. */
export const SETUP_COLORS = ['#7fd3ff', '#ffb347', '#8be28b', '#f78fb3'] as const;

/**
 * The (x, y) points of a setup's curve for `spec`, x rising; null when it has none. The points
 * are taken in the run's order (reversed when x falls over the run, as the speed of a
 * coast-down), keeping each point whose x is above every one before it: a skidpad's curve
 * then ends at the highest lateral acceleration, where the car left the radius.
 */
export function plotPoints(spec: LabPlotSpec, column: LabColumn): [number[], number[]] | null {
  const r = column.reports.find((rep) => rep.test === spec.test && !rep.skipped);
  const s = r?.series[spec.series];
  const xs = s?.[spec.x];
  const ys = s?.[spec.y];
  if (!xs || !ys || xs.length === 0) return null;
  const idx = xs.map((_, i) => i).filter((i) => Number.isFinite(xs[i]!) && Number.isFinite(ys[i]!));
  if (idx.length === 0) return null;
  if (xs[idx[idx.length - 1]!]! < xs[idx[0]!]!) idx.reverse();
  const keep: number[] = [];
  let max = -Infinity;
  for (const i of idx) {
    if (xs[i]! > max) {
      keep.push(i);
      max = xs[i]!;
    }
  }
  return [keep.map((i) => xs[i]!), keep.map((i) => ys[i]!)];
}

/** The plots that at least one column has data for. */
export function availablePlots(columns: readonly LabColumn[]): LabPlotSpec[] {
  return PLOTS.filter((p) => columns.some((c) => plotPoints(p, c) !== null));
}

/** A drawn plot; `destroy` removes it. */
export interface LabPlot {
  readonly element: HTMLElement;
  destroy(): void;
}

/** Draws `spec` for every column with data into `host`, `widthPx` wide. */
export function drawPlot(
  host: HTMLElement,
  spec: LabPlotSpec,
  columns: readonly LabColumn[],
  widthPx: number,
): LabPlot {
  const tables: uPlot.AlignedData[] = [];
  const series: uPlot.Series[] = [{ label: spec.xLabel }];
  columns.forEach((c, i) => {
    const pts = plotPoints(spec, c);
    if (!pts) return;
    tables.push(pts);
    series.push({
      label: c.label,
      stroke: SETUP_COLORS[i % SETUP_COLORS.length] ?? '#7fd3ff',
      width: 1.5,
      spanGaps: true,
      points: { show: false },
    });
  });
  const data = tables.length === 1 ? tables[0]! : uPlot.join(tables);
  const axis = (label: string): uPlot.Axis => ({
    label,
    stroke: '#c8d0da',
    grid: { stroke: '#2a3039', width: 1 },
    ticks: { stroke: '#2a3039', width: 1 },
  });
  const opts: uPlot.Options = {
    title: spec.title,
    width: Math.max(260, Math.round(widthPx)),
    height: 240,
    scales: { x: { time: false } },
    axes: [axis(spec.xLabel), axis(spec.yLabel)],
    series,
    cursor: { drag: { x: true, y: false } },
    legend: { show: true },
  };
  const u = new uPlot(opts, data, host);
  u.root.classList.add('lab-plot');
  u.root.setAttribute('role', 'img');
  u.root.setAttribute(
    'aria-label',
    `${spec.title}, ${series.length - 1} setup${series.length === 2 ? '' : 's'} overlaid`,
  );
  return { element: u.root, destroy: () => u.destroy() };
}
