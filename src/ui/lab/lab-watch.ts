/**
 * Watching a lab run on the track: the run's path (the worker's trajectory, a pose every
 * 20 ms, src/lab/run-hooks.ts) is flown by a see-through car (a GhostCarsLayer of its own) at
 * a chosen speed (0.25×–4× real time), with the test's cones (src/lab/lab-scenery.ts) where
 * the test ran, the camera following it (Camera.follow) and a small bar on the view: what is
 * watched, its time, the speed, Replay and "Stop watching". The driver's car stays where it
 * is; stopping gives the camera back to it.
 *
 * Per frame (App.onFrame) it advances the playback by the frame's clock time × the speed and
 * interpolates the pose between the two samples around it; it allocates nothing per frame
 * (the bar's time text is rewritten four times a second).
 */
import { labCones } from '../../lab/lab-scenery';
import type { LabTrajectory } from '../../lab/run-hooks';
import type { LabReport } from '../../lab/types';
import { compileConfig } from 'car-physics-engine/model';
import type { Camera, CameraFollow } from '../../render/camera';
import { carDims } from '../../render/car-view';
import { ConeLayer } from '../../render/cone-layer';
import { type GhostCar, GhostCarsLayer, ghostCar } from '../../render/ghost-cars';
import type { ViewLayer } from '../../render/view-layer';

/** The playback speeds offered, × real time. */
export const WATCH_SPEEDS: readonly number[] = [0.25, 0.5, 1, 2, 4];

/** What the watcher needs of the page (the App has it). */
export interface WatchHost {
  readonly renderer: {
    addLayer(layer: ViewLayer): () => void;
    readonly camera: Camera;
    /** The HUD's chips as last drawn (CSS px): the bar goes below them. */
    readonly hudLayout?: { readonly chipRects: ReadonlyMap<string, { y: number; height: number }> };
  };
  /** Subscribes to every drawn frame (its clock time, ms); returns the unsubscribe function. */
  onFrame(fn: (info: { readonly nowMs: number }) => void): () => void;
}

/** A run to watch. */
export interface WatchRun {
  /** Shown beside the car and on the bar, e.g. "laneChange · Corvette C5". */
  readonly label: string;
  readonly trajectory: LabTrajectory;
  /** The test's cones, x and y interleaved, m. */
  readonly cones: Float64Array;
  /** The car's body, m. */
  readonly lengthM: number;
  readonly widthM: number;
}

/** Something that can watch runs (the lab panel calls it; tests hand in a fake). */
export interface LabWatcher {
  /** Starts watching `run` at `speed` × real time (replacing a run being watched). */
  watch(run: WatchRun, speed: number): void;
  /** Stops watching; the camera follows the driver's car again. */
  stop(): void;
  /** Whether a run is being watched. */
  readonly watching: boolean;
}

/** Clamps a playback speed to the offered range, 0.25–4 (1 when not a number). */
export function clampWatchSpeed(x: number): number {
  if (!Number.isFinite(x)) return 1;
  return Math.min(4, Math.max(0.25, x));
}

/**
 * The pose of `tr` at time `tS` (clamped to the run), interpolated linearly between its two
 * samples (the heading along the shorter way round), written to `out`.
 */
export function trajectoryPoseAt(tr: LabTrajectory, tS: number, out: CameraFollow): void {
  const n = tr.xM.length;
  if (n === 0) return;
  const u = Math.max(0, tS / tr.dtS);
  const i = Math.min(n - 1, Math.floor(u));
  const j = Math.min(n - 1, i + 1);
  const f = j === i ? 0 : u - i;
  out.xM = tr.xM[i]! + f * (tr.xM[j]! - tr.xM[i]!);
  out.yM = tr.yM[i]! + f * (tr.yM[j]! - tr.yM[i]!);
  let dh = tr.headingRad[j]! - tr.headingRad[i]!;
  if (dh > Math.PI) dh -= 2 * Math.PI;
  else if (dh < -Math.PI) dh += 2 * Math.PI;
  out.headingRad = tr.headingRad[i]! + f * dh;
}

/** Duration of a trajectory, s. */
export function trajectoryDurationS(tr: LabTrajectory): number {
  return Math.max(0, (tr.xM.length - 1) * tr.dtS);
}

/** Plays lab runs on the page's view. */
export class LabWatch implements LabWatcher {
  /** The bar on the view (hidden while nothing is watched). */
  readonly bar: HTMLElement;
  private readonly cars = new GhostCarsLayer();
  private readonly car: GhostCar = ghostCar('', '#7fd4ff');
  private readonly cones = new ConeLayer();
  private readonly pose: CameraFollow = { xM: 0, yM: 0, headingRad: 0 };
  private readonly title: HTMLElement;
  private readonly clock: HTMLElement;
  private readonly speedPick: HTMLSelectElement;
  private readonly replayButton: HTMLButtonElement;
  private run: WatchRun | null = null;
  private durationS = 0;
  private tS = 0;
  private speed = 1;
  private lastMs = NaN;
  private lastClockMs = -Infinity;
  private barTopPx = -1;
  /** The canvas's top within the view's host, CSS px (read when a watch starts). */
  private canvasTopPx = 0;
  private offs: (() => void)[] = [];

