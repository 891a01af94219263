/**
 * Scenario files: what the CLI runs and what the page records. Parsing checks every field
 * and throws a ValidationError naming the field, the value and the allowed range.
 *
 * {
 *   "preset": "corvette",
 *   "params": { "chassis": { "massKg": 1400 } },
 *   "initial": { "speed": 20, "gear": 4, "x": 0, "y": 0, "heading": 0 },
 *     (or "initial": { "snapshot": [1, …] }: a car's state as the engine's car.snapshot() gives
 *     it, from which the run continues exactly, wheel spins and yaw included)
 *   "controls": [ { "t": 0, "throttle": 1, "steer": 0.2, "gear": 4 } ],
 *   "test": { "holdSpeed": false },
 *   "duration": 10, "dt": 0.001
 * }
 */
import { DEFAULT_PRESET, PRESETS, findPreset, presetParams } from '../physics/presets';
import type { CarParams } from '../physics/schema';
import { compileConfig } from '../physics/config';
import { readSnapshot, snapshotScalar } from '../physics/snapshot';
import { DEFAULT_INITIAL, type InitialState } from '../physics/state';
import { createState } from '../physics/create-state';
import { DEFAULT_DT_S, MAX_DT_S, MIN_DT_S } from '../physics/step';
import {
  ValidationError,
  applyPatch,
  checkNumber,
  fail,
  isPlainObject,
  parseParamPatch,
} from '../physics/validate';

/** A change of controls at time `t`; fields left out keep their value. */
export interface ControlEvent {
  /** Time of the change, s: 0…MAX_DURATION_S, at or after the previous event's. */
  t: number;
  /** Throttle, 0…1. */
  throttle?: number;
  /** Brake pedal, 0…1. */
  brake?: number;
  /** Steering, −1…1 (× steering.maxAngleRad; + is left). */
  steer?: number;
  /** Handbrake, 0…1. */
  handbrake?: number;
  /** −1 reverse, 0 neutral, 1…n; applied at once (the automatic goes on from there). */
  gear?: number;
}

/**
 * A parsed, checked scenario (parseScenario): the car, where it starts, the driver's inputs over
 * time, and how long and with which step to run it (runScenario, ScenarioRun).
 */
export interface Scenario {
  /** The preset the car starts from: one of PRESETS' ids (default DEFAULT_PRESET). */
  presetId: string;
  /** The whole parameter set: the preset's, with the file's `params` patch applied and checked. */
  params: CarParams;
  /**
   * Where and how the car starts: speed within ±MAX_INITIAL_SPEED_MPS m/s, position within
   * ±MAX_POSITION_M m, heading within ±1000 rad; with a snapshot, its forward speed (for the rig).
   */
  initial: InitialState;
  /** The control changes, in order of time (t non-decreasing); each holds until the next. */
  controls: ControlEvent[];
  /**
   * A state to start from instead of `initial`'s pose (physics/snapshot.ts; its first number
   * the format version), or absent.
   */
  initialSnapshot?: readonly number[];
  /** Test rig: hold the forward speed at the initial speed. */
  holdSpeed: boolean;
  /** Length of the run, s: 0…MAX_DURATION_S (default DEFAULT_DURATION_S). */
  durationS: number;
  /** The fixed step, s: MIN_DT_S…MAX_DT_S (default DEFAULT_DT_S). */
  dtS: number;
}

/** Longest scenario, s (one hour). */
export const MAX_DURATION_S = 3600;
/** Default duration, s. */
export const DEFAULT_DURATION_S = 10;
/** |initial.speed| limit, m/s. */
export const MAX_INITIAL_SPEED_MPS = 150;
/** |x|, |y| limit of the start position, m. */
export const MAX_POSITION_M = 1e6;

const TOP_KEYS = ['preset', 'params', 'initial', 'controls', 'test', 'duration', 'dt'] as const;
const INITIAL_KEYS = ['speed', 'gear', 'x', 'y', 'heading', 'snapshot'] as const;
const CONTROL_KEYS = ['t', 'throttle', 'brake', 'steer', 'handbrake', 'gear'] as const;
const TEST_KEYS = ['holdSpeed'] as const;

function checkKeys(path: string, obj: Record<string, unknown>, allowed: readonly string[]): void {
  for (const k of Object.keys(obj)) {
    if (!allowed.includes(k)) {
      const p = path ? `${path}.${k}` : k;
      throw new ValidationError(p, `${p}: unknown field; expected one of ${allowed.join(', ')}`);
    }
  }
}

function checkGear(path: string, v: unknown, gearCount: number): number {
  const expected = `a whole number from -1 (reverse) to ${gearCount}`;
  if (typeof v !== 'number' || !Number.isInteger(v) || v < -1 || v > gearCount)
    fail(path, v, expected);
  return v;
}

const at = (parent: string, key: string): string => (parent ? `${parent}.${key}` : key);

/**
 * Parses an untrusted scenario object (from JSON). Every field is optional; see the module
 * comment for the shape. Errors name fields from the top of the file (`params.chassis.massKg`),
 * or from `name` when one is given.
 */
