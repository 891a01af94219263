/**
 * Determinism (Box2D style): a scripted run hashed twice, with other work in between, gives
 * the same digest, and the digest changes when the input changes by one ulp of one control.
 */
import { createHash } from 'node:crypto';
import { describe, expect, it } from 'vitest';
import { runScenario } from '../../packages/car-physics-engine/src/sim/runner';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';

const scenario = {
  preset: 'corvette',
  initial: { speed: 5 },
  controls: [
    { t: 0, throttle: 1 },
    { t: 3, steer: 0.4, throttle: 0.5 },
    { t: 5, steer: -0.6, handbrake: 1 },
    { t: 6, handbrake: 0, brake: 0.8, steer: 0 },
    { t: 8, brake: 0, throttle: 0.3, gear: 2 },
  ],
  duration: 10,
};

function digest(raw: unknown): string {
  const h = createHash('sha256');
  runScenario(parseScenario(raw), 1, (sample) => {
    h.update(new Uint8Array(sample.buffer, sample.byteOffset, sample.byteLength));
  });
  return h.digest('hex');
}

describe('determinism', () => {
  it('gives bit-identical telemetry for the same scenario, every run', () => {
    const a = digest(scenario);
    // Other cars and models in between must leave no trace in module-level scratch.
    digest({ preset: 'lecture-basic', controls: [{ t: 0, throttle: 1, steer: 1 }], duration: 3 });
    digest({ ...scenario, params: { model: { lateral: 'dynamic', wheels: 'rolling' } } });
    const b = digest(scenario);
    expect(b).toBe(a);
  });

  it('tells two scenarios apart that differ by one ulp of one control', () => {
    const nudged = structuredClone(scenario);
    nudged.controls[1]!.steer = 0.4 + Number.EPSILON / 2;
    expect(nudged.controls[1]!.steer).not.toBe(0.4);
    expect(digest(nudged)).not.toBe(digest(scenario));
  });
});