  constructor(
    private readonly host: WatchHost,
    private readonly viewHost: HTMLElement,
  ) {
    this.cars.cars.push(this.car);
    const d = viewHost.ownerDocument;
    this.bar = d.createElement('div');
    this.bar.className = 'lab-watch-bar';
    this.bar.setAttribute('role', 'group');
    this.bar.setAttribute('aria-label', 'Watching a lab run');
    this.bar.hidden = true;
    this.title = d.createElement('span');
    this.title.className = 'lab-watch-title';
    this.clock = d.createElement('span');
    this.clock.className = 'lab-watch-clock';
    const speedLabel = d.createElement('label');
    this.speedPick = d.createElement('select');
    this.speedPick.className = 'lab-watch-speed';
    for (const x of WATCH_SPEEDS) {
      const o = d.createElement('option');
      o.value = String(x);
      o.textContent = `${x}×`;
      this.speedPick.append(o);
    }
    this.speedPick.value = '1';
    this.speedPick.addEventListener('change', () => this.setSpeed(Number(this.speedPick.value)));
    speedLabel.append('speed ', this.speedPick);
    this.replayButton = d.createElement('button');
    this.replayButton.type = 'button';
    this.replayButton.textContent = 'Replay';
    this.replayButton.addEventListener('click', () => this.replay());
    const stop = d.createElement('button');
    stop.type = 'button';
    stop.className = 'lab-watch-stop';
    stop.textContent = 'Stop watching';
    stop.addEventListener('click', () => this.stop());
    this.bar.append(this.title, this.clock, speedLabel, this.replayButton, stop);
    viewHost.append(this.bar);
  }

  get watching(): boolean {
    return this.run !== null;
  }

  /** Playback time, s. */
  get timeS(): number {
    return this.tS;
  }

  /** The watched car's pose (for tests and the page hook). */
  get carPose(): Readonly<CameraFollow> {
    return this.pose;
  }

  /** The playback speed, × real time. */
  get playbackSpeed(): number {
    return this.speed;
  }

  watch(run: WatchRun, speed: number): void {
    this.detach();
    this.run = run;
    this.durationS = trajectoryDurationS(run.trajectory);
    this.car.label = run.label;
    this.car.lengthM = run.lengthM;
    this.car.widthM = run.widthM;
    this.cones.cones = run.cones;
    this.setSpeed(speed);
    this.title.textContent = run.label;
    this.offs.push(
      this.host.renderer.addLayer(this.cones),
      this.host.renderer.addLayer(this.cars),
      this.host.onFrame(this.onFrame),
    );
    this.replay();
    this.bar.hidden = false;
    // The HUD's chips are placed on the canvas, which need not start at the host's top (a bar
    // above it); read once here, not per frame (it may force a layout).
    this.canvasTopPx = this.viewHost.querySelector('canvas')?.offsetTop ?? 0;
    this.barTopPx = -1;
    this.placeBar();
  }

  stop(): void {
    this.detach();
    this.bar.hidden = true;
  }

  /** Sets the playback speed (clamped to 0.25–4×). */
  setSpeed(x: number): void {
    this.speed = clampWatchSpeed(x);
    const v = String(this.speed);
    if ([...this.speedPick.options].some((o) => o.value === v)) this.speedPick.value = v;
  }

  /** Starts the run being watched from its beginning. */
  replay(): void {
    if (!this.run) return;
    this.tS = 0;
    this.lastMs = NaN;
    this.place();
    this.host.renderer.camera.follow = this.pose;
  }

  /** Advances the playback by `wallS` seconds of clock time (the frame listener's work). */
  advance(wallS: number): void {
    if (!this.run) return;
    this.tS = Math.min(this.durationS, this.tS + Math.min(0.1, Math.max(0, wallS)) * this.speed);
    this.place();
  }

  private readonly onFrame = (info: { readonly nowMs: number }): void => {
    const dt = Number.isNaN(this.lastMs) ? 0 : (info.nowMs - this.lastMs) / 1000;
    this.lastMs = info.nowMs;
    this.advance(dt);
    if (info.nowMs - this.lastClockMs >= 250) {
      this.lastClockMs = info.nowMs;
      this.clock.textContent = `${this.tS.toFixed(1)} / ${this.durationS.toFixed(1)} s`;
      this.placeBar();
    }
  };

  /** Puts the bar just below the HUD's chips (they wrap onto more lines on a narrow view). */
  private placeBar(): void {
    const chips = this.host.renderer.hudLayout?.chipRects;
    if (!chips) return;
    let bottom = 0;
    for (const r of chips.values()) bottom = Math.max(bottom, r.y + r.height);
    const top = Math.round(this.canvasTopPx + bottom + 8);
    if (top === this.barTopPx) return;
    this.barTopPx = top;
    this.bar.style.top = `${top}px`;
  }

  private place(): void {
    const run = this.run;
    if (!run) return;
    trajectoryPoseAt(run.trajectory, this.tS, this.pose);
    const c = this.car;
    c.xM = this.pose.xM;
    c.yM = this.pose.yM;
    c.headingRad = this.pose.headingRad;
    c.visible = run.trajectory.xM.length > 0;
  }

  private detach(): void {
    for (const off of this.offs) off();
    this.offs = [];
    if (this.host.renderer.camera.follow === this.pose) this.host.renderer.camera.follow = null;
    this.run = null;
    this.car.visible = false;
  }
}

/**
 * The run to watch of `report` (a lab report with its trajectory) on the setup called
 * `setupLabel`: its path, its cones and the car's body as the view draws it; null when the
 * report has no path (skipped, or from a file).
 */
export function watchRunOf(report: LabReport, setupLabel: string): WatchRun | null {
  const tr = report.trajectory;
  if (!tr || tr.xM.length === 0 || report.skipped) return null;
  const cfg = compileConfig(report.params);
  const d = carDims(cfg);
  const ch = report.params.chassis;
  return {
    label: `${report.test} · ${setupLabel}`,
    trajectory: tr,
    cones: labCones(report),
    lengthM: ch.cgToFrontAxleM + ch.cgToRearAxleM + d.frontOverhangM + d.rearOverhangM,
    widthM: d.bodyWidthM,
  };
}
