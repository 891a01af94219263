/**
 * The page's laps: follows the App's steps with the lap timer (src/sim/laps.ts), traces the
 * lap in progress and keeps the last one (for the track map), keeps the best lap as the ghost
 * (stored in local storage, src/sim/ghost-file.ts), plays it beside the car in a
 * GhostCarsLayer labelled "Best lap" and computes the live delta to it. No DOM of its own
 * (the Laps panel, ./lap-panel.ts, shows it); a step allocates nothing but at the end of a lap.
 *
 * Time: the end of the step, k·dt with k the step index in the recording (counted here: 0 at a
 * reset or a new recording, the index a seek names), dt the loop's step. A reset, a seek and
 * a new recording (a setup change) drop the lap in progress.
 *
 * Which lap is the ghost: a valid lap faster than the ghost, or any valid lap when the ghost
 * was driven on another preset (or there is none). Clearing or importing replaces it.
 */
import type { LapSessionHost } from '../session-hosts';
import { compileConfig } from 'car-physics-engine/model';
import { presetParams } from 'car-physics-engine/schema';
import { carDims } from '../../render/car-view';
import { type GhostCar, GhostCarsLayer, ghostCar } from '../../render/ghost-cars';
import {
  type Ghost,
  type GhostStorage,
  ghostFromTrace,
  loadGhost,
  saveGhost,
} from '../../sim/ghost-file';
import { GhostMatcher, ghostPoseAt } from '../../sim/ghost-player';
import { LAP_FINISHED, LAP_STARTED, LapTimer } from '../../sim/laps';
import { PoseTrace, type TimedPose, timedPose } from '../../sim/pose-trace';

/** The ghost car's colour. */
export const GHOST_COLOUR = '#c792ff';
/** How often the delta is recomputed and the listeners told, ms of page time. */
export const TICK_MS = 250;

/** Options of the lap session. */
export interface LapSessionOptions {
  /** Where the ghost is kept (default none). */
  storage?: GhostStorage | null;
}

/** The laps of the page's drive (see the file comment). */
export class LapSession {
  readonly timer = new LapTimer();
  /** The lap in progress's trace (x, y, heading, speed every 10 ms). */
  current = new PoseTrace();
  /** The last finished lap's trace. */
  last = new PoseTrace();
  /** The layer that draws the ghost car. */
  readonly layer = new GhostCarsLayer();
  /** The best lap to race against, or null. */
  ghost: Ghost | null = null;
  /** A note about the ghost for the user (a stored ghost that was ignored, a failed save). */
  note = '';
  /** Current lap time minus the ghost's at the nearest point of its path, s (NaN if none). */
  deltaS = Number.NaN;
  private readonly car = ghostCar('Best lap', GHOST_COLOUR);
  private readonly matcher = new GhostMatcher();
  private readonly storage: GhostStorage | null;
  private readonly listeners: (() => void)[] = [];
  private readonly cleanups: (() => void)[] = [];
  private steps = 0;
  private readonly dtS: number;
  /** The car before and after the step being followed (objects: no number boxed per step). */
  private readonly prev = timedPose();
  private readonly cur = timedPose();
  private lastTickMs = Number.NEGATIVE_INFINITY;
  private savePending = false;
  /** The preset whose body the ghost car has ('' for the default body). */
  private bodyPreset = '';

  constructor(
    private readonly app: LapSessionHost,
    options: LapSessionOptions = {},
  ) {
    this.storage = options.storage ?? null;
    this.dtS = app.stepS;
    this.layer.cars.push(this.car);
    const stored = loadGhost(this.storage);
    if (stored?.ghost) this.ghost = stored.ghost;
    else if (stored?.error) this.note = stored.error;
    this.restartAt(0);
    this.cleanups.push(
      app.addLayer(this.layer),
      app.onStep(this.onStep),
      app.onReset(() => this.restartAt(0)),
      app.onRecordingStart(() => this.restartAt(0)),
      app.onSeek((k) => this.restartAt(k)),
      app.onFrame((info) => this.onFrame(info.nowMs)),
    );
  }

