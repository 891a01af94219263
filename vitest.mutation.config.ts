import { configDefaults, defineConfig } from 'vitest/config';
import { engineAliases } from './packages/car-physics-engine/source-alias.ts';

// The physics' mutation tests, in Node: the test set Stryker runs against each mutant
// (stryker.config.json, `npm run test:mutation`), tests/physics/*-mutation.test.ts, each
// against an independent expectation. The rest of tests/physics kills at least as much but
// takes ten minutes to an hour per file on the step's path (docs/tests.md#mutation-testing).
export default defineConfig({
  // The engine package by name, from its source, as the page imports it (vite.config.ts).
  resolve: { alias: engineAliases() },
  test: {
    testTimeout: 60_000,
    include: ['tests/physics/*-mutation.test.ts'],
    exclude: [...configDefaults.exclude, 'tests/e2e/**'],
    environment: 'node',
  },
});
