/**
 * The lab's drivers and run hooks (src/lab/drivers.ts, src/lab/run-hooks.ts; issue 26,
 * mutation testing), one step at a time against their laws worked by hand: the angle wrap,
 * the circle driver's errors and its steering integrator with its clamp, the PI speed holder
 * with its anti-windup, the cruising gear, the trace's sampling and rounding, and the
 * throttled progress.
 */
import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { RADPS_TO_RPM } from '../../packages/car-physics-engine/src/physics/engine';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  type CarState,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';
import {
  CircleDriver,
  STEERING_RATIO,
  SpeedHolder,
  cruisingGear,
  wrapAngle,
} from '../../src/lab/drivers';
import { LabTrace, NO_HOOKS, TRACE_DT_S, throttledProgress } from '../../src/lab/run-hooks';

const cfg = compileConfig(presetParams('corvette'));
const L = cfg.wheelbaseM;
const MAX = cfg.params.steering.maxAngleRad;

/** A state at (x, y) heading `h`, moving at `vLong`, `vLat` with yaw rate `r`. */
function at(x: number, y: number, h: number, vLong: number, vLat = 0, r = 0): CarState {
  const s = createState(cfg);
  s.xM = x;
  s.yM = y;
  s.headingRad = h;
  s.vLongMps = vLong;
  s.vLatMps = vLat;
  s.yawRateRadps = r;
  return s;
}

describe('wrapAngle', () => {
  it('wraps to (−π, π]', () => {
    expect(wrapAngle(0)).toBe(0);
    expect(wrapAngle(1)).toBe(1);
    expect(wrapAngle(Math.PI)).toBe(Math.PI);
    expect(wrapAngle(-Math.PI)).toBe(Math.PI);
    expect(wrapAngle(3 * Math.PI)).toBeCloseTo(Math.PI, 12);
    expect(wrapAngle(7)).toBeCloseTo(7 - 2 * Math.PI, 12);
    expect(wrapAngle(-4)).toBeCloseTo(-4 + 2 * Math.PI, 12);
    expect(wrapAngle(-1)).toBe(-1);
    expect(wrapAngle(4 * Math.PI + 0.5)).toBeCloseTo(0.5, 12);
  });

  it('assumes a 16:1 steering gear', () => {
    expect(STEERING_RATIO).toBe(16);
  });
});

