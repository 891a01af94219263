/**
 * packages/car-physics-engine/src/physics/gearbox.ts against hand-computed rpm and shifts
 * (issue 26, mutation testing; see docs/tests.md#mutation-testing).
 *
 * A test gearbox in round numbers: ratios 3, 2, 1.5, 1, x_d = 3 (overall 9, 6, 4.5, 3), reverse
 * 2.5 (overall −7.5), idle 1000 rpm, upshift 5500, downshift 2500, rear-wheel drive. The engine
 * rpm the wheels impose is ω̄·x_g·x_d·60/(2π) with ω̄ the mean of the driven (rear) wheels'
 * spins (erratum 3), floored at idle; the automatic shifts up above the upshift rpm, down below
 * the downshift rpm if the lower gear's rpm, rpm·x_{g−1}/x_g, stays under the upshift rpm, and
 * never within 0.5 s of a shift.
 */
import { describe, expect, it } from 'vitest';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import {
  AUTO_SHIFT_HOLD_S,
  NO_GEAR_REQUEST,
  shiftTo,
  stageGearbox,
  writeEngineRpm,
} from '../../packages/car-physics-engine/src/physics/gearbox';
import type { ParamPatch } from '../../packages/car-physics-engine/src/physics/schema';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import {
  type StepContext,
  createStepContext,
} from '../../packages/car-physics-engine/src/physics/step-context';
import { car, controls, start } from './helpers';

/** rad/s to rpm, written out here. */
const RPM = 60 / (2 * Math.PI);

function boxCar(patch: ParamPatch = {}): CarConfig {
  return car('corvette', {
    ...patch,
    gearbox: {
      ratios: [3, 2, 1.5, 1],
      differentialRatio: 3,
      reverseRatio: 2.5,
      upshiftRpm: 5500,
      downshiftRpm: 2500,
      autoShift: true,
      ...patch.gearbox,
    },
    engine: { idleRpm: 1000, inertiaKgM2: 0, ...patch.engine },
    drivetrain: { layout: 'rwd', ...patch.drivetrain },
    model: { drive: 'engine', wheels: 'slip', ...patch.model },
  });
}

/** A car in gear `gear` with its rear wheels at `rl`, `rr` rad/s and its front ones at 100. */
function withSpins(cfg: CarConfig, gear: number, rl: number, rr = rl): CarState {
  const s = start(cfg);
  s.gear = gear;
  s.wheelOmegaRadps.set([100, 100, rl, rr]);
  s.shiftHoldS = 0;
  return s;
}

function context(dt = 0.001): StepContext {
  const x = createStepContext();
  x.dt = dt;
  x.clutchOn = false;
  x.gearRequest = NO_GEAR_REQUEST;
  return x;
}

/**
 * The rpm of a driven spin w in a gear of overall ratio `ratio`, as the step multiplies it
 * (w·ratio, then × 60/(2π)): to put a threshold exactly at a test's rpm, for its boundary.
 */
const rpmOf = (w: number, ratio: number): number => w * ratio * RPM;

describe('writeEngineRpm: rpm = ω̄·x_g·x_d·60/(2π), at least idle', () => {
  it('the test car has the intended overall ratios', () => {
    expect([...boxCar().overallRatioByGear]).toEqual([-7.5, 0, 9, 6, 4.5, 3]);
  });

  it('first gear at 20 rad/s: 180 rad/s at the crank, 1718.9 rpm', () => {
    const cfg = boxCar();
    const s = withSpins(cfg, 1, 20);
    s.clutchSlipRpm = 123;
    writeEngineRpm(s, cfg);
    expect(s.engineRpm).toBeCloseTo(180 * RPM, 9);
    expect(s.engineOmegaRadps).toBeCloseTo(180, 9);
    expect(s.clutchSlipRpm).toBe(0);
  });

  it('reads the driven wheels’ mean spin only: rear 30 and 34 in third gear', () => {
    const cfg = boxCar();
    const s = withSpins(cfg, 3, 30, 34);
    writeEngineRpm(s, cfg);
    expect(s.engineRpm).toBeCloseTo(32 * 4.5 * RPM, 9);
    // Front-wheel drive reads the front wheels (at 100 here): 100·4.5.
    const fwd = boxCar({ drivetrain: { layout: 'fwd' } });
    const f = withSpins(fwd, 3, 18, 22);
    writeEngineRpm(f, fwd);
    expect(f.engineRpm).toBeCloseTo(100 * 4.5 * RPM, 9);
  });

  it('below idle, in neutral, and turning backwards in a forward gear: idle', () => {
    const cfg = boxCar();
    for (const [gear, w] of [
      [1, 2],
      [0, 100],
      [2, -100],
      [-1, 10],
    ] as const) {
      const s = withSpins(cfg, gear, w);
      writeEngineRpm(s, cfg);
      expect(s.engineRpm).toBe(1000);
      expect(s.engineOmegaRadps).toBeCloseTo(1000 / RPM, 12);
    }
  });

  it('reverse at −30 rad/s: (−30)·(−7.5) = 225 rad/s at the crank', () => {
    const cfg = boxCar();
    const s = withSpins(cfg, -1, -30);
    writeEngineRpm(s, cfg);
    expect(s.engineRpm).toBeCloseTo(225 * RPM, 9);
  });

  it('a spinning engine keeps its own speed: rpm from ω_e, the clutch’s slip against G·ω̄', () => {
    const cfg = boxCar({ engine: { inertiaKgM2: 0.2 } });
    const s = withSpins(cfg, 1, 20);
    s.engineOmegaRadps = 300;
    writeEngineRpm(s, cfg);
    expect(s.engineOmegaRadps).toBe(300);
    expect(s.engineRpm).toBeCloseTo(300 * RPM, 9);
    expect(s.clutchSlipRpm).toBeCloseTo((300 - 180) * RPM, 9);
  });
});

