/** Parameter groups of the powertrain: engine, gearbox and drivetrain (schema.ts). */
import { bool, choice, num, type ParamSpec, type ListSpec, type CurveSpec } from './schema-spec';

/**
 * The LS1 V8 torque curve of the Corvette C5, [rpm, N·m], read off the chart in Monster's
 * tutorial (±3 N·m).
 */
export const LS1_TORQUE_CURVE: readonly (readonly [number, number])[] = [
  [1000, 393],
  [1500, 418],
  [2000, 435],
  [2500, 445],
  [3000, 454],
  [3500, 464],
  [4000, 476],
  [4250, 478],
  [4500, 476],
  [5000, 469],
  [5500, 442],
  [5750, 401],
  [5900, 393],
];

export const POWERTRAIN_GROUPS = {
  /**
   * The engine: its full-throttle torque curve, idle and redline, engine braking, its spin inertia
   * (beyond the lecture) and the constant-force model's drive force (model.drive).
   */
  engine: {
    /**
     * Full-throttle engine torque against rpm, linearly interpolated, held flat beyond the ends.
     * Points [rpm, N·m] with strictly increasing rpm in 0…20000 and torque in 0…5000 N·m, 2…64
     * points; default LS1_TORQUE_CURVE (validate.ts checks all of it).
     */
    torqueCurve: {
      kind: 'curve',
      label: 'torque curve',
      unit: 'N·m',
      xUnit: 'rpm',
      yUnit: 'N·m',
      default: LS1_TORQUE_CURVE,
      xMin: 0,
      xMax: 20000,
      yMin: 0,
      yMax: 5000,
      minPoints: 2,
      maxPoints: 64,
    } satisfies CurveSpec as CurveSpec,
    /**
     * The engine never turns slower than this (the clutch slips below it). Range 300…3000 rpm,
     * default 1000 (UI step 10). Must be below redlineRpm (validate.ts).
     */
    idleRpm: num('idle rpm', 'rpm', 1000, 300, 3000, 10),
    /**
     * The rev limiter cuts the throttle over the last 100 rpm below this. Range 1000…20000 rpm,
     * default 6000 (UI step 10). Must be above idleRpm (validate.ts).
     */
    redlineRpm: num('redline rpm', 'rpm', 6000, 1000, 20000, 10),
    /**
     * Engine drag torque off throttle at the redline, falling linearly to zero at idle. Range
     * 0…1000 N·m, default 50 (UI step 1).
     */
    brakingTorqueNm: num('engine braking', 'N·m', 50, 0, 1000, 1),
    /**
     * Engine and flywheel spin inertia, beyond the lecture: 0 keeps the lecture’s engine, whose rpm
     * follows the wheels; above 0 the engine spins on its own and drives the gearbox through a
     * clutch (TORCS and Speed Dreams cars use 0.1–0.2; a V8 with its flywheel ≈ 0.2–0.3). Acts with
     * the engine drive and slip-ratio wheels. Range 0…2 kg·m², default 0 (UI step 0.01).
     */
    inertiaKgM2: num('engine inertia', 'kg·m²', 0, 0, 2, 0.01),
    /**
     * Drive force at full throttle in the "constantForce" drive model (lecture chapter 1). Range
     * 0…50000 N, default 5000 (UI step 10).
     */
    constantForceN: num('constant drive force', 'N', 5000, 0, 50000, 10),
  },
  /**
   * The gearbox: forward and reverse ratios, the final drive, the efficiency, the clutch and the
   * shift time (with engine inertia), and the automatic.
   */
  gearbox: {
    /**
     * Forward gear ratios x_g, first gear first. Dimensionless, each 0.1…10, 1…10 gears; default
     * [2.66, 1.78, 1.3, 1.0, 0.74, 0.5] (the lecture's Corvette C5).
     */
    ratios: {
      kind: 'list',
      label: 'gear ratios',
      unit: '',
      default: [2.66, 1.78, 1.3, 1.0, 0.74, 0.5],
      min: 0.1,
      max: 10,
      minLength: 1,
      maxLength: 10,
    } satisfies ListSpec as ListSpec,
    /** Ratio of the reverse gear. Dimensionless, range 0.1…10, default 2.9 (UI step 0.01). */
    reverseRatio: num('reverse ratio', '', 2.9, 0.1, 10, 0.01),
    /** Final drive ratio. Dimensionless, range 0.5…10, default 3.42 (UI step 0.01). */
    differentialRatio: num('differential ratio x_d', '', 3.42, 0.5, 10, 0.01),
    /**
     * Transmission efficiency: wheel torque = engine torque × x_g × x_d × n. Dimensionless, range
     * 0.1…1, default 0.7 (UI step 0.01).
     */
    efficiency: num('efficiency n', '', 0.7, 0.1, 1, 0.01),
    /**
     * With engine inertia: the most torque the clutch passes before it slips (≈ 1.5 × the engine’s
     * peak). Pulling away it engages with the engine’s rpm over 1500 rpm above idle, so the engine
     * never stalls. Range 10…5000 N·m, default 700 (UI step 10).
     */
    clutchMaxTorqueNm: num('clutch capacity', 'N·m', 700, 10, 5000, 10),
    /**
     * With engine inertia: a shift opens the clutch and closes it again linearly over this time (0:
     * it stays closed and slips). Range 0…2 s, default 0.2 (UI step 0.01).
     */
    shiftTimeS: num('shift time', 's', 0.2, 0, 2, 0.01),
    /** Shift up and down automatically at the rpm below. On/off (default on). */
    autoShift: bool('automatic', true),
    /**
     * The automatic shifts up above this rpm. Range 1000…20000 rpm, default 5500 (UI step 10). Must
     * be above downshiftRpm (validate.ts).
     */
    upshiftRpm: num('upshift rpm', 'rpm', 5500, 1000, 20000, 10),
    /**
     * The automatic shifts down below this rpm (if the lower gear stays under the upshift rpm).
     * Range 500…20000 rpm, default 2500 (UI step 10). Must be below upshiftRpm (validate.ts).
     */
    downshiftRpm: num('downshift rpm', 'rpm', 2500, 500, 20000, 10),
  },
  /**
   * The drivetrain: the driven wheels, each driven axle's differential, and the all-wheel drive's
   * centre differential and front torque share.
   */
  drivetrain: {
    /**
     * Driven wheels: rear (the lecture), front, or all four; open differentials split torque
     * equally. One of "rwd", "fwd", "awd" (default "rwd").
     */
    layout: choice('layout', ['rwd', 'fwd', 'awd'] as const, 'rwd'),
    /**
     * Each driven axle’s differential: open (equal torque to both wheels, the lecture’s), locked
     * (both wheels turn together), or a clutch-type limited slip. One of "open", "locked",
     * "limitedSlip" (default "open").
     */
    differential: choice('differential', ['open', 'locked', 'limitedSlip'] as const, 'open'),
    /**
     * Limited-slip differential: the torque difference across the axle the clutches carry with no
     * drive torque. Range 0…5000 N·m, default 100 (UI step 10).
     */
    lsdPreloadNm: num('LSD preload', 'N·m', 100, 0, 5000, 10),
    /**
     * Limited-slip differential: the torque difference across the axle may reach preload + this ×
     * |input torque| (0 open, 1 near locked). Dimensionless, range 0…1, default 0.3 (UI step 0.01).
     */
    lsdLockingRatio: num('LSD locking ratio', '', 0.3, 0, 1, 0.01),
    /**
     * All-wheel drive only: the differential between the front and rear axles. Open: the front
     * torque share below, always, so one axle on ice can spin while the other has grip; locked:
     * both axles turn together (their differentials’ carriers at one speed), whatever torque that
     * takes from either; limited slip: held together while the torque moved between the axles stays
     * within the centre preload + ratio × |drive torque|. One of "open", "locked", "limitedSlip"
     * (default "open").
     */
    centreDifferential: choice(
      'centre differential',
      ['open', 'locked', 'limitedSlip'] as const,
      'open',
    ),
    /**
     * Limited-slip centre differential: the torque it may move between the front and rear axles
     * (beyond the front torque share) with no drive torque. Range 0…5000 N·m, default 100 (UI step
     * 10).
     */
    centreLsdPreloadNm: num('centre LSD preload', 'N·m', 100, 0, 5000, 10),
    /**
     * Limited-slip centre differential: the torque moved between the axles may reach the centre
     * preload + this × |drive torque| (0 open, 1 near locked). Dimensionless, range 0…1, default
     * 0.3 (UI step 0.01).
     */
    centreLsdLockingRatio: num('centre LSD locking ratio', '', 0.3, 0, 1, 0.01),
    /**
     * All-wheel drive only: the share of the drive torque the centre differential sends to the
     * front axle. Dimensionless, range 0…1, default 0.5 (UI step 0.01).
     */
    frontTorqueShare: num('front torque share', '', 0.5, 0, 1, 0.01),
  },
} as const satisfies Record<string, Record<string, ParamSpec>>;
