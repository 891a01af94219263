/**
 * The determinism drives in QuickJS (quickjs-emscripten: Fabrice Bellard's interpreter compiled
 * to WebAssembly, run inside Node): another engine's parser, number formatting and arithmetic,
 * with no JIT, so nothing of V8 is shared but the CPU's IEEE 754 operations. The bundle of
 * src/sim/determinism-drives.ts must give the pinned digests. About 13 s on a 2.1 GHz core.
 */
import { getQuickJS } from 'quickjs-emscripten';
import { describe, expect, it } from 'vitest';
import { DIGESTS_EXPRESSION, driveBundle } from './drive-bundle';
import { EXPECTED_DIGESTS } from './expected-digests';

/** Evaluates `code` as a classic script in a fresh QuickJS context; returns its string value. */
async function evalInQuickJS(code: string): Promise<string> {
  const quickjs = await getQuickJS();
  const vm = quickjs.newContext();
  try {
    const handle = vm.unwrapResult(vm.evalCode(code, 'determinism-drives.js'));
    try {
      return vm.getString(handle);
    } finally {
      handle.dispose();
    }
  } finally {
    vm.dispose();
  }
}

describe('determinism drives in QuickJS', () => {
  it('run in another engine: not V8', async () => {
    // V8 has Error.captureStackTrace; QuickJS has not. A test that ran in Node's own engine by
    // mistake would fail here, not pass for the wrong reason.
    expect(await evalInQuickJS('String(typeof Error.captureStackTrace)')).toBe('undefined');
  });

  it('give the pinned digest for every drive', async () => {
    const digests = JSON.parse(
      await evalInQuickJS(`${await driveBundle()}\n;${DIGESTS_EXPRESSION}`),
    ) as unknown;
    expect(digests).toEqual(EXPECTED_DIGESTS);
  }, 180_000);
});
