/**
 * Each Stryker config runs the same test files as the Vitest config it names (issue 26,
 * docs/tests.md#mutation-testing). Stryker 9.6.1's Vitest runner counts a test file that fails
 * while loading (a mutant that makes a module throw at import) as killed only when `testFiles`
 * is set, so both configs set it, and a list that drifted from the Vitest config's `include`
 * would measure a different test set from the one the scores were taken with.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import physics from '../../vitest.mutation.config';
import simLab from '../../vitest.mutation-sim-lab.config';

const root = join(__dirname, '..', '..');

function stryker(file: string): { testFiles?: string[]; vitest?: { configFile?: string } } {
  return JSON.parse(readFileSync(join(root, file), 'utf8')) as {
    testFiles?: string[];
    vitest?: { configFile?: string };
  };
}

describe('the Stryker configs', () => {
  it('stryker.config.json: the test files of vitest.mutation.config.ts', () => {
    const c = stryker('stryker.config.json');
    expect(c.vitest?.configFile).toBe('vitest.mutation.config.ts');
    expect(c.testFiles).toEqual(physics.test?.include);
  });

  it('stryker.sim-lab.config.json: the test files of vitest.mutation-sim-lab.config.ts', () => {
    const c = stryker('stryker.sim-lab.config.json');
    expect(c.vitest?.configFile).toBe('vitest.mutation-sim-lab.config.ts');
    expect(c.testFiles).toEqual(simLab.test?.include);
  });
});
