/**
 * The gearbox: selecting a gear, the automatic, and the engine rpm the wheels impose through
 * the gear (lecture: engine force; docs/model.md#errata-and-sources, erratum 3). The only module
 * that writes
 * `state.gear`. With engine inertia (clutch.ts) the engine's speed is its own and a shift opens
 * the clutch.
 */
import * as clutch from './clutch';
import * as config from './config';
import type { CarConfig } from './config';
import * as engine from './engine';
import * as stateData from './state';
import type { CarState } from './state';
import type { StepContext } from './step-context';

// Imports bound once to module constants (see step.ts).
const { WHEEL_COUNT } = config;
const { RADPS_TO_RPM } = engine;
const { engineSpins, writeSpinningRpm, openClutch, clutchEndStep } = clutch;

const { NO_GEAR_REQUEST } = stateData;
export { NO_GEAR_REQUEST };

/** The automatic waits this long after any shift before it shifts again, s (no hunting). */
export const AUTO_SHIFT_HOLD_S = 0.5;

/**
 * Writes the engine rpm that the driven wheels impose through the gear, floored at idle:
 * rpm = ω·x_g·x_d·60/(2π) (erratum 3), idle in neutral.
 */
export function writeEngineRpm(s: CarState, cfg: CarConfig): void {
  if (engineSpins(cfg)) {
    // An engine with inertia has a speed of its own (clutch.ts); the clutch's slip with it.
    writeSpinningRpm(s, cfg);
    return;
  }
  const idle = cfg.params.engine.idleRpm;
  const ratio = cfg.overallRatioByGear[s.gear + 1] ?? 0;
  let w = 0;
  for (let k = 0; k < WHEEL_COUNT; k++) w += cfg.driveShare[k]! * s.wheelOmegaRadps[k]!;
  const rpm = w * ratio * RADPS_TO_RPM;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: in neutral the rpm is ω̄·0·60/(2π) = ±0 (NaN for a spin that is not finite), never above idle (≥ 300 rpm), so idle either way; at rpm = idle both branches are the same number
  s.engineRpm = ratio !== 0 && rpm > idle ? rpm : idle;
  // The engine's speed follows, so that inertia switched on later starts from it.
  s.engineOmegaRadps = s.engineRpm / RADPS_TO_RPM;
  s.clutchSlipRpm = 0;
}

/** The automatic's hold after a shift, s: AUTO_SHIFT_HOLD_S, or a longer clutch's closing. */
function shiftHold(cfg: CarConfig): number {
  const t = cfg.params.gearbox.shiftTimeS;
  // Stryker disable next-line EqualityOperator: at t = AUTO_SHIFT_HOLD_S both branches are the same number
  return engineSpins(cfg) && t > AUTO_SHIFT_HOLD_S ? t : AUTO_SHIFT_HOLD_S;
}

/**
 * Selects `gear` (clamped to −1…n) at once, as a driver's shift or a scenario's gear control.
 * The rpm follows the wheels, so it jumps by x_g'/x_g (the lecture's rpm' = rpm·x_g'/x_g);
 * an engine with inertia keeps its speed, and the clutch opens and closes again over
 * gearbox.shiftTimeS (clutch.ts). Returns the gear selected.
 */
export function shiftTo(s: CarState, cfg: CarConfig, gear: number): number {
  const g = Math.max(-1, Math.min(cfg.gearCount, Math.trunc(gear)));
  if (g !== s.gear && engineSpins(cfg)) openClutch(s, cfg);
  s.gear = g;
  s.shiftHoldS = shiftHold(cfg);
  writeEngineRpm(s, cfg);
  return g;
}

/**
 * The end of a step's gearbox work: the automatic shifts on the rpm of the wheels' new spin
 * (up above `upshiftRpm`, down below `downshiftRpm` when the lower gear stays under the upshift
 * rpm, never twice within AUTO_SHIFT_HOLD_S), then the engine rpm follows; then the driver's
 * gear request of this step (x.gearRequest, from Controls.gearRequest), if any.
 */
export function stageGearbox(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  if (x.clutchOn) clutchEndStep(s, cfg, x);
  if (s.shiftHoldS > 0) s.shiftHoldS -= x.dt;
  if (p.model.drive === 'engine' && p.gearbox.autoShift && s.gear >= 1 && s.shiftHoldS <= 0) {
    let driven = 0;
    for (let k = 0; k < WHEEL_COUNT; k++) driven += cfg.driveShare[k]! * s.wheelOmegaRadps[k]!;
    const rpm = driven * cfg.overallRatioByGear[s.gear + 1]! * RADPS_TO_RPM;
    const g = s.gear;
    if (rpm > p.gearbox.upshiftRpm && g < cfg.gearCount) {
      if (x.clutchOn) openClutch(s, cfg);
      s.gear = g + 1;
      s.shiftHoldS = shiftHold(cfg);
    } else if (
      // Stryker disable next-line ConditionalExpression,EqualityOperator: g ≥ 1 here; in first gear the lower gear's ratio is ratios[−1], undefined, so its rpm is NaN and `NaN < upshiftRpm` is false: no downshift either way
      g > 1 &&
      rpm < p.gearbox.downshiftRpm &&
      (rpm * cfg.ratios[g - 2]!) / cfg.ratios[g - 1]! < p.gearbox.upshiftRpm
    ) {
      if (x.clutchOn) openClutch(s, cfg);
      s.gear = g - 1;
      s.shiftHoldS = shiftHold(cfg);
    }
  }
  writeEngineRpm(s, cfg);
  // The driver's selection, last: it overrides the automatic for this step.
  if (x.gearRequest !== NO_GEAR_REQUEST) shiftTo(s, cfg, x.gearRequest);
}
