/**
 * The live telemetry and the parameter panel in a real headless Chromium (issues 4 and 5):
 * the charts beside the view follow the car (slip, loads, gear), the CSV export is the CLI's
 * format, a change in the panel applies to the running car, the model chapters switch off
 * and on, presets load, the setup survives a reload and travels in a link, and a hostile link
 * or stored value leaves the page working and says what it ignored. Saves screenshots of the
 * page at a wide and a narrow width (test-results/telemetry-panel-*.png). The speed with
 * every chart live is measured by `npm run bench:browser`, not here: a test asserts only
 * bounds that no busy machine can miss.
 *
 * The state is read through the page's read-only hook `window.__sandbox` (its `telemetry`
 * and `setup` parts) and through the DOM the user sees (legends, panel rows, status lines).
 * Without Chromium these tests are skipped with a message, unless CI=true (see harness.ts).
 */
import { readFileSync } from 'node:fs';
import { type Browser, type Page, chromium } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { CHANNELS } from '../../packages/car-physics-engine/src/physics/channels';
import {
  MODEL_CHAPTERS,
  presetParams,
} from '../../packages/car-physics-engine/src/physics/presets';
import { STORAGE_KEY } from '../../src/setup/setup-codec';
import {
  CHROMIUM_ARGS,
  CHROMIUM_PATH,
  type Session,
  browserAvailability,
  resultPath,
  startSession,
  until,
  wait,
  watchErrors,
} from './harness';

const { available } = browserAvailability();
const VIEWPORT = { width: 1400, height: 900 };
const CHARTS = ['slip', 'weight', 'engine', 'motion', 'tyreLong', 'tyreLat'];

/** Newest recorded values of some channels (CLI names). */
function latest(page: Page, names: string[]): Promise<Record<string, number>> {
  return page.evaluate(
    (ns) => Object.fromEntries(ns.map((n) => [n, window.__sandbox!.telemetry.latest(n)])),
    names,
  );
}

/** A chart's legend as the user reads it: label → shown value. */
function legend(page: Page, chart: string): Promise<Record<string, string>> {
  return page.evaluate((id) => {
    const rows = document.querySelectorAll(`.tm-chart[data-chart="${id}"] .u-legend .u-series`);
    return Object.fromEntries(
      Array.from(rows).map((r) => [
        r.querySelector('.u-label')?.textContent ?? '',
        r.querySelector('.u-value')?.textContent ?? '',
      ]),
    );
  }, chart);
}

/**
 * Waits until a chart's legend shows `want` beside `label`. A legend follows the data a redraw
 * later, and on a busy machine the quality ladder halves or quarters the charts' rate, so a
 * fixed wait can read the value before (seen once: the gear still 1 after a shift).
 */
async function legendShows(page: Page, chart: string, label: string, want: string): Promise<void> {
  await page.waitForFunction(
    ([id, lb, w]) =>
      Array.from(
        document.querySelectorAll(`.tm-chart[data-chart="${id}"] .u-legend .u-series`),
      ).some(
        (r) =>
          r.querySelector('.u-label')?.textContent === lb &&
          r.querySelector('.u-value')?.textContent === w,
      ),
    [chart, label, want] as const,
    { timeout: 5000, polling: 20 },
  );
}

/** The panel's status lines, in order. */
function statusLines(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    Array.from(document.querySelectorAll('#panel .cp-status-line')).map((p) => p.textContent ?? ''),
  );
}

/** Opens a closed folder of the panel (by its group class) so that its rows can be used. */
async function openFolder(page: Page, groupClass: string): Promise<void> {
  const folder = page.locator(`#panel .${groupClass}`);
  if (await folder.evaluate((el) => el.classList.contains('lil-closed'))) {
    await folder.locator(':scope > .lil-title').click();
  }
}

/** Types a value into a number row of the panel and presses Enter, as a user would. */
async function typeParam(page: Page, group: string, key: string, text: string): Promise<void> {
  await openFolder(page, group === 'model' ? 'cp-model' : `cp-group-${group}`);
  const input = page.locator(`#panel [data-param="${group}.${key}"] .lil-widget input`);
  await input.scrollIntoViewIfNeeded();
  await input.fill(text);
  await input.press('Enter');
}

