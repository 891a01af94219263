/**
 * The engine with inertia and the clutch (packages/car-physics-engine/src/physics/clutch.ts, engine.inertiaKgM2 > 0),
 * against expectations worked out here from the preset's own numbers: free revving by
 * dω/dt = τ/I (the curve integrated by quadrature) and the engine braking's exponential fall,
 * the rev limiter, an automatic launch, a downshift at speed through the clutch, the energy
 * of a coasting car, the rotating-mass factor of a locked engine, and no NaN at the corners.
 */
import { describe, expect, it } from 'vitest';
import { RADPS_TO_RPM } from '../../packages/car-physics-engine/src/physics/engine';
import { shiftTo } from '../../packages/car-physics-engine/src/physics/gearbox';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import { type CarState, kineticEnergyJ } from '../../packages/car-physics-engine/src/physics/state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { car, controls, start, stateNumbers } from './helpers';

const IE = 0.25;
const spinning = (patch: ParamPatch = {}): ParamPatch => ({
  ...patch,
  engine: { inertiaKgM2: IE, ...patch.engine },
  gearbox: { autoShift: false, ...patch.gearbox },
});

/** The corvette preset's torque curve (schema-powertrain.ts LS1_TORQUE_CURVE), interpolated. */
function curveNm(cfgPoints: readonly (readonly [number, number])[], rpm: number): number {
  const pts = cfgPoints;
  if (rpm <= pts[0]![0]) return pts[0]![1];
  for (let i = 1; i < pts.length; i++) {
    const [x1, y1] = pts[i]!;
    const [x0, y0] = pts[i - 1]!;
    if (rpm <= x1) return y0 + ((y1 - y0) * (rpm - x0)) / (x1 - x0);
  }
  return pts[pts.length - 1]![1];
}

/** Speed, m/s, at which gear `g` of `cfg` turns the engine at `rpm` (no slip). */
function speedAt(cfg: ReturnType<typeof car>, g: number, rpm: number): number {
  return (rpm / RADPS_TO_RPM / cfg.overallRatioByGear[g + 1]!) * cfg.params.wheels.radiusM;
}

describe('free revving in neutral', () => {
  it('revs up at dω/dt = τ(ω)/I: the time from 1500 to 5000 rpm matches ∫ I dω/τ within 0.3 %', () => {
    const cfg = car('corvette', spinning());
    const pts = cfg.params.engine.torqueCurve;
    // t = ∫ I_e dω / τ(ω), Simpson over 3500 rpm in 7000 pieces.
    const n = 7000;
    const a = 1500 / RADPS_TO_RPM;
    const b = 5000 / RADPS_TO_RPM;
    const h = (b - a) / n;
    let sum = 0;
    for (let i = 0; i <= n; i++) {
      const w = i === 0 || i === n ? 1 : i % 2 === 1 ? 4 : 2;
      sum += (w * IE) / curveNm(pts, (a + i * h) * RADPS_TO_RPM);
    }
    const expected = (sum * h) / 3;
    const s = start(cfg, { gear: 0 });
    const c = controls({ throttle: 1 });
    let t1500 = NaN;
    let t5000 = NaN;
    for (let i = 0; i < 2000 && Number.isNaN(t5000); i++) {
      const before = s.engineRpm;
      const t0 = s.timeS;
      step(s, c, cfg, 0.001);
      // The crossing time by linear interpolation within the step.
      const at = (x: number) => t0 + ((x - before) / (s.engineRpm - before)) * 0.001;
      if (before < 1500 && s.engineRpm >= 1500) t1500 = at(1500);
      if (before < 5000 && s.engineRpm >= 5000) t5000 = at(5000);
    }
    const got = t5000 - t1500;
    expect(Math.abs(got / expected - 1)).toBeLessThan(0.003);
    // At the flat top of the curve (4250 rpm, 478 N·m) over 10 ms: Δω = τ·Δt/I.
    const s2 = start(cfg, { gear: 0 });
    s2.engineOmegaRadps = 4245 / RADPS_TO_RPM;
    const w0 = s2.engineOmegaRadps;
    for (let i = 0; i < 10; i++) step(s2, c, cfg, 0.001);
    const dw = s2.engineOmegaRadps - w0;
    expect(Math.abs(dw / ((478 * 0.01) / IE) - 1)).toBeLessThan(0.002);
    expect(s.clutchSlipRpm).toBe(0);
  });

  it('falls back by its own braking torque: rpm − idle = (rpm₀ − idle)·e^(−λt), λ = τ_eb/(I·(redline − idle)) per rpm', () => {
    const cfg = car('corvette', spinning());
    const e = cfg.params.engine;
    const s = start(cfg, { gear: 0 });
    s.engineOmegaRadps = 5800 / RADPS_TO_RPM;
    const c = controls();
    for (let i = 0; i < 2000; i++) step(s, c, cfg, 0.001);
    const lambda = (e.brakingTorqueNm * RADPS_TO_RPM) / (IE * (e.redlineRpm - e.idleRpm));
    const expected = e.idleRpm + (5800 - e.idleRpm) * Math.exp(-lambda * 2);
    expect(Math.abs(s.engineRpm - expected)).toBeLessThan(0.003 * (expected - e.idleRpm));
    // And it settles at idle, never below.
    for (let i = 0; i < 30 * 60; i++) step(s, c, cfg, 1 / 30);
    expect(s.engineRpm).toBeGreaterThanOrEqual(e.idleRpm);
    expect(s.engineRpm).toBeLessThan(e.idleRpm + 1);
  });
});

