/**
 * A lesson on the page (docs/lessons.md): the open lesson and where the learner is in it, and
 * what each step asks of the driving session. DOM-free; the panel (./lessons-panel) shows it.
 *
 *     intro ──play──► demo ──the replay reaches its end──► question ──the learner drives──► task
 *                                                                                   │
 *                                             done ◄──task.check passes on the live telemetry
 *
 *  - play: the demonstration's scenario (the learner's preset and parameters with the lesson's
 *    setup on top, src/lessons/run.ts) runs headless once, as `npm run sim -- --lesson` runs it,
 *    for the prediction and the measurement; then it is loaded into the App as a recording, so
 *    the replay plays the same drive bit for bit (pause, scrub, inspect). A lesson on the
 *    steady-speed rig (`holdSpeed`), which the replay cannot play, only takes the lesson's setup
 *    and shows the numbers (`rig`).
 *  - the task: while it is open (question, task) and the car is driven live, every 10th step's
 *    channels go into a TelemetryTable (at most the last two minutes), checked every 25 rows;
 *    a new recording (a reset, a setup change) starts the table again. Closed, nothing listens
 *    to the steps.
 *  - try changing: a shadow car on the lesson's setup with one parameter changed
 *    (`change:group.key=value`), from the start of the demonstration.
 */
import {
  type CarParams,
  type CarState,
  CHANNEL_COUNT,
  type Controls,
  type Scenario,
} from 'car-physics-engine';
import { type CarConfig, writeSample } from 'car-physics-engine/model';
import { LESSONS, findLesson } from '../../lessons/catalogue';
import { type LessonResult, lessonScenario, runLesson } from '../../lessons/run';
import { TelemetryTable } from '../../lessons/table';
import type { Lesson, Quantity } from '../../lessons/types';
import { type SetupFile, setupToObject } from '../../setup/setup-codec';
import { setupOf } from '../../setup/setup-core';
import type { SetupStore } from '../../setup/setup-store';
import type { LessonProgress } from './lesson-progress';

/** Where the learner is in the open lesson. */
export type LessonStep = 'intro' | 'demo' | 'question' | 'task' | 'done';

/** The driving session as a lesson sees it (the App implements it). */
export interface LessonDriving {
  readonly cfg: CarConfig;
  readonly state: Readonly<CarState>;
  readonly replay: {
    readonly mode: 'live' | 'replay';
    readonly atEnd: boolean;
    seek(stepIndex: number): number;
  };
  readonly recording: { readonly epoch: number; readonly lengthSteps: number };
  readonly loop: { readonly options: { readonly dtS: number } };
  /** Loads a scenario as the recording and enters the replay, paused at step 0. */
  loadRecording(sc: Scenario, file: SetupFile): void;
  /** The car back at the start, live. */
  reset(): void;
  pause(): void;
  resume(): void;
  onStep(
    fn: (s: Readonly<CarState>, cfg: CarConfig, dtS: number, c: Readonly<Controls>) => void,
  ): () => void;
  onLoop(fn: (e: 'pause' | 'resume' | 'step') => void): () => void;
  onRecordingStart(fn: () => void): () => void;
}

/** The shadow cars as a lesson uses them (ShadowCars has it). */
export interface LessonShadows {
  /** Adds one on a setup choice; null when added, else why not. */
  add(choice: string): string | null;
}

/** What the hook's `state()` gives (docs/lessons.md). */
export interface LessonState {
  /** The open lesson's id, or null. */
  readonly id: string | null;
  /** 'closed' (the panel is closed), 'list' (no lesson open), or the open lesson's step. */
  readonly step: LessonStep | 'list' | 'closed';
  /** The prediction for the demonstration's setup, once played. */
  readonly prediction: Quantity | null;
  /** The demonstration's measurement, once played. */
  readonly measured: Quantity | null;
  /** The largest difference allowed, in the prediction's unit, and why it is not zero. */
  readonly tolerance: { readonly value: number; readonly why: string } | null;
  /** Whether the two agree within the tolerance (null before the demonstration). */
  readonly passed: boolean | null;
  /** Whether the lesson's task is done (now or before: local storage). */
  readonly done: boolean;
}

/** Every 10th physics step goes into the task's table (100 rows a second at 1 kHz). */
const TASK_EVERY_STEPS = 10;
/** The task is checked every 25 rows (a quarter of a second). */
const CHECK_EVERY_ROWS = 25;
/** The task's table keeps at most this many rows (two minutes), the newest half when full. */
const TASK_MAX_ROWS = 12_000;

