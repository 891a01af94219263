import { describe, expect, it } from 'vitest';
import {
  CHANNELS,
  CHANNEL_COUNT,
  channelIndex,
} from '../../packages/car-physics-engine/src/physics/channels';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { defaultParams } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { TelemetryWriter } from '../../src/sim/format';
import { ScenarioRun, runScenario } from '../../packages/car-physics-engine/src/sim/runner';
import type { Scenario } from '../../packages/car-physics-engine/src/sim/scenario';
import { TelemetryRecorder } from '../../src/telemetry/recorder';

const T = channelIndex('t');
const SPEED = channelIndex('speed');
const VLONG = channelIndex('vLong');

function freshState(): CarState {
  return createState(compileConfig(defaultParams()));
}

/** Feeds `steps` fake steps of `dt`, with vLong = step number so that samples are identifiable. */
function feed(rec: TelemetryRecorder, s: CarState, steps: number, dt: number, from = 0): number {
  let taken = 0;
  for (let i = from; i < from + steps; i++) {
    s.timeS = i * dt;
    s.vLongMps = i;
    s.vLatMps = 0;
    if (rec.record(s)) taken++;
  }
  return taken;
}

function column(rec: TelemetryRecorder, c: number): number[] {
  const out: number[] = [];
  for (let i = 0; i < rec.length; i++) out.push(rec.ring.get(c, i));
  return out;
}

function launchScenario(durationS: number, dtS: number): Scenario {
  return {
    presetId: 'corvette',
    params: defaultParams(),
    initial: { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 },
    controls: [
      { t: 0, throttle: 1, steer: 0 },
      { t: durationS / 2, throttle: 0.4, steer: 0.3 },
    ],
    holdSpeed: false,
    durationS,
    dtS,
  };
}

