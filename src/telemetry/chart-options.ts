/**
 * The charts' uPlot options: scales (fixed where the parameters bound them), axes, series
 * and legends, the shared cursor of the time charts, and the draw hooks (./chart-markers).
 */
import uPlot from './uplot';
import type { CarParams } from 'car-physics-engine';
import { WHEEL_NAMES } from 'car-physics-engine/model';
import { gearLabel } from '../render/labels';
import { type ChartState, drawMarkers, drawOperatingPoints } from './chart-markers';
import { linePath } from './line-path';
import {
  ALPHA_FRONT_COLOR,
  ALPHA_REAR_COLOR,
  type ChartId,
  type TimeSeriesSpec,
  WHEEL_COLORS,
} from './chart-series';

/** Options of `mountTelemetry`. Only `params` is required. */
export interface TelemetryOptions {
  /** The current car parameters (peaks, static loads, redline, tyre curves). */
  params: CarParams;
  /** Most redraws per second, Hz. Default 20. Clamped to [10, 30]. */
  redrawHz?: number;
  /** Plot height of each chart (axes included, legend excluded), CSS px. Default 170. */
  chartHeightPx?: number;
  /** Chart width when the container has no layout width (e.g. in a test DOM), CSS px. Default 360. */
  fallbackWidthPx?: number;
  /** Charts shown at first; the rest start hidden. Default: the lecture's (DEFAULT_CHART_IDS). */
  visible?: readonly ChartId[];
  /** Axes of the slip chart and the tyre curves span ±span × the peak slip. Default 5. Range [2, 50]. */
  peakSpan?: number;
  /** Points per tyre curve. Default 241. Range [3, 4001]. */
  curvePoints?: number;
  /**
   * Live charts draw at most about this many points per CSS pixel of chart width (min/max
   * decimation of the window; paused charts draw every sample). Default 0.75. Range [0.25, 8].
   */
  livePointsPerPx?: number;
  /**
   * Time a `frame` may spend drawing, ms: the charts of one update are drawn one after
   * another until this is used up, and the rest in the next frames (one update still reads
   * the window once, so every chart of it shows the same samples). At least one chart is
   * drawn per frame. Default 1. Infinity draws every chart in one frame.
   */
  frameBudgetMs?: number;
  /** Frame durations kept for `redrawStats`. Default 600. */
  timingSamples?: number;
  /** Window lengths offered in the toolbar, s (those above the recorder's history are dropped). */
  windowChoicesS?: readonly number[];
  /** Name of the downloaded CSV file. Default 'telemetry.csv'. */
  csvFilename?: string;
  /** Clock for the throttle and the redraw timings, ms. Default `performance.now`. */
  now?: () => number;
}

/** What the options read from the charts they belong to. */
export interface OptionsContext {
  /** Text colour of the axes (the page's theme). */
  readonly foreground: string;
  /** Cursor sync key shared by the time charts of one panel. */
  readonly syncKey: string;
  /** Initial size, CSS px (the charts are resized to their container). */
  readonly widthPx: number;
  readonly heightPx: number;
  /** Forward gears (the gear axis shows −1…n). */
  gearCount(): number;
  /** The cursor of a time chart moved. */
  onCursor(u: uPlot): void;
}

/**
 * The width of the charts' lines: one device pixel, in CSS px (uPlot scales widths by the
 * pixel ratio). Skia rasterises a stroke of at most one device pixel as a hairline, which on
 * a software canvas (no GPU) is about nine times faster than a 1.25 px stroke: the charts'
 * largest cost at 4× CPU throttling (docs/tests.md#benchmarks).
 */
export const hairlineCss = (): number => 1 / (uPlot.pxRatio > 0 ? uPlot.pxRatio : 1);

/** A value for a legend: fixed digits and a unit, or '—'. */
export const fmt = (v: number | null | undefined, digits: number, unit = ''): string =>
  v == null || !Number.isFinite(v) ? '—' : `${v.toFixed(digits)}${unit}`;

/** Rounds up to a "nice" bound: 1, 2 or 5 × 10^k. */
function niceCeil(v: number): number {
  if (!(v > 0)) return 1;
  const p = 10 ** Math.floor(Math.log10(v));
  const m = v / p;
  return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * p;
}

/** Width of a y axis' values and of its label, CSS px. */
const Y_AXIS_PX = 44;
const AXIS_LABEL_PX = 14;
/** Room a right y axis takes (values + label), CSS px. */
const RIGHT_AXIS_PX = Y_AXIS_PX + AXIS_LABEL_PX;

