/**
 * The ghost player case by case (src/sim/ghost-player.ts; issue 26, mutation testing):
 * ghostPoseAt at and past the lap's ends, between samples and across ±π, and GhostMatcher on
 * paths built by hand: a straight line of 1 m samples (the time at a point is its x / 100 by
 * construction), a hairpin that comes back 0.1 m beside itself (so which pass is found shows
 * how far the search looked), the window's back reach and its growth, a lost match, a
 * standing ghost (repeated samples) and the lap-time cap.
 */
import { describe, expect, it } from 'vitest';
import type { Ghost } from '../../src/sim/ghost-file';
import { GhostMatcher, ghostPoseAt } from '../../src/sim/ghost-player';

const DT = 0.01;
function ghostOf(pts: readonly (readonly [number, number, number?])[], lapTimeS?: number): Ghost {
  return {
    presetId: 'corvette',
    lapTimeS: lapTimeS ?? (pts.length - 1) * DT,
    sectorsS: [Number.NaN, Number.NaN, Number.NaN],
    sampleDtS: DT,
    xM: Float64Array.from(pts, (p) => p[0]),
    yM: Float64Array.from(pts, (p) => p[1]),
    headingRad: Float64Array.from(pts, (p) => p[2] ?? 0),
  };
}
/** Sample k at (k, 0): n samples. */
const line = (n: number, lapTimeS?: number) =>
  ghostOf(
    Array.from({ length: n }, (_, k) => [k, 0] as const),
    lapTimeS,
  );
/** Out along y = 0 for samples 0…300, back along y = 0.1 (sample k at x = 600 − k) to 600. */
const hairpin = ghostOf(
  Array.from({ length: 601 }, (_, k) => (k <= 300 ? ([k, 0] as const) : ([600 - k, 0.1] as const))),
);

describe('ghostPoseAt', () => {
  const g = ghostOf([
    [0, 0, 0],
    [2, 4, 3],
    [6, 8, -3],
  ]);
  const at = (lapS: number, gh: Ghost = g) => {
    const out = { xM: 99, yM: 99, headingRad: 99 };
    const ok = ghostPoseAt(gh, lapS, out);
    return { ok, out };
  };

  it('at a sample, between samples, and the heading the short way across ±π', () => {
    expect(at(0)).toEqual({ ok: true, out: { xM: 0, yM: 0, headingRad: 0 } });
    const q = at(0.0025);
    expect(q.ok).toBe(true);
    expect(q.out.xM).toBeCloseTo(0.5, 12);
    expect(q.out.yM).toBeCloseTo(1, 12);
    expect(q.out.headingRad).toBeCloseTo(0.75, 12);
    const r = at(0.015);
    expect(r.out.xM).toBeCloseTo(4, 12);
    expect(r.out.yM).toBeCloseTo(6, 12);
    // From 3 to −3 the short way is +(2π − 6).
    expect(r.out.headingRad).toBeCloseTo(3 + (2 * Math.PI - 6) / 2, 12);
  });

  it('at the lap’s end and on the last sample: the last pose', () => {
    expect(at(0.02)).toEqual({ ok: true, out: { xM: 6, yM: 8, headingRad: -3 } });
    // A lap time past the last sample (a ghost cut short): the last pose to the end.
    const long = ghostOf(
      [
        [0, 0, 0],
        [2, 4, 3],
        [6, 8, -3],
      ],
      1,
    );
    expect(at(0.5, long)).toEqual({ ok: true, out: { xM: 6, yM: 8, headingRad: -3 } });
    expect(at(1, long)).toEqual({ ok: true, out: { xM: 6, yM: 8, headingRad: -3 } });
  });

  it('outside [0, lap time], at NaN, or without samples: false, and out untouched', () => {
    const untouched = { xM: 99, yM: 99, headingRad: 99 };
    for (const lapS of [-0.001, 0.020001, Number.NaN, Number.POSITIVE_INFINITY]) {
      expect(at(lapS)).toEqual({ ok: false, out: untouched });
    }
    expect(at(0, ghostOf([], 1))).toEqual({ ok: false, out: untouched });
  });
});

