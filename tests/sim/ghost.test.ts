/**
 * The lap's pose trace, the ghost made from it and the live delta, against closed forms for a
 * car at constant speed on the centre line; the ghost file's round trip and its refusals (each
 * naming the field, the value and what is allowed); the stored ghost.
 */
import { describe, expect, it } from 'vitest';
import { CIRCUIT_LENGTH_M, centrePoint, centrePointAt } from '../../src/sim/circuit';
import {
  GHOST_STORAGE_KEY,
  type Ghost,
  ghostFromTrace,
  ghostToJson,
  ghostToObject,
  loadGhost,
  parseGhost,
  parseGhostJson,
  sampleCount,
  saveGhost,
} from '../../src/sim/ghost-file';
import { GhostMatcher, ghostPoseAt } from '../../src/sim/ghost-player';
import { PoseTrace, TRACE_DT_S } from '../../src/sim/pose-trace';

const L = CIRCUIT_LENGTH_M;
const p = centrePoint();
const q = centrePoint();

/**
 * A lap at `v` m/s on the centre line from the finish line, traced with physics steps of dt
 * starting `offsetS` before the lap's start (so samples fall between steps).
 */
function tracedLap(v: number, dt: number, offsetS: number): { trace: PoseTrace; lapS: number } {
  const trace = new PoseTrace(16);
  const lapS = L / v;
  const t0 = 3 - offsetS;
  trace.begin(3);
  const heading = (s: number): number => {
    centrePointAt(s, q);
    return Math.atan2(q.ty, q.tx);
  };
  for (let t = t0; t < 3 + lapS + dt; t += dt) {
    const s0 = v * (t - 3);
    const s1 = v * (t + dt - 3);
    centrePointAt(s0, p);
    const x0 = p.xM;
    const y0 = p.yM;
    centrePointAt(s1, p);
    trace.add(
      { tS: t, xM: x0, yM: y0, headingRad: heading(s0), speedMps: v },
      { tS: t + dt, xM: p.xM, yM: p.yM, headingRad: heading(s1), speedMps: v },
      3 + lapS,
    );
  }
  trace.end();
  return { trace, lapS };
}

describe('pose trace', () => {
  it('samples every 10 ms of lap time, each on the centre line at s = v·t', () => {
    const v = 25;
    const { trace, lapS } = tracedLap(v, 0.001, 0.0004);
    expect(trace.length).toBe(sampleCount(lapS, TRACE_DT_S));
    for (let k = 0; k < trace.length; k += 97) {
      centrePointAt(v * k * TRACE_DT_S, p);
      // Linear interpolation between points 25 mm apart on a 70 m circle: under 2 µm off.
      expect(Math.hypot(trace.x(k) - p.xM, trace.y(k) - p.yM)).toBeLessThan(1e-5);
      expect(trace.speed(k)).toBe(v);
    }
  });

  it('grows past its first allocation and keeps every sample', () => {
    const t = new PoseTrace(16);
    for (let k = 0; k < 1000; k++) t.push(k, -k, 0.5, 2);
    expect(t.length).toBe(1000);
    expect(t.x(999)).toBe(999);
    expect(t.y(500)).toBe(-500);
  });
});

