/**
 * The engine's Car (packages/car-physics-engine/src/engine/car.ts) as a game uses it: snapshots that continue bit for bit,
 * the surface under each wheel against its friction bound, impulses against momentum's closed
 * forms, the events of a step, and validation that names the field and changes nothing.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { CHANNEL_COUNT } from '../../packages/car-physics-engine/src/physics/channels';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import { ValidationError } from '../../packages/car-physics-engine/src/physics/validate';
import { createCar } from '../../packages/car-physics-engine/src/engine/car';
import {
  SNAPSHOT_FIELDS,
  SNAPSHOT_LENGTH,
  SNAPSHOT_VERSION,
} from '../../packages/car-physics-engine/src/physics/snapshot';

const row = (car: ReturnType<typeof createCar>): number[] => {
  const out = new Float64Array(CHANNEL_COUNT);
  car.sample(out);
  return Array.from(out);
};
const controls = (throttle: number, brake: number, steer: number, handbrake = 0) => ({
  throttle,
  brake,
  steer,
  handbrake,
});

describe('snapshot and restore', () => {
  it('holds every field of the state', () => {
    const s = createState(compileConfig(presetParams('corvette')));
    expect([...SNAPSHOT_FIELDS].sort()).toEqual(Object.keys(s).sort());
  });

  it('stepping on after a restore is bit-identical to never stopping (random setups and drives)', () => {
    const setup = fc.record({
      preset: fc.constantFrom('corvette', 'hatchback', 'rally-gravel'),
      tyre: fc.constantFrom('lecture', 'magicFormula'),
      relax: fc.constantFrom(0, 0.3),
      differential: fc.constantFrom('open', 'locked', 'limitedSlip'),
      aids: fc.boolean(),
      inertia: fc.constantFrom(0, 0.2),
      steer: fc.double({ min: -1, max: 1, noNaN: true }),
      throttle: fc.double({ min: 0, max: 1, noNaN: true }),
      brakeAt: fc.integer({ min: 0, max: 600 }),
      cut: fc.integer({ min: 1, max: 599 }),
    });
    fc.assert(
      fc.property(setup, (u) => {
        const make = () =>
          createCar({
            preset: u.preset,
            params: {
              model: { tyre: u.tyre },
              tyres: { relaxationLengthM: u.relax },
              drivetrain: { differential: u.differential },
              aids: { abs: u.aids, tcs: u.aids, esc: u.aids },
              engine: { inertiaKgM2: u.inertia },
            },
            initial: { speedMps: 8, gear: 1 },
          });
        const c = (i: number) =>
          controls(i < u.brakeAt ? u.throttle : 0, i < u.brakeAt ? 0 : 1, u.steer);
        const a = make();
        let snap: Float64Array | null = null;
        for (let i = 0; i < 600; i++) {
          if (i === u.cut) snap = a.snapshot();
          a.step(0.001, c(i));
        }
        // A car made from the snapshot, and another car restored to it after driving elsewhere.
        const b = make();
        b.restore(snap!);
        const d = createCar({ preset: u.preset, initial: { snapshot: snap! } });
        d.setParams({
          model: { tyre: u.tyre },
          tyres: { relaxationLengthM: u.relax },
          drivetrain: { differential: u.differential },
          aids: { abs: u.aids, tcs: u.aids, esc: u.aids },
          engine: { inertiaKgM2: u.inertia },
        });
        for (let i = u.cut; i < 600; i++) {
          b.step(0.001, c(i));
          d.step(0.001, c(i));
        }
        expect(row(b)).toEqual(row(a));
        expect(Array.from(b.snapshot())).toEqual(Array.from(a.snapshot()));
        expect(row(d)).toEqual(row(a));
      }),
      { numRuns: 40, seed: 99 },
    );
  });

  it('refuses another format, length or a number that is not finite, and changes nothing', () => {
    const car = createCar();
    car.step(0.001, controls(1, 0, 0.2));
    const before = Array.from(car.snapshot());
    const bad = car.snapshot();
    bad[0] = SNAPSHOT_VERSION + 1;
    expect(() => car.restore(bad)).toThrow(
      /snapshot\[0\]: format version 2 is not allowed; expected 1/,
    );
    expect(() => car.restore(new Float64Array(SNAPSHOT_LENGTH - 1))).toThrow(ValidationError);
    const nan = car.snapshot();
    nan[5] = Number.NaN;
    expect(() => car.restore(nan)).toThrow(/snapshot\[5\]: NaN is not a finite number/);
    expect(Array.from(car.snapshot())).toEqual(before);
  });
});

describe('the surface under each wheel', () => {
  it('a wheel on ice brakes with at most μ·g·W; a split-μ stop yaws towards the grippy side', () => {
    const car = createCar({
      params: { model: { frictionCircle: true } },
      initial: { speedMps: 25, gear: 3 },
    });
    car.setWheelGrip(0, 0.2);
    car.setWheelGrip(2, 0.2);
    const mu = car.params.tyres.frictionCoefficient;
    let worst = 0;
    for (let i = 0; i < 800; i++) {
      car.step(0.001, controls(0, 1, 0));
      const s = car.state;
      for (const k of [0, 2]) {
        const f = Math.hypot(s.tyreForceLongN[k]!, s.tyreForceLatN[k]!);
        worst = Math.max(worst, f / (mu * 0.2 * s.wheelLoadN[k]!));
      }
    }
    expect(worst).toBeGreaterThan(0.9);
    expect(worst).toBeLessThanOrEqual(1.01);
    // The left wheels on ice: the right ones brake harder and turn the car right (r < 0).
    expect(car.state.yawRateRadps).toBeLessThan(-0.01);
  });

  it('a scale of 0.5 halves that wheel’s grip limit, and no other’s', async () => {
    const { lastStepContext } = await import('../../packages/car-physics-engine/src/physics/step');
    for (const tyre of ['lecture', 'magicFormula'] as const) {
      const car = createCar({ params: { model: { tyre }, tyres: { loadSensitivity: 0 } } });
      car.step(0.001, controls(0, 0, 0));
      const before = Array.from(lastStepContext().frictionN);
      car.setWheelGrip(2, 0.5);
      car.step(0.001, controls(0, 0, 0));
      const after = Array.from(lastStepContext().frictionN);
      const loads = Array.from(car.state.wheelLoadN);
      const mu = car.params.tyres.frictionCoefficient;
      expect(after[2]).toBeCloseTo(0.5 * mu * loads[2]!, 9);
      for (const k of [0, 1, 3]) expect(after[k]).toBeCloseTo(mu * loads[k]!, 9);
      expect(after[2]! / before[2]!).toBeCloseTo(0.5, 9);
    }
  });

  it('takes 0…2 for wheels 0…3, and says so otherwise', () => {
    const car = createCar();
    expect(() => car.setWheelGrip(4, 1)).toThrow(
      /wheel 4 is not allowed; expected 0 \(FL\), 1 \(FR\), 2 \(RL\) or 3 \(RR\)/,
    );
    expect(() => car.setWheelGrip(1, 2.5)).toThrow(
      /scale: 2.5 is not allowed; expected a number from 0 to 2/,
    );
    expect(() => car.setWheelGrip(1, Number.NaN)).toThrow(ValidationError);
    car.setWheelGrip(3, 0);
    expect(car.state.wheelGrip[3]).toBeGreaterThan(0);
    expect(Array.from(car.state.wheelGrip.subarray(0, 3))).toEqual([1, 1, 1]);
  });
});

describe('impulses', () => {
  it('change momentum by J and angular momentum by (P − CG) × J', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -6, max: 6, noNaN: true }),
        fc.double({ min: -5000, max: 5000, noNaN: true }),
        fc.double({ min: -5000, max: 5000, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (heading, ix, iy, dx, dy) => {
          const car = createCar({ initial: { speedMps: 10, headingRad: heading, xM: 5, yM: -2 } });
          const m = car.params.chassis.massKg;
          const iz = car.params.chassis.yawInertiaKgM2;
          const world = (s: typeof car.state) => [
            s.vLongMps * Math.cos(s.headingRad) - s.vLatMps * Math.sin(s.headingRad),
            s.vLongMps * Math.sin(s.headingRad) + s.vLatMps * Math.cos(s.headingRad),
          ];
          const [vx0, vy0] = world(car.state);
          const r0 = car.state.yawRateRadps;
          car.applyImpulse(ix, iy, 5 + dx, -2 + dy);
          const [vx1, vy1] = world(car.state);
          expect(m * (vx1! - vx0!)).toBeCloseTo(ix, 6);
          expect(m * (vy1! - vy0!)).toBeCloseTo(iy, 6);
          expect(iz * (car.state.yawRateRadps - r0)).toBeCloseTo(dx * iy - dy * ix, 6);
        },
      ),
      { numRuns: 200, seed: 5 },
    );
  });

  it('refuses a number that is not finite', () => {
    expect(() => createCar().applyImpulse(Number.NaN, 0, 0, 0)).toThrow(
      /applyImpulse: ix NaN is not a finite number/,
    );
  });
});

describe('events', () => {
  it('flag a locked wheel on the step it locks, a shift, and ABS starting', () => {
    const car = createCar({
      params: { brakes: { maxTorqueNm: 20000 } },
      initial: { speedMps: 20, gear: 3 },
    });
    let lockedAt = -1;
    let count = 0;
    for (let i = 0; i < 300; i++) {
      car.step(0.001, controls(0, 1, 0));
      if (car.events.wheelLocked !== 0) {
        count++;
        if (lockedAt < 0) lockedAt = i;
      }
    }
    expect(lockedAt).toBeGreaterThanOrEqual(0);
    expect(car.state.wheelOmegaRadps[0]).toBe(0);
    expect(count).toBeLessThanOrEqual(4); // once per wheel at most, not every step it stays locked
    // Released: the wheels turn again once the brake lets go.
    let released = 0;
    for (let i = 0; i < 100; i++) {
      car.step(0.001, controls(0, 0, 0));
      released |= car.events.wheelReleased;
    }
    expect(released).not.toBe(0);
    const shift = createCar({ initial: { speedMps: 5, gear: 1 } });
    let shifted = 0;
    for (let i = 0; i < 6000; i++) {
      const g = shift.state.gear;
      shift.step(0.001, controls(1, 0, 0));
      if (shift.events.gearChanged) {
        shifted++;
        expect(shift.state.gear).not.toBe(g);
      } else expect(shift.state.gear).toBe(g);
    }
    expect(shifted).toBeGreaterThan(0);
    const abs = createCar({
      params: { aids: { abs: true }, brakes: { maxTorqueNm: 20000 } },
      initial: { speedMps: 20, gear: 3 },
    });
    let started = 0;
    for (let i = 0; i < 500; i++) {
      abs.step(0.001, controls(0, 1, 0));
      if (abs.events.absStarted) started++;
    }
    expect(started).toBeGreaterThanOrEqual(1);
    expect(abs.state.absActive).toBeGreaterThan(0);
  });
});

describe('validation', () => {
  it('setParams names the field and range, and changes nothing', () => {
    const car = createCar();
    const before = JSON.stringify(car.params);
    expect(() => car.setParams({ chassis: { massKg: -5 } })).toThrow(
      /params\.chassis\.massKg: -5 is not allowed/,
    );
    expect(() => car.setParams({ chassis: { nope: 1 } })).toThrow(ValidationError);
    expect(JSON.stringify(car.params)).toBe(before);
    car.setParams({ chassis: { massKg: 2000 } });
    expect(car.params.chassis.massKg).toBe(2000);
  });

  it('createCar names a bad preset, parameter or start', () => {
    expect(() => createCar({ preset: 'tractor' })).toThrow(
      /preset: "tractor" is not allowed; expected one of "corvette"/,
    );
    expect(() => createCar({ initial: { speedMps: 900 } })).toThrow(
      /initial.speedMps: 900 is not allowed/,
    );
    expect(() => createCar({ initial: { gear: 1.5 } })).toThrow(/initial.gear/);
    expect(() => createCar().step(0.5, controls(0, 0, 0))).toThrow(/step: dtS 0.5 s is outside/);
  });

  it('several cars step independently', () => {
    const a = createCar({ initial: { speedMps: 10 } });
    const b = createCar({ preset: 'rally-gravel', params: { model: { tyre: 'magicFormula' } } });
    const a2 = createCar({ initial: { speedMps: 10 } });
    for (let i = 0; i < 500; i++) {
      a.step(0.001, controls(0.5, 0, 0.3));
      b.step(0.001, controls(1, 0, -1, 1));
      a2.step(0.001, controls(0.5, 0, 0.3));
    }
    expect(row(a)).toEqual(row(a2));
  });
});

describe('a scenario that starts from a snapshot', () => {
  it('continues the drive exactly, wheel spins and yaw included', async () => {
    const { parseScenario } = await import('../../packages/car-physics-engine/src/sim/scenario');
    const { runScenario } = await import('../../packages/car-physics-engine/src/sim/runner');
    const car = createCar({
      params: { model: { tyre: 'magicFormula' } },
      initial: { speedMps: 12, gear: 2 },
    });
    for (let i = 0; i < 700; i++) car.step(0.001, controls(1, 0, 0.6, i > 400 ? 1 : 0));
    const snap = Array.from(car.snapshot());
    expect(car.state.yawRateRadps).not.toBe(0);
    const sc = parseScenario({
      params: { model: { tyre: 'magicFormula' } },
      initial: { snapshot: snap },
      controls: [{ t: 0, throttle: 0.3, steer: -0.2 }],
      duration: 0.5,
    });
    let last: number[] = [];
    runScenario(sc, 1, (r) => (last = Array.from(r)));
    // The runner keeps time as i·dt, so its steps are the differences of those times.
    for (let i = 0; i < 500; i++) car.step((i + 1) * 0.001 - i * 0.001, controls(0.3, 0, -0.2));
    const mine = row(car);
    // Every channel but the clock (the run starts its own at 0).
    expect(last.slice(1)).toEqual(mine.slice(1));
    expect(() => parseScenario({ initial: { snapshot: snap, speed: 3 } })).toThrow(
      /initial.snapshot: a snapshot is the whole start; leave out speed/,
    );
    expect(() => parseScenario({ initial: { snapshot: [2, 1, 2] } })).toThrow(
      /initial.snapshot: 3 numbers/,
    );
  });
});
