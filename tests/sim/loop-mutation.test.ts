/**
 * The fixed-step loop's edges and the frame statistics (packages/car-physics-engine/src/sim/
 * loop.ts; issue 26, mutation testing). Steps of 1/8 s and frame times that are exact
 * doubles make the tolerance DUE_EPS_S (1e-9 s) testable at its boundary: every expectation
 * is counted by hand from the documented rules (a step is due when the owed time reaches
 * dt − 1e-9; a backlog beyond the cap keeps only the fraction of a step; the statistics' ring
 * and nearest-rank percentiles).
 */
import { describe, expect, it } from 'vitest';
import {
  FixedStepLoop,
  FrameStats,
  percentile,
} from '../../packages/car-physics-engine/src/sim/loop';

const EPS = 1e-9;
const DT = 0.125;

/** A loop of 1/8 s steps whose clock is set at 0 ms, and a step counter. */
function loopAt(options: { maxStepsPerFrame?: number; maxFrameS?: number } = {}) {
  const loop = new FixedStepLoop({ dtS: DT, maxFrameS: 10, maxStepsPerFrame: 100, ...options });
  let steps = 0;
  const step = () => {
    steps++;
  };
  loop.frame(0, step);
  return { loop, step, steps: () => steps };
}

describe('FixedStepLoop at the tolerance', () => {
  it('a step is due once dt − 1e-9 is owed, not before', () => {
    expect(((DT - EPS) * 1000) / 1000).toBe(DT - EPS);
    const a = loopAt();
    expect(a.loop.frame((DT - EPS) * 1000, a.step)).toBe(1);
    const b = loopAt();
    expect(b.loop.frame((DT - 2 * EPS) * 1000, b.step)).toBe(0);
  });

  it('a step taken a little early leaves no debt: the next one is due on time', () => {
    // dt − 0.5e-9 owed: one step, owed −0.5e-9 kept as 0; then dt − 0.9e-9 more is due.
    const a = loopAt();
    expect(a.loop.frame((DT - 0.5 * EPS) * 1000, a.step)).toBe(1);
    expect(a.loop.alpha).toBe(0);
    expect(a.loop.frame((2 * DT - 1.4 * EPS) * 1000, a.step)).toBe(1);
  });

  it('a backlog of exactly dt − 1e-9 past the cap is dropped whole', () => {
    // Two steps owed less 1e-9, one allowed: the rest (dt − 1e-9) counts as a whole step.
    const a = loopAt({ maxStepsPerFrame: 1 });
    expect(((2 * DT - EPS) * 1000) / 1000 - DT).toBe(DT - EPS);
    expect(a.loop.frame((2 * DT - EPS) * 1000, a.step)).toBe(1);
    expect(a.loop.bailouts).toBe(1);
    expect(a.loop.alpha).toBe(0);
    expect(a.loop.droppedS).toBe(DT - EPS);
  });

  it('a backlog past the cap keeps the fraction of a step and drops the whole steps', () => {
    // 5.5 steps owed, 2 allowed: 3 whole steps dropped, half a step kept.
    const a = loopAt({ maxStepsPerFrame: 2 });
    expect(a.loop.frame(5.5 * DT * 1000, a.step)).toBe(2);
    expect(a.loop.bailouts).toBe(1);
    expect(a.loop.droppedS).toBe(3 * DT);
    expect(a.loop.alpha).toBe(0.5);
    // Exactly one step owed past the cap: dropped, nothing kept.
    const b = loopAt({ maxStepsPerFrame: 2 });
    expect(b.loop.frame(3 * DT * 1000, b.step)).toBe(2);
    expect(b.loop.bailouts).toBe(1);
    expect(b.loop.droppedS).toBe(DT);
    expect(b.loop.alpha).toBe(0);
  });

  it('a frame of exactly maxFrameS is not clamped', () => {
    const a = loopAt({ maxFrameS: 0.5 });
    expect(a.loop.frame(500, a.step)).toBe(4);
    expect(a.loop.clampedFrames).toBe(0);
    expect(a.loop.droppedS).toBe(0);
    expect(a.loop.frame(500 + 625, a.step)).toBe(4);
    expect(a.loop.clampedFrames).toBe(1);
    expect(a.loop.droppedS).toBe(0.125);
  });

  it('a clock that goes back keeps the time already owed', () => {
    const a = loopAt();
    expect(a.loop.frame(0.5 * DT * 1000, a.step)).toBe(0);
    expect(a.loop.alpha).toBe(0.5);
    expect(a.loop.frame(-1000, a.step)).toBe(0);
    expect(a.loop.alpha).toBe(0.5);
    // From −1000 ms on: half a step more makes one due.
    expect(a.loop.frame(-1000 + 0.5 * DT * 1000, a.step)).toBe(1);
  });
});

