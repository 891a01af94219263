/**
 * The lessons' "now you" tasks, checked from the telemetry: a drive that does what a task asks
 * completes it, one that does not, does not (driven by scripts on the lesson's own setup).
 */
import { describe, expect, it } from 'vitest';
import { findLesson } from '../../src/lessons/catalogue';
import { lessonScenario } from '../../src/lessons/run';
import { TelemetryTable } from '../../src/lessons/table';
import { compileConfig } from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import { runScenario } from '../../packages/car-physics-engine/src/sim/runner';
import type { ControlEvent } from '../../packages/car-physics-engine/src/sim/scenario';

function drive(
  id: string,
  speedMps: number,
  controls: ControlEvent[],
  durationS: number,
  patch = {},
): boolean {
  const lesson = findLesson(id)!;
  const sc = {
    ...lessonScenario(
      { ...lesson, setup: { ...lesson.setup, ...patch } },
      'corvette',
      presetParams('corvette'),
    ),
  };
  sc.initial = { ...sc.initial, speedMps, gear: 1 };
  sc.controls = controls;
  sc.durationS = durationS;
  sc.holdSpeed = false;
  const t = new TelemetryTable();
  runScenario(sc, 10, (row) => t.push(row));
  return lesson.task.check(t, compileConfig(sc.params));
}

describe('lesson tasks', () => {
  it('basic: reach 20 m/s and stop', () => {
    expect(drive('basic', 21, [{ t: 0, throttle: 0, brake: 1 }], 12)).toBe(true);
    expect(drive('basic', 21, [{ t: 0, throttle: 0, brake: 0 }], 5)).toBe(false);
    expect(drive('basic', 10, [{ t: 0, throttle: 0, brake: 1 }], 12)).toBe(false);
  });

  it('slip ratio: a launch on ice without wheel spin, and one with it', () => {
    expect(drive('slip-ratio', 0, [{ t: 0, throttle: 0.15 }], 25)).toBe(true);
    expect(drive('slip-ratio', 0, [{ t: 0, throttle: 1 }], 25)).toBe(false);
  });

  it('aids: a stop without locking with ABS, and a locked stop without it', () => {
    expect(drive('aids', 22, [{ t: 0, throttle: 0, brake: 1 }], 6)).toBe(true);
    expect(drive('aids', 22, [{ t: 0, throttle: 0, brake: 1 }], 6, { aids: { abs: false } })).toBe(
      false,
    );
  });

  it('high-speed curves: a corner held without sliding, and one that slides', () => {
    expect(drive('high-speed-curves', 18, [{ t: 0, throttle: 0.3, steer: 0.08 }], 6)).toBe(true);
    expect(drive('high-speed-curves', 18, [{ t: 0, throttle: 1, steer: 1, handbrake: 1 }], 6)).toBe(
      false,
    );
  });
});

describe('lesson data', () => {
  it('each "try changing" names a parameter of the schema with a value in its range', async () => {
    const { LESSONS } = await import('../../src/lessons/catalogue');
    const { applyPatch } = await import('../../packages/car-physics-engine/src/physics/validate');
    for (const l of LESSONS) {
      const [group, key] = l.tryChanging.key.split('.') as [string, string];
      const patch = { [group]: { [key]: l.tryChanging.value } };
      expect(() => applyPatch(presetParams('corvette'), patch as never), l.id).not.toThrow();
      expect(l.text.length, l.id).toBeGreaterThan(0);
      expect(l.tolerance.why.length, l.id).toBeGreaterThan(40);
    }
    expect(new Set(LESSONS.map((l) => l.id)).size).toBe(LESSONS.length);
  });
});
