/**
 * What the page's panels ask of the driving session (issue 25: panels talk to narrow
 * interfaces). The App (src/app.ts) implements each; a panel gets the few methods and read-only
 * values it needs, not the App, so no file under src/ui imports src/app.ts, and a panel can be
 * driven in a test by a small stand-in. The recording is passed as itself: it is the session's
 * data (src/sim/drive-recording.ts), read, never written, by the panels.
 */
import type { CarState, Scenario } from 'car-physics-engine';
import type { InitialState } from 'car-physics-engine/model';
import type { FrameListener, LoopEvent, StepListener } from '../app-types';
import type { ViewLayer } from '../render/view-layer';
import type { DriveRecording } from '../sim/drive-recording';
import type { ReplayMode } from '../sim/replay';
import type { SetupFile } from '../setup/setup-codec';

/** The session's steps and resets, as the followers of the driver's car hear them. */
export interface StepEvents {
  /** After each physics step, with its state, setup, exact length and controls. */
  onStep(fn: StepListener): () => void;
  /** A replay's jump restored the car at `stepIndex`: followers restore theirs there. */
  onSeek(fn: (stepIndex: number) => void): () => void;
  /** A new recording starts from `from` (a reset, a loaded recording, a setup change). */
  onRecordingStart(fn: (from: Readonly<InitialState>) => void): () => void;
}

/** Where a panel draws on the view, and the session's fixed step. */
export interface ViewHost {
  /** The physics step's length, s (the loop's fixed dt; 1 ms by default). */
  readonly stepS: number;
  /** Draws `layer` on the view above the car; returns the function that removes it. */
  addLayer(layer: ViewLayer): () => void;
}

/** The lap timer and the best-lap ghost (./lap-session.ts). */
export interface LapSessionHost extends StepEvents, ViewHost {
  /** The driver's car now. */
  readonly state: Readonly<CarState>;
  /** The setup's preset (a best lap is kept per preset). */
  readonly presetId: string;
  /** The car was reset. */
  onReset(fn: () => void): () => void;
  onFrame(fn: FrameListener): () => void;
}

/** The cars that drive the driver's inputs on other setups (./shadow-cars.ts). */
export interface ShadowCarsHost extends StepEvents, ViewHost {
  readonly recording: DriveRecording;
  /** How many steps apart the replay keeps the driver's keyframes (the shadows keep theirs so). */
  readonly keyframeEverySteps: number;
}

/** The replay bar (./replay-bar.ts): the transport, the file buttons, the speed. */
export interface ReplayBarHost {
  readonly recording: DriveRecording;
  /** The physics step's length, s. */
  readonly stepS: number;
  /** How far one frame step (`stepFrame`) advances while paused, s (the loop's 1/60 s). */
  readonly singleStepS: number;
  readonly paused: boolean;
  pause(): void;
  togglePause(): void;
  /** One frame's steps while paused. */
  stepFrame(): void;
  /** From driving into the replay of the recording, at its end. */
  enterReplay(): void;
  /** Drive on from the replay's step (the rest of the recording is dropped). */
  driveFromHere(): void;
  /** Replays a loaded recording on its setup. */
  loadRecording(scenario: Scenario, file: SetupFile): void;
  readonly replayMode: ReplayMode;
  /** The replay stands at the recording's last step. */
  readonly replayAtEnd: boolean;
  /** Playback speed, × real time (one of REPLAY_SPEEDS). */
  replaySpeed: number;
  /** Puts the replay at step `k` of the recording (0 … lengthSteps). */
  seekReplay(k: number): void;
  /** Keeps the HUD's top `px` CSS px clear (the bar covers them). */
  setHudTopInset(px: number): void;
  onFrame(fn: FrameListener): () => void;
  onLoop(fn: (e: LoopEvent) => void): () => void;
}
