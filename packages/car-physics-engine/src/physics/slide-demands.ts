/**
 * Step stage 4a (with the lecture tyre and the friction circle): the lateral demands of wheels
 * past their peak, turned towards their sliding velocity before the wheels are solved
 * (slide.ts has the model and the weight).
 */
import * as config from './config';
import type { CarConfig } from './config';
import * as slide from './slide';
import type { CarState } from './state';
import type { StepContext } from './step-context';

// Imports bound once to module constants (see step.ts).
const { WHEEL_COUNT } = config;
const { slideWeight } = slide;

/**
 * The lecture tyre's lateral demands blended towards the sliding direction, before the wheels
 * are solved (wheels.ts stageWheels). Its force is μ·W·(s_x, s_y)/max(1, |s|) with
 * s_x = a·u, a = C_t/(max(|v|, floor)·μ), u = ω·r − v the slip velocity; the sliding direction
 * (u, v_across) is then (s_x, a·v_across), so the blend is on the lateral demand alone:
 *
 *   s_y' = (1 − w)·s_y + w·a·v_across,
 *
 * v_across the wheel's own patch velocity across it (x.patchLat), w from the wheel's combined
 * demand of the last step (s.gripDemand, a step's lag that keeps a single solve per wheel and
 * the axle solves of differential.ts on the same law). x.lateralDemand[k] becomes s_y', and
 * x.slideRatio[k] = s_y'/s_y ≥ 0 scales the lateral force in stageLateral, so that
 * F_y = −μ·W·s_y'/max(1, |s|); x.slideOn[k] is 1 where that applies. With w = 0 (the last step
 * below the peak) nothing is touched: the step is bit for bit the one without the blend.
 */
export function slideDemands(s: CarState, cfg: CarConfig, x: StepContext): void {
  const t = cfg.params.tyres;
  const floor = t.slipSpeedFloorMps;
  const ct = t.tractionStiffness;
  const mu = t.frictionCoefficient;
  const grip = s.wheelGrip;
  const demand = s.gripDemand;
  const lateral = x.lateralDemand;
  // Stryker disable next-line EqualityOperator: demand[4] is undefined, slideWeight(undefined) is 0 and the extra pass stops at the continue
  for (let k = 0; k < WHEEL_COUNT; k++) {
    const sw = slideWeight(demand[k]!);
    if (sw === 0) continue;
    const sy = lateral[k]!;
    if (!(sy > 1e-12 || sy < -1e-12)) continue;
    const gs = x.groundSpeed[k]!;
    // Stryker disable next-line EqualityOperator: at |v| = floor both branches are the floor
    const d = gs > floor ? gs : gs < -floor ? -gs : floor;
    // a·v_across with a = C_t/(d·μ_k), as wheels.ts forms a: (C_t/μ_k)/d differs by rounding
    // only (μ_k = μ·g_k, the surface's).
    const slideSy = (ct / (mu * grip[k]!) / d) * x.patchLat[k]!;
    const blended = (1 - sw) * sy + sw * slideSy;
    const ratio = blended / sy;
    lateral[k] = blended;
    // Stryker disable next-line EqualityOperator: at a ratio of ±0 it writes −0 or 0 instead of 0, which scales a stiffness to a zero all the same (compared and added as 0)
    x.slideRatio[k] = ratio > 0 ? ratio : 0;
    x.slideOn[k] = 1;
  }
}
