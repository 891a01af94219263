/**
 * The determinism drives in Debian's Firefox ESR (SpiderMonkey), headless, driven by
 * puppeteer-core over WebDriver BiDi: a third JIT with its own compiler, and no browser
 * download (the Debian package). The bundle of src/sim/determinism-drives.ts, run in a blank
 * page, must give the pinned digests.
 *
 * Without Firefox at $FIREFOX_PATH (default /usr/bin/firefox-esr) the test is skipped, unless
 * CI=true, where it fails (.ci/run installs it: apt-get install -y firefox-esr).
 */
import { existsSync } from 'node:fs';
import puppeteer, { type Browser } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { DIGESTS_EXPRESSION, driveBundle } from './drive-bundle';
import { EXPECTED_DIGESTS } from './expected-digests';

/** The browser: $FIREFOX_PATH or Debian's Firefox ESR. */
const FIREFOX_PATH = process.env.FIREFOX_PATH ?? '/usr/bin/firefox-esr';
const available = existsSync(FIREFOX_PATH);
const required = /^(1|true|yes)$/i.test(process.env.CI ?? '');

describe.runIf(!available && required)('determinism drives in Firefox under CI', () => {
  it(`need Firefox at ${FIREFOX_PATH}`, () => {
    throw new Error(`CI=true but no Firefox at ${FIREFOX_PATH} (apt-get install -y firefox-esr).`);
  });
});

describe.skipIf(!available)('determinism drives in Firefox', () => {
  let browser: Browser;

  beforeAll(async () => {
    browser = await puppeteer.launch({
      browser: 'firefox',
      executablePath: FIREFOX_PATH,
      protocol: 'webDriverBiDi',
      headless: true,
    });
  }, 60_000);

  afterAll(async () => {
    await browser?.close();
  });

  it('give the pinned digest for every drive', async () => {
    // Really SpiderMonkey: Firefox names itself, and has its non-standard InternalError.
    expect(await browser.version()).toMatch(/^firefox\//i);
    const page = await browser.newPage();
    await page.addScriptTag({ content: await driveBundle() });
    expect(await page.evaluate('typeof InternalError')).toBe('function');
    const digests = JSON.parse((await page.evaluate(DIGESTS_EXPRESSION)) as string) as unknown;
    expect(digests).toEqual(EXPECTED_DIGESTS);
  }, 60_000);
});