/** Resets the car, holds the throttle for `ms`, releases; returns the largest values seen. */
async function launch(page: Page, ms: number, channels: string[]): Promise<Record<string, number>> {
  // R resets the car and, with it, the recording: the CSV below holds this launch only.
  await page.keyboard.press('r');
  await page.keyboard.down('ArrowUp');
  const t0 = (await page.evaluate(() => window.__sandbox!.timeS)) as number;
  await until(page, `h.timeS > ${t0} + ${ms / 1000}`, ms + 10_000);
  await page.keyboard.up('ArrowUp');
  // The largest value of each channel over the launch, from the recorder's CSV.
  const csv = await page.evaluate(() => window.__sandbox!.telemetry.exportCsv());
  const [head, ...rows] = csv.trim().split('\n');
  const names = head!.split(',');
  const out: Record<string, number> = {};
  for (const c of channels) {
    const i = names.indexOf(c);
    out[c] = Math.max(...rows.map((r) => Number(r.split(',')[i])));
  }
  return out;
}

function params(page: Page) {
  return page.evaluate(() => window.__sandbox!.setup.params());
}

async function closeHelp(page: Page): Promise<void> {
  if (await page.evaluate(() => window.__sandbox!.helpVisible)) await page.keyboard.press('h');
}

/** Loads the page at `hash` as a fresh document (not a same-document hash change). */
async function load(page: Page, url: string, hash = ''): Promise<void> {
  await page.goto('about:blank');
  await page.goto(url + hash, { waitUntil: 'load' });
  await until(
    page,
    'h.telemetry.mounted && h.setup.current() !== null && h.frameStats().frames > 5',
  );
}

