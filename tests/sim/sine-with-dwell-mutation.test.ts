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
import { RADPS_TO_RPM } from '../../packages/car-physics-engine/src/physics/engine';
import { sin as detSin } from 'car-physics-engine/model';
import type { CarState, Controls } from '../../packages/car-physics-engine/src/physics/state';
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

describe('sineWithDwellSteer at its joins, to the bit', () => {
  // The joins as the module computes them: 3/(4f), that plus the dwell, 1/f plus the dwell.
  const peak2 = 3 / (4 * f);
  const dwellEnd = peak2 + 0.5;
  const cos = 1 / f + 0.5;

  it('the sine and the dwell meet at exactly −a: both joins of the dwell give −1 to the bit', () => {
    // The sine's value there is −1 exactly (so either piece may take the join, see the marks).
    expect(detSin(2 * Math.PI * f * peak2)).toBe(-1);
    expect(detSin(2 * Math.PI * f * (dwellEnd - 0.5))).toBe(-1);
    expect(W.sineWithDwellSteer(peak2, 0.5, 1)).toBe(-0.5);
    expect(W.sineWithDwellSteer(dwellEnd, 0.5, -1)).toBe(0.5);
  });

  it('COS belongs to the last quarter of the sine: sin(2π·f·(1/f)), not the 0 after it', () => {
    expect(cos).toBe(W.SWD_STEER_END_S);
    const last = Math.sin(2 * Math.PI * f * (cos - 0.5));
    expect(last).not.toBe(0);
    expect(Math.abs(last)).toBeLessThan(1e-15);
    expect(W.sineWithDwellSteer(cos, 1, 1)).toBe(last);
    expect(W.sineWithDwellSteer(cos, 2, -1)).toBe(-2 * last);
  });

  it('BOS: 0 at t = 0, +0 as the sine gives it', () => {
    expect(detSin(0)).toBe(0);
    expect(W.sineWithDwellSteer(0, 2, 1)).toBe(0);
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

// The judge and the fit on traces written here: the engine's step and the rig's step replaced
// by a script that sets the state's yaw rate, displacement or lateral acceleration at the k-th
// step of each run (k from 1, counted per state) and records the controls it is given, so that
// the traces can sit exactly on the rule's bounds and have the shapes (a bump before the sign
// change, a flat shoulder, two peaks) no car here drives. The module is loaded with the script
// in place of the engine's step and stepHeld; createState and the rest are the engine's own.
type ScriptFn = (k: number, s: CarState, c: Controls) => void;
async function withScript(script: ScriptFn) {
  const calls: Controls[] = [];
  const counts = new WeakMap<CarState, number>();
  const fake = (s: CarState, c: Controls) => {
    calls.push({ ...c });
    const k = (counts.get(s) ?? 0) + 1;
    counts.set(s, k);
    script(k, s, c);
  };
  vi.resetModules();
  vi.doMock('car-physics-engine/model', async (importOriginal) => ({
    ...(await importOriginal<typeof import('car-physics-engine/model')>()),
    step: fake,
    stepHeld: fake,
  }));
  const M = await import('../../src/sim/sine-with-dwell');
  vi.doUnmock('car-physics-engine/model');
  return { M, calls };
}

const hatch = () => compileConfig(presetParams('hatchback'));
const SIGN_CHANGE = 1 / (2 * f);
const COS = 1 / f + 0.5;

/** A step dt (near `near`) for which some whole number of steps lands exactly on `t`. */
function dtLandingOn(t: number, near: number): { dt: number; k: number } {
  for (let k = Math.round(t / near); ; k++) {
    const dt = t / k;
    if (k * dt === t) return { dt, k };
  }
}

describe('runSineWithDwell on scripted yaw rates', () => {
  /**
   * A run whose yaw rate against the first direction is v(t), with v = r1 over the second
   * around COS + 1 and v = r175 from COS + 1.6 on, and the CG at yM(t) sideways.
   */
  async function scripted(
    v: (t: number) => number,
    opts: { dir?: 1 | -1; r1?: number; r175?: number; dt?: number; yM?: number; factor?: number },
  ) {
    const dir = opts.dir ?? 1;
    const dt = opts.dt ?? 0.01;
    const { M, calls } = await withScript((k, s) => {
      const t = k * dt;
      let w = v(t);
      if (t > COS + 0.9 && t < COS + 1.1) w = opts.r1 ?? 0.1;
      if (t > COS + 1.6) w = opts.r175 ?? 0.05;
      s.yawRateRadps = -dir * w;
      s.yM = dir * (opts.yM ?? 2);
      s.escActive = 0;
    });
    const cfg = hatch();
    return { got: M.runSineWithDwell(cfg, 0.05, dir, opts.factor ?? 5, dt), calls, cfg, M, dt };
  }

  /** A triangle from 0 at t0 up to `top` at t1 and down again to 0 at t2. */
  const tri = (t: number, t0: number, t1: number, t2: number, top: number) =>
    t <= t0 || t >= t2 ? 0 : t <= t1 ? (top * (t - t0)) / (t1 - t0) : (top * (t2 - t)) / (t2 - t1);

  it('hands the step the throttle, the brake and the handbrake released, and the script', async () => {
    const { calls, cfg, M, dt } = await scripted((t) => tri(t, 0.8, 1.2, 1.6, 1), {});
    expect(calls).toHaveLength(Math.round((T + 0.5 + 1.75) / dt));
    calls.forEach((c, i) => {
      expect(c).toEqual({
        throttle: 0,
        brake: 0,
        handbrake: 0,
        steer: M.sineWithDwellSteer((i + 1) * dt, 0.05, 1) / cfg.params.steering.maxAngleRad,
      });
    });
  });

  it('the peak is looked for only after the steering changes sign (a bump before is not it)', async () => {
    // v = 3 from 0.4 s to 0.6 s, between the first steer's peak and the sign change at 0.714 s.
    const v = (t: number) => (t > 0.4 && t < 0.6 ? 3 : tri(t, 0.8, 1.2, 1.6, 1));
    const { got } = await scripted(v, { r1: 0.25, r175: 0.125 });
    expect(got.peakYawRadps).toBeCloseTo(-1, 12);
    expect(got.ratio1s).toBeCloseTo(0.25, 12);
  });

  it('a sample exactly at the sign change is not after it', async () => {
    const { dt, k } = dtLandingOn(SIGN_CHANGE, 0.01);
    // 3 at that sample, then a flat-topped peak of 1 (from 1.0 s to 1.4 s) at any dt.
    const v = (t: number) => (t === k * dt ? 3 : Math.min(1, tri(t, 0.8, 1.2, 1.6, 2)));
    const { got } = await scripted(v, { dt });
    expect(got.peakYawRadps).toBe(-1);
  });

  it('a flat shoulder on the way up is not the peak; the first fall ends the search', async () => {
    // Up to 1 at 0.9 s, flat to 1.0 s, up to 2 at 1.2 s, down to 0 at 1.5 s, then up to 4.
    const v = (t: number) =>
      t <= 0.8
        ? 0
        : t <= 0.9
          ? (t - 0.8) * 10
          : t <= 1.0
            ? 1
            : t <= 1.2
              ? 1 + (t - 1.0) * 5
              : t <= 1.5
                ? 2 - ((t - 1.2) * 2) / 0.3
                : tri(t, 1.5, 1.8, 2.1, 4);
    for (const dir of [1, -1] as const) {
      const { got } = await scripted(v, { dir, r1: 0.5, r175: 0.25 });
      expect(got.peakYawRadps).toBeCloseTo(-dir * 2, 12);
      expect(got.ratio1s).toBeCloseTo(0.25, 12);
      expect(got.ratio175s).toBeCloseTo(0.125, 12);
      expect(got.maxYawRadps).toBeCloseTo(4, 12);
    }
  });

  it('of two peaks before COS, the first', async () => {
    const v = (t: number) => tri(t, 0.8, 1.0, 1.2, 1) + tri(t, 1.3, 1.6, 1.9, 2);
    const { got } = await scripted(v, {});
    expect(got.peakYawRadps).toBeCloseTo(-1, 12);
  });

  it('a yaw rate still growing at COS: the search takes COS itself and the next step', async () => {
    const { dt, k } = dtLandingOn(COS, 0.01);
    expect(k * dt).toBe(COS);
    const { got } = await scripted((t) => (t > 0.8 ? t - 0.8 : 0), { dt });
    // The first sample past COS is (k + 1)·dt.
    expect(got.peakYawRadps).toBeCloseTo(-((k + 1) * dt - 0.8), 12);
  });

  it('S5.2.1 and S5.2.2: each ratio passes at its limit and fails above it, both are needed', async () => {
    // A peak of exactly 1 at 1.2 s, 0.5 around it.
    const v = (t: number) => (t > 0.8 && t < 1.6 ? (Math.abs(t - 1.2) < 0.005 ? 1 : 0.5) : 0);
    for (const [r1, r175, pass] of [
      [0.35, 0.2, true],
      [0.5, 0.1, false],
      [0.1, 0.5, false],
      [0.375, 0.2, false],
      [0.35, 0.25, false],
    ] as const) {
      const { got } = await scripted(v, { r1, r175 });
      expect([got.ratio1s, got.ratio175s]).toEqual([r1, r175]);
      expect(got.yawPass, `${r1} ${r175}`).toBe(pass);
    }
  });

  it('S5.2.3: exactly 1.83 m sideways passes, a hair less fails, both ways', async () => {
    const v = (t: number) => tri(t, 0.8, 1.2, 1.6, 1);
    for (const dir of [1, -1] as const) {
      const at = await scripted(v, { dir, yM: 1.83 });
      expect(at.got.lateralM).toBe(1.83);
      expect(at.got.lateralPass).toBe(true);
      const below = await scripted(v, { dir, yM: 1.8299999 });
      expect(below.got.lateralPass).toBe(false);
    }
  });
});

describe('slowlyIncreasingSteerA on scripted lateral accelerations', () => {
  const LO = 0.1 * G;
  const HI = 0.375 * G;

  /** A with the lateral acceleration at the k-th step ay(k) in the direction of the steer. */
  async function scripted(ay: (k: number) => number, cfg = hatch(), dt = 0.01) {
    const { M, calls } = await withScript((k, s, c) => {
      s.accelLatMps2 = (c.steer > 0 ? 1 : -1) * ay(k);
    });
    return { a: M.slowlyIncreasingSteerA(cfg, dt), calls, M };
  }

  /** The 0.3 g point of the least-squares line through the (x, y), in centred form. */
  function fitA(pts: [number, number][]): number {
    const mx = pts.reduce((a, p) => a + p[0], 0) / pts.length;
    const my = pts.reduce((a, p) => a + p[1], 0) / pts.length;
    let sxy = 0;
    let sxx = 0;
    for (const [x, y] of pts) {
      sxy += (x - mx) * (y - my);
      sxx += (x - mx) * (x - mx);
    }
    return mx + (0.3 * G - my) * (sxx / sxy);
  }
  const x = (k: number, dt = 0.01) => (((13.5 / 16) * Math.PI) / 180) * k * dt;

  it('hands the rig the throttle, the brake and the handbrake released', async () => {
    const { calls } = await scripted((k) => (k < 5 ? LO + 0.3 * k : 5 * G));
    expect(calls).toHaveLength(10);
    for (const c of calls) {
      expect(c.throttle).toBe(0);
      expect(c.brake).toBe(0);
      expect(c.handbrake).toBe(0);
    }
  });

  it('the band is closed: samples exactly at 0.1 g and 0.375 g are in the fit', async () => {
    // Below, exactly 0.1 g, two inside off the line of the ends, exactly 0.375 g, above.
    const ys = [0, LO, 2, 3.5, HI, 5 * G];
    const { a } = await scripted((k) => ys[k - 1]!);
    const want = fitA([2, 3, 4, 5].map((k) => [x(k), ys[k - 1]!]));
    expect(a / want).toBeCloseTo(1, 12);
    // Not the fits without an end.
    expect(Math.abs(a / fitA([3, 4, 5].map((k) => [x(k), ys[k - 1]!])) - 1)).toBeGreaterThan(1e-3);
    expect(Math.abs(a / fitA([2, 3, 4].map((k) => [x(k), ys[k - 1]!])) - 1)).toBeGreaterThan(1e-3);
  });

  it('the wind-on stops at the first sample above 0.375 g, not at one exactly on it', async () => {
    // In the band, exactly 0.375 g, back in the band, above it, and in the band ever after.
    const ys = [LO, 2, HI, 2.5, 5 * G];
    const { a } = await scripted((k) => (k <= 5 ? ys[k - 1]! : 2));
    const want = fitA([1, 2, 3, 4].map((k) => [x(k), ys[k - 1]!]));
    expect(a / want).toBeCloseTo(1, 12);
  });

  it('two samples in the band are enough: A is on the line through them', async () => {
    const ys = [0.5, 1.5, 3.25, 5 * G];
    const { a } = await scripted((k) => ys[k - 1]!);
    // The line through (x(2), 1.5) and (x(3), 3.25), at 0.3 g.
    const want = x(2) + ((0.3 * G - 1.5) * (x(3) - x(2))) / (3.25 - 1.5);
    expect(a / want).toBeCloseTo(1, 12);
  });
});

describe('coastingGear at exactly the downshift rpm', () => {
  it('a gear exactly at the downshift rpm is kept (at least, not above)', () => {
    const p = presetParams('hatchback');
    const c0 = compileConfig(p);
    const top = p.gearbox.ratios.length;
    // The downshift rpm set to top gear's engine speed at 80 km/h: ω_wheel · overall · 60/2π.
    p.gearbox.downshiftRpm =
      (W.SWD_SPEED_MPS / p.wheels.radiusM) * c0.overallRatioByGear[top + 1]! * RADPS_TO_RPM;
    const cfg = compileConfig(p);
    expect(cfg.params.gearbox.downshiftRpm).toBe(p.gearbox.downshiftRpm);
    expect(W.coastingGear(cfg)).toBe(top);
    expect(RADPS_TO_RPM).toBeCloseTo(60 / (2 * Math.PI), 14);
  });
});
