/**
 * Step stage 1: the wheel loads, and what each tyre can transmit at its load.
 */
import * as config from './config';
import type { CarConfig } from './config';
import * as magicFormula from './magic-formula';
import * as state from './state';
import type { CarState } from './state';

// Imports bound once to module constants (see step.ts).
const { FL, FR, RL, RR, WHEEL_COUNT, GRAVITY_MPS2 } = config;
const { writeStaticLoads } = state;
const { loadSensitiveMu } = magicFormula;

/**
 * Writes the wheel loads for the acceleration of the last step (lecture eq. 9–10):
 *   W_f = (c/L)·W − (h/L)·m·a_long,  W_r = W − W_f,
 * and per axle, left/right by the roll moment m_axle·a_lat·h = (W_right − W_left)·t/2:
 *   W_left = W_axle/2 − W_axle·a_lat·h/(g·t).
 * Loads are kept in [0, W_axle] (a wheel may lift; the total always equals W). The acceleration
 * is the previous step's (docs/model.md#errata-and-sources, erratum 9).
 */
export function writeLoads(s: CarState, cfg: CarConfig, out: Float64Array): void {
  const p = cfg.params;
  if (!p.model.weightTransfer) {
    writeStaticLoads(cfg, out);
    return;
  }
  const { massKg: m, cgToRearAxleM: c, cgHeightM: h, trackWidthM: t } = p.chassis;
  const w = cfg.weightN;
  const L = cfg.wheelbaseM;
  let front = (c / L) * w - (h / L) * m * s.accelLongMps2;
  // Stryker disable next-line EqualityOperator: at front = 0 or W the clamp gives the value it clamps (front = (c/L)·W − (h/L)·m·a is never −0: (c/L)·W ≥ +0)
  front = front < 0 ? 0 : front > w ? w : front;
  const rear = w - front;
  const lat = (s.accelLatMps2 * h) / (GRAVITY_MPS2 * t);
  let fl = front * (0.5 - lat);
  // Stryker disable next-line EqualityOperator: at fl = front both give the axle's load; at a zero load only its sign may differ (−0 from a lifted axle's 0·(0.5 − lat) with lat > 0.5, +0 with the mutant), which every reader (products, sums, comparisons; nothing divides by a load) takes as 0
  fl = fl < 0 ? 0 : fl > front ? front : fl;
  let rl = rear * (0.5 - lat);
  // Stryker disable next-line EqualityOperator: at rl = rear both give the axle's load; at a zero load only its sign may differ (−0 from 0·(0.5 − lat) with lat > 0.5, +0 with the mutant), which every reader (products, sums, comparisons; nothing divides by a load) takes as 0
  rl = rl < 0 ? 0 : rl > rear ? rear : rl;
  out[FL] = fl;
  out[FR] = front - fl;
  out[RL] = rl;
  out[RR] = rear - rl;
}

/**
 * Each tyre's friction limit at its load, N: μ_k·W on the lecture tyre, μ_k(F_z)·F_z with the
 * Magic Formula tyre's load sensitivity (magic-formula.ts loadSensitiveMu) when `mfTyre`, where
 * μ_k = μ·g_k is the road's friction times the surface factor under the wheel, `grip`
 * (s.wheelGrip; × 1 is exact, so the default surface changes no bit).
 */
export function writeFrictionLimits(
  cfg: CarConfig,
  mfTyre: boolean,
  loads: Float64Array,
  grip: Float64Array,
  out: Float64Array,
): void {
  const t = cfg.params.tyres;
  const mu = t.frictionCoefficient;
  if (mfTyre) {
    const ks = t.loadSensitivity;
    const z0 = t.nominalLoadN;
    // Stryker disable next-line EqualityOperator: the pass at k = 4 writes out[4], past the end of the 4-element Float64Array of friction limits, which a typed array ignores
    for (let k = 0; k < WHEEL_COUNT; k++) {
      const z = loads[k]!;
      out[k] = loadSensitiveMu(mu * grip[k]!, ks, z0, z) * z;
    }
  } else {
    // Stryker disable next-line EqualityOperator: the pass at k = 4 writes out[4], past the end of the 4-element Float64Array of friction limits, which a typed array ignores
    for (let k = 0; k < WHEEL_COUNT; k++) out[k] = mu * grip[k]! * loads[k]!;
  }
}
