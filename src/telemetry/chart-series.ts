/**
 * What the time charts plot: their series (channel, display factor, scale, colour, legend
 * format) and the shared palette. The drivetrain's charts (torques at the wheels, the aids)
 * take their series from the channel list, so channels added there appear by themselves. Plain data, no DOM: the benchmark reads the same columns.
 */
import { CHANNELS } from 'car-physics-engine';
import { GRAVITY_MPS2, WHEEL_NAMES } from 'car-physics-engine/model';
import { DEG_PER_RAD } from './reference';
import type { ColumnSpec } from './window-reader';

/** One series of a time chart: a recorder channel shown in a display unit. */
export interface TimeSeriesSpec extends ColumnSpec {
  /** Legend label (also the key of `setSeriesVisible`). */
  readonly label: string;
  /** uPlot scale key (the axis it is drawn against). */
  readonly scale: string;
  /** Line colour, CSS. */
  readonly color: string;
  /** Decimals shown in the legend. */
  readonly digits: number;
  /** Unit suffix shown in the legend. */
  readonly unit: string;
  /** Drawn as a step line (the gear). */
  readonly stepped?: boolean;
  /** Canvas line dash (the brake torques), canvas px; default solid. */
  readonly dash?: readonly number[];
}

const hasChannel = (name: string): boolean => CHANNELS.some((c) => c.name === name);

/** One colour per wheel, FL FR RL RR, shared by every chart. */
export const WHEEL_COLORS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728'] as const;
/** Axle totals, slip angles, reference marks and the redline. */
export const FRONT_COLOR = '#9467bd';
export const REAR_COLOR = '#8c564b';
export const ALPHA_FRONT_COLOR = '#17becf';
export const ALPHA_REAR_COLOR = '#e377c2';
export const MARK_COLOR = '#888888';
export const REDLINE_COLOR = '#e11d48';
/** Canvas line dashes of the reference marks, canvas px. */
export const DASH = [6, 4];
export const DOT = [2, 3];
export const NO_DASH: number[] = [];

/** Display factors: m/s → km/h, N → kN. */
export const KMH_PER_MPS = 3.6;
export const KN_PER_N = 1e-3;

/** Slip ratio per wheel (scale 'ratio'), slip angle front/rear in degrees (scale 'deg'). */
export const SLIP_SERIES: readonly TimeSeriesSpec[] = [
  ...WHEEL_NAMES.map((w, k): TimeSeriesSpec => ({
    channel: `slipRatio${w}`,
    label: `σ ${w}`,
    scale: 'ratio',
    color: WHEEL_COLORS[k]!,
    digits: 3,
    unit: '',
  })),
  {
    channel: 'slipAngleFront',
    factor: DEG_PER_RAD,
    label: 'α front',
    scale: 'deg',
    color: ALPHA_FRONT_COLOR,
    digits: 2,
    unit: '°',
  },
  {
    channel: 'slipAngleRear',
    factor: DEG_PER_RAD,
    label: 'α rear',
    scale: 'deg',
    color: ALPHA_REAR_COLOR,
    digits: 2,
    unit: '°',
  },
];

/** Load per wheel and per axle, kN (scale 'kN'). */
export const WEIGHT_SERIES: readonly TimeSeriesSpec[] = [
  ...WHEEL_NAMES.map((w, k): TimeSeriesSpec => ({
    channel: `load${w}`,
    factor: KN_PER_N,
    label: `W ${w}`,
    scale: 'kN',
    color: WHEEL_COLORS[k]!,
    digits: 2,
    unit: ' kN',
  })),
  {
    channel: 'loadFront',
    factor: KN_PER_N,
    label: 'W front',
    scale: 'kN',
    color: FRONT_COLOR,
    digits: 2,
    unit: ' kN',
  },
  {
    channel: 'loadRear',
    factor: KN_PER_N,
    label: 'W rear',
    scale: 'kN',
    color: REAR_COLOR,
    digits: 2,
    unit: ' kN',
  },
];

/** Engine rpm (scale 'rpm') and gear as a step line (scale 'gear'). */
export const ENGINE_SERIES: readonly TimeSeriesSpec[] = [
  { channel: 'engineRpm', label: 'rpm', scale: 'rpm', color: '#1f77b4', digits: 0, unit: '' },
  {
    channel: 'gear',
    label: 'gear',
    scale: 'gear',
    color: '#bcbd22',
    digits: 0,
    unit: '',
    stepped: true,
  },
];

