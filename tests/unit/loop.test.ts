import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  FixedStepLoop,
  FrameStats,
  defaultLoopOptions,
  percentile,
} from '../../packages/car-physics-engine/src/sim/loop';

/** A fake clock: frames at given intervals, counting the steps and the simulated time. */
function drive(loop: FixedStepLoop, intervalsMs: readonly number[], startMs = 1000) {
  let now = startMs;
  let steps = 0;
  let simS = 0;
  const perFrame: number[] = [];
  const alphas: number[] = [];
  const stepFn = (dt: number) => {
    steps++;
    simS += dt;
  };
  loop.frame(now, stepFn); // sets the clock
  for (const iv of intervalsMs) {
    now += iv;
    perFrame.push(loop.frame(now, stepFn));
    alphas.push(loop.alpha);
  }
  return { steps, simS, perFrame, alphas, nowMs: now };
}

describe('FixedStepLoop', () => {
  it('takes no step on the first frame: it only sets the clock', () => {
    const loop = new FixedStepLoop();
    let n = 0;
    expect(loop.frame(5000, () => n++)).toBe(0);
    expect(n).toBe(0);
  });

  it('steps at the fixed dt and keeps up with real time at 60 Hz', () => {
    const loop = new FixedStepLoop({ dtS: 0.001 });
    const r = drive(loop, Array(600).fill(1000 / 60));
    // 10 s of frames: 10 000 steps, give or take the one still in the accumulator.
    expect(r.steps).toBeGreaterThanOrEqual(9999);
    expect(r.steps).toBeLessThanOrEqual(10000);
    expect(r.simS).toBeCloseTo(r.steps * 0.001, 9);
    // 16.67 ms frames at 1 ms: 16 or 17 steps, nothing else.
    expect(new Set(r.perFrame)).toEqual(new Set([16, 17]));
    expect(loop.clampedFrames).toBe(0);
    expect(loop.bailouts).toBe(0);
  });

  it('clamps a long frame to maxFrameS, so a 2 s frame is not a 2 s jump', () => {
    const loop = new FixedStepLoop({ dtS: 0.001, maxFrameS: 0.1, maxStepsPerFrame: 1000 });
    const r = drive(loop, [16, 2000, 16]);
    expect(r.perFrame[1]).toBe(100);
    expect(loop.clampedFrames).toBe(1);
    expect(loop.droppedS).toBeCloseTo(1.9, 9);
    expect(loop.bailouts).toBe(0);
  });

  it('bails out of a backlog beyond maxStepsPerFrame instead of catching up', () => {
    const loop = new FixedStepLoop({ dtS: 0.001, maxFrameS: 0.25, maxStepsPerFrame: 50 });
    const r = drive(loop, [200, 16]);
    expect(r.perFrame[0]).toBe(50);
    expect(loop.bailouts).toBe(1);
    // The dropped backlog is not replayed on the next frame.
    expect(r.perFrame[1]).toBeLessThanOrEqual(17);
    expect(loop.droppedS).toBeCloseTo(0.15, 6);
  });

  it('does not spiral when every step costs more real time than it simulates', () => {
    // Each physics step takes 3 ms of real time for 1 ms of simulated time.
    const loop = new FixedStepLoop({ dtS: 0.001, maxFrameS: 0.1, maxStepsPerFrame: 20 });
    let now = 0;
    const costly = () => {
      now += 3;
    };
    loop.frame(now, costly);
    const perFrame: number[] = [];
    for (let i = 0; i < 50; i++) {
      now += 1; // the frame's own overhead
      perFrame.push(loop.frame(now, costly));
    }
    // Bounded work per frame, and the frames do not get longer and longer.
    expect(Math.max(...perFrame)).toBeLessThanOrEqual(20);
    expect(perFrame.slice(10).every((n) => n === 20)).toBe(true);
    expect(loop.bailouts).toBeGreaterThan(40);
    expect(loop.alpha).toBeGreaterThanOrEqual(0);
    expect(loop.alpha).toBeLessThan(1);
  });

  it('keeps alpha in [0, 1) and never takes more than the step cap, for any clock', () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.oneof(
            fc.double({ min: 0, max: 50, noNaN: true }),
            fc.double({ min: -100, max: 5000, noNaN: true }),
            fc.constantFrom(0, 1000 / 60, 1000 / 144, 1, 2000),
          ),
          { minLength: 1, maxLength: 200 },
        ),
        fc.constantFrom(0.0001, 0.001, 1 / 240, 1 / 60),
        (intervals, dtS) => {
          const o = defaultLoopOptions(dtS);
          const loop = new FixedStepLoop(o);
          const r = drive(loop, intervals);
          for (const a of r.alphas) {
            if (!(a >= 0 && a < 1)) return false;
          }
          return r.perFrame.every((n) => n >= 0 && n <= o.maxStepsPerFrame);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('alpha is the fraction of a step left over', () => {
    const loop = new FixedStepLoop({ dtS: 0.01 });
    drive(loop, [25]);
    expect(loop.stepsLastFrame).toBe(2);
    expect(loop.alpha).toBeCloseTo(0.5, 9);
  });

  it('treats a clock that goes backwards as no time', () => {
    const loop = new FixedStepLoop();
    const r = drive(loop, [-50, 10]);
    expect(r.perFrame[0]).toBe(0);
    expect(r.perFrame[1]).toBe(10);
  });

  it('takes no steps while paused and does not replay the paused time', () => {
    const loop = new FixedStepLoop({ dtS: 0.001 });
    let n = 0;
    const s = () => n++;
    loop.frame(0, s);
    loop.frame(16, s);
    const before = n;
    loop.setPaused(true);
    for (let t = 32; t < 5000; t += 16) loop.frame(t, s);
    expect(n).toBe(before);
    loop.setPaused(false);
    loop.frame(5008, s);
    // Only the time since the last (paused) frame counts.
    expect(n - before).toBeLessThanOrEqual(16);
  });

  it('single-steps one 60 Hz frame of simulated time, paused or not', () => {
    const loop = new FixedStepLoop({ dtS: 0.001 });
    loop.setPaused(true);
    let sim = 0;
    expect(loop.stepFrame((dt) => (sim += dt))).toBe(17);
    expect(sim).toBeCloseTo(0.017, 12);
    expect(loop.paused).toBe(true);
  });

  it('hands every step exactly options.dtS, in frames and single steps', () => {
    for (const dtS of [0.001, 1 / 240, 0.0005]) {
      const loop = new FixedStepLoop({ dtS });
      const seen = new Set<number>();
      const s = (dt: number) => seen.add(dt);
      for (let t = 0; t < 500; t += 16.7) loop.frame(t, s);
      loop.stepFrame(s);
      expect([...seen]).toEqual([dtS]);
    }
  });

  it('resync forgets the clock: a hidden tab costs no simulated time', () => {
    const loop = new FixedStepLoop();
    let n = 0;
    loop.frame(0, () => n++);
    loop.frame(16, () => n++);
    const before = n;
    loop.resync();
    expect(loop.frame(60_000, () => n++)).toBe(0);
    expect(n).toBe(before);
    expect(loop.clampedFrames).toBe(0);
  });

  it('rejects options that cannot work', () => {
    expect(() => new FixedStepLoop({ dtS: 0 })).toThrow(/dtS/);
    expect(() => new FixedStepLoop({ dtS: 0.01, maxFrameS: 0.001 })).toThrow(/maxFrameS/);
    expect(() => new FixedStepLoop({ maxStepsPerFrame: 0 })).toThrow(/maxStepsPerFrame/);
  });
});

describe('FrameStats', () => {
  it('computes fps from the intervals and percentiles of the work', () => {
    const st = new FrameStats(100);
    for (let i = 0; i < 100; i++) st.record(i * 20, i < 95 ? 1 : 10);
    expect(st.fps()).toBeCloseTo(50, 6);
    expect(st.workPercentile(0.5)).toBe(1);
    expect(st.workPercentile(0.95)).toBe(1);
    expect(st.workPercentile(0.96)).toBe(10);
    expect(st.workPercentile(1)).toBe(10);
    expect(st.workAgo(0)).toBe(10);
    expect(st.frames).toBe(100);
  });

  it('holds only its capacity (a ring) and skips the interval over a resync', () => {
    const st = new FrameStats(8);
    for (let i = 0; i < 20; i++) st.record(i * 10, i);
    expect(st.count).toBe(8);
    expect(st.workAgo(7)).toBe(12);
    st.resync();
    st.record(10_000, 1);
    expect(Number.isNaN(st.intervalAgo(0))).toBe(true);
    expect(st.fps()).toBe(0);
  });

  it('percentile uses the nearest rank', () => {
    const xs = Float64Array.from([5, 1, 4, 2, 3]);
    expect(percentile(xs, 5, 0.5)).toBe(3);
    expect(percentile(Float64Array.from([5, 1, 4, 2, 3]), 5, 0.95)).toBe(5);
    expect(Number.isNaN(percentile(xs, 0, 0.5))).toBe(true);
  });
});
