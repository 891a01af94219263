/**
 * The whole input chain for one car, step by step:
 *
 *   keyboard + gamepad + touch buttons ─► DriverIntent ─► DriveAssist (pedal swap, auto-reverse)
 *                      ─► InputShaper (ramps, steering rate and range) ─► Controls
 *
 * The intent is sampled once per frame (`sample`); `stepControls` runs every physics step, so
 * the ramps advance with simulated time (and stand still while the simulation is paused).
 */
import type { Controls } from 'car-physics-engine';
import type { InputAction } from './bindings';
import { type AssistCar, DriveAssist, type DriveAssistOptions } from './drive-assist';
import type { GamepadInput } from './gamepad';
import { type DriverIntent, emptyIntent, mergeIntent } from './intent';
import type { KeyboardInput } from './keyboard';
import { InputShaper, type PedalRequest, type ShapingOptions } from './shaping';
import type { TouchInput } from './touch';

/** Merges the devices, assists and shapes. Allocates nothing per frame or step. */
export class DriverInput {
  /** The merged raw intent of the last sample. */
  readonly intent: DriverIntent = emptyIntent();
  readonly assist: DriveAssist;
  readonly shaper: InputShaper;
  private readonly request: PedalRequest = {
    throttle: 0,
    brake: 0,
    steer: 0,
    handbrake: 0,
    analogPedals: false,
    analogSteer: false,
  };

  /** The touch buttons' intent of the last sample (merged into `intent`). */
  private readonly touchIntent: DriverIntent = emptyIntent();

  constructor(
    private readonly keyboard: KeyboardInput | null,
    private readonly gamepad: GamepadInput | null,
    options: { shaping?: Partial<ShapingOptions>; assist?: Partial<DriveAssistOptions> } = {},
    private readonly touch: TouchInput | null = null,
  ) {
    this.assist = new DriveAssist(options.assist);
    this.shaper = new InputShaper(options.shaping);
  }

  /** Reads the devices (call once per frame); gamepad button presses go to `onAction`. */
  sample(onAction: (action: InputAction) => void): void {
    const it = this.intent;
    if (this.keyboard) this.keyboard.readIntent(it);
    else {
      it.accelerate = it.brake = it.steer = it.handbrake = 0;
      it.analogPedals = it.analogSteer = false;
    }
    if (this.touch) {
      this.touch.readIntent(this.touchIntent);
      mergeIntent(it, this.touchIntent);
    }
    if (this.gamepad) {
      this.gamepad.poll(onAction);
      mergeIntent(it, this.gamepad.current);
    }
  }

  /** Releases every device and the shaped controls' memory (reset, focus lost). */
  reset(): void {
    this.keyboard?.releaseAll();
    this.gamepad?.releaseAll();
    this.touch?.releaseAll();
    this.assist.reset();
    this.shaper.reset();
    const it = this.intent;
    it.accelerate = it.brake = it.steer = it.handbrake = 0;
  }

  /** The car `stepControls` hands to `stepControlsFor`. */
  private readonly car = { gear: 0, vLongMps: 0 };

  /**
   * One physics step of the chain: writes `out` for a car in `gear` at forward speed
   * `vLongMps` and returns the gear the assist selects (unchanged unless it changes direction).
   * The speed is a double argument, boxed (16 B) by a caller that reads it from the state
   * where V8 does not inline this call; `stepControlsFor` takes the state instead.
   */
  stepControls(gear: number, vLongMps: number, dtS: number, out: Controls): number {
    const c = this.car;
    c.gear = gear;
    c.vLongMps = vLongMps;
    return this.stepControlsFor(c, dtS, out);
  }

  /**
   * `stepControls` for the gear and forward speed of `car` (the car's state, read here by
   * name): allocates nothing, as no double goes into or comes out of a call.
   */
  stepControlsFor(car: Readonly<AssistCar>, dtS: number, out: Controls): number {
    const g = this.assist.updateFor(this.intent, car, dtS, this.request);
    this.shaper.updateFor(this.request, car, dtS, out);
    return g;
  }
}
