/** Shared helpers of the lab tests: a setup from a preset and a patch, and a scenario of it. */
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import {
  applyPatch,
  parseParamPatch,
} from '../../packages/car-physics-engine/src/physics/validate';
import type { LabSetup } from '../../src/lab/types';
import type { ControlEvent, Scenario } from '../../packages/car-physics-engine/src/sim/scenario';

/** A lab setup: a preset with a patch on top, at `dtS` (1 ms by default). */
export function labSetup(preset: string, patch: ParamPatch = {}, dtS = 0.001): LabSetup {
  return {
    presetId: preset,
    params: applyPatch(presetParams(preset), parseParamPatch(patch)),
    dtS,
  };
}

/** The compiled config of a setup. */
export function cfgOf(setup: LabSetup): ReturnType<typeof compileConfig> {
  return compileConfig(setup.params);
}

/** A plain scenario of the same car: straight ahead from `speedMps` in `gear` with `controls`. */
export function straightScenario(
  setup: LabSetup,
  speedMps: number,
  gear: number,
  controls: ControlEvent[],
  durationS: number,
): Scenario {
  return {
    presetId: setup.presetId,
    params: setup.params,
    initial: { speedMps, gear, xM: 0, yM: 0, headingRad: 0 },
    controls,
    holdSpeed: false,
    durationS,
    dtS: setup.dtS,
  };
}
