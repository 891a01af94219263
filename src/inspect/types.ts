/**
 * The equation inspector's moment: one physics step, stage by stage in the order the step runs,
 * each formula with every symbol's number (docs: docs/page.md#the-equation-inspector).
 *
 * A formula's `expr` is a small machine-readable form of its right-hand side (expr.ts): numbers,
 * the terms' symbols, + − × ÷ (written + - * /), parentheses, and the functions sqrt, abs, min,
 * max, sign, atan, atan2, sin, cos. Evaluating it with the terms' values gives `result.value`
 * (to rounding): tests/inspect check that for every formula, with an evaluator of their own.
 */

/** One number of a formula: a term on its right-hand side, or its result. */
export interface InspectTerm {
  /** The symbol as `expr` writes it (an identifier: `W_f`, `a_x`, `mu`). */
  readonly symbol: string;
  /** The symbol typeset (TeX: `W_f`, `\mu`). */
  readonly tex: string;
  /**
   * What the number is: a parameter key (`chassis.cgHeightM`), a telemetry channel of this
   * step (`loadFL`, `slipRatioRL`), a channel of the step before, with `@prev` (`accelLong@prev`),
   * or a quantity of the step that has no channel, with `step.` (`step.groundSpeedFL`).
   */
  readonly key: string;
  /** The value, in `unit`. */
  readonly value: number;
  /** SI unit ('' for a pure number). */
  readonly unit: string;
  /** A few words on what it is. */
  readonly label: string;
}

/** One formula of a stage, as the step evaluates it. */
export interface InspectFormula {
  /** The formula typeset: symbols, then the numbers put in, then the result with its unit. */
  readonly tex: string;
  /** The right-hand side in the machine-readable form (expr.ts). */
  readonly expr: string;
  /** The left-hand side: what the formula computes. */
  readonly result: InspectTerm;
  /** Every symbol `expr` uses, once each. */
  readonly terms: readonly InspectTerm[];
  /** Where the formula comes from or why it is written so (a lecture equation, an erratum). */
  readonly note?: string;
}

/** One stage of the step. */
export interface InspectStage {
  /** Stable id (`loads`, `slip-angles`, `drive`, …). */
  readonly id: string;
  /**
   * The lecture chapter it belongs to, as the panel's chapter chooser names them
   * (`basic`, `weight-transfer`, `engine`, `slip-ratio`, `high-speed-curves`, `friction-circle`,
   * `magic-formula`), or `drivetrain` and `aids` beyond the lecture.
   */
  readonly chapter: string;
  /** The chapter's number in the inspector's order (1 … 7 the lecture's, 8 drivetrain, 9 aids). */
  readonly chapterNumber: number;
  readonly title: string;
  /** Whether the chapter's switch is on in this setup. */
  readonly active: boolean;
  /** For a chapter that is off: what the step does instead (its formulas follow). */
  readonly note?: string;
  readonly formulas: readonly InspectFormula[];
}

/** One moment: the step that ends at `timeS`. */
export interface InspectMoment {
  /** The simulated time at the end of the step, s. */
  readonly timeS: number;
  /** The step's length, s. */
  readonly dtS: number;
  readonly stages: readonly InspectStage[];
}
