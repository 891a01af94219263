/**
 * What the inspector's stage builders read of one step: the setup, the car before and after the
 * step, the step's working record right after it (physics/step.ts lastStepContext), the
 * telemetry rows before and after, and the controls it ran with.
 */
import type { CarParams, CarState, Controls } from 'car-physics-engine';
import type { CarConfig, StepContext } from 'car-physics-engine/model';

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
