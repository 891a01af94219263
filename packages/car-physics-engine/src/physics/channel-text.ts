/**
 * What each telemetry channel is, in words (the CLI's `--list-channels`, the JSON output's header,
 * the page's chart legends). Kept apart from the channel list (./channels.ts) so that a program
 * that only steps a car does not carry the text: the package exports these from its `/schema`
 * subpath (../engine/schema.ts).
 */
import { CHANNELS } from './channels';

const WHEELS = ['FL', 'FR', 'RL', 'RR'] as const;

/** One description per wheel: `what, FL` … `what, RR`, under `prefix` + the wheel's name. */
const perWheel = (prefix: string, what: string): [string, string][] =>
  WHEELS.map((w) => [`${prefix}${w}`, `${what}, ${w}`]);

/** The description of every channel, by name (tests/package/text-split.test.ts: one per channel). */
export const CHANNEL_DESCRIPTIONS: { readonly [name: string]: string } = Object.fromEntries([
  ['t', 'simulated time'],
  ['x', 'position east'],
  ['y', 'position north'],
  ['heading', 'heading, counter-clockwise from east (not wrapped)'],
  ['vLong', 'forward velocity (body frame)'],
  ['vLat', 'leftward velocity (body frame)'],
  ['speed', 'speed |v|'],
  ['yawRate', 'yaw rate, counter-clockwise positive'],
  ['accelLong', 'forward acceleration of the CG, dvLong/dt − vLat·r'],
  ['accelLat', 'leftward acceleration of the CG, dvLat/dt + vLong·r'],
  ['steerAngle', 'front wheel angle δ, + left'],
  ['throttle', 'throttle as applied, 0…1'],
  ['brake', 'brake as applied, 0…1'],
  ['handbrake', 'handbrake as applied, 0…1'],
  ['gear', 'gear: −1 reverse, 0 neutral, 1…n'],
  ['engineRpm', 'engine speed'],
  ...perWheel('load', 'vertical load'),
  ['loadFront', 'front axle load'],
  ['loadRear', 'rear axle load'],
  ...perWheel('slipRatio', 'slip ratio (ω·r − v)/max(|v|, floor)'),
  ['slipAngleFront', 'front axle slip angle'],
  ['slipAngleRear', 'rear axle slip angle'],
  ...perWheel('wheelOmega', 'wheel spin'),
  ...perWheel('forceLong', 'tyre force along the wheel'),
  ...perWheel('forceLat', 'tyre force across the wheel, + left'),
  ...perWheel('grip', 'tyre demand as a fraction of μ·W (> 1: sliding)'),
  ['driveForce', 'total drive force at the contact patches before the grip limit'],
  ['dragForce', 'aerodynamic drag along the body x axis'],
  ['rollingForce', 'rolling resistance along the body x axis'],
  ...perWheel('brakeTorque', 'brake torque after the aids'),
  ...perWheel('driveTorque', 'drive torque after the aids and differentials'),
  ['absActive', 'how much ABS acts, 0…1'],
  ['tcsActive', 'how much traction control acts, 0…1'],
  ['escActive', 'how much stability control acts, 0…1'],
  [
    'clutchSlipRpm',
    'engine rpm − gearbox input rpm (0 locked, in neutral, or without engine inertia)',
  ],
]);

/** The description of channel `name`; throws for a name that is not a channel. */
export function channelDescription(name: string): string {
  const text = Object.hasOwn(CHANNEL_DESCRIPTIONS, name) ? CHANNEL_DESCRIPTIONS[name] : undefined;
  if (text === undefined) throw new Error(`no channel ${name}`);
  return text;
}

/** Every channel with its description, in column order (as the CLI lists them). */
export function describedChannels(): {
  /** The channel's name (ChannelSpec.name), e.g. `vLong`. */
  name: string;
  /** Its unit (ChannelSpec.unit); '' for a pure number. */
  unit: string;
  /** What it is, in words (CHANNEL_DESCRIPTIONS). */
  description: string;
}[] {
  return CHANNELS.map((c) => ({
    name: c.name,
    unit: c.unit,
    description: channelDescription(c.name),
  }));
}
