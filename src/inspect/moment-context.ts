/**
 * What the inspector's stage builders read of one step: the setup, the car before and after the
 * step, the step's working record right after it (physics/step.ts lastStepContext), the
 * telemetry rows before and after, and the controls it ran with.
 */
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import type { CarParams } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState, Controls } from '../../packages/car-physics-engine/src/physics/state';
import type { StepContext } from '../../packages/car-physics-engine/src/physics/step-context';

export interface MomentContext {
  readonly cfg: CarConfig;
  readonly p: CarParams;
  /** The car before the step and after it. */
  readonly pre: CarState;
  readonly post: CarState;
  /** The step's working record, as the step left it. */
  readonly x: Readonly<StepContext>;
  /** The step's length, s, and the controls it ran with (as given, before clamping). */
  readonly dtS: number;
  readonly controls: Readonly<Controls>;
  /** Channel value of the row after the step (`name`) or before it (`name@prev`). */
  channel(key: string): number;
}

/** Wheel names in the step's order. */
export const WHEELS = ['FL', 'FR', 'RL', 'RR'] as const;
