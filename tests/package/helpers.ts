/**
 * What the tests of the packed engine share: the tarball (`npm run pack:engine`, built once per
 * content of what goes into it, and never by two test files at once: the build empties
 * packages/car-physics-engine/dist), an empty project that installed it, and where
 * `npm run sim` ends a scenario.
 */
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import {
  existsSync,
  mkdirSync,
  mkdtempSync,
  readFileSync,
  readdirSync,
  renameSync,
  rmSync,
  statSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative, resolve } from 'node:path';

export const ROOT = resolve(import.meta.dirname, '../..');

/** `npm run sim -- …args` (the CLI through tsx), its standard output. */
export const sim = (...args: string[]): string =>
  execFileSync(process.execPath, ['--import', 'tsx', 'src/cli/sim.ts', ...args], {
    cwd: ROOT,
    encoding: 'utf8',
    maxBuffer: 64 * 1024 * 1024,
  });

/** Where `npm run sim` ends the scenario at `path`: its last row's x, y and heading. */
export function simEnd(path: string): { x: number; y: number; heading: number } {
  const cli = JSON.parse(sim(path, '--format', 'json')) as {
    channels: { name: string }[];
    rows: number[][];
  };
  const last = cli.rows[cli.rows.length - 1]!;
  const col = (n: string) => last[cli.channels.findIndex((c) => c.name === n)]!;
  return { x: col('x'), y: col('y'), heading: col('heading') };
}

/**
 * What the tarball is made of: the package's folder (but its build and its node_modules) and how
 * it is built.
 */
const PACK_INPUTS = [
  'packages/car-physics-engine',
  'scripts/pack-engine.mjs',
  'vite.engine.config.ts',
  'tsconfig.engine.json',
  'tsconfig.json',
  'package-lock.json',
];

function hashInputs(): string {
  const h = createHash('sha256');
  const add = (p: string): void => {
    if (statSync(p).isDirectory()) {
      for (const name of readdirSync(p).sort())
        if (name !== 'dist' && name !== 'node_modules') add(join(p, name));
    } else {
      h.update(relative(ROOT, p)).update('\0').update(readFileSync(p)).update('\0');
    }
  };
  for (const p of PACK_INPUTS) add(join(ROOT, p));
  return h.digest('hex').slice(0, 16);
}

const sleep = (ms: number): void => {
  Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, ms);
};

/**
 * The tarball `npm run pack:engine` writes, for the package as it is now: packed once into a
 * directory of the temporary folder named by a hash of PACK_INPUTS, under a lock, so that test
 * files running side by side share one build instead of emptying each other's dist.
 */
export function packEngine(): string {
  const cache = join(tmpdir(), 'car-physics-engine-pack');
  const dir = join(cache, hashInputs());
  const found = (): string | undefined => {
    if (!existsSync(dir)) return undefined;
    const tgz = readdirSync(dir).find((f) => f.endsWith('.tgz'));
    return tgz === undefined ? undefined : join(dir, tgz);
  };
  mkdirSync(cache, { recursive: true });
  const lock = join(cache, 'lock');
  const deadline = Date.now() + 170_000;
  for (;;) {
    const ready = found();
    if (ready !== undefined) return ready;
    try {
      mkdirSync(lock);
      break;
    } catch {
      // A lock left by a process that died mid-pack is stale after two minutes.
      try {
        if (Date.now() - statSync(lock).mtimeMs > 120_000) rmSync(lock, { recursive: true });
      } catch {
        // Released meanwhile.
      }
      if (Date.now() > deadline) throw new Error(`packEngine: ${lock} held too long`);
      sleep(200);
    }
  }
  try {
    const ready = found();
    if (ready !== undefined) return ready;
    const staging = mkdtempSync(join(cache, 'staging-'));
    execFileSync('npm', ['run', '-s', 'pack:engine', '--', staging], {
      cwd: ROOT,
      encoding: 'utf8',
    });
    renameSync(staging, dir);
    return found()!;
  } finally {
    rmSync(lock, { recursive: true, force: true });
  }
}

/** A new empty project (`type: module`) in the temporary folder that installed `tarball`. */
export function projectWith(tarball: string, name: string): string {
  const project = mkdtempSync(join(tmpdir(), `${name}-`));
  writeFileSync(
    join(project, 'package.json'),
    JSON.stringify({ name, private: true, type: 'module' }),
  );
  execFileSync('npm', ['install', '--offline', '--no-audit', '--no-fund', '--silent', tarball], {
    cwd: project,
  });
  return project;
}
