/**
 * Input shaping: keyboard input is digital, a car is not. As driving games do, the shaper
 *  - ramps the pedals (a key press moves the pedal to full in `*RiseS`, a release back to 0 in
 *    `*FallS`), so a tap is a dab and full throttle does not light up the tyres at once;
 *  - moves the steering at a limited rate towards its target and returns it to centre faster;
 *  - shrinks the steering range with speed: scale(v) = max(minScale, 1 / √(1 + (v/vRef)⁴)),
 *    which is 1 at a walking pace and vRef²/v² at speed. The kinematic lateral acceleration of
 *    a steer angle δ is v²·δ/L, so a range ∝ 1/v² keeps a full key press near the same
 *    lateral acceleration at any speed; `steerRefSpeedMps` puts that at about μ·g, the friction
 *    limit (full lock at 30 m/s would only spin the car).
 * Analog input (a gamepad) is not ramped or rate-limited, only range-limited with speed.
 *
 * This lives in the input layer, not in the physics: switched off (`enabled: false`), the
 * physics sees exactly what the driver does, which is what the lecture's model is about.
 */
import type { Controls } from 'car-physics-engine';

/** Parameters of the shaper. Times are for the full range 0 → 1 (or centre → full lock). */
export interface ShapingOptions {
  /** Shaping on; off passes the intent through unchanged. Default true. */
  enabled: boolean;
  /** Throttle 0 → 1, s. Default 0.25. */
  throttleRiseS: number;
  /** Throttle 1 → 0, s. Default 0.1. */
  throttleFallS: number;
  /** Brake 0 → 1, s. Default 0.15. */
  brakeRiseS: number;
  /** Brake 1 → 0, s. Default 0.08. */
  brakeFallS: number;
  /** Handbrake 0 → 1 and back, s. Default 0.05. */
  handbrakeS: number;
  /** Steering centre → full lock, s. Default 0.3. */
  steerRiseS: number;
  /** Steering full lock → centre, s (when the key is released or reversed). Default 0.15. */
  steerReturnS: number;
  /**
   * Speed vRef where the steering range starts to shrink (to 1/√2 at vRef, then ∝ 1/v²), m/s.
   * Default 6.6, `steerRefSpeedMps` of the default car; the App sets it for the car's params.
   */
  steerSpeedRefMps: number;
  /** Smallest steering range at any speed, fraction of full lock, (0, 1]. Default 0.02. */
  steerMinScale: number;
}

/** The default shaping. */
export function defaultShaping(): ShapingOptions {
  return {
    enabled: true,
    throttleRiseS: 0.25,
    throttleFallS: 0.1,
    brakeRiseS: 0.15,
    brakeFallS: 0.08,
    handbrakeS: 0.05,
    steerRiseS: 0.3,
    steerReturnS: 0.15,
    steerSpeedRefMps: 6.6,
    steerMinScale: 0.02,
  };
}

/** The shaper's input for one step: pedal requests after the drive assist, 0…1 and −1…1. */
export interface PedalRequest {
  throttle: number;
  brake: number;
  steer: number;
  handbrake: number;
  /** The pedals are analog (no ramp). */
  analogPedals: boolean;
  /** The steering is analog (no rate limit). */
  analogSteer: boolean;
}

/** What the shaper reads of the car: its forward speed, m/s (a CarState is one). */
export interface ShaperCar {
  readonly vLongMps: number;
}

/** Steering range at `speedMps` (m/s, either sign), fraction of full lock in [minScale, 1]. */
export function steerScale(o: Readonly<ShapingOptions>, speedMps: number): number {
  const u = speedMps / o.steerSpeedRefMps;
  const s = 1 / Math.sqrt(1 + u * u * u * u);
  return s > o.steerMinScale ? s : o.steerMinScale;
}

/**
 * The vRef of a car: the speed above which full lock would ask for more than `factor` × μ·g
 * of kinematic lateral acceleration, vRef = √(factor · μ · g · L / δ_max), m/s. With the
 * Corvette's L = 2.65 m, μ = 1 and δ_max = 0.6 rad this is 6.6 m/s. (Tried on the model: a
 * full key press from 10 to 45 m/s then holds 9–10 m/s² without spinning; a factor of 1.6
 * spins the car from 20 m/s on a lift-off.)
 */
export function steerRefSpeedMps(
  wheelbaseM: number,
  frictionCoefficient: number,
  maxSteerRad: number,
  factor = 1,
): number {
  return Math.sqrt((factor * frictionCoefficient * 9.81 * wheelbaseM) / maxSteerRad);
}

/**
 * Moves `x` towards `target`: by at most `rise` while moving away from zero, by at most `fall`
 * while moving towards it. A target across zero is approached through zero (first back to the
 * centre at the return rate), as a steering wheel is.
 */
export function rampTowards(x: number, target: number, rise: number, fall: number): number {
  if (x === target) return x;
  if (x === 0 || (x > 0 && target > x) || (x < 0 && target < x)) {
    return target > x ? Math.min(x + rise, target) : Math.max(x - rise, target);
  }
  const stop = (x > 0 && target < 0) || (x < 0 && target > 0) ? 0 : target;
  return x > stop ? Math.max(x - fall, stop) : Math.min(x + fall, stop);
}

