/**
 * A lesson's demonstration, headless: the learner's setup with the lesson's switches, its
 * scripted drive through the same runner as `npm run sim`, its measurement beside its prediction
 * (`npm run sim -- --lesson <id> [SETUP.json]`; the page plays the same drive through the replay).
 */
import { type CarParams, DEFAULT_DT_S, runScenario, type Scenario } from 'car-physics-engine';
import { compileConfig, DEFAULT_INITIAL } from 'car-physics-engine/model';
import { applyPatch } from 'car-physics-engine/schema';
import { TelemetryTable } from './table';
import type { Lesson, Prediction, Quantity } from './types';

/** What a lesson's demonstration gives. */
export interface LessonResult {
  readonly id: string;
  readonly chapter: string;
  readonly title: string;
  readonly question: string;
  readonly prediction: Prediction;
  readonly measured: Quantity;
  /** The largest difference allowed, in the prediction's unit, and why it is not zero. */
  readonly tolerance: { readonly value: number; readonly why: string };
  /** |measured − predicted| ≤ tolerance. */
  readonly passed: boolean;
}

/** The demonstration's scenario: the learner's parameters with the lesson's setup on top. */
export function lessonScenario(
  lesson: Lesson,
  presetId: string,
  base: CarParams,
  dtS = DEFAULT_DT_S,
): Scenario {
  const params = applyPatch(base, lesson.setup, `lesson ${lesson.id}`);
  const gear = Math.min(lesson.initial.gear, params.gearbox.ratios.length);
  return {
    presetId,
    params,
    initial: { ...DEFAULT_INITIAL, speedMps: lesson.initial.speedMps, gear },
    controls: lesson.script.map((e) => ({ ...e })),
    holdSpeed: lesson.holdSpeed ?? false,
    durationS: lesson.durationS,
    dtS,
  };
}

/** Runs the demonstration and sets its measurement beside the prediction. */
export function runLesson(
  lesson: Lesson,
  presetId: string,
  base: CarParams,
  dtS = DEFAULT_DT_S,
): LessonResult {
  const sc = lessonScenario(lesson, presetId, base, dtS);
  const table = new TelemetryTable();
  runScenario(sc, 1, (row) => table.push(row));
  const cfg = compileConfig(sc.params);
  const prediction = lesson.predict(sc.params, cfg, table);
  const measured = lesson.measure(table, cfg);
  return judge(lesson, prediction, measured);
}

/** The tolerance of `lesson` for `prediction`, and whether `measured` is within it. */
export function judge(lesson: Lesson, prediction: Prediction, measured: Quantity): LessonResult {
  const t = lesson.tolerance;
  const tol = Math.max(t.absolute ?? 0, (t.relative ?? 0) * Math.abs(prediction.value));
  const passed =
    Number.isFinite(measured.value) && Math.abs(measured.value - prediction.value) <= tol;
  return {
    id: lesson.id,
    chapter: lesson.chapter,
    title: lesson.title,
    question: lesson.question,
    prediction,
    measured,
    tolerance: { value: tol, why: t.why },
    passed,
  };
}