/** The lessons on the page: one open at a time. */
export class LessonSession {
  private lessonValue: Lesson | null = null;
  private stepValue: LessonStep = 'intro';
  private resultValue: LessonResult | null = null;
  private demoEpoch = -1;
  private loading = false;
  /** The setup before a demonstration changed it, to go back to; null when there is none. */
  private before: { readonly presetId: string; readonly params: CarParams } | null = null;
  /** The store's version right after the lesson set its setup (−1: none). */
  private lessonVersion = -1;
  private messageValue = '';
  private table = new TelemetryTable();
  private rows: Float64Array[] = [];
  private readonly row = new Float64Array(CHANNEL_COUNT);
  private stepCount = 0;
  private taskOffs: (() => void)[] = [];
  private readonly listeners: (() => void)[] = [];
  private readonly offs: (() => void)[];

  constructor(
    private readonly app: LessonDriving,
    private readonly store: SetupStore,
    private readonly shadows: LessonShadows | null,
    readonly progress: LessonProgress,
  ) {
    this.offs = [app.onLoop(() => this.followDemo())];
  }

  /** Every lesson, in the catalogue's order. */
  get lessons(): readonly Lesson[] {
    return LESSONS;
  }

  /** The open lesson, or null. */
  get lesson(): Lesson | null {
    return this.lessonValue;
  }

  get step(): LessonStep {
    return this.stepValue;
  }

  /** The demonstration's prediction beside its measurement, once played (null before). */
  get result(): LessonResult | null {
    return this.resultValue;
  }

  /** Whether the open lesson runs on the steady-speed rig, which the replay cannot play. */
  get rig(): boolean {
    return this.lessonValue?.holdSpeed ?? false;
  }

  /** Whether the numbers shown were computed for the setup the page has now. */
  get resultCurrent(): boolean {
    return this.resultValue !== null && this.store.version === this.lessonVersion;
  }

  /** The last thing the session has to say (a refusal, a shadow added), or ''. */
  get message(): string {
    return this.messageValue;
  }

  /** Whether there is a setup from before a demonstration to go back to. */
  get canRestore(): boolean {
    return this.before !== null;
  }

  /** The rows the task has collected so far (for tests). */
  get taskRows(): number {
    return this.table.length;
  }

  /** Subscribes to every change of what the session shows; returns the unsubscribe function. */
  onChange(fn: () => void): () => void {
    this.listeners.push(fn);
    return () => {
      const i = this.listeners.indexOf(fn);
      if (i >= 0) this.listeners.splice(i, 1);
    };
  }

  /** Opens lesson `id` at its start; false (nothing changes) when there is no such lesson. */
  open(id: string): boolean {
    const lesson = findLesson(id);
    if (!lesson) return false;
    this.stopTask();
    this.lessonValue = lesson;
    this.stepValue = 'intro';
    this.resultValue = null;
    this.demoEpoch = -1;
    this.messageValue = '';
    this.emit();
    return true;
  }

  /** Closes the open lesson (back to the list); the setup stays as it is. */
  close(): void {
    this.stopTask();
    this.lessonValue = null;
    this.resultValue = null;
    this.messageValue = '';
    this.emit();
  }

  /**
   * Plays the open lesson's demonstration on the current preset and parameters: runs it headless
   * for the numbers, loads it into the replay and plays it (`fast`: jumps to its end at once, as
   * fast as the page can simulate it). Returns why not, or null.
   */
  play(fast = false): string | null {
    const lesson = this.lessonValue;
    if (!lesson) return 'No lesson is open.';
    const presetId = this.store.presetId;
    const base = this.store.params as CarParams;
    const dtS = this.app.loop.options.dtS;
    let sc: Scenario;
    let result: LessonResult;
    try {
      sc = lessonScenario(lesson, presetId, base, dtS);
      result = runLesson(lesson, presetId, base, dtS);
    } catch (e) {
      return this.say(
        `This lesson does not fit the current setup: ${e instanceof Error ? e.message : String(e)}`,
      );
    }
    this.stopTask();
    if (this.store.version !== this.lessonVersion || this.before === null) {
      this.before = { presetId, params: structuredClone(base) };
    }
    this.resultValue = result;
    this.messageValue = '';
    if (sc.holdSpeed) {
      // The replay cannot hold the speed: the lesson's setup for the task, and the numbers.
      this.store.apply(
        { kind: 'setup', setup: setupOf(presetId, sc.params) },
        'import',
        `The setup of the lesson “${lesson.title}”.`,
      );
      this.lessonVersion = this.store.version;
      this.toQuestion();
      return null;
    }
    this.loading = true;
    try {
      this.app.loadRecording(sc, setupToObject(setupOf(presetId, sc.params)));
    } catch (e) {
      return this.say(
        `The demonstration could not be loaded: ${e instanceof Error ? e.message : String(e)}`,
      );
    } finally {
      this.loading = false;
    }
    this.lessonVersion = this.store.version;
    this.demoEpoch = this.app.recording.epoch;
    this.stepValue = 'demo';
    this.emit();
    if (fast) this.app.replay.seek(this.app.recording.lengthSteps);
    else this.app.resume();
    return null;
  }

