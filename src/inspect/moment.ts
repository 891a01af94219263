/**
 * The equation inspector's moment (docs/page.md#the-equation-inspector): steps a copy of the car
 * once, from the state before the moment, with the controls and step length of the moment, and
 * reads the numbers of every stage from the step's own working record and the car after it.
 * Nothing here computes the physics a second time: the formulas show how the step's numbers
 * follow from each other, and tests/inspect checks that they do.
 */
import { type CarState, channelIndex, CHANNELS, type Controls } from 'car-physics-engine';
import {
  type CarConfig,
  copyState,
  lastStepContext,
  step,
  writeSample,
} from 'car-physics-engine/model';
import type { MomentContext } from './moment-context';
import { bodyStage, frictionStage, loadsStage, resistanceStage } from './stages-chassis';
import { aidsStage, brakesStage } from './stages-brakes';
import { differentialsStage, driveStage, gearboxStage } from './stages-drive';
import { lateralStage, magicFormulaStage } from './stages-lateral';
import { slipAnglesStage, wheelsStage } from './stages-tyres';
import type { InspectMoment } from './types';

/**
 * The moment of one step: the car `before` (not changed), stepped by `dtS` under `controls`
 * on `cfg`. Allocates (a copy of the car, the formulas): call it when the inspector asks.
 */
export function inspectStep(
  cfg: CarConfig,
  before: Readonly<CarState>,
  controls: Readonly<Controls>,
  dtS: number,
): InspectMoment {
  const pre = structuredCloneState(before);
  const post = structuredCloneState(before);
  step(post, { ...controls }, cfg, dtS);
  const x = lastStepContext();
  const rowPre = new Float64Array(CHANNELS.length);
  const rowPost = new Float64Array(CHANNELS.length);
  writeSample(pre, rowPre, 0);
  writeSample(post, rowPost, 0);
  const m: MomentContext = {
    cfg,
    p: cfg.params,
    pre,
    post,
    x,
    dtS,
    controls,
    channel(key: string): number {
      const prev = key.endsWith('@prev');
      const name = prev ? key.slice(0, -5) : key;
      const i = channelIndex(name);
      if (i < 0) throw new Error(`inspector: no channel "${name}"`);
      return (prev ? rowPre : rowPost)[i]!;
    },
  };
  // In the order the step runs its stages (physics/step.ts).
  const stages = [
    loadsStage(m),
    frictionStage(m),
    slipAnglesStage(m),
    driveStage(m),
    brakesStage(m),
    aidsStage(m),
    wheelsStage(m),
    magicFormulaStage(m),
    differentialsStage(m),
    lateralStage(m),
    resistanceStage(m),
    bodyStage(m),
    gearboxStage(m),
  ];
  return { timeS: post.timeS, dtS, stages };
}

/** A copy of a car's state (its arrays copied too). */
function structuredCloneState(s: Readonly<CarState>): CarState {
  const out = { ...s } as CarState;
  for (const [k, v] of Object.entries(s)) {
    if (v instanceof Float64Array) (out as unknown as Record<string, unknown>)[k] = v.slice();
  }
  copyState(out, s as CarState);
  return out;
}
