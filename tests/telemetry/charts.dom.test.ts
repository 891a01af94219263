// @vitest-environment happy-dom
import 'vitest-canvas-mock';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { CHANNELS, channelIndex } from '../../packages/car-physics-engine/src/physics/channels';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  type CarParams,
  defaultParams,
} from '../../packages/car-physics-engine/src/physics/schema';
import { ScenarioRun } from '../../packages/car-physics-engine/src/sim/runner';
import type { Scenario } from '../../packages/car-physics-engine/src/sim/scenario';
import { type TelemetryCharts, mountTelemetry } from '../../src/telemetry/charts';
import { TelemetryRecorder } from '../../src/telemetry/recorder';

const G = 9.81;

/** Full throttle from rest in first gear (wheelspin, load onto the rear), then a turn. */
function launch(params: CarParams, durationS: number): Scenario {
  return {
    presetId: 'corvette',
    params,
    initial: { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 },
    controls: [
      { t: 0, throttle: 1, steer: 0 },
      { t: 6, throttle: 0.5, steer: 0.4 },
    ],
    holdSpeed: false,
    durationS,
    dtS: 0.005,
  };
}

/** Series index (1-based, as in uPlot's data) of the series labelled `label`. */
function seriesIndex(
  charts: TelemetryCharts,
  id: Parameters<TelemetryCharts['chart']>[0],
  label: string,
): number {
  const i = charts.chart(id).series.findIndex((s) => s.label === label);
  if (i < 1) throw new Error(`no series ${label} in ${id}`);
  return i;
}

function lastOf(a: ArrayLike<number | null | undefined>): number {
  return a[a.length - 1] as number;
}

/** Every canvas event of a chart of the given type. */
function events(
  charts: TelemetryCharts,
  id: Parameters<TelemetryCharts['chart']>[0],
  type: string,
) {
  return charts
    .chart(id)
    .ctx.__getEvents()
    .filter((e) => e.type === type);
}

