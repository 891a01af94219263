/**
 * The charts' reference lines (the tyre's peaks, the static loads, the redline) and the tyre
 * charts' operating points: which lines each chart gets for a parameter set, and the uPlot
 * draw hooks that put them on the canvas.
 */
import uPlot from './uplot';
import {
  ALPHA_FRONT_COLOR,
  ALPHA_REAR_COLOR,
  type ChartId,
  DASH,
  DOT,
  FRONT_COLOR,
  KN_PER_N,
  MARK_COLOR,
  NO_DASH,
  REAR_COLOR,
  REDLINE_COLOR,
  WHEEL_COLORS,
} from './chart-series';
import { type ChartReference, DEG_PER_RAD } from './reference';

/** A horizontal (value on a y scale) or vertical (value on the x scale) reference line. */
export interface Marker {
  readonly scale: string;
  readonly value: number;
  readonly color: string;
  /** Canvas line dash, canvas px ([] = solid). */
  readonly dash: number[];
  readonly label: string;
  readonly vertical: boolean;
  /**
   * Where the label goes along the line, as a fraction of the plot: from the left for a
   * horizontal line (right-aligned from 0.5 on), from the top for a vertical one. Staggered
   * so that the labels of lines drawn close together do not overlap.
   */
  readonly labelAt: number;
}

/** What a chart's draw hooks and scales read: made before the uPlot, updated on a parameter change. */
export interface ChartState {
  markers: Marker[];
  /** Fixed ranges by scale key (the tuples are handed to uPlot as they are). */
  readonly ranges: Map<string, [number, number]>;
}

/**
 * Sets a chart's markers and fixed ranges from the reference values `r`; the slip axes span
 * ±`span` × the peak slip.
 */
export function applyReference(
  id: ChartId,
  state: ChartState,
  r: ChartReference,
  span: number,
): void {
  const rg = state.ranges;
  const peakAlphaDeg = Math.max(r.peakSlipAngleFrontRad, r.peakSlipAngleRearRad) * DEG_PER_RAD;
  const peakForce = Math.max(r.peakForceLong, r.peakForceLatFront, r.peakForceLatRear);
  const forceBound = Math.ceil(Math.max(r.mu, peakForce) * 1.25 * 10) / 10;
  const mf = r.tyre === 'magicFormula';
  /** A line at ±value, labelled once (at the + side). */
  const pm = (
    scale: string,
    value: number,
    color: string,
    dash: number[],
    label: string,
    labelAt: number,
    vertical = false,
  ): Marker[] => [
    { scale, value, color, dash, label, vertical, labelAt },
    { scale, value: -value, color, dash, label: '', vertical, labelAt },
  ];
  /** A horizontal line at `value`. */
  const hl = (
    scale: string,
    value: number,
    color: string,
    dash: number[],
    label: string,
    labelAt: number,
  ): Marker => ({ scale, value, color, dash, label, vertical: false, labelAt });
  switch (id) {
    case 'slip':
      rg.set('ratio', [-span * r.peakSlipRatio, span * r.peakSlipRatio]);
      rg.set('deg', [-span * peakAlphaDeg, span * peakAlphaDeg]);
      // The two axes are scaled alike (±span peaks), so the three peaks lie close together.
      state.markers = [
        ...pm('ratio', r.peakSlipRatio, MARK_COLOR, DASH, 'σ peak', 1),
        ...pm('deg', r.peakSlipAngleFrontRad * DEG_PER_RAD, ALPHA_FRONT_COLOR, DOT, 'α peak F', 0),
        ...pm('deg', r.peakSlipAngleRearRad * DEG_PER_RAD, ALPHA_REAR_COLOR, DOT, 'α peak R', 0.3),
      ];
      break;
    case 'weight': {
      rg.set('kN', [0, Math.ceil(r.weightN * KN_PER_N)]);
      const f = r.staticFrontN * KN_PER_N;
      const b = r.staticRearN * KN_PER_N;
      state.markers = [
        hl('kN', f, FRONT_COLOR, DASH, 'static W_f', 1),
        hl('kN', b, REAR_COLOR, DASH, 'static W_r', 0),
        hl('kN', f / 2, FRONT_COLOR, DOT, 'W_f/2', 1),
        hl('kN', b / 2, REAR_COLOR, DOT, 'W_r/2', 0),
      ];
      break;
    }
    case 'engine':
      rg.set('rpm', [0, Math.ceil((r.redlineRpm * 1.1) / 500) * 500]);
      rg.set('gear', [-1.5, r.gearCount + 0.5]);
      state.markers = [hl('rpm', r.redlineRpm, REDLINE_COLOR, DASH, 'redline', 0)];
      break;
    case 'motion':
      rg.set('g', [-r.accelRangeG, r.accelRangeG]);
      state.markers = [hl('g', 0, MARK_COLOR, DOT, '', 1)];
      break;
    case 'torques':
      // The torque axis follows the data (chart-options); a line at zero.
      state.markers = [hl('Nm', 0, MARK_COLOR, DOT, '', 1)];
      break;
    case 'aids':
      rg.set('activity', [0, 1.05]);
      state.markers = [];
      break;
    case 'tyreLong':
      rg.set('x', [-span * r.peakSlipRatio, span * r.peakSlipRatio]);
      rg.set('y', [-forceBound, forceBound]);
      // The lecture's tyre saturates at μ; the Magic Formula's peaks (at the static load)
      // and falls beyond it.
      state.markers = [
        ...pm('x', r.peakSlipRatio, MARK_COLOR, DASH, 'σ peak', 0.95, true),
        ...pm('y', r.peakForceLong, MARK_COLOR, DOT, mf ? 'peak' : 'μ', 1),
      ];
      break;
    case 'tyreLat':
      rg.set('x', [-span * peakAlphaDeg, span * peakAlphaDeg]);
      rg.set('y', [-forceBound, forceBound]);
      state.markers = [
        ...pm(
          'x',
          r.peakSlipAngleFrontRad * DEG_PER_RAD,
          ALPHA_FRONT_COLOR,
          DASH,
          'α peak F',
          0.1,
          true,
        ),
        ...pm(
          'x',
          r.peakSlipAngleRearRad * DEG_PER_RAD,
          ALPHA_REAR_COLOR,
          DASH,
          'α peak R',
          0.95,
          true,
        ),
        ...(mf
          ? [
              ...pm('y', r.peakForceLatFront, ALPHA_FRONT_COLOR, DOT, 'peak F', 1),
              ...pm('y', r.peakForceLatRear, ALPHA_REAR_COLOR, DOT, 'peak R', 0.75),
            ]
          : pm('y', r.mu, MARK_COLOR, DOT, 'μ', 1)),
      ];
      break;
  }
}

