/**
 * Which moment the equation inspector shows, and the last one it computed
 * (docs/page.md#the-equation-inspector). The step is the car's (`recording.stepCount`: the last
 * step driven when paused
 * live, the replay's position in a replay) or, while the charts' time cursor is on a sample, the
 * step of the recording that ends nearest that sample's time. Its moment is re-simulated from the
 * replay's keyframes as ./recorded-moment.ts does (the last keyframe before the step, then the
 * recorded controls and step lengths on a copy of the car) and kept until the step, the recording
 * or the car's setup changes, so a cursor that stays on one step costs nothing more. A cursor
 * moving forward in time goes on from the copy where the last moment left it instead of from the
 * keyframe (the same steps from the same state: the same numbers, bit for bit). DOM-free.
 */
import type { CarState } from 'car-physics-engine';
import { type CarConfig, createState, neutralControls, step } from 'car-physics-engine/model';
import type { DriveRecording } from '../sim/drive-recording';
import type { Keyframes } from '../sim/keyframes';
import { inspectStep } from './moment';
import { stepAtTime } from './recorded-moment';
import type { InspectMoment } from './types';

/** What the moments are taken from (the App has all of it). */
export interface MomentSource {
  /** The compiled setup the recording is driven on. */
  readonly cfg: CarConfig;
  /** The car now: the state after `recording.stepCount` steps (for the charts' clock). */
  readonly state: Readonly<CarState>;
  readonly recording: DriveRecording;
  readonly replay: { readonly keyframes: Keyframes };
}

/** The moment shown and the step it is of. */
export class MomentFollower {
  private scratch: CarState | null = null;
  private scratchCfg: CarConfig | null = null;
  /** The scratch car is the state after this many steps of recording `scratchEpoch` (−1: none). */
  private scratchStep = -1;
  private scratchEpoch = -1;
  private readonly controls = neutralControls();
  private stepsValue = 0;
  private shownEpoch = -1;
  private shownStep = -1;
  private shownCfg: CarConfig | null = null;
  private momentValue: InspectMoment | null = null;
  private computed = 0;

  constructor(private readonly source: MomentSource) {}

  /**
   * The step to show for the charts' cursor at simulated time `cursorTimeS`, s (NaN: no cursor):
   * the car's step without a cursor; with one, the step of the recording whose end is nearest,
   * or 0 when the time lies before the recording (the charts still show the drive before a
   * setup change). 0 also means "no step yet" (just reset).
   */
  stepFor(cursorTimeS: number): number {
    const rec = this.source.recording;
    if (!Number.isFinite(cursorTimeS)) return rec.stepCount;
    // The charts' clock is the car's (state.timeS, which a setup change does not restart); the
    // recording's starts at its step 0. The car is at step stepCount on both.
    const offsetS = this.source.state.timeS - rec.timeAt(rec.stepCount);
    const t = cursorTimeS - offsetS;
    if (rec.lengthSteps === 0 || t < rec.timeAt(0) - rec.stepS(0) / 2) return 0;
    return stepAtTime(rec, t);
  }

  /**
   * The moment of step `n` of the recording (1 … lengthSteps), or null for none (0, or no
   * keyframe before it). Computed again only when `n`, the recording (its epoch) or the setup
   * changed since the last call.
   */
  momentAt(n: number): InspectMoment | null {
    const src = this.source;
    const rec = src.recording;
    const cfg = src.cfg;
    if (n === this.shownStep && rec.epoch === this.shownEpoch && cfg === this.shownCfg) {
      return this.momentValue;
    }
    this.shownStep = n;
    this.shownEpoch = rec.epoch;
    this.shownCfg = cfg;
    this.computed++;
    this.momentValue = this.simulate(n);
    return this.momentValue;
  }

  /** recordedMoment (./recorded-moment.ts) of step n, going on from the scratch car when it can. */
  private simulate(n: number): InspectMoment | null {
    const src = this.source;
    const rec = src.recording;
    const cfg = src.cfg;
    if (!(n >= 1 && n <= rec.lengthSteps) || !Number.isInteger(n)) return null;
    const keys = src.replay.keyframes;
    const j = keys.before(n - 1);
    if (j < 0) return null;
    if (this.scratchCfg !== cfg || this.scratch === null) {
      this.scratch = createState(cfg);
      this.scratchCfg = cfg;
      this.scratchStep = -1;
    }
    const s = this.scratch;
    let k = this.scratchStep;
    // Go on from the scratch car if it is on this recording between the keyframe and step n − 1.
    if (!(this.scratchEpoch === rec.epoch && k >= j && k <= n - 1)) {
      keys.restore(j, s);
      k = j;
    }
    const cursor = rec.cursor();
    const c = this.controls;
    for (; k < n - 1; k++) {
      cursor.controlsAt(k, c);
      step(s, c, cfg, rec.stepS(k));
      this.stepsValue++;
    }
    this.scratchStep = n - 1;
    this.scratchEpoch = rec.epoch;
    cursor.controlsAt(n - 1, c);
    return inspectStep(cfg, s, c, rec.stepS(n - 1));
  }

  /** Steps re-simulated so far (a probe for tests: a cursor moving forward re-simulates the gap). */
  get simulatedSteps(): number {
    return this.stepsValue;
  }

  /** The step of the last `momentAt` (−1 before the first). */
  get step(): number {
    return this.shownStep;
  }

  /** The last moment computed (null before the first, or when its step had none). */
  get moment(): InspectMoment | null {
    return this.momentValue;
  }

  /** How many moments were computed (a probe for tests: a cursor on one step computes one). */
  get computedCount(): number {
    return this.computed;
  }

  /** Forgets the moment, so that the next `momentAt` computes it again. */
  invalidate(): void {
    this.shownStep = -1;
  }
}
