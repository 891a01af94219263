/**
 * The driver's aids (packages/car-physics-engine/src/physics/aids.ts, abs.ts, tcs.ts, esc.ts) against expectations that do
 * not come from the controllers:
 *  - the tyres' peak slips from their formulas (μ/C_t for the lecture tyre's clamp(C_t·σ, ±μ);
 *    the Magic Formula curve's maximum found here by a dense scan of sin(C·atan(B·σ −
 *    E·(B·σ − atan B·σ)))), which ABS and TCS must hold;
 *  - the stopping distance with locked wheels, which ABS beats on the Magic Formula tyre (whose
 *    force at σ = −1 is 91 % of its peak) and matches within 5 % on the lecture tyre (flat after
 *    its peak);
 *  - the heading a car gains braking with the steering turned: locked front wheels do not steer;
 *  - FMVSS 126 sine with dwell (49 CFR 571.126 S5.2; src/sim/sine-with-dwell.ts);
 *  - with every aid off, or with traction control on a car that does not spin its wheels, the
 *    step is bit for bit the one without the aids.
 */
import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import { loadSensitiveMu } from '../../packages/car-physics-engine/src/physics/magic-formula';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState, Controls } from '../../packages/car-physics-engine/src/physics/state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import {
  SWD_AMPLITUDE_FACTORS,
  runSineWithDwell,
  slowlyIncreasingSteerA,
} from '../../src/sim/sine-with-dwell';
import { car, controls, drive, held, start, stateNumbers } from './helpers';

type Tyre = 'lecture' | 'magicFormula';
type Differential = 'open' | 'locked' | 'limitedSlip';
const DIFFERENTIALS: Differential[] = ['open', 'locked', 'limitedSlip'];

/** The longitudinal peak slip from the tyre's own formula (see the file's comment). */
function peakSlip(cfg: CarConfig): number {
  const t = cfg.params.tyres;
  if (cfg.params.model.tyre === 'lecture') return t.frictionCoefficient / t.tractionStiffness;
  const { mfLongB: b, mfLongC: c, mfLongE: e } = t;
  let best = 0;
  let at = 0;
  for (let i = 1; i <= 200_000; i++) {
    const x = i / 200_000;
    const g = Math.sin(c * Math.atan(b * x - e * (b * x - Math.atan(b * x))));
    if (g > best) {
      best = g;
      at = x;
    }
  }
  return at;
}

/** Brakes that lock every wheel at full pedal (three times the default torque). */
const STRONG_BRAKES: ParamPatch = { brakes: { maxTorqueNm: 15000 } };

interface Stop {
  distanceM: number;
  headingRad: number;
  /** Front-left slip ratios from 0.1 s (the brakes applied) while faster than 5 m/s. */
  slips: number[];
  maxAbsActive: number;
}

/** Full brake from `speedMps` (steering `steer`) to rest. */
function stop(cfg: CarConfig, speedMps: number, steer: number, dt = 0.001): Stop {
  const s = start(cfg, { speedMps, gear: 4 });
  const c = controls({ brake: 1, steer });
  const slips: number[] = [];
  let maxAbsActive = 0;
  for (let i = 0; i < 30 / dt && s.vLongMps > 0; i++) {
    step(s, c, cfg, dt);
    if (s.vLongMps > 5 && (i + 1) * dt > 0.1) slips.push(s.slipRatio[0]!);
    maxAbsActive = Math.max(maxAbsActive, s.absActive);
  }
  return { distanceM: Math.hypot(s.xM, s.yM), headingRad: s.headingRad, slips, maxAbsActive };
}

const mean = (a: number[]): number => a.reduce((x, y) => x + y, 0) / a.length;

