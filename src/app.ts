/**
 * The driving sandbox: one car, the fixed-step loop, input, view and sound.
 *
 * Data flows one way: input → Controls → loop → physics.step → state → view. Each piece of
 * state has one owner:
 *  - the setup (preset and parameters) is the setup store's (`app.setup`); the App follows it
 *    (recompiles the config when it changes) and sends it patches (T: the automatic gearbox;
 *    1–4: the aids and the differential);
 *  - time and pause are the App's loop: `pause()`, `resume()`, `togglePause()`, `stepFrame()`
 *    are the only ways to stop and start it, and each is announced to `onLoop` listeners
 *    (the telemetry follows them; views only draw);
 *  - the car's state is the physics step's.
 * Other parts of the page plug in through a small API, whose listener lists are ./app-events
 * (what each event means is said there; each returns its unsubscribe function):
 *  - `onStep(fn)`: after every physics step; `onFrame(fn)`: after every drawn frame;
 *  - `onReset(fn)`, `onLoop(fn)`: after a reset; on pause, resume and single steps;
 *  - `onRecordingStart(fn)`, `onSeek(fn)`: a new recording starts; the replay jumped;
 *  - `onInputAction(fn)`: after the App ran a one-shot key, gamepad or touch action.
 * The recording and its replay (`app.recording`, `app.replay`) are the drive session's
 * (./app-session): `loadRecording`, `enterReplay`, `driveFromHere`, `seekReplay`, `replayMode`,
 * `replayAtEnd`, `replaySpeed` and `keyframeEverySteps` reach it; play and pause are the
 * loop's `resume()` and `pause()`, `stepFrame()` steps the replay one frame forward.
 * `app.state` and `app.controls` are the same objects for the App's whole life (a reset
 * rewrites them in place), so a listener may keep references to them.
 */
import { EngineSound } from './audio/engine-sound';
import type { InputAction } from './input/bindings';
import { DriverInput } from './input/driver';
import { GamepadInput } from './input/gamepad';
import { KeyboardInput } from './input/keyboard';
import { steerRefSpeedMps } from './input/shaping';
import type { TouchInput } from './input/touch';
import {
  type CarParams,
  type CarState,
  type Controls,
  DEFAULT_DT_S,
  DEFAULT_PRESET,
  FixedStepLoop,
  FrameStats,
  NO_GEAR_REQUEST,
  type Scenario,
} from 'car-physics-engine';
import {
  type CarConfig,
  compileConfig,
  copyState,
  createState,
  type InitialState,
  LIMITER_BAND_RPM,
  neutralControls,
  step,
  writeSnapshot,
} from 'car-physics-engine/model';
import { DEFAULT_PX_PER_M } from './render/camera';
import { FrameBusyProbe } from './render/frame-busy';
import { FrameView } from './render/frame-view';
import { AdaptiveRenderScale } from './render/render-scale';
import type { SpeedUnit } from './render/hud';
import { Renderer } from './render/renderer';
import { ACTIONS } from './ui/actions';
import { HelpOverlay } from './ui/help-overlay';
import { type SetupChange, SetupStore } from './setup/setup-store';
import type { DriveRecording } from './sim/drive-recording';
import type { Replay, ReplayMode } from './sim/replay';
import type { ViewLayer } from './render/view-layer';
import type { LapSessionHost, ReplayBarHost, ShadowCarsHost } from './ui/session-hosts';
import { quantizeControls } from './sim/control-stream';
import type { SetupFile } from './setup/setup-codec';
import type { AppElements, AppEnv, AppOptions, FrameInfo, FrameListener } from './app-types';
import { AppEvents } from './app-events';
import { attachPageEvents } from './app-page-events';
import { DriveSession } from './app-session';
import type { LoopEvent, StepListener } from './app-types';
import { ordinal } from './app-util';

export type * from './app-types';

/** Where the car starts: on the start line of the circuit, heading east, in first gear. */
export const START: Readonly<InitialState> = {
  speedMps: 0,
  gear: 1,
  xM: 4,
  yM: -3.5,
  headingRad: 0,
};

