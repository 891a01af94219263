import { defineConfig } from 'vite';

// The engine package (packages/car-physics-engine, `npm run pack:engine`): src/engine built as
// an ES library, one file per entry point, for Node and browsers. Its declarations come from
// tsconfig.engine.json.
export default defineConfig({
  publicDir: false,
  build: {
    target: 'es2022',
    outDir: 'packages/car-physics-engine/dist',
    emptyOutDir: true,
    sourcemap: true,
    minify: false,
    lib: {
      entry: { index: 'src/engine/index.ts', schema: 'src/engine/schema.ts' },
      formats: ['es'],
    },
  },
});
