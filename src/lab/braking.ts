/**
 * Braking: from 100 km/h in neutral (no engine braking), full brake pedal at once, steering
 * straight, to rest. Measured: the stopping distance and the mean deceleration v₀²/(2·d) in g.
 * Theory: the tyres give at most μ·W, so the deceleration is at most μ·g, or what the brakes
 * can give when that is less (brakeCapacityG); the distance v₀²/(2·a). Drag and rolling
 * resistance shorten the real stop a little; a locked wheel on the Magic Formula tyre gives
 * less than its peak, and the brake balance may lock one axle before the other reaches μ.
 */
import type { Controls } from 'car-physics-engine';
import {
  type CarConfig,
  createState,
  GRAVITY_MPS2,
  neutralControls,
  step,
} from 'car-physics-engine/model';
import { KMH_100_MPS } from './acceleration';
import { SeriesRecorder, finiteOrNull, stepsPer } from './fit';
import { brakeCapacityG } from './theory';
import { type LabRunHooks, NO_HOOKS } from './run-hooks';
import { LabError, type LabOutcome, type LabSetup } from './types';

/** The longest braking run, s. */
export const BRAKING_MAX_S = 60;

/** Why `cfg` cannot fly the braking test, or undefined. */
export function cannotBrake(cfg: CarConfig): string | undefined {
  const p = cfg.params;
  if (p.model.brakes === 'torque' && p.brakes.maxTorqueNm <= 0) {
    return 'no brakes: brakes.maxTorqueNm is 0 (model.brakes "torque")';
  }
  if (p.model.brakes === 'constantForce' && p.brakes.constantForceN <= 0) {
    return 'no brakes: brakes.constantForceN is 0 (model.brakes "constantForce")';
  }
  return undefined;
}

/** Flies the braking test on `cfg` at the setup's step. */
export function runBraking(
  setup: LabSetup,
  cfg: CarConfig,
  hooks: LabRunHooks = NO_HOOKS,
): LabOutcome {
  const why = cannotBrake(cfg);
  if (why) throw new LabError(`braking: ${why}`);
  const dt = setup.dtS;
  const v0 = KMH_100_MPS;
  const s = createState(cfg, { speedMps: v0, gear: 0 });
  const c: Controls = { ...neutralControls(), brake: 1 };
  const rec = new SeriesRecorder(['tS', 'speedKmh', 'distanceM', 'decelG'], stepsPer(0.02, dt));
  rec.add(0, v0 * 3.6, 0, 0);
  let stopM: number | undefined;
  const n = Math.ceil(BRAKING_MAX_S / dt);
  for (let i = 1; i <= n; i++) {
    const vPrev = s.vLongMps;
    const xPrev = s.xM;
    step(s, c, cfg, dt);
    const v = s.vLongMps;
    rec.add(i * dt, v * 3.6, s.xM, -s.accelLongMps2 / GRAVITY_MPS2);
    hooks.trace?.add(i * dt, s);
    if (v <= 0) {
      // Stopped within this step: the distance where the speed reached 0 (the body's Coulomb
      // brake stops it exactly at 0, so this is its position; else interpolated).
      // Stryker disable next-line ConditionalExpression,EqualityOperator,ArithmeticOperator: the brakes are Coulomb friction (a body brake clamps the speed at 0, a wheel brake holds its wheel), so a straight stop in neutral ends on v = 0 exactly, never below (checked on every preset and brake model); the interpolation there gives s.xM to rounding
      stopM = v === 0 ? s.xM : xPrev + ((s.xM - xPrev) * vPrev) / (vPrev - v);
      break;
    }
  }
  const p = cfg.params;
  const limitG = Math.min(p.tyres.frictionCoefficient, brakeCapacityG(cfg));
  return {
    results: {
      stopFrom100M: finiteOrNull(stopM),
      meanDecelG: stopM === undefined ? null : (v0 * v0) / (2 * stopM) / GRAVITY_MPS2,
    },
    theory: {
      stopFrom100M: (v0 * v0) / (2 * limitG * GRAVITY_MPS2),
      meanDecelG: limitG,
      frictionLimitG: p.tyres.frictionCoefficient,
      brakeCapacityG: brakeCapacityG(cfg),
    },
    series: { stop: rec.done() },
  };
}
