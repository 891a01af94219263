// `npm run pack:engine`: builds the engine package (packages/car-physics-engine: the ES library
// from packages/car-physics-engine/src/engine with vite.engine.config.ts, its declarations with tsconfig.engine.json) and
// packs it with npm pack; prints the tarball's absolute path (the last line of the output).
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const pkg = join(root, 'packages', 'car-physics-engine');
const out = resolve(root, process.argv[2] ?? 'dist-pack');
const bin = (name) => join(root, 'node_modules', '.bin', name);
const run = (cmd, args, cwd = root) =>
  execFileSync(cmd, args, { cwd, stdio: ['ignore', 'pipe', 'inherit'], encoding: 'utf8' });

run(bin('vite'), ['build', '-c', 'vite.engine.config.ts', '--logLevel', 'warn']);
run(bin('tsc'), ['-p', 'tsconfig.engine.json']);
// The declarations' relative imports with their .js extension, as Node's own resolution
// (moduleResolution node16, nodenext) requires of an ES package; bundler resolution takes them too.
const withExtension = (text) =>
  text.replace(/(from\s+'|import\(")(\.{1,2}\/[^'"]+?)(?<!\.js)(['"])/g, '$1$2.js$3');
const fix = (dir) => {
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) fix(p);
    else if (p.endsWith('.d.ts')) writeFileSync(p, withExtension(readFileSync(p, 'utf8')));
  }
};
fix(join(pkg, 'dist', 'types'));
mkdirSync(out, { recursive: true });
const file = run('npm', ['pack', '--silent', '--pack-destination', out], pkg)
  .trim()
  .split('\n')
  .pop();
console.log(join(out, file));