describe('GhostMatcher', () => {
  it('fewer than two samples: NaN', () => {
    const m = new GhostMatcher();
    expect(m.timeAt(ghostOf([[0, 0]]), 0, 0)).toBeNaN();
    expect(m.timeAt(ghostOf([]), 0, 0)).toBeNaN();
  });

  it('starts at the ghost’s start; restart and lose set the match', () => {
    const m = new GhostMatcher();
    expect(m.index).toBe(0);
    m.index = 40;
    m.restart();
    expect(m.index).toBe(0);
    m.lose();
    expect(m.index).toBe(-1);
  });

  it('projects on the segment: the time at x is x / 100, on either side of the sample', () => {
    const g = line(1000);
    const m = new GhostMatcher();
    expect(m.timeAt(g, 123.4, 0.5)).toBeCloseTo(1.234, 12);
    expect(m.index).toBe(123);
    expect(m.timeAt(g, 123.6, -0.5)).toBeCloseTo(1.236, 12);
    expect(m.index).toBe(124);
    expect(m.timeAt(g, 124, 3)).toBeCloseTo(1.24, 12);
  });

  it('the path’s ends: before the first sample 0, past the last the lap time', () => {
    const g = line(100);
    const m = new GhostMatcher();
    expect(m.timeAt(g, -5, 1)).toBe(0);
    expect(m.index).toBe(0);
    expect(m.timeAt(g, 150, 1)).toBeCloseTo(0.99, 12);
    expect(m.index).toBe(99);
    // The lap time caps the answer (a ghost whose samples run past it).
    expect(m.timeAt(line(100, 0.985), 99, 0)).toBe(0.985);
  });

  it('looks 50 samples back of the last match, no farther', () => {
    const g = line(1000);
    const m = new GhostMatcher();
    m.index = 100;
    expect(m.timeAt(g, 60.3, 0)).toBeCloseTo(0.603, 12);
    m.index = 100;
    // Sample 30 is out of reach: the nearest in reach is 50, projected back onto 49–50.
    expect(m.timeAt(g, 30, 0)).toBeCloseTo(0.49, 12);
    expect(m.index).toBe(50);
    // From past the end, the search starts at the last sample.
    m.index = 5000;
    expect(m.timeAt(g, 990.5, 0)).toBeCloseTo(9.905, 12);
  });

  it('grows the window while the nearest is in its last quarter, and only then', () => {
    const m = new GhostMatcher();
    // Far ahead on the line: the window grows 300 at a time until it reaches sample 700.
    expect(m.timeAt(line(1000), 700, 0.2)).toBeCloseTo(7, 12);
    // On the hairpin from the start: 200 is before the window's last quarter (225…299): the
    // nearer pass at sample 400 (0.04 m against 0.06 m) is not looked for.
    m.restart();
    expect(m.timeAt(hairpin, 200, 0.06)).toBeCloseTo(2, 12);
    m.restart();
    expect(m.timeAt(hairpin, 225, 0.06)).toBeCloseTo(2.25, 12);
    // 226 is in it: the window grows and finds the way back at sample 374.
    m.restart();
    expect(m.timeAt(hairpin, 226, 0.06)).toBeCloseTo(3.74, 12);
    // From sample 250 the window ends at 550: 299 is in its first quarter… of the next window,
    // and the pass back at 374 is inside it anyway.
    m.index = 250;
    expect(m.timeAt(hairpin, 226, 0.06)).toBeCloseTo(3.74, 12);
  });

  it('a lost match searches the whole path', () => {
    const m = new GhostMatcher();
    m.lose();
    expect(m.timeAt(hairpin, 200, 0.06)).toBeCloseTo(4, 12);
    expect(m.index).toBe(400);
    m.lose();
    expect(m.timeAt(line(1000), 3.2, 0)).toBeCloseTo(0.032, 12);
    m.lose();
    expect(m.timeAt(line(1000), -1, 0)).toBe(0);
  });

  it('two samples are enough for a time', () => {
    const m = new GhostMatcher();
    expect(m.timeAt(line(2), 0.25, 1)).toBeCloseTo(0.0025, 12);
  });

  it('a whole-path search keeps the first of equally near samples', () => {
    const g = ghostOf([
      [0, 0],
      [0, 0],
      [0, 0],
      [1, 0],
    ]);
    const m = new GhostMatcher();
    m.lose();
    expect(m.timeAt(g, 0, 1)).toBe(0);
    expect(m.index).toBe(0);
  });

  it('projects on the first segment from sample 1, and keeps the first of two equal feet', () => {
    const m = new GhostMatcher();
    expect(m.timeAt(line(100), 0.6, 0.5)).toBeCloseTo(0.006, 12);
    expect(m.index).toBe(1);
    // A V: (0, 0), (1, 1), (2, 0). From (1, 0.5) both legs' feet are √0.125 away: the first
    // leg's (u = 0.75 along it) is kept.
    const v = ghostOf([
      [0, 0],
      [1, 1],
      [2, 0],
    ]);
    m.restart();
    expect(m.timeAt(v, 1, 0.5)).toBeCloseTo(0.0075, 12);
  });

  it('the window ends at its last sample: one just past it is not seen', () => {
    // Samples 0…299 along y = 0; sample 300 jumps back to (10, 0.05).
    const pts = Array.from({ length: 301 }, (_, k) =>
      k < 300 ? ([k, 0] as const) : ([10, 0.05] as const),
    );
    const m = new GhostMatcher();
    expect(m.timeAt(ghostOf(pts), 10, 0.06)).toBeCloseTo(0.1, 12);
  });

  it('a nearest found on the window’s very last sample grows it', () => {
    // Samples 0…298 run away from the car (x = −k), then 299… on along x = k.
    const pts = Array.from({ length: 1000 }, (_, k) =>
      k < 299 ? ([-k, 0] as const) : ([k, 0] as const),
    );
    const m = new GhostMatcher();
    expect(m.timeAt(ghostOf(pts), 700, 0.5)).toBeCloseTo(7, 12);
  });

  it('grows 300 samples at a time, not to the end: a third pass past 600 is not looked for', () => {
    // The hairpin, then out again along y = 0.06 from sample 601 (x = k − 600).
    const pts = Array.from({ length: 901 }, (_, k) =>
      k <= 300
        ? ([k, 0] as const)
        : k <= 600
          ? ([600 - k, 0.1] as const)
          : ([k - 600, 0.06] as const),
    );
    const m = new GhostMatcher();
    expect(m.timeAt(ghostOf(pts), 226, 0.06)).toBeCloseTo(3.74, 12);
    m.lose();
    expect(m.timeAt(ghostOf(pts), 226, 0.06)).toBeCloseTo(8.26, 12);
  });

  it('a standing ghost (repeated samples): the time of the first of them; a moving part projected', () => {
    const g = ghostOf([
      [0, 0],
      [0, 0],
      [0, 0],
      [1, 0],
      [2, 0],
    ]);
    const m = new GhostMatcher();
    expect(m.timeAt(g, 0, 1)).toBe(0);
    // Nearest is sample 0 again (the first of the standing ones); both its segments have no
    // length, so it stays at 0 s.
    expect(m.timeAt(g, 0.25, 1)).toBe(0);
    m.lose();
    expect(m.timeAt(g, 1.5, -1)).toBeCloseTo(0.035, 12);
  });
});