  /** Clock time of the last step's end, s. */
  get timeS(): number {
    return this.steps * this.dtS;
  }

  /** Lap time of the lap in progress, s (NaN when none runs). */
  get currentLapS(): number {
    return this.timer.lapTimeAt(this.timeS);
  }

  /** Whether the ghost car is on the track now. */
  get ghostShown(): boolean {
    return this.car.visible;
  }

  /** The ghost car as drawn (pose, colour, label). */
  get ghostCar(): Readonly<GhostCar> {
    return this.car;
  }

  /** The driver's car (its position, m). */
  get driver(): Readonly<{ xM: number; yM: number }> {
    return this.app.state;
  }

  /** Subscribes to the session's ticks (a few a second: the delta, the laps); returns the unsubscribe function. */
  onTick(fn: () => void): () => void {
    this.listeners.push(fn);
    return () => {
      const i = this.listeners.indexOf(fn);
      if (i >= 0) this.listeners.splice(i, 1);
    };
  }

  /** Replaces the ghost (an import) or removes it (null), and stores that. */
  setGhost(g: Ghost | null): void {
    this.ghost = g;
    // Mid-lap, the car is anywhere on the new ghost's path.
    this.matcher.lose();
    this.note = '';
    this.save();
    this.labelGhost();
    this.updateGhostCar();
    this.tick();
  }

  /** Detaches from the App. */
  dispose(): void {
    for (const fn of this.cleanups) fn();
    this.cleanups.length = 0;
  }

  /** The car is at step `k` of a recording now: drop the lap in progress. */
  private restartAt(k: number): void {
    this.steps = k;
    this.readCar(this.prev);
    this.timer.drop(this.prev);
    this.current.clear();
    this.deltaS = Number.NaN;
    this.labelGhost();
    this.updateGhostCar();
  }

  /** Writes the car's pose now and the time of the last step's end into `p`. */
  private readCar(p: TimedPose): void {
    const s = this.app.state;
    p.tS = this.steps * this.dtS;
    p.xM = s.xM;
    p.yM = s.yM;
    p.headingRad = s.headingRad;
    p.speedMps = Math.sqrt(s.vLongMps * s.vLongMps + s.vLatMps * s.vLatMps);
  }

  private readonly onStep = (): void => {
    const a = this.prev;
    const b = this.cur;
    this.steps++;
    this.readCar(b);
    const ev = this.timer.update(b);
    if ((ev & LAP_STARTED) !== 0) {
      // The old lap's samples up to the crossing; the new lap's from it.
      this.current.add(a, b, this.timer.lastEventS);
      if ((ev & LAP_FINISHED) !== 0) this.lapFinished();
      this.current.begin(this.timer.lastEventS);
      this.matcher.restart();
    }
    this.current.add(a, b);
    a.tS = b.tS;
    a.xM = b.xM;
    a.yM = b.yM;
    a.headingRad = b.headingRad;
    a.speedMps = b.speedMps;
  };

  /** A lap was finished: keep its trace as the last lap's, and as the ghost if it is the best. */
  private lapFinished(): void {
    const lap = this.timer.last!;
    const done = this.current;
    done.end();
    this.current = this.last;
    this.last = done;
    const g = this.ghost;
    const preset = this.app.presetId;
    if (!lap.valid || done.truncated || done.length < 2) return;
    if (g === null || g.presetId !== preset || lap.timeS < g.lapTimeS) {
      this.ghost = ghostFromTrace(done, preset, lap.timeS, lap.sectorsS);
      this.note = '';
      this.labelGhost();
      // Stored on the next tick, outside the physics step.
      this.savePending = true;
    }
  }

  private save(): void {
    this.savePending = false;
    if (!this.storage) return;
    if (!saveGhost(this.storage, this.ghost)) {
      this.note = 'The best lap could not be stored (local storage is full or switched off).';
    }
  }

