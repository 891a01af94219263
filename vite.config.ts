import { defineConfig } from 'vite';
import { engineAliases } from './packages/car-physics-engine/source-alias.ts';

// The page is served on the loopback interface only, in development and preview alike. It
// imports the engine package by name, from its source (./packages/car-physics-engine).
export default defineConfig({
  base: './',
  resolve: { alias: engineAliases() },
  build: {
    target: 'es2022',
    sourcemap: true,
  },
  server: { host: '127.0.0.1' },
  preview: { host: '127.0.0.1' },
});