describe('shiftTo', () => {
  it('clamps to −1…n and truncates, returns the gear, holds the automatic 0.5 s', () => {
    const cfg = boxCar();
    for (const [ask, got] of [
      [7, 4],
      [4, 4],
      [-3, -1],
      [-1, -1],
      [2.7, 2],
      [3, 3],
    ] as const) {
      const s = withSpins(cfg, 1, 20);
      expect(shiftTo(s, cfg, ask)).toBe(got);
      expect(s.gear).toBe(got);
      expect(s.shiftHoldS).toBe(AUTO_SHIFT_HOLD_S);
    }
    expect(AUTO_SHIFT_HOLD_S).toBe(0.5);
  });

  it('the rpm follows the new gear at once: rpm·x_g′/x_g', () => {
    const cfg = boxCar();
    const s = withSpins(cfg, 1, 20);
    writeEngineRpm(s, cfg);
    shiftTo(s, cfg, 2);
    expect(s.engineRpm).toBeCloseTo(20 * 6 * RPM, 9);
  });

  it('a spinning engine: a change of gear opens the clutch for the shift time; the same gear does not', () => {
    const cfg = boxCar({ engine: { inertiaKgM2: 0.2 }, gearbox: { shiftTimeS: 0.3 } });
    const s = withSpins(cfg, 1, 20);
    s.clutchShiftS = 0;
    shiftTo(s, cfg, 1);
    expect(s.clutchShiftS).toBe(0);
    shiftTo(s, cfg, 2);
    expect(s.clutchShiftS).toBe(0.3);
    // The lecture's engine has no clutch to open.
    const lecture = boxCar({ gearbox: { shiftTimeS: 0.3 } });
    const l = withSpins(lecture, 1, 20);
    shiftTo(l, lecture, 2);
    expect(l.clutchShiftS).toBe(0);
  });

  it('a spinning engine with a shift longer than 0.5 s holds the automatic for the shift', () => {
    const long = boxCar({ engine: { inertiaKgM2: 0.2 }, gearbox: { shiftTimeS: 0.8 } });
    const s = withSpins(long, 1, 20);
    shiftTo(s, long, 2);
    expect(s.shiftHoldS).toBe(0.8);
    const short = boxCar({ engine: { inertiaKgM2: 0.2 }, gearbox: { shiftTimeS: 0.3 } });
    const t = withSpins(short, 1, 20);
    shiftTo(t, short, 2);
    expect(t.shiftHoldS).toBe(0.5);
    // The lecture's engine: 0.5 s whatever the shift time.
    const lecture = boxCar({ gearbox: { shiftTimeS: 0.8 } });
    const l = withSpins(lecture, 1, 20);
    shiftTo(l, lecture, 2);
    expect(l.shiftHoldS).toBe(0.5);
  });
});