/** Speed in km/h (scale 'kmh'), accelerations in g (scale 'g'). */
export const MOTION_SERIES: readonly TimeSeriesSpec[] = [
  {
    channel: 'speed',
    factor: KMH_PER_MPS,
    label: 'speed',
    scale: 'kmh',
    color: '#1f77b4',
    digits: 1,
    unit: ' km/h',
  },
  {
    channel: 'accelLong',
    factor: 1 / GRAVITY_MPS2,
    label: 'a long',
    scale: 'g',
    color: '#2ca02c',
    digits: 2,
    unit: ' g',
  },
  {
    channel: 'accelLat',
    factor: 1 / GRAVITY_MPS2,
    label: 'a lat',
    scale: 'g',
    color: '#d62728',
    digits: 2,
    unit: ' g',
  },
];

/**
 * Torques at the wheels, N·m (scale 'Nm'): the drive torque of each wheel (solid) and its
 * brake torque (dashed), after the aids and the differentials; from the per-wheel channels.
 */
export const TORQUE_SERIES: readonly TimeSeriesSpec[] = (['drive', 'brake'] as const).flatMap(
  (kind) =>
    WHEEL_NAMES.flatMap((w, k): TimeSeriesSpec[] =>
      hasChannel(`${kind}Torque${w}`)
        ? [
            {
              channel: `${kind}Torque${w}`,
              label: `${kind} ${w}`,
              scale: 'Nm',
              color: WHEEL_COLORS[k]!,
              digits: 0,
              unit: ' N·m',
              ...(kind === 'brake' ? { dash: DASH } : {}),
            },
          ]
        : [],
    ),
);

const AID_COLORS = ['#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf'] as const;

/**
 * How much each aid acts, 0…1 (scale 'activity'): every `…Active` channel, so an aid added
 * later is plotted by itself; and the clutch's slip, rpm (scale 'clutchRpm'), when the engine
 * model has the channel.
 */
export const AID_SERIES: readonly TimeSeriesSpec[] = [
  ...CHANNELS.filter((c) => /^[a-z]+Active$/.test(c.name)).map((c, i): TimeSeriesSpec => ({
    channel: c.name,
    label: c.name.slice(0, -'Active'.length).toUpperCase(),
    scale: 'activity',
    color: AID_COLORS[i % AID_COLORS.length]!,
    digits: 2,
    unit: '',
  })),
  ...(hasChannel('clutchSlipRpm')
    ? [
        {
          channel: 'clutchSlipRpm',
          label: 'clutch slip',
          scale: 'clutchRpm',
          color: '#7f7f7f',
          digits: 0,
          unit: ' rpm',
        },
      ]
    : []),
];

/** The time charts, in display order (the reader's group order). */
export const TIME_CHART_IDS = ['slip', 'weight', 'engine', 'motion', 'torques', 'aids'] as const;
export type TimeChartId = (typeof TIME_CHART_IDS)[number];

/** The series of each time chart. */
export const TIME_SERIES: Readonly<Record<TimeChartId, readonly TimeSeriesSpec[]>> = {
  slip: SLIP_SERIES,
  weight: WEIGHT_SERIES,
  engine: ENGINE_SERIES,
  motion: MOTION_SERIES,
  torques: TORQUE_SERIES,
  aids: AID_SERIES,
};

/** The charts: six time charts, then the two tyre curves. */
export type ChartId = TimeChartId | 'tyreLong' | 'tyreLat';
/** Every chart, in display and drawing order. */
export const CHART_IDS: readonly ChartId[] = [...TIME_CHART_IDS, 'tyreLong', 'tyreLat'];

/**
 * The charts shown at first: the lecture's (slip, loads, engine, motion, the tyre curves).
 * The drivetrain's (torques at the wheels, the aids) start hidden; their checkboxes show them.
 */
export const DEFAULT_CHART_IDS: readonly ChartId[] = CHART_IDS.filter(
  (id) => id !== 'torques' && id !== 'aids',
);

/** Each chart's title (its caption; the toolbar's checkbox names it). */
export const CHART_TITLES: Readonly<Record<ChartId, string>> = {
  slip: 'Slip',
  weight: 'Wheel loads',
  engine: 'Engine',
  motion: 'Speed and acceleration',
  torques: 'Torques at the wheels',
  aids: AID_SERIES.some((s) => s.channel === 'clutchSlipRpm')
    ? 'Driver aids and clutch slip'
    : 'Driver aids',
  tyreLong: 'Tyre: F_x/W against slip ratio',
  tyreLat: 'Tyre: F_y/W against slip angle',
};
