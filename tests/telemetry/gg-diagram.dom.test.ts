// @vitest-environment happy-dom
import 'vitest-canvas-mock';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  type CarParams,
  defaultParams,
} from '../../packages/car-physics-engine/src/physics/schema';
import { ScenarioRun } from '../../packages/car-physics-engine/src/sim/runner';
import { GgDiagram, gripCircleG } from '../../src/telemetry/gg-diagram';
import { TelemetryRecorder } from '../../src/telemetry/recorder';

const G = 9.81;

/** Accelerate for 4 s, then a steady left turn at part throttle. */
function drive(params: CarParams, rec: TelemetryRecorder, durationS: number): ScenarioRun {
  const run = new ScenarioRun({
    presetId: 'corvette',
    params,
    initial: { speedMps: 15, gear: 2, xM: 0, yM: 0, headingRad: 0 },
    controls: [
      { t: 0, throttle: 1, steer: 0 },
      { t: 4, throttle: 0.3, steer: 0.3 },
    ],
    holdSpeed: false,
    durationS,
    dtS: 0.005,
  });
  rec.record(run.state);
  while (!run.done) {
    run.advance();
    rec.record(run.state);
  }
  return run;
}

/** Every arc the canvas was asked to draw since the last redraw's clearRect. */
function arcsOfLastDraw(canvas: HTMLCanvasElement): { x: number; y: number; r: number }[] {
  const events = canvas.getContext('2d')!.__getEvents();
  const start = events.map((e) => e.type).lastIndexOf('clearRect');
  return events
    .slice(start)
    .filter((e) => e.type === 'arc')
    .map((e) => {
      const p = e.props as { x: number; y: number; radius: number };
      return { x: p.x, y: p.y, r: p.radius };
    });
}

describe('the G–G diagram (happy-dom + canvas mock)', () => {
  let container: HTMLDivElement;
  let rec: TelemetryRecorder;
  let gg: GgDiagram;

  beforeEach(() => {
    container = document.createElement('div');
    document.body.appendChild(container);
    rec = new TelemetryRecorder({ dtS: 0.005, sampleRateHz: 100, historyS: 60 });
  });
  afterEach(() => {
    gg.destroy();
    container.remove();
  });

  it('is a labelled square canvas with the μ·g circle of the lecture tyre', () => {
    const p = defaultParams();
    gg = new GgDiagram(container, rec, { params: p, fallbackSizePx: 200 });
    const fig = container.querySelector('figure.tm-gg')!;
    expect(fig.querySelector('figcaption')!.textContent).toMatch(/G–G.*longitudinal.*lateral/);
    const c = gg.canvas;
    expect(c.width).toBe(c.height);
    expect(c.style.width).toBe(c.style.height);
    expect(c.getAttribute('aria-label')).toMatch(/grip circle of 1\.00 g/);
    expect(gg.circleG).toBe(p.tyres.frictionCoefficient);
    // The axes' labels.
    const texts = c
      .getContext('2d')!
      .__getEvents()
      .filter((e) => e.type === 'fillText')
      .map((e) => (e.props as { text: string }).text);
    for (const t of ['accelerating', 'braking', 'left', 'right', '0.5', '1.0']) {
      expect(texts).toContain(t);
    }
  });

  it('plots the last 3 s as a trail ending at the latest sample, inside its circle', () => {
    const p = defaultParams();
    gg = new GgDiagram(container, rec, { params: p, fallbackSizePx: 200, trailS: 3 });
    const run = drive(p, rec, 10);
    expect(gg.frame(1000)).toBe(true);
    // 100 samples a second: 3 s of trail is 301 samples (both ends).
    expect(gg.trailLength).toBeGreaterThanOrEqual(300);
    expect(gg.trailLength).toBeLessThanOrEqual(302);
    // The dot is the car's own acceleration now, in g: a left turn (lateral > 0).
    expect(gg.latest.latG).toBeCloseTo(run.state.accelLatMps2 / G, 9);
    expect(gg.latest.longG).toBeCloseTo(run.state.accelLongMps2 / G, 9);
    expect(gg.latest.latG).toBeGreaterThan(0.2);
    // The drawn geometry: the circle of radius μ and the dot, to the same scale (the square
    // is 200 px, 22 px of margin, the range ±1.5 g).
    const arcs = arcsOfLastDraw(gg.canvas);
    const k = (200 - 44) / 2 / gg.rangeG;
    expect(gg.rangeG).toBe(1.5);
    const circle = arcs.find((a) => Math.abs(a.r - gg.circleG * k) < 1e-9);
    expect(circle).toBeDefined();
    const dot = arcs.at(-1)!;
    expect(dot.r).toBe(4);
    // A left turn plots left of the centre, accelerating above it.
    expect(dot.x).toBeCloseTo(100 - gg.latest.latG * k, 9);
    expect(dot.y).toBeCloseTo(100 - gg.latest.longG * k, 9);
    expect(dot.x).toBeLessThan(100);
  });

  it('redraws at most redrawHz times a second, and only when there is something new', () => {
    const p = defaultParams();
    gg = new GgDiagram(container, rec, { params: p, redrawHz: 10 });
    const run = drive(p, rec, 1);
    const n0 = gg.redrawCount;
    expect(gg.frame(0)).toBe(true);
    expect(gg.frame(50)).toBe(false); // within 1/10 s (less its slack)
    expect(gg.frame(200)).toBe(false); // nothing new
    // A new sample: 10 ms later (the recorder samples every other 5 ms step at 100 Hz).
    const v = rec.version;
    const s = run.state;
    for (let i = 0; i < 2; i++) {
      s.timeS += 0.005;
      rec.record(s);
    }
    expect(rec.version).toBe(v + 1);
    expect(gg.frame(300)).toBe(true);
    expect(gg.redrawCount).toBe(n0 + 2);
    // A reset (the recorder cleared) empties the trail.
    rec.clear();
    expect(gg.frame(500)).toBe(true);
    expect(gg.trailLength).toBe(0);
    expect(Number.isNaN(gg.latest.latG)).toBe(true);
  });

  it('with the Magic Formula tyre the circle is its load-sensitive peak factor', () => {
    const p = presetParams('rally-gravel');
    gg = new GgDiagram(container, rec, { params: p });
    const { massKg, cgToFrontAxleM: b, cgToRearAxleM: c } = p.chassis;
    const { frictionCoefficient: mu, loadSensitivity: k, nominalLoadN: n0 } = p.tyres;
    // Pacejka's D = μ(F_z)·F_z with μ(F_z) = μ·(1 − k·(F_z − F_z0)/F_z0), at the static wheel
    // loads (m·g·c/L/2 at the front, m·g·b/L/2 at the rear), weighted by the axle loads.
    const wf = (massKg * G * c) / (b + c);
    const wr = (massKg * G * b) / (b + c);
    const muF = mu * (1 - (k * (wf / 2 - n0)) / n0);
    const muR = mu * (1 - (k * (wr / 2 - n0)) / n0);
    expect(gg.circleG).toBeCloseTo((wf * muF + wr * muR) / (wf + wr), 12);
    expect(gg.circleG).toBeLessThan(mu);
    expect(gripCircleG(defaultParams())).toBe(defaultParams().tyres.frictionCoefficient);
    // A new setup: a new circle.
    gg.setParams(defaultParams());
    expect(gg.circleG).toBe(1);
  });
});
