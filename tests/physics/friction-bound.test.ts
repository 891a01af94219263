/**
 * The friction bound, as a property over random scripted drives: in every model with a grip
 * limit (the "dynamic" and "blend" lateral models, on the lecture tyre and on the Magic
 * Formula tyre), at every step and every dt in range, the horizontal force that moves the
 * body, m·|a| less drag and rolling resistance, never exceeds Σ μ_i·W_i (1 % tolerance), where
 * μ_i·W_i is each tyre's friction limit at its load (μ(F_z)·F_z with load sensitivity).
 *
 * The expectation is independent of the step: Coulomb friction bounds what tyres can push on
 * the road, whatever the model does inside. The drives include spins, handbrake turns,
 * reversing, braking to rest and shifting, from any start speed, with each kind of
 * differential (open, locked, limited slip), and on a random surface under each wheel
 * (state.wheelGrip: μ_i is then the road's μ times the wheel's factor).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { loadSensitiveMu } from '../../packages/car-physics-engine/src/physics/magic-formula';
import { shiftTo } from '../../packages/car-physics-engine/src/physics/gearbox';
import { MIN_WHEEL_GRIP } from '../../packages/car-physics-engine/src/physics/state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { car, controls, start } from './helpers';

interface Phase {
  durationS: number;
  throttle: number;
  brake: number;
  steer: number;
  handbrake: number;
  gear: number | null;
}

const pedal = fc.oneof(fc.constant(0), fc.constant(1), fc.double({ min: 0, max: 1, noNaN: true }));
const phaseArb: fc.Arbitrary<Phase> = fc.record({
  durationS: fc.double({ min: 0.05, max: 4, noNaN: true }),
  throttle: pedal,
  brake: pedal,
  steer: fc.oneof(fc.constantFrom(-1, 1, 0), fc.double({ min: -1, max: 1, noNaN: true })),
  handbrake: fc.oneof(fc.constant(0), fc.constant(1)),
  gear: fc.option(fc.integer({ min: -1, max: 6 }), { freq: 4 }),
});

const driveArb = fc.record({
  speedMps: fc.double({ min: -15, max: 50, noNaN: true }),
  gear: fc.integer({ min: 1, max: 4 }),
  dt: fc.constantFrom(0.001, 1 / 240, 1 / 60, 1 / 30),
  phases: fc.array(phaseArb, { minLength: 1, maxLength: 6 }),
  differential: fc.constantFrom('open' as const, 'locked' as const, 'limitedSlip' as const),
  // The surface under each wheel (state.wheelGrip): the road, or a random patchwork of
  // ice, grass and grippier patches.
  grip: fc.oneof(
    fc.constant([1, 1, 1, 1]),
    fc.array(fc.double({ min: MIN_WHEEL_GRIP, max: 2, noNaN: true }), {
      minLength: 4,
      maxLength: 4,
    }),
  ),
});

type Drive = typeof driveArb extends fc.Arbitrary<infer T> ? T : never;
type Lateral = 'dynamic' | 'blend';
type Tyre = 'lecture' | 'magicFormula';

/** The tyre models with a grip limit: the lecture's, the MF tyre, and the MF tyre with a lag. */
const TYRES: { name: string; tyre: Tyre; relaxationLengthM: number }[] = [
  { name: 'lecture tyre', tyre: 'lecture', relaxationLengthM: 0 },
  { name: 'Magic Formula tyre', tyre: 'magicFormula', relaxationLengthM: 0 },
  { name: 'Magic Formula tyre, relaxation 0.3 m', tyre: 'magicFormula', relaxationLengthM: 0.3 },
];

/** Worst ratio (m·|a| − |drag| − |rolling|) / Σ μ_i·W_i over a drive. */
function worstRatio(lateral: Lateral, tyre: Tyre, d: Drive, relaxationLengthM = 0): number {
  const cfg = car('corvette', {
    model: { lateral, tyre },
    tyres: { relaxationLengthM },
    drivetrain: { differential: d.differential },
  });
  const p = cfg.params;
  const m = p.chassis.massKg;
  const s = start(cfg, { speedMps: d.speedMps, gear: d.gear });
  for (let k = 0; k < 4; k++) s.wheelGrip[k] = d.grip[k]!;
  let worst = 0;
  for (const ph of d.phases) {
    if (ph.gear !== null) shiftTo(s, cfg, ph.gear);
    const c = controls(ph);
    const n = Math.max(1, Math.round(ph.durationS / d.dt));
    for (let i = 0; i < n; i++) {
      // Drag acts on the velocity at the start of the step (explicit in the step).
      const speed = Math.hypot(s.vLongMps, s.vLatMps);
      step(s, c, cfg, d.dt);
      let limit = 0;
      for (let k = 0; k < 4; k++) {
        const w = s.wheelLoadN[k]!;
        const mu =
          tyre === 'magicFormula'
            ? loadSensitiveMu(
                p.tyres.frictionCoefficient * d.grip[k]!,
                p.tyres.loadSensitivity,
                p.tyres.nominalLoadN,
                w,
              )
            : p.tyres.frictionCoefficient * d.grip[k]!;
        limit += mu * w;
      }
      const drag = p.aero.dragCoefficient * speed * speed;
      const rolling = Math.abs(s.rollingForceN);
      const pushed = m * Math.hypot(s.accelLongMps2, s.accelLatMps2) - drag - rolling;
      const ratio = pushed / limit;
      if (!Number.isFinite(ratio)) throw new Error(`not finite at t = ${s.timeS}: ${ratio}`);
      if (ratio > worst) worst = ratio;
    }
  }
  return worst;
}

describe('friction bounds the force on the body', () => {
  for (const { name, tyre, relaxationLengthM } of TYRES) {
    for (const lateral of ['dynamic', 'blend'] as const) {
      it(`holds over random drives: ${name}, ${lateral} lateral model`, () => {
        fc.assert(
          fc.property(driveArb, (d) => {
            const worst = worstRatio(lateral, tyre, d, relaxationLengthM);
            expect(worst).toBeLessThanOrEqual(1.01);
          }),
          { numRuns: 60, seed: 8 },
        );
      });
    }
  }

  it('is reached, not just respected: a locked-wheel stop on the lecture tyre brakes near μ·g', () => {
    // Guards the test itself: if the accelerations read were, say, always zero, the property
    // above would pass vacuously.
    const d = {
      speedMps: 25,
      gear: 1,
      dt: 0.001,
      phases: [{ durationS: 1, throttle: 0, brake: 1, steer: 0, handbrake: 1, gear: 0 }],
      differential: 'open' as const,
      grip: [1, 1, 1, 1],
    };
    const worst = worstRatio('dynamic', 'lecture', d);
    expect(worst).toBeGreaterThan(0.9);
    expect(worst).toBeLessThanOrEqual(1.01);
  });
});