/** The sandbox. Construct, then `start()`. */
export class App implements ReplayBarHost, LapSessionHost, ShadowCarsHost {
  /** The setup the car runs with (the store owns it; the App follows it). */
  readonly setup: SetupStore;
  private cfgValue: CarConfig;
  /** The car; the same object for the App's life. */
  readonly state: CarState;
  /** The controls the physics saw in the last step; the same object for the App's life. */
  readonly controls: Controls = neutralControls();
  readonly loop: FixedStepLoop;
  /**
   * Timing of the last 1024 frames: the App's own work in each (input, physics, sound,
   * drawing) on the page's clock, ms, and the intervals between the frames.
   */
  readonly stats = new FrameStats(1024);
  /**
   * The whole of each of the last 1024 frames on the page's clock, ms: the App's work and
   * every frame listener after it (the telemetry charts, the panel's live rpm).
   */
  readonly wholeFrameStats = new FrameStats(1024);
  readonly input: DriverInput;
  readonly keyboard: KeyboardInput;
  readonly gamepad: GamepadInput | null;
  readonly touch: TouchInput | null;
  readonly renderer: Renderer;
  readonly sound: EngineSound;
  readonly help: HelpOverlay;
  /** Dynamic resolution of the view: fewer pixels when the frames cannot keep up. */
  readonly renderScale = new AdaptiveRenderScale();
  /** Each frame's main-thread time with the browser's rendering, for the quality ladder. */
  readonly frameBusy = new FrameBusyProbe(() => this.now());
  /** Speed unit of the HUD. */
  units: SpeedUnit = 'kmh';
  /** Debug overlay on. */
  debug = false;
  /** Time from navigation start to the end of the first drawn frame, ms (NaN before). */
  firstFrameMs = Number.NaN;

  private readonly start0: InitialState;
  private readonly win: Window;
  private readonly now: () => number;
  /** The listeners of the App's events (./app-events). */
  private readonly events = new AppEvents();
  private readonly view: FrameView;
  private readonly frameInfo: FrameInfo = {
    nowMs: 0,
    steps: 0,
    simDtS: 0,
    alpha: 0,
    workMs: 0,
    chartRate: 1,
  };
  /** The recording and its replay (./app-session). */
  private readonly session: DriveSession;
  /** The drive since the last reset or setup change (the session's; ./app-session). */
  readonly recording: DriveRecording;
  /** The replay of the recording (the session's; ./app-session). */
  readonly replay: Replay;
  private simSinceDrawS = 0;
  private rafId = 0;
  private running = false;
  private reportedError = false;
  private readonly cleanups: (() => void)[] = [];

  constructor(
    private readonly elements: AppElements,
    env: AppEnv,
    options: AppOptions = {},
  ) {
    this.win = env.window;
    this.now = env.now ?? (() => performance.now());
    this.setup = options.setup ?? new SetupStore({ presetId: DEFAULT_PRESET });
    this.cfgValue = compileConfig(this.setup.params as CarParams);
    this.start0 = { ...START, ...options.start };
    this.state = createState(this.cfgValue, this.start0);
    this.view = new FrameView(this.state, this.cfgValue);
    this.loop = new FixedStepLoop({ dtS: DEFAULT_DT_S, ...options.loop });
    this.session = new DriveSession({
      setup: this.setup,
      state: this.state,
      controls: this.controls,
      loop: this.loop,
      events: this.events,
      takeStep: (dtS) => this.takeStep(dtS),
      afterJump: () => this.afterJump(),
      restarted: () => this.restarted(),
      releaseInput: () => this.input.reset(),
      pause: () => this.pause(),
      resume: () => this.resume(),
    });
    this.recording = this.session.recording;
    this.replay = this.session.replay;
    this.session.startRecording(this.start0);

    this.keyboard = new KeyboardInput(
      { window: this.win, document: this.win.document },
      this.onAction,
    );
    this.gamepad = env.getGamepads ? new GamepadInput(env.getGamepads) : null;
    this.touch = env.touch ?? null;
    this.input = new DriverInput(this.keyboard, this.gamepad, {}, this.touch);
    this.fitShaping();
    this.renderer = new Renderer(elements.canvas);
    this.renderer.camera.pxPerM = DEFAULT_PX_PER_M;
    this.sound = new EngineSound(env.createAudioContext ?? null);
    this.help = new HelpOverlay(elements.help, env.storage ?? null, {
      touch: () => this.touch?.shown ?? false,
    });
    this.cleanups.push(this.setup.subscribe(this.onSetup));
    this.attachDom();
  }

  /** The current parameters (the setup store's; change them through `app.setup`). */
  get params(): Readonly<CarParams> {
    return this.cfgValue.params;
  }

  /** The compiled config of the current parameters. */
  get cfg(): CarConfig {
    return this.cfgValue;
  }

  get paused(): boolean {
    return this.loop.paused;
  }