const AXIS_LABELS: Record<string, string> = {
  ratio: 'slip ratio',
  deg: 'slip angle (°)',
  kN: 'load (kN)',
  rpm: 'rpm',
  gear: 'gear',
  kmh: 'km/h',
  g: 'g',
  Nm: 'torque (N·m)',
  activity: 'acting (0…1)',
  clutchRpm: 'clutch slip (rpm)',
};

/** A nice bound of the data's extent away from zero, at least `floor`. */
const niceBound = (v: number, floor: number): number => niceCeil(Math.max(floor, Math.abs(v)));

/**
 * Scales that follow the data (no parameter bounds them), by key: the range from zero (or a
 * nice bound below it) to a nice bound above the data.
 */
const AUTO_RANGES: Readonly<Record<string, (min: number, max: number) => uPlot.Range.MinMax>> = {
  kmh: (_min, max) => [0, niceCeil(Math.max(20, max))],
  Nm: (min, max) => [min < -1 ? -niceBound(min, 100) : 0, niceBound(max, 100)],
  clutchRpm: (min, max) => [min < -1 ? -niceBound(min, 100) : 0, niceBound(max, 100)],
};

/** A scale whose range is read from the chart's `ranges` (fixed, set by applyReference). */
function fixedScale(state: ChartState, key: string): uPlot.Scale {
  return { auto: false, range: (): uPlot.Range.MinMax => state.ranges.get(key)! };
}

function axisCommon(ctx: OptionsContext): Partial<uPlot.Axis> {
  return {
    stroke: ctx.foreground,
    grid: { stroke: 'rgba(128,128,128,0.22)', width: 1 },
    ticks: { stroke: 'rgba(128,128,128,0.4)', width: 1, size: 4 },
    font: '11px system-ui, sans-serif',
    labelFont: '11px system-ui, sans-serif',
    labelSize: AXIS_LABEL_PX,
  };
}

function markerHook(ctx: OptionsContext, state: ChartState): (u: uPlot) => void {
  return (u) => drawMarkers(u, state.markers, ctx.foreground);
}

/** The options of a time chart of `specs` (its series), sharing the cursor with the others. */
export function timeOptions(
  ctx: OptionsContext,
  state: ChartState,
  specs: readonly TimeSeriesSpec[],
): uPlot.Options {
  const xRange: uPlot.Range.MinMax = [0, 1];
  const scales: uPlot.Scales = {
    // Sim seconds, not Unix time; the range is exactly what setScale asks for.
    x: {
      time: false,
      auto: false,
      range: (_u, min, max) => {
        xRange[0] = min;
        xRange[1] = max;
        return xRange;
      },
    },
  };
  for (const s of specs) {
    if (scales[s.scale]) continue;
    const auto = AUTO_RANGES[s.scale];
    scales[s.scale] = auto
      ? { auto: true, range: (_u, min, max) => auto(min ?? 0, max ?? 0) }
      : fixedScale(state, s.scale);
  }
  const common = axisCommon(ctx);
  const yScales = [...new Set(specs.map((s) => s.scale))];
  const axes: uPlot.Axis[] = [
    {
      ...common,
      scale: 'x',
      size: 28,
      values: (_u, splits) => splits.map((v) => `${+v.toFixed(2)} s`),
    },
  ];
  yScales.forEach((key, i) => {
    const axis: uPlot.Axis = {
      ...common,
      scale: key,
      side: i === 0 ? 3 : 1,
      label: AXIS_LABELS[key] ?? key,
      size: Y_AXIS_PX,
      space: key === 'gear' ? 11 : 24,
    };
    if (i > 0) axis.grid = { show: false };
    if (key === 'gear') {
      const gearSplits: number[] = [];
      axis.splits = () => {
        // Integer gears −1…n; rebuilt only when the gear count changes.
        const n = ctx.gearCount();
        if (gearSplits.length !== n + 2) {
          gearSplits.length = 0;
          for (let g = -1; g <= n; g++) gearSplits.push(g);
        }
        return gearSplits;
      };
      axis.values = (_u, splits) => splits.map(gearLabel);
    }
    axes.push(axis);
  });
  const series: uPlot.Series[] = [
    { label: 't', value: (_u, v) => fmt(v, 2, ' s') },
    ...specs.map((s): uPlot.Series => {
      const out: uPlot.Series = {
        label: s.label,
        scale: s.scale,
        stroke: s.color,
        width: hairlineCss(),
        points: { show: false },
        value:
          s.channel === 'gear'
            ? (_u, v) => (v == null ? '—' : gearLabel(v))
            : (_u, v) => fmt(v, s.digits, s.unit),
      };
      out.paths = s.stepped ? uPlot.paths.stepped!({ align: 1 }) : linePath;
      if (s.dash) out.dash = [...s.dash];
      return out;
    }),
  ];
  const opts: uPlot.Options = {
    width: ctx.widthPx,
    height: ctx.heightPx,
    series,
    scales,
    axes,
    legend: { show: true, live: true },
    cursor: {
      sync: { key: ctx.syncKey, setSeries: false, scales: ['x', null] },
      drag: { x: true, y: false, setScale: true },
      points: { size: 5 },
    },
    hooks: {
      draw: [markerHook(ctx, state)],
      setCursor: [
        // The tyre charts follow the time cursor (one sample), else the newest sample.
        (u) => ctx.onCursor(u),
      ],
    },
  };
  // Without a right axis, keep its room free, so that the time axes of the stack line up.
  if (yScales.length === 1) opts.padding = [null, RIGHT_AXIS_PX, null, null];
  return opts;
}

