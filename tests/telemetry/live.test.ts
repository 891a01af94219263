// @vitest-environment happy-dom
import 'vitest-canvas-mock';
import { afterEach, describe, expect, it } from 'vitest';
import { App } from '../../src/app';
import { channelIndex } from '../../packages/car-physics-engine/src/physics/channels';
import { mountTelemetry } from '../../src/telemetry/charts';
import { LiveTelemetry } from '../../src/telemetry/live';

const T = channelIndex('t');
const disposers: (() => void)[] = [];
afterEach(() => {
  while (disposers.length) disposers.pop()!();
  document.body.replaceChildren();
});

/** A sandbox on a fake clock, its live telemetry, and a frame pump (60 Hz by default). */
function makeLive() {
  const canvas = document.createElement('canvas');
  const help = document.createElement('div');
  const host = document.createElement('div');
  document.body.append(canvas, help, host);
  const app = new App({ canvas, help }, { window, storage: null, getGamepads: null });
  const live = new LiveTelemetry(app, app.setup, { dtS: app.loop.options.dtS });
  disposers.push(
    () => live.dispose(),
    () => app.dispose(),
  );
  let now = 1000;
  const frames = (n: number, ms = 1000 / 60) => {
    for (let i = 0; i < n; i++) app.runFrame((now += ms));
  };
  app.runFrame(now);
  return { app, live, host, frames };
}

describe('live telemetry on the running sandbox', () => {
  it('records every CLI channel at 100 Hz on the physics step, from before the charts exist', () => {
    const { live, frames } = makeLive();
    frames(60); // 1 s at 1 kHz: 1000 steps, every 10th sampled
    expect(live.charts).toBeNull();
    expect(live.recorder.length).toBe(100);
    expect(live.recorder.latest(T)).toBeCloseTo(0.991, 9);
  });

  it('draws the charts from the frames (throttled) once mounted, with what was recorded before', () => {
    const { live, host, frames } = makeLive();
    frames(30);
    const charts = live.mount(host, mountTelemetry);
    expect(live.mount(host, mountTelemetry)).toBe(charts);
    // Eight charts, of which the lecture's six are shown at first.
    expect(host.querySelectorAll('.tm-chart')).toHaveLength(8);
    expect(host.querySelectorAll('.tm-chart:not([hidden])')).toHaveLength(6);
    const n0 = charts.redrawCount;
    frames(60);
    // 20 Hz at most, spread over frames: at least 10 complete updates in a second.
    const updates = charts.redrawCount - n0;
    expect(updates).toBeGreaterThanOrEqual(10);
    expect(updates).toBeLessThanOrEqual(21);
    const u = charts.chart('engine');
    expect(u.data[0]!.length).toBeGreaterThan(50);
  });

  it('follows the loop: frozen while paused, single steps recorded and drawn, live again on resume', () => {
    const { app, live, host, frames } = makeLive();
    const charts = live.mount(host, mountTelemetry);
    frames(30);
    app.pause();
    frames(1);
    expect(charts.paused).toBe(true);
    // The recorder is not paused: it follows the loop, which takes no steps while paused.
    expect(live.recorder.paused).toBe(false);
    const n = live.recorder.length;
    const drawn = charts.redrawCount;
    frames(30);
    expect(live.recorder.length).toBe(n);
    expect(charts.redrawCount).toBe(drawn);
    // One single-step (17 steps): one or two samples more, and the frozen charts redrawn once.
    app.stepFrame();
    frames(1);
    expect(live.recorder.length - n).toBeGreaterThanOrEqual(1);
    expect(live.recorder.length - n).toBeLessThanOrEqual(2);
    expect(charts.redrawCount).toBe(drawn + 1);
    app.resume();
    frames(10);
    expect(charts.paused).toBe(false);
    expect(live.recorder.length).toBeGreaterThan(n + 5);
  });

  it('a reset starts a new recording at t = 0; a parameter change reaches the charts', () => {
    const { app, live, host, frames } = makeLive();
    const charts = live.mount(host, mountTelemetry);
    frames(60);
    app.reset();
    expect(live.recorder.length).toBe(0);
    frames(6);
    expect(live.recorder.latest(T)).toBeLessThan(0.2);
    app.setup.apply({ kind: 'params', patch: { engine: { redlineRpm: 7000 } } }, 'hook', 'rpm');
    expect(charts.reference.redlineRpm).toBe(7000);
  });

  it('detaches on dispose: no more samples, the charts gone', () => {
    const { live, host, frames } = makeLive();
    live.mount(host, mountTelemetry);
    frames(10);
    live.dispose();
    const n = live.recorder.length;
    frames(30);
    expect(live.recorder.length).toBe(n);
    expect(host.querySelector('.tm-chart')).toBeNull();
  });
});
