/**
 * Telemetry channels: the names, units and meanings shared by the CLI's CSV/JSON and the
 * page's graphs. Names are a public contract (scenario users read these columns).
 */
import { FL, FR, RL, RR } from './config';
import type { CarState } from './state';

export interface ChannelSpec {
  readonly name: string;
  readonly unit: string;
  readonly description: string;
}

const ch = (name: string, unit: string, description: string): ChannelSpec => ({
  name,
  unit,
  description,
});

const perWheel = (prefix: string, unit: string, what: string): ChannelSpec[] =>
  (['FL', 'FR', 'RL', 'RR'] as const).map((w) => ch(`${prefix}${w}`, unit, `${what}, ${w}`));

/** Every channel, in column order. `writeSample` writes them in exactly this order. */
export const CHANNELS: readonly ChannelSpec[] = [
  ch('t', 's', 'simulated time'),
  ch('x', 'm', 'position east'),
  ch('y', 'm', 'position north'),
  ch('heading', 'rad', 'heading, counter-clockwise from east (not wrapped)'),
  ch('vLong', 'm/s', 'forward velocity (body frame)'),
  ch('vLat', 'm/s', 'leftward velocity (body frame)'),
  ch('speed', 'm/s', 'speed |v|'),
  ch('yawRate', 'rad/s', 'yaw rate, counter-clockwise positive'),
  ch('accelLong', 'm/s²', 'forward acceleration of the CG, dvLong/dt − vLat·r'),
  ch('accelLat', 'm/s²', 'leftward acceleration of the CG, dvLat/dt + vLong·r'),
  ch('steerAngle', 'rad', 'front wheel angle δ, + left'),
  ch('throttle', '', 'throttle as applied, 0…1'),
  ch('brake', '', 'brake as applied, 0…1'),
  ch('handbrake', '', 'handbrake as applied, 0…1'),
  ch('gear', '', 'gear: −1 reverse, 0 neutral, 1…n'),
  ch('engineRpm', 'rpm', 'engine speed'),
  ...perWheel('load', 'N', 'vertical load'),
  ch('loadFront', 'N', 'front axle load'),
  ch('loadRear', 'N', 'rear axle load'),
  ...perWheel('slipRatio', '', 'slip ratio (ω·r − v)/max(|v|, floor)'),
  ch('slipAngleFront', 'rad', 'front axle slip angle'),
  ch('slipAngleRear', 'rad', 'rear axle slip angle'),
  ...perWheel('wheelOmega', 'rad/s', 'wheel spin'),
  ...perWheel('forceLong', 'N', 'tyre force along the wheel'),
  ...perWheel('forceLat', 'N', 'tyre force across the wheel, + left'),
  ...perWheel('grip', '', 'tyre demand as a fraction of μ·W (> 1: sliding)'),
  ch('driveForce', 'N', 'total drive force at the contact patches before the grip limit'),
  ch('dragForce', 'N', 'aerodynamic drag along the body x axis'),
  ch('rollingForce', 'N', 'rolling resistance along the body x axis'),
  ...perWheel('brakeTorque', 'N·m', 'brake torque after the aids'),
  ...perWheel('driveTorque', 'N·m', 'drive torque after the aids and differentials'),
  ch('absActive', '', 'how much ABS acts, 0…1'),
  ch('tcsActive', '', 'how much traction control acts, 0…1'),
  ch('escActive', '', 'how much stability control acts, 0…1'),
  ch(
    'clutchSlipRpm',
    'rpm',
    'engine rpm − gearbox input rpm (0 locked, in neutral, or without engine inertia)',
  ),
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
