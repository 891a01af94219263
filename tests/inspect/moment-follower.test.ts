/**
 * Which moment the inspector shows (src/inspect/moment-follower.ts): the car's step without a
 * cursor; with one, the step ending nearest the cursor's time on the car's clock, which runs on
 * from before the recording when a setup change restarted it (0 before the recording); a
 * moment computed once per step, recording and setup; a cursor moving forward goes on from the
 * last moment's car, and every moment equals recordedMoment's, bit for bit.
 */
import { describe, expect, it } from 'vitest';
import {
  CHANNELS,
  channelIndex,
  writeSample,
} from '../../packages/car-physics-engine/src/physics/channels';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { MomentFollower } from '../../src/inspect/moment-follower';
import { recordedMoment } from '../../src/inspect/recorded-moment';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import type { InspectMoment } from '../../src/inspect/types';
import { recordedDrive } from './drive-fixture';

const resultOf = (m: InspectMoment, key: string): number => {
  for (const s of m.stages)
    for (const f of s.formulas) if (f.result.key === key) return f.result.value;
  throw new Error(`no result ${key}`);
};

describe('the moment the inspector follows', () => {
  it('the car’s step, or the step nearest the cursor on the car’s clock', () => {
    // 2.5 s driven before the recording started (a setup change), 1.5 s recorded.
    const d = recordedDrive(1500, 2500);
    const f = new MomentFollower(d);
    expect(d.state.timeS).toBeCloseTo(4, 9);
    expect(f.stepFor(Number.NaN)).toBe(1500);
    expect(f.stepFor(2.5 + 0.7)).toBe(700);
    expect(f.stepFor(2.5 + 0.7004)).toBe(700);
    expect(f.stepFor(2.5 + 0.7006)).toBe(701);
    expect(f.stepFor(2.5 + 0.0002)).toBe(1);
    // Before the recording: the charts still show the drive before the setup change.
    expect(f.stepFor(2.4)).toBe(0);
    expect(f.stepFor(99)).toBe(1500);
  });

  it('the moment of the car’s step is the car now; one computation per step', () => {
    const d = recordedDrive(2345);
    const f = new MomentFollower(d);
    const n = f.stepFor(Number.NaN);
    const m = f.momentAt(n)!;
    const row = new Float64Array(CHANNELS.length);
    writeSample(d.state, row, 0);
    expect(m.timeS).toBe(d.state.timeS);
    for (const key of ['loadFL', 'slipRatioRL', 'accelLong', 'engineRpm']) {
      expect(resultOf(m, key), key).toBe(row[channelIndex(key)]);
    }
    expect(f.computedCount).toBe(1);
    expect(f.momentAt(n)).toBe(m);
    expect(f.computedCount).toBe(1);
    expect(f.step).toBe(n);
    const other = f.momentAt(1234)!;
    expect(other.timeS).toBeCloseTo(1.234, 9);
    expect(f.computedCount).toBe(2);
    // A new recording (its epoch) or another setup: computed again.
    d.drive(10);
    expect(f.momentAt(1234)).toBe(other);
    d.recording.truncate(2000);
    expect(f.momentAt(1234)).not.toBe(other);
    expect(f.computedCount).toBe(3);
    d.cfg = compileConfig(d.cfg.params);
    f.momentAt(1234);
    expect(f.computedCount).toBe(4);
    f.invalidate();
    f.momentAt(1234);
    expect(f.computedCount).toBe(5);
    expect(f.momentAt(0)).toBeNull();
    expect(f.moment).toBeNull();
  });

  it('going on from the last moment gives recordedMoment’s numbers; forward costs the gap', () => {
    const d = recordedDrive(4200);
    const f = new MomentFollower(d);
    const scratch = createState(d.cfg);
    const fresh = (n: number) =>
      recordedMoment(
        { cfg: d.cfg, recording: d.recording, keyframes: d.replay.keyframes, scratch },
        n,
      );
    // Forward within a keyframe's span, back, across keyframes, onto a keyframe.
    const steps = [1200, 1210, 1500, 1499, 1001, 2999, 3001, 3001, 4200, 1, 2, 1000, 1001];
    let sim = 0;
    for (const n of steps) {
      const before = f.simulatedSteps;
      const m = f.momentAt(n)!;
      sim = f.simulatedSteps - before;
      expect(m, `step ${n}`).toEqual(fresh(n));
      if (n === 1210) expect(sim).toBe(10);
      if (n === 1500) expect(sim).toBe(290);
    }
    expect(sim).toBe(0); // 1000 → 1001: the keyframe at 1000 is the state before step 1001
  });
});