describe.skipIf(!available)('telemetry and parameter panel in headless Chromium', () => {
  let session: Session;
  let page: Page;
  let errors: string[];
  let url: string;
  const perf: Record<string, unknown> = {};
  const browsers: Browser[] = [];

  beforeAll(async () => {
    session = await startSession(VIEWPORT);
    url = session.url;
    page = session.context.pages()[0] ?? (await session.context.newPage());
    errors = watchErrors(page);
    await page.goto('about:blank');
  }, 120_000);

  afterAll(async () => {
    for (const b of browsers) await b.close().catch(() => undefined);
    await session?.close();
  });

  it('shows the six charts beside the view and the panel beside them, redrawn live (at most 30 Hz)', async () => {
    await load(page, url);
    const marks = await page.evaluate(() =>
      Object.fromEntries(performance.getEntriesByType('mark').map((m) => [m.name, m.startTime])),
    );
    perf.firstFrameMs = await page.evaluate(() => window.__sandbox!.frameStats().firstFrameMs);
    perf.chartsAndPanelMountedMs = marks['sandbox:side-mounted'] ?? null;
    await closeHelp(page);
    const layout = await page.evaluate(() => {
      const r = (id: string) => document.getElementById(id)!.getBoundingClientRect();
      return {
        view: r('view').toJSON() as DOMRect,
        telemetry: r('telemetry').toJSON() as DOMRect,
        panel: r('panel').toJSON() as DOMRect,
        canvases: Array.from(document.querySelectorAll('#telemetry .tm-chart canvas')).length,
      };
    });
    // Wide: view | telemetry | panel, side by side, the full height.
    expect(layout.telemetry.left).toBeGreaterThanOrEqual(layout.view.right - 1);
    expect(layout.panel.left).toBeGreaterThanOrEqual(layout.telemetry.right - 1);
    expect(layout.panel.right).toBeLessThanOrEqual(VIEWPORT.width + 1);
    expect(layout.view.width).toBeGreaterThan(600);
    expect(layout.telemetry.height).toBe(VIEWPORT.height);
    expect(layout.canvases).toBeGreaterThanOrEqual(CHARTS.length);
    const tm = await page.evaluate(() => ({
      visible: window.__sandbox!.telemetry.visibleCharts(),
      sizes: window.__sandbox!.telemetry.chartSizes(),
    }));
    expect(tm.visible).toEqual(CHARTS);
    for (const id of CHARTS) {
      expect(tm.sizes[id]!.width, id).toBeGreaterThan(300);
      expect(tm.sizes[id]!.width, id).toBeLessThanOrEqual(layout.telemetry.width);
    }
    // Every parameter of the schema has a row in the panel.
    const rows = await page.locator('#panel [data-param]').count();
    expect(rows).toBeGreaterThan(40);
    // Driving, the charts update (whole updates of all six).
    await page.keyboard.down('ArrowUp');
    const c0 = await page.evaluate(() => window.__sandbox!.telemetry.redrawCount);
    const t0 = Date.now();
    await wait(2000);
    const c1 = await page.evaluate(() => window.__sandbox!.telemetry.redrawCount);
    await page.keyboard.up('ArrowUp');
    const hz = (c1 - c0) / ((Date.now() - t0) / 1000);
    perf.chartUpdatesPerS = hz;
    // Live (and never above the 30 Hz cap); the rate itself is `npm run bench:browser`'s.
    expect(hz).toBeGreaterThan(0.5);
    expect(hz).toBeLessThanOrEqual(31);
  });

  it('the latest values move with the car: slip under power, rear load under acceleration, the gear on a shift', async () => {
    await page.keyboard.press('r');
    await until(page, 'h.speedMps === 0');
    await wait(300);
    const rest = await latest(page, ['slipRatioRL', 'slipRatioRR', 'loadRear', 'gear', 'speed']);
    const p = presetParams('corvette');
    const wheelbase = p.chassis.cgToFrontAxleM + p.chassis.cgToRearAxleM;
    const staticRearN = (p.chassis.cgToFrontAxleM / wheelbase) * p.chassis.massKg * 9.81;
    expect(rest.slipRatioRL).toBe(0);
    expect(rest.speed).toBe(0);
    expect(rest.gear).toBe(1);
    expect(rest.loadRear).toBeCloseTo(staticRearN, -1);
    expect((await legend(page, 'engine')).gear).toBe('1');

    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 4');
    const go = await latest(page, ['slipRatioRL', 'slipRatioRR', 'slipRatioFL', 'loadRear']);
    // The driven rear tyres slip up to their peak (σ = μ/C_t ≈ 0.045) under full power; the
    // free-rolling fronts hardly; the load moves to the rear (W_r = (b/L)·W + (h/L)·m·a).
    expect(go.slipRatioRL).toBeGreaterThan(0.02);
    expect(go.slipRatioRR).toBeGreaterThan(0.02);
    expect(Math.abs(go.slipRatioFL!)).toBeLessThan(0.01);
    expect(go.loadRear).toBeGreaterThan(staticRearN * 1.08);
    // The charts' legends show the newest values (a redraw later).
    await wait(300);
    const weight = await legend(page, 'weight');
    expect(Number.parseFloat(weight['W rear']!)).toBeGreaterThan((staticRearN / 1000) * 1.05);
    const slip = await legend(page, 'slip');
    expect(Number.parseFloat(slip['σ RL']!)).toBeGreaterThan(0.02);
    // A shift: the recorder and the engine chart's step line follow.
    await page.keyboard.press('e');
    await until(page, 'h.telemetry.latest("gear") === 2');
    await legendShows(page, 'engine', 'gear', '2');
    expect((await legend(page, 'engine')).gear).toBe('2');
    await page.keyboard.up('ArrowUp');
  });

  it('exports the recording as CSV in the CLI format (header of channel names, a row per sample)', async () => {
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('#telemetry .tm-toolbar button', { hasText: 'Export CSV' }).click(),
    ]);
    expect(download.suggestedFilename()).toBe('telemetry.csv');
    const text = readFileSync((await download.path())!, 'utf8');
    const lines = text.trimEnd().split('\n');
    expect(lines[0]).toBe(CHANNELS.map((c) => c.name).join(','));
    const rows = lines.slice(1).map((l) => l.split(',').map(Number));
    expect(rows.length).toBeGreaterThan(100);
    for (const r of rows) {
      expect(r).toHaveLength(CHANNELS.length);
      expect(r.every((v) => Number.isFinite(v))).toBe(true);
    }
    // 100 Hz on the simulated clock, oldest first, from the last reset.
    const t = rows.map((r) => r[0]!);
    for (let i = 1; i < t.length; i++) expect(t[i]! - t[i - 1]!).toBeCloseTo(0.01, 6);
    const gear = CHANNELS.findIndex((c) => c.name === 'gear');
    expect(new Set(rows.map((r) => r[gear]))).toEqual(new Set([1, 2]));
    const now = await page.evaluate(() => window.__sandbox!.timeS);
    expect(t[t.length - 1]).toBeLessThanOrEqual(now);
    expect(t[t.length - 1]).toBeGreaterThan(now - 1);
    // Keys still drive after the click on the toolbar's button.
    await page.keyboard.press('r');
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 2');
    await page.keyboard.up('ArrowUp');
  });

  it('saves a screenshot of the whole page, charts and panel, at 1400 × 900', async () => {
    await page.keyboard.press('r');
    await page.keyboard.down('ArrowUp');
    await wait(1500);
    await page.keyboard.down('ArrowLeft');
    await wait(1500);
    await page.screenshot({ path: resultPath('telemetry-panel-1400.png') });
    await page.keyboard.up('ArrowLeft');
    await page.keyboard.up('ArrowUp');
  });

  it('a change in the panel applies to the running car: a lower μ spins the same launch', async () => {
    const grip = await launch(page, 1200, ['slipRatioRL', 'slipRatioRR']);
    await typeParam(page, 'tyres', 'frictionCoefficient', '0.4');
    expect((await params(page)).tyres.frictionCoefficient).toBe(0.4);
    expect((await statusLines(page))[0]).toContain('μ (tyres.frictionCoefficient) set to 0.4');
    // The chart's reference follows: the σ peak (μ/C_t) moved.
    const slippery = await launch(page, 1200, ['slipRatioRL', 'slipRatioRR']);
    console.log(
      `same launch, largest rear slip ratio: μ 1 → ${grip.slipRatioRL!.toFixed(3)}, μ 0.4 → ${slippery.slipRatioRL!.toFixed(2)}`,
    );
    expect(grip.slipRatioRL).toBeLessThan(0.1);
    expect(slippery.slipRatioRL).toBeGreaterThan(1);
    expect(slippery.slipRatioRR).toBeGreaterThan(1);
    // An invalid value is refused with the range, and the old value stays.
    await typeParam(page, 'tyres', 'frictionCoefficient', '99');
    const lines = await statusLines(page);
    expect(lines.join(' ')).toMatch(/Refused: .*99.*0\.05.*2\.5/);
    expect((await params(page)).tyres.frictionCoefficient).toBe(0.4);
    await typeParam(page, 'tyres', 'frictionCoefficient', '1');
    expect((await params(page)).tyres.frictionCoefficient).toBe(1);
  });

  it('says what it did when a change cannot apply as it stands: a gear removed while in it', async () => {
    await page.keyboard.press('r');
    // T (from the keyboard) turns the automatic off, and the panel shows it.
    await page.keyboard.press('t');
    await until(page, '!h.autoShift');
    expect((await statusLines(page))[0]).toContain(
      'Changed from the keyboard: automatic (gearbox.autoShift) → off',
    );
    for (let i = 0; i < 5; i++) await page.keyboard.press('e');
    await until(page, 'h.gear === 6');
    await openFolder(page, 'cp-group-gearbox');
    const ratios = page.locator('#panel [data-param="gearbox.ratios"]');
    if (await ratios.evaluate((el) => el.classList.contains('lil-closed'))) {
      await ratios.locator(':scope > .lil-title').click();
    }
    await ratios.locator('.cp-list-remove button').click();
    await until(page, 'h.gear === 5');
    const lines = await statusLines(page);
    expect(lines.join(' ')).toContain(
      'The car was in 6th gear, which no longer exists: now in 5th.',
    );
    expect((await params(page)).gearbox.ratios).toHaveLength(5);
    // Keys drive right after the click on the panel.
    await page.keyboard.press('r');
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 2');
    await page.keyboard.up('ArrowUp');
    // Back to the preset's gearbox and the automatic.
    await ratios.locator('.cp-list-reset button').click();
    await page.keyboard.press('t');
    await until(page, 'h.autoShift');
    expect((await params(page)).gearbox).toEqual(presetParams('corvette').gearbox);
  });

  it('switches a model chapter off and on: weight transfer, then the lecture from chapter 1 up', async () => {
    await openFolder(page, 'cp-model');
    const wt = page.locator('#panel [data-param="model.weightTransfer"] input[type="checkbox"]');
    await wt.uncheck();
    expect((await params(page)).model.weightTransfer).toBe(false);
    const off = await launch(page, 800, ['loadRear']);
    await wt.check();
    expect((await params(page)).model.weightTransfer).toBe(true);
    const on = await launch(page, 800, ['loadRear']);
    const p = presetParams('corvette');
    const staticRearN =
      (p.chassis.cgToFrontAxleM / (p.chassis.cgToFrontAxleM + p.chassis.cgToRearAxleM)) *
      p.chassis.massKg *
      9.81;
    expect(off.loadRear).toBeCloseTo(staticRearN, -1);
    expect(on.loadRear).toBeGreaterThan(staticRearN * 1.08);

    // One chapter back from the default car (the full lecture model with the friction circle):
    // the friction circle off.
    const full = MODEL_CHAPTERS.findIndex((c) => c.id === 'friction-circle');
    await page.locator('#panel .cp-chapter-button button', { hasText: 'previous chapter' }).click();
    expect((await params(page)).model).toEqual(MODEL_CHAPTERS[full - 1]!.model);
    // The clicked button keeps the focus, inside a lil-gui row (which stops key events), and
    // the driving keys still drive.
    expect(await page.evaluate(() => document.activeElement?.textContent)).toContain(
      'previous chapter',
    );
    await page.keyboard.press('r');
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 2');
    await page.keyboard.up('ArrowUp');
    // Chapter 1 (basic linear dynamics): rolling wheels never slip, the load stays put.
    await page
      .locator('#panel .cp-chapter-button button', { hasText: 'start from chapter 1' })
      .click();
    expect((await params(page)).model).toEqual(presetParams('lecture-basic').model);
    const basic = await launch(page, 800, ['slipRatioRL', 'loadRear']);
    expect(basic.slipRatioRL).toBe(0);
    expect(basic.loadRear).toBeCloseTo(staticRearN, -1);
    // Chapter by chapter back to the full model ("next chapter" up to the friction circle).
    const next = page.locator('#panel .cp-chapter-button button', { hasText: 'next chapter' });
    for (let i = 1; i <= full; i++) await next.click();
    expect((await params(page)).model).toEqual(presetParams('corvette').model);
    const all = await launch(page, 800, ['slipRatioRL', 'loadRear']);
    expect(all.slipRatioRL).toBeGreaterThan(0.02);
    expect(all.loadRear).toBeGreaterThan(staticRearN * 1.08);
    // And beyond the lecture: the Magic Formula tyre, the last chapter.
    await next.click();
    expect((await params(page)).model.tyre).toBe('magicFormula');
    expect(await next.isDisabled()).toBe(true);
  });

  it('picks a preset: every parameter reset to it, the car drives on it, the address names it', async () => {
    const select = page.locator('#panel .cp-preset select');
    await select.focus();
    await select.selectOption({ label: 'Light front-wheel-drive hatchback (Golf GTI Mk1 class)' });
    expect(await params(page)).toEqual(presetParams('hatchback'));
    expect((await statusLines(page))[0]).toContain('every parameter reset to it');
    // Keys drive with the select still focused, and do not change its option.
    expect(await page.evaluate(() => document.activeElement?.tagName)).toBe('SELECT');
    const fwd = await launch(page, 1000, ['slipRatioFL', 'slipRatioRL']);
    expect(await params(page)).toEqual(presetParams('hatchback'));
    // Front-wheel drive: the fronts slip, the rears roll.
    expect(fwd.slipRatioFL).toBeGreaterThan(0.02);
    expect(fwd.slipRatioRL).toBeLessThan(0.01);
    await until(page, '!h.setup.savePending');
    expect(await page.evaluate(() => location.hash)).toBe('#v=1&preset=hatchback');
  });

  it('keeps the setup over a reload (address and local storage)', async () => {
    await typeParam(page, 'chassis', 'massKg', '1234');
    await until(page, '!h.setup.savePending');
    const hash = await page.evaluate(() => location.hash);
    expect(hash).toBe('#v=1&preset=hatchback&chassis.massKg=1234');
    const stored = await page.evaluate((k) => localStorage.getItem(k), STORAGE_KEY);
    expect(stored).toBe('v=1&preset=hatchback&chassis.massKg=1234');
    await page.reload();
    await until(page, 'h.telemetry.mounted && h.setup.current() !== null');
    const expected = { ...presetParams('hatchback') };
    expected.chassis = { ...expected.chassis, massKg: 1234 };
    expect(await params(page)).toEqual(expected);
    expect(
      await page.locator('#panel [data-param="chassis.massKg"] .lil-widget input').inputValue(),
    ).toBe('1234');
    // The plain address (no fragment): the stored setup.
    await load(page, url);
    expect(await params(page)).toEqual(expected);
    await until(page, '!h.setup.savePending');
    expect(await page.evaluate(() => location.hash)).toBe(hash);
  });

  it('exports the setup as a JSON file in the scenario format, and imports one', async () => {
    await openFolder(page, 'cp-setup');
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('#panel .cp-export button').click(),
    ]);
    expect(download.suggestedFilename()).toBe('car-setup-hatchback.json');
    const file = JSON.parse(readFileSync((await download.path())!, 'utf8')) as unknown;
    expect(file).toEqual({ preset: 'hatchback', params: { chassis: { massKg: 1234 } } });
    // A file from elsewhere: a scenario with a preset, changes, one bad value, extra fields.
    const scenario = {
      preset: 'rally-gravel',
      params: { chassis: { massKg: 1400 }, tyres: { frictionCoefficient: 'grippy' } },
      duration: 10,
    };
    await page.locator('#panel input.cp-file').setInputFiles({
      name: 'stage.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify(scenario)),
    });
    await until(page, 'h.setup.current().preset === "rally-gravel"');
    const expected = presetParams('rally-gravel');
    expected.chassis.massKg = 1400;
    expect(await params(page)).toEqual(expected);
    const lines = (await statusLines(page)).join('\n');
    expect(lines).toContain('Imported stage.json');
    expect(lines).toContain('tyres.frictionCoefficient');
    await until(page, '!h.setup.savePending');
    expect(await page.evaluate(() => location.hash)).toBe(
      '#v=1&preset=rally-gravel&chassis.massKg=1400',
    );
  });

  it('a shared link opens the same setup in a fresh browser, and a link opened in the page replaces it', async () => {
    await typeParam(page, 'tyres', 'frictionCoefficient', '0.83');
    await until(page, '!h.setup.savePending');
    const link = await page.evaluate(() => location.href);
    const mine = await page.evaluate(() => window.__sandbox!.setup.current());
    const mineParams = await params(page);
    const browser = await chromium.launch({
      executablePath: CHROMIUM_PATH,
      headless: true,
      args: CHROMIUM_ARGS,
    });
    browsers.push(browser);
    const fresh = await (await browser.newContext({ viewport: VIEWPORT })).newPage();
    const freshErrors = watchErrors(fresh);
    await fresh.goto(link);
    await until(fresh, 'h.telemetry.mounted && h.setup.current() !== null');
    expect(await fresh.evaluate(() => window.__sandbox!.setup.current())).toEqual(mine);
    expect(await params(fresh)).toEqual(mineParams);
    expect(await fresh.evaluate(() => location.href)).toBe(link);
    expect(await statusLines(fresh)).toEqual([]);
    // The fresh browser drives on it.
    await closeHelp(fresh);
    await fresh.keyboard.down('ArrowUp');
    await until(fresh, 'h.speedMps > 2');
    await fresh.keyboard.up('ArrowUp');
    expect(freshErrors).toEqual([]);
    await browser.close();

    // A link opened while the page is open (the fragment changes): the panel takes it.
    await page.evaluate(() => {
      location.hash = '#v=1&preset=rally-gravel&chassis.massKg=1300';
    });
    await until(page, 'h.setup.current().preset === "rally-gravel"');
    const rally = presetParams('rally-gravel');
    rally.chassis.massKg = 1300;
    expect(await params(page)).toEqual(rally);
    expect((await statusLines(page))[0]).toContain('Setup from the link');
  });

  it('a hostile link (wrong types, __proto__, out of range, huge) leaves the page working and says what it ignored', async () => {
    const hostile = [
      'v=1',
      'preset=hatchback',
      'chassis.massKg=heavy',
      'tyres.frictionCoefficient=99',
      '__proto__.polluted=1',
      'constructor.prototype.polluted=1',
      'chassis.__proto__=1',
      'model.drive=rocket',
      'gearbox.ratios=3,abc,1',
      'nonsense=1',
      'chassis.cgHeightM=0.6',
      `engine.idleRpm=${'9'.repeat(5000)}`,
      '%E0%A4%A=1',
    ].join('&');
    await load(page, url, `#${hostile}`);
    const p = await params(page);
    const expected = presetParams('hatchback');
    expected.chassis.cgHeightM = 0.6;
    expect(p).toEqual(expected);
    // Nothing reached Object.prototype.
    expect(
      await page.evaluate(() => [
        ({} as Record<string, unknown>).polluted,
        (Object.prototype as unknown as Record<string, unknown>).polluted,
        ({} as Record<string, unknown>).x,
      ]),
    ).toEqual([undefined, undefined, undefined]);
    const lines = await statusLines(page);
    const text = lines.join('\n');
    expect(lines.length).toBeGreaterThanOrEqual(8);
    for (const part of [
      'chassis.massKg',
      'tyres.frictionCoefficient',
      '__proto__',
      'model.drive',
      'gearbox.ratios',
      'nonsense',
      'engine.idleRpm',
    ]) {
      expect(text, part).toContain(part);
    }
    expect(text).toContain('From the link, ignored');
    // The address is rewritten to what applied.
    await until(page, '!h.setup.savePending');
    expect(await page.evaluate(() => location.hash)).toBe(
      '#v=1&preset=hatchback&chassis.cgHeightM=0.6',
    );
    // And the page works.
    await closeHelp(page);
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 2');
    await page.keyboard.up('ArrowUp');

    // A huge link: all of it is ignored (and said so); the default preset applies.
    await load(page, url, `#v=1&${'a'.repeat(40_000)}`);
    expect(await params(page)).toEqual(presetParams('corvette'));
    expect((await statusLines(page)).join(' ')).toMatch(/at most 16384 are read/);

    // A corrupted stored setup, opened from the plain address (once the last save is written).
    await until(page, '!h.setup.savePending');
    await page.evaluate(
      (k) => localStorage.setItem(k, 'v=1&preset=nope&__proto__.x=1&chassis.massKg=1e999'),
      STORAGE_KEY,
    );
    await load(page, url);
    expect(await params(page)).toEqual(presetParams('corvette'));
    const stored = (await statusLines(page)).join('\n');
    expect(stored).toContain('From the stored setup, ignored');
    expect(stored).toContain('chassis.massKg');
    expect(stored).toContain('nope');
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 2');
    await page.keyboard.up('ArrowUp');
  });

  it('looks right at a narrow width: the charts below the view, then the panel', async () => {
    await page.setViewportSize({ width: 820, height: 1000 });
    await page.keyboard.press('r');
    await page.keyboard.down('ArrowUp');
    await wait(1200);
    await page.keyboard.down('ArrowLeft');
    await wait(1300);
    const layout = await page.evaluate(() => {
      const r = (id: string) =>
        document.getElementById(id)!.getBoundingClientRect().toJSON() as DOMRect;
      return { view: r('view'), telemetry: r('telemetry'), panel: r('panel') };
    });
    const width = await page.evaluate(() => document.documentElement.clientWidth);
    expect(width).toBeGreaterThan(800);
    expect(layout.view.width).toBe(width);
    expect(layout.telemetry.top).toBeGreaterThanOrEqual(layout.view.bottom - 1);
    expect(layout.panel.top).toBeGreaterThanOrEqual(layout.telemetry.bottom - 1);
    // Two columns of charts side by side in the width.
    const sizes = await page.evaluate(() => window.__sandbox!.telemetry.chartSizes());
    expect(sizes.slip!.width).toBeGreaterThan(320);
    expect(sizes.slip!.width).toBeLessThan(410);
    await page.screenshot({ path: resultPath('telemetry-panel-narrow.png'), fullPage: true });
    await page.keyboard.up('ArrowLeft');
    await page.keyboard.up('ArrowUp');
    await page.setViewportSize(VIEWPORT);
  });

  it('logged no console errors, page errors or failed requests', () => {
    expect(errors).toEqual([]);
  });
});
