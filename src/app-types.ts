/**
 * The App's public types (src/app.ts): the elements and services it is handed, its options,
 * and its listeners' signatures. app.ts re-exports them.
 */
import type { AudioContextFactory } from './audio/engine-sound';
import type { PadSource } from './input/gamepad';
import type { TouchInput } from './input/touch';
import type { CarState, Controls, LoopOptions } from 'car-physics-engine';
import type { CarConfig, InitialState } from 'car-physics-engine/model';
import type { HelpStorage } from './ui/help-overlay';
import type { SetupStore } from './setup/setup-store';

/** The DOM elements the App draws into (handed in; the App creates none of its own). */
export interface AppElements {
  /** The view; its backing store follows its CSS box × devicePixelRatio. */
  canvas: HTMLCanvasElement;
  /** Container of the help overlay. */
  help: HTMLElement;
}

/** The browser services the App uses (handed in, so that tests can replace them). */
export interface AppEnv {
  /** Key, focus and resize events, requestAnimationFrame, devicePixelRatio. */
  window: Window;
  /** Remembers that the help was seen (default none). */
  storage?: HelpStorage;
  /** The Gamepad API (default none). */
  getGamepads?: PadSource | null;
  /** Makes the AudioContext on the first M (default none: no sound). */
  createAudioContext?: AudioContextFactory | null;
  /** The on-screen touch controls (default none). */
  touch?: TouchInput | null;
  /** Monotonic clock, ms (default performance.now). */
  now?: () => number;
}

/** Options of the App. */
export interface AppOptions {
  /** The page's setup store; default a store of its own on the default preset. */
  setup?: SetupStore;
  /** Where the car starts and resets to. Default: the start line, heading east, first gear. */
  start?: Partial<InitialState>;
  /** Loop options; dtS defaults to the model's DEFAULT_DT_S. */
  loop?: Partial<LoopOptions>;
}

/**
 * Called after every physics step with the new state, the config, the step's length, s (the
 * one the physics took, which is the recording's: dt to within an ulp), and the controls that
 * step ran with (its gear request included), so that a listener can take the same step.
 */
export type StepListener = (
  state: Readonly<CarState>,
  cfg: CarConfig,
  dtS: number,
  controls: Readonly<Controls>,
) => void;

/** What happened in a frame. */
export interface FrameInfo {
  /** The frame's clock time (performance.now() at its start), ms. */
  nowMs: number;
  /** Physics steps taken. */
  steps: number;
  /** Simulated time advanced, s. */
  simDtS: number;
  /** Interpolation factor used for drawing, [0, 1). */
  alpha: number;
  /** Main-thread time of this frame up to the frame listeners, ms. */
  workMs: number;
  /**
   * The share of their full redraw rate the telemetry charts may use now, (0, 1]: below 1
   * when the page cannot keep up with the display even with the view at its lowest
   * resolution (src/render/render-scale.ts).
   */
  chartRate: number;
}

/** Called after every drawn frame. */
export type FrameListener = (info: Readonly<FrameInfo>) => void;

/** A change of the loop: paused, resumed, or one frame stepped while paused. */
export type LoopEvent = 'pause' | 'resume' | 'step';
