/**
 * The equation inspector's moments (src/inspect), over random drives on both tyres and every
 * lateral model, with the drivetrain's and the model's other switches drawn at random too:
 *  - every formula's `expr`, evaluated by this test's own evaluator (eval-expr.ts) with its
 *    terms' values, gives its result: relative 1e-9, or 1e-9 in the result's SI unit (the step
 *    sets speeds below 1e-9 to rest, physics/body-solve.ts REST_EPS);
 *  - every term or result whose key is a channel equals the telemetry row of the step (or, with
 *    `@prev`, the row before it), and every parameter key equals the setup's value;
 *  - the results cover each wheel's load, slip ratio and forces, the slip angles, the engine
 *    rpm, drag, rolling resistance and the accelerations, which integrate to the new velocities
 *    (the body stage's formulas for vLong and vLat use accelLong and accelLat).
 * The expectation is independent of the inspector's arithmetic: the numbers are the step's own
 * (the telemetry of a car stepped apart from the inspector), and the formulas are evaluated here.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  CHANNELS,
  channelIndex,
  writeSample,
} from '../../packages/car-physics-engine/src/physics/channels';
import { shiftTo } from '../../packages/car-physics-engine/src/physics/gearbox';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { inspectStep } from '../../src/inspect/moment';
import { paramValue } from '../../src/inspect/terms';
import type { InspectMoment } from '../../src/inspect/types';
import { car, controls, start } from '../physics/helpers';
import { evaluate } from './eval-expr';

const pedal = fc.oneof(fc.constant(0), fc.constant(1), fc.double({ min: 0, max: 1, noNaN: true }));
const phaseArb = fc.record({
  durationS: fc.double({ min: 0.05, max: 2, noNaN: true }),
  throttle: pedal,
  brake: pedal,
  steer: fc.oneof(fc.constantFrom(-1, 1, 0), fc.double({ min: -1, max: 1, noNaN: true })),
  handbrake: fc.oneof(fc.constant(0), fc.constant(0), fc.constant(1)),
  gear: fc.option(fc.integer({ min: -1, max: 6 }), { freq: 4 }),
});
const setupArb = fc.record({
  tyre: fc.constantFrom('lecture' as const, 'magicFormula' as const),
  lateral: fc.constantFrom('kinematic' as const, 'dynamic' as const, 'blend' as const),
  relaxationLengthM: fc.constantFrom(0, 0, 0.3),
  weightTransfer: fc.boolean(),
  frictionCircle: fc.boolean(),
  drive: fc.constantFrom('engine' as const, 'engine' as const, 'constantForce' as const),
  wheels: fc.constantFrom('slip' as const, 'slip' as const, 'rolling' as const),
  brakes: fc.constantFrom('torque' as const, 'torque' as const, 'constantForce' as const),
  differential: fc.constantFrom('open' as const, 'locked' as const, 'limitedSlip' as const),
  layout: fc.constantFrom('rwd' as const, 'fwd' as const, 'awd' as const),
  aids: fc.boolean(),
  inertia: fc.constantFrom(0, 0, 0.2),
  grip: fc.oneof(
    fc.constant([1, 1, 1, 1]),
    fc.array(fc.double({ min: 0.001, max: 2, noNaN: true }), { minLength: 4, maxLength: 4 }),
  ),
});
const driveArb = fc.record({
  setup: setupArb,
  speedMps: fc.double({ min: -10, max: 45, noNaN: true }),
  gear: fc.integer({ min: 1, max: 4 }),
  dt: fc.constantFrom(0.001, 1 / 240, 1 / 60),
  phases: fc.array(phaseArb, { minLength: 1, maxLength: 4 }),
});
type Drive = typeof driveArb extends fc.Arbitrary<infer T> ? T : never;

function cfgOf(d: Drive) {
  const u = d.setup;
  return car('corvette', {
    model: {
      tyre: u.tyre,
      lateral: u.lateral,
      weightTransfer: u.weightTransfer,
      frictionCircle: u.frictionCircle,
      drive: u.drive,
      wheels: u.wheels,
      brakes: u.brakes,
    },
    tyres: { relaxationLengthM: u.relaxationLengthM },
    drivetrain: { differential: u.differential, layout: u.layout },
    aids: { abs: u.aids, tcs: u.aids, esc: u.aids },
    engine: { inertiaKgM2: u.inertia },
  });
}

/** Moments along a drive: every `every`-th step is inspected, then the car steps on as usual. */
function moments(
  d: Drive,
  every: number,
  check: (m: InspectMoment, pre: Float64Array, post: Float64Array, params: unknown) => void,
): void {
  const cfg = cfgOf(d);
  const s = start(cfg, { speedMps: d.speedMps, gear: d.gear });
  for (let k = 0; k < 4; k++) s.wheelGrip[k] = d.setup.grip[k]!;
  const pre = new Float64Array(CHANNELS.length);
  const post = new Float64Array(CHANNELS.length);
  let i = 0;
  for (const ph of d.phases) {
    if (ph.gear !== null) shiftTo(s, cfg, ph.gear);
    const c = controls(ph);
    const n = Math.max(1, Math.round(ph.durationS / d.dt));
    for (let j = 0; j < n; j++, i++) {
      if (i % every === every - 1) {
        writeSample(s, pre, 0);
        const m = inspectStep(cfg, s, c, d.dt);
        step(s, c, cfg, d.dt);
        writeSample(s, post, 0);
        check(m, pre, post, cfg.params);
      } else step(s, c, cfg, d.dt);
    }
  }
}

