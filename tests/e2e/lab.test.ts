/**
 * The test-track lab on the built page, in headless Chromium, on a desktop (1400 × 900) and a
 * phone (390 × 844, touch): the "Test-track lab" button opens the dialog; braking and
 * coast-down for two setups run in the worker with the progress bar moving while the page
 * keeps drawing; the table shows measured, theory and difference per setup; a plot is drawn;
 * Cancel stops a long run; axe-core finds no violation. Screenshots go to test-results/.
 */
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import {
  type DeviceOptions,
  type Session,
  axeViolations,
  browserAvailability,
  openPage,
  overlaps,
  resultPath,
  until,
  wait,
} from './harness';

const { available } = browserAvailability();

/** Opens the page (the lab mounted, the help closed) and the lab's dialog. */
async function openLab(
  viewport: { width: number; height: number },
  device?: DeviceOptions,
): Promise<{ session: Session; page: Page; errors: string[] }> {
  const opened = await openPage(viewport, device, { ready: '!!lab && h.frameStats().frames > 5' });
  try {
    const open = opened.page.getByRole('button', { name: 'Test-track lab…' });
    await open.scrollIntoViewIfNeeded();
    await open.click();
    await until(opened.page, 'lab.dialog.open');
  } catch (e) {
    await opened.session.close();
    throw e;
  }
  return opened;
}

/** Unticks every test ("all tests" ticks all first when only some are ticked). */
async function untickAll(page: Page): Promise<void> {
  const all = page.getByRole('dialog', { name: 'Test-track lab' }).getByRole('checkbox', {
    name: 'all tests',
  });
  await all.check();
  await all.uncheck();
}

/** Ticks braking and coast-down only, through the checkboxes. */
async function chooseQuickTests(page: Page): Promise<void> {
  await untickAll(page);
  const dialog = page.getByRole('dialog', { name: 'Test-track lab' });
  await dialog.locator('input[value="braking"]').check();
  await dialog.locator('input[value="coastDown"]').check();
}

/** Runs the chosen tests; returns the progress values seen and the frames drawn meanwhile. */
async function runAndWatch(page: Page): Promise<{ values: number[]; frames: number }> {
  const before = await page.evaluate(() => window.__sandbox!.frameStats().frames);
  await page.getByRole('button', { name: 'Run', exact: true }).click();
  const values: number[] = [];
  for (let i = 0; i < 400; i++) {
    const s = await page.evaluate(() => ({
      v: document.querySelector<HTMLProgressElement>('.lab progress')!.value,
      running: window.__lab!.running,
    }));
    values.push(s.v);
    if (!s.running) break;
    await new Promise((r) => setTimeout(r, 10));
  }
  const after = await page.evaluate(() => window.__sandbox!.frameStats().frames);
  return { values, frames: after - before };
}