  /**
   * Labels the ghost car: "Best lap", with its preset when that is not the car's; and gives it
   * the body of its preset's car.
   */
  private labelGhost(): void {
    const g = this.ghost;
    const preset = this.app.presetId;
    this.car.label = g === null || g.presetId === preset ? 'Best lap' : `Best lap (${g.presetId})`;
    if (g !== null && g.presetId !== this.bodyPreset) {
      this.bodyPreset = g.presetId;
      const cfg = compileConfig(presetParams(g.presetId));
      const dims = carDims(cfg);
      this.car.lengthM = cfg.wheelbaseM + dims.frontOverhangM + dims.rearOverhangM;
      this.car.widthM = dims.bodyWidthM;
    }
  }

  /** Places the ghost car at the current lap time (hidden when no lap runs or it has finished). */
  private updateGhostCar(): void {
    const g = this.ghost;
    this.car.visible =
      g !== null && this.timer.running && ghostPoseAt(g, this.currentLapS, this.car);
  }

  private onFrame(nowMs: number): void {
    this.updateGhostCar();
    if (nowMs - this.lastTickMs >= TICK_MS || nowMs < this.lastTickMs) {
      this.lastTickMs = nowMs;
      this.tick();
    }
  }

  /** Recomputes the delta, stores a new ghost, tells the listeners. */
  private tick(): void {
    if (this.savePending) this.save();
    const g = this.ghost;
    const s = this.app.state;
    this.deltaS =
      g !== null && this.timer.running
        ? this.currentLapS - this.matcher.timeAt(g, s.xM, s.yM)
        : Number.NaN;
    for (let i = 0; i < this.listeners.length; i++) this.listeners[i]!();
  }
}

/** The laps as the page's test hook shows them (`window.__sandbox.laps`). */
export interface LapsHook {
  /** Laps finished (valid or not). */
  readonly count: number;
  /** Lap time of the lap in progress, s (NaN when none runs). */
  readonly currentLapS: number;
  /** The last finished lap's time, s (NaN before one). */
  readonly lastLapS: number;
  /** The best valid lap's time this session, s (NaN before one). */
  readonly bestLapS: number;
  /** The best lap's sector times, s (NaN each before one). */
  readonly sectorsS: readonly [number, number, number];
  /** Whether the lap in progress still counts (false when none runs). */
  readonly valid: boolean;
  /** The ghost: whether it is on the track and its pose (m, m, rad), or null without one. */
  readonly ghost: {
    readonly shown: boolean;
    readonly xM: number;
    readonly yM: number;
    readonly headingRad: number;
    readonly lapTimeS: number;
    readonly presetId: string;
  } | null;
  /** The live delta to the ghost, s (negative: ahead; NaN without one). */
  readonly deltaS: number;
  /** The table of laps, oldest first. */
  table(): { timeS: number; sectorsS: number[]; valid: boolean; reason: string }[];
  /** Redraws of the track map so far. */
  readonly mapDraws: number;
}

/** The read-only hook of `session` (getters; nothing on it changes the laps). */
export function createLapsHook(session: LapSession, mapDraws: () => number): LapsHook {
  const t = session.timer;
  return Object.freeze({
    get count() {
      return t.laps.length;
    },
    get currentLapS() {
      return session.currentLapS;
    },
    get lastLapS() {
      return t.last?.timeS ?? Number.NaN;
    },
    get bestLapS() {
      return t.best?.timeS ?? Number.NaN;
    },
    get sectorsS(): [number, number, number] {
      const b = t.best;
      return b
        ? ([...b.sectorsS] as [number, number, number])
        : [Number.NaN, Number.NaN, Number.NaN];
    },
    get valid() {
      return t.currentValid;
    },
    get ghost() {
      const g = session.ghost;
      const c = session.ghostCar;
      return g
        ? {
            shown: session.ghostShown,
            xM: c.xM,
            yM: c.yM,
            headingRad: c.headingRad,
            lapTimeS: g.lapTimeS,
            presetId: g.presetId,
          }
        : null;
    },
    get deltaS() {
      return session.deltaS;
    },
    table() {
      return t.laps.map((l) => ({
        timeS: l.timeS,
        sectorsS: [...l.sectorsS],
        valid: l.valid,
        reason: l.reason,
      }));
    },
    get mapDraws() {
      return mapDraws();
    },
  } as LapsHook);
}
