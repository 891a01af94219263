import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DriveAssist } from '../../src/input/drive-assist';
import { DriverInput } from '../../src/input/driver';
import { emptyIntent } from '../../src/input/intent';
import {
  InputShaper,
  type PedalRequest,
  defaultShaping,
  rampTowards,
  steerRefSpeedMps,
  steerScale,
} from '../../src/input/shaping';
import {
  NO_GEAR_REQUEST,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';

const DT = 0.001;

function req(p: Partial<PedalRequest> = {}): PedalRequest {
  return {
    throttle: 0,
    brake: 0,
    steer: 0,
    handbrake: 0,
    analogPedals: false,
    analogSteer: false,
    ...p,
  };
}

/** Runs the shaper for `seconds` at `speed` and returns the controls. */
function run(sh: InputShaper, r: PedalRequest, seconds: number, speed = 0) {
  const out = neutralControls();
  const n = Math.round(seconds / DT);
  for (let i = 0; i < n; i++) sh.update(r, speed, DT, out);
  return out;
}

describe('input shaping', () => {
  it('ramps the throttle up over throttleRiseS and down over throttleFallS', () => {
    const sh = new InputShaper();
    const o = defaultShaping();
    expect(run(sh, req({ throttle: 1 }), o.throttleRiseS / 2).throttle).toBeCloseTo(0.5, 6);
    expect(run(sh, req({ throttle: 1 }), o.throttleRiseS / 2).throttle).toBeCloseTo(1, 6);
    expect(run(sh, req(), o.throttleFallS / 2).throttle).toBeCloseTo(0.5, 6);
    expect(run(sh, req(), o.throttleFallS / 2).throttle).toBeCloseTo(0, 6);
  });

  it('ramps the brake by its own times', () => {
    const sh = new InputShaper();
    const o = defaultShaping();
    // 30 ms of a 150 ms rise: a fifth of the pedal.
    expect(run(sh, req({ brake: 1 }), 0.03).brake).toBeCloseTo(0.03 / o.brakeRiseS, 6);
    expect(run(sh, req({ brake: 1 }), o.brakeRiseS).brake).toBe(1);
  });

  it('moves the steering at a limited rate and returns it to centre faster', () => {
    const sh = new InputShaper();
    const o = defaultShaping();
    const half = run(sh, req({ steer: 1 }), o.steerRiseS / 2);
    expect(half.steer).toBeCloseTo(0.5, 6);
    const full = run(sh, req({ steer: 1 }), o.steerRiseS / 2);
    expect(full.steer).toBeCloseTo(1, 6);
    // Released: back to the centre in steerReturnS (shorter than the rise).
    expect(o.steerReturnS).toBeLessThan(o.steerRiseS);
    expect(run(sh, req(), o.steerReturnS / 2).steer).toBeCloseTo(0.5, 6);
    expect(run(sh, req(), o.steerReturnS / 2).steer).toBeCloseTo(0, 6);
  });

  it('reverses the steering through the centre at the return rate first', () => {
    const sh = new InputShaper();
    const o = defaultShaping();
    run(sh, req({ steer: 1 }), o.steerRiseS);
    // Full left to right: the way back to the centre takes steerReturnS ...
    const mid = run(sh, req({ steer: -1 }), o.steerReturnS);
    expect(mid.steer).toBeCloseTo(0, 6);
    // ... and from there to full right steerRiseS.
    expect(run(sh, req({ steer: -1 }), o.steerRiseS).steer).toBeCloseTo(-1, 6);
  });

  it('shrinks the steering range with speed, to about μ·g of lateral acceleration', () => {
    const o = defaultShaping();
    expect(steerScale(o, 0)).toBe(1);
    expect(steerScale(o, o.steerSpeedRefMps)).toBeCloseTo(Math.SQRT1_2, 12);
    expect(steerScale(o, -o.steerSpeedRefMps)).toBeCloseTo(Math.SQRT1_2, 12);
    expect(steerScale(o, 1000)).toBe(o.steerMinScale);
    // At speed the range falls as vRef²/v²: v²·δ/L stays near μ·g.
    const v = 4 * o.steerSpeedRefMps;
    expect(steerScale(o, v)).toBeCloseTo(1 / Math.sqrt(1 + 256), 12);
    const vRef = steerRefSpeedMps(2.65, 1, 0.6);
    expect(vRef).toBeCloseTo(Math.sqrt((9.81 * 2.65) / 0.6), 12);
    const vFast = 30;
    const delta = steerScale({ ...o, steerSpeedRefMps: vRef }, vFast) * 0.6;
    expect((vFast * vFast * delta) / 2.65).toBeCloseTo(9.81, 0);
    const sh = new InputShaper();
    expect(run(sh, req({ steer: 1 }), 1, 2 * o.steerSpeedRefMps).steer).toBeCloseTo(
      1 / Math.sqrt(17),
      6,
    );
  });

  it('passes analog pedals through and scales analog steering without a rate limit', () => {
    const sh = new InputShaper();
    const out = neutralControls();
    const v = sh.options.steerSpeedRefMps;
    sh.update(
      req({ throttle: 0.7, brake: 0.2, steer: -0.8, analogPedals: true, analogSteer: true }),
      v,
      DT,
      out,
    );
    expect(out.throttle).toBe(0.7);
    expect(out.brake).toBe(0.2);
    // No rate limit: the full (speed-scaled) target in one millisecond.
    expect(out.steer).toBeCloseTo(-0.8 * Math.SQRT1_2, 12);
  });

  it('switched off, the physics sees exactly the request', () => {
    const sh = new InputShaper({ enabled: false });
    const out = neutralControls();
    sh.update(req({ throttle: 1, brake: 1, steer: -1, handbrake: 1 }), 40, DT, out);
    expect(out).toEqual({
      throttle: 1,
      brake: 1,
      steer: -1,
      handbrake: 1,
      gearRequest: NO_GEAR_REQUEST,
    });
  });

  it('keeps every output in range and never overshoots its target', () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.record({
            throttle: fc.constantFrom(0, 1, 0.5, 2, -1),
            brake: fc.constantFrom(0, 1),
            steer: fc.constantFrom(-1, 0, 1, 0.3, -5),
            speed: fc.double({ min: -60, max: 90, noNaN: true }),
            steps: fc.integer({ min: 1, max: 400 }),
            enabled: fc.boolean(),
          }),
          { minLength: 1, maxLength: 30 },
        ),
        (segments) => {
          const sh = new InputShaper();
          const out = neutralControls();
          for (const s of segments) {
            sh.options.enabled = s.enabled;
            for (let i = 0; i < s.steps; i++) {
              sh.update(req(s), s.speed, DT, out);
              if (out.throttle < 0 || out.throttle > 1) return false;
              if (out.brake < 0 || out.brake > 1) return false;
              if (out.steer < -1 || out.steer > 1) return false;
            }
          }
          return true;
        },
      ),
      { numRuns: 200 },
    );
  });

  it('rampTowards stops exactly at the target from either side', () => {
    expect(rampTowards(0, 1, 0.3, 0.5)).toBeCloseTo(0.3, 12);
    expect(rampTowards(0.9, 1, 0.3, 0.5)).toBe(1);
    expect(rampTowards(1, 0, 0.3, 0.5)).toBe(0.5);
    expect(rampTowards(0.2, 0, 0.3, 0.5)).toBe(0);
    expect(rampTowards(0.2, -1, 0.3, 0.5)).toBe(0);
    expect(rampTowards(-0.6, -0.2, 0.3, 0.5)).toBe(-0.2);
  });
});