describe('ghost', () => {
  const v = 30;
  const { trace, lapS } = tracedLap(v, 0.001, 0.0007);
  const ghost = ghostFromTrace(trace, 'corvette', lapS, [lapS / 3, lapS / 3, lapS / 3]);

  it('is at the lap’s pose at any lap time, interpolated between samples', () => {
    const pose = { xM: 0, yM: 0, headingRad: 0 };
    for (const t of [0, 0.005, 1.2345, lapS / 2, lapS - 0.003]) {
      expect(ghostPoseAt(ghost, t, pose)).toBe(true);
      centrePointAt(v * t, p);
      // Chord of a 0.3 m arc on a 70 m circle: its middle is 0.16 mm inside.
      expect(Math.hypot(pose.xM - p.xM, pose.yM - p.yM)).toBeLessThan(2e-4);
    }
    expect(ghostPoseAt(ghost, lapS + 0.1, pose)).toBe(false);
    expect(ghostPoseAt(ghost, -0.1, pose)).toBe(false);
  });

  it('gives a delta of 0 at the ghost’s own pace and −0.1·t at 1.1 times its speed', () => {
    const m = new GhostMatcher();
    for (let t = 0; t < lapS; t += 0.25) {
      centrePointAt(v * t, p);
      expect(Math.abs(t - m.timeAt(ghost, p.xM, p.yM))).toBeLessThan(1e-3);
    }
    m.restart();
    for (let t = 0; t < lapS / 1.1; t += 0.25) {
      centrePointAt(1.1 * v * t, p);
      // The ghost reached this point at 1.1·t: the car is 0.1·t ahead.
      expect(t - m.timeAt(ghost, p.xM, p.yM)).toBeCloseTo(-0.1 * t, 2);
    }
  });

  it('does not jump across the circuit: the match moves forward from the last one', () => {
    const m = new GhostMatcher();
    // The car 3 m inside the line at s = 100, queried twice: the same match.
    centrePointAt(100, p);
    const a = m.timeAt(ghost, p.xM - 3 * p.ty, p.yM + 3 * p.tx);
    const b = m.timeAt(ghost, p.xM - 3 * p.ty, p.yM + 3 * p.tx);
    expect(a).toBeCloseTo(100 / v, 3);
    expect(b).toBe(a);
  });

  it('finds a lost match anywhere on the path (a ghost loaded mid-lap)', () => {
    const m = new GhostMatcher();
    m.lose();
    // The north straight, half a lap in, 2 m off the line; then on from there.
    centrePointAt(L / 2, p);
    expect(m.timeAt(ghost, p.xM, p.yM - 2)).toBeCloseTo(L / 2 / v, 3);
    centrePointAt(L / 2 + 30, p);
    expect(m.timeAt(ghost, p.xM, p.yM)).toBeCloseTo((L / 2 + 30) / v, 3);
    // From the lap's start instead, the search stays near the start: it does not jump there.
    m.restart();
    centrePointAt(L / 2, p);
    expect(m.timeAt(ghost, p.xM, p.yM)).toBeLessThan(L / 4 / v);
  });

  it('goes through its file and back (to the file’s precision)', () => {
    const back = parseGhostJson(ghostToJson(ghost));
    expect(back.error).toBeUndefined();
    const g = back.ghost!;
    expect(g.presetId).toBe('corvette');
    expect(g.lapTimeS).toBeCloseTo(lapS, 4);
    expect(g.xM.length).toBe(sampleCount(g.lapTimeS, TRACE_DT_S));
    for (let k = 0; k < g.xM.length; k += 101) {
      expect(Math.abs(g.xM[k]! - ghost.xM[k]!)).toBeLessThanOrEqual(5e-4);
      expect(Math.abs(g.headingRad[k]! - ghost.headingRad[k]!)).toBeLessThanOrEqual(5e-5);
    }
    expect(g.sectorsS[1]).toBeCloseTo(lapS / 3, 4);
  });

  const file = (): Record<string, unknown> => ghostToObject(ghost);
  it.each<[string, (o: Record<string, unknown>) => unknown, string]>([
    ['not an object', () => [1, 2], 'the file is an array of 2; a ghost file is a JSON object'],
    ['another format', (o) => ({ ...o, format: 'x' }), '"format" is "x"'],
    ['a later version', (o) => ({ ...o, version: 2 }), '"version" is 2; this page reads version 1'],
    ['an unknown preset', (o) => ({ ...o, preset: 'tank' }), '"preset" is "tank"'],
    [
      'a negative lap time',
      (o) => ({ ...o, lapTimeS: -3 }),
      '"lapTimeS" is -3; it must be a time in (0, 600] s',
    ],
    [
      'another sample interval',
      (o) => ({ ...o, sampleDtS: 0.02 }),
      '"sampleDtS" is 0.02; it must be 0.01',
    ],
    ['a missing sector', (o) => ({ ...o, sectorsS: [1, 2] }), '"sectorsS" is an array of 2'],
    ['too few samples', (o) => ({ ...o, x: (o.x as number[]).slice(1) }), '"x" has'],
    [
      'a non-number sample',
      (o) => ({ ...o, heading: (o.heading as unknown[]).map((h, k) => (k === 7 ? 'north' : h)) }),
      '"heading[7]" is "north"; it must be a number',
    ],
  ])('refuses %s, naming the field', (_name, edit, message) => {
    const r = parseGhost(edit(file()));
    expect(r.ghost).toBeUndefined();
    expect(r.error).toContain(message);
  });

  it('refuses text that is not JSON', () => {
    expect(parseGhostJson('{"format":').error).toMatch(/^the file is not JSON/);
  });

  it('is stored, read back, and a damaged stored value is ignored with the reason', () => {
    const map = new Map<string, string>();
    const storage = {
      getItem: (k: string) => map.get(k) ?? null,
      setItem: (k: string, v: string) => void map.set(k, v),
      removeItem: (k: string) => void map.delete(k),
    };
    expect(loadGhost(storage)).toBeNull();
    expect(saveGhost(storage, ghost)).toBe(true);
    const r = loadGhost(storage)!;
    expect((r.ghost as Ghost).lapTimeS).toBeCloseTo(lapS, 4);
    map.set(GHOST_STORAGE_KEY, JSON.stringify({ ...file(), lapTimeS: 'fast' }));
    expect(loadGhost(storage)!.error).toBe(
      'The stored best lap was ignored: "lapTimeS" is "fast"; it must be a time in (0, 600] s.',
    );
    expect(saveGhost(storage, null)).toBe(true);
    expect(map.has(GHOST_STORAGE_KEY)).toBe(false);
  });
});
