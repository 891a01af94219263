/**
 * The step's working record is one for every car (physics/step-context.ts): no car may see a
 * number another car left there. As a property: two cars of random setups stepped in turn give
 * bit-identical states to each car stepped alone.
 *
 * Found by the equation inspector's test: a kinematic car on the Magic Formula tyre with
 * relaxation took the carcass damping that a dynamic car had left in the record into its body
 * solve (lateral.ts x.kf), so its speed depended on which car stepped before it.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { CHANNELS, writeSample } from '../../packages/car-physics-engine/src/physics/channels';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { car, controls, start } from './helpers';

const setupArb = fc.record({
  tyre: fc.constantFrom('lecture' as const, 'magicFormula' as const),
  lateral: fc.constantFrom('kinematic' as const, 'dynamic' as const, 'blend' as const),
  relaxationLengthM: fc.constantFrom(0, 0.3),
  differential: fc.constantFrom('open' as const, 'locked' as const, 'limitedSlip' as const),
  layout: fc.constantFrom('rwd' as const, 'fwd' as const, 'awd' as const),
  aids: fc.boolean(),
  inertia: fc.constantFrom(0, 0.2),
  steer: fc.double({ min: -1, max: 1, noNaN: true }),
  throttle: fc.double({ min: 0, max: 1, noNaN: true }),
  brake: fc.constantFrom(0, 0, 0.7),
  speedMps: fc.oneof(
    fc.double({ min: 0, max: 1, noNaN: true }),
    fc.double({ min: 0, max: 30, noNaN: true }),
  ),
});
type Setup = typeof setupArb extends fc.Arbitrary<infer T> ? T : never;

function makeCar(u: Setup) {
  const cfg = car('corvette', {
    model: { tyre: u.tyre, lateral: u.lateral },
    tyres: { relaxationLengthM: u.relaxationLengthM },
    drivetrain: { differential: u.differential, layout: u.layout },
    aids: { abs: u.aids, tcs: u.aids, esc: u.aids },
    engine: { inertiaKgM2: u.inertia },
  });
  const s = start(cfg, { speedMps: u.speedMps, gear: 2 });
  const c = controls({ steer: u.steer, throttle: u.throttle, brake: u.brake });
  return { cfg, s, c };
}

const N = 400;
const kinematicRelaxed: Setup = {
  tyre: 'magicFormula',
  lateral: 'kinematic',
  relaxationLengthM: 0.3,
  differential: 'open',
  layout: 'rwd',
  aids: false,
  inertia: 0,
  steer: -1,
  throttle: 0,
  brake: 0,
  speedMps: 0.4,
};
function alone(u: Setup): Float64Array {
  const a = makeCar(u);
  for (let i = 0; i < N; i++) step(a.s, a.c, a.cfg, 0.001);
  const row = new Float64Array(CHANNELS.length);
  writeSample(a.s, row, 0);
  return row;
}

describe('the shared working record', () => {
  it('two cars stepped in turn are bit-identical to each stepped alone', () => {
    fc.assert(
      fc.property(setupArb, setupArb, (u1, u2) => {
        const r1 = alone(u1);
        const r2 = alone(u2);
        const a = makeCar(u1);
        const b = makeCar(u2);
        for (let i = 0; i < N; i++) {
          step(b.s, b.c, b.cfg, 0.001);
          step(a.s, a.c, a.cfg, 0.001);
        }
        const ra = new Float64Array(CHANNELS.length);
        const rb = new Float64Array(CHANNELS.length);
        writeSample(a.s, ra, 0);
        writeSample(b.s, rb, 0);
        expect(Array.from(ra)).toEqual(Array.from(r1));
        expect(Array.from(rb)).toEqual(Array.from(r2));
      }),
      {
        numRuns: 100,
        seed: 4242,
        // The case the inspector's test found: a kinematic car with relaxation after a dynamic one.
        examples: [
          [
            kinematicRelaxed,
            { ...kinematicRelaxed, lateral: 'dynamic', steer: 0.5, throttle: 0.3, speedMps: 0.2 },
          ],
        ],
      },
    );
  });
});
