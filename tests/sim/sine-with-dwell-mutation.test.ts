/**
 * The sine-with-dwell script and judge case by case (src/sim/sine-with-dwell.ts; issue 26,
 * mutation testing): the rule's numbers, the steering against δ(t) written out with Math.sin
 * on each of its five pieces and at their joins, the coasting gear from the gearbox's ratios by
 * hand, A from a least-squares line fitted here in centred form to the same rig's samples,
 * and a run judged here from its recorded trace (the peak, the ratios, the displacement, the
 * pass marks at their bounds).
 */
import { beforeEach, describe, expect, it, vi } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { stepHeld } from '../../packages/car-physics-engine/src/sim/rig';
import type * as Swd from '../../src/sim/sine-with-dwell';

// The module is loaded afresh for each test: its constants (the speed, the amplitudes, COS, the
// run's length, the rate, the band) are computed when it loads, and Stryker 9.6.1's vitest
// runner switches a mutant on only after the test files' imports (stryker-js #6144).
let W: typeof Swd;
beforeEach(async () => {
  vi.resetModules();
  W = await import('../../src/sim/sine-with-dwell');
});

const G = 9.81;
const f = 0.7;
const T = 1 / f;
const PEAK2 = 0.75 * T;

describe('the rule’s numbers', () => {
  it('0.7 Hz, 500 ms dwell, 80 km/h, 1.5 … 6.5 × A, the limits and times', () => {
    expect(W.SWD_FREQUENCY_HZ).toBe(0.7);
    expect(W.SWD_DWELL_S).toBe(0.5);
    expect(W.SWD_SPEED_MPS).toBeCloseTo(22.2222222, 6);
    expect(W.SWD_AMPLITUDE_FACTORS).toEqual([1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5]);
    expect([W.SWD_YAW_RATIO_1S, W.SWD_YAW_RATIO_175S]).toEqual([0.35, 0.2]);
    expect([W.SWD_LATERAL_M, W.SWD_LATERAL_TIME_S, W.SWD_LATERAL_FROM_FACTOR]).toEqual([
      1.83, 1.07, 5,
    ]);
    expect(W.SWD_STEER_END_S).toBeCloseTo(T + 0.5, 14);
    expect(W.SWD_RUN_S).toBeCloseTo(T + 0.5 + 1.75, 14);
    expect(W.SIS_RATE_RADPS).toBeCloseTo((13.5 / 16) * (Math.PI / 180), 15);
    expect(W.SIS_FIT_BAND_G).toEqual([0.1, 0.375]);
  });
});

describe('sineWithDwellSteer', () => {
  /** δ(t) of S7.9 for amplitude 1, left first. */
  const delta = (t: number) => {
    if (t <= 0) return 0;
    if (t <= PEAK2) return Math.sin(2 * Math.PI * f * t);
    if (t <= PEAK2 + 0.5) return -1;
    if (t <= T + 0.5) return Math.sin(2 * Math.PI * f * (t - 0.5));
    return 0;
  };

  it('is δ(t) on each piece, scaled by the amplitude and the direction', () => {
    for (let t = -0.2; t < 3.5; t += 0.0137) {
      expect(W.sineWithDwellSteer(t, 1, 1)).toBeCloseTo(delta(t), 12);
      expect(W.sineWithDwellSteer(t, 0.25, -1)).toBeCloseTo(-0.25 * delta(t), 12);
    }
  });

  it('at the joins: 0 at BOS, the first peak, −1 through the dwell, back to 0 at COS', () => {
    expect(W.sineWithDwellSteer(0, 2, 1)).toBe(0);
    expect(W.sineWithDwellSteer(-1, 2, 1)).toBe(0);
    expect(W.sineWithDwellSteer(T / 4, 2, 1)).toBeCloseTo(2, 12);
    expect(W.sineWithDwellSteer(PEAK2, 2, 1)).toBeCloseTo(-2, 12);
    expect(W.sineWithDwellSteer(PEAK2 + 1e-9, 2, 1)).toBe(-2);
    expect(W.sineWithDwellSteer(PEAK2 + 0.25, 2, -1)).toBe(2);
    expect(W.sineWithDwellSteer(PEAK2 + 0.5, 2, 1)).toBe(-2);
    expect(W.sineWithDwellSteer(PEAK2 + 0.5 + 0.1, 2, 1)).toBeCloseTo(
      2 * Math.sin(2 * Math.PI * f * (PEAK2 + 0.1)),
      12,
    );
    expect(W.sineWithDwellSteer(W.SWD_STEER_END_S, 2, 1)).toBeCloseTo(0, 12);
    expect(W.sineWithDwellSteer(W.SWD_STEER_END_S - 0.05, 2, 1)).toBeLessThan(0);
    expect(W.sineWithDwellSteer(W.SWD_STEER_END_S + 1e-9, 2, 1)).toBe(0);
    expect(W.sineWithDwellSteer(W.SWD_STEER_END_S + 1, 2, 1)).toBe(0);
  });
});

