import { configDefaults, defineConfig } from 'vitest/config';
import { engineAliases } from './packages/car-physics-engine/source-alias.ts';

// The physics tests alone, in Node: the test set Stryker runs against each mutant
// (stryker.config.json, `npm run test:mutation`). No e2e, no DOM.
export default defineConfig({
  // The engine package by name, from its source, as the page imports it (vite.config.ts).
  resolve: { alias: engineAliases() },
  test: {
    testTimeout: 60_000,
    include: ['tests/physics/**/*.test.ts'],
    exclude: [...configDefaults.exclude, 'tests/e2e/**'],
    environment: 'node',
  },
});
