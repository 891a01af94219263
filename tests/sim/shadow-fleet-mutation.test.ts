/**
 * ShadowFleet's bookkeeping case by case (src/sim/shadow-fleet.ts; issue 26, mutation
 * testing): the cap of MAX_SHADOWS and its message, remove's index range (below, at and past
 * the ends), clear, and seek's three cases (a step before every snapshot, a step on a
 * snapshot, between snapshots, past the last one without the recording, a negative step, a
 * shadow with no snapshot).
 * Expectations come from the physics step run on a fresh car, never from the fleet itself.
 */
import { describe, expect, it } from 'vitest';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  type Controls,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { type FollowedDrive, MAX_SHADOWS, ShadowFleet } from '../../src/sim/shadow-fleet';

const cfg = compileConfig(presetParams('hatchback'));
const spec = (label: string) => ({
  label,
  source: 'preset:hatchback',
  presetId: 'hatchback',
  params: cfg.params,
});
const START = { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 };
const DT = 0.001;

/** The controls of step k of the test drive: full throttle, a steer that changes with k. */
function controlsAt(k: number, out: Controls): void {
  Object.assign(out, neutralControls(), { throttle: 1, steer: Math.sin(k / 37) * 0.4 });
}

/** The test drive, counting how often it is asked for a cursor and for controls. */
function countingDrive() {
  const calls = { cursor: 0, controls: 0 };
  const drive: FollowedDrive = {
    initialState: START,
    stepS: () => DT,
    cursor: () => {
      calls.cursor++;
      return {
        controlsAt: (k: number, out: Controls) => {
          calls.controls++;
          controlsAt(k, out);
        },
      };
    },
  };
  return { drive, calls };
}

/** Where a fresh car is after the drive's first n steps (the physics step alone). */
function reference(n: number) {
  const s = createState(cfg, START);
  const c = neutralControls();
  for (let k = 0; k < n; k++) {
    controlsAt(k, c);
    step(s, c, cfg, DT);
  }
  return s;
}

const pose = (s: { xM: number; yM: number; headingRad: number; vLongMps: number }) => [
  s.xM,
  s.yM,
  s.headingRad,
  s.vLongMps,
];

/** A fleet with one shadow driven live to step n (keyframes every 10 steps). */
function drivenTo(n: number) {
  const fleet = new ShadowFleet(10);
  const { drive, calls } = countingDrive();
  fleet.add(spec('a'), drive, 0);
  const c = neutralControls();
  for (let k = 0; k < n; k++) {
    controlsAt(k, c);
    fleet.step(c, DT, k + 1);
  }
  return { fleet, drive, calls, sh: fleet.shadows[0]! };
}

describe('ShadowFleet: the cap', () => {
  it(`takes ${MAX_SHADOWS} and refuses one more with a RangeError saying so`, () => {
    const fleet = new ShadowFleet(10);
    const { drive } = countingDrive();
    expect(fleet.full).toBe(false);
    for (let k = 0; k < MAX_SHADOWS; k++) fleet.add(spec(`s${k}`), drive, 0);
    expect(fleet.full).toBe(true);
    expect(() => fleet.add(spec('extra'), drive, 0)).toThrow(
      new RangeError('shadow cars: already 3, the most there can be'),
    );
    expect(fleet.size).toBe(MAX_SHADOWS);
    expect(fleet.shadows.map((s) => s.label)).toEqual(['s0', 's1', 's2']);
  });

  it('a shadow added at step n is where the plain step puts a fresh car after n steps', () => {
    const fleet = new ShadowFleet(10);
    const { drive, calls } = countingDrive();
    const sh = fleet.add(spec('late'), drive, 57);
    expect(calls.controls).toBe(57);
    expect(pose(sh.state)).toEqual(pose(reference(57)));
    // Keyframes on the way: 0, 10, …, 50, each the state after that many steps.
    expect(sh.keyframes.before(57)).toBe(50);
    for (const k of [0, 10, 50]) {
      fleet.seek(k);
      expect(pose(sh.state)).toEqual(pose(reference(k)));
    }
  });

  it('restart puts every shadow at the new start and forgets its snapshots', () => {
    const { fleet, sh } = drivenTo(35);
    const from = { speedMps: 3, gear: 2, xM: 5, yM: -2, headingRad: 0.5 };
    fleet.restart(from);
    expect(pose(sh.state)).toEqual(pose(createState(cfg, from)));
    expect(sh.keyframes.lastStep).toBe(0);
    fleet.seek(30);
    expect(pose(sh.state)).toEqual(pose(createState(cfg, from)));
  });
});

describe('ShadowFleet: remove and clear', () => {
  const three = () => {
    const fleet = new ShadowFleet(10);
    const { drive } = countingDrive();
    for (const l of ['a', 'b', 'c']) fleet.add(spec(l), drive, 0);
    return fleet;
  };
  const labels = (f: ShadowFleet) => f.shadows.map((s) => s.label);

  it('removes by 0-based index, the first and the last included', () => {
    const f = three();
    expect(f.remove(0)).toBe(true);
    expect(labels(f)).toEqual(['b', 'c']);
    expect(f.remove(1)).toBe(true);
    expect(labels(f)).toEqual(['b']);
    expect(f.remove(0)).toBe(true);
    expect(f.size).toBe(0);
  });

  it('refuses an index below 0, at the size or past it, and NaN, and removes nothing', () => {
    const f = three();
    for (const i of [-1, -3, 3, 4, Number.NaN]) {
      expect(f.remove(i)).toBe(false);
      expect(labels(f)).toEqual(['a', 'b', 'c']);
    }
  });

  it('clear removes every shadow, and a full fleet takes new ones again', () => {
    const f = three();
    expect(f.full).toBe(true);
    f.clear();
    expect(f.size).toBe(0);
    expect(f.shadows).toEqual([]);
    expect(f.full).toBe(false);
  });
});

describe('ShadowFleet: seek', () => {
  it('on a snapshot: restores it and asks the recording for nothing', () => {
    const { fleet, drive, calls, sh } = drivenTo(35);
    const before = { ...calls };
    fleet.seek(20, drive);
    expect(calls).toEqual(before);
    expect(pose(sh.state)).toEqual(pose(reference(20)));
  });

  it('between snapshots with the recording: drives on from the one before to the step', () => {
    const { fleet, drive, calls, sh } = drivenTo(35);
    fleet.seek(27, drive);
    expect(calls.controls).toBe(7);
    expect(pose(sh.state)).toEqual(pose(reference(27)));
  });

  it('past the last snapshot without the recording: left at the last snapshot', () => {
    const { fleet, sh } = drivenTo(35);
    fleet.seek(34);
    expect(pose(sh.state)).toEqual(pose(reference(30)));
  });

  it('a negative step: back at the start snapshot, nothing driven', () => {
    const { fleet, drive, calls, sh } = drivenTo(35);
    const before = { ...calls };
    fleet.seek(-1, drive);
    expect(calls).toEqual(before);
    expect(pose(sh.state)).toEqual(pose(createState(cfg, START)));
  });

  it('a shadow with no snapshot (its keyframes cleared by hand) is left where it is', () => {
    const { fleet, drive, calls, sh } = drivenTo(35);
    sh.keyframes.clear();
    const before = { ...calls };
    expect(() => fleet.seek(20, drive)).not.toThrow();
    expect(calls).toEqual(before);
    expect(pose(sh.state)).toEqual(pose(reference(35)));
  });
});
