/**
 * What one drawn frame shows, gathered from the sandbox without allocating: the car's pose
 * interpolated between the last two physics steps (the loop's alpha), the HUD's figures (the
 * aids' activity sampled on every step: ./aid-activity) and the debug panel's. The renderer draws the `frame` record; the App keeps one FrameView for
 * its life and fills it once per frame.
 */
import type { CarState } from 'car-physics-engine';
import type { CarConfig } from 'car-physics-engine/model';
import { AidActivity } from './aid-activity';
import type { CarPose } from './car-view';
import type { DebugFrameInfo } from './debug-overlay';
import type { HudInfo } from './hud';
import type { RenderFrame } from './renderer';

/** The view settings and figures the HUD shows besides the car's state. */
export interface FrameSettings {
  readonly cfg: CarConfig;
  readonly units: HudInfo['units'];
  readonly shaping: boolean;
  readonly camera: HudInfo['camera'];
  readonly sound: boolean;
  readonly gamepad: string;
  readonly paused: boolean;
  readonly pxPerM: number;
  readonly debug: boolean;
  /** Touch controls on screen (the HUD makes room for them). */
  readonly touch: boolean;
}

/** The interpolated pose and the HUD and debug figures of a frame. */
export class FrameView {
  /** The record the renderer draws (the same object for the view's life). */
  readonly frame: RenderFrame;
  private readonly prevPose: CarPose = { xM: 0, yM: 0, headingRad: 0, steerAngleRad: 0 };
  private readonly pose: CarPose = { xM: 0, yM: 0, headingRad: 0, steerAngleRad: 0 };
  private readonly hud: HudInfo;
  /** The aids' activity as the HUD's chips show it (sampled on every step). */
  private readonly aidActivity = new AidActivity();
  private readonly aids: {
    on: Readonly<Record<string, unknown>>;
    level: Float64Array;
    differential: string;
  };
  private readonly debugInfo: DebugFrameInfo = {
    fps: 0,
    workMs: 0,
    p95WorkMs: 0,
    stepsLastFrame: 0,
    alpha: 0,
  };

  constructor(
    private readonly state: CarState,
    cfg: CarConfig,
  ) {
    this.aids = {
      on: cfg.params.aids,
      level: this.aidActivity.level,
      differential: cfg.params.drivetrain.differential,
    };
    this.hud = {
      aids: this.aids,
      speedMps: 0,
      vLongMps: 0,
      units: 'kmh',
      engineRpm: 0,
      redlineRpm: 0,
      gear: 1,
      autoShift: true,
      throttle: 0,
      brake: 0,
      handbrake: 0,
      model: cfg.params.model,
      shaping: true,
      camera: 'northUp',
      sound: false,
      gamepad: '',
      paused: false,
      pxPerM: 1,
      touch: false,
    };
    this.frame = {
      state,
      cfg,
      pose: this.pose,
      simDtS: 0,
      hud: this.hud,
      debug: false,
      debugInfo: this.debugInfo,
    };
    this.savePose();
  }

  /** Remembers the car's pose before a physics step (the start of the interpolation). */
  savePose(): void {
    const s = this.state;
    const p = this.prevPose;
    p.xM = s.xM;
    p.yM = s.yM;
    p.headingRad = s.headingRad;
    p.steerAngleRad = s.steerAngleRad;
  }

  /** After every physics step: the aids' activity for the HUD's chips. */
  afterStep(): void {
    this.aidActivity.sample(this.state);
  }

  /** Forgets the aids' activity (a reset). */
  clearActivity(): void {
    this.aidActivity.clear();
  }

  /**
   * Fills the frame: the pose at `alpha` between the saved pose and the state, the HUD from
   * the state and `v`, and `simDtS` of simulated time since the last frame.
   */
  update(alpha: number, simDtS: number, v: FrameSettings): RenderFrame {
    const s = this.state;
    const p = this.prevPose;
    const q = this.pose;
    q.xM = p.xM + alpha * (s.xM - p.xM);
    q.yM = p.yM + alpha * (s.yM - p.yM);
    q.headingRad = p.headingRad + alpha * (s.headingRad - p.headingRad);
    q.steerAngleRad = p.steerAngleRad + alpha * (s.steerAngleRad - p.steerAngleRad);
    const params = v.cfg.params;
    const h = this.hud;
    h.speedMps = Math.hypot(s.vLongMps, s.vLatMps);
    h.vLongMps = s.vLongMps;
    h.units = v.units;
    h.engineRpm = s.engineRpm;
    h.redlineRpm = params.engine.redlineRpm;
    h.gear = s.gear;
    h.autoShift = params.gearbox.autoShift;
    h.throttle = s.throttle;
    h.brake = s.brake;
    h.handbrake = s.handbrake;
    h.model = params.model;
    h.shaping = v.shaping;
    h.camera = v.camera;
    h.sound = v.sound;
    h.gamepad = v.gamepad;
    h.paused = v.paused;
    h.pxPerM = v.pxPerM;
    h.touch = v.touch;
    this.aidActivity.frame(simDtS);
    this.aids.on = params.aids;
    this.aids.differential = params.drivetrain.differential;
    const f = this.frame;
    f.cfg = v.cfg;
    f.simDtS = simDtS;
    f.debug = v.debug;
    return f;
  }

  /** Sets the debug panel's figures (only while the overlay is on). */
  setDebug(fps: number, workMs: number, p95WorkMs: number, steps: number, alpha: number): void {
    const d = this.debugInfo;
    d.fps = fps;
    d.workMs = workMs;
    d.p95WorkMs = p95WorkMs;
    d.stepsLastFrame = steps;
    d.alpha = alpha;
  }
}