describe('ABS', () => {
  for (const tyre of ['lecture', 'magicFormula'] as const) {
    for (const dt of [0.001, 0.01]) {
      it(`${tyre} tyre, dt ${dt}: holds the peak slip and stops as the tyre says`, () => {
        const locked = stop(car('corvette', { ...STRONG_BRAKES, model: { tyre } }), 30, 0, dt);
        const cfg = car('corvette', { ...STRONG_BRAKES, model: { tyre }, aids: { abs: true } });
        const abs = stop(cfg, 30, 0, dt);
        // Without ABS these brakes lock the wheels (σ = −1), which is what ABS is measured by.
        expect(mean(locked.slips)).toBeLessThan(-0.95);
        expect(locked.maxAbsActive).toBe(0);
        const peak = peakSlip(cfg);
        expect(abs.maxAbsActive).toBeGreaterThan(0.5);
        expect(Math.abs(mean(abs.slips) / -peak - 1)).toBeLessThan(0.05);
        for (const sl of abs.slips) expect(Math.abs(sl / -peak - 1)).toBeLessThan(0.1);
        if (tyre === 'magicFormula') {
          // F(peak)/F(locked) = 1/0.914 on this curve: a clearly shorter stop.
          expect(abs.distanceM).toBeLessThan(0.97 * locked.distanceM);
        } else {
          // Flat after the peak: the same force, within 5 %.
          expect(abs.distanceM).toBeLessThanOrEqual(1.05 * locked.distanceM);
          expect(abs.distanceM).toBeGreaterThan(0.98 * locked.distanceM);
        }
      });
    }

    it(`${tyre} tyre: the car steers while it brakes; with locked wheels it hardly does`, () => {
      const lockedCfg = car('corvette', { ...STRONG_BRAKES, model: { tyre } });
      const absCfg = car('corvette', { ...STRONG_BRAKES, model: { tyre }, aids: { abs: true } });
      const locked = stop(lockedCfg, 25, 0.1);
      const abs = stop(absCfg, 25, 0.1);
      expect(abs.headingRad).toBeGreaterThan(0.5);
      expect(abs.headingRad).toBeGreaterThan(2 * locked.headingRad);
    });
  }

  for (const differential of DIFFERENTIALS) {
    it(`keeps every wheel rolling with a(n) ${differential} differential and engine braking`, () => {
      const cfg = car('corvette', {
        ...STRONG_BRAKES,
        drivetrain: { differential },
        aids: { abs: true },
      });
      const peak = peakSlip(cfg);
      const s = start(cfg, { speedMps: 30, gear: 2 });
      drive(s, cfg, controls({ brake: 1, steer: 0.05 }), 2, 0.001, (st) => {
        if (st.vLongMps < 5) return true;
        for (let k = 0; k < 4; k++) {
          expect(st.slipRatio[k]!).toBeGreaterThan(-1.5 * peak);
          expect(st.wheelOmegaRadps[k]!).toBeGreaterThan(0);
        }
      });
    });
  }

  it('leaves the handbrake (a cable) alone', () => {
    const cfg = car('corvette', { ...STRONG_BRAKES, aids: { abs: true } });
    const hb = 0.5 * cfg.params.brakes.handbrakeTorqueNm;
    const s = start(cfg, { speedMps: 25, gear: 4 });
    let modulated = 0;
    drive(s, cfg, controls({ brake: 1, handbrake: 1 }), 1, 0.001, (st) => {
      if (st.absActive > 0) modulated++;
      expect(st.brakeTorqueNm[2]!).toBeGreaterThanOrEqual(hb);
      expect(st.brakeTorqueNm[3]!).toBeGreaterThanOrEqual(hb);
    });
    expect(modulated).toBeGreaterThan(100);
  });

  it('leaves a brake that does not lock the wheel alone', () => {
    const plain = car('corvette');
    const withAbs = car('corvette', { aids: { abs: true } });
    const a = start(plain, { speedMps: 25, gear: 4 });
    const b = start(withAbs, { speedMps: 25, gear: 4 });
    const c = controls({ brake: 0.3 });
    for (let i = 0; i < 3000; i++) {
      step(a, c, plain, 0.001);
      step(b, c, withAbs, 0.001);
      expect(b.absActive).toBe(0);
    }
    expect(stateNumbers(b)).toEqual(stateNumbers(a));
  });
});