  /**
   * Follows the store: recompiles the config; the car keeps its position and speed. Returns
   * a note for the user when the running car had to be adapted to the new set, or nothing:
   * a gear that no longer exists (6th after the gearbox lost a ratio) is replaced by the new
   * top gear, rpm following the ratio. A change that leaves the preset and every parameter as
   * they were (an import of the setup in use) keeps the recording, the replay and the car,
   * and says so.
   */
  private readonly onSetup = (change: SetupChange): string | null => {
    const p = change.params as CarParams;
    const oldR = this.cfgValue.params.wheels.radiusM;
    this.cfgValue = compileConfig(p);
    // A loaded recording sets the setup it was driven on; the car and recording are its own.
    if (change.cause === 'recording') {
      this.fitShaping();
      return null;
    }
    // The same setup is the same drive: restarting would throw away the drive so far (and
    // leave the replay) for nothing. `changed` compares every parameter by value.
    if (change.changed.length === 0 && !change.presetChanged) {
      return 'Nothing changed: the recording and the drive so far are kept.';
    }
    // Another setup is another drive: the replay ends, live from the car as it is.
    this.replay.leave();
    const s = this.state;
    // Keep each wheel's surface speed ω·r when the radius changes (no spurious slip).
    const ratio = oldR / p.wheels.radiusM;
    if (ratio !== 1) for (let k = 0; k < 4; k++) s.wheelOmegaRadps[k]! *= ratio;
    let note: string | null = null;
    const top = this.cfgValue.gearCount;
    if (s.gear > top) {
      note = `The car was in ${ordinal(s.gear)} gear, which no longer exists: now in ${ordinal(top)}.`;
      this.selectGear(top);
    }
    this.fitShaping();
    // The car's whole state goes with the recording (its wheel spins and yaw), so that the file
    // replays exactly in the CLI too.
    this.session.startRecording(
      { speedMps: s.vLongMps, gear: s.gear, xM: s.xM, yM: s.yM, headingRad: s.headingRad },
      writeSnapshot(s),
    );
    return note;
  };

  /** Fits the speed-sensitive steering to the car: full lock at speed asks for about μ·g. */
  private fitShaping(): void {
    const p = this.cfgValue.params;
    this.input.shaper.options.steerSpeedRefMps = steerRefSpeedMps(
      this.cfgValue.wheelbaseM,
      p.tyres.frictionCoefficient,
      p.steering.maxAngleRad,
    );
  }

  /** Tells the `onSeek` listeners that the car now is at step `stepIndex` of the recording. */
  emitSeek(stepIndex: number): void {
    this.events.emitSeek(stepIndex);
  }

  /**
   * Replaces the recording by a parsed scenario file `sc` (`file`: its preset and params as
   * written) and replays it on its setup, paused at step 0 (./app-session). Throws the setup
   * store's ValidationError, changing nothing, when the setup is refused.
   */
  loadRecording(sc: Scenario, file: SetupFile): void {
    this.session.load(sc, file);
  }

  /** Enters replay, paused, where the car is (at the end of the drive, coming from live). */
  enterReplay(): void {
    this.session.enter();
  }

  /** Leaves the replay at the car's step and drives on live from there (./app-session). */
  driveFromHere(): void {
    this.session.driveFromHere();
  }

  /** The car jumped (a seek, a load): no interpolation from the old pose, no trail across. */
  private afterJump(): void {
    this.view.savePose();
    this.view.clearActivity();
    this.renderer.skids.breakTrails();
  }

  /** Puts the car back at the start, at rest, and releases the controls. */
  reset(): void {
    this.replay.leave();
    copyState(this.state, createState(this.cfgValue, this.start0));
    Object.assign(this.controls, neutralControls());
    this.session.startRecording(this.start0);
    this.restarted();
  }

  /** The car was put at a start: input released, no time owed, no trail, the reset listeners. */
  private restarted(): void {
    this.input.reset();
    this.loop.clear();
    this.afterJump();
    this.events.emitReset();
  }

  pause(): void {
    this.setPaused(true);
  }
  resume(): void {
    this.setPaused(false);
  }
  togglePause(): void {
    this.setPaused(!this.loop.paused);
  }

  private setPaused(paused: boolean): void {
    if (paused === this.loop.paused) return;
    this.loop.setPaused(paused);
    this.replay.resync();
    this.events.emitLoop(paused ? 'pause' : 'resume');
  }

  /** Advances one frame's worth of simulated time (1/60 s), paused or not. */
  stepFrame(): void {
    this.loop.stepFrame(this.stepFn);
    this.events.emitLoop('step');
  }

  /**
   * Shifts by `delta` gears (+1 up, −1 down), through N and R, from the gear already asked for
   * if the next step has not applied it yet.
   */
  shift(delta: number): void {
    const asked = this.controls.gearRequest;
    const from = asked === undefined || asked === NO_GEAR_REQUEST ? this.state.gear : asked;
    this.selectGear(from + delta);
  }

