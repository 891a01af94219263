import { configDefaults, defineConfig } from 'vitest/config';
import { engineAliases } from './packages/car-physics-engine/source-alias.ts';

// Two projects: everything under tests/ in Node, then the browser tests on their own (group
// order 1 runs after group 0), so that the speed figures they measure do not compete with
// the other test files for the CPU.
export default defineConfig({
  // The engine package by name, from its source, as the page imports it (vite.config.ts).
  resolve: { alias: engineAliases() },
  test: {
    testTimeout: 60_000,
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          include: ['tests/**/*.test.ts'],
          exclude: [...configDefaults.exclude, 'tests/e2e/**'],
          environment: 'node',
          sequence: { groupOrder: 0 },
        },
      },
      {
        extends: true,
        test: {
          name: 'e2e',
          include: ['tests/e2e/**/*.test.ts'],
          environment: 'node',
          // One browser file at a time: each measures the page's speed.
          fileParallelism: false,
          testTimeout: 60_000,
          hookTimeout: 120_000,
          sequence: { groupOrder: 1 },
        },
      },
    ],
  },
});
