/**
 * `npm run bench -- --against REV`: this tree's physics step against commit REV's, on the same
 * machine in the same process. REV's physics is checked out into a git worktree (removed
 * afterwards), both are loaded through the same loader (bench/physics-tree.ts), and both run
 * the bench's drives on the default car in alternating rounds. Printed: ns per step of each
 * and the ratio, which is the figure to judge (absolute rates differ from machine to machine).
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { compareTrees, controlTable, loadPhysicsTree, type TreeControls } from './physics-tree';

/** One comparison row: the drive, ns per step here and at REV, and here / REV. */
export interface AgainstRow {
  drive: string;
  nsHere: number;
  nsThere: number;
  ratio: number;
}

/** The checked-out worktree of `rev` (a fresh temporary folder) and how to remove it. */
function worktree(repo: string, rev: string): { dir: string; remove: () => void } {
  const dir = mkdtempSync(join(tmpdir(), 'bench-against-'));
  rmSync(dir, { recursive: true, force: true });
  execFileSync('git', ['-C', repo, 'worktree', 'add', '--detach', '--quiet', dir, rev], {
    stdio: ['ignore', 'ignore', 'inherit'],
  });
  return {
    dir,
    remove: () => {
      execFileSync('git', ['-C', repo, 'worktree', 'remove', '--force', dir], { stdio: 'ignore' });
    },
  };
}

/**
 * Times this tree's step against `rev`'s on each drive (the default car, `presetId`), in
 * alternating rounds of `stepsPerRound` steps, `rounds` of them.
 */
export async function againstCommit(
  rev: string,
  drives: readonly { name: string; script: (i: number, c: TreeControls) => void }[],
  dtS: number,
  stepsPerRound: number,
  rounds: number,
  presetId = 'corvette',
): Promise<AgainstRow[]> {
  const repo = resolve(import.meta.dirname, '..');
  const wt = worktree(repo, rev);
  try {
    const here = await loadPhysicsTree(repo);
    const there = await loadPhysicsTree(wt.dir);
    return drives.map(({ name, script }) => {
      const controls = controlTable(script, 20_000);
      const t = compareTrees(
        here,
        there,
        presetId,
        undefined,
        controls,
        dtS,
        stepsPerRound,
        rounds,
      );
      return { drive: name, nsHere: t.nsA, nsThere: t.nsB, ratio: t.ratio };
    });
  } finally {
    wt.remove();
  }
}