  /** "Now you": the car back at the start on the lesson's setup, live, for the task. */
  driveTask(): void {
    if (!this.lessonValue) return;
    if (this.stepValue === 'intro' || this.stepValue === 'demo') this.toQuestion();
    this.app.reset();
    this.app.resume();
  }

  /**
   * "Try changing": a shadow car on the lesson's setup with its parameter changed, and the
   * demonstration replayed from its start beside it. Returns why not, or null.
   */
  tryChanging(): string | null {
    const lesson = this.lessonValue;
    if (!lesson || !this.shadows) return 'No lesson is open.';
    const { key, value } = lesson.tryChanging;
    const why = this.shadows.add(`change:${key}=${String(value)}`);
    if (why) return this.say(why);
    this.messageValue = `Shadow car added: ${lesson.tryChanging.text}`;
    if (this.demoLoaded) {
      this.app.pause();
      this.app.replay.seek(0);
      this.app.resume();
    }
    this.emit();
    return null;
  }

  /** Back to the setup from before the demonstration (the panel's button). */
  restoreSetup(): void {
    const b = this.before;
    if (!b) return;
    this.before = null;
    this.lessonVersion = -1;
    this.store.apply(
      { kind: 'setup', setup: setupOf(b.presetId, b.params) },
      'import',
      'Back to your setup from before the lesson.',
    );
    this.messageValue = 'Your setup from before the lesson is back.';
    this.emit();
  }

  /** The hook's view (docs/lessons.md); `step` here is the open lesson's or 'list'. */
  snapshot(): LessonState {
    const r = this.resultValue;
    const lesson = this.lessonValue;
    return {
      id: lesson?.id ?? null,
      step: lesson ? this.stepValue : 'list',
      prediction: r ? { value: r.prediction.value, unit: r.prediction.unit } : null,
      measured: r ? { value: r.measured.value, unit: r.measured.unit } : null,
      tolerance: r ? { value: r.tolerance.value, why: r.tolerance.why } : null,
      passed: r ? r.passed : null,
      done: lesson ? this.progress.isDone(lesson.id) : false,
    };
  }

  /** Detaches from the App. */
  dispose(): void {
    this.stopTask();
    for (const off of this.offs) off();
    this.offs.length = 0;
    this.listeners.length = 0;
  }

  /** Whether the App still holds the demonstration's recording. */
  private get demoLoaded(): boolean {
    return this.demoEpoch >= 0 && this.app.recording.epoch === this.demoEpoch;
  }

  /** The demonstration ended (the replay at its end) or was left: on to the question. */
  private readonly followDemo = (): void => {
    if (this.loading || this.stepValue !== 'demo') return;
    const ended = this.app.replay.mode === 'replay' && this.app.replay.atEnd;
    if (ended || !this.demoLoaded) this.toQuestion();
  };

  private toQuestion(): void {
    this.stepValue = 'question';
    this.openTask();
    this.emit();
  }

  /** Starts collecting the live drive's telemetry for the task (once). */
  private openTask(): void {
    if (this.taskOffs.length > 0) return;
    this.clearTable();
    this.taskOffs.push(
      this.app.onStep(this.onStep),
      this.app.onRecordingStart(() => {
        if (!this.loading) this.clearTable();
      }),
    );
  }

  private stopTask(): void {
    for (const off of this.taskOffs) off();
    this.taskOffs.length = 0;
    this.clearTable();
  }

  private clearTable(): void {
    this.table = new TelemetryTable();
    this.rows = [];
    this.stepCount = 0;
  }

  private readonly onStep = (s: Readonly<CarState>, cfg: CarConfig): void => {
    if (this.app.replay.mode !== 'live') return;
    if (++this.stepCount % TASK_EVERY_STEPS !== 0) return;
    writeSample(s as CarState, this.row, 0);
    this.table.push(this.row);
    this.rows.push(this.row.slice());
    if (this.rows.length > TASK_MAX_ROWS) this.keepNewestHalf();
    if (this.stepValue === 'question') {
      this.stepValue = 'task';
      this.emit();
    }
    const lesson = this.lessonValue;
    if (!lesson || this.table.length < 2 || this.table.length % CHECK_EVERY_ROWS !== 0) return;
    if (lesson.task.check(this.table, cfg)) this.finish(lesson);
  };

  private keepNewestHalf(): void {
    this.rows = this.rows.slice(this.rows.length >> 1);
    this.table = new TelemetryTable();
    for (const r of this.rows) this.table.push(r);
  }

  private finish(lesson: Lesson): void {
    this.stopTask();
    const stored = this.progress.markDone(lesson.id);
    this.stepValue = 'done';
    this.messageValue = stored
      ? 'Done: the task is marked in your lessons.'
      : 'Done. (Local storage is unavailable: this is remembered only until the page closes.)';
    this.emit();
  }

  private say(text: string): string {
    this.messageValue = text;
    this.emit();
    return text;
  }

  private emit(): void {
    for (const fn of this.listeners.slice()) fn();
  }
}
