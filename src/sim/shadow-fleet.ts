/**
 * Shadow cars: up to three cars that drive the driver's recorded controls live, each on a
 * setup of its own (docs/page.md#recording-a-drive). Each takes `step(state, controls, cfg, dtS)`
 * with the controls and the exact step length of the driver's step, so a shadow on the
 * driver's own setup takes bit-identically the same steps and never separates from it; a
 * shadow on another setup shows what that setup does with the same driving.
 *
 * Every shadow keeps its own keyframes (./keyframes) on the recording's step indices, so that a
 * replay's seek puts it where it was at that step. A shadow added in the middle of a drive
 * catches up: it drives the recording so far from the recording's start (`catchUp`), so it is
 * where that setup would be now had it been there from the start.
 *
 * Pure and DOM-free. `step` allocates nothing (a keyframe's first save clones one state, once
 * per 1000 steps per car; ./keyframes).
 */
import type { CarParams, CarState, Controls } from 'car-physics-engine';
import {
  type CarConfig,
  compileConfig,
  copyState,
  createState,
  type InitialState,
  neutralControls,
  step,
} from 'car-physics-engine/model';
import { cloneParams } from 'car-physics-engine/schema';
import { Keyframes } from './keyframes';

/** Most shadow cars at once. */
export const MAX_SHADOWS = 3;

/** What a shadow is asked to be. */
export interface ShadowSpec {
  /** Shown beside the car and in its row, e.g. "Hatchback" or "Current (copy)". */
  readonly label: string;
  /**
   * Where it came from: a setup choice (`preset:ID`, `current`, `chapter:ID`, `change:…`,
   * src/ui/lab/lab-setups.ts); the link writes it back.
   */
  readonly source: string;
  /** Id of the preset its setup is based on. */
  readonly presetId: string;
  /** Its whole parameter set (copied by `add`). */
  readonly params: Readonly<CarParams>;
}

/**
 * The recording a shadow follows (src/sim/drive-recording.ts's DriveRecording): where it
 * starts, each step's length and a cursor over each step's controls.
 */
export interface FollowedDrive {
  /** The start state of the recording. */
  readonly initialState: Readonly<InitialState>;
  /** The length of step `k`, s. */
  stepS(k: number): number;
  /** A reader of the recorded controls. */
  cursor(): { controlsAt(k: number, out: Controls): void };
}

/** One shadow car. */
export interface Shadow {
  readonly label: string;
  readonly source: string;
  readonly presetId: string;
  readonly params: Readonly<CarParams>;
  /** Its compiled config. */
  readonly cfg: CarConfig;
  /** Its state; the same object for the shadow's life. */
  readonly state: CarState;
  /** Its snapshots on the recording's step indices. */
  readonly keyframes: Keyframes;
}

/** The shadows following one driver. */
export class ShadowFleet {
  private readonly list: Shadow[] = [];
  private readonly stepControls: Controls = neutralControls();

  /** @param everySteps keyframe spacing, steps (≥ 1; the driver's replay uses the same). */
  constructor(private readonly everySteps?: number) {}

  /** The shadows, in the order they were added. */
  get shadows(): readonly Shadow[] {
    return this.list;
  }

  /** Number of shadows. */
  get size(): number {
    return this.list.length;
  }

  /** Whether another shadow can be added. */
  get full(): boolean {
    return this.list.length >= MAX_SHADOWS;
  }

  /**
   * Adds a shadow on `spec`'s setup at the start of `drive` and drives it through the
   * recording's first `steps` steps (the driver's step index now), so that it is where that
   * setup would be had it driven from the start. Throws a RangeError when the fleet is full
   * (MAX_SHADOWS); the config compiler's error for parameters that do not compile.
   */
  add(spec: ShadowSpec, drive: FollowedDrive, steps: number): Shadow {
    if (this.full) {
      throw new RangeError(`shadow cars: already ${MAX_SHADOWS}, the most there can be`);
    }
    const params = cloneParams(spec.params as CarParams);
    const cfg = compileConfig(params);
    const from = drive.initialState;
    const shadow: Shadow = {
      label: spec.label,
      source: spec.source,
      presetId: spec.presetId,
      params,
      cfg,
      state: createState(cfg, from),
      keyframes: new Keyframes(this.everySteps),
    };
    shadow.keyframes.offer(0, shadow.state);
    catchUp(shadow, drive, 0, steps, this.stepControls);
    this.list.push(shadow);
    return shadow;
  }

  /** Removes the shadow at `index` (0-based); returns whether there was one. */
  remove(index: number): boolean {
    if (!(index >= 0 && index < this.list.length)) return false;
    this.list.splice(index, 1);
    return true;
  }

  /** Removes every shadow. */
  clear(): void {
    this.list.length = 0;
  }

  /**
   * Steps every shadow with the driver's `controls` (gear request included) and step length
   * `dtS`, s; `stepIndex` is the recording's step index after the step (keyframes are offered
   * there). Allocates nothing.
   */
  step(controls: Readonly<Controls>, dtS: number, stepIndex: number): void {
    const list = this.list;
    for (let k = 0; k < list.length; k++) {
      const sh = list[k]!;
      step(sh.state, controls as Controls, sh.cfg, dtS);
      sh.keyframes.offer(stepIndex, sh.state);
    }
  }

  /**
   * Puts every shadow where it is after `stepIndex` steps of the recording (the driver's
   * replay restored the driver there, a keyframe index): its snapshot there, or, for a shadow
   * that has none there (added in a replay, after that step), its last one before it driven on
   * to `stepIndex` through `drive` (without `drive`: left at that last one).
   */
  seek(stepIndex: number, drive?: FollowedDrive): void {
    for (const sh of this.list) {
      const j = sh.keyframes.before(stepIndex);
      if (j < 0) continue;
      sh.keyframes.restore(j, sh.state);
      if (j < stepIndex && drive) catchUp(sh, drive, j, stepIndex, this.stepControls);
    }
  }

  /**
   * A new recording starts from `from` (a reset, a loaded recording, a setup change): every
   * shadow starts again there, as createState(its config, from), and forgets its snapshots.
   */
  restart(from: Readonly<InitialState>): void {
    for (const sh of this.list) {
      copyState(sh.state, createState(sh.cfg, from));
      sh.keyframes.clear();
      sh.keyframes.offer(0, sh.state);
    }
  }
}

/**
 * Drives `shadow` from step `from` to step `to` of `drive` as the page took them (each step's
 * controls and length from the recording), offering keyframes on the way. `c` is scratch.
 */
function catchUp(
  shadow: Shadow,
  drive: FollowedDrive,
  from: number,
  to: number,
  c: Controls,
): void {
  const cursor = drive.cursor();
  for (let k = from; k < to; k++) {
    cursor.controlsAt(k, c);
    step(shadow.state, c, shadow.cfg, drive.stepS(k));
    shadow.keyframes.offer(k + 1, shadow.state);
  }
  Object.assign(c, neutralControls());
}