describe('telemetry charts (happy-dom + canvas mock)', () => {
  let container: HTMLDivElement;
  let params: CarParams;
  let rec: TelemetryRecorder;
  let run: ScenarioRun;
  let clock: number;
  let charts: TelemetryCharts;

  /** Steps the physics for `s` seconds, recording after every step, as the page does. */
  function drive(s: number): void {
    const steps = Math.round(s / run.scenario.dtS);
    for (let i = 0; i < steps && !run.done; i++) {
      run.advance();
      rec.record(run.state);
    }
  }

  /** A fresh car, recorder and panel for `p`. */
  function setup(p: CarParams): void {
    params = p;
    run = new ScenarioRun(launch(params, 60));
    rec = new TelemetryRecorder({ dtS: run.scenario.dtS, sampleRateHz: 100, historyS: 60 });
    rec.record(run.state);
    clock = 0;
    charts = mountTelemetry(container, rec, { params, now: () => clock, redrawHz: 20 });
  }

  beforeEach(() => {
    container = document.createElement('div');
    document.body.appendChild(container);
    setup(defaultParams());
  });

  afterEach(() => {
    charts.destroy();
    container.remove();
  });

  it('builds the panel: eight uPlot charts (six shown), toggles, window choice and an export button', () => {
    expect(container.classList.contains('tm-host')).toBe(true);
    expect(container.querySelectorAll('.tm-chart')).toHaveLength(8);
    expect(container.querySelectorAll('.tm-chart:not([hidden])')).toHaveLength(6);
    expect(container.querySelectorAll('.uplot')).toHaveLength(8);
    expect(container.querySelectorAll('.tm-toggle input')).toHaveLength(8);
    expect(container.querySelector('.tm-export')).not.toBeNull();
    expect(container.querySelector('.tm-window select')).not.toBeNull();
    expect(charts.seriesLabels('slip')).toEqual([
      'σ FL',
      'σ FR',
      'σ RL',
      'σ RR',
      'α front',
      'α rear',
    ]);
    expect(charts.seriesLabels('weight')).toEqual([
      'W FL',
      'W FR',
      'W RL',
      'W RR',
      'W front',
      'W rear',
    ]);
    expect(charts.seriesLabels('engine')).toEqual(['rpm', 'gear']);
    expect(charts.seriesLabels('motion')).toEqual(['speed', 'a long', 'a lat']);
    expect(charts.seriesLabels('tyreLong')).toEqual(['F_x/W', 'FL', 'FR', 'RL', 'RR']);
    expect(charts.seriesLabels('tyreLat')).toEqual(['front', 'rear', 'FL', 'FR', 'RL', 'RR']);
  });

  it('the time charts share one cursor sync key; the tyre curves are not time-synced', () => {
    const key = charts.chart('slip').cursor.sync!.key;
    for (const id of ['weight', 'engine', 'motion'] as const) {
      expect(charts.chart(id).cursor.sync!.key).toBe(key);
    }
    expect(charts.chart('tyreLong').cursor.sync?.key).not.toBe(key);
  });

  it('draws the recorder’s newest values, in display units, synchronously on frame()', () => {
    drive(2);
    expect(charts.frame((clock = 100))).toBe(true);
    const n = rec.length; // 2 s < window, 201 samples < the live point budget: every sample
    const slip = charts.chart('slip').data;
    expect(slip[0]).toHaveLength(n);
    expect(lastOf(slip[0]!)).toBe(rec.latest(channelIndex('t')));
    expect(lastOf(slip[seriesIndex(charts, 'slip', 'σ RL')]!)).toBe(
      rec.latest(channelIndex('slipRatioRL')),
    );
    expect(lastOf(slip[seriesIndex(charts, 'slip', 'α rear')]!)).toBeCloseTo(
      (rec.latest(channelIndex('slipAngleRear')) * 180) / Math.PI,
      12,
    );
    const weight = charts.chart('weight').data;
    expect(lastOf(weight[seriesIndex(charts, 'weight', 'W rear')]!)).toBeCloseTo(
      rec.latest(channelIndex('loadRear')) / 1000,
      12,
    );
    const motion = charts.chart('motion').data;
    expect(lastOf(motion[seriesIndex(charts, 'motion', 'speed')]!)).toBeCloseTo(
      rec.latest(channelIndex('speed')) * 3.6,
      12,
    );
    expect(lastOf(motion[seriesIndex(charts, 'motion', 'a long')]!)).toBeCloseTo(
      rec.latest(channelIndex('accelLong')) / G,
      12,
    );
    const engine = charts.chart('engine').data;
    expect(lastOf(engine[seriesIndex(charts, 'engine', 'gear')]!)).toBe(run.state.gear);
  });

  it('shows what the model does: wheelspin slip, load onto the rear, an upshift', () => {
    // Gravel (μ = 0.5): full throttle in first is more than the rear tyres can take.
    charts.destroy();
    const gravel = defaultParams();
    gravel.tyres.frictionCoefficient = 0.5;
    setup(gravel);
    drive(0.5);
    charts.frame((clock = 100));
    const slip = charts.chart('slip').data;
    const rl = slip[seriesIndex(charts, 'slip', 'σ RL')]!;
    // Full throttle in first: the driven rear wheels spin past the tyre's peak.
    expect(Math.max(...Array.from(rl as Float64Array))).toBeGreaterThan(
      charts.reference.peakSlipRatio,
    );
    const rear = charts.chart('weight').data[seriesIndex(charts, 'weight', 'W rear')]!;
    expect(lastOf(rear)).toBeGreaterThan(charts.reference.staticRearN / 1000);
    drive(5);
    charts.frame((clock = 200));
    const gear = Array.from(
      charts.chart('engine').data[seriesIndex(charts, 'engine', 'gear')]! as Float64Array,
    );
    expect(gear[0]).toBe(1);
    expect(Math.max(...gear)).toBeGreaterThan(1);
  });

  it('x follows the rolling window: fills from the left, then scrolls', () => {
    drive(3);
    charts.frame((clock = 100));
    const x = charts.chart('weight').scales.x!;
    expect(x.min).toBe(0);
    expect(x.max).toBe(10);
    drive(12);
    charts.frame((clock = 200));
    const tEnd = rec.latest(channelIndex('t'));
    expect(tEnd).toBeCloseTo(15, 6);
    for (const id of ['slip', 'weight', 'engine', 'motion'] as const) {
      expect(charts.chart(id).scales.x!.max).toBe(tEnd);
      expect(charts.chart(id).scales.x!.min).toBeCloseTo(tEnd - 10, 9);
      // Live: 10 s at 100 Hz (1001 samples) decimated to the point budget, 0.75 per pixel
      // of the 360 px chart = 270 points.
      const len = charts.chart(id).data[0]!.length;
      expect(len).toBeLessThanOrEqual(273);
      expect(len).toBeGreaterThan(0.8 * 270);
    }
    // In the turn (from 6 s): the slip angles are drawn in degrees.
    const aRear = rec.latest(channelIndex('slipAngleRear'));
    expect(Math.abs(aRear)).toBeGreaterThan(1e-4);
    const slipData = charts.chart('slip').data;
    expect(lastOf(slipData[seriesIndex(charts, 'slip', 'α rear')]!)).toBeCloseTo(
      (aRear * 180) / Math.PI,
      12,
    );
    expect(lastOf(slipData[seriesIndex(charts, 'slip', 'α front')]!)).toBeCloseTo(
      (rec.latest(channelIndex('slipAngleFront')) * 180) / Math.PI,
      12,
    );
    // The newest point is exact, and so are the extremes of the window.
    const slipRL = charts.chart('slip').data[seriesIndex(charts, 'slip', 'σ RL')]! as Float64Array;
    expect(lastOf(slipRL)).toBe(rec.latest(channelIndex('slipRatioRL')));
    const c = channelIndex('slipRatioRL');
    let max = -Infinity;
    for (let i = rec.windowStart(); i < rec.length; i++) max = Math.max(max, rec.ring.get(c, i));
    expect(Math.max(...Array.from(slipRL))).toBe(max);
    // Paused: every sample, for reading exact values.
    charts.setPaused(true);
    expect(charts.chart('slip').data[0]!.length).toBe(rec.length - rec.windowStart());
    expect(charts.chart('slip').data[0]!.length).toBeGreaterThanOrEqual(1000);
    charts.setPaused(false);
    charts.setWindow(5);
    expect(rec.windowS).toBe(5);
    expect(charts.chart('slip').scales.x!.min).toBeCloseTo(tEnd - 5, 9);
    expect((container.querySelector('.tm-window select') as HTMLSelectElement).value).toBe('5');
  });

  it('throttles redraws to the rate and skips them when nothing is new', () => {
    drive(0.2);
    expect(charts.frame((clock = 1000))).toBe(true);
    drive(0.2);
    expect(charts.frame((clock = 1016))).toBe(false); // 16 ms < 45 ms
    expect(charts.frame((clock = 1033))).toBe(false);
    expect(charts.frame((clock = 1050))).toBe(true); // 3 frames at 60 Hz: 20 Hz
    expect(charts.frame((clock = 1200))).toBe(false); // no new samples
    drive(0.01);
    expect(charts.frame((clock = 1201))).toBe(true);
  });

  it('a rate below 1 (the page falls behind) stretches the interval between updates', () => {
    drive(0.2);
    expect(charts.frame((clock = 1000), 0.5)).toBe(true);
    drive(0.2);
    // Half of 20 Hz: 90 ms (with the 10 % slack) instead of 45 ms.
    expect(charts.frame((clock = 1050), 0.5)).toBe(false);
    expect(charts.frame((clock = 1083), 0.5)).toBe(false);
    expect(charts.frame((clock = 1100), 0.5)).toBe(true);
    // Nonsense rates count as 1.
    drive(0.2);
    expect(charts.frame((clock = 1150), Number.NaN)).toBe(true);
  });

  it('spreads one update over frames within the frame budget, all on one read', () => {
    charts.destroy();
    // A clock that advances 0.4 ms each time it is read: with a 1 ms budget a frame draws
    // charts until three reads of the clock have passed.
    let fake = 0;
    charts = mountTelemetry(container, rec, {
      params,
      now: () => (fake += 0.4),
      frameBudgetMs: 1,
    });
    drive(2);
    const before = charts.redrawCount;
    const drawnIn = (id: 'slip' | 'weight' | 'engine' | 'motion'): unknown => charts.chart(id).data;
    const old = { slip: drawnIn('slip'), motion: drawnIn('motion') };
    expect(charts.frame(1000)).toBe(true);
    // Not all charts yet: the update is in progress.
    expect(charts.redrawCount).toBe(before);
    expect(drawnIn('slip')).not.toBe(old.slip);
    expect(drawnIn('motion')).toBe(old.motion);
    let frames = 1;
    while (charts.redrawCount === before && frames < 10) {
      charts.frame(1000 + 16 * frames);
      frames++;
    }
    expect(charts.redrawCount).toBe(before + 1);
    expect(frames).toBeGreaterThan(1);
    expect(frames).toBeLessThanOrEqual(6);
    // Every time chart shows the same window (one read for the whole update).
    const x = charts.chart('slip').scales.x!;
    for (const id of ['weight', 'engine', 'motion'] as const) {
      expect(charts.chart(id).scales.x!.min).toBe(x.min);
      expect(charts.chart(id).scales.x!.max).toBe(x.max);
      expect(lastOf(charts.chart(id).data[0]!)).toBe(rec.latest(channelIndex('t')));
    }
  });

  it('pause freezes the charts (a view: not the recorder), keeps a zoom, and resume returns to live', async () => {
    drive(12);
    charts.frame((clock = 100));
    charts.setPaused(true);
    expect(rec.paused).toBe(false);
    expect(container.querySelector('.tm-status')!.textContent).toMatch(/paused/);
    // The user zooms one chart (uPlot's drag does setScale on x).
    charts.chart('slip').setScale('x', { min: 5, max: 6 });
    await new Promise((r) => setTimeout(r, 0)); // uPlot commits a setScale a microtask later
    expect(charts.frame((clock = 500))).toBe(false);
    expect(charts.chart('slip').scales.x!.min).toBe(5);
    expect(charts.chart('slip').scales.x!.max).toBe(6);
    charts.setPaused(false);
    drive(1);
    expect(charts.frame((clock = 600))).toBe(true);
    const tEnd = rec.latest(channelIndex('t'));
    expect(charts.chart('slip').scales.x!.max).toBe(tEnd);
    expect(charts.chart('slip').scales.x!.min).toBeCloseTo(tEnd - 10, 9);
  });

  it('the tyre operating points follow the time cursor while paused', () => {
    drive(8);
    charts.frame((clock = 100));
    charts.setPaused(true);
    const slip = charts.chart('slip');
    const rlLegend = (): string => {
      const items = container.querySelectorAll('.tm-chart[data-chart="tyreLong"] .u-series');
      return Array.from(items).find((el) => el.textContent!.startsWith('RL'))!.textContent!;
    };
    const sRL = channelIndex('slipRatioRL');
    const latest = rec.latest(sRL).toFixed(3);
    expect(rlLegend()).toContain(latest);
    // Hover a sample whose RL slip ratio reads differently from the newest one.
    const rl = slip.data[seriesIndex(charts, 'slip', 'σ RL')]! as Float64Array;
    let idx = 0;
    while (idx < rl.length && rl[idx]!.toFixed(3) === latest) idx++;
    expect(idx).toBeLessThan(rl.length);
    slip.setCursor({ left: slip.valToPos(slip.data[0]![idx]!, 'x'), top: 10 });
    expect(slip.cursor.idx).toBe(idx);
    // Paused charts hold every sample: point idx is sample windowStart + idx.
    expect(rec.ring.get(sRL, rec.windowStart() + idx)).toBe(rl[idx]);
    expect(rlLegend()).toContain(rl[idx]!.toFixed(3));
    expect(rlLegend()).not.toContain(`${latest} →`);
  });

  it('marks the tyre peak (μ/C_t, μ/C_a) and the static loads (c/L·m·g, b/L·m·g)', () => {
    const slip = charts.chart('slip');
    const mu = params.tyres.frictionCoefficient;
    const peak = mu / params.tyres.tractionStiffness;
    // The slip axes span ±5 peaks.
    expect(slip.scales.ratio!.min).toBeCloseTo(-5 * peak, 12);
    expect(slip.scales.ratio!.max).toBeCloseTo(5 * peak, 12);
    slip.ctx.__clearEvents();
    charts.redraw();
    const ys = events(charts, 'slip', 'moveTo').map((e) => e.props.y as number);
    const yPeak = slip.valToPos(peak, 'ratio', true);
    const yPeakAlpha = slip.valToPos(
      ((mu / params.tyres.corneringStiffnessFront) * 180) / Math.PI,
      'deg',
      true,
    );
    expect(ys.some((y) => Math.abs(y - yPeak) < 1e-6)).toBe(true);
    expect(ys.some((y) => Math.abs(y - yPeakAlpha) < 1e-6)).toBe(true);
    // The two axes are scaled alike, so the σ peak and the wider α peak share a line; with a
    // stiffer front the front peak (μ/C_a front) lies inside it, on a line of its own.
    const stiff = defaultParams();
    stiff.tyres.corneringStiffnessFront = 40;
    stiff.tyres.corneringStiffnessRear = 20;
    charts.setParams(stiff);
    slip.ctx.__clearEvents();
    charts.redraw();
    const ys2 = events(charts, 'slip', 'moveTo').map((e) => e.props.y as number);
    const deg = 180 / Math.PI;
    for (const v of [1 / 40, -1 / 40, 1 / 20, -1 / 20]) {
      const y = slip.valToPos(v * deg, 'deg', true);
      expect(ys2.some((p) => Math.abs(p - y) < 1e-6)).toBe(true);
    }
    expect(
      Math.abs(slip.valToPos(deg / 40, 'deg', true) - slip.valToPos(1 / 22, 'ratio', true)),
    ).toBeGreaterThan(5);
    charts.setParams(params);

    const weight = charts.chart('weight');
    const { massKg: m, cgToFrontAxleM: b, cgToRearAxleM: c } = params.chassis;
    const wf = ((c / (b + c)) * m * G) / 1000;
    const wr = ((b / (b + c)) * m * G) / 1000;
    weight.ctx.__clearEvents();
    charts.redraw();
    const wy = events(charts, 'weight', 'moveTo').map((e) => e.props.y as number);
    for (const v of [wf, wr, wf / 2, wr / 2]) {
      const y = weight.valToPos(v, 'kN', true);
      expect(wy.some((p) => Math.abs(p - y) < 1e-6)).toBe(true);
    }
    // The load axis holds the whole weight.
    expect(weight.scales.kN!.max).toBeGreaterThanOrEqual((m * G) / 1000);
    // The redline.
    const engine = charts.chart('engine');
    engine.ctx.__clearEvents();
    charts.redraw();
    const ry = events(charts, 'engine', 'moveTo').map((e) => e.props.y as number);
    const yRed = engine.valToPos(params.engine.redlineRpm, 'rpm', true);
    expect(ry.some((p) => Math.abs(p - yRed) < 1e-6)).toBe(true);
  });

  it('draws the tyre curve of the current params and each wheel’s operating point on it', () => {
    const long = charts.chart('tyreLong');
    const [x, y] = long.data as unknown as Float64Array[];
    const ct = params.tyres.tractionStiffness;
    const mu = params.tyres.frictionCoefficient;
    for (let i = 0; i < x!.length; i += 17) {
      expect(y![i]).toBeCloseTo(Math.max(-mu, Math.min(mu, ct * x![i]!)), 12);
    }
    drive(4);
    long.ctx.__clearEvents();
    charts.frame((clock = 100));
    const arcs = events(charts, 'tyreLong', 'arc');
    expect(arcs).toHaveLength(4);
    // FL, the first wheel drawn: an undriven front wheel rolls, inside the axes.
    const sFL = rec.latest(channelIndex('slipRatioFL'));
    const fFL = rec.latest(channelIndex('forceLongFL')) / rec.latest(channelIndex('loadFL'));
    expect(arcs[0]!.props.x).toBeCloseTo(long.valToPos(sFL, 'x', true), 6);
    expect(arcs[0]!.props.y).toBeCloseTo(long.valToPos(fFL, 'y', true), 6);
    // Hiding a wheel's series removes its point.
    charts.setSeriesVisible('tyreLong', 'RR', false);
    long.ctx.__clearEvents();
    charts.redraw();
    expect(events(charts, 'tyreLong', 'arc')).toHaveLength(3);
  });

  it('setParams moves the peaks, static loads and tyre curves', () => {
    const p = defaultParams();
    p.tyres.frictionCoefficient = 1.5;
    p.tyres.tractionStiffness = 30;
    p.chassis.massKg = 2000;
    p.engine.redlineRpm = 7000;
    charts.setParams(p);
    const slip = charts.chart('slip');
    expect(slip.scales.ratio!.max).toBeCloseTo(5 * (1.5 / 30), 12);
    expect(charts.chart('weight').scales.kN!.max).toBeGreaterThanOrEqual((2000 * G) / 1000);
    expect(charts.chart('engine').scales.rpm!.max).toBeGreaterThan(7000);
    const [x, y] = charts.chart('tyreLong').data as unknown as Float64Array[];
    expect(lastOf(x!)).toBeCloseTo(5 * (1.5 / 30), 12);
    expect(lastOf(y!)).toBeCloseTo(1.5, 12);
    expect(charts.chart('tyreLong').scales.x!.max).toBeCloseTo(5 * (1.5 / 30), 12);
    expect(charts.reference.staticFrontN).toBeCloseTo((1.35 / 2.65) * 2000 * G, 9);
  });

  it('switched to the Magic Formula tyre, the tyre charts draw its curve: a peak, marked, then a fall', () => {
    const p = defaultParams();
    p.model.tyre = 'magicFormula';
    p.tyres.loadSensitivity = 0;
    charts.setParams(p);
    const cfg = compileConfig(p);
    const long = charts.chart('tyreLong');
    const [x, y] = long.data as unknown as Float64Array[];
    const peak = cfg.mfLong.peakSlip;
    // The x axis spans ±5 × the curve's own peak, and the curve is the Magic Formula's.
    expect(lastOf(x!)).toBeCloseTo(5 * peak, 12);
    expect(long.scales.x!.max).toBeCloseTo(5 * peak, 12);
    let best = 0;
    for (const v of y!) best = Math.max(best, v);
    expect(best).toBeCloseTo(p.tyres.frictionCoefficient * cfg.mfLong.peakValue, 3);
    expect(lastOf(y!)).toBeLessThan(0.97 * best);
    // The peak is marked where the curve peaks, with its force (labelled 'peak', not μ).
    long.ctx.__clearEvents();
    charts.redraw();
    const texts = events(charts, 'tyreLong', 'fillText').map((e) => e.props.text);
    expect(texts).toContain('σ peak');
    expect(texts).toContain('peak');
    expect(texts).not.toContain('μ');
    const lat = charts.chart('tyreLat');
    expect(lat.scales.x!.max).toBeCloseTo(5 * cfg.mfLat.peakSlip * (180 / Math.PI), 9);
    // And back: the lecture's tyre saturates at μ again.
    charts.setParams(defaultParams());
    expect(lastOf(charts.chart('tyreLong').data[1] as unknown as Float64Array)).toBeCloseTo(1, 12);
  });

  it('hides and shows charts (toolbar or API); hidden charts are not updated', () => {
    drive(1);
    charts.frame((clock = 100));
    const toggle = container.querySelector<HTMLInputElement>(
      '.tm-toggle input[data-chart="weight"]',
    )!;
    toggle.checked = false;
    toggle.dispatchEvent(new Event('change'));
    expect(charts.isChartVisible('weight')).toBe(false);
    const fig = container.querySelector<HTMLElement>('.tm-chart[data-chart="weight"]')!;
    expect(fig.hidden).toBe(true);
    const before = charts.chart('weight').data[0]!.length;
    drive(1);
    charts.frame((clock = 200));
    expect(charts.chart('weight').data[0]!.length).toBe(before);
    expect(charts.chart('slip').data[0]!.length).toBeGreaterThan(before);
    charts.setChartVisible('weight', true);
    expect(toggle.checked).toBe(true);
    expect(fig.hidden).toBe(false);
    expect(charts.chart('weight').data[0]!.length).toBe(charts.chart('slip').data[0]!.length);
    // Series: the legend toggles them; so does the API.
    charts.setSeriesVisible('slip', 'σ FL', false);
    expect(charts.chart('slip').series[1]!.show).toBe(false);
    expect(() => charts.setSeriesVisible('slip', 'nope', false)).toThrow(/nope/);
  });

  it('starts with only the charts asked for', () => {
    const other = document.createElement('div');
    document.body.appendChild(other);
    const c2 = mountTelemetry(other, rec, { params, visible: ['slip', 'tyreLong'] });
    expect(c2.isChartVisible('slip')).toBe(true);
    expect(c2.isChartVisible('weight')).toBe(false);
    expect(other.querySelectorAll('.tm-chart:not([hidden])')).toHaveLength(2);
    c2.destroy();
    expect(other.querySelector('.tm-root')).toBeNull();
    other.remove();
  });

  it('follows the container width', () => {
    const fig = container.querySelector<HTMLElement>('.tm-chart[data-chart="slip"]')!;
    expect(charts.chart('slip').width).toBe(360); // no layout in happy-dom: the fallback
    Object.defineProperty(fig, 'clientWidth', { configurable: true, value: 512 });
    charts.resize();
    expect(charts.chart('slip').width).toBe(512);
  });

  it('hands uPlot the same arrays every redraw in steady state', () => {
    drive(11);
    charts.frame((clock = 0));
    const seen = new Set<unknown>();
    for (let f = 1; f <= 60; f++) {
      drive(1 / 60);
      expect(charts.frame((clock = f * 50))).toBe(true);
      seen.add(charts.chart('slip').data[0]);
      seen.add(charts.chart('slip').data[3]);
    }
    // Two cached lengths at most (the window's sample count may differ by one), two columns.
    expect(seen.size).toBeLessThanOrEqual(4);
  });

  it('keeps the redraw durations for timing', () => {
    drive(1);
    for (let f = 1; f <= 10; f++) {
      drive(0.02);
      charts.frame((clock = f * 100));
    }
    const d = charts.redrawDurationsMs();
    expect(d.length).toBe(charts.redrawCount);
    const st = charts.redrawStats();
    expect(st.count).toBe(d.length);
    expect(st.maxMs).toBeGreaterThanOrEqual(st.p95Ms);
    expect(st.p95Ms).toBeGreaterThanOrEqual(st.p50Ms);
    // The injected clock does not move during a redraw: every duration is 0 ms.
    expect(st.maxMs).toBe(0);
    charts.resetRedrawStats();
    expect(charts.redrawStats().count).toBe(0);
  });

  it('exports CSV from the button: the CLI header and one row per sample', async () => {
    drive(2);
    let blob: Blob | undefined;
    const create = vi.spyOn(URL, 'createObjectURL').mockImplementation((b) => {
      blob = b as Blob;
      return 'blob:telemetry';
    });
    const revoke = vi.spyOn(URL, 'revokeObjectURL').mockImplementation(() => undefined);
    const click = vi.fn();
    const origClick = HTMLAnchorElement.prototype.click;
    HTMLAnchorElement.prototype.click = function (this: HTMLAnchorElement) {
      click(this.download, this.href);
    };
    try {
      container.querySelector<HTMLButtonElement>('.tm-export')!.click();
    } finally {
      HTMLAnchorElement.prototype.click = origClick;
    }
    expect(create).toHaveBeenCalledTimes(1);
    expect(click).toHaveBeenCalledWith('telemetry.csv', 'blob:telemetry');
    const text = await blob!.text();
    const lines = text.trimEnd().split('\n');
    expect(lines[0]).toBe(CHANNELS.map((c) => c.name).join(','));
    expect(lines).toHaveLength(rec.length + 1);
    // 2 s at 100 Hz plus the sample at t = 0.
    expect(rec.length).toBe(201);
    expect(Number(lines[lines.length - 1]!.split(',')[0])).toBeCloseTo(2, 9);
    await new Promise((r) => setTimeout(r, 5));
    expect(revoke).toHaveBeenCalledWith('blob:telemetry');
    create.mockRestore();
    revoke.mockRestore();
  });
});
