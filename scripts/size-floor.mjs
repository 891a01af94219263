// How small `createCar` could get (docs/engine.md#how-the-sandbox-uses-it): the bundle of
// `import { createCar } from 'car-physics-engine'`, minified and gzipped as size-limit does
// (esbuild), from the package's source, whole and then with parts of the model replaced by
// empty stand-ins that keep their export names. A floor, not a build: the stubbed bundle does
// not run. Usage: node scripts/size-floor.mjs
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const entry = join(root, 'packages/car-physics-engine/src/engine/index.ts');

/** Every feature beyond the lecture's model: its own modules in physics/. */
const BEYOND_LECTURE = [
  'magic-formula',
  'relaxation',
  'clutch',
  'differential',
  'centre-differential',
  'abs',
  'tcs',
  'esc',
  'slip-target',
];

/** Physics modules whose bodies are left out: each export becomes `0`. */
function stubs(names) {
  const set = new Set(names);
  return {
    name: 'stub-modules',
    setup(b) {
      b.onLoad({ filter: /[/\\]physics[/\\][\w-]+\.ts$/ }, (args) => {
        const name = args.path.split(/[/\\]/).pop().replace(/\.ts$/, '');
        if (!set.has(name)) return undefined;
        const src = readFileSync(args.path, 'utf8');
        const exported = new Set(
          [...src.matchAll(/^export (?:function|const|let|class) (\w+)/gm)].map((m) => m[1]),
        );
        const contents = [...exported].map((n) => `export const ${n} = 0 as any;`).join('\n');
        return { contents, loader: 'ts' };
      });
    },
  };
}

async function gzipSize(names) {
  const result = await build({
    stdin: {
      contents: `import { createCar } from ${JSON.stringify(entry)}; globalThis.createCar = createCar;`,
      resolveDir: root,
      loader: 'js',
    },
    bundle: true,
    minify: true,
    format: 'esm',
    write: false,
    logLevel: 'silent',
    plugins: [stubs(names)],
  });
  const code = result.outputFiles[0].contents;
  return { min: code.length, gzip: gzipSync(code, { level: 9 }).length };
}

const rows = [
  ['createCar, whole', []],
  ['without the features beyond the lecture', BEYOND_LECTURE],
  [
    '... and without the presets and det-math’s large-argument reduction',
    [...BEYOND_LECTURE, 'presets', 'det-reduce'],
  ],
];
for (const [label, names] of rows) {
  const { min, gzip } = await gzipSize(names);
  console.log(
    `${label.padEnd(70)} ${(min / 1000).toFixed(1)} kB min, ${(gzip / 1000).toFixed(1)} kB gzip`,
  );
}
