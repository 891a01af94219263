import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { defaultParams } from '../../packages/car-physics-engine/src/physics/schema';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { TelemetryRecorder } from '../../src/telemetry/recorder';
import { WindowReader } from '../../src/telemetry/window-reader';

function recorderWith(steps: number, dt = 0.01, windowS = 1): TelemetryRecorder {
  const rec = new TelemetryRecorder({ dtS: dt, every: 1, historyS: 5, windowS });
  const s = createState(compileConfig(defaultParams()));
  for (let i = 0; i < steps; i++) {
    s.timeS = i * dt;
    s.vLongMps = i;
    s.engineRpm = 1000 + i;
    rec.record(s);
  }
  return rec;
}

describe('WindowReader', () => {
  it('reads the window as [t, ...columns], oldest first, in display units', () => {
    const rec = recorderWith(300); // t = 0 … 2.99 s, window 1 s
    const reader = new WindowReader(rec, [
      [{ channel: 'vLong' }, { channel: 'vLong', factor: 3.6 }],
      [{ channel: 'engineRpm' }],
    ]);
    const n = reader.read();
    expect(n).toBe(101); // 1.99 … 2.99 s
    const [t, v, kmh] = reader.data(0);
    expect(t!.length).toBe(n);
    expect(t![0]).toBeCloseTo(1.99, 12);
    expect(t![n - 1]).toBeCloseTo(2.99, 12);
    expect(reader.firstTimeS).toBe(t![0]);
    expect(v![0]).toBe(199);
    expect(v![n - 1]).toBe(299);
    expect(kmh![n - 1]).toBeCloseTo(299 * 3.6, 9);
    const [t2, rpm] = reader.data(1);
    expect(t2![5]).toBe(t![5]);
    expect(rpm![0]).toBe(1199);
    // Absolute number of the first sample read: 199 (samples 0 … 299 were pushed).
    expect(reader.firstAbsolute).toBe(199);
  });

  it('hands out the same arrays in steady state (no allocation per read)', () => {
    const rec = new TelemetryRecorder({ dtS: 0.001, every: 10, historyS: 20, windowS: 2 });
    const s = createState(compileConfig(defaultParams()));
    const reader = new WindowReader(rec, [[{ channel: 'speed' }], [{ channel: 'gear' }]]);
    // Summed step times, as a live loop produces them (float noise on the window edge).
    const advance = (n: number): void => {
      for (let i = 0; i < n; i++) {
        s.timeS += 0.001;
        rec.record(s);
      }
    };
    advance(3000); // fill more than the window
    const seen = new Set<Float64Array>();
    reader.read();
    const before = reader.viewAllocations;
    for (let frame = 0; frame < 500; frame++) {
      advance(17);
      reader.read();
      seen.add(reader.data(0)[0]!);
      seen.add(reader.data(1)[1]!);
    }
    // At most two lengths (N, N + 1) per group, each created once.
    expect(reader.viewAllocations - before).toBeLessThanOrEqual(4);
    expect(seen.size).toBeLessThanOrEqual(4);
  });

  it('skips disabled groups and keeps what they held', () => {
    const rec = recorderWith(50);
    const reader = new WindowReader(rec, [[{ channel: 'vLong' }], [{ channel: 'engineRpm' }]]);
    reader.read();
    const held = reader.data(1)[1]![0];
    reader.setEnabled(1, false);
    expect(reader.isEnabled(1)).toBe(false);
    const s = createState(compileConfig(defaultParams()));
    s.timeS = 10;
    s.engineRpm = 7777;
    s.vLongMps = 5;
    rec.record(s);
    const n = reader.read();
    expect(reader.data(0)[1]![n - 1]).toBe(5);
    expect(reader.data(1)[1]![0]).toBe(held);
  });

  it('decimates a long window to min/max buckets, keeping peaks and the newest sample', () => {
    const rec = new TelemetryRecorder({ dtS: 0.01, every: 1, historyS: 30, windowS: 20 });
    const s = createState(compileConfig(defaultParams()));
    const value = (i: number): number => (i === 777 ? 1000 : i === 1234 ? -500 : Math.sin(i / 50));
    for (let i = 0; i < 2001; i++) {
      s.timeS = i * 0.01;
      s.vLongMps = value(i);
      rec.record(s);
    }
    const reader = new WindowReader(rec, [
      [{ channel: 'vLong' }, { channel: 'vLong', factor: -2 }],
    ]);
    const n = reader.read(200);
    expect(reader.decimated).toBe(true);
    expect(reader.samples).toBe(2001);
    expect(n).toBeLessThanOrEqual(203);
    expect(n).toBeGreaterThan(150);
    const [t, v, neg] = reader.data(0);
    // Time runs from the first to the newest sample, never backwards.
    expect(t![0]).toBe(0);
    expect(t![n - 1]).toBeCloseTo(20, 9);
    for (let i = 1; i < n; i++) expect(t![i]).toBeGreaterThanOrEqual(t![i - 1]!);
    // The single-sample spikes survive, in both columns (a negative factor too).
    expect(Math.max(...Array.from(v!))).toBe(1000);
    expect(Math.min(...Array.from(v!))).toBe(-500);
    expect(Math.min(...Array.from(neg!))).toBe(-2000);
    expect(v![n - 1]).toBe(value(2000));
    // Each point is the value of a sample inside its bucket, and sampleAt names that bucket.
    for (let i = 0; i < n - 1; i += 2) {
      const a = reader.sampleAt(i);
      const b = reader.sampleAt(i + 1);
      expect(t![i]).toBeCloseTo(a * 0.01, 9);
      expect(t![i + 1]).toBeCloseTo(b * 0.01, 9);
      const inBucket: number[] = [];
      for (let k = a; k <= b; k++) inBucket.push(value(k));
      expect(inBucket).toContain(v![i]);
      expect(inBucket).toContain(v![i + 1]);
      expect(Math.min(v![i]!, v![i + 1]!)).toBe(Math.min(...inBucket));
      expect(Math.max(v![i]!, v![i + 1]!)).toBe(Math.max(...inBucket));
    }
    expect(reader.sampleAt(n)).toBe(-1);
  });

  it('keeps each bucket’s min and max in the order they happened', () => {
    const rec = new TelemetryRecorder({ dtS: 0.01, every: 1, historyS: 30, windowS: 20 });
    const s = createState(compileConfig(defaultParams()));
    for (let i = 0; i < 2001; i++) {
      s.timeS = i * 0.01;
      s.vLongMps = i; // a rising ramp …
      s.vLatMps = -i; // … and a falling one
      rec.record(s);
    }
    const reader = new WindowReader(rec, [[{ channel: 'vLong' }, { channel: 'vLat' }]]);
    const n = reader.read(100);
    expect(reader.decimated).toBe(true);
    const [, up, down] = reader.data(0);
    for (let i = 1; i < n; i++) {
      expect(up![i]).toBeGreaterThanOrEqual(up![i - 1]!);
      expect(down![i]).toBeLessThanOrEqual(down![i - 1]!);
    }
    expect(up![0]).toBe(0);
    expect(up![n - 1]).toBe(2000);
  });

  it('keeps its buckets as the window slides (no shimmer)', () => {
    const rec = new TelemetryRecorder({ dtS: 0.01, every: 1, historyS: 30, windowS: 10 });
    const s = createState(compileConfig(defaultParams()));
    let i = 0;
    const push = (k: number): void => {
      for (const end = i + k; i < end; i++) {
        s.timeS = i * 0.01;
        s.vLongMps = Math.sin(i / 7) + (i % 13) / 13;
        rec.record(s);
      }
    };
    push(3000);
    const reader = new WindowReader(rec, [[{ channel: 'vLong' }]]);
    const pairs = (): Map<number, number> => {
      const n = reader.read(150);
      const v = reader.data(0)[1]!;
      const m = new Map<number, number>();
      // Interior points only: the first and last buckets are cut by the window's ends.
      for (let k = 2; k < n - 3; k++) m.set(reader.sampleAt(k) * 10 + (k % 2), v[k]!);
      return m;
    };
    const a = pairs();
    push(23);
    const b = pairs();
    let shared = 0;
    for (const [key, val] of a) {
      if (!b.has(key)) continue;
      shared++;
      expect(b.get(key)).toBe(val);
    }
    expect(shared).toBeGreaterThan(100);
  });

  it('reads exactly when the window fits in the budget', () => {
    const rec = recorderWith(300);
    const reader = new WindowReader(rec, [[{ channel: 'vLong' }]]);
    expect(reader.read(500)).toBe(101);
    expect(reader.decimated).toBe(false);
    expect(reader.sampleAt(0)).toBe(199);
    expect(reader.sampleAt(100)).toBe(299);
  });

  it('rejects an unknown channel name', () => {
    expect(() => new WindowReader(recorderWith(1), [[{ channel: 'nope' }]])).toThrow(/nope/);
  });

  it('reads an empty recorder as zero samples', () => {
    const reader = new WindowReader(new TelemetryRecorder(), [[{ channel: 'speed' }]]);
    expect(reader.read()).toBe(0);
    expect(reader.data(0)[0]!.length).toBe(0);
    expect(reader.firstTimeS).toBeNaN();
  });
});
