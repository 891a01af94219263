/**
 * The drive module (src/sim/determinism-drives.ts) and the physics it imports, bundled by the
 * installed Vite into one classic script that defines the global `DeterminismDrives`: what
 * QuickJS and the browsers evaluate, with no module loader, no server and no page build. Not
 * minified, so that a difference found in one engine can be read back in the source it ran.
 */
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { type Rollup, build } from 'vite';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

/** The global the bundle defines. */
export const BUNDLE_GLOBAL = 'DeterminismDrives';

/**
 * An expression, to evaluate after the bundle, whose value is every drive's digest as a JSON
 * string (a string crosses every engine's boundary unchanged).
 */
export const DIGESTS_EXPRESSION = `JSON.stringify(${BUNDLE_GLOBAL}.driveDigests())`;

let cached: Promise<string> | undefined;

/** The bundle's source (built once per test process). */
export function driveBundle(): Promise<string> {
  cached ??= buildBundle();
  return cached;
}

async function buildBundle(): Promise<string> {
  const out = await build({
    configFile: false,
    root: ROOT,
    logLevel: 'silent',
    build: {
      lib: {
        entry: resolve(ROOT, 'src/sim/determinism-drives.ts'),
        formats: ['iife'],
        name: BUNDLE_GLOBAL,
      },
      write: false,
      minify: false,
      // The engines' common ground (QuickJS 2024 has ES2023); no down-levelling of what they share.
      target: 'es2022',
    },
  });
  const outputs = (Array.isArray(out) ? out : [out]) as Rollup.RollupOutput[];
  const chunks = outputs.flatMap((o) => o.output).filter((o) => o.type === 'chunk');
  if (chunks.length !== 1) throw new Error(`expected one chunk, got ${chunks.length}`);
  return chunks[0]!.code;
}
