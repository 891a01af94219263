/**
 * `npx tsx bench/history.ts REV...`: the default car's step at each commit REV, all in one
 * process on the same drive in alternating rounds, so that the commits that made the step
 * slower (or faster) stand out on any machine. Each REV's physics is checked out into a git
 * worktree (removed afterwards) and loaded through the same loader as `--against`
 * (bench/physics-tree.ts). Printed: ns per step of each and its ratio to the first REV.
 *
 * Example, the history behind issue 19 (docs/tests.md#benchmarks):
 *   npx tsx bench/history.ts d6b45e4 2e663f1 dc1863a 05ed963 2d627a0 88f43be HEAD
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { alternatingNsPerStep, controlTable, loadPhysicsTree, mixedDrive } from './physics-tree';

const DT_S = 0.001;

const revs = process.argv.slice(2);
if (revs.length < 2) {
  console.error('history: give two or more commits, e.g. npx tsx bench/history.ts d6b45e4 HEAD');
  process.exit(2);
}
const repo = resolve(import.meta.dirname, '..');
for (const rev of revs) {
  try {
    execFileSync('git', ['-C', repo, 'rev-parse', '--verify', '--quiet', `${rev}^{commit}`], {
      stdio: 'ignore',
    });
  } catch {
    console.error(`history: ${rev}: no such commit in this repository`);
    process.exit(2);
  }
}

const dirs: string[] = [];
try {
  const trees = [];
  for (const rev of revs) {
    const dir = mkdtempSync(join(tmpdir(), 'bench-history-'));
    rmSync(dir, { recursive: true, force: true });
    execFileSync('git', ['-C', repo, 'worktree', 'add', '--detach', '--quiet', dir, rev], {
      stdio: ['ignore', 'ignore', 'inherit'],
    });
    dirs.push(dir);
    trees.push(await loadPhysicsTree(dir));
  }
  const controls = controlTable(mixedDrive, 20_000);
  const ns = alternatingNsPerStep(
    trees.map((t, j) => ({ label: revs[j]!, car: t.car('corvette') })),
    controls,
    DT_S,
    100_000,
    10,
  );
  const width = Math.max(...revs.map((r) => r.length));
  console.log(`default car, mixed drive, best of 10 alternating rounds (node ${process.version})`);
  revs.forEach((rev, j) => {
    const ratio = ns[j]! / ns[0]!;
    console.log(`${rev.padEnd(width)}  ${ns[j]!.toFixed(0).padStart(5)} ns  ${ratio.toFixed(2)} ×`);
  });
} finally {
  for (const dir of dirs) {
    execFileSync('git', ['-C', repo, 'worktree', 'remove', '--force', dir], { stdio: 'ignore' });
  }
}