describe('stageGearbox: the automatic', () => {
  it('shifts up above the upshift rpm: first gear at 70 rad/s is 6016 rpm → second, 4011 rpm', () => {
    const cfg = boxCar();
    const s = withSpins(cfg, 1, 70);
    stageGearbox(s, cfg, context());
    expect(s.gear).toBe(2);
    expect(s.shiftHoldS).toBe(0.5);
    expect(s.engineRpm).toBeCloseTo(70 * 6 * RPM, 9);
    // The lecture's engine has no clutch to open.
    expect(s.clutchShiftS).toBe(0);
  });

  it('not at the upshift rpm itself, nor in top gear, nor in neutral or reverse', () => {
    const cfg = boxCar();
    const edge = boxCar({ gearbox: { upshiftRpm: rpmOf(60, 9) } });
    const at = withSpins(edge, 1, 60);
    stageGearbox(at, edge, context());
    expect(at.gear).toBe(1);
    const over = withSpins(edge, 1, 60.001);
    stageGearbox(over, edge, context());
    expect(over.gear).toBe(2);
    const top = withSpins(cfg, 4, 300);
    stageGearbox(top, cfg, context());
    expect(top.gear).toBe(4);
    for (const g of [0, -1]) {
      const s = withSpins(cfg, g, g === 0 ? 300 : -300);
      stageGearbox(s, cfg, context());
      expect(s.gear).toBe(g);
    }
  });

  it('never within the hold: it counts down by dt, and shifts when it reaches 0', () => {
    const cfg = boxCar();
    const s = withSpins(cfg, 1, 70);
    s.shiftHoldS = 0.002;
    stageGearbox(s, cfg, context());
    expect(s.gear).toBe(1);
    expect(s.shiftHoldS).toBeCloseTo(0.001, 15);
    s.shiftHoldS = 0.001;
    stageGearbox(s, cfg, context());
    expect(s.gear).toBe(2);
    // A hold of 0 stays 0 (it is not counted below).
    const z = withSpins(cfg, 2, 60);
    stageGearbox(z, cfg, context());
    expect(z.shiftHoldS).toBe(0);
    // A 1/30 s step counts down by 1/30.
    const big = withSpins(cfg, 1, 20);
    big.shiftHoldS = 0.4;
    stageGearbox(big, cfg, context(1 / 30));
    expect(big.shiftHoldS).toBeCloseTo(0.4 - 1 / 30, 15);
  });

  it('shifts down below the downshift rpm when the lower gear stays under the upshift rpm', () => {
    const cfg = boxCar();
    // Third gear at 50 rad/s: 2148.6 rpm < 2500; second would be 2864.8 < 5500.
    const s = withSpins(cfg, 3, 50);
    stageGearbox(s, cfg, context());
    expect(s.gear).toBe(2);
    expect(s.shiftHoldS).toBe(0.5);
    expect(s.engineRpm).toBeCloseTo(50 * 6 * RPM, 9);
    expect(s.clutchShiftS).toBe(0);
    // Second gear at 40 rad/s: 2291.8 rpm; first 3437.7: down to first.
    const t = withSpins(cfg, 2, 40);
    stageGearbox(t, cfg, context());
    expect(t.gear).toBe(1);
    // Not below first gear.
    const f = withSpins(cfg, 1, 5);
    stageGearbox(f, cfg, context());
    expect(f.gear).toBe(1);
    // Not at or above the downshift rpm.
    const edge = boxCar({ gearbox: { downshiftRpm: rpmOf(50, 4.5) } });
    const at = withSpins(edge, 3, 50);
    stageGearbox(at, edge, context());
    expect(at.gear).toBe(3);
    const under = withSpins(edge, 3, 49.999);
    stageGearbox(under, edge, context());
    expect(under.gear).toBe(2);
  });

  it('does not shift down when the lower gear would be above the upshift rpm', () => {
    // Ratios 6 and 2: second gear at 2400 rpm would be 7200 in first.
    const cfg = boxCar({ gearbox: { ratios: [6, 2, 1.5, 1] } });
    const s = withSpins(cfg, 2, 2400 / (6 * RPM));
    stageGearbox(s, cfg, context());
    expect(s.gear).toBe(2);
    // The lower gear's rpm exactly at the upshift rpm: no downshift either. Ratios 2, 1 with
    // x_d 3: second gear at 100 rad/s is 2864.8 rpm, twice that (exactly) in first.
    const two = boxCar({
      gearbox: { ratios: [2, 1], downshiftRpm: 3000, upshiftRpm: 2 * rpmOf(100, 3) },
    });
    const e = withSpins(two, 2, 100);
    stageGearbox(e, two, context());
    expect(e.gear).toBe(2);
    // Just below it, it does.
    const b = withSpins(two, 2, 99.9);
    stageGearbox(b, two, context());
    expect(b.gear).toBe(1);
  });

  it('the downshift reads the ratios of the gear and the one below, not others', () => {
    // Ratios 4, 3, 1.5, 1: third gear at 2400 rpm would be 4800 in second (< 5500, so down),
    // though first (6400) would be above.
    const cfg = boxCar({ gearbox: { ratios: [4, 3, 1.5, 1] } });
    const s = withSpins(cfg, 3, 2400 / (4.5 * RPM));
    stageGearbox(s, cfg, context());
    expect(s.gear).toBe(2);
    // Ratios 3, 2, 0.9, 0.6: fourth at 2400 rpm would be 3600 in third: down; with the ratio
    // pair read as 0.6/0.9 it would not matter, so check a pair where it does: 3, 1, 0.5, 0.2
    // fourth at 2400 → third 6000 > 5500: stays.
    const c2 = boxCar({ gearbox: { ratios: [3, 1, 0.5, 0.2] } });
    const t = withSpins(c2, 4, 2400 / (0.6 * RPM));
    stageGearbox(t, c2, context());
    expect(t.gear).toBe(4);
  });

  it('off with autoShift false, and with the constant-force drive', () => {
    for (const cfg of [
      boxCar({ gearbox: { autoShift: false } }),
      boxCar({ model: { drive: 'constantForce' } }),
    ]) {
      const up = withSpins(cfg, 1, 70);
      stageGearbox(up, cfg, context());
      expect(up.gear).toBe(1);
      const down = withSpins(cfg, 3, 50);
      stageGearbox(down, cfg, context());
      expect(down.gear).toBe(3);
    }
  });

  it('the engine rpm follows the wheels after the automatic', () => {
    const cfg = boxCar({ gearbox: { autoShift: false } });
    const s = withSpins(cfg, 2, 40);
    s.engineRpm = 0;
    stageGearbox(s, cfg, context());
    expect(s.engineRpm).toBeCloseTo(40 * 6 * RPM, 9);
  });

  it('the driver’s request comes last and overrides the automatic', () => {
    const cfg = boxCar();
    const s = withSpins(cfg, 1, 70);
    const x = context();
    x.gearRequest = 1;
    stageGearbox(s, cfg, x);
    expect(s.gear).toBe(1);
    expect(s.engineRpm).toBeCloseTo(70 * 9 * RPM, 9);
    const r = withSpins(cfg, 2, 20);
    const y = context();
    y.gearRequest = -1;
    stageGearbox(r, cfg, y);
    expect(r.gear).toBe(-1);
  });
});

