/**
 * A car for a game (the engine package's `createCar`): the physics step with a fixed config, the
 * car's state, and what a game needs around them: validated parameter changes, a row of
 * telemetry, a snapshot to save and restore, the surface under each wheel, impulses from the
 * game's own collisions, and the events of the last step. Several cars step independently; a
 * step allocates nothing.
 */
import { CHANNEL_COUNT, writeSample } from '../physics/channels';
import { type CarConfig, compileConfig } from '../physics/config';
import { DEFAULT_PRESET, PRESETS, presetParams } from '../physics/presets';
import type { CarParams } from '../physics/schema';
import { type CarState, type Controls, type InitialState, MIN_WHEEL_GRIP } from '../physics/state';
import { createState } from '../physics/create-state';
import { MAX_DT_S, MIN_DT_S, step } from '../physics/step';
import { ValidationError, applyPatch, checkNumber, parseParamPatch } from '../physics/validate';
import { MAX_INITIAL_SPEED_MPS, MAX_POSITION_M } from '../sim/scenario';
import { type CarEvents, EventTracker, createEvents } from './events';
import { applyImpulse } from './impulse';
import { SNAPSHOT_LENGTH, readSnapshot, writeSnapshot } from '../physics/snapshot';

/** How `createCar` makes a car. */
export interface CreateCarOptions {
  /** A preset's id (PRESETS; default 'corvette'). */
  preset?: string;
  /** Changes from the preset, `{ group: { key: value } }` (listParams gives every key and range). */
  params?: unknown;
  /**
   * Where it starts: speed (m/s), gear, position (m) and heading (rad); or a `snapshot` of a car
   * (`car.snapshot()`), which it continues from exactly.
   */
  initial?: Partial<InitialState> & {
    /**
     * A car's state as `car.snapshot()` gave it (SNAPSHOT_LENGTH numbers, the first the format
     * version SNAPSHOT_VERSION), read into the new car: it is the whole start, and overwrites
     * what the other fields of `initial` set. A wrong version, length or number throws.
     */
    snapshot?: ArrayLike<number>;
  };
}

/** Wheel indices of `setWheelGrip` and the per-wheel events: FL, FR, RL, RR. */
export const WHEEL_INDEX = {
  /** Front left wheel, 0. */
  FL: 0,
  /** Front right wheel, 1. */
  FR: 1,
  /** Rear left wheel, 2. */
  RL: 2,
  /** Rear right wheel, 3. */
  RR: 3,
} as const;

/** The largest surface factor of `setWheelGrip`. */
export const MAX_WHEEL_GRIP = 2;

/**
 * One car of the sandbox's model for a game, made by `createCar`: its state, its compiled
 * parameters, `step(dtS, controls)`, validated parameter changes, a telemetry row, a snapshot
 * to save and restore, the surface under each wheel, impulses from the game's own collisions and
 * the events of the last step. Cars step independently; a step allocates nothing.
 */
export class Car {
  /** The car's state (read it; write it only through the methods, or restore a snapshot). */
  readonly state: CarState;
  /** What the last step did (flags; see events.ts). */
  readonly events: CarEvents = createEvents();
  private cfg: CarConfig;
  private readonly tracker: EventTracker;

  constructor(
    /** The preset the car was made from. */
    readonly presetId: string,
    params: CarParams,
    initial: CreateCarOptions['initial'] = {},
  ) {
    this.cfg = compileConfig(params);
    const { snapshot, ...start } = initial;
    this.state = createState(this.cfg, start);
    if (snapshot !== undefined) readSnapshot(snapshot, this.state, 'initial.snapshot');
    this.tracker = new EventTracker(this.state);
  }

  /** The compiled parameters the step runs on (replaced by `setParams`). */
  get config(): CarConfig {
    return this.cfg;
  }

  /** The parameters. */
  get params(): Readonly<CarParams> {
    return this.cfg.params;
  }

  /**
   * One step of `dtS` seconds (MIN_DT_S…MAX_DT_S) under `controls`: throttle, brake and
   * handbrake 0…1, steer −1…1 (+ left), and an optional gearRequest (−1 R, 0 N, 1…n) for this
   * step. Out-of-range controls are clamped; a step length out of range throws a RangeError.
   */
  step(dtS: number, controls: Controls): void {
    if (!(dtS >= MIN_DT_S && dtS <= MAX_DT_S))
      throw new RangeError(`step: dtS ${dtS} s is outside ${MIN_DT_S}…${MAX_DT_S} s`);
    step(this.state, controls, this.cfg, dtS);
    this.tracker.update(this.state, this.events);
  }