/**
 * The options of a tyre chart: the curve(s) of the tyre in use, and each wheel's operating
 * point (`opX`, `opY`, per wheel: slip and force over load) as a dot and in the legend.
 */
export function curveOptions(
  ctx: OptionsContext,
  id: ChartId,
  state: ChartState,
  opX: Float64Array,
  opY: Float64Array,
): uPlot.Options {
  const isLong = id === 'tyreLong';
  const common = axisCommon(ctx);
  const xDigits = isLong ? 3 : 2;
  const xUnit = isLong ? '' : '°';
  const curves: uPlot.Series[] = isLong
    ? [
        {
          label: 'F_x/W',
          stroke: ctx.foreground,
          width: hairlineCss(),
          paths: linePath,
          points: { show: false },
          value: (u, v) => (u.cursor.left! >= 0 ? fmt(v, 3) : ''),
        },
      ]
    : [
        {
          label: 'front',
          stroke: ALPHA_FRONT_COLOR,
          width: hairlineCss(),
          paths: linePath,
          points: { show: false },
          value: (u, v) => (u.cursor.left! >= 0 ? fmt(v, 3) : ''),
        },
        {
          label: 'rear',
          stroke: ALPHA_REAR_COLOR,
          width: hairlineCss(),
          paths: linePath,
          points: { show: false },
          value: (u, v) => (u.cursor.left! >= 0 ? fmt(v, 3) : ''),
        },
      ];
  const firstWheel = 1 + curves.length;
  const wheels = WHEEL_NAMES.map((w, k): uPlot.Series => ({
    label: w,
    stroke: WHEEL_COLORS[k]!,
    fill: WHEEL_COLORS[k]!,
    width: 0,
    paths: () => null,
    points: { show: false },
    // The legend shows this wheel's operating point (slip → force/load).
    value: () => `${fmt(opX[k], xDigits, xUnit)} → ${fmt(opY[k], 3)}`,
  }));
  return {
    width: ctx.widthPx,
    height: ctx.heightPx,
    series: [
      // The curve's own values only under the cursor (the legend shows the wheels otherwise).
      {
        label: isLong ? 'σ' : 'α',
        value: (u, v) => (u.cursor.left! >= 0 ? fmt(v, xDigits, xUnit) : ''),
      },
      ...curves,
      ...wheels,
    ],
    scales: {
      x: { time: false, ...fixedScale(state, 'x') },
      y: fixedScale(state, 'y'),
    },
    axes: [
      {
        ...common,
        scale: 'x',
        size: 28,
        label: isLong ? 'slip ratio σ' : 'slip angle α (°)',
        space: 36,
      },
      { ...common, scale: 'y', label: isLong ? 'F_x / W' : 'F_y / W', size: 40, space: 24 },
    ],
    legend: { show: true, live: true },
    cursor: { drag: { x: false, y: false, setScale: false }, points: { size: 5 } },
    hooks: {
      draw: [
        markerHook(ctx, state),
        (u) =>
          drawOperatingPoints(
            u,
            firstWheel,
            opX,
            opY,
            state.ranges.get('x')!,
            state.ranges.get('y')!,
          ),
      ],
    },
  };
}
