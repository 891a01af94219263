/**
 * Telemetry channels: the names and units shared by the CLI's CSV/JSON and the page's graphs.
 * Names are a public contract (scenario users read these columns). What each one means, in
 * words, is in ./channel-text.ts (kept apart so that a program stepping a car does not carry
 * the text).
 */
import { FL, FR, RL, RR } from './config';
import type { CarState } from './state';

/** A channel: its name (a column of the CLI's CSV) and its unit ('' for a pure number). */
export interface ChannelSpec {
  /** The channel's name, a column of the CLI's CSV: `t`, `vLong`, `slipRatioFL`, … */
  readonly name: string;
  /** Its unit, SI ("s", "m/s", "N", "rad/s", …) or "rpm"; '' for a pure number. */
  readonly unit: string;
}

const ch = (name: string, unit: string): ChannelSpec => ({ name, unit });

const perWheel = (prefix: string, unit: string): ChannelSpec[] =>
  (['FL', 'FR', 'RL', 'RR'] as const).map((w) => ch(`${prefix}${w}`, unit));

/** Every channel, in column order. `writeSample` writes them in exactly this order. */
export const CHANNELS: readonly ChannelSpec[] = [
  ch('t', 's'),
  ch('x', 'm'),
  ch('y', 'm'),
  ch('heading', 'rad'),
  ch('vLong', 'm/s'),
  ch('vLat', 'm/s'),
  ch('speed', 'm/s'),
  ch('yawRate', 'rad/s'),
  ch('accelLong', 'm/s²'),
  ch('accelLat', 'm/s²'),
  ch('steerAngle', 'rad'),
  ch('throttle', ''),
  ch('brake', ''),
  ch('handbrake', ''),
  ch('gear', ''),
  ch('engineRpm', 'rpm'),
  ...perWheel('load', 'N'),
  ch('loadFront', 'N'),
  ch('loadRear', 'N'),
  ...perWheel('slipRatio', ''),
  ch('slipAngleFront', 'rad'),
  ch('slipAngleRear', 'rad'),
  ...perWheel('wheelOmega', 'rad/s'),
  ...perWheel('forceLong', 'N'),
  ...perWheel('forceLat', 'N'),
  ...perWheel('grip', ''),
  ch('driveForce', 'N'),
  ch('dragForce', 'N'),
  ch('rollingForce', 'N'),
  ...perWheel('brakeTorque', 'N·m'),
  ...perWheel('driveTorque', 'N·m'),
  ch('absActive', ''),
  ch('tcsActive', ''),
  ch('escActive', ''),
  ch('clutchSlipRpm', 'rpm'),
];

/** Number of channels (the width of one sample). */
export const CHANNEL_COUNT = CHANNELS.length;

/** Column index of a channel by name, or −1. */
export function channelIndex(name: string): number {
  return CHANNELS.findIndex((c) => c.name === name);
}

/** Writes one sample of every channel of `s` into `out` from `offset`. Allocates nothing. */
export function writeSample(s: CarState, out: Float64Array, offset: number): void {
  let i = offset;
  const ld = s.wheelLoadN;
  out[i++] = s.timeS;
  out[i++] = s.xM;
  out[i++] = s.yM;
  out[i++] = s.headingRad;
  out[i++] = s.vLongMps;
  out[i++] = s.vLatMps;
  out[i++] = Math.sqrt(s.vLongMps * s.vLongMps + s.vLatMps * s.vLatMps);
  out[i++] = s.yawRateRadps;
  out[i++] = s.accelLongMps2;
  out[i++] = s.accelLatMps2;
  out[i++] = s.steerAngleRad;
  out[i++] = s.throttle;
  out[i++] = s.brake;
  out[i++] = s.handbrake;
  out[i++] = s.gear;
  out[i++] = s.engineRpm;
  for (let k = 0; k < 4; k++) out[i++] = ld[k]!;
  out[i++] = ld[FL]! + ld[FR]!;
  out[i++] = ld[RL]! + ld[RR]!;
  for (let k = 0; k < 4; k++) out[i++] = s.slipRatio[k]!;
  out[i++] = s.slipAngleFrontRad;
  out[i++] = s.slipAngleRearRad;
  for (let k = 0; k < 4; k++) out[i++] = s.wheelOmegaRadps[k]!;
  for (let k = 0; k < 4; k++) out[i++] = s.tyreForceLongN[k]!;
  for (let k = 0; k < 4; k++) out[i++] = s.tyreForceLatN[k]!;
  for (let k = 0; k < 4; k++) out[i++] = s.gripDemand[k]!;
  out[i++] = s.driveForceN;
  out[i++] = s.dragForceN;
  out[i++] = s.rollingForceN;
  for (let k = 0; k < 4; k++) out[i++] = s.brakeTorqueNm[k]!;
  for (let k = 0; k < 4; k++) out[i++] = s.driveTorqueNm[k]!;
  out[i++] = s.absActive;
  out[i++] = s.tcsActive;
  out[i++] = s.escActive;
  out[i] = s.clutchSlipRpm;
}