describe('CircleDriver', () => {
  // A 40 m circle about (100, −50), driven anticlockwise.
  const driver = (delta = 0.05) => new CircleDriver(cfg, 40, 100, -50, delta);

  it('measures the distance outside the circle and the course error inwards', () => {
    const d = driver();
    expect(d.radialErrorM(at(142, -50, Math.PI / 2, 10))).toBeCloseTo(2, 12);
    expect(d.radialErrorM(at(100, -50 + 37, Math.PI, 10))).toBeCloseTo(-3, 12);
    // East of the centre, heading north: on the tangent.
    expect(d.headingErrorRad(at(140, -50, Math.PI / 2, 10))).toBeCloseTo(0, 12);
    // Heading 0.1 rad to the left of it (inwards).
    expect(d.headingErrorRad(at(140, -50, Math.PI / 2 + 0.1, 10))).toBeCloseTo(0.1, 12);
    // Sliding: the course is the heading plus the sideslip atan(v_lat/v_long).
    expect(d.headingErrorRad(at(140, -50, Math.PI / 2, 10, 10 * Math.tan(0.05)))).toBeCloseTo(
      0.05,
      12,
    );
    // North of the centre the tangent points west (π); wrapped across ±π.
    expect(d.headingErrorRad(at(100, -10, -Math.PI + 0.2, 10))).toBeCloseTo(0.2, 12);
    expect(d.headingErrorRad(at(100, -10, Math.PI - 0.2, 10))).toBeCloseTo(-0.2, 12);
  });

  it('keeps its steer when on the circle, on course, turning at v/R', () => {
    const d = driver(0.05);
    const c = neutralControls();
    d.drive(at(140, -50, Math.PI / 2, 20, 0, 20 / 40), c, 0.001);
    expect(d.deltaRad).toBeCloseTo(0.05, 12);
    expect(c.steer).toBeCloseTo(0.05 / MAX, 12);
  });

  it('winds on (L·dt/τ)·(κ* − r/v), κ* = 1/R + e/ℓ² − 2ζ·ψ_e/ℓ', () => {
    const d = driver(0.05);
    const c = neutralControls();
    // 2 m outside, 0.1 rad inwards, yaw rate 0.4 rad/s at 20 m/s, dt 0.01 s.
    const s = at(142, -50, Math.PI / 2 + 0.1, 20, 0, 0.4);
    const want = 1 / 40 + 2 / 64 - (2 * 0.8 * 0.1) / 8;
    const delta = 0.05 + ((L * 0.01) / 0.12) * (want - 0.4 / 20);
    d.drive(s, c, 0.01);
    expect(d.deltaRad).toBeCloseTo(delta, 12);
    expect(c.steer).toBeCloseTo(delta / MAX, 12);
    // Below 1 m/s the speed counts as 1 m/s.
    const slow = driver(0);
    slow.drive(at(140, -50, Math.PI / 2, 0.5, 0, 0.2), c, 0.01);
    expect(slow.deltaRad).toBeCloseTo(((L * 0.01) / 0.12) * (1 / 40 - 0.2 / 1), 12);
  });

  it('stops at full lock either way', () => {
    const c = neutralControls();
    const out = driver(0.9 * MAX);
    out.drive(at(190, -50, Math.PI / 2, 20), c, 0.1);
    expect(out.deltaRad).toBe(MAX);
    expect(c.steer).toBe(1);
    const inward = driver(-0.9 * MAX);
    inward.drive(at(101, -50, Math.PI / 2, 20, 0, 5), c, 0.1);
    expect(inward.deltaRad).toBe(-MAX);
    expect(c.steer).toBe(-1);
  });
});

describe('SpeedHolder', () => {
  it('is a PI law k_p·e + k_i·∫e with the integral held while clamped', () => {
    const h = new SpeedHolder(20);
    const c = neutralControls();
    // 19.5 m/s: e = 0.5, u = 0.25 + 0.5·(0 + 0.05) = 0.275; the integral takes 0.05.
    h.drive(at(0, 0, 0, 19.5), c, 0.1);
    expect(c.throttle).toBeCloseTo(0.275, 12);
    // Again: u = 0.25 + 0.5·(0.05 + 0.05) = 0.3.
    h.drive(at(0, 0, 0, 19.5), c, 0.1);
    expect(c.throttle).toBeCloseTo(0.3, 12);
    // Far below: clamped at 1, the integral (0.1) not wound up.
    h.drive(at(0, 0, 0, 10), c, 0.1);
    expect(c.throttle).toBe(1);
    // Above the target: 0.5·(−1) + 0.5·(0.1 − 0.1) = −0.5, clamped at 0, integral kept.
    h.drive(at(0, 0, 0, 21), c, 0.1);
    expect(c.throttle).toBe(0);
    // Back at 19.5: 0.25 + 0.5·(0.1 + 0.05) = 0.325, as if the clamped steps never were.
    h.drive(at(0, 0, 0, 19.5), c, 0.1);
    expect(c.throttle).toBeCloseTo(0.325, 12);
    // Exactly on target: the integral alone, 0.5·0.15.
    h.drive(at(0, 0, 0, 20), c, 0.1);
    expect(c.throttle).toBeCloseTo(0.075, 12);
  });
});

