/**
 * The lessons (issue 24) on the built page, in headless Chromium, on a desktop (1400 × 900,
 * keys) and on a phone (390 × 844, touch):
 *  - a link (`#lesson=weight-transfer`, `#…&lesson=basic`) opens its lesson, the formula typeset;
 *  - Play the demonstration plays it in the replay (the phone jumps to its end with the bar's ▶|),
 *    the lesson's chart highlighted; the two numbers, from the hook's `state()` and from the
 *    panel, are what `npm run sim -- --lesson <id> SETUP.json` prints for the page's setup
 *    (within the tolerance, and in fact exactly);
 *  - "Now you" on `basic` (reach 20 m/s, then stop) driven with the keys on the desktop and with
 *    the touch buttons on the phone: the lesson is marked done, and still is after a reload
 *    (local storage);
 *  - axe-core finds no violation with the lesson panel open; on the phone the panel keeps clear
 *    of the view's touch buttons and the page stays on the view.
 * Screenshots go to test-results/ (lessons-desktop*.png, lessons-phone*.png).
 */
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { CDPSession, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { LessonState } from '../../src/ui/lessons/lesson-session';
import { sim } from '../cli/sim-helpers';
import {
  type DeviceOptions,
  type Session,
  axeViolations,
  browserAvailability,
  closeHelp,
  overlaps,
  resultPath,
  startSession,
  until,
  wait,
  watchErrors,
} from './harness';

const { available } = browserAvailability();

type State = LessonState & { open: boolean };

const state = (page: Page): Promise<State> =>
  page.evaluate(() => window.__sandbox!.lessons!.state());

/** Opens the built page at `hash` (a link), waits until the charts are up, closes the help. */
async function openAt(
  hash: string,
  viewport: { width: number; height: number },
  device?: DeviceOptions,
): Promise<{ session: Session; page: Page; errors: string[] }> {
  const session = await startSession(viewport, device);
  try {
    const page = session.context.pages()[0] ?? (await session.context.newPage());
    const errors = watchErrors(page);
    await page.goto(`${session.url}${hash}`, { waitUntil: 'load' });
    await until(page, 'h.telemetry.mounted && h.frameStats().frames > 5', 30_000);
    await closeHelp(page);
    return { session, page, errors };
  } catch (e) {
    await session.close();
    throw e;
  }
}

/** What the CLI prints for lesson `id` on the page's setup now. */
async function cliLesson(page: Page, id: string) {
  const setup = await page.evaluate(() => window.__sandbox!.setup.current());
  const dir = mkdtempSync(join(tmpdir(), 'lesson-e2e-'));
  try {
    const file = join(dir, 'setup.json');
    writeFileSync(file, JSON.stringify(setup));
    const r = sim('--lesson', id, file);
    expect(r.code, r.err).toBe(0);
    return JSON.parse(r.out) as {
      preset: string;
      prediction: { value: number; unit: string };
      measured: { value: number; unit: string };
      tolerance: { value: number; why: string };
      passed: boolean;
    };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The two numbers as the panel shows them: their text and the full value it keeps. */
async function shownNumbers(page: Page) {
  const read = (role: string) =>
    page.locator(`#lessons [data-role="${role}"]`).evaluate((el) => ({
      text: el.textContent ?? '',
      value: Number((el as HTMLElement).dataset.value),
    }));
  return { prediction: await read('prediction'), measured: await read('measured') };
}

/**
 * The page's numbers against the CLI's for the same setup: within the tolerance (the CLI's own
 * judgement), and the same run, so the same numbers; the panel shows them (rounded).
 */
async function expectCliNumbers(
  page: Page,
  id: string,
  cli: Awaited<ReturnType<typeof cliLesson>>,
) {
  const s = await state(page);
  expect(s.id).toBe(id);
  expect(s.passed).toBe(true);
  expect(cli.passed).toBe(true);
  expect(s.prediction!.unit).toBe(cli.prediction.unit);
  expect(Math.abs(s.prediction!.value - cli.prediction.value)).toBeLessThanOrEqual(
    cli.tolerance.value,
  );
  expect(Math.abs(s.measured!.value - cli.measured.value)).toBeLessThanOrEqual(cli.tolerance.value);
  expect(s.prediction!.value).toBe(cli.prediction.value);
  expect(s.measured!.value).toBe(cli.measured.value);
  expect(s.tolerance!.value).toBe(cli.tolerance.value);
  const shown = await shownNumbers(page);
  expect(shown.prediction.value).toBe(cli.prediction.value);
  expect(shown.measured.value).toBe(cli.measured.value);
  for (const n of [shown.prediction, shown.measured]) {
    const v = Number.parseFloat(n.text);
    expect(Math.abs(v - n.value)).toBeLessThanOrEqual(Math.abs(n.value) * 1e-3 + 1e-4);
  }
  await expect(page.locator('#lessons .lsn-verdict').textContent()).resolves.toMatch(/^They agree/);
}

describe.skipIf(!available)('lessons on a desktop (keys)', () => {
  let session: Session;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    ({ session, page, errors } = await openAt('#lesson=weight-transfer', {
      width: 1400,
      height: 900,
    }));
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('a link opens its lesson: text, the formula typeset, no violations', async () => {
    await until(page, "h.lessons.state().id === 'weight-transfer'", 20_000);
    expect(await state(page)).toMatchObject({ step: 'intro', open: true, prediction: null });
    const panel = page.getByRole('region', { name: 'Lessons' });
    await expect(panel.isVisible()).resolves.toBe(true);
    await expect(
      panel.getByRole('heading', { name: 'Weight transfer under braking' }).isVisible(),
    ).resolves.toBe(true);
    await until(page, "document.querySelector('#lessons .lsn-formula .katex') !== null");
    expect(await page.locator('#lessons .katex-error').count()).toBe(0);
    expect(page.url()).toMatch(/#lesson=weight-transfer$/);
    expect(await axeViolations(page)).toEqual([]);
  });

  it('plays the demonstration in the replay; the numbers are the CLI’s', async () => {
    const cli = await cliLesson(page, 'weight-transfer');
    await page.getByRole('button', { name: 'Play the demonstration' }).click();
    await until(page, "h.lessons.state().step === 'demo' && h.replay.mode === 'replay'");
    expect(await page.evaluate(() => window.__sandbox!.replay.playing)).toBe(true);
    // The chart to watch is highlighted.
    await until(
      page,
      "document.querySelector('.tm-chart[data-chart=\"weight\"]')?.classList.contains('tm-focus') === true",
    );
    // 2 s of demonstration at 1×.
    await until(page, "h.lessons.state().step === 'question'", 20_000);
    const r = await page.evaluate(() => window.__sandbox!.replay);
    expect(r.stepIndex).toBe(2000);
    await expectCliNumbers(page, 'weight-transfer', cli);
    expect(page.url()).toContain('lesson=weight-transfer');
    await page.locator('#lessons .lsn-question').scrollIntoViewIfNeeded();
    await wait(300);
    await page.screenshot({ path: resultPath('lessons-desktop.png') });
    expect(await axeViolations(page)).toEqual([]);
  });

  it('basic from the list: its numbers, then the task driven with the keys, marked done', async () => {
    await page.getByRole('button', { name: 'All lessons' }).click();
    await page.locator('#lessons button[data-lesson="basic"]').click();
    await until(page, "h.lessons.state().id === 'basic'");
    const cli = await cliLesson(page, 'basic');
    await page.getByRole('button', { name: 'Play the demonstration' }).click();
    await until(page, "h.lessons.state().step === 'question'", 20_000);
    await expectCliNumbers(page, 'basic', cli);

    await page.getByRole('button', { name: 'Drive it' }).click();
    await until(page, "h.replay.mode === 'live' && !h.paused && h.speedMps === 0");
    await until(page, "h.lessons.state().step === 'task'");
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 20.5', 30_000);
    await page.keyboard.up('ArrowUp');
    await page.keyboard.down('ArrowDown');
    await until(page, 'h.speedMps < 0.2', 30_000);
    await page.keyboard.up('ArrowDown');
    await until(page, "h.lessons.state().step === 'done'", 10_000);
    expect((await state(page)).done).toBe(true);
    await expect(page.locator('#lessons .lsn-task-state').textContent()).resolves.toBe('Done ✓');
    await page.locator('#lessons .lsn-task').scrollIntoViewIfNeeded();
    await wait(300);
    await page.screenshot({ path: resultPath('lessons-desktop-done.png') });
    await page.getByRole('button', { name: 'All lessons' }).click();
    await expect(
      page.locator('#lessons button[data-lesson="basic"] .lsn-mark').textContent(),
    ).resolves.toBe('✓ done');
    await page.screenshot({ path: resultPath('lessons-desktop-list.png') });
    expect(await axeViolations(page)).toEqual([]);
  });

  it('still done after a reload (local storage)', async () => {
    await page.reload({ waitUntil: 'load' });
    await until(page, 'h.telemetry.mounted && h.frameStats().frames > 5', 30_000);
    await closeHelp(page);
    const list = await page.evaluate(() => window.__sandbox!.lessons!.list());
    expect(list.filter((l) => l.done).map((l) => l.id)).toEqual(['basic']);
    await page
      .getByRole('toolbar', { name: 'Replay' })
      .getByRole('button', { name: 'Lessons' })
      .first()
      .click();
    await until(page, 'h.lessons.state().open');
    await expect(
      page.locator('#lessons button[data-lesson="basic"] .lsn-mark').textContent(),
    ).resolves.toBe('✓ done');
  });

  it('logged no console errors, page errors or failed requests', () => {
    expect(errors).toEqual([]);
  });
});

/** Touches on the touch buttons through CDP (real multi-touch pointer events). */
class Fingers {
  constructor(
    private readonly cdp: CDPSession,
    private readonly page: Page,
  ) {}

  /** Holds the touch button `name` down until `pred` holds, then lifts the finger. */
  async hold(name: string, pred: string, timeoutMs = 30_000): Promise<void> {
    const r = (await this.page.evaluate(() => window.__sandbox!.layout())).touch[name];
    if (!r) throw new Error(`no touch button ${name}`);
    const p = { x: r.x + r.width / 2, y: r.y + r.height / 2, id: 1 };
    await this.cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [p] });
    try {
      await until(this.page, pred, timeoutMs);
    } finally {
      await this.cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [p] });
    }
  }
}

