/**
 * What the HUD shows (its input, filled by the frame view), apart from the HUD that draws it, so
 * that the HUD's parts (hud-chips.ts, hud-aids.ts) can read it without importing the HUD.
 */
import type { ModelParams } from 'car-physics-engine/schema';
import type { CameraMode } from './camera';
import type { HudAidsInfo } from './hud-aids';

/** Speed units of the HUD. */
export type SpeedUnit = 'kmh' | 'mph';

/** What the HUD shows. */
export interface HudInfo {
  /** Speed |v|, m/s. */
  speedMps: number;
  /** Forward speed (negative when reversing), m/s. */
  vLongMps: number;
  units: SpeedUnit;
  engineRpm: number;
  redlineRpm: number;
  /** −1 reverse, 0 neutral, 1…n. */
  gear: number;
  autoShift: boolean;
  /** Applied pedals, 0…1. */
  throttle: number;
  brake: number;
  handbrake: number;
  model: Readonly<ModelParams>;
  shaping: boolean;
  camera: CameraMode;
  sound: boolean;
  gamepad: string;
  paused: boolean;
  /** Zoom, CSS pixels per metre (for the scale bar). */
  pxPerM: number;
  /** The touch controls are on screen (the HUD keeps clear of them). */
  touch: boolean;
  /** The drivetrain chips (aids and differential); none when absent. */
  aids?: HudAidsInfo;
}
