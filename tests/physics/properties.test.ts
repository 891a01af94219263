/**
 * Property tests: over random parameters inside the schema's ranges, random control
 * sequences and random steps, the state never becomes NaN or infinite.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  type CarParams,
  type ParamSpec,
  PARAM_GROUPS,
  SCHEMA,
  defaultParams,
} from '../../packages/car-physics-engine/src/physics/schema';
import { shiftTo } from '../../packages/car-physics-engine/src/physics/gearbox';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { MAX_DT_S, MIN_DT_S, step } from '../../packages/car-physics-engine/src/physics/step';
import { checkParamRelations } from '../../packages/car-physics-engine/src/physics/validate';
import { stateNumbers } from './helpers';

/** An arbitrary for one parameter, from its schema entry. */
function arbitraryFor(spec: ParamSpec): fc.Arbitrary<unknown> {
  switch (spec.kind) {
    case 'number':
      return fc.oneof(
        fc.double({ min: spec.min, max: spec.max, noNaN: true }),
        fc.constantFrom(spec.min, spec.max),
      );
    case 'boolean':
      return fc.boolean();
    case 'choice':
      return fc.constantFrom(...spec.options);
    case 'list':
      return fc.array(fc.double({ min: spec.min, max: spec.max, noNaN: true }), {
        minLength: spec.minLength,
        maxLength: spec.maxLength,
      });
    case 'curve':
      return fc
        .array(
          fc.tuple(
            fc.double({ min: 1, max: 2000, noNaN: true }),
            fc.double({ min: spec.yMin, max: spec.yMax, noNaN: true }),
          ),
          { minLength: spec.minPoints, maxLength: 8 },
        )
        .map((pts) => {
          let x = spec.xMin;
          return pts.map(([dx, y]) => [(x = Math.min(spec.xMax, x + dx)), y] as [number, number]);
        })
        .filter((pts) => pts.every((p, i) => i === 0 || p[0] > pts[i - 1]![0]));
  }
}

/** Random parameter sets inside the schema (and its cross-field rules). */
const paramsArb: fc.Arbitrary<CarParams> = fc
  .record(
    Object.fromEntries(
      PARAM_GROUPS.map((g) => [
        g,
        fc.record(
          Object.fromEntries(
            Object.entries(SCHEMA[g]).map(([k, spec]) => [k, arbitraryFor(spec as ParamSpec)]),
          ),
        ),
      ]),
    ),
  )
  .map((p) => Object.assign(defaultParams(), p) as CarParams)
  .filter((p) => {
    try {
      checkParamRelations(p);
      return true;
    } catch {
      return false;
    }
  });

const controlArb = fc.record({
  throttle: fc.double({ min: 0, max: 1, noNaN: true }),
  brake: fc.double({ min: 0, max: 1, noNaN: true }),
  steer: fc.double({ min: -1, max: 1, noNaN: true }),
  handbrake: fc.double({ min: 0, max: 1, noNaN: true }),
  gear: fc.option(fc.integer({ min: -1, max: 10 }), { nil: undefined }),
  steps: fc.integer({ min: 1, max: 200 }),
});

describe('properties', () => {
  it('never produces NaN or Infinity, for any parameters in range and any inputs', () => {
    fc.assert(
      fc.property(
        paramsArb,
        fc.double({ min: MIN_DT_S, max: MAX_DT_S, noNaN: true }),
        fc.double({ min: -150, max: 150, noNaN: true }),
        fc.array(controlArb, { minLength: 1, maxLength: 12 }),
        (params, dt, speed, segments) => {
          const cfg = compileConfig(params);
          const s = createState(cfg, { speedMps: speed, gear: 1 });
          for (const seg of segments) {
            if (seg.gear !== undefined) shiftTo(s, cfg, seg.gear);
            for (let i = 0; i < seg.steps; i++) step(s, seg, cfg, dt);
            if (!stateNumbers(s).every(Number.isFinite)) return false;
          }
          return true;
        },
      ),
      { numRuns: 300, seed: 20261212 },
    );
  });

  it('treats NaN and out-of-range controls as clamped, never as poison', () => {
    const cfg = compileConfig(defaultParams());
    const s = createState(cfg, { speedMps: 10, gear: 2 });
    step(s, { throttle: NaN, brake: 5, steer: -Infinity, handbrake: NaN }, cfg, 0.001);
    expect(stateNumbers(s).every(Number.isFinite)).toBe(true);
    expect(s.throttle).toBe(0);
    expect(s.brake).toBe(1);
    expect(s.steerAngleRad).toBe(-cfg.params.steering.maxAngleRad);
  });
});