describe('stageGearbox without a clutch this step', () => {
  it('leaves the clutch’s clock and the step’s drive alone', () => {
    // A spinning engine's step first, so that the clutch's record holds a locked step.
    const spin = boxCar({ engine: { inertiaKgM2: 0.2 }, gearbox: { autoShift: false } });
    const t = start(spin, { speedMps: 10, gear: 2 });
    step(t, controls({ throttle: 1 }), spin, 0.001);
    const cfg = boxCar({ gearbox: { autoShift: false } });
    const s = withSpins(cfg, 2, 40);
    s.clutchShiftS = 0.1;
    const x = context();
    x.wheelTorque = 1234;
    stageGearbox(s, cfg, x);
    expect(s.clutchShiftS).toBe(0.1);
    expect(x.wheelTorque).toBe(1234);
  });
});

describe('stageGearbox with a spinning engine (through step)', () => {
  it('an automatic upshift opens the clutch for the whole shift time, and holds for it', () => {
    const cfg = boxCar({ engine: { inertiaKgM2: 0.2 }, gearbox: { shiftTimeS: 0.8 } });
    const s = start(cfg, { speedMps: 25, gear: 1 });
    // 25 m/s on the corvette's wheels in first (overall 9) is far above 5500 rpm.
    step(s, controls(), cfg, 0.001);
    expect(s.gear).toBe(2);
    expect(s.clutchShiftS).toBe(0.8);
    expect(s.shiftHoldS).toBe(0.8);
  });

  it('the clutch’s clock runs down by dt in a step without a shift', () => {
    const cfg = boxCar({ engine: { inertiaKgM2: 0.2 }, gearbox: { autoShift: false } });
    const s = start(cfg, { speedMps: 10, gear: 2 });
    s.clutchShiftS = 0.1;
    step(s, controls({ throttle: 1 }), cfg, 0.001);
    expect(s.gear).toBe(2);
    expect(s.clutchShiftS).toBeCloseTo(0.099, 15);
  });

  it('an automatic downshift opens it too', () => {
    const cfg = boxCar({ engine: { inertiaKgM2: 0.2 }, gearbox: { shiftTimeS: 0.3 } });
    const s = start(cfg, { speedMps: 8, gear: 4 });
    step(s, controls(), cfg, 0.001);
    expect(s.gear).toBe(3);
    expect(s.clutchShiftS).toBe(0.3);
  });
});
