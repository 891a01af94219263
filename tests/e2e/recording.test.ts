/**
 * A drive on the page is a scenario the simulator reproduces bit for bit: drive with the keys
 * in headless Chromium (throttle, steering both ways, a shift, braking), pause, take the
 * recording from the hook (`run.scenario()`), run it through the runner the CLI uses, and get
 * the page's final position and heading exactly (the same bits: docs/model.md#determinism).
 */
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { runScenario } from '../../packages/car-physics-engine/src/sim/runner';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';
import { type Session, browserAvailability, openPage, until, wait } from './harness';

const { available } = browserAvailability();

describe.skipIf(!available)('a recorded drive', () => {
  let session: Session;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    ({ session, page, errors } = await openPage({ width: 1280, height: 720 }, undefined, {
      ready: 'h.frameStats().frames > 5',
    }));
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('runs through the simulator to the page’s final position and heading', async () => {
    await page.keyboard.press('r');
    await until(page, 'h.speedMps === 0');
    await page.keyboard.down('ArrowUp');
    await wait(1200);
    await page.keyboard.down('ArrowLeft');
    await wait(500);
    await page.keyboard.up('ArrowLeft');
    await page.keyboard.press('e');
    await page.keyboard.down('ArrowRight');
    await wait(400);
    await page.keyboard.up('ArrowRight');
    await page.keyboard.up('ArrowUp');
    await page.keyboard.down('ArrowDown');
    await wait(500);
    await page.keyboard.up('ArrowDown');
    await page.keyboard.press('p');
    await until(page, 'h.paused');
    const { scenario, x, y, heading, t } = await page.evaluate(() => {
      const h = window.__sandbox!;
      return {
        scenario: h.run.scenario(),
        x: h.xM,
        y: h.yM,
        heading: h.headingRad,
        t: h.timeS,
      };
    });
    expect(scenario.duration).toBeGreaterThan(2);
    expect(scenario.controls.some((e) => e.gear !== undefined)).toBe(true);
    // The page moved: a real drive, not a car at rest.
    // The page's first recording starts from a pose (a setup change mid-drive gives a snapshot).
    if (!('x' in scenario.initial)) throw new Error('the first recording has no pose');
    expect(Math.hypot(x - scenario.initial.x, y - scenario.initial.y)).toBeGreaterThan(5);
    const run = runScenario(parseScenario(JSON.parse(JSON.stringify(scenario))), 1, () => {});
    expect(run.state.timeS).toBeCloseTo(t, 6);
    expect(run.state.xM).toBe(x);
    expect(run.state.yM).toBe(y);
    expect(run.state.headingRad).toBe(heading);
    await page.keyboard.press('p');
    expect(errors).toEqual([]);
  }, 60_000);
});
