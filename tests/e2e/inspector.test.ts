/**
 * The equation inspector (issue 22) on the built page, in headless Chromium, on a desktop
 * (1400 × 900) and on a phone (390 × 844, touch): before it first opens the page has loaded
 * nothing of it (no KaTeX script, stylesheet or font among the resources, no typeset formula);
 * drive, pause, open it (the Inspect button), and `window.__sandbox.inspect()` gives the moment
 * of the last step: stages with formulas, the front-left load's result equal to the hook's
 * `channel('loadFL')`, formulas typeset by KaTeX; a mouse over a time chart moves the charts'
 * cursor and the moment follows it (its loadFL the recorded telemetry's at that time), back to
 * the paused step when the cursor leaves; a number's button highlights its series; the replay's
 * step is shown in a replay; axe-core finds no violation with the inspector open; on the phone
 * the panel is a bottom sheet and no formula widens the page. Screenshots go to test-results/
 * (inspector-desktop.png, inspector-phone.png).
 */
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { InspectMoment } from '../../src/inspect/types';
import {
  type Session,
  axeViolations,
  browserAvailability,
  openPage,
  resultPath,
  until,
  wait,
} from './harness';

const { available } = browserAvailability();

const inspect = (page: Page): Promise<InspectMoment | null> =>
  page.evaluate(() => window.__sandbox!.inspect());

/** Every resource the page has fetched so far (scripts, stylesheets, fonts), by URL. */
const resources = (page: Page): Promise<string[]> =>
  page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));

/** What belongs to the inspector's lazy part: its chunk, KaTeX's stylesheet and fonts. */
const INSPECTOR_ASSET = /katex|inspector-panel/i;

/** Drives for a little over 2 s: full throttle, then a left turn. */
async function drive(page: Page): Promise<void> {
  await page.keyboard.press('r');
  await until(page, "h.speedMps === 0 && h.replay.mode === 'live'");
  const t0 = (await page.evaluate(() => window.__sandbox!.timeS)) as number;
  await page.keyboard.down('ArrowUp');
  await until(page, `h.timeS > ${t0} + 1.2`);
  await page.keyboard.down('ArrowLeft');
  await until(page, `h.timeS > ${t0} + 2.2`);
  await page.keyboard.up('ArrowLeft');
  await page.keyboard.up('ArrowUp');
}

/** The formula of a result key in a moment. */
function formulaOf(m: InspectMoment, key: string) {
  for (const s of m.stages) for (const f of s.formulas) if (f.result.key === key) return f;
  return undefined;
}

/** The shape every moment has: stages with formulas, each complete. */
function expectMoment(m: InspectMoment | null): asserts m is InspectMoment {
  expect(m).not.toBeNull();
  const ms = m!;
  expect(ms.stages.length).toBeGreaterThan(8);
  const formulas = ms.stages.flatMap((s) => s.formulas);
  expect(formulas.length).toBeGreaterThan(40);
  for (const s of ms.stages) {
    expect(typeof s.id).toBe('string');
    expect(typeof s.chapter).toBe('string');
    expect(typeof s.active).toBe('boolean');
  }
  for (const f of formulas) {
    expect(f.tex.length).toBeGreaterThan(0);
    expect(f.expr.length).toBeGreaterThan(0);
    expect(Number.isFinite(f.result.value)).toBe(true);
    expect(f.terms.length).toBeGreaterThan(0);
  }
}

/** The recorded telemetry's value of `channel` in the sample at `timeS` (the CSV export). */
async function recordedAt(page: Page, channel: string, timeS: number): Promise<number> {
  const csv = await page.evaluate(() => window.__sandbox!.telemetry.exportCsv());
  const [head, ...rows] = csv.trim().split('\n');
  const names = head!.split(',');
  const ti = names.indexOf('t');
  const ci = names.indexOf(channel);
  let best = rows[0]!.split(',');
  for (const r of rows) {
    const c = r.split(',');
    if (Math.abs(Number(c[ti]) - timeS) < Math.abs(Number(best[ti]) - timeS)) best = c;
  }
  // The moment is the step that ended at the sample's time, re-simulated bit for bit.
  expect(Number(best[ti])).toBe(timeS);
  return Number(best[ci]);
}

/**
 * Puts the mouse over the slip chart's plot at `fx` of its width; returns the moment then.
 *
 * uPlot keeps the plot's page rectangle and forgets it on the window's scroll event, which the
 * browser dispatches at its next frame: a mouse move that arrives between a scroll and that
 * frame is placed with the old rectangle (a CI run under load hovered off the plot that way and
 * waited in vain). So the scroll settles for two frames before the move, and a move that brings
 * no new moment within a second is made again one pixel over, as a hand on a mouse would.
 */
