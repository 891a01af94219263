/**
 * A recorded drive is a scenario the CLI reproduces bit for bit: the controls of every step of a
 * random drive (pedals, steering, handbrake and gear requests, as the App gives them) go into a
 * DriveRecording; the scenario it writes, through JSON and the scenario parser, run by the
 * runner, ends in exactly the state the drive ended in.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  NO_GEAR_REQUEST,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { DriveRecording } from '../../src/sim/drive-recording';
import { runScenario } from '../../packages/car-physics-engine/src/sim/runner';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';
import { stateNumbers } from '../physics/helpers';

const tenth = (min: number, max: number) =>
  fc.integer({ min: min * 10, max: max * 10 }).map((v) => v / 10);
const phase = fc.record({
  n: fc.integer({ min: 1, max: 400 }),
  throttle: tenth(0, 1),
  brake: fc.oneof(fc.constant(0), tenth(0, 1)),
  steer: tenth(-1, 1),
  handbrake: fc.constantFrom(0, 0, 1),
  gear: fc.option(fc.integer({ min: -1, max: 6 }), { freq: 3 }),
});

describe('a drive recording', () => {
  it('reproduces the drive bit for bit through JSON and the runner', () => {
    fc.assert(
      fc.property(
        fc.array(phase, { minLength: 1, maxLength: 8 }),
        fc.constantFrom('corvette', 'hatchback', 'rally-gravel'),
        (phases, preset) => {
          const params = presetParams(preset);
          const cfg = compileConfig(params);
          const initial = { speedMps: 0, gear: 1, xM: 4, yM: -3.5, headingRad: 0.3 };
          const s = createState(cfg, initial);
          const c = neutralControls();
          const rec = new DriveRecording();
          rec.start(preset, {}, initial, 0.001);
          for (const ph of phases) {
            for (let i = 0; i < ph.n; i++) {
              c.throttle = ph.throttle;
              c.brake = ph.brake;
              c.steer = ph.steer;
              c.handbrake = ph.handbrake;
              // A gear selected on the phase's first step only, as a key press would (the App
              // clamps it to the gearbox).
              c.gearRequest =
                i === 0 && ph.gear !== null ? Math.min(ph.gear, cfg.gearCount) : NO_GEAR_REQUEST;
              const dt = rec.nextStepS;
              rec.record(c);
              step(s, c, cfg, dt);
            }
          }
          const file = JSON.parse(JSON.stringify(rec.scenario())) as unknown;
          const run = runScenario(parseScenario(file), 1, () => {});
          // The runner keeps time as k·dt exactly, the step adds dt: only the clock may differ.
          expect(run.state.timeS).toBeCloseTo(s.timeS, 9);
          run.state.timeS = s.timeS;
          expect(stateNumbers(run.state)).toEqual(stateNumbers(s));
        },
      ),
      { numRuns: 30, seed: 11 },
    );
  });

  it('keeps only changes: a steady drive is one event', () => {
    const rec = new DriveRecording();
    rec.start('corvette', {}, { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 }, 0.001);
    const c = { ...neutralControls(), throttle: 1 };
    for (let i = 0; i < 1000; i++) rec.record(c);
    expect(rec.eventCount).toBe(1);
    expect(rec.scenario().duration).toBeCloseTo(1, 12);
  });
});

describe('a recording started from a moving car', () => {
  it('carries the whole state (initial.snapshot), so that its file replays exactly', async () => {
    const { writeSnapshot } =
      await import('../../packages/car-physics-engine/src/physics/snapshot');
    const params = presetParams('corvette');
    const cfg = compileConfig(params);
    const s = createState(cfg, { speedMps: 15, gear: 2 });
    const c = neutralControls();
    // A drift first: the wheels spin and the car yaws when the new recording starts.
    for (let i = 0; i < 1500; i++) {
      c.throttle = 1;
      c.steer = 0.7;
      c.handbrake = i < 400 ? 1 : 0;
      step(s, c, cfg, 0.001);
    }
    expect(Math.abs(s.yawRateRadps)).toBeGreaterThan(0.1);
    const rec = new DriveRecording();
    rec.start(
      'corvette',
      {},
      { speedMps: s.vLongMps, gear: s.gear, xM: s.xM, yM: s.yM, headingRad: s.headingRad },
      0.001,
      writeSnapshot(s),
    );
    for (let i = 0; i < 900; i++) {
      c.throttle = 0.4;
      c.steer = -0.2;
      c.handbrake = 0;
      const dt = rec.nextStepS;
      rec.record(c);
      step(s, c, cfg, dt);
    }
    const file = JSON.parse(JSON.stringify(rec.scenario()));
    expect(file.initial.snapshot).toHaveLength(writeSnapshot(s).length);
    const run = runScenario(parseScenario(file), 1, () => {});
    // Every number of the state but the clock (the run keeps its own from 0; snapshot index 1).
    const a = Array.from(writeSnapshot(run.state));
    const b = Array.from(writeSnapshot(s));
    expect(a.slice(2)).toEqual(b.slice(2));
    expect(a[1]).toBeCloseTo(0.9, 12);
  });
});