const close = (a: number, b: number): boolean =>
  Math.abs(a - b) <= 1e-9 * Math.max(Math.abs(a), Math.abs(b)) + 1e-9;

describe('equation inspector', () => {
  it('every formula evaluates to its result, and keys match the telemetry and the setup', () => {
    fc.assert(
      fc.property(driveArb, (d) => {
        moments(d, 97, (m, pre, post, params) => {
          for (const st of m.stages) {
            for (const f of st.formulas) {
              const values = Object.fromEntries(f.terms.map((t) => [t.symbol, t.value]));
              const v = evaluate(f.expr, values);
              if (!close(v, f.result.value))
                throw new Error(
                  `${st.id}: ${f.result.key} = ${f.expr} gives ${v}, the step ${f.result.value}`,
                );
              for (const t of [...f.terms, f.result]) {
                expect(Number.isFinite(t.value), `${st.id} ${t.key}`).toBe(true);
                const [name, when] = t.key.split('@');
                const ci = channelIndex(name!);
                if (ci >= 0) {
                  const row = when === 'prev' ? pre : post;
                  if (!close(row[ci]!, t.value))
                    throw new Error(`${st.id}: ${t.key} is ${t.value}, the telemetry ${row[ci]}`);
                } else if (!t.key.startsWith('step.') && !t.key.startsWith('const.')) {
                  expect(paramValue(params, t.key), `${st.id}: parameter ${t.key}`).toBe(t.value);
                }
              }
            }
          }
        });
      }),
      {
        numRuns: Number(process.env.INSPECT_RUNS ?? 60),
        seed: Number(process.env.INSPECT_SEED ?? 20261224),
      },
    );
  });

  it('covers loads, slip ratios, forces, slip angles, rpm, drag, rolling resistance and the accelerations', () => {
    const seen = new Set<string>();
    fc.assert(
      fc.property(
        driveArb.filter(
          (d) =>
            d.setup.wheels === 'slip' &&
            d.setup.lateral !== 'kinematic' &&
            d.setup.drive === 'engine' &&
            d.setup.inertia === 0,
        ),
        (d) => {
          moments(d, 101, (m) => {
            for (const st of m.stages) for (const f of st.formulas) seen.add(f.result.key);
          });
        },
      ),
      { numRuns: 10, seed: 7 },
    );
    const wanted = [
      'slipAngleFront',
      'slipAngleRear',
      'engineRpm',
      'dragForce',
      'rollingForce',
      'accelLong',
      'accelLat',
      'vLong',
      'vLat',
      'yawRate',
    ];
    for (const w of ['FL', 'FR', 'RL', 'RR'])
      wanted.push(`load${w}`, `slipRatio${w}`, `forceLong${w}`, `forceLat${w}`);
    for (const k of wanted) expect(seen, k).toContain(k);
  });

  it('a switched-off chapter says so and what the step does instead', () => {
    const d: Drive = {
      setup: {
        tyre: 'lecture',
        lateral: 'kinematic',
        relaxationLengthM: 0,
        weightTransfer: false,
        frictionCircle: false,
        drive: 'constantForce',
        wheels: 'rolling',
        brakes: 'constantForce',
        differential: 'open',
        layout: 'rwd',
        aids: false,
        inertia: 0,
        grip: [1, 1, 1, 1],
      },
      speedMps: 10,
      gear: 1,
      dt: 0.001,
      phases: [{ durationS: 0.1, throttle: 0.5, brake: 0, steer: 0.3, handbrake: 0, gear: null }],
    };
    let seen: InspectMoment | null = null;
    moments(d, 50, (m) => (seen = m));
    const stages = (seen as InspectMoment | null)!.stages;
    for (const id of ['loads', 'slip-angles', 'wheels', 'lateral', 'magic-formula', 'aids']) {
      const st = stages.find((s) => s.id === id)!;
      expect(st.active, id).toBe(false);
      expect(st.note, id).toMatch(/off|No aid|roll/);
    }
    // The stages come in the step's order, each under its chapter.
    expect(stages.map((s) => s.id)).toEqual([
      'loads',
      'friction',
      'slip-angles',
      'drive',
      'brakes',
      'aids',
      'wheels',
      'magic-formula',
      'differentials',
      'lateral',
      'resistance',
      'body',
      'gearbox',
    ]);
  });
});
