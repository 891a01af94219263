// @vitest-environment happy-dom
/**
 * What the equation inspector reads from the telemetry charts and asks of them
 * (src/telemetry/chart-links.ts): the time of the sample under the shared cursor, to listeners
 * only while there are any; a channel's series highlighted (focused, its chart shown and
 * outlined), cleared by null or by the next one.
 */
import 'vitest-canvas-mock';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { channelIndex } from '../../packages/car-physics-engine/src/physics/channels';
import { defaultParams } from '../../packages/car-physics-engine/src/physics/schema';
import { ScenarioRun } from '../../packages/car-physics-engine/src/sim/runner';
import { seriesOfChannel } from '../../src/telemetry/chart-links';
import { type TelemetryCharts, mountTelemetry } from '../../src/telemetry/charts';
import { TelemetryRecorder } from '../../src/telemetry/recorder';

describe('the charts’ links: cursor time and highlight', () => {
  let container: HTMLDivElement;
  let rec: TelemetryRecorder;
  let charts: TelemetryCharts;

  beforeEach(() => {
    container = document.createElement('div');
    document.body.appendChild(container);
    const params = defaultParams();
    const run = new ScenarioRun({
      presetId: 'corvette',
      params,
      initial: { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 },
      controls: [{ t: 0, throttle: 1, steer: 0.2 }],
      holdSpeed: false,
      durationS: 10,
      dtS: 0.005,
    });
    rec = new TelemetryRecorder({ dtS: 0.005, sampleRateHz: 100, historyS: 60 });
    rec.record(run.state);
    for (let i = 0; i < 600; i++) {
      run.advance();
      rec.record(run.state);
    }
    charts = mountTelemetry(container, rec, { params, now: () => 0 });
    charts.setPaused(true);
  });

  afterEach(() => {
    charts.destroy();
    container.remove();
  });

  it('a listener gets the time of the sample under the cursor, NaN off the charts', () => {
    const times: number[] = [];
    const off = charts.onCursorTime((t) => times.push(t));
    const slip = charts.chart('slip');
    const idx = 120;
    slip.setCursor({ left: slip.valToPos(slip.data[0]![idx]!, 'x'), top: 10 });
    // Paused, the charts hold every sample of the window: point idx is that sample.
    const t = rec.ring.get(channelIndex('t'), rec.windowStart() + idx);
    expect(times).toEqual([t]);
    expect(charts.cursorTimeS).toBe(t);
    // The same sample again: no call.
    slip.setCursor({ left: slip.valToPos(slip.data[0]![idx]!, 'x'), top: 10 });
    expect(times).toHaveLength(1);
    slip.setCursor({ left: -10, top: -10 });
    expect(times).toHaveLength(2);
    expect(times[1]).toBeNaN();
    expect(charts.cursorTimeS).toBeNaN();
    off();
    slip.setCursor({ left: slip.valToPos(slip.data[0]![idx]!, 'x'), top: 10 });
    expect(times).toHaveLength(2);
    // Nobody listens: the time is still there to read.
    expect(charts.cursorTimeS).toBe(t);
  });

  it('highlights a channel’s series: focused, its chart shown and outlined; null clears', () => {
    expect(seriesOfChannel('loadFL')).toEqual({ id: 'weight', series: 1 });
    expect(seriesOfChannel('driveTorqueRL')?.id).toBe('torques');
    expect(seriesOfChannel('chassis.massKg')).toBeNull();
    expect(charts.plotsChannel('loadFL@prev')).toBe(true);
    expect(charts.plotsChannel('step.weight')).toBe(false);

    expect(charts.highlightChannel('loadFL')).toBe('weight');
    const weight = charts.chart('weight');
    expect(weight.series[1]!.alpha).toBe(1);
    expect(weight.series[2]!.alpha).toBeLessThan(1);
    const fig = container.querySelector('.tm-chart[data-chart="weight"]')!;
    expect(fig.classList.contains('tm-focus')).toBe(true);
    const rows = fig.querySelectorAll('.u-legend .u-series');
    expect(rows[1]!.classList.contains('tm-focus-series')).toBe(true);
    expect(charts.highlightedSeries).toEqual({ id: 'weight', series: 1 });

    // The step before names the same series; a hidden chart is shown.
    expect(charts.isChartVisible('torques')).toBe(false);
    expect(charts.highlightChannel('driveTorqueRL@prev')).toBe('torques');
    expect(charts.isChartVisible('torques')).toBe(true);
    expect(fig.classList.contains('tm-focus')).toBe(false);
    expect(weight.series[2]!.alpha).toBe(1);

    // A channel no chart plots clears the highlight and says so.
    expect(charts.highlightChannel('throttle')).toBeNull();
    expect(charts.highlightedSeries).toBeNull();
    expect(container.querySelectorAll('.tm-focus')).toHaveLength(0);
    expect(charts.highlightChannel(null)).toBeNull();
  });
});
