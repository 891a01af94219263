import { describe, expect, it } from 'vitest';

import {
  AdaptiveRenderScale,
  CHEAP_LONG_WINDOW,
  DOWN_HOLD,
  FAR_TOO_BUSY_SHARE,
  LONG_WINDOW,
  LOW_FPS,
  QUALITY_LEVELS,
  RAISE_FRAMES,
  RELAPSE_FRAMES,
  UP_HOLD,
  VIEW_RAISE_BUSY_MS,
  VIEW_RAISE_BUSY_SHARE,
  WINDOW,
} from '../../src/render/render-scale';

const RENDER_SCALES = QUALITY_LEVELS.map((l) => l.scale);
const FAST = 1000 / 60;

/** The controller's level, from what it shows (its scale and chart rate). */
function levelOf(r: AdaptiveRenderScale): number {
  return QUALITY_LEVELS.findIndex((l) => l.scale === r.scale && l.chartRate === r.chartRate);
}

/** A controller one level down: past the start's hold and a few fast frames, two long frames. */
function atLevel1(): AdaptiveRenderScale {
  const r = new AdaptiveRenderScale();
  feed(r, WINDOW + 10, FAST);
  r.frame(30);
  r.frame(30);
  expect(levelOf(r)).toBe(1);
  return r;
}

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
    // Slow but no frame over 25 ms: only the windows' mean rate steps down.
    const slow = 1000 / (LOW_FPS - 10);
    const levels: number[] = [];
    for (let i = 0; i < 2 * WINDOW * (QUALITY_LEVELS.length + 2); i++) {
      r.frame(slow);
      levels.push(levelOf(r));
    }
    // The start's hold (WINDOW frames), then a window to judge.
    expect(levels[2 * WINDOW - 2]).toBe(0);
    expect(levels[2 * WINDOW - 1]).toBe(1);
    // After a step down: DOWN_HOLD frames, then the next window.
    expect(levels[2 * WINDOW - 1 + DOWN_HOLD + WINDOW - 1]).toBe(1);
    expect(levels[2 * WINDOW - 1 + DOWN_HOLD + WINDOW]).toBe(2);
    expect(levelOf(r)).toBe(QUALITY_LEVELS.length - 1);
    expect(r.changes).toBe(QUALITY_LEVELS.length - 1);
    // Monotone: never up while slow.
    for (let i = 1; i < levels.length; i++)
      expect(levels[i]).toBeGreaterThanOrEqual(levels[i - 1]!);
  });

  it('steps two levels at a time when far too slow: the lowest level in half a second at 25 fps', () => {
    const r = new AdaptiveRenderScale();
    // The start's hold, then two long frames: two levels; its hold, two more: two more.
    const frames = WINDOW + 2 + DOWN_HOLD + 2;
    feed(r, frames - 1, 40);
    expect(levelOf(r)).toBe(2);
    r.frame(40);
    expect(levelOf(r)).toBe(QUALITY_LEVELS.length - 1);
    expect(r.changes).toBe(Math.ceil((QUALITY_LEVELS.length - 1) / 2));
    expect((frames - WINDOW) * 40).toBeLessThanOrEqual(500);
    // At 42 fps (slow, but not far too slow, and no frame over 25 ms): one level per window.
    const q = new AdaptiveRenderScale();
    feed(q, 2 * WINDOW, 1000 / 42);
    expect(levelOf(q)).toBe(1);
    // Two dropped frames at 60 fps otherwise: one level.
    const j = new AdaptiveRenderScale();
    feed(j, WINDOW + 50, FAST);
    j.frame(30);
    j.frame(30);
    expect(levelOf(j)).toBe(1);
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
    for (let i = 0; i < 20 * RAISE_FRAMES && q.chartRate < 1; i++) q.frame(FAST);
    expect(q.chartRate).toBe(1);
    expect(q.scale).toBe(lowest);
  });

  it('steps down at once for a long frame within LONG_WINDOW frames of the last; a lone one is jitter', () => {
    const r = new AdaptiveRenderScale();
    feed(r, WINDOW + 5, FAST);
    r.frame(30);
    feed(r, LONG_WINDOW - 20, FAST);
    expect(levelOf(r)).toBe(0);
    r.frame(30);
    expect(levelOf(r)).toBe(1);
    // One long frame every LONG_WINDOW frames: a 60 fps page with the odd dropped frame.
    const q = new AdaptiveRenderScale();
    feed(q, WINDOW, FAST);
    for (let i = 0; i < 10 * LONG_WINDOW; i++) q.frame(i % LONG_WINDOW === 7 ? 30 : 16);
    expect(levelOf(q)).toBe(0);
  });

  it('where a step only slows the charts, takes it for long frames up to CHEAP_LONG_WINDOW apart', () => {
    const gapFrames = Math.round((LONG_WINDOW + CHEAP_LONG_WINDOW) / 2);
    // At full resolution, two long frames that far apart are jitter: the next step resizes.
    const r = new AdaptiveRenderScale();
    feed(r, WINDOW + 5, FAST);
    r.frame(30);
    feed(r, gapFrames, FAST);
    r.frame(30);
    expect(levelOf(r)).toBe(0);
    // At the lowest resolution, where the next step halves the charts' rate, they step down.
    const q = new AdaptiveRenderScale();
    feed(q, WINDOW, FAST);
    for (let i = 0; i < 4; i++) q.frame(40); // two levels at a time: to the lowest resolution
    const first = QUALITY_LEVELS.findIndex((l) => l.chartRate < 1) - 1;
    expect(levelOf(q)).toBe(first);
    feed(q, DOWN_HOLD + 60, FAST);
    q.frame(30);
    feed(q, gapFrames, FAST);
    q.frame(30);
    expect(levelOf(q)).toBe(first + 1);
    expect(q.scale).toBe(QUALITY_LEVELS[first]!.scale);
  });

  it('does not step down for a window just above the threshold rate', () => {
    const r = new AdaptiveRenderScale();
    feed(r, 10 * WINDOW, 1000 / (LOW_FPS + 1));
    expect(r.scale).toBe(1);
  });

  it('steps up again after RAISE_FRAMES fast frames in a row', () => {
    const r = atLevel1();
    const seen = feed(r, DOWN_HOLD + RAISE_FRAMES, FAST);
    expect(seen[DOWN_HOLD + RAISE_FRAMES - 2]).toBe(RENDER_SCALES[1]);
    expect(seen[DOWN_HOLD + RAISE_FRAMES - 1]).toBe(1);
  });

  it("steps up through a browser's jitter (60 Hz on average), not past a dropped frame", () => {
    const r = atLevel1();
    feed(r, DOWN_HOLD, FAST);
    for (let i = 0; i < RAISE_FRAMES; i++) r.frame(i % 2 ? 19.4 : 13.9);
    expect(levelOf(r)).toBe(0);
    // Not when the stretch holds one long frame (a lone one: no step down either).
    const q = atLevel1();
    feed(q, DOWN_HOLD, FAST);
    for (let i = 0; i < RAISE_FRAMES; i++) q.frame(i === 160 ? 30 : 16);
    expect(levelOf(q)).toBe(1);
    // The next stretch without one does.
    feed(q, RAISE_FRAMES, 16);
    expect(levelOf(q)).toBe(0);
  });

  it('grows the view only with room in the frames: at most a tenth of them busier than half a frame', () => {
    const busy = VIEW_RAISE_BUSY_MS + 1;
    const idle = VIEW_RAISE_BUSY_MS - 1;
    // Every frame at 60 Hz, but the main thread busy past the limit: no try at twice the pixels.
    const r = atLevel1();
    feed(r, DOWN_HOLD, FAST);
    for (let i = 0; i < 4 * RAISE_FRAMES; i++) r.frame(FAST, busy);
    expect(levelOf(r)).toBe(1);
    expect(r.changes).toBe(1);
    // With the share of busy frames just within the limit, it does; just past it, not.
    const every = Math.ceil(1 / VIEW_RAISE_BUSY_SHARE);
    const q = atLevel1();
    feed(q, DOWN_HOLD, FAST);
    for (let i = 0; i < RAISE_FRAMES; i++) q.frame(FAST, i % every === 0 ? busy : idle);
    expect(levelOf(q)).toBe(0);
    const over = atLevel1();
    feed(over, DOWN_HOLD, FAST);
    for (let i = 0; i < RAISE_FRAMES; i++) over.frame(FAST, i % every < 2 ? busy : idle);
    expect(levelOf(over)).toBe(1);
    // Frames not measured (NaN) do not count: without a measure the rule is the frame rate's.
    const unknown = atLevel1();
    feed(unknown, DOWN_HOLD, FAST);
    for (let i = 0; i < RAISE_FRAMES; i++) unknown.frame(FAST, i % 2 ? Number.NaN : idle);
    expect(levelOf(unknown)).toBe(0);
    // A step that only speeds the charts up keeps the view's size: busy frames do not hold it.
    const c = new AdaptiveRenderScale();
    feed(c, 2 * WINDOW * (QUALITY_LEVELS.length + 2), 40);
    expect(c.chartRate).toBeLessThan(1);
    const lowest = c.scale;
    for (let i = 0; i < 20 * RAISE_FRAMES && c.chartRate < 1; i++) c.frame(FAST, busy);
    expect(c.chartRate).toBe(1);
    for (let i = 0; i < 4 * RAISE_FRAMES; i++) c.frame(FAST, busy);
    expect(c.scale).toBe(lowest);
  });

  it('steps two levels at once when most recent frames were far too busy', () => {
    const busy = VIEW_RAISE_BUSY_MS + 1;
    const idle = VIEW_RAISE_BUSY_MS - 1;
    /**
     * The level after a stutter (two long frames) that follows `busyMs`, frame by frame (not
     * a multiple of WINDOW frames: the stutter alone in a window would be far too slow).
     */
    const after = (busyMs: number[]): number => {
      const r = new AdaptiveRenderScale();
      feed(r, WINDOW, FAST);
      for (const b of busyMs) r.frame(FAST, b);
      r.frame(30);
      r.frame(30);
      return levelOf(r);
    };
    const of = (n: number, ms: number): number[] => new Array<number>(n).fill(ms);
    expect(after(of(100, busy))).toBe(2);
    expect(after(of(100, idle))).toBe(1);
    expect(after(of(100, Number.NaN))).toBe(1); // not measured: the frame rate's rule
    // Recent frames weigh: a CPU that just became slow shows within a window of frames ...
    expect(after([...of(250, idle), ...of(WINDOW, busy)])).toBe(2);
    // ... and one that just became fast.
    expect(after([...of(250, busy), ...of(WINDOW, idle)])).toBe(1);
    // Below the share (a third of the frames busy), one level.
    const third = Array.from({ length: 110 }, (_, i) => (i % 3 === 0 ? busy : idle));
    expect(FAR_TOO_BUSY_SHARE).toBeGreaterThan(1 / 3 + 0.05);
    expect(after(third)).toBe(1);
    // Too few frames measured since the last change to judge: one level.
    expect(after([...of(100, Number.NaN), ...of(WINDOW - 3, busy)])).toBe(1);
  });

  it('a long frame soon after a raise steps down at once and doubles the wait before the next raise', () => {
    const r = atLevel1();
    feed(r, DOWN_HOLD + RAISE_FRAMES, FAST); // up to level 0
    expect(levelOf(r)).toBe(0);
    feed(r, UP_HOLD + 50, FAST);
    r.frame(30); // one dropped frame: the raise did not hold
    expect(levelOf(r)).toBe(1);
    feed(r, DOWN_HOLD + RAISE_FRAMES + 5, FAST);
    expect(levelOf(r)).toBe(1);
    feed(r, RAISE_FRAMES, FAST);
    expect(levelOf(r)).toBe(0);
    // Past RELAPSE_FRAMES a lone long frame is jitter again.
    feed(r, UP_HOLD + RELAPSE_FRAMES, FAST);
    r.frame(30);
    expect(levelOf(r)).toBe(0);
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