  /**
   * The driver's gear selection (keys, the assist's reverse, a lost gear): one place. It is a
   * request in the controls, which the next step applies (the step is the only writer of the
   * gear; gearbox.ts), clamped to the gearbox.
   */
  private selectGear(gear: number): void {
    this.controls.gearRequest = Math.max(-1, Math.min(this.cfgValue.gearCount, Math.trunc(gear)));
  }

  /** The physics step's length, s (the loop's fixed dt). */
  get stepS(): number {
    return this.loop.options.dtS;
  }

  /** How far one frame step advances while paused, s. */
  get singleStepS(): number {
    return this.loop.options.singleStepS;
  }

  /** The setup's preset id. */
  get presetId(): string {
    return this.setup.presetId;
  }

  /** How many steps apart the replay keeps the driver's keyframes. */
  get keyframeEverySteps(): number {
    return this.replay.keyframes.everySteps;
  }

  /** Whether the session drives live or replays the recording. */
  get replayMode(): ReplayMode {
    return this.replay.mode;
  }

  /** The replay stands at the recording's last step. */
  get replayAtEnd(): boolean {
    return this.replay.atEnd;
  }

  /** The replay's playback speed, × real time (one of REPLAY_SPEEDS). */
  get replaySpeed(): number {
    return this.replay.speed;
  }

  set replaySpeed(x: number) {
    this.replay.speed = x;
  }

  /** Puts the replay at step `k` of the recording. */
  seekReplay(k: number): void {
    this.replay.seek(k);
  }

  /** Draws `layer` on the view; returns the function that removes it. */
  addLayer(layer: ViewLayer): () => void {
    return this.renderer.addLayer(layer);
  }

  /** Keeps the HUD's top `px` CSS px clear. */
  setHudTopInset(px: number): void {
    this.renderer.setHudTopInset(px);
  }

  /** Subscribes to every physics step; returns the unsubscribe function. */
  onStep(fn: StepListener): () => void {
    return this.events.onStep(fn);
  }
  /** Subscribes to every drawn frame; returns the unsubscribe function. */
  onFrame(fn: FrameListener): () => void {
    return this.events.onFrame(fn);
  }
  /** Subscribes to resets; returns the unsubscribe function. */
  onReset(fn: () => void): () => void {
    return this.events.onReset(fn);
  }
  /** Subscribes to the start of each new recording; returns the unsubscribe function. */
  onRecordingStart(fn: (from: Readonly<InitialState>) => void): () => void {
    return this.events.onRecordingStart(fn);
  }
  /** Subscribes to the replay's jumps (./app-events); returns the unsubscribe function. */
  onSeek(fn: (stepIndex: number) => void): () => void {
    return this.events.onSeek(fn);
  }
  /** Subscribes to the one-shot actions, after the App ran them; returns the unsubscribe function. */
  onInputAction(fn: (action: InputAction) => void): () => void {
    return this.events.onInputAction(fn);
  }
  /** Subscribes to the loop's pause, resume and single steps; returns the unsubscribe function. */
  onLoop(fn: (e: LoopEvent) => void): () => void {
    return this.events.onLoop(fn);
  }

  /** Starts the frame loop. */
  start(): void {
    if (this.running) return;
    this.running = true;
    this.loop.resync();
    // Draw the first frame now rather than a vsync later: the page shows the car sooner.
    this.frame();
    performance.mark?.('sandbox:first-frame');
    // The help (laid out text) only after the car is on screen.
    this.help.mount();
  }

  /** Stops the frame loop (the state stays). */
  stop(): void {
    this.running = false;
    this.win.cancelAnimationFrame(this.rafId);
  }

  /** Stops and detaches every listener; the App cannot be restarted. */
  dispose(): void {
    this.stop();
    this.keyboard.dispose();
    this.sound.dispose();
    this.frameBusy.dispose();
    for (const fn of this.cleanups) fn();
    this.cleanups.length = 0;
  }

