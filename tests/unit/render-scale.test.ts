import { describe, expect, it } from 'vitest';

import {
  AdaptiveRenderScale,
  LONG_FRAMES_DOWN,
  LONG_WINDOW,
  LONG_WINDOW_DOWN,
  LOW_FPS,
  QUALITY_LEVELS,
  RAISE_FRAMES,
  WINDOW,
} from '../../src/render/render-scale';

const RENDER_SCALES = QUALITY_LEVELS.map((l) => l.scale);

/** Feeds `n` frames of `ms` each; returns the scales seen after each. */
function feed(r: AdaptiveRenderScale, n: number, ms: number): number[] {
  const out: number[] = [];
  for (let i = 0; i < n; i++) {
    r.frame(ms);
    out.push(r.scale);
  }
  return out;
}

describe('AdaptiveRenderScale (dynamic resolution of the view)', () => {
  it('stays at full resolution while the frames keep the display rate', () => {
    const r = new AdaptiveRenderScale();
    expect(new Set(feed(r, 5000, 1000 / 60))).toEqual(new Set([1]));
    expect(r.changes).toBe(0);
  });

  it('steps down one level per window of slow frames, to the lowest level and no further', () => {
    const r = new AdaptiveRenderScale();
    const slow = 1000 / (LOW_FPS - 10);
    // Each level: a hold of WINDOW frames after a change, then a window to judge.
    const seen = feed(r, 2 * WINDOW * (RENDER_SCALES.length + 2), slow);
    expect(seen[WINDOW - 2]).toBe(1);
    expect(seen[WINDOW - 1]).toBe(RENDER_SCALES[1]);
    expect(r.scale).toBe(RENDER_SCALES[RENDER_SCALES.length - 1]);
    expect(r.changes).toBe(QUALITY_LEVELS.length - 1);
    // Monotone: never up while slow.
    for (let i = 1; i < seen.length; i++) expect(seen[i]).toBeLessThanOrEqual(seen[i - 1]!);
  });

  it('slows the charts only once the view is at its lowest resolution', () => {
    const r = new AdaptiveRenderScale();
    const lowest = Math.min(...RENDER_SCALES);
    const pairs: [number, number][] = [];
    for (let i = 0; i < 2 * WINDOW * (QUALITY_LEVELS.length + 2); i++) {
      r.frame(40);
      pairs.push([r.scale, r.chartRate]);
    }
    for (const [scale, rate] of pairs) if (rate < 1) expect(scale).toBe(lowest);
    expect(r.chartRate).toBe(0.25);
    // And speeds them up first on the way back.
    const q = new AdaptiveRenderScale();
    feed(q, 2 * WINDOW * (QUALITY_LEVELS.length + 2), 40);
    for (let i = 0; i < 20 * RAISE_FRAMES && q.chartRate < 1; i++) q.frame(1000 / 60);
    expect(q.chartRate).toBe(1);
    expect(q.scale).toBe(lowest);
  });

  it('steps down for long frames even at a good mean rate (every tenth frame dropped)', () => {
    const r = new AdaptiveRenderScale();
    // 27 frames of 16 ms and LONG_FRAMES_DOWN of 30 ms: a mean of 57 fps.
    for (let i = 0; i < WINDOW; i++) r.frame(i % 10 === 5 ? 30 : 16);
    expect(LONG_FRAMES_DOWN).toBeLessThanOrEqual(WINDOW / 10);
    expect(r.scale).toBe(RENDER_SCALES[1]);
    // One long frame in a LONG_WINDOW is jitter, not a drop.
    const q = new AdaptiveRenderScale();
    for (let i = 0; i < 10 * LONG_WINDOW; i++) q.frame(i % LONG_WINDOW === 7 ? 30 : 16);
    expect(q.scale).toBe(1);
  });

  it('steps down for LONG_WINDOW_DOWN long frames in a LONG_WINDOW (a stutter every second or two)', () => {
    const r = new AdaptiveRenderScale();
    // Two dropped frames 100 frames apart, in different short windows.
    for (let i = 0; i < LONG_WINDOW; i++) r.frame(i === 5 || i === 105 ? 30 : 16);
    expect(LONG_WINDOW_DOWN).toBe(2);
    expect(r.scale).toBe(RENDER_SCALES[1]);
  });

  it('does not step down for a window just above the threshold rate', () => {
    const r = new AdaptiveRenderScale();
    feed(r, 10 * WINDOW, 1000 / (LOW_FPS + 1));
    expect(r.scale).toBe(1);
  });

  it('steps up again after RAISE_FRAMES fast frames in a row', () => {
    const r = new AdaptiveRenderScale();
    feed(r, 2 * WINDOW, 40); // a window to judge, then the hold after the change
    expect(r.scale).toBe(RENDER_SCALES[1]);
    const seen = feed(r, RAISE_FRAMES, 1000 / 60);
    expect(seen[RAISE_FRAMES - 2]).toBe(RENDER_SCALES[1]);
    expect(seen[RAISE_FRAMES - 1]).toBe(1);
  });

  it("steps up through a browser's jitter: 60 Hz on average, the odd long frame", () => {
    const r = new AdaptiveRenderScale();
    feed(r, 2 * WINDOW, 40);
    expect(r.scale).toBe(RENDER_SCALES[1]);
    for (let i = 0; i < RAISE_FRAMES; i++) r.frame(i === 90 ? 30 : i % 2 ? 19.4 : 13.9);
    expect(r.scale).toBe(1);
    // Not when the stretch holds two long frames.
    const q = new AdaptiveRenderScale();
    feed(q, 2 * WINDOW, 40);
    for (let i = 0; i < RAISE_FRAMES; i++) q.frame(i % 60 === 0 ? 30 : 16);
    expect(q.scale).toBeLessThanOrEqual(RENDER_SCALES[1]!);
  });

  it('a drop soon after a raise doubles the wait before the next raise (no flicker)', () => {
    const r = new AdaptiveRenderScale();
    feed(r, 2 * WINDOW, 40); // down to level 1
    feed(r, WINDOW + RAISE_FRAMES, 1000 / 60); // up to level 0
    expect(r.scale).toBe(1);
    feed(r, 2 * WINDOW, 40); // relapse: down again
    expect(r.scale).toBe(RENDER_SCALES[1]);
    feed(r, WINDOW + RAISE_FRAMES + 5, 1000 / 60);
    expect(r.scale).toBe(RENDER_SCALES[1]);
    feed(r, RAISE_FRAMES, 1000 / 60);
    expect(r.scale).toBe(1);
  });

  it('ignores gaps (a hidden tab, a pause: NaN or over a second) and can be switched off', () => {
    const r = new AdaptiveRenderScale();
    for (let i = 0; i < 20 * WINDOW; i++) r.frame(i % 10 === 0 ? Number.NaN : 1000 / 60);
    for (let i = 0; i < 20 * WINDOW; i++) r.frame(i % 10 === 0 ? 5000 : 1000 / 60);
    expect(r.scale).toBe(1);
    const off = new AdaptiveRenderScale();
    off.enabled = false;
    feed(off, 10 * WINDOW, 100);
    expect(off.scale).toBe(1);
    expect(off.changes).toBe(0);
  });
});
