/**
 * examples/two-cars runs on the packed package: two differently tuned cars stepping on their
 * own on one road, a puddle under some wheels (setWheelGrip) and a rear-end hit between them
 * (applyImpulse) that pushes the leader on.
 */
import { execFileSync } from 'node:child_process';
import { copyFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ROOT, packEngine, projectWith } from './helpers';

let project = '';

beforeAll(() => {
  project = projectWith(packEngine(), 'a-two-car-game');
  copyFileSync(join(ROOT, 'examples/two-cars/two-cars.mjs'), join(project, 'two-cars.mjs'));
}, 180_000);

afterAll(() => {
  if (project) rmSync(project, { recursive: true, force: true });
});

describe('examples/two-cars', () => {
  it('prints both cars each second, and the chaser hits the leader once, pushing it on', () => {
    const out = execFileSync(process.execPath, ['two-cars.mjs'], {
      cwd: project,
      encoding: 'utf8',
    });
    const lines = out.trim().split('\n');
    const seconds = lines.filter((l) => / s {2}lead x /.test(l));
    expect(seconds).toHaveLength(8);
    const hits = lines.filter((l) => /hit at/.test(l));
    expect(hits).toHaveLength(1);
    const at = parseFloat(hits[0]!);
    expect(at).toBeGreaterThan(1);
    expect(at).toBeLessThan(8);
    // The leader's speed (km/h) the second before and after the hit.
    const leadKmh = (s: number) =>
      parseFloat(/lead .*? (-?[\d.]+) km\/h/.exec(seconds[s - 1]!)![1]!);
    const [before, after] = [Math.floor(at), Math.ceil(at)];
    expect(leadKmh(after) - leadKmh(before)).toBeGreaterThan(10);
    // Deterministic: the same lines again.
    expect(
      execFileSync(process.execPath, ['two-cars.mjs'], { cwd: project, encoding: 'utf8' }),
    ).toBe(out);
  });
});
