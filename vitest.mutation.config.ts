import { configDefaults, defineConfig } from 'vitest/config';

// The physics tests alone, in Node: the test set Stryker runs against each mutant
// (stryker.config.json, `npm run test:mutation`). No e2e, no DOM.
export default defineConfig({
  test: {
    testTimeout: 60_000,
    include: ['tests/physics/**/*.test.ts'],
    exclude: [...configDefaults.exclude, 'tests/e2e/**'],
    environment: 'node',
  },
});