/** Draws reference lines across the plot area (canvas pixels), each with its label. */
export function drawMarkers(u: uPlot, markers: readonly Marker[], textColor: string): void {
  const ctx = u.ctx;
  const { left, top, width, height } = u.bbox;
  const px = uPlot.pxRatio;
  ctx.save();
  ctx.beginPath();
  ctx.rect(left, top, width, height);
  ctx.clip();
  ctx.lineWidth = px;
  ctx.font = `${Math.round(10 * px)}px system-ui, sans-serif`;
  ctx.textBaseline = 'bottom';
  for (const m of markers) {
    const pos = u.valToPos(m.value, m.scale, true);
    if (!Number.isFinite(pos)) continue;
    ctx.strokeStyle = m.color;
    ctx.setLineDash(m.dash);
    ctx.beginPath();
    if (m.vertical) {
      ctx.moveTo(pos, top);
      ctx.lineTo(pos, top + height);
    } else {
      ctx.moveTo(left, pos);
      ctx.lineTo(left + width, pos);
    }
    ctx.stroke();
    if (m.label) {
      ctx.fillStyle = m.color === MARK_COLOR ? textColor : m.color;
      if (m.vertical) {
        ctx.textAlign = 'left';
        ctx.fillText(m.label, pos + 3 * px, top + 11 * px + m.labelAt * (height - 14 * px));
      } else if (m.labelAt >= 0.5) {
        ctx.textAlign = 'right';
        ctx.fillText(m.label, left + m.labelAt * width - 3 * px, pos - px);
      } else {
        ctx.textAlign = 'left';
        ctx.fillText(m.label, left + m.labelAt * width + 3 * px, pos - px);
      }
    }
  }
  ctx.restore();
}

/**
 * Draws each shown wheel's operating point (filled disc); a point off the axes is pinned to
 * the edge and drawn hollow.
 */
export function drawOperatingPoints(
  u: uPlot,
  firstWheel: number,
  xs: Float64Array,
  ys: Float64Array,
  xr: readonly [number, number],
  yr: readonly [number, number],
): void {
  const ctx = u.ctx;
  const px = uPlot.pxRatio;
  const r = 4 * px;
  ctx.save();
  ctx.setLineDash(NO_DASH);
  ctx.lineWidth = 1.5 * px;
  for (let k = 0; k < 4; k++) {
    const s = u.series[firstWheel + k]!;
    if (!s.show) continue;
    let x = xs[k]!;
    let y = ys[k]!;
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    const inside = x >= xr[0] && x <= xr[1] && y >= yr[0] && y <= yr[1];
    x = x < xr[0] ? xr[0] : x > xr[1] ? xr[1] : x;
    y = y < yr[0] ? yr[0] : y > yr[1] ? yr[1] : y;
    const cx = u.valToPos(x, 'x', true);
    const cy = u.valToPos(y, 'y', true);
    const color = WHEEL_COLORS[k]!;
    ctx.beginPath();
    ctx.arc(cx, cy, r, 0, 2 * Math.PI);
    if (inside) {
      ctx.fillStyle = color;
      ctx.fill();
    } else {
      ctx.strokeStyle = color;
      ctx.stroke();
    }
  }
  ctx.restore();
}