async function hoverSlip(page: Page, fx: number, before: number): Promise<InspectMoment> {
  const over = page.locator('.tm-chart[data-chart="slip"] .u-over');
  // On a phone the chart is below the view, under the sheet: scroll it to the top of the screen.
  await over.evaluate(async (el) => {
    el.scrollIntoView({ block: 'start' });
    for (let i = 0; i < 2; i++) await new Promise((r) => requestAnimationFrame(r));
  });
  const followed = `(h.inspect()?.timeS ?? ${before}) !== ${before}`;
  for (let attempt = 0; ; attempt++) {
    const box = (await over.boundingBox())!;
    // The plot's upper part: on a phone the sheet covers the lower part of the screen.
    await page.mouse.move(box.x + box.width * fx + attempt, box.y + Math.min(box.height / 4, 24), {
      steps: 4,
    });
    try {
      await until(page, followed, attempt < 9 ? 1_000 : 20_000);
      break;
    } catch (e) {
      if (attempt >= 9) throw e;
    }
  }
  return (await inspect(page))!;
}

/**
 * The checks both viewports share: the page has not loaded the inspector, the paused moment
 * after a drive, KaTeX loaded now, the cursor followed.
 */
async function openAndFollow(page: Page, tap: boolean): Promise<void> {
  const before = await resources(page);
  expect(before.filter((u) => INSPECTOR_ASSET.test(u))).toEqual([]);
  expect(await page.evaluate(() => document.querySelectorAll('.katex').length)).toBe(0);
  expect(await inspect(page)).toBeNull();

  await drive(page);
  await page.keyboard.press('p');
  await until(page, 'h.paused');
  const button = page
    .getByRole('toolbar', { name: 'Replay' })
    .getByRole('button', { name: 'Inspect', exact: true });
  if (tap) await button.tap();
  else await button.click();
  await until(page, 'h.inspect() !== null', 20_000);
  const m = await inspect(page);
  expectMoment(m);
  const now = await page.evaluate(() => ({
    t: window.__sandbox!.timeS,
    loadFL: window.__sandbox!.channel('loadFL'),
    slipRatioRL: window.__sandbox!.channel('slipRatioRL'),
    accelLong: window.__sandbox!.channel('accelLong'),
  }));
  expect(m.timeS).toBe(now.t);
  expect(formulaOf(m, 'loadFL')!.result.value).toBe(now.loadFL);
  expect(formulaOf(m, 'slipRatioRL')!.result.value).toBe(now.slipRatioRL);
  expect(formulaOf(m, 'accelLong')!.result.value).toBe(now.accelLong);

  // KaTeX came with the opening: its stylesheet and fonts, the formulas in sight typeset.
  const after = await resources(page);
  const added = after.filter((u) => !before.includes(u));
  expect(added.some((u) => /inspector-panel.*\.js$/.test(u))).toBe(true);
  expect(added.some((u) => /\.css$/.test(u))).toBe(true);
  await until(page, "document.querySelectorAll('#inspector .insp-tex .katex').length >= 8");
  expect(await page.locator('#inspector .katex-error').count()).toBe(0);

  // The charts' cursor: the moment follows it, at the recorded telemetry's numbers.
  const pausedT = m.timeS;
  const a = await hoverSlip(page, 0.3, pausedT);
  expect(a.timeS).toBeLessThan(pausedT);
  expect(formulaOf(a, 'loadFL')!.result.value).toBe(await recordedAt(page, 'loadFL', a.timeS));
  const b = await hoverSlip(page, 0.15, a.timeS);
  expect(b.timeS).toBeLessThan(a.timeS);
  expectMoment(b);
  // Off the charts: the paused step again.
  await page.mouse.move(2, 2);
  await until(page, `h.inspect()?.timeS === ${pausedT}`);
}

