/**
 * packages/car-physics-engine/src/physics/channel-text.ts (issue 26, mutation testing; see
 * docs/tests.md#mutation-testing): every channel's description, written out here by hand in
 * column order with the channels' names and units (a public contract: the CLI's
 * --list-channels, the JSON output's header), and the lookup by name. The texts are made while
 * the module loads, so the tests load it afresh (Stryker switches a mutant on only after the
 * test files have loaded under --testFiles, stryker-js #6144).
 */
import { describe, expect, it, vi } from 'vitest';
// A static import too: Stryker's Vitest runner runs only the test files that import the mutated
// file (vitest's related files), which a dynamic import alone does not show.
import { CHANNEL_DESCRIPTIONS as LOADED } from '../../packages/car-physics-engine/src/physics/channel-text';
import { EXPECTED_CHANNELS as EXPECTED, W } from './expected-channels';

type Text = typeof import('../../packages/car-physics-engine/src/physics/channel-text');

async function load(): Promise<{ t: Text }> {
  vi.resetModules();
  return {
    t: (await import('../../packages/car-physics-engine/src/physics/channel-text')) as Text,
  };
}

/** Every channel's description, in column order (the CLI's --list-channels). */
const DESCRIPTIONS: string[] = [
  'simulated time',
  'position east',
  'position north',
  'heading, counter-clockwise from east (not wrapped)',
  'forward velocity (body frame)',
  'leftward velocity (body frame)',
  'speed |v|',
  'yaw rate, counter-clockwise positive',
  'forward acceleration of the CG, dvLong/dt − vLat·r',
  'leftward acceleration of the CG, dvLat/dt + vLong·r',
  'front wheel angle δ, + left',
  'throttle as applied, 0…1',
  'brake as applied, 0…1',
  'handbrake as applied, 0…1',
  'gear: −1 reverse, 0 neutral, 1…n',
  'engine speed',
  ...W.map((w) => `vertical load, ${w}`),
  'front axle load',
  'rear axle load',
  ...W.map((w) => `slip ratio (ω·r − v)/max(|v|, floor), ${w}`),
  'front axle slip angle',
  'rear axle slip angle',
  ...W.map((w) => `wheel spin, ${w}`),
  ...W.map((w) => `tyre force along the wheel, ${w}`),
  ...W.map((w) => `tyre force across the wheel, + left, ${w}`),
  ...W.map((w) => `tyre demand as a fraction of μ·W (> 1: sliding), ${w}`),
  'total drive force at the contact patches before the grip limit',
  'aerodynamic drag along the body x axis',
  'rolling resistance along the body x axis',
  ...W.map((w) => `brake torque after the aids, ${w}`),
  ...W.map((w) => `drive torque after the aids and differentials, ${w}`),
  'how much ABS acts, 0…1',
  'how much traction control acts, 0…1',
  'how much stability control acts, 0…1',
  'engine rpm − gearbox input rpm (0 locked, in neutral, or without engine inertia)',
];

describe('channel-text', () => {
  it('one description for every channel, in column order', async () => {
    const { t } = await load();
    const d = t.describedChannels();
    expect(d.map((x) => [x.name, x.unit])).toEqual(EXPECTED);
    expect(d.map((x) => x.description)).toEqual(DESCRIPTIONS);
    expect(Object.keys(t.CHANNEL_DESCRIPTIONS)).toEqual(EXPECTED.map(([n]) => n));
    expect(Object.values(LOADED)).toEqual(DESCRIPTIONS);
  });

  it('channelDescription by name; an unknown name or an object key throws', async () => {
    const { t } = await load();
    expect(t.channelDescription('speed')).toBe('speed |v|');
    expect(t.channelDescription('gripRL')).toBe(
      'tyre demand as a fraction of μ·W (> 1: sliding), RL',
    );
    expect(() => t.channelDescription('nope')).toThrow('no channel nope');
    expect(() => t.channelDescription('toString')).toThrow('no channel toString');
    expect(() => t.channelDescription('constructor')).toThrow('no channel constructor');
  });
});