/** Full throttle from rest for `seconds`; the driven wheels' slips after 0.3 s. */
function launch(cfg: CarConfig, seconds: number, steer = 0): { s: CarState; slips: number[] } {
  const s = start(cfg);
  const slips: number[] = [];
  let t = 0;
  drive(s, cfg, controls({ throttle: 1, steer }), seconds, 0.001, (st) => {
    t += 0.001;
    if (t > 0.3) for (const k of [2, 3]) slips.push(st.slipRatio[k]!);
  });
  return { s, slips };
}

describe('traction control', () => {
  for (const tyre of ['lecture', 'magicFormula'] as const) {
    for (const differential of DIFFERENTIALS) {
      it(`${tyre} tyre, ${differential} differential: the driven slip stays at the peak on μ 0.5`, () => {
        const patch: ParamPatch = {
          model: { tyre },
          tyres: { frictionCoefficient: 0.5 },
          drivetrain: { differential },
        };
        const off = launch(car('corvette', patch), 3);
        const cfg = car('corvette', { ...patch, aids: { tcs: true } });
        const on = launch(cfg, 3);
        const peak = peakSlip(cfg);
        // Without TCS the wheels spin far past it.
        expect(Math.max(...off.slips)).toBeGreaterThan(10 * peak);
        expect(Math.abs(mean(on.slips) / peak - 1)).toBeLessThan(0.05);
        for (const sl of on.slips) expect(sl).toBeLessThan(1.1 * peak);
        // On the MF tyre the peak is worth more than the spinning wheel's slide.
        if (tyre === 'magicFormula') expect(on.s.vLongMps).toBeGreaterThan(off.s.vLongMps);
      });
    }
  }

  it('holds the peak with an engine of its own (engine inertia through the clutch)', () => {
    const cfg = car('corvette', {
      tyres: { frictionCoefficient: 0.5 },
      engine: { inertiaKgM2: 0.25 },
      aids: { tcs: true },
    });
    const peak = peakSlip(cfg);
    const { slips } = launch(cfg, 3);
    expect(Math.abs(mean(slips) / peak - 1)).toBeLessThan(0.1);
    for (const sl of slips) expect(sl).toBeLessThan(1.1 * peak);
  });

  it('brakes the inner wheel that spins alone on an open axle in a tight turn', () => {
    const cfg = car('corvette', { aids: { tcs: true } });
    const peak = peakSlip(cfg);
    let braked = 0;
    let t = 0;
    const s = start(cfg);
    drive(s, cfg, controls({ throttle: 1, steer: 0.3 }), 4, 0.001, (st) => {
      t += 0.001;
      if (st.brakeTorqueNm[2]! > 0 || st.brakeTorqueNm[3]! > 0) braked++;
      // An open differential: both driven wheels get the same (trimmed) drive torque.
      expect(st.driveTorqueNm[2]).toBe(st.driveTorqueNm[3]);
      if (t > 0.3) for (const k of [2, 3]) expect(st.slipRatio[k]!).toBeLessThan(1.1 * peak);
    });
    expect(braked).toBeGreaterThan(100);
  });

  const gentle = fc.record({
    speedMps: fc.double({ min: 0, max: 40, noNaN: true }),
    gear: fc.integer({ min: 1, max: 4 }),
    dt: fc.constantFrom(0.001, 1 / 60),
    phases: fc.array(
      fc.record({
        durationS: fc.double({ min: 0.1, max: 2, noNaN: true }),
        throttle: fc.double({ min: 0, max: 0.5, noNaN: true }),
        steer: fc.double({ min: -0.3, max: 0.3, noNaN: true }),
      }),
      { minLength: 1, maxLength: 4 },
    ),
  });

  it('does not touch a car that does not spin its wheels (bit-identical to TCS off)', () => {
    let judged = 0;
    fc.assert(
      fc.property(gentle, (d) => {
        const plain = car('corvette');
        const withTcs = car('corvette', { aids: { tcs: true } });
        const peak = peakSlip(plain);
        const a = start(plain, { speedMps: d.speedMps, gear: d.gear });
        const b = start(withTcs, { speedMps: d.speedMps, gear: d.gear });
        const rowsA: number[][] = [];
        const rowsB: number[][] = [];
        let maxSlip = 0;
        let maxActive = 0;
        for (const ph of d.phases) {
          const c: Controls = controls(ph);
          for (let i = 0; i < Math.round(ph.durationS / d.dt); i++) {
            step(a, c, plain, d.dt);
            step(b, c, withTcs, d.dt);
            maxSlip = Math.max(maxSlip, a.slipRatio[2]!, a.slipRatio[3]!);
            maxActive = Math.max(maxActive, b.tcsActive);
            rowsA.push(stateNumbers(a));
            rowsB.push(stateNumbers(b));
          }
        }
        // The claim is about cars that stay below the peak: judge those.
        if (maxSlip < 0.8 * peak) {
          judged++;
          expect(maxActive).toBe(0);
          expect(rowsB).toEqual(rowsA);
        }
      }),
      { numRuns: 25, seed: 9 },
    );
    expect(judged).toBeGreaterThan(10);
  });
});

