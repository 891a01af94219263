/**
 * The replay controller on a host of its own (src/sim/replay.ts; issue 26, mutation testing):
 * the host's "physics" is a counter that adds the throttle times the step to x, so every
 * expectation is counted by hand: the speeds and their check, the modes, the frame clock
 * (speed, clamp, backwards clock, the 1e-9 s tolerance, alpha, the end), a jump (target
 * clamped and rounded, the keyframe before the window, the listeners in order, the state at
 * the target), and "drive from here".
 */
import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  type CarState,
  type Controls,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';
import { DriveRecording } from '../../src/sim/drive-recording';
import { REPLAY_SPEEDS, Replay, type ReplayHost } from '../../src/sim/replay';

const cfg = compileConfig(presetParams('corvette'));
const START = { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 };

interface FakeHost extends ReplayHost {
  log: string[];
  steps: number[];
}

/** A host whose step adds throttle·dt to x and dt to the clock, and logs the listeners. */
function host(dtS: number): FakeHost {
  const state: CarState = createState(cfg);
  const controls: Controls = neutralControls();
  const recording = new DriveRecording();
  recording.start('corvette', {}, START, dtS);
  const log: string[] = [];
  const steps: number[] = [];
  return {
    state,
    controls,
    recording,
    log,
    steps,
    takeStep(dt: number) {
      state.xM += controls.throttle * dt;
      state.timeS += dt;
      steps.push(dt);
    },
    emitSeek(k: number) {
      log.push(`seek ${k}`);
    },
    afterJump() {
      log.push('jump');
    },
    seeked() {
      log.push(`seeked ${recording.stepCount}`);
    },
  };
}

/** Drives `n` live steps with throttle k/n at step k (x after step k: Σ i/n·dt). */
function driveLive(h: FakeHost, replay: Replay, n: number): number[] {
  const xs = [h.state.xM];
  replay.restart();
  for (let k = 0; k < n; k++) {
    h.controls.throttle = k / n;
    const dt = h.recording.nextStepS;
    h.recording.record(h.controls);
    h.takeStep(dt);
    replay.afterStep();
    xs.push(h.state.xM);
  }
  h.steps.length = 0;
  return xs;
}

describe('Replay: speeds and modes', () => {
  it('takes the listed speeds and refuses others, naming them', () => {
    const r = new Replay(host(0.001));
    expect(REPLAY_SPEEDS).toEqual([0.1, 0.25, 0.5, 1, 2, 4]);
    expect(r.speed).toBe(1);
    r.speed = 0.25;
    expect(r.speed).toBe(0.25);
    expect(() => (r.speed = 3)).toThrow(
      new RangeError('replay speed: 3 is not allowed; expected one of 0.1, 0.25, 0.5, 1, 2, 4'),
    );
    expect(r.speed).toBe(0.25);
  });

  it('is live, then replays, then live again; drive from here cuts the recording there', () => {
    const h = host(0.001);
    const r = new Replay(h, { keyframeSteps: 10, windowSteps: 0 });
    driveLive(h, r, 50);
    expect(r.mode).toBe('live');
    expect(r.lengthSteps).toBe(50);
    expect(r.stepIndex).toBe(50);
    expect(r.atEnd).toBe(true);
    r.enter();
    expect(r.mode).toBe('replay');
    r.seek(23);
    expect(r.atEnd).toBe(false);
    r.leave();
    expect(r.mode).toBe('live');
    expect(r.lengthSteps).toBe(50);
    r.enter();
    r.driveFromHere();
    expect(r.mode).toBe('live');
    expect(r.lengthSteps).toBe(23);
    expect(r.keyframes.lastStep).toBe(20);
  });
});

describe('Replay: a jump', () => {
  it('restores the keyframe before the window and re-simulates to the target', () => {
    const h = host(0.001);
    const r = new Replay(h, { keyframeSteps: 10, windowSteps: 25 });
    const xs = driveLive(h, r, 100);
    r.enter();
    // 73: the window starts at 48, the keyframe before it is 40.
    expect(r.seek(73)).toBe(40);
    expect(h.recording.stepCount).toBe(73);
    expect(h.state.xM).toBe(xs[73]);
    expect(h.steps).toHaveLength(33);
    expect(h.log).toEqual(['seek 40', 'jump', 'seeked 73']);
    // Rounded and clamped: 12.4 → 12 (window before 0: keyframe 0), −5 → 0, 1e9 → 100.
    h.log.length = 0;
    expect(r.seek(12.4)).toBe(0);
    expect(h.recording.stepCount).toBe(12);
    expect(h.state.xM).toBe(xs[12]);
    expect(r.seek(-5)).toBe(0);
    expect(h.state.xM).toBe(xs[0]);
    expect(r.seek(1e9)).toBe(70);
    expect(h.recording.stepCount).toBe(100);
    expect(h.state.xM).toBe(xs[100]);
    expect(h.log).toEqual([
      'seek 0',
      'jump',
      'seeked 12',
      'seek 0',
      'jump',
      'seeked 0',
      'seek 70',
      'jump',
      'seeked 100',
    ]);
  });

  it('with no window restarts at the keyframe at or before the target', () => {
    const h = host(0.001);
    const r = new Replay(h, { keyframeSteps: 10, windowSteps: 0 });
    const xs = driveLive(h, r, 60);
    expect(r.windowSteps).toBe(0);
    expect(r.seek(30)).toBe(30);
    expect(h.steps).toHaveLength(0);
    expect(r.seek(39)).toBe(30);
    expect(h.state.xM).toBe(xs[39]);
  });

  it('defaults to keyframes every 1000 steps and a 10 000-step window', () => {
    const r = new Replay(host(0.001));
    expect(r.keyframes.everySteps).toBe(1000);
    expect(r.windowSteps).toBe(10_000);
  });

  it('refuses a jump before the recording was started', () => {
    const r = new Replay(host(0.001));
    expect(() => r.seek(0)).toThrow(
      new RangeError('replay: no keyframe at step 0 (the recording was not started)'),
    );
  });
});