describe.skipIf(!available)('the lab on a desktop', () => {
  let session: Session;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    ({ session, page, errors } = await openLab({ width: 1400, height: 900 }));
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('runs braking and coast-down for two setups in the worker, the page drawing on', async () => {
    await chooseQuickTests(page);
    await page.getByRole('combobox', { name: 'Setup 2' }).selectOption('preset:hatchback');
    const { values, frames } = await runAndWatch(page);
    expect(await page.locator('.lab progress').getAttribute('aria-label')).toBe('Lab progress');
    expect(values.at(-1)).toBe(4);
    expect(frames).toBeGreaterThan(0);
    await expect(page.getByRole('status').filter({ hasText: 'Done' }).innerText()).resolves.toBe(
      'Done: 4 runs.',
    );
  });

  it('shows a table per test: measured, theory and difference for each setup', async () => {
    const braking = page.locator('table.lab-table[data-test="braking"]');
    const heads = await braking.locator('thead th').allInnerTexts();
    expect(heads).toEqual(
      expect.arrayContaining(['Current setup', 'Light front-wheel-drive hatchback', 'theory']),
    );
    const row = braking.locator('tr[data-result="stopFrom100M"] td');
    const cells = await row.allInnerTexts();
    expect(cells).toHaveLength(6);
    expect(cells[0]).toMatch(/^\d+\.\d m$/);
    expect(cells[1]).toMatch(/^\d+\.\d m$/);
    expect(cells[2]).toMatch(/%\)$/);
    await expect(page.locator('table.lab-table[data-test="coastDown"]').count()).resolves.toBe(1);
    await page.screenshot({ path: resultPath('lab-desktop-table.png') });
  });

  it('plots the runs, setups overlaid', async () => {
    const plot = page.locator('.lab-plot');
    await plot.scrollIntoViewIfNeeded();
    await expect(plot.count()).resolves.toBe(1);
    const legend = await plot.locator('.u-legend').innerText();
    expect(legend).toContain('Current setup');
    expect(legend).toContain('Light front-wheel-drive hatchback');
    await page.screenshot({ path: resultPath('lab-desktop-plot.png') });
  });

  it('plots the skidpad’s steer against lateral g and the step steer’s yaw rate, overlaid', async () => {
    await untickAll(page);
    const dialog = page.getByRole('dialog', { name: 'Test-track lab' });
    await dialog.locator('input[value="skidpad"]').check();
    await dialog.locator('input[value="stepSteer"]').check();
    const { values } = await runAndWatch(page);
    expect(values.at(-1)).toBe(4);
    const pick = page.getByRole('combobox', { name: 'Plot' });
    await expect(pick.inputValue()).resolves.toBe('skidpad-steer');
    const plot = page.locator('.lab-plot');
    await plot.scrollIntoViewIfNeeded();
    await expect(plot.getAttribute('aria-label')).resolves.toMatch(/^Skidpad.*2 setups overlaid$/);
    await page.screenshot({ path: resultPath('lab-desktop-skidpad.png') });
    await pick.selectOption('step-yaw');
    await expect(page.locator('.lab-plot .u-title').innerText()).resolves.toBe(
      'Step steer: yaw rate over time',
    );
    await page.screenshot({ path: resultPath('lab-desktop-step-steer.png') });
  });

  it('has no accessibility violations with results shown', async () => {
    expect(await axeViolations(page)).toEqual([]);
  });

  it('watches the skidpad run on the track at 4×, the camera on it, its cones down; the G–G diagram beside', async () => {
    const watch = page.locator('button.lab-watch[data-test="skidpad"][data-setup="0"]');
    await watch.scrollIntoViewIfNeeded();
    await page.locator('.lab-watch-pick select').selectOption('4');
    await watch.click();
    await until(page, '!lab.dialog.open && lab.watcher.watching && lab.watcher.timeS > 6');
    const w = await page.evaluate(() => {
      const watcher = window.__lab!.watcher as unknown as {
        carPose: { xM: number; yM: number };
        playbackSpeed: number;
      };
      return { ...watcher.carPose, speed: watcher.playbackSpeed };
    });
    expect(w.speed).toBe(4);
    // On the skid pad's 40 m circle round (0, 40).
    expect(Math.abs(Math.hypot(w.xM, w.yM - 40) - 40)).toBeLessThan(2.5);
    const bar = page.getByRole('group', { name: 'Watching a lab run' });
    await expect(bar.innerText()).resolves.toContain('skidpad · Current setup');
    await page.screenshot({ path: resultPath('lab-desktop-watch-skidpad.png') });
    await bar.getByRole('button', { name: 'Stop watching' }).click();
    await until(page, '!lab.watcher.watching');
    await expect(bar.isHidden()).resolves.toBe(true);
    // The G–G diagram, after a few seconds of accelerating and turning left.
    await page.locator('#view-canvas').focus();
    await page.keyboard.down('ArrowUp');
    await wait(2000);
    await page.keyboard.down('ArrowLeft');
    await wait(1500);
    await page.keyboard.up('ArrowLeft');
    await page.keyboard.up('ArrowUp');
    const gg = page.locator('.tm-gg canvas');
    await gg.scrollIntoViewIfNeeded();
    const box = (await gg.boundingBox())!;
    expect(box.width).toBeGreaterThan(100);
    expect(box.height).toBe(box.width);
    await page.locator('.tm-gg').screenshot({ path: resultPath('gg-diagram.png') });
    await page.getByRole('button', { name: 'Test-track lab…' }).click();
    await until(page, 'lab.dialog.open');
  });

  it('Cancel stops a long run and keeps what it had', async () => {
    const dialog = page.getByRole('dialog', { name: 'Test-track lab' });
    await dialog.getByRole('checkbox', { name: 'all tests' }).check();
    // Setup 3: the current setup with one change, typed in.
    await dialog.getByRole('spinbutton', { name: 'new value' }).fill('1700');
    await dialog.getByRole('button', { name: 'Add as a setup' }).click();
    await expect(page.getByRole('combobox', { name: 'Setup 3' }).inputValue()).resolves.toBe(
      'change:chassis.massKg=1700',
    );
    await page.getByRole('button', { name: 'Run', exact: true }).click();
    await until(page, 'document.querySelector(".lab progress").value >= 1', 20_000);
    await page.getByRole('button', { name: 'Cancel' }).click();
    expect(await page.evaluate(() => window.__lab!.running)).toBe(false);
    await expect(page.locator('.lab-status').innerText()).resolves.toMatch(/^Cancelled after/);
  });

  it('Escape closes the dialog and the focus goes back to the Lab button', async () => {
    await page.keyboard.press('Escape');
    await until(page, '!lab.dialog.open');
    const focused = await page.evaluate(() => document.activeElement?.textContent);
    expect(focused).toBe('Test-track lab…');
  });

  it('logged no console errors, page errors or failed requests', () => {
    expect(errors).toEqual([]);
  });
});