describe('the rev limiter', () => {
  for (const dt of [0.001, 1 / 30]) {
    it(`holds the redline in neutral and in every gear at full throttle, dt ${dt.toFixed(4)} s`, () => {
      const cfg = car('corvette', spinning());
      const red = cfg.params.engine.redlineRpm;
      for (let g = 0; g <= cfg.gearCount; g++) {
        const s = start(cfg, { gear: g, speedMps: g === 0 ? 0 : speedAt(cfg, g, 5000) });
        let max = 0;
        const c = controls({ throttle: 1 });
        for (let i = 0; i < Math.round(6 / dt); i++) {
          step(s, c, cfg, dt);
          max = Math.max(max, s.engineRpm);
        }
        expect(max, `gear ${g}`).toBeLessThanOrEqual(red + 1e-6);
        // Neutral and the gears that can pull to the redline end inside the limiter's band.
        if (g <= 3) expect(s.engineRpm, `gear ${g}`).toBeGreaterThan(red - 100);
      }
    });
  }
});

describe('the automatic launch', () => {
  for (const dt of [0.001, 1 / 60]) {
    it(`pulls away at full throttle without dropping below idle; the slip goes to 0, dt ${dt.toFixed(4)} s`, () => {
      const cfg = car('corvette', spinning({ gearbox: { autoShift: true } }));
      const idle = cfg.params.engine.idleRpm;
      const s = start(cfg);
      const c = controls({ throttle: 1 });
      let minRpm = Infinity;
      let maxSlip = 0;
      let lockedAt = NaN;
      for (let i = 0; i < Math.round(3 / dt); i++) {
        step(s, c, cfg, dt);
        minRpm = Math.min(minRpm, s.engineRpm);
        maxSlip = Math.max(maxSlip, s.clutchSlipRpm);
        expect(s.clutchSlipRpm).toBeGreaterThanOrEqual(0);
        if (Number.isNaN(lockedAt) && s.clutchSlipRpm === 0) lockedAt = s.timeS;
      }
      expect(minRpm).toBeGreaterThanOrEqual(idle);
      // It slipped (the engine ran ahead of the wheels), then locked, still in first gear.
      expect(maxSlip).toBeGreaterThan(1000);
      expect(lockedAt).toBeGreaterThan(0.5);
      expect(lockedAt).toBeLessThan(2.5);
      expect(s.gear).toBe(1);
      expect(s.clutchSlipRpm).toBe(0);
      expect(s.vLongMps).toBeGreaterThan(8);
    });
  }

  it('does not creep with the throttle released: the engine idles, the car stays', () => {
    const cfg = car('corvette', spinning());
    const s = start(cfg);
    for (let i = 0; i < 3000; i++) step(s, controls(), cfg, 0.001);
    expect(s.engineRpm).toBe(cfg.params.engine.idleRpm);
    expect(Math.abs(s.vLongMps)).toBeLessThan(1e-6);
  });
});

