/**
 * A guided lesson (docs/lessons.md): one chapter of the lecture, with a scripted drive whose
 * measurement stands beside the chapter's formula evaluated for the current setup. A lesson is
 * data: its text, its setup (the chapter's switches and a few parameters), its script, the
 * quantity it measures and the formula of its prediction.
 */
import type { CarParams, ParamPatch } from 'car-physics-engine';
import type { CarConfig, ControlEvent } from 'car-physics-engine/model';
import type { TelemetryTable } from './table';

/** A number with its unit. */
export interface Quantity {
  readonly value: number;
  readonly unit: string;
}

/** A lesson's prediction for a setup: the formula, typeset, and its value. */
export interface Prediction extends Quantity {
  /** The formula in TeX, with the symbols (`\Delta W = m a h / L`). */
  readonly tex: string;
  /** The same with the setup's numbers, in words and figures, for a line of text. */
  readonly text: string;
}

/** What the learner is asked to drive, checked from the telemetry. */
export interface LessonTask {
  readonly text: string;
  /** Whether a drive's telemetry completes the task. */
  check(t: TelemetryTable, cfg: CarConfig): boolean;
}

export interface Lesson {
  /** Stable id (`#lesson=<id>`, `--lesson <id>`). */
  readonly id: string;
  /** The chapter (the panel's chapter id, or 'drivetrain', 'aids'). */
  readonly chapter: string;
  readonly title: string;
  /** What the chapter adds and why, a few sentences. */
  readonly text: readonly string[];
  /** The key formula (TeX). */
  readonly formula: string;
  /** The setup of the demonstration, on top of the learner's: the chapter's switches and more. */
  readonly setup: ParamPatch;
  /** The demonstration: the car's start, its controls, its length, the speed rig. */
  readonly initial: { readonly speedMps: number; readonly gear: number };
  readonly script: readonly ControlEvent[];
  readonly durationS: number;
  readonly holdSpeed?: boolean;
  /**
   * The chart to watch (a chart id of src/telemetry/chart-series.ts, or a name where no chart
   * plots the effect) and the channels that show it, the first one a chart plots first (the
   * page highlights it).
   */
  readonly watch: { readonly chart: string; readonly channels: readonly string[] };
  /** The question, with the prediction and the measurement side by side. */
  readonly question: string;
  /**
   * The formula of the prediction, from the demonstration's parameters. Where the formula needs
   * a condition of the moment it is about (the load a wheel has, the yaw rate the car turns at),
   * it reads that from the demonstration's telemetry `t`, never the measured quantity itself.
   */
  predict(p: CarParams, cfg: CarConfig, t?: TelemetryTable): Prediction;
  /** The quantity the demonstration measures, from its telemetry. */
  measure(t: TelemetryTable, cfg: CarConfig): Quantity;
  /** How far apart they may be (`relative` of the prediction, or `absolute`), and why. */
  readonly tolerance: {
    readonly relative?: number;
    readonly absolute?: number;
    readonly why: string;
  };
  /** "Now you": a short drive on the same setup. */
  readonly task: LessonTask;
  /** "Try changing": one parameter, shown on a shadow car with the changed setup. */
  readonly tryChanging: {
    readonly key: string;
    readonly value: number | string | boolean;
    readonly text: string;
  };
}