describe.skipIf(!available)('the lab on a phone (390 × 844, touch)', () => {
  let session: Session;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    ({ session, page, errors } = await openLab(
      { width: 390, height: 844 },
      { hasTouch: true, isMobile: true, deviceScaleFactor: 2 },
    ));
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('runs two quick tests for two setups and shows the table with theory', async () => {
    await page.screenshot({ path: resultPath('lab-phone-open.png') });
    await chooseQuickTests(page);
    await page.getByRole('combobox', { name: 'Setup 2' }).selectOption('chapter:basic');
    const { values } = await runAndWatch(page);
    expect(values.at(-1)).toBe(4);
    const theory = page.locator('table.lab-table[data-test="coastDown"] thead th.lab-theory');
    await expect(theory.count()).resolves.toBe(2);
    await page.locator('.lab-tables').scrollIntoViewIfNeeded();
    await page.screenshot({ path: resultPath('lab-phone-table.png') });
  });

  it('has no accessibility violations', async () => {
    expect(await axeViolations(page)).toEqual([]);
  });

  it('watches the braking run: the bar on the view, clear of the HUD and the touch buttons', async () => {
    const watch = page.locator('button.lab-watch[data-test="braking"][data-setup="0"]');
    await watch.scrollIntoViewIfNeeded();
    await watch.click();
    await until(page, '!lab.dialog.open && lab.watcher.watching && lab.watcher.timeS > 0.5');
    const bar = page.getByRole('group', { name: 'Watching a lab run' });
    await bar.scrollIntoViewIfNeeded();
    const box = (await bar.boundingBox())!;
    const layout = await page.evaluate(() => window.__sandbox!.layout());
    const v = layout.view;
    // Inside the view (page coordinates: the view's top left is v.x, v.y).
    expect(box.x).toBeGreaterThanOrEqual(v.x);
    expect(box.x + box.width).toBeLessThanOrEqual(v.x + v.width + 0.5);
    expect(box.y).toBeGreaterThanOrEqual(v.y);
    await page.screenshot({ path: resultPath('lab-phone-watch.png') });
    const others = { ...layout.touch, ...layout.chips, ...layout.hud };
    for (const [name, r] of Object.entries(others)) {
      expect(overlaps(box, r), `${name} ${JSON.stringify(r)} ${JSON.stringify(box)}`).toBe(false);
    }
    await bar.getByRole('button', { name: 'Stop watching' }).click();
    await until(page, '!lab.watcher.watching');
  });

  it('logged no console errors, page errors or failed requests', () => {
    expect(errors).toEqual([]);
  });
});
