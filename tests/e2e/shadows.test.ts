/**
 * Shadow cars in headless Chromium: a link with `shadow=corvette` (the default preset, the
 * driver's own setup) and `shadow=hatchback`; a keyboard drive; the same-setup shadow is
 * exactly where the driver is (===), the hatchback more than a metre away, also after the
 * replay jumped to the start and played (the shadows follow its seeks); one added with the
 * button and one removed with its Remove button, the fragment listing them; the comparison
 * charts' lines; screenshots on a desktop and a phone viewport.
 */
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_PRESET } from '../../packages/car-physics-engine/src/physics/presets';
import {
  type Session,
  axeViolations,
  browserAvailability,
  closeHelp,
  openPage,
  resultPath,
  until,
  wait,
} from './harness';

const { available } = browserAvailability();
const OTHER = 'hatchback';

describe.skipIf(!available)('shadow cars', () => {
  let session: Session;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    ({ session, page, errors } = await openPage({ width: 1400, height: 900 }));
    // Open the comparison link as a fresh load. Not by a fragment change and a reload: the
    // open page answers the change by adding the shadows one by one, each rewriting the
    // address, and a reload that the browser takes between two of those rewrites loads the
    // link with one shadow (it happened in CI: `#shadow=corvette`, one shadow).
    await page.goto('about:blank');
    await page.goto(`${session.url}#shadow=${DEFAULT_PRESET}&shadow=${OTHER}`, {
      waitUntil: 'load',
    });
    try {
      await until(page, 'h.frameStats().frames > 5 && h.shadows.length === 2', 30_000);
    } catch (e) {
      // Say what the page had instead (frames drawn, shadows, address, errors).
      const seen = await page.evaluate(() => ({
        frames: window.__sandbox?.frameStats().frames,
        shadows: window.__sandbox?.shadows.map((x) => x.label),
        href: location.href,
      }));
      throw new Error(`${String(e)}; the page had ${JSON.stringify(seen)}, errors ${errors}`, {
        cause: e,
      });
    }
    await closeHelp(page);
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('drives the driver’s inputs: the same setup exactly on the driver, another preset apart', async () => {
    const labels = await page.evaluate(() => window.__sandbox!.shadows.map((s) => s.label));
    expect(labels).toEqual([DEFAULT_PRESET, OTHER]);
    await page.locator('#view-canvas').focus();
    // A reset: the recording (and the shadows) start with the drive.
    await page.keyboard.press('r');
    await until(page, 'h.speedMps === 0 && h.run.durationS < 0.5');
    // Timed in simulated seconds (a busy machine runs the page slower, not differently).
    const t0 = await page.evaluate(() => window.__sandbox!.timeS);
    const until_ = (dt: number) => until(page, `h.timeS > ${t0 + dt}`, 30_000);
    await page.keyboard.down('ArrowUp');
    await until_(1.5);
    await page.keyboard.down('ArrowLeft');
    await until_(2.1);
    await page.keyboard.up('ArrowLeft');
    await page.keyboard.down('ArrowRight');
    await until_(2.5);
    await page.keyboard.up('ArrowRight');
    await until_(3.3);
    await page.keyboard.up('ArrowUp');
    await page.keyboard.press('p');
    await until(page, 'h.paused');
    const got = await page.evaluate(() => {
      const h = window.__sandbox!;
      return { x: h.xM, y: h.yM, heading: h.headingRad, shadows: h.shadows };
    });
    const [same, other] = got.shadows;
    expect(Math.hypot(got.x - 4, got.y + 3.5)).toBeGreaterThan(10);
    expect(same!.xM).toBe(got.x);
    expect(same!.yM).toBe(got.y);
    expect(same!.headingRad).toBe(got.heading);
    expect(same!.deltaM).toBeCloseTo(0, 6);
    expect(Math.hypot(other!.xM - got.x, other!.yM - got.y)).toBeGreaterThan(1);
    // The comparison's lines: one per shadow, the hatchback behind or ahead by some metres.
    await until(page, `document.querySelectorAll('.compare-lines p').length === 2`);
    const lines = await page.locator('.compare-lines p').allTextContents();
    expect(lines[0]).toMatch(new RegExp(`^${DEFAULT_PRESET}: [+−]0\\.0 m`));
    expect(lines[1]).toMatch(
      new RegExp(`^${OTHER}: [+−]\\d+\\.\\d m, [+−]\\d+\\.\\d\\d s at \\d+\\.\\d s$`),
    );
    await page.screenshot({ path: resultPath('shadows-desktop.png') });
    await page
      .locator('.shadow-cars')
      .screenshot({ path: resultPath('shadows-panel-desktop.png') });
  }, 60_000);

  it('follows the replay: after a jump to the start and playing, the same setup is still on the driver', async () => {
    await page.getByRole('button', { name: 'Replay', exact: true }).click();
    await until(page, "h.replay.mode === 'replay'");
    await page.getByRole('button', { name: 'Jump to start' }).click();
    await until(page, 'h.replay.stepIndex === 0');
    const start = await page.evaluate(() => window.__sandbox!.shadows.map((s) => s.xM));
    expect(start).toEqual([4, 4]);
    await page.getByRole('button', { name: 'Play' }).click();
    await until(page, 'h.replay.timeS > 3', 30_000);
    await page.getByRole('button', { name: 'Pause' }).click();
    await until(page, 'h.paused');
    const got = await page.evaluate(() => {
      const h = window.__sandbox!;
      return { x: h.xM, y: h.yM, heading: h.headingRad, shadows: h.shadows };
    });
    expect(got.x).toBeGreaterThan(5);
    expect(got.shadows[0]!.xM).toBe(got.x);
    expect(got.shadows[0]!.yM).toBe(got.y);
    expect(got.shadows[0]!.headingRad).toBe(got.heading);
    expect(Math.hypot(got.shadows[1]!.xM - got.x, got.shadows[1]!.yM - got.y)).toBeGreaterThan(0.1);
    await page.getByRole('button', { name: 'Drive from here' }).click();
    await until(page, "h.replay.mode === 'live'");
    await page.keyboard.press('p');
    await until(page, 'h.paused');
  }, 60_000);

  it('adds with the button and removes with a Remove button; the fragment lists them', async () => {
    await page.getByLabel('Setup of the shadow car').selectOption('preset:rally-gravel');
    await page.getByRole('button', { name: 'Add shadow car' }).click();
    await until(page, 'h.shadows.length === 3');
    expect(await page.getByRole('button', { name: 'Add shadow car' }).isDisabled()).toBe(true);
    await expect
      .poll(() => page.evaluate(() => location.hash))
      .toBe(`#shadow=${DEFAULT_PRESET}&shadow=${OTHER}&shadow=rally-gravel`);
    await page.getByRole('button', { name: `Remove ${OTHER}` }).click();
    await until(page, 'h.shadows.length === 2');
    expect(await page.evaluate(() => window.__sandbox!.shadows.map((s) => s.label))).toEqual([
      DEFAULT_PRESET,
      'rally-gravel',
    ]);
    expect(await page.evaluate(() => location.hash)).toBe(
      `#shadow=${DEFAULT_PRESET}&shadow=rally-gravel`,
    );
    expect(await page.getByRole('button', { name: 'Add shadow car' }).isDisabled()).toBe(false);
    // The chart's channel: the rear slip angle.
    await page.getByLabel('Compare channel').selectOption('slipAngleRear');
    await page.keyboard.press('p');
    await page.locator('#view-canvas').focus();
    await page.keyboard.down('ArrowUp');
    await wait(800);
    await page.keyboard.up('ArrowUp');
    // No accessibility violations in the Shadow cars part (axe-core over the page).
    const mine = (await axeViolations(page)).filter((v) =>
      v.targets.some((t) => /shadow|compare/.test(t)),
    );
    expect(mine).toEqual([]);
    await page.setViewportSize({ width: 390, height: 844 });
    await wait(500);
    await page.screenshot({ path: resultPath('shadows-phone.png'), fullPage: true });
    await page.locator('.shadow-cars').screenshot({ path: resultPath('shadows-panel-phone.png') });
    expect(errors).toEqual([]);
  }, 60_000);
});
