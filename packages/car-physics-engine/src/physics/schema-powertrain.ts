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
  engine: {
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
    idleRpm: num('idle rpm', 'rpm', 1000, 300, 3000, 10),
    redlineRpm: num('redline rpm', 'rpm', 6000, 1000, 20000, 10),
    brakingTorqueNm: num('engine braking', 'N·m', 50, 0, 1000, 1),
    inertiaKgM2: num('engine inertia', 'kg·m²', 0, 0, 2, 0.01),
    constantForceN: num('constant drive force', 'N', 5000, 0, 50000, 10),
  },
  gearbox: {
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
    reverseRatio: num('reverse ratio', '', 2.9, 0.1, 10, 0.01),
    differentialRatio: num('differential ratio x_d', '', 3.42, 0.5, 10, 0.01),
    efficiency: num('efficiency n', '', 0.7, 0.1, 1, 0.01),
    clutchMaxTorqueNm: num('clutch capacity', 'N·m', 700, 10, 5000, 10),
    shiftTimeS: num('shift time', 's', 0.2, 0, 2, 0.01),
    autoShift: bool('automatic', true),
    upshiftRpm: num('upshift rpm', 'rpm', 5500, 1000, 20000, 10),
    downshiftRpm: num('downshift rpm', 'rpm', 2500, 500, 20000, 10),
  },
  drivetrain: {
    layout: choice('layout', ['rwd', 'fwd', 'awd'] as const, 'rwd'),
    differential: choice('differential', ['open', 'locked', 'limitedSlip'] as const, 'open'),
    lsdPreloadNm: num('LSD preload', 'N·m', 100, 0, 5000, 10),
    lsdLockingRatio: num('LSD locking ratio', '', 0.3, 0, 1, 0.01),
    centreDifferential: choice(
      'centre differential',
      ['open', 'locked', 'limitedSlip'] as const,
      'open',
    ),
    centreLsdPreloadNm: num('centre LSD preload', 'N·m', 100, 0, 5000, 10),
    centreLsdLockingRatio: num('centre LSD locking ratio', '', 0.3, 0, 1, 0.01),
    frontTorqueShare: num('front torque share', '', 0.5, 0, 1, 0.01),
  },
} as const satisfies Record<string, Record<string, ParamSpec>>;