export function parseScenario(raw: unknown, name = ''): Scenario {
  if (!isPlainObject(raw)) fail(name || 'scenario', raw, 'a JSON object');
  checkKeys(name, raw, TOP_KEYS);

  let presetId = DEFAULT_PRESET;
  if (raw.preset !== undefined) {
    const ids = PRESETS.map((p) => `"${p.id}"`).join(', ');
    if (typeof raw.preset !== 'string' || !findPreset(raw.preset)) {
      fail(at(name, 'preset'), raw.preset, `one of ${ids}`);
    }
    presetId = raw.preset;
  }
  let params = presetParams(presetId);
  if (raw.params !== undefined) {
    params = applyPatch(
      params,
      parseParamPatch(raw.params, at(name, 'params')),
      at(name, 'params'),
    );
  }
  const gearCount = params.gearbox.ratios.length;

  const initial: InitialState = { ...DEFAULT_INITIAL };
  let snapshot: number[] | undefined;
  if (raw.initial !== undefined) {
    const p = at(name, 'initial');
    const ini = raw.initial;
    if (!isPlainObject(ini)) fail(p, ini, 'an object with speed, gear, x, y, heading');
    checkKeys(p, ini, INITIAL_KEYS);
    if (ini.speed !== undefined) {
      initial.speedMps = checkNumber(
        `${p}.speed`,
        ini.speed,
        -MAX_INITIAL_SPEED_MPS,
        MAX_INITIAL_SPEED_MPS,
        'm/s',
      );
    }
    if (ini.gear !== undefined) initial.gear = checkGear(`${p}.gear`, ini.gear, gearCount);
    if (ini.x !== undefined)
      initial.xM = checkNumber(`${p}.x`, ini.x, -MAX_POSITION_M, MAX_POSITION_M, 'm');
    if (ini.y !== undefined)
      initial.yM = checkNumber(`${p}.y`, ini.y, -MAX_POSITION_M, MAX_POSITION_M, 'm');
    if (ini.heading !== undefined) {
      initial.headingRad = checkNumber(`${p}.heading`, ini.heading, -1000, 1000, 'rad');
    }
    if (ini.snapshot !== undefined) {
      const others = INITIAL_KEYS.filter((k) => k !== 'snapshot' && ini[k] !== undefined);
      if (others.length > 0) {
        throw new ValidationError(
          `${p}.snapshot`,
          `${p}.snapshot: a snapshot is the whole start; leave out ${others.join(', ')}`,
        );
      }
      const snap = ini.snapshot;
      if (!Array.isArray(snap)) fail(`${p}.snapshot`, snap, 'a list of numbers (car.snapshot())');
      // Checked by reading it into a car of these parameters (its version, length, numbers).
      readSnapshot(snap as number[], createState(compileConfig(params)), `${p}.snapshot`);
      snapshot = (snap as number[]).slice();
      // The rig (test.holdSpeed) holds the speed the car starts with.
      initial.speedMps = snapshotScalar(snap as number[], 'vLongMps');
    }
  }

  let durationS = DEFAULT_DURATION_S;
  if (raw.duration !== undefined) {
    durationS = checkNumber(at(name, 'duration'), raw.duration, 0, MAX_DURATION_S, 's');
  }
  let dtS = DEFAULT_DT_S;
  if (raw.dt !== undefined) dtS = checkNumber(at(name, 'dt'), raw.dt, MIN_DT_S, MAX_DT_S, 's');

  const controls: ControlEvent[] = [];
  if (raw.controls !== undefined) {
    const p = at(name, 'controls');
    if (!Array.isArray(raw.controls)) fail(p, raw.controls, 'a list of control changes');
    let lastT = 0;
    raw.controls.forEach((ev: unknown, i) => {
      const q = `${p}[${i}]`;
      if (!isPlainObject(ev)) fail(q, ev, `an object with ${CONTROL_KEYS.join(', ')}`);
      checkKeys(q, ev, CONTROL_KEYS);
      const t = checkNumber(`${q}.t`, ev.t, 0, MAX_DURATION_S, 's');
      if (t < lastT) fail(`${q}.t`, t, `a time at or after the previous change (${lastT} s)`);
      lastT = t;
      const out: ControlEvent = { t };
      if (ev.throttle !== undefined)
        out.throttle = checkNumber(`${q}.throttle`, ev.throttle, 0, 1, '');
      if (ev.brake !== undefined) out.brake = checkNumber(`${q}.brake`, ev.brake, 0, 1, '');
      if (ev.steer !== undefined) out.steer = checkNumber(`${q}.steer`, ev.steer, -1, 1, '');
      if (ev.handbrake !== undefined) {
        out.handbrake = checkNumber(`${q}.handbrake`, ev.handbrake, 0, 1, '');
      }
      if (ev.gear !== undefined) out.gear = checkGear(`${q}.gear`, ev.gear, gearCount);
      controls.push(out);
    });
  }

  let holdSpeed = false;
  if (raw.test !== undefined) {
    const p = at(name, 'test');
    if (!isPlainObject(raw.test)) fail(p, raw.test, 'an object with holdSpeed');
    checkKeys(p, raw.test, TEST_KEYS);
    if (raw.test.holdSpeed !== undefined) {
      if (typeof raw.test.holdSpeed !== 'boolean')
        fail(`${p}.holdSpeed`, raw.test.holdSpeed, 'true or false');
      holdSpeed = raw.test.holdSpeed;
    }
  }

  return {
    presetId,
    params,
    initial,
    ...(snapshot !== undefined ? { initialSnapshot: snapshot } : {}),
    controls,
    holdSpeed,
    durationS,
    dtS,
  };
}