  /**
   * Changes parameters, `{ group: { key: value } }`: checked against the schema first, so a
   * bad value throws a ValidationError naming the field, the value and the allowed range, and
   * changes nothing. The car keeps its state.
   */
  setParams(patch: unknown): void {
    const next = applyPatch(this.cfg.params, parseParamPatch(patch));
    this.cfg = compileConfig(next);
  }

  /** Writes one row of CHANNELS (the CLI's channels, in its order) into `out` from `offset`. */
  sample(out: Float64Array, offset = 0): void {
    if (!(offset >= 0 && offset + CHANNEL_COUNT <= out.length) || !Number.isInteger(offset))
      throw new RangeError(
        `sample: ${CHANNEL_COUNT} channels from offset ${offset} do not fit an array of ${out.length}`,
      );
    writeSample(this.state, out, offset);
  }

  /** The state as a Float64Array whose first number is the format version (snapshot.ts). */
  snapshot(out?: Float64Array): Float64Array {
    return writeSnapshot(this.state, out ?? new Float64Array(SNAPSHOT_LENGTH));
  }

  /**
   * Puts the car back to a snapshot: stepping on is bit-identical to never having stopped. A
   * snapshot of another format or length, or with a number that is not finite, throws a
   * ValidationError and changes nothing.
   */
  restore(snapshot: ArrayLike<number>): void {
    readSnapshot(snapshot, this.state);
    this.tracker.reset(this.state);
  }

  /**
   * The surface under wheel `wheel` (0…3: FL, FR, RL, RR): a factor 0…2 on the tyres' friction
   * (1 the road; grass, ice or a puddle less), read by the next steps. 0 is taken as
   * MIN_WHEEL_GRIP (no friction at all would leave the tyre's slip undefined).
   */
  setWheelGrip(wheel: number, scale: number): void {
    if (!(wheel === 0 || wheel === 1 || wheel === 2 || wheel === 3))
      throw new ValidationError(
        'wheel',
        `setWheelGrip: wheel ${String(wheel)} is not allowed; expected 0 (FL), 1 (FR), 2 (RL) or 3 (RR)`,
      );
    const g = checkNumber('scale', scale, 0, MAX_WHEEL_GRIP, '');
    this.state.wheelGrip[wheel] = g > MIN_WHEEL_GRIP ? g : MIN_WHEEL_GRIP;
  }

  /**
   * A world-frame impulse (ix, iy) in N·s at the world point (atX, atY) in m, from the game's
   * own collisions: the body's velocity and yaw rate jump at once (impulse.ts).
   */
  applyImpulse(ix: number, iy: number, atX: number, atY: number): void {
    for (const [name, v] of [
      ['ix', ix],
      ['iy', iy],
      ['atX', atX],
      ['atY', atY],
    ] as const) {
      if (!Number.isFinite(v))
        throw new ValidationError(name, `applyImpulse: ${name} ${v} is not a finite number`);
    }
    applyImpulse(this.state, this.cfg, ix, iy, atX, atY);
  }
}

/** A car of a preset with changes, at a start or from a snapshot (see CreateCarOptions). */
export function createCar(options: CreateCarOptions = {}): Car {
  const preset = options.preset ?? DEFAULT_PRESET;
  if (!PRESETS.some((p) => p.id === preset))
    throw new ValidationError(
      'preset',
      `preset: "${preset}" is not allowed; expected one of ${PRESETS.map((p) => `"${p.id}"`).join(', ')}`,
    );
  let params = presetParams(preset);
  if (options.params !== undefined) params = applyPatch(params, parseParamPatch(options.params));
  const initial = options.initial ?? {};
  // The start's numbers, checked as a scenario's are (packages/car-physics-engine/src/sim/scenario.ts).
  const ranges = {
    speedMps: [-MAX_INITIAL_SPEED_MPS, MAX_INITIAL_SPEED_MPS, 'm/s'],
    xM: [-MAX_POSITION_M, MAX_POSITION_M, 'm'],
    yM: [-MAX_POSITION_M, MAX_POSITION_M, 'm'],
    headingRad: [-1000, 1000, 'rad'],
    gear: [-1, params.gearbox.ratios.length, ''],
  } as const;
  for (const [key, [min, max, unit]] of Object.entries(ranges)) {
    const v = (initial as Record<string, unknown>)[key];
    if (v !== undefined) checkNumber(`initial.${key}`, v, min, max, unit);
  }
  if (initial.gear !== undefined && !Number.isInteger(initial.gear))
    throw new ValidationError(
      'initial.gear',
      `initial.gear: ${initial.gear} is not a whole number`,
    );
  return new Car(preset, params, initial);
}