describe('SpeedHolder at its clamps', () => {
  it('a throttle of exactly 1 or 0 still winds the integral (only beyond them it is held)', () => {
    // e = 1, dt = 1: u = 0.5 + 0.5·(0 + 1) = 1 exactly; the integral takes 1.
    const h = new SpeedHolder(21);
    const c = neutralControls();
    h.drive(at(0, 0, 0, 20), c, 1);
    expect(c.throttle).toBe(1);
    h.drive(at(0, 0, 0, 21), c, 1);
    expect(c.throttle).toBe(0.5);
    // e = 0.5 (u = 0.5, integral 0.5), then e = −0.25: u = −0.125 + 0.5·0.25 = 0 exactly,
    // the integral 0.25; then on target: 0.5·0.25.
    const z = new SpeedHolder(20.5);
    z.drive(at(0, 0, 0, 20), c, 1);
    expect(c.throttle).toBe(0.5);
    z.drive(at(0, 0, 0, 20.75), c, 1);
    expect(c.throttle).toBe(0);
    z.drive(at(0, 0, 0, 20.5), c, 1);
    expect(c.throttle).toBe(0.125);
  });
});

describe('cruisingGear', () => {
  it('is the highest gear that keeps the engine at or above the downshift rpm', () => {
    const rpm = (v: number, g: number) =>
      (v / cfg.params.wheels.radiusM) * cfg.overallRatioByGear[g + 1]! * RADPS_TO_RPM;
    const down = cfg.params.gearbox.downshiftRpm;
    for (const v of [15, 22.2, 30, 45, 70]) {
      const g = cruisingGear(cfg, v);
      expect(rpm(v, g)).toBeGreaterThanOrEqual(down);
      if (g < cfg.gearCount) expect(rpm(v, g + 1)).toBeLessThan(down);
    }
    expect(cruisingGear(cfg, 70)).toBe(cfg.gearCount);
    // Crawling: first gear, even below the downshift rpm.
    expect(rpm(0.5, 1)).toBeLessThan(down);
    expect(cruisingGear(cfg, 0.5)).toBe(1);
    // Exactly at the downshift rpm in second gear: second gear.
    const v2 = (down / RADPS_TO_RPM / cfg.overallRatioByGear[3]!) * cfg.params.wheels.radiusM;
    expect(cruisingGear(cfg, v2 * (1 + 1e-12))).toBe(2);
  });
});

describe('LabTrace', () => {
  it('keeps a sample every TRACE_DT_S (within 1e-9 s), rounded to 0.1 mm and 10 µrad', () => {
    expect(TRACE_DT_S).toBe(0.02);
    const t = new LabTrace();
    const s = at(1.234567, -2.345678, 0.1234567, 10);
    s.steerAngleRad = -0.0123456;
    for (const time of [0, 0.01, 0.02 - 1e-9, 0.03, 0.039, 0.04, 0.05]) t.add(time, s);
    expect(t.length).toBe(3);
    expect(t.done()).toEqual({
      dtS: 0.02,
      xM: [1.2346, 1.2346, 1.2346],
      yM: [-2.3457, -2.3457, -2.3457],
      headingRad: [0.12346, 0.12346, 0.12346],
      steerRad: [-0.01235, -0.01235, -0.01235],
    });
    t.clear();
    expect(t.length).toBe(0);
    expect(t.done()).toEqual({ dtS: 0.02, xM: [], yM: [], headingRad: [], steerRad: [] });
    // After a clear the clock starts again at 0.
    t.add(0, s);
    expect(t.length).toBe(1);
    expect(NO_HOOKS).toEqual({});
  });
});

describe('throttledProgress', () => {
  it('passes on a clamped, rising fraction once it has moved by minStep', () => {
    const seen: number[] = [];
    const p = throttledProgress((f) => seen.push(f));
    for (const f of [0.01, 0.02, 0.03, 0.05, 0.04, -1, 0.5, 1.5, 2]) p(f);
    expect(seen).toEqual([0.02, 0.05, 0.5, 1]);
    // With no minimum step, a fraction below 0 is passed on as 0.
    const all: number[] = [];
    const r = throttledProgress((f) => all.push(f), 0);
    r(-1);
    r(0.5);
    expect(all).toEqual([0, 0.5]);
    const coarse: number[] = [];
    const q = throttledProgress((f) => coarse.push(f), 0.25);
    for (const f of [0.1, 0.2, 0.25, 0.4, 0.5, 0.75]) q(f);
    expect(coarse).toEqual([0.25, 0.5, 0.75]);
  });
});
