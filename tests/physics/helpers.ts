/** Shared helpers for the physics tests: build a car from a preset and a patch, and drive it. */
import {
  type CarConfig,
  compileConfig,
} from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import {
  type CarState,
  type Controls,
  type InitialState,
  copyState,
  kineticEnergyJ,
} from '../../packages/car-physics-engine/src/physics/state';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { stepHeld } from '../../packages/car-physics-engine/src/sim/rig';
import type { WheelSolve } from '../../packages/car-physics-engine/src/physics/tyre';
import {
  applyPatch,
  parseParamPatch,
} from '../../packages/car-physics-engine/src/physics/validate';

export const G = 9.81;

/**
 * An engine whose torques a test computes by hand: a curve of straight segments (1000 rpm
 * 300 N·m, 3000 rpm 400, 5000 rpm 350, 6000 rpm 300), idle 1000 rpm, redline 6000 rpm, 50 N·m of
 * engine braking at the redline, and the given spin inertia, kg·m² (the clutch's tests and the
 * engine's share it).
 */
export function segmentedEngine(inertiaKgM2: number): NonNullable<ParamPatch['engine']> {
  return {
    torqueCurve: [
      [1000, 300],
      [3000, 400],
      [5000, 350],
      [6000, 300],
    ],
    idleRpm: 1000,
    redlineRpm: 6000,
    brakingTorqueNm: 50,
    inertiaKgM2,
  };
}

/** A compiled car: a preset with a patch on top (validated like a scenario's params). */
export function car(preset: string, patch: ParamPatch = {}): CarConfig {
  return compileConfig(applyPatch(presetParams(preset), parseParamPatch(patch)));
}

export function start(cfg: CarConfig, init: Partial<InitialState> = {}): CarState {
  return createState(cfg, init);
}

export function controls(c: Partial<Controls> = {}): Controls {
  return { throttle: 0, brake: 0, steer: 0, handbrake: 0, ...c };
}

/** Cars put on the steady-speed rig by `held`, with their held speeds, m/s. */
const rigged = new WeakMap<CarState, number>();

/** Puts `s` on the steady-speed rig (packages/car-physics-engine/src/sim/rig.ts) at `speedMps`: `drive` then holds it. */
export function held(s: CarState, speedMps: number = s.vLongMps): CarState {
  rigged.set(s, speedMps);
  return s;
}

/**
 * Steps `s` for `seconds` at `dt` (on the rig if `held`); calls `each` after every step (return
 * true to stop).
 */
export function drive(
  s: CarState,
  cfg: CarConfig,
  c: Controls,
  seconds: number,
  dt = 0.001,
  each?: (s: CarState) => boolean | void,
): CarState {
  const n = Math.round(seconds / dt);
  const hold = rigged.get(s);
  for (let i = 0; i < n; i++) {
    if (hold === undefined) step(s, c, cfg, dt);
    else stepHeld(s, c, cfg, dt, hold);
    if (each?.(s) === true) break;
  }
  return s;
}

/** Every numeric field of the state (scalars and per-wheel arrays), for finiteness checks. */
export function stateNumbers(s: CarState): number[] {
  const out: number[] = [];
  for (const v of Object.values(s)) {
    if (typeof v === 'number') out.push(v);
    else if (v instanceof Float64Array) out.push(...v);
  }
  return out;
}

/**
 * An upper bound on the work the lateral track moment can do in one step, J. The lecture's
 * lateral force is a damper on its axle's slip angle (measured at the axle centre) but acts at
 * each wheel's contact patch (docs/model.md#errata-and-sources, erratum 6): it does the extra power
 * M_trk·r, M_trk = sin δ·Σ_front y_k·F_lat,k, which no integrator can take back. Everything
 * else in the dynamic step only dissipates; an energy test allows exactly this term, from the
 * front lateral forces and yaw rates reported before (`before`, a copy of the state) and after
 * the step (`s`).
 */
export function trackMomentWorkJ(
  before: CarState,
  s: CarState,
  cfg: CarConfig,
  steer: number,
  dt: number,
): number {
  const delta = Math.max(-1, Math.min(1, steer)) * cfg.params.steering.maxAngleRad;
  // Each front wheel's share on its own (no cancellation between left and right), with the
  // larger of its lateral forces before and after the step: the solve sees the forces of the
  // step's start, which the telemetry reports only approximately.
  let m = 0;
  for (let k = 0; k < 2; k++) {
    const f = Math.max(Math.abs(before.tyreForceLatN[k]!), Math.abs(s.tyreForceLatN[k]!));
    m += Math.abs(cfg.wheelYM[k]!) * f;
  }
  m *= Math.abs(Math.sin(delta));
  const r = Math.max(Math.abs(before.yawRateRadps), Math.abs(s.yawRateRadps));
  return 1.01 * dt * m * r;
}

/**
 * The largest kinetic energy gained in one step, J, beyond rounding and the track moment's
 * work (trackMomentWorkJ), over 900 steps of a throttle-off drive from `s` that steers to and
 * fro, brakes and pulls the handbrake now and then. A dynamic step that only dissipates gives 0.
 */
export function coastingEnergyGainJ(s: CarState, cfg: CarConfig, dt: number): number {
  let worst = 0;
  let e = kineticEnergyJ(s, cfg);
  const before = start(cfg);
  for (let i = 0; i < 900; i++) {
    const c = controls({
      steer: Math.sin(i / 20),
      brake: i % 200 < 50 ? 0.5 : 0,
      handbrake: i % 300 < 30 ? 1 : 0,
    });
    copyState(before, s);
    step(s, c, cfg, dt);
    const e2 = kineticEnergyJ(s, cfg);
    const allowed = trackMomentWorkJ(before, s, cfg, c.steer, dt);
    if (e2 > e * (1 + 1e-12) + 1e-9 + allowed) worst = Math.max(worst, e2 - e);
    e = e2;
  }
  return worst;
}

/**
 * A WheelSolve record (tyre.ts) for calling a wheel solver directly: every field NaN (false for
 * the switches, true for `held`), so that a test sets only what its solver reads and a field
 * read unset shows up as NaN; `fields` on top.
 */
export function wheelSolve(fields: Partial<WheelSolve>): WheelSolve {
  return {
    omegaRadps: NaN,
    groundSpeedMps: NaN,
    slipDenomMps: NaN,
    loadN: NaN,
    lateralDemand: NaN,
    driveNm: NaN,
    brakeNm: NaN,
    radiusM: NaN,
    inertiaPerStep: NaN,
    slipGain: NaN,
    mu: NaN,
    circle: false,
    slideBlend: false,
    patchLatMps: NaN,
    dt: NaN,
    omegaOutRadps: NaN,
    forceN: NaN,
    demand: NaN,
    slopeNPerMps: NaN,
    forceAtRestN: NaN,
    slopeAtRestNPerMps: NaN,
    held: true,
    slipAngleRad: NaN,
    frictionN: NaN,
    latSecantNPerRad: NaN,
    relaxLengthM: NaN,
    relaxSlip: NaN,
    floorMps: NaN,
    dampNsPerM: NaN,
    mfK: NaN,
    mfFc: NaN,
    mfCap: NaN,
    relaxQc: NaN,
    relaxGain: NaN,
    ...fields,
  };
}
