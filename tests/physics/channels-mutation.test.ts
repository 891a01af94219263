/**
 * packages/car-physics-engine/src/physics/channels.ts (issue 26, mutation testing; see
 * docs/tests.md#mutation-testing): the channels' names and units are a public
 * contract (the CLI's CSV columns), written out here by hand in column order; writeSample is
 * checked column by column on a hand-built state with a distinct number in every field (the
 * speed √(v_long² + v_lat²) and the axle loads FL + FR, RL + RR worked out), at an offset. The list is made while the module
 * loads, so the tests load it afresh (Stryker switches a mutant on only after the test files
 * have loaded under --testFiles, stryker-js #6144).
 */
import { describe, expect, it, vi } from 'vitest';
// A static import too: Stryker's Vitest runner runs only the test files that import the mutated
// file (vitest's related files), which a dynamic import alone does not show.
import { CHANNELS as LOADED } from '../../packages/car-physics-engine/src/physics/channels';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { EXPECTED_CHANNELS as EXPECTED } from './expected-channels';

type Channels = typeof import('../../packages/car-physics-engine/src/physics/channels');

async function load(): Promise<{ c: Channels }> {
  vi.resetModules();
  return {
    c: (await import('../../packages/car-physics-engine/src/physics/channels')) as Channels,
  };
}

const arr = (base: number): Float64Array =>
  new Float64Array([base + 0.1, base + 0.2, base + 0.3, base + 0.4]);

/** A state with a distinct number in every field writeSample reads. */
function handState(): CarState {
  return {
    timeS: 1.5,
    xM: 2.5,
    yM: 3.5,
    headingRad: 4.5,
    vLongMps: 3,
    vLatMps: -4,
    yawRateRadps: 6.5,
    accelLongMps2: 7.5,
    accelLatMps2: 8.5,
    steerAngleRad: 9.5,
    throttle: 0.11,
    brake: 0.12,
    handbrake: 0.13,
    gear: 3,
    engineRpm: 4321,
    wheelLoadN: new Float64Array([1000, 2000, 4000, 8000]),
    slipRatio: arr(20),
    slipAngleFrontRad: 21.5,
    slipAngleRearRad: 22.5,
    wheelOmegaRadps: arr(30),
    tyreForceLongN: arr(40),
    tyreForceLatN: arr(50),
    gripDemand: arr(60),
    driveForceN: 70.5,
    dragForceN: 71.5,
    rollingForceN: 72.5,
    brakeTorqueNm: arr(80),
    driveTorqueNm: arr(90),
    absActive: 0.21,
    tcsActive: 0.22,
    escActive: 0.23,
    clutchSlipRpm: 123.5,
  } as unknown as CarState;
}

/** The row of handState by hand, in EXPECTED's order. */
function handRow(): number[] {
  const a = (b: number) => [b + 0.1, b + 0.2, b + 0.3, b + 0.4];
  return [
    1.5,
    2.5,
    3.5,
    4.5,
    3,
    -4,
    5,
    6.5,
    7.5,
    8.5,
    9.5,
    0.11,
    0.12,
    0.13,
    3,
    4321,
    1000,
    2000,
    4000,
    8000,
    3000,
    12000,
    ...a(20),
    21.5,
    22.5,
    ...a(30),
    ...a(40),
    ...a(50),
    ...a(60),
    70.5,
    71.5,
    72.5,
    ...a(80),
    ...a(90),
    0.21,
    0.22,
    0.23,
    123.5,
  ].map((v) => new Float64Array([v])[0]!);
}

describe('CHANNELS', () => {
  it('the names and units in column order, 59 of them', async () => {
    const { c } = await load();
    expect(c.CHANNELS.map((s) => [s.name, s.unit])).toEqual(EXPECTED);
    expect(c.CHANNEL_COUNT).toBe(59);
    expect(LOADED.map((s) => [s.name, s.unit])).toEqual(EXPECTED);
  });

  it('channelIndex finds a column by name, −1 for none', async () => {
    const { c } = await load();
    expect(c.channelIndex('t')).toBe(0);
    expect(c.channelIndex('speed')).toBe(6);
    expect(c.channelIndex('loadRR')).toBe(19);
    expect(c.channelIndex('clutchSlipRpm')).toBe(58);
    expect(c.channelIndex('nope')).toBe(-1);
  });
});

describe('writeSample', () => {
  it('writes every column of a hand-built state', async () => {
    const { c } = await load();
    const out = new Float64Array(59).fill(-1);
    c.writeSample(handState(), out, 0);
    expect([...out]).toEqual(handRow());
  });

  it('from an offset, touching nothing before or after the row', async () => {
    const { c } = await load();
    const out = new Float64Array(3 + 59 + 2).fill(-1);
    c.writeSample(handState(), out, 3);
    expect([...out.subarray(0, 3)]).toEqual([-1, -1, -1]);
    expect([...out.subarray(3, 62)]).toEqual(handRow());
    expect([...out.subarray(62)]).toEqual([-1, -1]);
  });
});
