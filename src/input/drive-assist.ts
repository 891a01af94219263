/**
 * The arcade reverse of driving games, in the input layer: brake to a stop and keep holding
 * the brake, and the car selects reverse; in reverse the pedals swap ("go" brakes, "stop"
 * drives backwards) until the car stops and "go" is held, which selects first gear again.
 *
 * The physics has no such rule: it only sees a gear and two pedals. Switched off, the pedals
 * are never swapped and only a shift (Q / E) selects reverse.
 */
import type { DriverIntent } from './intent';
import type { PedalRequest } from './shaping';

/** Options of the drive assist. */
export interface DriveAssistOptions {
  /** Auto-reverse on. Default true. */
  autoReverse: boolean;
  /** Below this forward speed the car counts as stopped, m/s. Default 0.3. */
  stopSpeedMps: number;
  /** How long the pedal must be held at a stop before the direction changes, s. Default 0.25. */
  holdS: number;
  /** A pedal counts as held above this, 0…1. Default 0.5. */
  pressed: number;
}

/** The default drive assist: auto-reverse on, 0.3 m/s counts as stopped, 0.25 s hold. */
export function defaultDriveAssist(): DriveAssistOptions {
  return { autoReverse: true, stopSpeedMps: 0.3, holdS: 0.25, pressed: 0.5 };
}

/** What the assist reads of the car: its gear and forward speed (a CarState is one). */
export interface AssistCar {
  /** Selected gear, −1 reverse. */
  readonly gear: number;
  /** Forward speed, m/s. */
  readonly vLongMps: number;
}

/** Maps the intent to pedals for the selected gear and asks for a gear change when due. */
export class DriveAssist {
  readonly options: DriveAssistOptions;
  private heldS = 0;
  /** The car `update` hands to `updateFor`. */
  private readonly car = { gear: 0, vLongMps: 0 };

  constructor(options: Partial<DriveAssistOptions> = {}) {
    this.options = { ...defaultDriveAssist(), ...options };
  }

  reset(): void {
    this.heldS = 0;
  }

  /**
   * Writes the pedal request for `intent` in `gear` (−1 reverse) at forward speed `vLongMps`
   * into `out` and returns the gear to select now: −1 or 1 when the direction changes, else
   * `gear` unchanged. `dtS` is the time since the last call, s.
   */
  update(
    intent: Readonly<DriverIntent>,
    gear: number,
    vLongMps: number,
    dtS: number,
    out: PedalRequest,
  ): number {
    const c = this.car;
    c.gear = gear;
    c.vLongMps = vLongMps;
    return this.updateFor(intent, c, dtS, out);
  }

  /**
   * `update` for the car's gear and speed read from `car` (the car's state): no double passed
   * to a call, which V8 boxes (16 B) where it does not inline the call.
   */
  updateFor(
    intent: Readonly<DriverIntent>,
    car: Readonly<AssistCar>,
    dtS: number,
    out: PedalRequest,
  ): number {
    const o = this.options;
    const gear = car.gear;
    const reverse = o.autoReverse && gear < 0;
    out.throttle = reverse ? intent.brake : intent.accelerate;
    out.brake = reverse ? intent.accelerate : intent.brake;
    out.steer = intent.steer;
    out.handbrake = intent.handbrake;
    out.analogPedals = intent.analogPedals;
    out.analogSteer = intent.analogSteer;
    if (!o.autoReverse) {
      this.heldS = 0;
      return gear;
    }
    const stopped = Math.abs(car.vLongMps) < o.stopSpeedMps;
    const go = intent.accelerate > o.pressed;
    const stop = intent.brake > o.pressed;
    const wantReverse = gear >= 0 && stopped && stop && !go;
    const wantForward = gear < 0 && stopped && go && !stop;
    if (!wantReverse && !wantForward) {
      this.heldS = 0;
      return gear;
    }
    this.heldS += dtS;
    if (this.heldS < o.holdS) return gear;
    this.heldS = 0;
    return wantReverse ? -1 : 1;
  }
}
