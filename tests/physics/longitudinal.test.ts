/**
 * Longitudinal dynamics against closed forms: top speed, coast-down, stopping distance,
 * traction-limited launch, axle loads, rpm through the gearbox.
 */
import { describe, expect, it } from 'vitest';
import { RADPS_TO_RPM } from '../../packages/car-physics-engine/src/physics/engine';
import { shiftTo } from '../../packages/car-physics-engine/src/physics/gearbox';
import { G, car, controls, drive, start } from './helpers';

const M = 1500;
const CD = 0.4257;
const CRR = 12.8;
const R = 0.34;

describe('basic linear dynamics (lecture chapter 1)', () => {
  it('reaches the top speed where drive force = drag + rolling resistance', () => {
    const cfg = car('lecture-basic');
    const f = cfg.params.engine.constantForceN;
    // F = C_d·v² + C_rr·v  ⇒  v = (−C_rr + √(C_rr² + 4·C_d·F)) / (2·C_d)
    const vTop = (-CRR + Math.sqrt(CRR * CRR + 4 * CD * f)) / (2 * CD);
    const s = drive(start(cfg), cfg, controls({ throttle: 1 }), 900, 0.01);
    expect(s.vLongMps).toBeCloseTo(vTop, 6);
    expect(s.driveForceN).toBeCloseTo(f, 9);
    expect(s.dragForceN).toBeCloseTo(-CD * vTop * vTop, 3);
    expect(s.rollingForceN).toBeCloseTo(-CRR * vTop, 3);
  });

  it('coasts down as the closed form of m·dv/dt = −C_d·v² − C_rr·v', () => {
    const cfg = car('lecture-basic');
    const v0 = 40;
    const t = 30;
    // Bernoulli equation: v(t) = C_rr·v0·e^(−C_rr·t/m) / (C_rr + C_d·v0·(1 − e^(−C_rr·t/m)))
    const e = Math.exp((-CRR * t) / M);
    const expected = (CRR * v0 * e) / (CRR + CD * v0 * (1 - e));
    const s = drive(start(cfg, { speedMps: v0 }), cfg, controls(), t);
    expect(s.vLongMps / expected - 1).toBeLessThan(1e-3);
    expect(s.vLongMps / expected - 1).toBeGreaterThan(-1e-3);
  });

  it('coasts down with drag alone as v0 / (1 + C_d·v0·t/m), and with rolling alone exponentially', () => {
    const v0 = 50;
    const t = 20;
    const dragOnly = car('lecture-basic', { model: { rollingResistance: false } });
    const s1 = drive(start(dragOnly, { speedMps: v0 }), dragOnly, controls(), t);
    expect(s1.vLongMps).toBeCloseTo(v0 / (1 + (CD * v0 * t) / M), 2);
    const rollOnly = car('lecture-basic', { model: { drag: false } });
    const s2 = drive(start(rollOnly, { speedMps: v0 }), rollOnly, controls(), t);
    expect(s2.vLongMps).toBeCloseTo(v0 * Math.exp((-CRR * t) / M), 2);
  });

  it('stops in m/(2·C_d)·ln(1 + C_d·v0²/B) under a constant brake force, then stays stopped', () => {
    const cfg = car('lecture-basic', { model: { rollingResistance: false } });
    const b = cfg.params.brakes.constantForceN;
    const v0 = 30;
    const expected = (M / (2 * CD)) * Math.log(1 + (CD * v0 * v0) / b);
    const s = start(cfg, { speedMps: v0 });
    const brake = controls({ brake: 1 });
    drive(s, cfg, brake, 20, 0.001, (st) => st.vLongMps === 0);
    expect(s.vLongMps).toBe(0);
    expect(Math.abs(s.xM - expected)).toBeLessThan(v0 * 0.001 * 2);
    // Held on the brake it never moves backwards (erratum 10).
    const x = s.xM;
    drive(s, cfg, brake, 5);
    expect(s.vLongMps).toBe(0);
    expect(s.xM).toBe(x);
  });
});