describe('a downshift at speed', () => {
  for (const dt of [0.001, 1 / 60]) {
    it(`raises the rpm through the clutch, never faster than (τ_max + C)·dt/I per step, to the new gear's, dt ${dt.toFixed(4)} s`, () => {
      const cfg = car('corvette', spinning());
      const c = controls();
      const s = start(cfg, { gear: 3, speedMps: speedAt(cfg, 3, 3000) });
      for (let i = 0; i < Math.round(0.5 / dt); i++) step(s, c, cfg, dt);
      expect(s.clutchSlipRpm).toBe(0);
      const before = s.engineRpm;
      shiftTo(s, cfg, 2);
      // The engine keeps its speed at the shift; the gearbox input is now faster.
      expect(s.engineRpm).toBe(before);
      expect(s.clutchSlipRpm).toBeLessThan(-800);
      const bound = ((478 + cfg.params.gearbox.clutchMaxTorqueNm) * dt * RADPS_TO_RPM) / IE;
      let prev = s.engineRpm;
      let maxJump = 0;
      for (let i = 0; i < Math.round(1 / dt); i++) {
        step(s, c, cfg, dt);
        maxJump = Math.max(maxJump, Math.abs(s.engineRpm - prev));
        prev = s.engineRpm;
      }
      expect(maxJump).toBeLessThanOrEqual(bound);
      // Locked in second at the wheels' rpm, well above where it started.
      expect(s.clutchSlipRpm).toBe(0);
      const wheelRpm =
        0.5 *
        (s.wheelOmegaRadps[2]! + s.wheelOmegaRadps[3]!) *
        cfg.overallRatioByGear[3]! *
        RADPS_TO_RPM;
      expect(Math.abs(s.engineRpm - wheelRpm)).toBeLessThan(1e-6 * wheelRpm);
      expect(s.engineRpm).toBeGreaterThan(before * 1.25);
    });
  }
});

describe('energy', () => {
  for (const dt of [0.001, 1 / 30]) {
    it(`coasting in gear with the clutch locked never gains kinetic energy (body, wheels, ½·I_e·ω_e²), dt ${dt.toFixed(4)} s`, () => {
      const cfg = car('corvette', spinning());
      const s = start(cfg, { gear: 3, speedMps: 30 });
      let e0 = kineticEnergyJ(s, cfg);
      for (let i = 0; i < Math.round(10 / dt); i++) {
        step(s, controls(), cfg, dt);
        const e = kineticEnergyJ(s, cfg);
        expect(e).toBeLessThanOrEqual(e0 * (1 + 1e-12));
        expect(s.clutchSlipRpm).toBe(0);
        e0 = e;
      }
      expect(s.vLongMps).toBeLessThan(28);
    });
  }
});

describe('the rotating mass', () => {
  /**
   * Full throttle in second gear at 4200 rpm (the flat top of the curve), clutch locked:
   * m_eff·a = η·G·τ(rpm)/r + F_drag + F_rr, m_eff = m + (4·I_w + I_e·G²)/r².
   */
  function accel(ie: number): { a: number; predicted: number } {
    const cfg = car('corvette', { engine: { inertiaKgM2: ie }, gearbox: { autoShift: false } });
    const p = cfg.params;
    const s: CarState = start(cfg, { gear: 2, speedMps: speedAt(cfg, 2, 4100) });
    const c = controls({ throttle: 1 });
    for (let i = 0; i < 200; i++) step(s, c, cfg, 0.001);
    expect(s.clutchSlipRpm).toBe(0);
    const g = cfg.overallRatioByGear[3]!;
    const r = p.wheels.radiusM;
    const tau = curveNm(p.engine.torqueCurve, s.engineRpm);
    const mEff = p.chassis.massKg + (4 * cfg.wheelInertiaKgM2 + ie * g * g) / (r * r);
    const force = (p.gearbox.efficiency * g * tau) / r + s.dragForceN + s.rollingForceN;
    return { a: s.accelLongMps2, predicted: force / mEff };
  }

  it('slows the pull by the factor m_eff of the closed form, within 1 %', () => {
    const without = accel(0);
    const withI = accel(IE);
    expect(Math.abs(without.a / without.predicted - 1)).toBeLessThan(0.01);
    expect(Math.abs(withI.a / withI.predicted - 1)).toBeLessThan(0.01);
    // About 5 % slower: (m + 4·I_w/r²)/(m + (4·I_w + I_e·G²)/r²) = 1650/1730.
    const ratio = withI.a / without.a;
    expect(ratio).toBeGreaterThan(0.94);
    expect(ratio).toBeLessThan(0.965);
  });
});