describe('stability control, FMVSS 126 sine with dwell', () => {
  const plain = car('corvette');
  const withEsc = car('corvette', { aids: { esc: true } });
  // A is the vehicle's, from the slowly increasing steer without ESC (S7.6). Found in beforeAll,
  // not while the tests are collected (issue 26): a filtered or listing run does not drive it.
  let a = Number.NaN;
  beforeAll(() => {
    a = slowlyIncreasingSteerA(plain);
  });

  it('finds A, the wheel angle of 0.3 g at 80 km/h, near the linear model’s', () => {
    // Linear bicycle model: a_y = v·r, r = v·δ/(L + K·v²), K = (1/C_a,f − 1/C_a,r)/g.
    const p = plain.params;
    const v = 80 / 3.6;
    const K = (1 / p.tyres.corneringStiffnessFront - 1 / p.tyres.corneringStiffnessRear) / 9.81;
    const linear = (0.3 * 9.81 * (plain.wheelbaseM + K * v * v)) / (v * v);
    expect(a / linear).toBeGreaterThan(0.9);
    expect(a / linear).toBeLessThan(1.1);
  });

  it('the default car fails without ESC at 4.5 × A and keeps rotating', () => {
    for (const direction of [1, -1] as const) {
      const r = runSineWithDwell(plain, 4.5 * a, direction, 4.5);
      expect(r.yawPass).toBe(false);
      expect(r.ratio1s).toBeGreaterThan(0.35);
      expect(r.ratio175s).toBeGreaterThan(0.5);
      expect(r.maxEscActive).toBe(0);
    }
  });

  for (const direction of [1, -1] as const) {
    it(`passes with ESC at every amplitude 1.5…6.5 × A, ${direction > 0 ? 'left' : 'right'} first`, () => {
      for (const f of SWD_AMPLITUDE_FACTORS) {
        const r = runSineWithDwell(withEsc, f * a, direction, f);
        expect(r.ratio1s, `${f} × A`).toBeLessThanOrEqual(0.35);
        expect(r.ratio175s, `${f} × A`).toBeLessThanOrEqual(0.2);
        if (f >= 5) expect(r.lateralM, `${f} × A`).toBeGreaterThanOrEqual(1.83);
        expect(r.yawPass && r.lateralPass).toBe(true);
        if (f >= 4) expect(r.maxEscActive).toBeGreaterThan(0);
      }
    });
  }

  it('leaves steady cornering at 0.3 g alone (after the turn-in)', () => {
    const s = held(start(withEsc, { speedMps: 80 / 3.6, gear: 5 }));
    const c = controls({ steer: a / withEsc.params.steering.maxAngleRad });
    // The yaw rate takes a few tenths of a second to build up; ESC may help it there.
    drive(s, withEsc, c, 0.5);
    drive(s, withEsc, c, 4, 0.001, (st) => expect(st.escActive).toBe(0));
    expect(Math.abs(s.accelLatMps2)).toBeGreaterThan(0.25 * 9.81);
  });
});

