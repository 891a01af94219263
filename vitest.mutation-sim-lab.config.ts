import { configDefaults, defineConfig } from 'vitest/config';
import { engineAliases } from './packages/car-physics-engine/source-alias.ts';

// The Node tests that exercise src/sim, src/lab and packages/car-physics-engine/src/sim: the
// test set Stryker runs against each of their mutants (stryker.sim-lab.config.json,
// `npm run test:mutation:sim-lab`). No e2e, no browser, no CLI tests (those run the code in a
// child process, where a mutant is not switched on and coverage is not seen); the panels'
// tests that drive the lab and the lap timer run in happy-dom.
export default defineConfig({
  // The engine package by name, from its source, as the page imports it (vite.config.ts).
  resolve: { alias: engineAliases() },
  test: {
    testTimeout: 60_000,
    include: [
      'tests/sim/**/*.test.ts',
      'tests/lab/**/*.test.ts',
      'tests/engine/**/*.test.ts',
      'tests/unit/loop.test.ts',
      'tests/unit/keyframes.test.ts',
      'tests/unit/drive-recording.test.ts',
      'tests/unit/replay.test.ts',
      'tests/unit/step-lengths.test.ts',
      'tests/unit/control-stream.test.ts',
      'tests/unit/path-delta.test.ts',
      'tests/unit/shadow-fleet.test.ts',
      'tests/unit/track-map.test.ts',
      'tests/telemetry/recorder.test.ts',
      'tests/inspect/recorded-moment.test.ts',
      'tests/setup/setup-codec.test.ts',
      'tests/determinism/node.test.ts',
      // The lab's and the lap timer's panels, in happy-dom (no browser).
      'tests/ui/lab-panel.test.ts',
      'tests/ui/lab-watch.test.ts',
      'tests/ui/lap-panel.test.ts',
    ],
    exclude: [...configDefaults.exclude, 'tests/e2e/**'],
    environment: 'node',
  },
});
