/**
 * The determinism drives in JavaScriptCore, through Bun (npm @oven/bun-linux-x64, a binary in a
 * registry package: nothing is downloaded at run time). WebKit's engine is the fourth JIT
 * beside V8, SpiderMonkey and QuickJS's interpreter. The bundle of
 * src/sim/determinism-drives.ts, run as a script by Bun in a child process, must give the
 * pinned digests.
 *
 * The package is an optional dependency (it installs only on Linux x64); without it the test is
 * skipped, unless CI=true on Linux x64, where it fails.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ROOT } from '../e2e/harness';
import { DIGESTS_EXPRESSION, driveBundle } from './drive-bundle';
import { EXPECTED_DIGESTS } from './expected-digests';

const BUN_PATH = join(ROOT, 'node_modules/@oven/bun-linux-x64/bin/bun');
const available = existsSync(BUN_PATH);
const required =
  /^(1|true|yes)$/i.test(process.env.CI ?? '') &&
  process.platform === 'linux' &&
  process.arch === 'x64';

describe.runIf(!available && required)('determinism drives in Bun under CI', () => {
  it(`need Bun at ${BUN_PATH}`, () => {
    throw new Error(`CI=true but no Bun at ${BUN_PATH} (npm ci installs @oven/bun-linux-x64).`);
  });
});

describe.skipIf(!available)('determinism drives in Bun (JavaScriptCore)', () => {
  it('give the pinned digest for every drive', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'determinism-bun-'));
    try {
      const script = join(dir, 'drives.js');
      // The engine's name comes back with the digests: a run that was not JSC fails here.
      writeFileSync(
        script,
        `${await driveBundle()}\n;console.log(JSON.stringify({ webkit: process.versions.webkit ?? null, digests: JSON.parse(${DIGESTS_EXPRESSION}) }));\n`,
      );
      const out = execFileSync(BUN_PATH, ['run', script], {
        encoding: 'utf8',
        timeout: 60_000,
      });
      const r = JSON.parse(out) as { webkit: string | null; digests: unknown };
      expect(r.webkit).toMatch(/^[0-9a-f]{7,}$/);
      expect(r.digests).toEqual(EXPECTED_DIGESTS);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }, 60_000);
});
