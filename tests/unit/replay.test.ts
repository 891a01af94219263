// @vitest-environment happy-dom
/**
 * The replay on the App: a keyboard drive, then
 *  - a jump to step n gives bit for bit the state the car had at step n while driving;
 *  - a frame back then a frame forward comes back to the same state;
 *  - the seek listeners hear of the keyframe the jump restarts from, before the window;
 *  - playing to the end pauses there; the recording is not extended by replaying;
 *  - "drive from here" gives a recording that the runner reproduces bit for bit;
 *  - a loaded scenario file (off-grid values, times between steps, a gear at t = 0, an odd
 *    duration) replays to the runner's final state bit for bit and sets the page's setup.
 */
import 'vitest-canvas-mock';
import { afterEach, describe, expect, it } from 'vitest';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import type { App } from '../../src/app';
import { runScenario } from '../../packages/car-physics-engine/src/sim/runner';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';
import { stateNumbers } from '../physics/helpers';
import { disposeApps, makeApp } from './app-fixture';

afterEach(disposeApps);

const key = (type: 'keydown' | 'keyup', code: string) =>
  window.dispatchEvent(new KeyboardEvent(type, { code, key: code, cancelable: true }));

/** A drive of about 7 s with the keys: throttle, steering both ways, a shift, braking. */
function drive(frames: (n: number) => void) {
  key('keydown', 'ArrowUp');
  frames(90);
  key('keydown', 'ArrowLeft');
  frames(40);
  key('keyup', 'ArrowLeft');
  key('keydown', 'KeyE');
  key('keyup', 'KeyE');
  key('keydown', 'ArrowRight');
  frames(70);
  key('keyup', 'ArrowRight');
  key('keyup', 'ArrowUp');
  key('keydown', 'ArrowDown');
  frames(60);
  key('keyup', 'ArrowDown');
  key('keydown', 'ArrowUp');
  key('keydown', 'ArrowLeft');
  frames(160);
  key('keyup', 'ArrowLeft');
  key('keyup', 'ArrowUp');
}

/** The state numbers after every step of the drive, by step index. */
function watch(app: App): Map<number, number[]> {
  const seen = new Map<number, number[]>();
  seen.set(0, stateNumbers(app.state));
  app.onStep((s) => {
    if (app.replay.mode === 'live') seen.set(app.recording.stepCount, stateNumbers(s as CarState));
  });
  return seen;
}