describe('coastingGear', () => {
  /** The highest gear whose engine speed at v is at least the downshift rpm, by hand. */
  function byHand(preset: string, v: number): number {
    const p = presetParams(preset);
    const omega = v / p.wheels.radiusM;
    let best = 1;
    p.gearbox.ratios.forEach((r, i) => {
      const rpm = (omega * r * p.gearbox.differentialRatio * 60) / (2 * Math.PI);
      if (rpm >= p.gearbox.downshiftRpm) best = i + 1;
    });
    return best;
  }

  it('is the highest gear at or above the downshift rpm, at 80 km/h and at other speeds', () => {
    for (const preset of ['hatchback', 'corvette', 'rally-gravel']) {
      const cfg = compileConfig(presetParams(preset));
      expect(W.coastingGear(cfg), preset).toBe(byHand(preset, W.SWD_SPEED_MPS));
      for (const v of [3, 8, 15, 30, 45, 70])
        expect(W.coastingGear(cfg, v)).toBe(byHand(preset, v));
    }
  });

  it('first gear when even first is below the downshift rpm (walking pace)', () => {
    const cfg = compileConfig(presetParams('corvette'));
    expect(W.coastingGear(cfg, 0.1)).toBe(1);
    expect(W.coastingGear(cfg, 0)).toBe(1);
  });

  it('top gear at a speed where it is exactly at the downshift rpm', () => {
    const p = presetParams('hatchback');
    const cfg = compileConfig(p);
    const top = p.gearbox.ratios.length;
    const rpmPerMps = (cfg.overallRatioByGear[top + 1]! / p.wheels.radiusM) * (60 / (2 * Math.PI));
    // A speed a hair above and one a hair below the downshift rpm in top gear.
    expect(W.coastingGear(cfg, (p.gearbox.downshiftRpm / rpmPerMps) * (1 + 1e-12))).toBe(top);
    expect(W.coastingGear(cfg, (p.gearbox.downshiftRpm / rpmPerMps) * (1 - 1e-12))).toBe(top - 1);
  });
});

describe('slowlyIncreasingSteerA', () => {
  /** A by hand: the same rig, the samples kept, a centred least-squares line, both ways. */
  function aByHand(preset: string, dt: number): number {
    const cfg = compileConfig(presetParams(preset));
    const maxAngle = cfg.params.steering.maxAngleRad;
    const as: number[] = [];
    for (const dir of [1, -1]) {
      const s = createState(cfg, { speedMps: W.SWD_SPEED_MPS, gear: W.coastingGear(cfg) });
      const c = { throttle: 0, brake: 0, steer: 0, handbrake: 0 };
      const xs: number[] = [];
      const ys: number[] = [];
      for (let i = 1; i < 1e6; i++) {
        const d = W.SIS_RATE_RADPS * i * dt;
        c.steer = (dir * d) / maxAngle;
        stepHeld(s, c, cfg, dt, W.SWD_SPEED_MPS);
        const ay = dir * s.accelLatMps2;
        if (ay >= 0.1 * G && ay <= 0.375 * G) {
          xs.push(d);
          ys.push(ay);
        }
        if (ay > 0.375 * G || d > maxAngle) break;
      }
      const mx = xs.reduce((a, b) => a + b, 0) / xs.length;
      const my = ys.reduce((a, b) => a + b, 0) / ys.length;
      let sxy = 0;
      let sxx = 0;
      xs.forEach((x, k) => {
        sxy += (x - mx) * (ys[k]! - my);
        sxx += (x - mx) * (x - mx);
      });
      const slope = sxy / sxx;
      as.push(mx + (0.3 * G - my) / slope);
    }
    return (as[0]! + as[1]!) / 2;
  }

  it('is the 0.3 g point of the fitted line, the mean of both ways', () => {
    for (const preset of ['hatchback', 'corvette']) {
      const cfg = compileConfig(presetParams(preset));
      const a = W.slowlyIncreasingSteerA(cfg, 0.002);
      expect(a / aByHand(preset, 0.002)).toBeCloseTo(1, 9);
      expect(a).toBeGreaterThan(0);
    }
  });

  it('the default step is 1 ms', () => {
    const cfg = compileConfig(presetParams('hatchback'));
    expect(W.slowlyIncreasingSteerA(cfg) / aByHand('hatchback', 0.001)).toBeCloseTo(1, 9);
  });

  it('refuses a car whose steering lock ends before the band, saying why', () => {
    const p = presetParams('hatchback');
    p.steering.maxAngleRad = 0.002;
    expect(() => W.slowlyIncreasingSteerA(compileConfig(p), 0.002)).toThrow(
      new Error('slowly increasing steer: the car never reached the fit band'),
    );
  });
});