describe.skipIf(!available)('lessons on a phone (390 × 844, touch)', () => {
  let session: Session;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    ({ session, page, errors } = await openAt(
      '#v=1&preset=hatchback&lesson=basic',
      { width: 390, height: 844 },
      { hasTouch: true, isMobile: true, deviceScaleFactor: 2 },
    ));
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('a link opens the lesson as a sheet below the view, clear of the touch buttons', async () => {
    await until(page, "h.lessons.state().id === 'basic' && h.touchShown", 20_000);
    expect(await page.evaluate(() => window.__sandbox!.setup.current()!.preset)).toBe('hatchback');
    await page.evaluate(() => window.scrollTo(0, 0));
    const sheet = (await page.locator('#lessons').boundingBox())!;
    expect(sheet.x).toBeCloseTo(0, 0);
    expect(sheet.width).toBeCloseTo(390, 0);
    expect(sheet.y + sheet.height).toBeCloseTo(844, 0);
    const l = await page.evaluate(() => window.__sandbox!.layout());
    for (const [name, r] of Object.entries(l.touch)) expect(overlaps(r, sheet), name).toBe(false);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
      390,
    );
    expect(await axeViolations(page)).toEqual([]);
  });

  it('plays it (▶| to its end in the replay bar); the numbers are the CLI’s; the page stays on the view', async () => {
    const cli = await cliLesson(page, 'basic');
    expect(cli.preset).toBe('hatchback');
    await page.getByRole('button', { name: 'Play the demonstration' }).tap();
    await until(page, "h.lessons.state().step === 'demo' && h.replay.mode === 'replay'");
    await page
      .getByRole('toolbar', { name: 'Replay' })
      .getByRole('button', { name: 'Jump to end' })
      .tap();
    await until(page, "h.lessons.state().step === 'question'", 20_000);
    await expectCliNumbers(page, 'basic', cli);
    // The highlight did not scroll the page away from the car.
    expect(await page.evaluate(() => window.scrollY)).toBe(0);
    await page.locator('#lessons .lsn-question').scrollIntoViewIfNeeded();
    await page.evaluate(() => window.scrollTo(0, 0));
    await wait(300);
    await page.screenshot({ path: resultPath('lessons-phone.png') });
    expect(await axeViolations(page)).toEqual([]);
  });

  it('the task driven with the touch buttons: done, and still done after a reload', async () => {
    await page.getByRole('button', { name: 'Drive it' }).tap();
    await until(page, "h.replay.mode === 'live' && !h.paused && h.speedMps === 0");
    await until(page, "h.lessons.state().step === 'task'");
    const cdp = await page.context().newCDPSession(page);
    const fingers = new Fingers(cdp, page);
    await fingers.hold('Throttle', 'h.speedMps > 20.5');
    await fingers.hold('Brake', 'h.speedMps < 0.2');
    await until(page, "h.lessons.state().step === 'done'", 10_000);
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.locator('#lessons .lsn-task').scrollIntoViewIfNeeded();
    await page.evaluate(() => window.scrollTo(0, 0));
    await wait(300);
    await page.screenshot({ path: resultPath('lessons-phone-done.png') });
    await page.reload({ waitUntil: 'load' });
    await until(page, "h.telemetry.mounted && h.lessons.state().id === 'basic'", 30_000);
    expect((await state(page)).done).toBe(true);
    await expect(page.locator('#lessons .lsn-badge').isVisible()).resolves.toBe(true);
  });

  it('logged no console errors, page errors or failed requests', () => {
    expect(errors).toEqual([]);
  });
});