describe.skipIf(!available)('the equation inspector on a desktop', () => {
  let session: Session;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    ({ session, page, errors } = await openPage({ width: 1400, height: 900 }, undefined, {
      ready: 'h.telemetry.mounted && h.frameStats().frames > 5',
    }));
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('loads nothing until opened; the paused step’s numbers; follows the charts’ cursor', async () => {
    await page.locator('#view-canvas').click({ position: { x: 200, y: 300 } });
    await openAndFollow(page, false);
  });

  it('a number’s button highlights its series in the charts', async () => {
    const term = page.locator('#inspector button.insp-term[data-key="loadFL"]').first();
    await term.scrollIntoViewIfNeeded();
    await term.click();
    await expect(term.getAttribute('aria-pressed')).resolves.toBe('true');
    const fig = page.locator('.tm-chart[data-chart="weight"]');
    await expect(fig.evaluate((el) => el.classList.contains('tm-focus'))).resolves.toBe(true);
    // A second press clears it.
    await term.click();
    await expect(fig.evaluate((el) => el.classList.contains('tm-focus'))).resolves.toBe(false);
    await term.click();
  });

  it('has no accessibility violations with the inspector open; screenshot', async () => {
    await page.locator('#inspector .insp-body').evaluate((el) => el.scrollTo(0, 0));
    await wait(300);
    await page.screenshot({ path: resultPath('inspector-desktop.png') });
    expect(await axeViolations(page)).toEqual([]);
  });

  it('in a replay, shows the replay’s step; X and Esc close and open it', async () => {
    await page.keyboard.press('Escape');
    await until(page, 'h.inspect() === null');
    await page
      .getByRole('toolbar', { name: 'Replay' })
      .getByRole('button', { name: 'Replay', exact: true })
      .click();
    await until(page, "h.replay.mode === 'replay' && h.paused");
    await page
      .getByRole('toolbar', { name: 'Replay' })
      .getByRole('button', { name: 'Jump to start' })
      .click();
    await until(page, 'h.replay.stepIndex === 0');
    // Step forward a few frames (1/60 s each): the moment is the replay's step.
    await page.keyboard.press('x');
    await until(page, "document.querySelector('#inspector .insp-empty')?.hidden === false");
    expect(await inspect(page)).toBeNull();
    for (let k = 0; k < 30; k++) await page.keyboard.press('Period');
    await until(page, 'h.replay.stepIndex >= 500');
    await until(page, `h.inspect()?.timeS === h.timeS`);
    const m = (await inspect(page))!;
    const loadFL = await page.evaluate(() => window.__sandbox!.channel('loadFL'));
    expect(formulaOf(m, 'loadFL')!.result.value).toBe(loadFL);
    await page.keyboard.press('x');
    await until(page, 'h.inspect() === null');
  });

  it('logged no console errors, page errors or failed requests', () => {
    expect(errors).toEqual([]);
  });
});

describe.skipIf(!available)('the equation inspector on a phone (390 × 844, touch)', () => {
  let session: Session;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    ({ session, page, errors } = await openPage(
      { width: 390, height: 844 },
      { hasTouch: true, isMobile: true, deviceScaleFactor: 3 },
      { ready: 'h.telemetry.mounted && h.frameStats().frames > 5' },
    ));
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('a bottom sheet: the paused step’s numbers; follows the charts’ cursor', async () => {
    await page.evaluate(() => window.scrollTo(0, 0));
    await openAndFollow(page, true);
  });

  it('the sheet fits the screen and no formula widens the page; screenshot', async () => {
    const sheet = (await page.locator('#inspector').boundingBox())!;
    expect(sheet.x).toBeCloseTo(0, 0);
    expect(sheet.width).toBeCloseTo(390, 0);
    expect(sheet.y + sheet.height).toBeCloseTo(844, 0);
    expect(sheet.height).toBeLessThan(844 * 0.7);
    const widths = await page.evaluate(() => ({
      page: document.documentElement.scrollWidth,
      boxes: Array.from(document.querySelectorAll<HTMLElement>('#inspector .insp-tex')).map(
        (el) => ({
          right: el.getBoundingClientRect().right,
          scroll: el.scrollWidth,
          client: el.clientWidth,
        }),
      ),
    }));
    expect(widths.page).toBeLessThanOrEqual(390);
    for (const b of widths.boxes) expect(b.right).toBeLessThanOrEqual(390);
    // The long ones scroll inside their box.
    expect(widths.boxes.some((b) => b.scroll > b.client)).toBe(true);
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.locator('#inspector .insp-body').evaluate((el) => el.scrollTo(0, 0));
    await wait(300);
    await page.screenshot({ path: resultPath('inspector-phone.png') });
  });

  it('has no accessibility violations with the inspector open', async () => {
    expect(await axeViolations(page)).toEqual([]);
  });

  it('logged no console errors, page errors or failed requests', () => {
    expect(errors).toEqual([]);
  });
});