describe('runSineWithDwell', () => {
  /** A run traced here and judged by the rule's text. */
  function byHand(
    preset: string,
    amp: number,
    dir: 1 | -1,
    factor: number,
    dt: number,
    esc = true,
  ) {
    const p = presetParams(preset);
    p.aids.esc = esc;
    const cfg = compileConfig(p);
    const s = createState(cfg, { speedMps: W.SWD_SPEED_MPS, gear: W.coastingGear(cfg) });
    const c = { throttle: 0, brake: 0, steer: 0, handbrake: 0 };
    const n = Math.round((T + 0.5 + 1.75) / dt);
    const ts: number[] = [];
    const yr: number[] = [];
    const ym: number[] = [];
    const esc_: number[] = [];
    for (let i = 1; i <= n; i++) {
      c.steer = W.sineWithDwellSteer(i * dt, amp, dir) / cfg.params.steering.maxAngleRad;
      step(s, c, cfg, dt);
      ts.push(i * dt);
      yr.push(s.yawRateRadps);
      ym.push(s.yM);
      esc_.push(s.escActive);
    }
    // The first peak of −dir·yaw after the sign change at T/2: the largest value before the
    // first fall from a positive value, looked for up to the first step past COS.
    const v = yr.map((y) => -dir * y);
    let peak = 0;
    for (let k = ts.findIndex((t) => t > T / 2); k < n; k++) {
      if (v[k]! > peak) peak = v[k]!;
      else if (peak > 0 && v[k]! < v[k - 1]!) break;
      if (ts[k]! > T + 0.5) break;
    }
    const at = (tS: number) => Math.min(n, Math.round(tS / dt)) - 1;
    const r1 = v[at(T + 0.5 + 1)]! / peak;
    const r175 = v[at(T + 0.5 + 1.75)]! / peak;
    const lateral = dir * ym[at(1.07)]!;
    return {
      cfg,
      want: {
        amplitudeRad: amp,
        direction: dir,
        peakYawRadps: -dir * peak,
        ratio1s: r1,
        ratio175s: r175,
        lateralM: lateral,
        yawPass: r1 <= 0.35 && r175 <= 0.2,
        lateralPass: factor < 5 || lateral >= 1.83,
        maxYawRadps: Math.max(...yr.map(Math.abs)),
        maxEscActive: Math.max(0, ...esc_),
      },
    };
  }

  it('judges a run as its trace says, both ways, with and without stability control', () => {
    for (const [amp, dir, factor, esc] of [
      [0.06, 1, 5, true],
      [0.06, -1, 6.5, true],
      [0.02, 1, 1.5, true],
      [0.08, 1, 6, false],
    ] as const) {
      const { cfg, want } = byHand('hatchback', amp, dir, factor, 0.002, esc);
      const got = W.runSineWithDwell(cfg, amp, dir, factor, 0.002);
      expect(got).toEqual(want);
    }
  });

  it('the displacement counts from 5 × A: below it a small one passes', () => {
    const { cfg, want } = byHand('hatchback', 0.01, 1, 4.5, 0.002);
    expect(want.lateralM).toBeLessThan(1.83);
    expect(W.runSineWithDwell(cfg, 0.01, 1, 4.5, 0.002).lateralPass).toBe(true);
    expect(W.runSineWithDwell(cfg, 0.01, 1, 5, 0.002).lateralPass).toBe(false);
  });

  it('the default step is 1 ms', () => {
    const { cfg, want } = byHand('hatchback', 0.05, 1, 5, 0.001);
    expect(W.runSineWithDwell(cfg, 0.05, 1, 5)).toEqual(want);
  });
});