  /** Runs one frame at clock time `nowMs`, ms (the frame loop calls it with performance.now()). */
  runFrame(nowMs: number): void {
    const t0 = this.now();
    this.input.sample(this.onAction);
    const steps =
      this.replay.mode === 'live' ? this.loop.frame(nowMs, this.stepFn) : this.session.frame(nowMs);
    const s = this.state;
    const cfg = this.cfgValue;
    this.sound.update(s.engineRpm, s.throttle, cfg.params.engine.redlineRpm, LIMITER_BAND_RPM);
    this.draw();
    const work = this.now() - t0;
    this.stats.record(nowMs, work);
    if (this.renderScale.frame(this.stats.intervalAgo(0), this.frameBusy.take()))
      this.renderer.setRenderScale(this.renderScale.scale);
    if (Number.isNaN(this.firstFrameMs)) this.firstFrameMs = this.now();
    const fi = this.frameInfo;
    fi.nowMs = nowMs;
    fi.steps = steps;
    fi.alpha = this.loop.alpha;
    fi.workMs = work;
    fi.chartRate = this.renderScale.chartRate;
    try {
      this.events.emitFrame(fi);
    } finally {
      // The whole frame on the page's clock: input, physics, drawing and the frame listeners
      // (telemetry charts, panel), so that what they cost shows in the figures.
      this.wholeFrameStats.record(nowMs, this.now() - t0);
      this.frameBusy.mark(t0);
    }
  }

  private readonly frame = (): void => {
    if (!this.running) return;
    // Ask for the next frame first: an exception in this one must not stop the page.
    this.rafId = this.win.requestAnimationFrame(this.frame);
    try {
      // The clock is read now rather than taken from requestAnimationFrame's timestamp: a
      // frame that was due while the main thread was blocked arrives with a stale timestamp,
      // which would turn the frame after it into one long frame again.
      this.runFrame(this.now());
    } catch (e) {
      if (!this.reportedError) {
        this.reportedError = true;
        console.error('sandbox frame failed:', e);
      }
    }
  };

  private readonly stepFn = (dtS: number): void => {
    if (this.replay.mode === 'replay') {
      this.replay.stepOnce();
      return;
    }
    const s = this.state;
    // The car itself, not its speed as an argument: a double argument is boxed (16 B) where V8
    // does not inline the call.
    const gear = this.input.stepControlsFor(s, dtS, this.controls);
    if (gear !== s.gear) this.selectGear(gear);
    // On the recording's grid, so that an hour packs into a few MB (src/sim/control-stream.ts).
    quantizeControls(this.controls);
    // The runner's step (dt to within an ulp), so that the CLI reproduces the drive bit for bit;
    // kept boxed, so that handing it to the physics and the listeners allocates nothing.
    const dt = this.replay.stepLengths.at(this.recording.stepCount);
    this.recording.record(this.controls);
    this.takeStep(dt);
    this.replay.afterStep();
  };

  /** One physics step of `dtS` with `this.controls`, the view's pose and the step listeners. */
  private takeStep(dtS: number): void {
    const s = this.state;
    this.view.savePose();
    step(s, this.controls, this.cfgValue, dtS);
    this.view.afterStep();
    this.simSinceDrawS += dtS;
    this.events.emitStep(s, this.cfgValue, dtS, this.controls);
    this.controls.gearRequest = NO_GEAR_REQUEST;
  }

  private draw(): void {
    const a = this.replay.mode === 'live' ? this.loop.alpha : this.replay.alpha;
    const simDt = this.simSinceDrawS;
    this.simSinceDrawS = 0;
    this.frameInfo.simDtS = simDt;
    const cam = this.renderer.camera;
    const frame = this.view.update(a, simDt, {
      cfg: this.cfgValue,
      units: this.units,
      shaping: this.input.shaper.options.enabled,
      camera: cam.mode,
      sound: this.sound.enabled,
      gamepad: this.gamepad?.padId ?? '',
      paused: this.loop.paused,
      pxPerM: cam.pxPerM,
      debug: this.debug,
      touch: this.touch?.shown ?? false,
    });
    if (this.debug) {
      // The whole frame (the last one), telemetry included: what the page costs.
      const w = this.wholeFrameStats;
      this.view.setDebug(
        this.stats.fps(),
        w.count > 0 ? w.workAgo(0) : 0,
        w.count > 0 ? w.workPercentile(0.95, 240) : 0,
        this.loop.stepsLastFrame,
        a,
      );
    }
    this.renderer.draw(frame);
  }

  /** Handles a one-shot key, gamepad or on-screen button (the table in ./ui/actions). */
  private readonly onAction = (action: InputAction): void => {
    ACTIONS[action](this);
    this.events.emitAction(action);
  };

  private attachDom(): void {
    this.cleanups.push(
      ...attachPageEvents({
        win: this.win,
        canvas: this.elements.canvas,
        sound: this.sound,
        loop: this.loop,
        stats: [this.stats, this.wholeFrameStats],
        gamepad: this.gamepad,
        touch: this.touch,
        renderer: this.renderer,
      }),
    );
  }
}
