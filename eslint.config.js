import js from '@eslint/js';
import globals from 'globals';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  { ignores: ['dist/', 'node_modules/', 'test-results/', 'coverage/'] },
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
    files: ['src/**/*.ts'],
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
        },
      ],
    },
  },
  {
    // The physics is pure: no DOM, no clock, no randomness (README, Architecture: src/physics/).
    files: ['src/physics/**/*.ts'],
    languageOptions: { globals: {} },
    rules: {
      'no-restricted-properties': [
        'error',
        { object: 'Math', property: 'random', message: 'The physics is deterministic.' },
        { object: 'Date', property: 'now', message: 'The physics has no clock.' },
        { object: 'performance', property: 'now', message: 'The physics has no clock.' },
      ],
    },
  },
);