describe('the open differential', () => {
  it('lets the rear wheels turn at different speeds in a steady turn as without the engine inertia (within 1 %)', () => {
    // The engine is coupled to the mean of the driven spins: a steady difference between them
    // is not resisted (clutch.ts), so a part-throttle turn comes out as the lecture car's.
    const run = (inertiaKgM2: number) => {
      const cfg = car('corvette', {
        engine: { inertiaKgM2 },
        gearbox: { autoShift: false },
        model: { lateral: 'dynamic' },
      });
      const s = start(cfg, { speedMps: 15, gear: 2 });
      const c = controls({ throttle: 0.25, steer: 0.3 });
      for (let i = 0; i < 3000; i++) step(s, c, cfg, 0.001);
      return { dw: s.wheelOmegaRadps[2]! - s.wheelOmegaRadps[3]!, r: s.yawRateRadps };
    };
    const a = run(0);
    const b = run(IE);
    expect(Math.abs(a.dw)).toBeGreaterThan(1);
    expect(Math.abs(b.dw / a.dw - 1)).toBeLessThan(0.01);
    expect(Math.abs(b.r / a.r - 1)).toBeLessThan(0.01);
  });
});

describe('accuracy', () => {
  it('converges: a launch through the gears at dt 1/60 and 1/30 s ends within 0.05 m/s and 0.5 m of dt 0.1 ms', () => {
    const cfg = car('corvette', { engine: { inertiaKgM2: IE } });
    const run = (dt: number) => {
      const s = start(cfg);
      for (let i = 0; i < Math.round(8 / dt); i++) {
        step(s, controls({ throttle: i * dt < 6 ? 1 : 0 }), cfg, dt);
      }
      return s;
    };
    const ref = run(0.0001);
    expect(ref.gear).toBeGreaterThanOrEqual(2);
    for (const dt of [1 / 60, 1 / 30]) {
      const s = run(dt);
      expect(Math.abs(s.vLongMps - ref.vLongMps)).toBeLessThan(0.05);
      expect(Math.abs(s.xM - ref.xM)).toBeLessThan(0.5);
    }
  });
});

describe('no NaN at the corners of the parameters, dt 1/30 s', () => {
  it('stays finite and bounded over shifts, launches, braking and turns', () => {
    const layouts = ['rwd', 'fwd', 'awd'] as const;
    const diffs = ['open', 'locked', 'limitedSlip'] as const;
    for (const inertiaKgM2 of [0.001, 2])
      for (const clutchMaxTorqueNm of [10, 5000])
        for (const shiftTimeS of [0, 2])
          for (const layout of layouts)
            for (const differential of diffs) {
              const cfg = car('corvette', {
                engine: { inertiaKgM2 },
                gearbox: { clutchMaxTorqueNm, shiftTimeS, autoShift: true },
                drivetrain: { layout, differential },
                model: { tyre: layout === 'awd' ? 'magicFormula' : 'lecture' },
                aids: { abs: shiftTimeS > 0, tcs: shiftTimeS > 0, esc: shiftTimeS > 0 },
              });
              const s = start(cfg);
              let maxSpeed = 0;
              for (let i = 0; i < 600; i++) {
                const t = i / 30;
                const c = controls({
                  throttle: t % 8 < 5 ? 1 : 0,
                  brake: t % 8 >= 6 ? 1 : 0,
                  steer: Math.sin(t),
                });
                if (i === 300) shiftTo(s, cfg, 0);
                if (i === 330) shiftTo(s, cfg, 1);
                step(s, c, cfg, 1 / 30);
                maxSpeed = Math.max(maxSpeed, Math.hypot(s.vLongMps, s.vLatMps));
              }
              const tag = `${inertiaKgM2} ${clutchMaxTorqueNm} ${shiftTimeS} ${layout} ${differential}`;
              expect(stateNumbers(s).every(Number.isFinite), tag).toBe(true);
              expect(maxSpeed, tag).toBeLessThan(80);
              expect(s.engineRpm, tag).toBeGreaterThanOrEqual(cfg.params.engine.idleRpm);
              expect(s.engineRpm, tag).toBeLessThanOrEqual(cfg.params.engine.redlineRpm + 1e-6);
            }
  });

  it('keeps clutchSlipRpm at 0 without engine inertia', () => {
    const cfg = car('corvette');
    const s = start(cfg);
    for (let i = 0; i < 3000; i++) {
      step(s, controls({ throttle: 1 }), cfg, 0.001);
      expect(s.clutchSlipRpm).toBe(0);
    }
  });
});
