/**
 * The lessons through the CLI, as a user runs them (`npm run sim -- --lesson ID|all SETUP.json`):
 * on every preset each demonstration's measurement agrees with its prediction within the
 * lesson's stated tolerance; a changed parameter moves the prediction as the formula says; bad
 * input exits with code 2 and a message.
 */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { LESSONS } from '../../src/lessons/catalogue';
import { PRESETS, presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import { sim } from './sim-helpers';

const dir = mkdtempSync(join(tmpdir(), 'lessons-'));
function setupFile(name: string, body: unknown): string {
  const path = join(dir, `${name}.json`);
  writeFileSync(path, JSON.stringify(body));
  return path;
}

interface Result {
  id: string;
  preset: string;
  prediction: { value: number; unit: string; tex: string; text: string };
  measured: { value: number; unit: string };
  tolerance: { value: number; why: string };
  passed: boolean;
}

describe('lessons through the CLI', () => {
  it.each(PRESETS.map((p) => p.id))(
    'every lesson agrees with its prediction on %s',
    (preset) => {
      const r = sim('--lesson', 'all', setupFile(preset, { preset }));
      expect(r.err).toBe('');
      expect(r.code).toBe(0);
      const results = JSON.parse(r.out) as Result[];
      expect(results.map((x) => x.id)).toEqual(LESSONS.map((l) => l.id));
      for (const x of results) {
        const gap = Math.abs(x.measured.value - x.prediction.value);
        expect(
          gap,
          `${x.id} on ${preset}: ${x.measured.value} vs ${x.prediction.value}`,
        ).toBeLessThanOrEqual(x.tolerance.value);
        expect(x.passed).toBe(true);
        expect(x.tolerance.value).toBeGreaterThan(0);
        expect(x.tolerance.why.length).toBeGreaterThan(40);
        expect(x.measured.unit).toBe(x.prediction.unit);
      }
    },
    120_000,
  );

  it('a changed parameter moves the prediction as the formula says', () => {
    const base = presetParams('corvette');
    // Weight transfer: ΔW = (h/L)·(F_b + C_d·v² + C_rr·v) is proportional to h.
    const low = JSON.parse(
      sim(
        '--lesson',
        'weight-transfer',
        setupFile('h05', { params: { chassis: { cgHeightM: 0.5 } } }),
      ).out,
    ) as Result;
    const high = JSON.parse(
      sim('--lesson', 'weight-transfer', setupFile('h1', { params: { chassis: { cgHeightM: 1 } } }))
        .out,
    ) as Result;
    expect(high.prediction.value / low.prediction.value).toBeCloseTo(2, 12);
    expect(high.passed && low.passed).toBe(true);
    // Coasting: doubling C_drag adds C_drag·v²/m at v = 30 m/s.
    const cd = base.aero.dragCoefficient;
    const a1 = JSON.parse(sim('--lesson', 'basic').out) as Result;
    const a2 = JSON.parse(
      sim('--lesson', 'basic', setupFile('cd2', { params: { aero: { dragCoefficient: 2 * cd } } }))
        .out,
    ) as Result;
    expect(a2.prediction.value - a1.prediction.value).toBeCloseTo(
      (cd * 900) / base.chassis.massKg,
      12,
    );
    expect(a2.passed).toBe(true);
    // ABS: the target slip is −μ/C_t, so half the traction stiffness doubles it.
    const s1 = JSON.parse(sim('--lesson', 'aids').out) as Result;
    const s2 = JSON.parse(
      sim(
        '--lesson',
        'aids',
        setupFile('ct', {
          params: { tyres: { tractionStiffness: base.tyres.tractionStiffness / 2 } },
        }),
      ).out,
    ) as Result;
    expect(s2.prediction.value / s1.prediction.value).toBeCloseTo(2, 12);
    expect(s2.passed).toBe(true);
  }, 60_000);

  it('an unknown lesson or a wrong option exits with code 2 and says why', () => {
    const r = sim('--lesson', 'nope');
    expect(r.code).toBe(2);
    expect(r.err).toMatch(/--lesson: unknown lesson "nope"; expected one of basic, .* or all/);
    const f = sim('--lesson', 'basic', '--format', 'csv');
    expect(f.code).toBe(2);
    expect(f.err).toMatch(/--format/);
    expect(sim('--list-lessons').out).toMatch(
      /weight-transfer\s+weight-transfer\s+Weight transfer under braking/,
    );
  });
});
