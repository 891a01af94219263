/**
 * The determinism drives in Debian's headless Chromium (playwright-core, the e2e tests' flags):
 * the browser's V8, built by Debian with its own compiler and flags, not Node's. The bundle of
 * src/sim/determinism-drives.ts, run in a blank page, must give the pinned digests.
 *
 * Without Chromium at $CHROMIUM_PATH the test is skipped, unless CI=true, where it fails.
 */
import { type Browser, chromium } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { CHROMIUM_ARGS, CHROMIUM_PATH, browserAvailability } from '../e2e/harness';
import { DIGESTS_EXPRESSION, driveBundle } from './drive-bundle';
import { EXPECTED_DIGESTS } from './expected-digests';

const { available, required } = browserAvailability();

describe.runIf(!available && required)('determinism drives in Chromium under CI', () => {
  it(`need Chromium at ${CHROMIUM_PATH}`, () => {
    throw new Error(`CI=true but no Chromium at ${CHROMIUM_PATH} (apt-get install -y chromium).`);
  });
});

describe.skipIf(!available)('determinism drives in Chromium', () => {
  let browser: Browser;

  beforeAll(async () => {
    browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
  }, 60_000);

  afterAll(async () => {
    await browser?.close();
  });

  it('give the pinned digest for every drive', async () => {
    expect(browser.version()).toMatch(/^\d+\./);
    const page = await browser.newPage();
    await page.addScriptTag({ content: await driveBundle() });
    const digests = JSON.parse(await page.evaluate<string>(DIGESTS_EXPRESSION)) as unknown;
    expect(digests).toEqual(EXPECTED_DIGESTS);
  }, 60_000);
});