describe('FixedStepLoop: options, counters and clear', () => {
  it('accepts maxFrameS equal to dtS and a cap of one step', () => {
    const loop = new FixedStepLoop({ dtS: 0.01, maxFrameS: 0.01, maxStepsPerFrame: 1 });
    expect(loop.options.maxFrameS).toBe(0.01);
    expect(loop.options.maxStepsPerFrame).toBe(1);
  });

  it('counts frames, steps in total and steps of the last frame', () => {
    const a = loopAt();
    a.loop.frame(250, a.step);
    a.loop.frame(625, a.step);
    expect(a.loop.frames).toBe(3);
    expect(a.loop.stepsLastFrame).toBe(3);
    expect(a.loop.totalSteps).toBe(5);
    // A single step of 1/60 s at 1/8 s steps rounds to one step.
    expect(a.loop.stepFrame(a.step)).toBe(1);
    expect(a.loop.totalSteps).toBe(6);
    expect(a.steps()).toBe(6);
  });

  it('clear drops the owed time and the interpolation', () => {
    const a = loopAt();
    a.loop.frame(0.75 * DT * 1000, a.step);
    expect(a.loop.alpha).toBe(0.75);
    a.loop.clear();
    expect(a.loop.alpha).toBe(0);
    // Without the 0.75 step owed, half a step more is not enough.
    expect(a.loop.frame(1.25 * DT * 1000, a.step)).toBe(0);
    expect(a.loop.alpha).toBe(0.5);
  });
});

describe('percentile', () => {
  it('takes the nearest rank, clamped to the first and the last', () => {
    const xs = () => Float64Array.from([50, 10, 40, 20, 30, 99]);
    // q = 0: rank −1, the smallest.
    expect(percentile(xs(), 5, 0)).toBe(10);
    expect(percentile(xs(), 5, 0.2)).toBe(10);
    expect(percentile(xs(), 5, 0.21)).toBe(20);
    expect(percentile(xs(), 5, 1)).toBe(50);
    // q past 1 (ranks n and beyond): the largest of the n, never the sixth number.
    expect(percentile(xs(), 5, 1.2)).toBe(50);
    expect(percentile(xs(), 5, 3)).toBe(50);
  });
});

describe('FrameStats', () => {
  it('sums the work and reads each of the last intervals', () => {
    const st = new FrameStats(16);
    const times = [0, 10, 30, 60, 100];
    times.forEach((t, i) => st.record(t, i + 0.5));
    expect(st.totalWorkMs).toBe(0.5 + 1.5 + 2.5 + 3.5 + 4.5);
    expect([0, 1, 2, 3].map((k) => st.intervalAgo(k))).toEqual([40, 30, 20, 10]);
    expect(st.intervalAgo(4)).toBeNaN();
    expect([0, 1, 4].map((k) => st.workAgo(k))).toEqual([4.5, 3.5, 0.5]);
  });

  it('fps counts the newest intervals until they fill the window', () => {
    const st = new FrameStats(16);
    // Intervals, oldest first: 40, 40, 40, 10, 10.
    for (const t of [0, 40, 80, 120, 130, 140]) st.record(t, 1);
    // 20 ms window: the two 10 ms intervals fill it exactly: 2 frames in 20 ms.
    expect(st.fps(20)).toBe(100);
    // 25 ms: 10 + 10 + 40, 3 frames in 60 ms.
    expect(st.fps(25)).toBe(50);
    // Everything: 5 frames in 140 ms, stopping at the first frame's NaN interval.
    expect(st.fps(1e6)).toBe(5000 / 140);
  });

  it('fps stops at the ring’s oldest frame and at a resync', () => {
    // Capacity 4: of the intervals 10, 20, 30, 40, 50 it keeps the last four.
    const st = new FrameStats(4);
    for (const t of [0, 10, 30, 60, 100, 150]) st.record(t, 1);
    expect(st.fps(1e6)).toBe(4000 / 140);
    const r = new FrameStats(16);
    r.record(0, 1);
    r.record(25, 1);
    r.resync();
    r.record(1000, 1);
    r.record(1010, 1);
    r.record(1020, 1);
    expect(r.fps(1e6)).toBe(2000 / 20);
  });

  it('workPercentile over the last n frames, or all there are', () => {
    const st = new FrameStats(8);
    for (const [i, w] of [3, 9, 1, 7].entries()) st.record(i * 10, w);
    expect(st.workPercentile(1)).toBe(9);
    expect(st.workPercentile(0.5)).toBe(3);
    // The last two frames: 1 and 7.
    expect(st.workPercentile(1, 2)).toBe(7);
    expect(st.workPercentile(0, 2)).toBe(1);
    // More than recorded: the four there are.
    expect(st.workPercentile(1, 100)).toBe(9);
  });
});
