/**
 * The App's listener lists (src/app.ts): who hears of its steps, frames, resets, loop changes,
 * recordings, replay jumps and one-shot actions, and the emitters that tell them. The App's
 * `onStep`, `onFrame`, `onReset`, `onLoop`, `onRecordingStart`, `onSeek` and `onInputAction`
 * subscribe here; each returns its unsubscribe function.
 *  - step: after every physics step (1 kHz by default), with the state; record here.
 *  - frame: after every drawn frame; redraw charts here (at a lower rate).
 *  - reset, loop: after a reset; on pause, resume and single steps.
 *  - recording start: a new recording starts (reset, setup change, a loaded file): step index 0
 *    is the car's state now.
 *  - seek: the replay restored the car to the state after `stepIndex` steps of the recording
 *    (a keyframe index, src/sim/keyframes.ts); a listener that follows the recording (a shadow
 *    car) restores its own state at that index, then follows the steps re-simulated from there
 *    through the step listeners like any other steps.
 *  - input action: after the App ran a one-shot key, gamepad or touch action (the equation
 *    inspector's key, which the App leaves to its panel).
 * Emitting allocates nothing on the per-step and per-frame lists (they are walked in place);
 * the loop and seek lists are copied first, so that a listener may unsubscribe while called.
 */
import type { Controls, CarState } from 'car-physics-engine';
import type { CarConfig, InitialState } from 'car-physics-engine/model';
import type { FrameInfo, FrameListener, LoopEvent, StepListener } from './app-types';
import type { InputAction } from './input/bindings';
import { subscribe } from './app-util';

/** The App's listeners, by event. */
export class AppEvents {
  private readonly stepListeners: StepListener[] = [];
  private readonly frameListeners: FrameListener[] = [];
  private readonly resetListeners: (() => void)[] = [];
  private readonly loopListeners: ((e: LoopEvent) => void)[] = [];
  private readonly recordingListeners: ((from: Readonly<InitialState>) => void)[] = [];
  private readonly seekListeners: ((stepIndex: number) => void)[] = [];
  private readonly actionListeners: ((action: InputAction) => void)[] = [];

  /** Subscribes to every physics step; returns the unsubscribe function. */
  onStep(fn: StepListener): () => void {
    return subscribe(this.stepListeners, fn);
  }
  /** Subscribes to every drawn frame; returns the unsubscribe function. */
  onFrame(fn: FrameListener): () => void {
    return subscribe(this.frameListeners, fn);
  }
  /** Subscribes to resets; returns the unsubscribe function. */
  onReset(fn: () => void): () => void {
    return subscribe(this.resetListeners, fn);
  }
  /** Subscribes to the start of each new recording; returns the unsubscribe function. */
  onRecordingStart(fn: (from: Readonly<InitialState>) => void): () => void {
    return subscribe(this.recordingListeners, fn);
  }
  /** Subscribes to the replay's jumps (see the file's comment); returns the unsubscribe function. */
  onSeek(fn: (stepIndex: number) => void): () => void {
    return subscribe(this.seekListeners, fn);
  }
  /** Subscribes to the one-shot actions, after the App ran them; returns the unsubscribe function. */
  onInputAction(fn: (action: InputAction) => void): () => void {
    return subscribe(this.actionListeners, fn);
  }
  /** Subscribes to the loop's pause, resume and single steps; returns the unsubscribe function. */
  onLoop(fn: (e: LoopEvent) => void): () => void {
    return subscribe(this.loopListeners, fn);
  }

  /**
   * Tells the step listeners of a step just taken: the new state, the config, the step's
   * length `dtS`, s (passed on as it came: a number kept boxed costs nothing to pass), and the
   * controls it ran with.
   */
  emitStep(state: CarState, cfg: CarConfig, dtS: number, controls: Controls): void {
    const list = this.stepListeners;
    for (let i = 0; i < list.length; i++) list[i]!(state, cfg, dtS, controls);
  }

  /** Tells the frame listeners of a drawn frame (`info` is reused from frame to frame). */
  emitFrame(info: Readonly<FrameInfo>): void {
    const list = this.frameListeners;
    for (let i = 0; i < list.length; i++) list[i]!(info);
  }

  /** Tells the reset listeners that the car was put at a start. */
  emitReset(): void {
    for (const fn of this.resetListeners) fn();
  }

  /** Tells the recording listeners that a new recording starts from `from`. */
  emitRecordingStart(from: Readonly<InitialState>): void {
    for (const fn of this.recordingListeners) fn(from);
  }

  /** Tells the seek listeners that the car now is at step `stepIndex` of the recording. */
  emitSeek(stepIndex: number): void {
    for (const fn of this.seekListeners.slice()) fn(stepIndex);
  }

  /** Tells the action listeners that the App ran `action`. */
  emitAction(action: InputAction): void {
    for (const fn of this.actionListeners) fn(action);
  }

  /** Tells the loop listeners of a pause, a resume or a single step. */
  emitLoop(e: LoopEvent): void {
    for (const fn of this.loopListeners.slice()) fn(e);
  }
}