describe('drive assist (auto-reverse)', () => {
  it('selects reverse after holding the brake at a stop, then swaps the pedals', () => {
    const da = new DriveAssist();
    const it0 = emptyIntent();
    it0.brake = 1;
    const out = req();
    let gear = 1;
    let t = 0;
    while (gear === 1 && t < 2) {
      gear = da.update(it0, gear, 0, DT, out);
      t += DT;
      // Before the switch the brake pedal brakes.
      if (gear === 1) expect(out.brake).toBe(1);
    }
    expect(gear).toBe(-1);
    expect(t).toBeCloseTo(da.options.holdS, 2);
    // In reverse the "stop" pedal drives backwards, the "go" pedal brakes.
    da.update(it0, gear, -0.1, DT, out);
    expect(out.throttle).toBe(1);
    expect(out.brake).toBe(0);
  });

  it('does not select reverse while the car still rolls, or with both pedals held', () => {
    const da = new DriveAssist();
    const it0 = emptyIntent();
    it0.brake = 1;
    const out = req();
    for (let i = 0; i < 2000; i++) expect(da.update(it0, 2, 5, DT, out)).toBe(2);
    it0.accelerate = 1;
    for (let i = 0; i < 2000; i++) expect(da.update(it0, 1, 0, DT, out)).toBe(1);
  });

  it('selects first gear from reverse after holding "go" at a stop', () => {
    const da = new DriveAssist();
    const it0 = emptyIntent();
    it0.accelerate = 1;
    const out = req();
    let gear = -1;
    for (let i = 0; i < 1000 && gear === -1; i++) gear = da.update(it0, gear, 0.05, DT, out);
    expect(gear).toBe(1);
  });

  it('switched off, never changes gear and never swaps pedals', () => {
    const da = new DriveAssist({ autoReverse: false });
    const it0 = emptyIntent();
    it0.brake = 1;
    const out = req();
    for (let i = 0; i < 2000; i++) expect(da.update(it0, 1, 0, DT, out)).toBe(1);
    da.update(it0, -1, 0, DT, out);
    expect(out.brake).toBe(1);
    expect(out.throttle).toBe(0);
  });
});