describe('TelemetryRecorder: sampling on the step', () => {
  it('derives k from the sample rate: the smallest k with k·dt ≥ 1/rate', () => {
    expect(new TelemetryRecorder({ dtS: 0.001 }).every).toBe(10); // 100 Hz default
    expect(new TelemetryRecorder({ dtS: 0.001, sampleRateHz: 60 }).every).toBe(17);
    expect(new TelemetryRecorder({ dtS: 1 / 60 }).every).toBe(1);
    expect(new TelemetryRecorder({ dtS: 0.004 }).every).toBe(3);
    expect(new TelemetryRecorder({ dtS: 0.001, every: 4 }).sampleIntervalS).toBeCloseTo(0.004, 15);
  });

  it('holds every CLI channel and sizes the ring for its history', () => {
    const rec = new TelemetryRecorder({ dtS: 0.001, every: 10, historyS: 30 });
    expect(rec.ring.width).toBe(CHANNEL_COUNT);
    // 30 s at 0.01 s per sample, both ends included.
    expect(rec.ring.capacity).toBe(3001);
  });

  it('rejects bad options', () => {
    expect(() => new TelemetryRecorder({ dtS: 0 })).toThrow(RangeError);
    expect(() => new TelemetryRecorder({ every: 0 })).toThrow(RangeError);
    expect(() => new TelemetryRecorder({ every: 1.5 })).toThrow(RangeError);
    expect(() => new TelemetryRecorder({ historyS: 0.5 })).toThrow(RangeError);
    expect(() => new TelemetryRecorder({ windowS: 0 })).toThrow(RangeError);
  });

  it('every step (k = 1) records every call, with the state of that step', () => {
    const rec = new TelemetryRecorder({ dtS: 0.01, every: 1 });
    const s = freshState();
    expect(feed(rec, s, 5, 0.01)).toBe(5);
    expect(column(rec, VLONG)).toEqual([0, 1, 2, 3, 4]);
    expect(column(rec, T)).toEqual([0, 0.01, 0.02, 0.03, 0.04]);
  });

  it('every k-th step: the first call and every k-th after it', () => {
    const rec = new TelemetryRecorder({ dtS: 0.001, every: 3 });
    const s = freshState();
    expect(feed(rec, s, 10, 0.001)).toBe(4);
    expect(column(rec, VLONG)).toEqual([0, 3, 6, 9]);
  });

  it('writes the samples with writeSample (derived channels included)', () => {
    const rec = new TelemetryRecorder({ every: 1 });
    const s = freshState();
    s.timeS = 1;
    s.vLongMps = 3;
    s.vLatMps = 4;
    rec.record(s);
    expect(rec.latest(SPEED)).toBe(5);
    expect(rec.latest(channelIndex('loadFront'))).toBe(s.wheelLoadN[0]! + s.wheelLoadN[1]!);
  });

  it('keeps only the history once full (ring wraparound)', () => {
    const rec = new TelemetryRecorder({ dtS: 0.1, every: 1, historyS: 1 });
    expect(rec.ring.capacity).toBe(11);
    const s = freshState();
    feed(rec, s, 25, 0.1);
    expect(rec.length).toBe(11);
    expect(column(rec, VLONG)).toEqual([14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24]);
  });

  it('freezes while paused: nothing recorded, nothing counted', () => {
    const rec = new TelemetryRecorder({ dtS: 0.01, every: 2 });
    const s = freshState();
    feed(rec, s, 3, 0.01); // steps 0, 1, 2 → samples 0, 2; the next due is step 4
    const v = rec.version;
    rec.setPaused(true);
    expect(rec.paused).toBe(true);
    expect(feed(rec, s, 5, 0.01, 3)).toBe(0);
    expect(rec.length).toBe(2);
    expect(rec.version).toBe(v);
    rec.setPaused(false);
    // Calls resume the count where they stopped: one call skipped, then one taken.
    feed(rec, s, 2, 0.01, 8);
    expect(column(rec, VLONG)).toEqual([0, 2, 9]);
  });

  it('ignores a repeated time and restarts when time goes backwards (a reset car)', () => {
    const rec = new TelemetryRecorder({ dtS: 0.01, every: 1 });
    const s = freshState();
    feed(rec, s, 5, 0.01);
    expect(rec.record(s)).toBe(false); // same state again
    expect(rec.length).toBe(5);
    s.timeS = 0;
    s.vLongMps = 42;
    expect(rec.record(s)).toBe(true);
    expect(rec.length).toBe(1);
    expect(rec.latest(VLONG)).toBe(42);
  });

  it('finds the rolling window: samples with t ≥ t_end − windowS', () => {
    const rec = new TelemetryRecorder({ dtS: 0.01, every: 1, historyS: 60, windowS: 10 });
    const s = freshState();
    feed(rec, s, 2001, 0.01); // t = 0 … 20 s
    const start = rec.windowStart();
    expect(rec.length - start).toBe(1001); // 10 … 20 s, both ends
    expect(rec.ring.get(T, start)).toBeCloseTo(10, 9);
    rec.windowS = 2.5;
    expect(rec.length - rec.windowStart()).toBe(251);
    rec.windowS = 1000; // clamped to the history
    expect(rec.windowS).toBe(60);
    expect(rec.windowStart()).toBe(0);
  });

  it('exports CSV in the CLI format: the header of CHANNELS, then one row per sample', () => {
    const rec = new TelemetryRecorder({ dtS: 0.01, every: 1 });
    const s = freshState();
    feed(rec, s, 4, 0.01);
    const lines = rec.exportCsv().trimEnd().split('\n');
    expect(lines[0]).toBe(CHANNELS.map((c) => c.name).join(','));
    expect(lines).toHaveLength(5);
    const speedCol = lines[0]!.split(',').indexOf('speed');
    for (let i = 0; i < 4; i++) {
      const cells = lines[i + 1]!.split(',').map(Number);
      expect(cells).toHaveLength(CHANNEL_COUNT);
      expect(cells[0]).toBeCloseTo(i * 0.01, 12);
      expect(cells[speedCol]).toBe(i);
    }
  });

  it('exports what the CLI writes for the same run (byte for byte)', () => {
    const scenario = launchScenario(2, 0.001);
    const every = 10;
    // The CLI: runScenario through TelemetryWriter.
    const cliChunks: string[] = [];
    const writer = new TelemetryWriter('csv', (c) => cliChunks.push(c));
    runScenario(scenario, every, (row) => writer.write(row));
    writer.end();
    // The page: the same run, the recorder fed after every step.
    const rec = new TelemetryRecorder({ dtS: scenario.dtS, every, historyS: 10 });
    const run = new ScenarioRun(scenario);
    rec.record(run.state);
    while (!run.done) {
      run.advance();
      rec.record(run.state);
    }
    expect(rec.length).toBe(201);
    expect(rec.exportCsv()).toBe(cliChunks.join(''));
  });
});
