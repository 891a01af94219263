import { defineConfig } from 'vite';

// The engine package (packages/car-physics-engine, `npm run pack:engine`): its three entries
// (packages/car-physics-engine/source-entries.json) built as an ES library, one file per entry
// point and shared chunks, for Node and browsers. Its declarations come from tsconfig.engine.json.
export default defineConfig({
  publicDir: false,
  build: {
    target: 'es2022',
    outDir: 'packages/car-physics-engine/dist',
    emptyOutDir: true,
    sourcemap: true,
    minify: false,
    lib: {
      entry: {
        index: 'packages/car-physics-engine/src/engine/index.ts',
        schema: 'packages/car-physics-engine/src/engine/schema.ts',
        model: 'packages/car-physics-engine/src/engine/model.ts',
      },
      formats: ['es'],
    },
  },
});
