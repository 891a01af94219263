/**
 * Coast-down (after SAE J2263, "Road Load Measurement Using Onboard Anemometry and Coastdown
 * Techniques"): from 120 km/h in neutral, nothing pressed, steering straight, down to 15 km/h;
 * the road load F = −m_eq·dv/dt fitted by least squares as F = A + B·v + C·v², with the
 * wheels' spin inertia in the equivalent mass m_eq = m + 4·I_w/r² (theory.ts equivalentMassKg;
 * J2263 likewise adds the rotating parts' inertia to the test mass).
 *
 * The speed is sampled every 0.1 s and differentiated by central differences (second order;
 * the model has no noise, so no smoothing is needed). J2263 fits its coefficients to the
 * speed–time record of repeated runs both ways on a real track; the model has no wind, no
 * grade and no scatter, so one run suffices. What the fit should recover: A = 0,
 * B = aero.rollingResistance (C_rr), C = aero.dragCoefficient (C_drag) (theory.ts).
 */
import type { Controls } from 'car-physics-engine';
import { type CarConfig, createState, neutralControls, step } from 'car-physics-engine/model';
import { polyFit, round, stepsPer } from './fit';
import { equivalentMassKg, roadLoadCoefficients } from './theory';
import { type LabRunHooks, NO_HOOKS } from './run-hooks';
import { LabError, type LabOutcome, type LabSetup } from './types';

/** Start and end speeds of the coast-down, m/s. */
export const COAST_FROM_MPS = 120 / 3.6;
export const COAST_TO_MPS = 15 / 3.6;
/** The longest coast-down, s. */
export const COAST_MAX_S = 1800;
/** Sampling interval of the speed record, s. */
export const COAST_SAMPLE_S = 0.1;

/** Why `cfg` cannot fly the coast-down, or undefined. */
export function cannotCoast(cfg: CarConfig): string | undefined {
  const { b, c } = roadLoadCoefficients(cfg);
  return b > 0 || c > 0
    ? undefined
    : 'no road load to measure: drag and rolling resistance are both off or 0';
}

/** Flies the coast-down on `cfg` at the setup's step. */
export function runCoastDown(
  setup: LabSetup,
  cfg: CarConfig,
  hooks: LabRunHooks = NO_HOOKS,
): LabOutcome {
  const why = cannotCoast(cfg);
  if (why) throw new LabError(`coastDown: ${why}`);
  const dt = setup.dtS;
  const s = createState(cfg, { speedMps: COAST_FROM_MPS, gear: 0 });
  const c: Controls = neutralControls();
  const every = stepsPer(COAST_SAMPLE_S, dt);
  const ts: number[] = [0];
  const vs: number[] = [s.vLongMps];
  const n = Math.ceil(COAST_MAX_S / dt);
  for (let i = 1; i <= n; i++) {
    step(s, c, cfg, dt);
    hooks.trace?.add(i * dt, s);
    if (i % every === 0) {
      // Progress: the share of the speed range coasted through.
      hooks.progress?.((COAST_FROM_MPS - s.vLongMps) / (COAST_FROM_MPS - COAST_TO_MPS));
      ts.push(i * dt);
      vs.push(s.vLongMps);
      if (s.vLongMps < COAST_TO_MPS) break;
    }
  }
  const mEq = equivalentMassKg(cfg);
  const speed: number[] = [];
  const force: number[] = [];
  for (let k = 1; k + 1 < vs.length; k++) {
    const v = vs[k]!;
    // Stryker disable next-line ConditionalExpression,LogicalOperator: never true: the record breaks at its first sample under COAST_TO_MPS, the last, which k + 1 < length leaves out, and falls from COAST_FROM_MPS at k = 0 (left out) under a road load > 0
    if (v < COAST_TO_MPS || v > COAST_FROM_MPS) continue;
    const dvdt = (vs[k + 1]! - vs[k - 1]!) / (ts[k + 1]! - ts[k - 1]!);
    speed.push(v);
    force.push(-mEq * dvdt);
  }
  const theory = roadLoadCoefficients(cfg);
  // Stryker disable next-line ArrayDeclaration: with [] the coefficients are undefined instead of NaN; Number.isFinite gives null and a + b·v + c·v² NaN either way
  let fit: number[] = [NaN, NaN, NaN];
  if (speed.length >= 3) fit = polyFit(speed, force, 2);
  const [a, b, cc] = fit as [number, number, number];
  // Series: the speed record, and the road load against speed with the fit beside it.
  const thin = Math.max(1, Math.ceil(speed.length / 400));
  const load: Record<string, number[]> = { speedKmh: [], forceN: [], fitN: [] };
  for (let k = 0; k < speed.length; k += thin) {
    const v = speed[k]!;
    load.speedKmh!.push(round(v * 3.6));
    load.forceN!.push(round(force[k]!));
    load.fitN!.push(round(a + b * v + cc * v * v));
  }
  const thinT = Math.max(1, Math.ceil(ts.length / 400));
  const record: Record<string, number[]> = { tS: [], speedKmh: [] };
  for (let k = 0; k < ts.length; k += thinT) {
    record.tS!.push(round(ts[k]!));
    record.speedKmh!.push(round(vs[k]! * 3.6));
  }
  return {
    results: {
      roadLoadA_N: Number.isFinite(a) ? a : null,
      roadLoadB_NsPerM: Number.isFinite(b) ? b : null,
      roadLoadC_Ns2PerM2: Number.isFinite(cc) ? cc : null,
      equivalentMassKg: mEq,
      coastTimeS: ts.at(-1)!,
    },
    theory: {
      roadLoadA_N: theory.a,
      roadLoadB_NsPerM: theory.b,
      roadLoadC_Ns2PerM2: theory.c,
    },
    series: { coast: record, roadLoad: load },
  };
}
