// @vitest-environment happy-dom
/**
 * The drivetrain's charts: torques at the wheels (drive and brake, per wheel) and the driver
 * aids' activity, built from the channel list, hidden at first and shown by their checkbox,
 * and drawing the recorder's values like the other time charts (throttled).
 */
import 'vitest-canvas-mock';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { CHANNELS, channelIndex } from '../../packages/car-physics-engine/src/physics/channels';
import {
  type CarParams,
  defaultParams,
} from '../../packages/car-physics-engine/src/physics/schema';
import { ScenarioRun } from '../../packages/car-physics-engine/src/sim/runner';
import type { Scenario } from '../../packages/car-physics-engine/src/sim/scenario';
import { AID_SERIES, DEFAULT_CHART_IDS, TORQUE_SERIES } from '../../src/telemetry/chart-series';
import { type TelemetryCharts, mountTelemetry } from '../../src/telemetry/charts';
import { TelemetryRecorder } from '../../src/telemetry/recorder';

/** Full throttle for 3 s, then full brake. */
function launchAndBrake(params: CarParams): Scenario {
  return {
    presetId: 'corvette',
    params,
    initial: { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 },
    controls: [
      { t: 0, throttle: 1, brake: 0 },
      { t: 3, throttle: 0, brake: 1 },
    ],
    holdSpeed: false,
    durationS: 10,
    dtS: 0.005,
  };
}

const lastOf = (a: ArrayLike<number | null | undefined>): number => a[a.length - 1] as number;

describe('drivetrain charts', () => {
  let container: HTMLDivElement;
  let rec: TelemetryRecorder;
  let run: ScenarioRun;
  let clock: number;
  let charts: TelemetryCharts;

  const drive = (s: number): void => {
    const steps = Math.round(s / run.scenario.dtS);
    for (let i = 0; i < steps && !run.done; i++) {
      run.advance();
      rec.record(run.state);
    }
  };

  beforeEach(() => {
    container = document.createElement('div');
    document.body.appendChild(container);
    const params = defaultParams();
    run = new ScenarioRun(launchAndBrake(params));
    rec = new TelemetryRecorder({ dtS: run.scenario.dtS, sampleRateHz: 100, historyS: 60 });
    rec.record(run.state);
    clock = 0;
    charts = mountTelemetry(container, rec, { params, now: () => clock, redrawHz: 20 });
  });

  afterEach(() => {
    charts.destroy();
    container.remove();
  });

  it('plots every per-wheel drive and brake torque channel, and every aid activity channel', () => {
    const torque = CHANNELS.filter((c) => /^(drive|brake)Torque(FL|FR|RL|RR)$/.test(c.name));
    expect(TORQUE_SERIES.map((s) => s.channel).sort()).toEqual(torque.map((c) => c.name).sort());
    expect(charts.seriesLabels('torques')).toEqual([
      'drive FL',
      'drive FR',
      'drive RL',
      'drive RR',
      'brake FL',
      'brake FR',
      'brake RL',
      'brake RR',
    ]);
    // Brake torques dashed, drive torques solid, one colour per wheel.
    expect(TORQUE_SERIES.filter((s) => s.dash).map((s) => s.label)).toEqual([
      'brake FL',
      'brake FR',
      'brake RL',
      'brake RR',
    ]);
    const active = CHANNELS.filter((c) => c.name.endsWith('Active')).map((c) => c.name);
    expect(active.length).toBeGreaterThanOrEqual(3);
    expect(AID_SERIES.filter((s) => s.scale === 'activity').map((s) => s.channel)).toEqual(active);
    const labels = charts.seriesLabels('aids');
    expect(labels.slice(0, 3)).toEqual(['ABS', 'TCS', 'ESC']);
    // The clutch's slip is plotted once the engine model has the channel.
    const clutch = channelIndex('clutchSlipRpm') >= 0;
    expect(labels.includes('clutch slip')).toBe(clutch);
    expect(container.querySelector('.tm-chart[data-chart="aids"] figcaption')!.textContent).toBe(
      clutch ? 'Driver aids and clutch slip' : 'Driver aids',
    );
  });

  it('starts hidden (the lecture’s charts are shown), and the checkbox shows it', () => {
    expect(DEFAULT_CHART_IDS).not.toContain('torques');
    expect(DEFAULT_CHART_IDS).not.toContain('aids');
    expect(charts.isChartVisible('torques')).toBe(false);
    expect(charts.isChartVisible('aids')).toBe(false);
    const fig = container.querySelector<HTMLElement>('.tm-chart[data-chart="torques"]')!;
    expect(fig.hidden).toBe(true);
    expect(fig.querySelector('figcaption')!.textContent).toBe('Torques at the wheels');
    const box = container.querySelector<HTMLInputElement>(
      '.tm-toggle input[data-chart="torques"]',
    )!;
    expect(box.checked).toBe(false);
    box.checked = true;
    box.dispatchEvent(new Event('change'));
    expect(charts.isChartVisible('torques')).toBe(true);
    expect(fig.hidden).toBe(false);
  });

  it('draws the newest torques under power and under braking, throttled like the rest', () => {
    charts.setChartVisible('torques', true);
    charts.setChartVisible('aids', true);
    drive(2);
    expect(charts.frame((clock = 100))).toBe(true);
    const idx = (label: string): number =>
      charts.chart('torques').series.findIndex((s) => s.label === label);
    let d = charts.chart('torques').data;
    expect(lastOf(d[idx('drive RL')]!)).toBe(rec.latest(channelIndex('driveTorqueRL')));
    expect(lastOf(d[idx('drive RL')]!)).toBeGreaterThan(100);
    // Under the throttle limit: no second update within 1/20 s.
    drive(0.01);
    expect(charts.frame((clock = 110))).toBe(false);
    drive(1.5);
    expect(charts.frame((clock = 300))).toBe(true);
    d = charts.chart('torques').data;
    expect(lastOf(d[idx('brake FL')]!)).toBe(rec.latest(channelIndex('brakeTorqueFL')));
    expect(lastOf(d[idx('brake FL')]!)).toBeGreaterThan(100);
    // The torque axis follows the data: from zero (or below it) to a round bound above it.
    const sc = charts.chart('torques').scales.Nm!;
    const top = Math.max(...(d.slice(1) as number[][]).flatMap((col) => Array.from(col)));
    expect(sc.min).toBeLessThanOrEqual(0);
    expect(sc.max).toBeGreaterThanOrEqual(top);
    expect(sc.max! / top).toBeLessThan(2.6);
    // The aids are off: their activity is 0 throughout.
    const aids = charts.chart('aids').data;
    for (let k = 1; k <= 3; k++) expect(Math.max(...(aids[k] as number[]))).toBe(0);
  });
});
