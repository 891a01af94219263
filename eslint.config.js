import js from '@eslint/js';
import globals from 'globals';
import tseslint from 'typescript-eslint';

/**
 * The Math functions that ECMAScript does not round exactly (implementation-approximated): the
 * physics may not call them. Exact ones stay allowed: abs, sqrt, floor, ceil, round, trunc,
 * sign, min, max, fround, imul, clz32.
 */
const APPROXIMATED_MATH = [
  'acos',
  'acosh',
  'asin',
  'asinh',
  'atan',
  'atanh',
  'atan2',
  'cbrt',
  'cos',
  'cosh',
  'exp',
  'expm1',
  'hypot',
  'log',
  'log1p',
  'log10',
  'log2',
  'pow',
  'sin',
  'sinh',
  'tan',
  'tanh',
];

/** `no-restricted-properties` entries for APPROXIMATED_MATH. */
const NO_APPROXIMATED_MATH = APPROXIMATED_MATH.map((property) => ({
  object: 'Math',
  property,
  message: `Math.${property} is approximated differently by each engine and CPU: use det-math.ts.`,
}));

/** `no-restricted-syntax` entry for `**` and `**=`. */
const NO_POWER = {
  selector: "BinaryExpression[operator='**'], AssignmentExpression[operator='**=']",
  message: '** is approximated differently by each engine and CPU: multiply.',
};

export default tseslint.config(
  {
    ignores: [
      'dist/',
      'node_modules/',
      'test-results/',
      'coverage/',
      'packages/car-physics-engine/dist/',
      'dist-pack/',
      '.stryker-tmp/',
      '.stryker-tmp-*/',
      'reports/',
      // TypeDoc's output (npm run docs:api), not in git.
      'docs/api/',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      'no-restricted-globals': 'off',
    },
  },
  {
    // uPlot is loaded in one place, with the charts' pixel-ratio cap (src/telemetry/uplot.ts).
    // The engine package is imported by name, through its entries (`car-physics-engine`,
    // `/schema`, `/model`): the page, the CLI and the lab run what a game gets, no file of it
    // reached into. The determinism drives are the package's own test fixture, built for other
    // engines from its source (tests/determinism/drive-bundle.ts).
    files: ['src/**/*.ts'],
    ignores: ['src/sim/determinism-drives.ts'],
    rules: {
      '@typescript-eslint/no-restricted-imports': [
        'error',
        {
          paths: [
            {
              name: 'uplot',
              message: "Import uPlot from src/telemetry/uplot.ts (the charts' pixel-ratio cap).",
              allowTypeImports: true,
            },
          ],
          patterns: [
            {
              group: ['**/packages/car-physics-engine/**', 'car-physics-engine/*/**'],
              message:
                "Import the engine by name: 'car-physics-engine', 'car-physics-engine/schema' or 'car-physics-engine/model'.",
            },
          ],
        },
      ],
    },
  },
  {
    // The panels talk to narrow interfaces (src/ui/session-hosts.ts, ui/actions.ts ActionHost),
    // which the App implements: nothing under src/ui imports the App itself (issue 25).
    files: ['src/ui/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              regex: '^(\\.\\./)+app(\\.ts)?$',
              message: 'A panel asks the session through an interface of src/ui/session-hosts.ts.',
            },
          ],
        },
      ],
    },
  },
  {
    // The physics is pure: no DOM, no clock, no randomness (docs/architecture.md:
    // packages/car-physics-engine/src/physics/).
    // The sine with dwell's steering is a control the step reads, so it is held to the same rule,
    // and so are the determinism drives' scripts and hash, which every engine must compute alike,
    // and the engine package's car (packages/car-physics-engine/src/engine), whose impulses and events a game's replay needs
    // bit for bit.
    files: [
      'packages/car-physics-engine/src/physics/**/*.ts',
      'packages/car-physics-engine/src/engine/**/*.ts',
      'src/sim/sine-with-dwell.ts',
      'src/sim/determinism-drives.ts',
    ],
    languageOptions: { globals: {} },
    rules: {
      'no-restricted-properties': [
        'error',
        { object: 'Math', property: 'random', message: 'The physics is deterministic.' },
        { object: 'Date', property: 'now', message: 'The physics has no clock.' },
        { object: 'performance', property: 'now', message: 'The physics has no clock.' },
        // Bit-identical in every engine and on every CPU: ECMAScript leaves these functions
        // implementation-approximated; det-math.ts has atan, atan2, sin and cos in plain
        // arithmetic (docs/model.md#determinism).
        ...NO_APPROXIMATED_MATH,
      ],
      'no-restricted-syntax': ['error', NO_POWER],
    },
  },
  {
    // The lab's drivers write the controls the step reads, so they are held to the physics'
    // determinism rule too (docs/model.md#determinism); its scenery only draws cones.
    files: ['src/lab/**/*.ts'],
    ignores: ['src/lab/lab-scenery.ts'],
    rules: {
      'no-restricted-properties': ['error', ...NO_APPROXIMATED_MATH],
      'no-restricted-syntax': ['error', NO_POWER],
    },
  },
);