describe('Replay: playing', () => {
  it('the first frame sets the clock; steps at the replay’s speed; alpha is what is left', () => {
    const h = host(0.001);
    const r = new Replay(h, { keyframeSteps: 10 });
    const xs = driveLive(h, r, 200);
    r.enter();
    r.seek(0);
    expect(r.frame(1000)).toBe(0);
    expect(r.frame(1010.5)).toBe(10);
    expect(r.alpha).toBeCloseTo(0.5, 6);
    r.speed = 2;
    // 0.5 step owed, plus 5 ms at 2× = 10 steps.
    expect(r.frame(1015.5)).toBe(10);
    expect(r.alpha).toBeCloseTo(0.5, 6);
    expect(h.recording.stepCount).toBe(20);
    expect(h.state.xM).toBe(xs[20]);
    // The controls of each step are the recorded ones.
    expect(h.controls.throttle).toBe(19 / 200);
    r.speed = 0.1;
    expect(r.frame(1025.5)).toBe(1);
    expect(r.alpha).toBeCloseTo(0.5, 6);
  });

  it('clamps a long frame to maxFrameS and counts a clock going back as no time', () => {
    const h = host(0.001);
    const r = new Replay(h, { keyframeSteps: 10, maxFrameS: 0.05 });
    driveLive(h, r, 500);
    r.enter();
    r.seek(0);
    r.frame(0);
    expect(r.frame(50)).toBe(50);
    expect(r.frame(5000)).toBe(50);
    expect(r.frame(4000)).toBe(0);
    expect(r.alpha).toBe(0);
    expect(r.frame(4003)).toBe(3);
    // Half a step owed, then the clock goes back: still owed.
    expect(r.frame(4003.5)).toBe(0);
    expect(r.alpha).toBeCloseTo(0.5, 6);
    expect(r.frame(3000)).toBe(0);
    expect(r.alpha).toBeCloseTo(0.5, 6);
    expect(r.frame(3000.5)).toBe(1);
  });

  it('a step is due once dt − 1e-9 s is owed', () => {
    const h = host(0.125);
    const r = new Replay(h, { keyframeSteps: 10, maxFrameS: 10 });
    driveLive(h, r, 20);
    r.enter();
    r.seek(0);
    r.frame(0);
    expect(r.frame((0.125 - 2e-9) * 1000)).toBe(0);
    expect(r.frame((0.125 - 1e-9) * 1000)).toBe(1);
    // Taken 1e-9 early: no debt carried (alpha 0), the next due one step later.
    expect(r.alpha).toBe(0);
    expect(r.frame((0.25 - 1.5e-9) * 1000)).toBe(1);
  });

  it('stops at the end: no step past it, nothing owed', () => {
    const h = host(0.001);
    const r = new Replay(h, { keyframeSteps: 10 });
    const xs = driveLive(h, r, 30);
    r.enter();
    r.seek(25);
    r.frame(0);
    expect(r.frame(20)).toBe(5);
    expect(r.atEnd).toBe(true);
    expect(r.alpha).toBe(0);
    expect(h.state.xM).toBe(xs[30]);
    expect(r.frame(40)).toBe(0);
    expect(r.stepOnce()).toBe(false);
    expect(h.recording.lengthSteps).toBe(30);
  });

  it('resync forgets the clock', () => {
    const h = host(0.001);
    const r = new Replay(h, { keyframeSteps: 10 });
    driveLive(h, r, 100);
    r.enter();
    r.seek(0);
    r.frame(0);
    r.frame(4.5);
    expect(r.alpha).toBeCloseTo(0.5, 6);
    r.resync();
    expect(r.alpha).toBe(0);
    expect(r.frame(50)).toBe(0);
    expect(r.frame(52)).toBe(2);
  });

  it('reads a recording changed under it afresh, not from where its reader stood', () => {
    const h = host(0.001);
    const r = new Replay(h, { keyframeSteps: 1, windowSteps: 0 });
    driveLive(h, r, 40);
    r.enter();
    r.seek(10);
    r.stepOnce();
    r.driveFromHere();
    // The new way from step 11: throttle held at step 10's 0.25 until step 15, then 1.
    for (let k = 11; k < 40; k++) {
      h.controls.throttle = k < 15 ? 10 / 40 : 1;
      h.recording.record(h.controls);
      h.takeStep(0.001);
      r.afterStep();
    }
    r.enter();
    r.seek(13);
    r.stepOnce();
    expect(h.controls.throttle).toBe(0.25);
    r.stepOnce();
    r.stepOnce();
    expect(h.controls.throttle).toBe(1);
  });

  it('reads a recording changed under it (a cut and a new drive) afresh', () => {
    const h = host(0.001);
    const r = new Replay(h, { keyframeSteps: 10, windowSteps: 0 });
    driveLive(h, r, 40);
    r.enter();
    r.seek(10);
    expect(r.stepOnce()).toBe(true);
    expect(h.controls.throttle).toBe(10 / 40);
    r.driveFromHere();
    // A new way from step 11: full throttle.
    for (let k = 11; k < 40; k++) {
      h.controls.throttle = 1;
      h.recording.record(h.controls);
      h.takeStep(0.001);
      r.afterStep();
    }
    r.enter();
    r.seek(20);
    expect(r.stepOnce()).toBe(true);
    expect(h.controls.throttle).toBe(1);
  });
});