describe('the replay', () => {
  it('jumps to any step bit for bit, steps back and forth, and pauses at the end', () => {
    const { app, frames } = makeApp();
    const seen = watch(app);
    const seeks: number[] = [];
    app.onSeek((j) => seeks.push(j));
    drive(frames);
    const n = app.recording.stepCount;
    expect(n).toBeGreaterThan(6500);
    const events = app.recording.eventCount;
    app.enterReplay();
    expect(app.replay.mode).toBe('replay');
    expect(app.paused).toBe(true);
    // Jumps in any order; each lands on the state of the drive at that step.
    app.replay.windowSteps = 2000;
    for (const k of [1234, 6001, 17, n, 0, 4999, 5000, 5001, n - 1, 2500, n]) {
      const j = app.replay.seek(k);
      expect(app.recording.stepCount).toBe(k);
      expect(stateNumbers(app.state)).toEqual(seen.get(k));
      // Every keyframe of the drive is kept, whatever the jumps before: the re-simulation
      // starts at the last one before the window.
      expect(j).toBe(Math.floor(Math.max(0, k - app.replay.windowSteps) / 1000) * 1000);
      expect(app.replay.keyframes.lastStep).toBe(Math.floor(n / 1000) * 1000);
      expect(seeks.at(-1)).toBe(j);
    }
    // A frame back, a frame forward: the same state.
    app.replay.seek(3000);
    app.replay.seek(3000 - 17);
    expect(stateNumbers(app.state)).toEqual(seen.get(2983));
    app.stepFrame();
    expect(app.recording.stepCount).toBe(3000);
    expect(stateNumbers(app.state)).toEqual(seen.get(3000));
    // Play at 4× from 1 s before the end: it stops at the end, paused, nothing recorded.
    app.replay.speed = 4;
    app.replay.seek(n - 1000);
    app.resume();
    frames(30);
    expect(app.recording.stepCount).toBe(n);
    expect(app.paused).toBe(true);
    expect(stateNumbers(app.state)).toEqual(seen.get(n));
    expect(app.recording.lengthSteps).toBe(n);
    expect(app.recording.eventCount).toBe(events);
  });

  it('plays at the chosen speed', () => {
    const { app, frames } = makeApp();
    drive(frames);
    app.enterReplay();
    app.replay.seek(0);
    app.replay.speed = 0.5;
    app.resume();
    frames(61);
    // 60 frames of 1/60 s counted (the first sets the clock) at 0.5×: 500 steps.
    expect(Math.abs(app.recording.stepCount - 500)).toBeLessThanOrEqual(1);
    app.pause();
    expect(() => (app.replay.speed = 3)).toThrow(/3 is not allowed; expected one of 0.1, 0.25/);
  });

  it('drives on from a step: the recording of the whole drive reproduces in the runner', () => {
    const { app, frames } = makeApp();
    drive(frames);
    app.enterReplay();
    app.replay.seek(4321);
    app.driveFromHere();
    expect(app.replay.mode).toBe('live');
    expect(app.paused).toBe(false);
    expect(app.recording.lengthSteps).toBe(4321);
    key('keydown', 'ArrowUp');
    key('keydown', 'ArrowRight');
    frames(100);
    key('keyup', 'ArrowRight');
    key('keyup', 'ArrowUp');
    frames(20);
    expect(app.recording.lengthSteps).toBeGreaterThan(4321 + 1900);
    const file = JSON.parse(JSON.stringify(app.recording.scenario())) as unknown;
    const run = runScenario(parseScenario(file), 1, () => {});
    expect(run.stepIndex).toBe(app.recording.stepCount);
    run.state.timeS = app.state.timeS;
    expect(stateNumbers(run.state)).toEqual(stateNumbers(app.state));
  });

  it('loads a scenario file and replays it to the runner’s final state bit for bit', () => {
    const { app } = makeApp();
    const file = {
      preset: 'hatchback',
      params: { chassis: { massKg: 1010 } },
      initial: { speed: 3, gear: 2, x: 1, y: 2, heading: 0.4 },
      dt: 0.001,
      duration: 4.0005,
      controls: [
        { t: 0, throttle: 0.7, gear: 1 },
        { t: 0.3333, steer: 0.21 },
        { t: 1.2, gear: 2, brake: 0.05 },
        { t: 1.20049, steer: -0.3, throttle: 0.95 },
        { t: 2.5, handbrake: 1, brake: 0 },
        { t: 3.0, handbrake: 0, steer: 0.05, gear: 3 },
      ],
    };
    const sc = parseScenario(file);
    const seeks: number[] = [];
    const starts: number[] = [];
    app.onSeek((j) => seeks.push(j));
    app.onRecordingStart((from) => starts.push(from.xM));
    app.loadRecording(sc, { preset: file.preset, params: file.params });
    expect(app.setup.presetId).toBe('hatchback');
    expect(app.params.chassis.massKg).toBe(1010);
    expect(starts).toEqual([1]);
    expect(app.replay.mode).toBe('replay');
    expect(app.paused).toBe(true);
    expect(app.recording.stepCount).toBe(0);
    const run = runScenario(sc, 1, () => {});
    expect(app.recording.lengthSteps).toBe(run.totalSteps);
    app.replay.seek(run.totalSteps);
    run.state.timeS = app.state.timeS;
    expect(stateNumbers(app.state)).toEqual(stateNumbers(run.state));
    // The loaded recording, written out again, runs to the same state.
    const again = runScenario(
      parseScenario(JSON.parse(JSON.stringify(app.recording.scenario()))),
      1,
      () => {},
    );
    again.state.timeS = app.state.timeS;
    expect(stateNumbers(again.state)).toEqual(stateNumbers(app.state));
  });
});