// Indices into the shaper's state.
const THROTTLE = 0;
const BRAKE = 1;
const HANDBRAKE = 2;
const STEER = 3;

// Indices into a ramp's arguments (`rampAt`).
const TARGET = 0;
const RISE = 1;
const FALL = 2;

/**
 * `v[i] = rampTowards(v[i], target, rise, fall)`, written in place, with target, rise and fall
 * read from `r` (TARGET, RISE, FALL): neither a double argument nor a double returned, which
 * V8 boxes on the heap (16 B each) at a call it does not inline.
 */
function rampAt(v: Float64Array, i: number, r: Float64Array): void {
  const x = v[i]!;
  const target = r[TARGET]!;
  const rise = r[RISE]!;
  const fall = r[FALL]!;
  if (x === target) return;
  if (x === 0 || (x > 0 && target > x) || (x < 0 && target < x)) {
    v[i] = target > x ? Math.min(x + rise, target) : Math.max(x - rise, target);
    return;
  }
  const stop = (x > 0 && target < 0) || (x < 0 && target > 0) ? 0 : target;
  v[i] = x > stop ? Math.max(x - fall, stop) : Math.min(x + fall, stop);
}

/**
 * Shapes pedal requests into Controls, step by step. Allocates nothing per step: the state is
 * a Float64Array, and no double goes into or comes out of a call (a double passed to or
 * returned from a call that V8 does not inline is boxed on the heap, 16 bytes each): the
 * clamps are written out, the ramps read their arguments from a Float64Array and write their
 * result into the state.
 */
export class InputShaper {
  /** Options; change fields at any time (e.g. `options.enabled = false`). */
  readonly options: ShapingOptions;
  /** Shaped throttle, brake, handbrake, steer. */
  private readonly v = new Float64Array(4);
  /** The arguments of the next `rampAt`: target, rise, fall. */
  private readonly r = new Float64Array(3);
  /** The car `update` hands to `updateFor`. */
  private readonly car = { vLongMps: 0 };

  constructor(options: Partial<ShapingOptions> = {}) {
    this.options = { ...defaultShaping(), ...options };
  }

  /** Back to everything released (after a reset). */
  reset(): void {
    this.v.fill(0);
  }

  /**
   * Advances the shaper by `dtS` seconds towards `req` at forward speed `speedMps` and writes
   * the result into `out`.
   */
  update(req: Readonly<PedalRequest>, speedMps: number, dtS: number, out: Controls): void {
    this.car.vLongMps = speedMps;
    this.updateFor(req, this.car, dtS, out);
  }

  /**
   * `update` at the forward speed read from `car` (the car's state): no double passed to a
   * call, which V8 boxes (16 B) where it does not inline the call.
   */
  updateFor(
    req: Readonly<PedalRequest>,
    car: Readonly<ShaperCar>,
    dtS: number,
    out: Controls,
  ): void {
    const o = this.options;
    const v = this.v;
    const r = this.r;
    // The clamps to 0…1 and −1…1, written out (no call).
    const rt = req.throttle;
    const rb = req.brake;
    const rh = req.handbrake;
    const rs = req.steer;
    const t = rt > 0 ? (rt < 1 ? rt : 1) : 0;
    const b = rb > 0 ? (rb < 1 ? rb : 1) : 0;
    const h = rh > 0 ? (rh < 1 ? rh : 1) : 0;
    const s = rs > -1 ? (rs < 1 ? rs : 1) : -1;
    if (!o.enabled) {
      v[THROTTLE] = t;
      v[BRAKE] = b;
      v[HANDBRAKE] = h;
      v[STEER] = s;
    } else {
      if (req.analogPedals) {
        v[THROTTLE] = t;
        v[BRAKE] = b;
      } else {
        r[TARGET] = t;
        r[RISE] = dtS / o.throttleRiseS;
        r[FALL] = dtS / o.throttleFallS;
        rampAt(v, THROTTLE, r);
        r[TARGET] = b;
        r[RISE] = dtS / o.brakeRiseS;
        r[FALL] = dtS / o.brakeFallS;
        rampAt(v, BRAKE, r);
      }
      r[TARGET] = h;
      r[RISE] = r[FALL] = dtS / o.handbrakeS;
      rampAt(v, HANDBRAKE, r);
      // steerScale(o, car.vLongMps), inline.
      const u = car.vLongMps / o.steerSpeedRefMps;
      let scale = 1 / Math.sqrt(1 + u * u * u * u);
      if (scale < o.steerMinScale) scale = o.steerMinScale;
      if (req.analogSteer) v[STEER] = s * scale;
      else {
        r[TARGET] = s * scale;
        r[RISE] = dtS / o.steerRiseS;
        r[FALL] = dtS / o.steerReturnS;
        rampAt(v, STEER, r);
      }
    }
    out.throttle = v[THROTTLE]!;
    out.brake = v[BRAKE]!;
    out.handbrake = v[HANDBRAKE]!;
    out.steer = v[STEER]!;
  }
}
