/**
 * Every telemetry channel and its unit, in column order, written out by hand: the CSV's columns
 * are a public contract (users' scripts read them by name), so the mutation tests of
 * channels.ts and channel-text.ts check the module's lists against this one.
 */
/** The wheels' suffixes, in the channels' order. */
export const W = ['FL', 'FR', 'RL', 'RR'];
const wheels = (p: string, unit: string): [string, string][] => W.map((w) => [p + w, unit]);

/** Every channel and its unit, in column order. */
export const EXPECTED_CHANNELS: [string, string][] = [
  ['t', 's'],
  ['x', 'm'],
  ['y', 'm'],
  ['heading', 'rad'],
  ['vLong', 'm/s'],
  ['vLat', 'm/s'],
  ['speed', 'm/s'],
  ['yawRate', 'rad/s'],
  ['accelLong', 'm/s²'],
  ['accelLat', 'm/s²'],
  ['steerAngle', 'rad'],
  ['throttle', ''],
  ['brake', ''],
  ['handbrake', ''],
  ['gear', ''],
  ['engineRpm', 'rpm'],
  ...wheels('load', 'N'),
  ['loadFront', 'N'],
  ['loadRear', 'N'],
  ...wheels('slipRatio', ''),
  ['slipAngleFront', 'rad'],
  ['slipAngleRear', 'rad'],
  ...wheels('wheelOmega', 'rad/s'),
  ...wheels('forceLong', 'N'),
  ...wheels('forceLat', 'N'),
  ...wheels('grip', ''),
  ['driveForce', 'N'],
  ['dragForce', 'N'],
  ['rollingForce', 'N'],
  ...wheels('brakeTorque', 'N·m'),
  ...wheels('driveTorque', 'N·m'),
  ['absActive', ''],
  ['tcsActive', ''],
  ['escActive', ''],
  ['clutchSlipRpm', 'rpm'],
];
