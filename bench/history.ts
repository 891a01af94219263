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
import {
  alternatingNsPerStep,
  controlTable,
  loadPhysicsTree,
  type TreeControls,
} from './physics-tree';

const DT_S = 0.001;

/** The bench's mixed drive (bench/bench.ts): launch, corners, braking and coasting, 20 s. */
function mixedDrive(i: number, c: TreeControls): void {
  const t = (i * DT_S) % 20;
  c.throttle = t < 5 ? 1 : t < 9 ? 0.4 : t < 12 ? 0 : t < 16 ? 0.6 : 0;
  c.brake = t >= 9 && t < 12 ? 0.8 : 0;
  c.steer = t < 5 ? 0 : t < 9 ? 0.25 : t < 12 ? 0 : t < 16 ? -0.3 : 0.1;
  c.handbrake = 0;
}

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
