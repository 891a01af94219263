/**
 * A car's state as one Float64Array (the engine's `car.snapshot()`): the format version first,
 * then every number of the state in a fixed order. Restoring it and stepping on is bit-identical
 * to never having stopped: the step reads nothing of a car but its state (tests/physics/
 * shared-context.test.ts), and every field of the state is here (tests/engine check the list
 * against the state the physics makes, so a new field cannot be left out unnoticed).
 */
import type { CarState } from './state';
import { ValidationError } from './validate';

/** The snapshot format's version, its first number. Bumped whenever the field list changes. */
export const SNAPSHOT_VERSION = 1;

/** The state's numbers, in snapshot order (CarState, physics/state.ts). */
const SCALARS = [
  'timeS',
  'xM',
  'yM',
  'headingRad',
  'vLongMps',
  'vLatMps',
  'yawRateRadps',
  'gear',
  'shiftHoldS',
  'accelLongMps2',
  'accelLatMps2',
  'engineOmegaRadps',
  'clutchShiftS',
  'clutchSlipRpm',
  'absActive',
  'tcsActive',
  'escActive',
  'engineRpm',
  'steerAngleRad',
  'throttle',
  'brake',
  'handbrake',
  'slipAngleFrontRad',
  'slipAngleRearRad',
  'driveForceN',
  'dragForceN',
  'rollingForceN',
] as const satisfies readonly (keyof CarState)[];

/** The state's arrays and their lengths, in snapshot order. */
const ARRAYS = [
  ['wheelOmegaRadps', 4],
  ['relaxedSlipRatio', 4],
  ['relaxedSlipTan', 2],
  ['wheelGrip', 4],
  ['wheelLoadN', 4],
  ['slipRatio', 4],
  ['tyreForceLongN', 4],
  ['tyreForceLatN', 4],
  ['gripDemand', 4],
  ['brakeTorqueNm', 4],
  ['driveTorqueNm', 4],
] as const satisfies readonly (readonly [keyof CarState, number])[];

/** Every state field the snapshot holds (for the test that checks it against the state). */
export const SNAPSHOT_FIELDS: readonly string[] = [...SCALARS, ...ARRAYS.map(([k]) => k)];

/** Numbers in a snapshot: the version, the scalars, the arrays. */
export const SNAPSHOT_LENGTH = 1 + SCALARS.length + ARRAYS.reduce((n, [, len]) => n + len, 0);

/** The value of scalar field `key` in a snapshot of this format. */
export function snapshotScalar(snap: ArrayLike<number>, key: (typeof SCALARS)[number]): number {
  return snap[1 + SCALARS.indexOf(key)]!;
}

/** Writes `s` into `out` (a fresh array when not given) and returns it. */
export function writeSnapshot(
  s: Readonly<CarState>,
  out: Float64Array = new Float64Array(SNAPSHOT_LENGTH),
): Float64Array {
  if (out.length < SNAPSHOT_LENGTH)
    throw new RangeError(
      `snapshot: the array holds ${out.length} numbers; it needs ${SNAPSHOT_LENGTH}`,
    );
  let i = 0;
  out[i++] = SNAPSHOT_VERSION;
  const r = s as unknown as Record<string, number | Float64Array>;
  for (const k of SCALARS) out[i++] = r[k] as number;
  for (const [k, n] of ARRAYS) {
    const a = r[k] as Float64Array;
    for (let j = 0; j < n; j++) out[i++] = a[j]!;
  }
  return out;
}

/**
 * Checks `snap` (its version, its length, every number finite, the gear a whole number) and
 * writes it into `s`. Throws a ValidationError naming what is wrong, with `s` unchanged.
 */
export function readSnapshot(snap: ArrayLike<number>, s: CarState, path = 'snapshot'): void {
  if (snap.length !== SNAPSHOT_LENGTH) {
    throw new ValidationError(
      path,
      `${path}: ${snap.length} numbers; a snapshot of format ${SNAPSHOT_VERSION} has ${SNAPSHOT_LENGTH}`,
    );
  }
  if (snap[0] !== SNAPSHOT_VERSION) {
    throw new ValidationError(
      `${path}[0]`,
      `${path}[0]: format version ${snap[0]} is not allowed; expected ${SNAPSHOT_VERSION}`,
    );
  }
  for (let i = 1; i < snap.length; i++) {
    const v = snap[i];
    // Stryker disable next-line ConditionalExpression: Number.isFinite is false for every non-number (it does not coerce), so the type test alone decides nothing
    if (typeof v !== 'number' || !Number.isFinite(v))
      throw new ValidationError(
        `${path}[${i}]`,
        `${path}[${i}]: ${String(v)} is not a finite number`,
      );
  }
  const gear = snap[1 + SCALARS.indexOf('gear')]!;
  if (!Number.isInteger(gear))
    throw new ValidationError(path, `${path}: the gear ${gear} is not a whole number`);
  let i = 1;
  const r = s as unknown as Record<string, number | Float64Array>;
  for (const k of SCALARS) r[k] = snap[i++]!;
  for (const [k, n] of ARRAYS) {
    const a = r[k] as Float64Array;
    for (let j = 0; j < n; j++) a[j] = snap[i++]!;
  }
}
