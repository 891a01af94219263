/**
 * The step lengths the App and the replay hand to the physics (src/sim/replay.ts StepLengths)
 * are the recording's own, bit for bit: a live recording, a loaded file whose duration ends
 * between two steps, a cut, a new start with another step; and past the lengths it keeps.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { neutralControls } from '../../packages/car-physics-engine/src/physics/state';
import { DriveRecording } from '../../src/sim/drive-recording';
import { StepLengths } from '../../src/sim/replay';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';

const START = { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 };

/** Steps k of `lengths` and of `rec` are the same numbers (Object.is: −0 and NaN too). */
function expectSame(lengths: StepLengths, rec: DriveRecording, ks: Iterable<number>): void {
  for (const k of ks) {
    const got = lengths.at(k);
    if (!Object.is(got, rec.stepS(k))) expect({ k, got }).toEqual({ k, got: rec.stepS(k) });
  }
}

const range = (from: number, n: number): number[] => Array.from({ length: n }, (_, i) => from + i);

describe('StepLengths', () => {
  it('gives a live recording its own step lengths as it grows', () => {
    const rec = new DriveRecording();
    rec.start('corvette', {}, START, 0.001);
    const lengths = new StepLengths(rec);
    const c = neutralControls();
    for (let k = 0; k < 5000; k++) {
      // As the App: the length of the next step, then its controls recorded.
      expect(Object.is(lengths.at(rec.stepCount), rec.nextStepS)).toBe(true);
      c.throttle = (k % 7) / 7;
      rec.record(c);
    }
    // An hour and a day in: the lengths of later binades.
    expectSame(lengths, rec, [...range(3_599_000, 2000), ...range(86_399_000, 2000)]);
  });

  it('follows a new start, another step and a cut (the epoch)', () => {
    const rec = new DriveRecording();
    const lengths = new StepLengths(rec);
    for (const dt of [0.001, 1 / 240, 0.0005, 0.002]) {
      rec.start('hatchback', {}, START, dt);
      expectSame(lengths, rec, [...range(0, 500), ...range(1_000_000, 500)]);
      for (let k = 0; k < 300; k++) rec.record(neutralControls());
      rec.truncate(120);
      expectSame(lengths, rec, range(0, 500));
    }
  });

  it("gives a loaded file's odd last step, and its steps after a cut", () => {
    const rec = new DriveRecording();
    const lengths = new StepLengths(rec);
    const file = { preset: 'corvette', params: {} };
    rec.load(parseScenario({ duration: 1.0004, dt: 0.001, controls: [] }), file);
    expect(rec.stepS(rec.lengthSteps - 1)).not.toBe(rec.stepS(0));
    expectSame(lengths, rec, range(0, rec.lengthSteps + 3));
    rec.truncate(500);
    expectSame(lengths, rec, range(0, 1200));
    rec.load(parseScenario({ duration: 2, dt: 0.004, controls: [] }), file);
    expectSame(lengths, rec, range(0, rec.lengthSteps + 3));
  });

  it('stays exact past the lengths it keeps (random steps and indices)', () => {
    const rec = new DriveRecording();
    const lengths = new StepLengths(rec);
    fc.assert(
      fc.property(
        fc.double({ min: 1e-5, max: 0.05, noNaN: true }),
        fc.array(fc.integer({ min: 0, max: 2 ** 40 }), { minLength: 50, maxLength: 200 }),
        (dt, ks) => {
          rec.start('corvette', {}, START, dt);
          for (const k of ks) if (!Object.is(lengths.at(k), rec.stepS(k))) return false;
          return true;
        },
      ),
      { numRuns: 200 },
    );
  });
});