describe('weight transfer and the grip limit', () => {
  it('puts W_f = c/L·W and W_r = b/L·W on the axles at rest', () => {
    const cfg = car('corvette');
    const { cgToFrontAxleM: b, cgToRearAxleM: c } = cfg.params.chassis;
    const s = drive(start(cfg), cfg, controls(), 1);
    const w = M * G;
    expect(s.wheelLoadN[0]! + s.wheelLoadN[1]!).toBeCloseTo((c / (b + c)) * w, 6);
    expect(s.wheelLoadN[2]! + s.wheelLoadN[3]!).toBeCloseTo((b / (b + c)) * w, 6);
    expect(s.wheelLoadN[0]).toBeCloseTo(s.wheelLoadN[1]!, 9);
  });

  it('launches traction-limited at a = μ·g·b/(L − μ·h) with rolling wheels, loads as eq. 9–10', () => {
    const mu = 0.8;
    const cfg = car('lecture-basic', {
      model: { weightTransfer: true, drag: false, rollingResistance: false },
      engine: { constantForceN: 50000 },
      tyres: { frictionCoefficient: mu },
    });
    const { cgToFrontAxleM: b, cgToRearAxleM: c, cgHeightM: h } = cfg.params.chassis;
    const L = b + c;
    // F = μ·W_r = μ·(b/L·m·g + h/L·m·a) ⇒ a = μ·g·b/(L − μ·h)
    const a = (mu * G * b) / (L - mu * h);
    const s = drive(start(cfg), cfg, controls({ throttle: 1 }), 2);
    expect(s.accelLongMps2).toBeCloseTo(a, 6);
    expect(s.wheelLoadN[2]! + s.wheelLoadN[3]!).toBeCloseTo((b / L) * M * G + (h / L) * M * a, 3);
    expect(s.wheelLoadN[0]! + s.wheelLoadN[1]!).toBeCloseTo((c / L) * M * G - (h / L) * M * a, 3);
  });

  it('spins the driven wheels past the peak slip and still transmits μ·W_r (slip model)', () => {
    const mu = 0.8;
    const cfg = car('corvette', {
      model: { drive: 'constantForce', drag: false, rollingResistance: false, lateral: 'dynamic' },
      engine: { constantForceN: 50000 },
      tyres: { frictionCoefficient: mu },
    });
    const { cgToFrontAxleM: b, cgToRearAxleM: c, cgHeightM: h } = cfg.params.chassis;
    const L = b + c;
    const iw = cfg.wheelInertiaKgM2;
    // The free front wheels must be spun up too: m·a = μ·W_r − 2·I_w·a/r², W_r as eq. 10.
    const a = (mu * b * M * G) / (L * (M + (2 * iw) / (R * R)) - mu * h * M);
    const s = drive(start(cfg), cfg, controls({ throttle: 1 }), 1);
    expect(s.accelLongMps2 / a - 1).toBeLessThan(2e-3);
    expect(s.accelLongMps2 / a - 1).toBeGreaterThan(-2e-3);
    const peak = mu / cfg.params.tyres.tractionStiffness;
    expect(s.slipRatio[2]).toBeGreaterThan(10 * peak);
    expect(Math.abs(s.slipRatio[0]!)).toBeLessThan(peak);
  });

  it('stops with all wheels locked in v0²/(2·μ·g)', () => {
    const mu = 1;
    const cfg = car('corvette', {
      model: { drag: false, rollingResistance: false, lateral: 'dynamic' },
      brakes: { maxTorqueNm: 50000 },
    });
    const v0 = 25;
    const s = start(cfg, { speedMps: v0, gear: 0 });
    drive(s, cfg, controls({ brake: 1 }), 10, 0.001, (st) => st.vLongMps === 0);
    expect(s.vLongMps).toBe(0);
    expect([...s.wheelOmegaRadps]).toEqual([0, 0, 0, 0]);
    const expected = (v0 * v0) / (2 * mu * G);
    expect(Math.abs(s.xM / expected - 1)).toBeLessThan(5e-3);
  });

  it('coasts with the wheels’ inertia adding 4·I_w/r² to the mass (slip model, neutral)', () => {
    const cfg = car('corvette', { model: { lateral: 'dynamic' } });
    const mEff = M + (4 * cfg.wheelInertiaKgM2) / (R * R);
    const v0 = 40;
    const t = 20;
    const e = Math.exp((-CRR * t) / mEff);
    const expected = (CRR * v0 * e) / (CRR + CD * v0 * (1 - e));
    const s = drive(start(cfg, { speedMps: v0, gear: 0 }), cfg, controls(), t);
    expect(Math.abs(s.vLongMps / expected - 1)).toBeLessThan(2e-3);
    // and not with the bare mass (the check above can tell the two apart)
    const eBare = Math.exp((-CRR * t) / M);
    const bare = (CRR * v0 * eBare) / (CRR + CD * v0 * (1 - eBare));
    expect(Math.abs(s.vLongMps / bare - 1)).toBeGreaterThan(1e-2);
  });
});

