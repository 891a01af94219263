/**
 * What happened in a car's last step, as flags a game polls (the engine's `car.events`): set
 * after each step by comparing the car with how it was before, with no callbacks and no
 * allocation. Per-wheel events are bit masks: bit k for wheel k (FL 1, FR 2, RL 4, RR 8).
 */
import type { CarState } from '../physics/state';

/**
 * A wheel counts as locked when it does not turn (ω = 0: the step sets a braked wheel it holds to
 * exactly 0) while its car moves faster than this, m/s.
 */
export const LOCK_SPEED_MPS = 0.5;

/** The flags of the last step. */
export interface CarEvents {
  /** The gear changed (the automatic or a request). */
  gearChanged: boolean;
  /**
   * Wheels that locked in this step, a bit mask (bit k for wheel k, 0…15): ω = 0 now and not
   * before, while the car moves faster than LOCK_SPEED_MPS.
   */
  wheelLocked: number;
  /**
   * Wheels that turned again after being locked, in this step, a bit mask (0…15); a car slowing
   * below LOCK_SPEED_MPS with a wheel locked releases it too.
   */
  wheelReleased: number;
  /**
   * Wheels whose tyre began to slide in this step, a bit mask (0…15): state.gripDemand past 1
   * now and not before.
   */
  slideStarted: number;
  /**
   * Wheels whose tyre stopped sliding in this step, a bit mask (0…15): state.gripDemand 1 or
   * less now, past 1 before.
   */
  slideEnded: number;
  /** ABS began to act in this step: state.absActive > 0 now, 0 in the step before. */
  absStarted: boolean;
  /** Traction control began to act in this step: state.tcsActive > 0 now, 0 before. */
  tcsStarted: boolean;
  /** Stability control began to act in this step: state.escActive > 0 now, 0 before. */
  escStarted: boolean;
}

/** Fresh flags, all clear. */
export function createEvents(): CarEvents {
  return {
    gearChanged: false,
    wheelLocked: 0,
    wheelReleased: 0,
    slideStarted: 0,
    slideEnded: 0,
    absStarted: false,
    tcsStarted: false,
    escStarted: false,
  };
}

/** What the tracker remembers of the state before a step. */
export class EventTracker {
  private gear = 0;
  private locked = 0;
  private sliding = 0;
  private abs = 0;
  private tcs = 0;
  private esc = 0;

  constructor(s: Readonly<CarState>) {
    this.reset(s);
  }

  /** Takes `s` as the state before the next step (after a restore or a reset: no events). */
  reset(s: Readonly<CarState>): void {
    this.gear = s.gear;
    this.locked = lockedMask(s);
    this.sliding = slidingMask(s);
    this.abs = s.absActive;
    this.tcs = s.tcsActive;
    this.esc = s.escActive;
  }

  /** Sets `e` for the step that led to `s`, and remembers `s`. */
  update(s: Readonly<CarState>, e: CarEvents): void {
    const locked = lockedMask(s);
    const sliding = slidingMask(s);
    e.gearChanged = s.gear !== this.gear;
    e.wheelLocked = locked & ~this.locked;
    e.wheelReleased = this.locked & ~locked;
    e.slideStarted = sliding & ~this.sliding;
    e.slideEnded = this.sliding & ~sliding;
    e.absStarted = s.absActive > 0 && this.abs === 0;
    e.tcsStarted = s.tcsActive > 0 && this.tcs === 0;
    e.escStarted = s.escActive > 0 && this.esc === 0;
    this.gear = s.gear;
    this.locked = locked;
    this.sliding = sliding;
    this.abs = s.absActive;
    this.tcs = s.tcsActive;
    this.esc = s.escActive;
  }
}

function lockedMask(s: Readonly<CarState>): number {
  const moving = s.vLongMps * s.vLongMps + s.vLatMps * s.vLatMps > LOCK_SPEED_MPS * LOCK_SPEED_MPS;
  if (!moving) return 0;
  let m = 0;
  for (let k = 0; k < 4; k++) if (s.wheelOmegaRadps[k] === 0) m |= 1 << k;
  return m;
}

function slidingMask(s: Readonly<CarState>): number {
  let m = 0;
  for (let k = 0; k < 4; k++) if (s.gripDemand[k]! > 1) m |= 1 << k;
  return m;
}
