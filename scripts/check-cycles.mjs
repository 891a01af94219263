// `npm run lint` (part of it): no import circle among the modules under src/ and the engine
// package's packages/car-physics-engine/src (issue 25: layers point one way), the package's
// entries imported by name resolved to their source files. Reads every static import and re-export of each .ts file (type-only ones too,
// as madge does; dynamic import() is lazy loading and creates no order of initialisation), and
// reports each circle found by a depth-first search, exiting 1 if there is any.
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const roots = [join(root, 'src'), join(root, 'packages', 'car-physics-engine', 'src')];

function files(dir) {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? files(p) : p.endsWith('.ts') ? [p] : [];
  });
}

const IMPORT = /^\s*(?:import|export)\s[^;]*?from\s*'([^']+)'|^\s*import\s*'([^']+)'/gm;

// The engine package's entries, imported by name (packages/car-physics-engine/source-entries.json).
const pkg = join(root, 'packages', 'car-physics-engine');
const entries = JSON.parse(readFileSync(join(pkg, 'source-entries.json'), 'utf8'));

function resolveImport(from, spec) {
  if (Object.hasOwn(entries, spec)) return join(pkg, entries[spec]);
  if (!spec.startsWith('.')) return null;
  const base = resolve(dirname(from), spec);
  for (const p of [base, `${base}.ts`, join(base, 'index.ts')]) {
    if (existsSync(p) && statSync(p).isFile() && p.endsWith('.ts')) return p;
  }
  return null;
}

const graph = new Map();
for (const f of roots.flatMap(files)) {
  const text = readFileSync(f, 'utf8');
  const deps = new Set();
  for (const m of text.matchAll(IMPORT)) {
    const dep = resolveImport(f, m[1] ?? m[2]);
    if (dep) deps.add(dep);
  }
  graph.set(f, [...deps]);
}

const state = new Map(); // 1: on the stack, 2: done
const stack = [];
const circles = [];
function visit(f) {
  state.set(f, 1);
  stack.push(f);
  for (const d of graph.get(f) ?? []) {
    if (state.get(d) === 1) circles.push([...stack.slice(stack.indexOf(d)), d]);
    else if (!state.has(d)) visit(d);
  }
  stack.pop();
  state.set(f, 2);
}
for (const f of graph.keys()) if (!state.has(f)) visit(f);

if (circles.length > 0) {
  for (const c of circles)
    console.error(`import circle: ${c.map((f) => relative(root, f)).join(' → ')}`);
  process.exit(1);
}
console.log(
  `no import circle among ${graph.size} modules under src/ and packages/car-physics-engine/src/`,
);
