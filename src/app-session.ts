/**
 * The App's drive session (src/app.ts): the recording of the drive since the last reset or
 * setup change, and its replay (src/sim/replay.ts). It starts a recording, loads one from a
 * file, enters the replay, plays it frame by frame and drives on live from the replay's step.
 *
 * In the replay's "replay" mode the steps take their controls from the recording instead of the
 * input and the recording is not extended; play and pause are the App's loop (`resume()` and
 * `pause()`), `stepFrame()` steps it one frame forward. The car, its controls, the physics step
 * and the loop stay the App's: the session reaches them through the hooks it is handed.
 */
import type { CarState, Controls, FixedStepLoop, Scenario } from 'car-physics-engine';
import {
  copyState,
  type InitialState,
  neutralControls,
  ScenarioRun,
} from 'car-physics-engine/model';
import type { AppEvents } from './app-events';
import type { SetupStore } from './setup/setup-store';
import { type SetupFile, setupToObject } from './setup/setup-codec';
import { setupOf } from './setup/setup-core';
import { DriveRecording } from './sim/drive-recording';
import { Replay } from './sim/replay';

/** What the session acts on: the App's parts (the App owns each). */
export interface SessionHooks {
  /** The page's setup (a loaded recording sets its own). */
  readonly setup: SetupStore;
  /** The driver's car (a load restores it in place). */
  readonly state: CarState;
  /** The controls the physics steps with (a load releases them in place). */
  readonly controls: Controls;
  /** The App's fixed-step loop: its step, s, and its frame clock. */
  readonly loop: FixedStepLoop;
  /** The App's listeners: recording starts, seeks, loop changes. */
  readonly events: AppEvents;
  /** One physics step of `dtS` s with the controls, the view's pose and the step listeners. */
  readonly takeStep: (dtS: number) => void;
  /** The car jumped (a seek, a load): no interpolation from the old pose, no trail across. */
  readonly afterJump: () => void;
  /** The car was put at a start: input released, no time owed, no trail, the reset listeners. */
  readonly restarted: () => void;
  /** The driver's input released (held keys and pedals forgotten). */
  readonly releaseInput: () => void;
  /** The App's pause and resume (announced to the loop listeners). */
  readonly pause: () => void;
  readonly resume: () => void;
}

/** The recording and its replay. */
export class DriveSession {
  /**
   * The drive since the last reset or setup change, as a scenario the CLI reproduces bit for
   * bit (src/sim/drive-recording.ts; the hook's `run.scenario()`).
   */
  readonly recording = new DriveRecording();
  /** The replay of the recording (modes live and replay, the transport, keyframes). */
  readonly replay: Replay;

  constructor(private readonly h: SessionHooks) {
    const events = h.events;
    this.replay = new Replay({
      state: h.state,
      controls: h.controls,
      recording: this.recording,
      takeStep: h.takeStep,
      emitSeek: (j) => events.emitSeek(j),
      afterJump: h.afterJump,
      seeked: () => {
        h.afterJump();
        events.emitLoop('step');
      },
    });
  }

  /**
   * Starts a new recording from `from` on the current setup. A setup change mid-drive starts
   * one from the car as it is, with its whole state as `snapshot` (a scenario's
   * initial.snapshot), so that the recording reproduces exactly.
   */
  startRecording(from: InitialState, snapshot?: Float64Array): void {
    const h = this.h;
    const file = setupToObject(h.setup.setup);
    this.recording.start(file.preset, file.params, from, h.loop.options.dtS, snapshot);
    this.replay.restart();
    // Listeners subscribe after construction: the first recording is announced to nobody.
    h.events.emitRecordingStart(from);
  }

  /**
   * Replaces the recording by a parsed scenario file `sc` (`file`: its preset and params as
   * written): the page's setup becomes the file's (cause 'recording'), the car its start state
   * (as the runner builds it), and the replay starts, paused at step 0. Throws the setup
   * store's ValidationError, changing nothing, when the setup is refused.
   */
  load(sc: Scenario, file: SetupFile): void {
    const h = this.h;
    const start = new ScenarioRun(sc).state;
    h.setup.apply(
      { kind: 'setup', setup: setupOf(sc.presetId, sc.params) },
      'recording',
      `The setup of the recording: ${sc.presetId}`,
    );
    this.replay.leave();
    this.recording.load(sc, file);
    copyState(h.state, start);
    Object.assign(h.controls, neutralControls());
    this.replay.restart();
    h.events.emitRecordingStart(this.recording.initialState);
    h.restarted();
    this.enter();
  }

  /** Enters replay, paused, where the car is (at the end of the drive, coming from live). */
  enter(): void {
    this.h.pause();
    this.replay.enter();
  }

  /**
   * Leaves the replay at the car's step and drives on live from there: the recording is cut
   * there and extended, so it stays a scenario of the whole drive.
   */
  driveFromHere(): void {
    if (this.replay.mode !== 'replay') return;
    const h = this.h;
    this.replay.driveFromHere();
    h.releaseInput();
    h.loop.resync();
    h.resume();
  }

  /**
   * A replay frame at clock time `nowMs`, ms: the steps due at the replay's speed while
   * playing; pauses at the end. Returns the steps taken.
   */
  frame(nowMs: number): number {
    const h = this.h;
    h.loop.resync();
    if (h.loop.paused) return 0;
    const n = this.replay.frame(nowMs);
    if (this.replay.atEnd) h.pause();
    return n;
  }
}