describe('every aid on', () => {
  const pedal = fc.oneof(
    fc.constant(0),
    fc.constant(1),
    fc.double({ min: 0, max: 1, noNaN: true }),
  );
  const driveArb = fc.record({
    speedMps: fc.double({ min: -10, max: 50, noNaN: true }),
    gear: fc.integer({ min: 1, max: 4 }),
    dt: fc.constantFrom(0.001, 1 / 240, 1 / 60, 1 / 30),
    mu: fc.double({ min: 0.05, max: 2.5, noNaN: true }),
    tyre: fc.constantFrom<Tyre>('lecture', 'magicFormula'),
    relaxationLengthM: fc.constantFrom(0, 0.3),
    differential: fc.constantFrom(...DIFFERENTIALS),
    layout: fc.constantFrom('rwd' as const, 'fwd' as const, 'awd' as const),
    phases: fc.array(
      fc.record({
        durationS: fc.double({ min: 0.05, max: 2, noNaN: true }),
        throttle: pedal,
        brake: pedal,
        steer: fc.oneof(fc.constantFrom(-1, 1, 0), fc.double({ min: -1, max: 1, noNaN: true })),
        handbrake: fc.oneof(fc.constant(0), fc.constant(1)),
      }),
      { minLength: 1, maxLength: 5 },
    ),
  });

  it('stays finite, within Σ μ·W, with activities in 0…1 and brakes ≥ 0', () => {
    fc.assert(
      fc.property(driveArb, (d) => {
        const cfg = car('corvette', {
          model: { tyre: d.tyre },
          tyres: { frictionCoefficient: d.mu, relaxationLengthM: d.relaxationLengthM },
          drivetrain: { differential: d.differential, layout: d.layout },
          aids: { abs: true, tcs: true, esc: true },
        });
        const p = cfg.params;
        const s = start(cfg, { speedMps: d.speedMps, gear: d.gear });
        for (const ph of d.phases) {
          const c = controls(ph);
          for (let i = 0; i < Math.max(1, Math.round(ph.durationS / d.dt)); i++) {
            const speed = Math.hypot(s.vLongMps, s.vLatMps);
            step(s, c, cfg, d.dt);
            if (!Number.isFinite(s.xM + s.yM + s.vLongMps + s.vLatMps + s.yawRateRadps)) {
              expect(stateNumbers(s).every(Number.isFinite)).toBe(true);
            }
            for (const act of [s.absActive, s.tcsActive, s.escActive]) {
              if (!(act >= 0 && act <= 1)) expect(act).toBe('in 0…1');
            }
            let limit = 0;
            for (let k = 0; k < 4; k++) {
              if (!(s.brakeTorqueNm[k]! >= 0)) expect(s.brakeTorqueNm[k]).toBe('≥ 0');
              const w = s.wheelLoadN[k]!;
              const mu =
                d.tyre === 'magicFormula'
                  ? loadSensitiveMu(d.mu, p.tyres.loadSensitivity, p.tyres.nominalLoadN, w)
                  : d.mu;
              limit += mu * w;
            }
            const drag = p.aero.dragCoefficient * speed * speed;
            const pushed =
              p.chassis.massKg * Math.hypot(s.accelLongMps2, s.accelLatMps2) -
              drag -
              Math.abs(s.rollingForceN);
            if (!(pushed / limit <= 1.01)) expect(pushed / limit).toBeLessThanOrEqual(1.01);
          }
          expect(stateNumbers(s).every(Number.isFinite)).toBe(true);
        }
      }),
      { numRuns: 100, seed: 10 },
    );
  });

  it('with every aid off, reports no activity at all', () => {
    const cfg = car('corvette', { drivetrain: { differential: 'limitedSlip' } });
    const s = start(cfg);
    const c = controls();
    for (let i = 0; i < 20_000; i++) {
      const t = i * 0.001;
      c.throttle = t < 5 ? 1 : t < 9 ? 0.4 : 0;
      c.brake = t >= 12 && t < 16 ? 1 : 0;
      c.steer = t < 5 ? 0 : t < 12 ? 0.4 : -0.2;
      step(s, c, cfg, 0.001);
      expect(s.absActive).toBe(0);
      expect(s.tcsActive).toBe(0);
      expect(s.escActive).toBe(0);
    }
  });
});