describe('engine, gearbox and differential', () => {
  it('turns the engine at v/r·x_g·x_d·60/(2π) rpm in every gear, and jumps by x_g′/x_g on a shift', () => {
    const cfg = car('corvette', { model: { wheels: 'rolling' }, gearbox: { autoShift: false } });
    const ratios = cfg.params.gearbox.ratios;
    const v = 30;
    ratios.forEach((xg, i) => {
      const s = start(cfg, { speedMps: v, gear: i + 1 });
      const expected = Math.max(1000, (v / R) * xg * 3.42 * (60 / (2 * Math.PI)));
      expect(s.engineRpm).toBeCloseTo(expected, 6);
    });
    const s = start(cfg, { speedMps: v, gear: 2 });
    const before = s.engineRpm;
    shiftTo(s, cfg, 3);
    expect(s.engineRpm / before).toBeCloseTo(ratios[2]! / ratios[1]!, 12);
  });

  it('reaches the top speed of a flat torque curve: τ·x_g·x_d·n/r = drag + rolling', () => {
    const tq = 400;
    const cfg = car('corvette', {
      model: { wheels: 'rolling' },
      engine: {
        torqueCurve: [
          [0, tq],
          [20000, tq],
        ],
        redlineRpm: 12000,
      },
      gearbox: { autoShift: false },
    });
    const f = (tq * 1.0 * 3.42 * 0.7) / R;
    const vTop = (-CRR + Math.sqrt(CRR * CRR + 4 * CD * f)) / (2 * CD);
    const s = drive(
      start(cfg, { gear: 4, speedMps: 10 }),
      cfg,
      controls({ throttle: 1 }),
      900,
      0.01,
    );
    expect(s.vLongMps).toBeCloseTo(vTop, 5);
    expect(s.engineRpm).toBeCloseTo((vTop / R) * 3.42 * RADPS_TO_RPM, 3);
  });

  it('holds the rpm at the rev limiter, never above the redline', () => {
    const cfg = car('corvette', { model: { wheels: 'rolling' }, gearbox: { autoShift: false } });
    let maxRpm = 0;
    const s = drive(start(cfg), cfg, controls({ throttle: 1 }), 20, 0.001, (st) => {
      maxRpm = Math.max(maxRpm, st.engineRpm);
    });
    expect(maxRpm).toBeLessThanOrEqual(6000);
    expect(s.engineRpm).toBeGreaterThan(5900);
  });

  it('brakes with the engine off throttle in gear, but never pushes the car backwards', () => {
    const cfg = car('corvette', { gearbox: { autoShift: false }, model: { lateral: 'dynamic' } });
    const v0 = 30;
    // After the tyres' slip has settled (its time constant is I_w·v/(C_t·W·r²) ≈ 15 ms):
    const inGear = drive(start(cfg, { speedMps: v0, gear: 3 }), cfg, controls(), 0.2);
    const neutral = drive(start(cfg, { speedMps: v0, gear: 0 }), cfg, controls(), 0.2);
    // Engine drag τ_eb·(rpm − idle)/(redline − idle) through x_g·x_d·n, on the car and its wheels.
    const ratio = 1.3 * 3.42;
    const rpm = inGear.engineRpm;
    const force = (50 * ((rpm - 1000) / 5000) * ratio * 0.7) / R;
    const mEff = M + (4 * cfg.wheelInertiaKgM2) / (R * R);
    const extra = neutral.accelLongMps2 - inGear.accelLongMps2;
    expect(Math.abs(extra / (force / mEff) - 1)).toBeLessThan(0.02);
    let minV = Infinity;
    drive(start(cfg, { speedMps: 5, gear: 1 }), cfg, controls(), 120, 0.001, (st) => {
      minV = Math.min(minV, st.vLongMps);
    });
    expect(minV).toBeGreaterThanOrEqual(0);
  });

  it('drives backwards in reverse, with the rpm through the reverse ratio', () => {
    const cfg = car('corvette', { model: { lateral: 'dynamic' } });
    const s = drive(start(cfg, { gear: -1 }), cfg, controls({ throttle: 0.5 }), 3);
    expect(s.vLongMps).toBeLessThan(-3);
    const wheel = (s.wheelOmegaRadps[2]! + s.wheelOmegaRadps[3]!) / 2;
    expect(s.engineRpm).toBeCloseTo(Math.max(1000, wheel * -2.9 * 3.42 * RADPS_TO_RPM), 6);
  });

  it('shifts up through the gears at full throttle with the automatic', () => {
    const cfg = car('corvette');
    const gears = new Set<number>();
    drive(start(cfg), cfg, controls({ throttle: 1 }), 30, 0.001, (st) => {
      gears.add(st.gear);
    });
    expect([...gears].sort()).toEqual([1, 2, 3, 4, 5]);
  });

  it('holds a wheel at ω = 0 when the brake torque exceeds the drive torque', () => {
    const cfg = car('corvette', { model: { lateral: 'dynamic' } });
    const s = drive(start(cfg), cfg, controls({ throttle: 0.3, brake: 1 }), 5);
    expect([...s.wheelOmegaRadps]).toEqual([0, 0, 0, 0]);
    expect(s.vLongMps).toBe(0);
    expect(s.xM).toBe(0);
  });

  it('locks the rear wheels on the handbrake while the fronts roll on', () => {
    const cfg = car('corvette', { model: { lateral: 'dynamic' } });
    // Per rear wheel the handbrake's 1250 N·m beats the tyre's μ·W·r ≈ 1030 N·m by ~220 N·m,
    // so the wheel, spinning at 59 rad/s with I_w = 4.3 kg·m², locks in about 1.2 s.
    const s = drive(start(cfg, { speedMps: 20, gear: 0 }), cfg, controls({ handbrake: 1 }), 0.6);
    expect(s.wheelOmegaRadps[2]).toBeGreaterThan(10);
    drive(s, cfg, controls({ handbrake: 1 }), 1);
    expect(s.wheelOmegaRadps[2]).toBe(0);
    expect(s.wheelOmegaRadps[3]).toBe(0);
    expect(s.wheelOmegaRadps[0]! * R).toBeCloseTo(s.vLongMps, 0);
  });
});
