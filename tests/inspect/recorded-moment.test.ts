/**
 * A moment of a recorded drive (src/inspect/recorded-moment.ts) is the moment of the drive as it
 * was driven: re-simulated from the keyframes, step n's numbers equal those of inspecting the
 * live car just before its step n, and the step nearest a time is found on the recording's clock.
 */
import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  type CarState,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { DriveRecording } from '../../src/sim/drive-recording';
import { Keyframes } from '../../src/sim/keyframes';
import { inspectStep } from '../../src/inspect/moment';
import { recordedMoment, stepAtTime } from '../../src/inspect/recorded-moment';
import type { InspectMoment } from '../../src/inspect/types';

const numbers = (m: InspectMoment): number[] =>
  m.stages.flatMap((s) =>
    s.formulas.flatMap((f) => [f.result.value, ...f.terms.map((t) => t.value)]),
  );

describe('a recorded moment', () => {
  it('re-simulated from the keyframes, equals the live car’s moment at that step', () => {
    const cfg = compileConfig(presetParams('corvette'));
    const initial = { speedMps: 3, gear: 1, xM: 0, yM: 0, headingRad: 0 };
    const s = createState(cfg, initial);
    const rec = new DriveRecording();
    rec.start('corvette', {}, initial, 0.001);
    const keys = new Keyframes(250);
    keys.offer(0, s);
    const c = neutralControls();
    const live = new Map<number, InspectMoment>();
    const wanted = new Set([1, 249, 250, 251, 777, 1200]);
    for (let k = 0; k < 1200; k++) {
      c.throttle = k < 600 ? 1 : 0.2;
      c.brake = k > 900 ? 0.6 : 0;
      c.steer = Math.sin(k / 150) * 0.5;
      if (wanted.has(k + 1)) live.set(k + 1, inspectStep(cfg, s, c, rec.nextStepS));
      const dt = rec.nextStepS;
      rec.record(c);
      step(s, c, cfg, dt);
      keys.offer(rec.stepCount, s);
    }
    const scratch: CarState = createState(cfg);
    for (const [n, m] of live) {
      const r = recordedMoment({ cfg, recording: rec, keyframes: keys, scratch }, n)!;
      expect(r.timeS, `step ${n}`).toBe(m.timeS);
      expect(numbers(r), `step ${n}`).toEqual(numbers(m));
    }
    expect(recordedMoment({ cfg, recording: rec, keyframes: keys, scratch }, 0)).toBeNull();
    expect(recordedMoment({ cfg, recording: rec, keyframes: keys, scratch }, 1201)).toBeNull();
    // The step ending nearest a time.
    expect(stepAtTime(rec, 0.5)).toBe(500);
    expect(stepAtTime(rec, 0.5004)).toBe(500);
    expect(stepAtTime(rec, 0.5006)).toBe(501);
    expect(stepAtTime(rec, -3)).toBe(1);
    expect(stepAtTime(rec, 99)).toBe(1200);
  });
});