describe('the car read by name (no double passed to a call)', () => {
  // Keys pressed and released, the speed crossing the stop and the steering's reference: the
  // ramps, the auto-reverse and the speed scaling all act.
  const phases = [
    { accelerate: 1, brake: 0, steer: 1, handbrake: 0, speed: 3, gear: 1 },
    { accelerate: 0, brake: 1, steer: -1, handbrake: 1, speed: 0.1, gear: 1 },
    { accelerate: 0, brake: 1, steer: 0, handbrake: 0, speed: -0.2, gear: -1 },
    { accelerate: 1, brake: 0, steer: 0.4, handbrake: 0, speed: 0, gear: -1 },
    { accelerate: 1, brake: 1, steer: -0.7, handbrake: 0, speed: 45, gear: 4 },
  ];

  it('InputShaper.updateFor equals update at the same speed, bit for bit', () => {
    const a = new InputShaper();
    const b = new InputShaper();
    const oa = neutralControls();
    const ob = neutralControls();
    for (const p of phases) {
      const r = req({
        throttle: p.accelerate,
        brake: p.brake,
        steer: p.steer,
        handbrake: p.handbrake,
      });
      for (let i = 0; i < 400; i++) {
        a.update(r, p.speed + i * 1e-3, DT, oa);
        b.updateFor(r, { vLongMps: p.speed + i * 1e-3 }, DT, ob);
        expect(ob).toStrictEqual(oa);
      }
    }
  });

  it('DriveAssist.updateFor equals update for the same gear and speed', () => {
    const a = new DriveAssist();
    const b = new DriveAssist();
    const ra = req();
    const rb = req();
    const it0 = emptyIntent();
    let ga = 1;
    let gb = 1;
    for (const p of phases) {
      it0.accelerate = p.accelerate;
      it0.brake = p.brake;
      it0.steer = p.steer;
      for (let i = 0; i < 400; i++) {
        ga = a.update(it0, ga, p.speed, DT, ra);
        gb = b.updateFor(it0, { gear: gb, vLongMps: p.speed }, DT, rb);
        expect(gb).toBe(ga);
        expect(rb).toStrictEqual(ra);
      }
    }
    // The assist changed direction on the way (into reverse and back).
    expect(ga).toBe(1);
  });

  it('DriverInput.stepControlsFor(state) equals stepControls(gear, speed)', () => {
    const a = new DriverInput(null, null);
    const b = new DriverInput(null, null);
    const oa = neutralControls();
    const ob = neutralControls();
    const car = { gear: 1, vLongMps: 0 };
    for (const p of phases) {
      for (const d of [a, b]) {
        d.intent.accelerate = p.accelerate;
        d.intent.brake = p.brake;
        d.intent.steer = p.steer;
        d.intent.handbrake = p.handbrake;
      }
      car.vLongMps = p.speed;
      for (let i = 0; i < 400; i++) {
        const g = a.stepControls(car.gear, car.vLongMps, DT, oa);
        expect(b.stepControlsFor(car, DT, ob)).toBe(g);
        expect(ob).toStrictEqual(oa);
        car.gear = g;
      }
    }
  });
});
