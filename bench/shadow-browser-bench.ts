/**
 * The shadow cars' case of `npm run bench:browser` (the issue's "three shadows, replay and all
 * charts at 60 fps with a frame p95 under 8 ms"): the page opened with three `shadow=` entries
 * on a desktop viewport, every telemetry chart ticked on, the comparison charts live, driven
 * with the keys; then, where the page has the replay transport, the drive replayed from its
 * start at 1×; then, for comparison on the same machine at the same time, the shadows removed
 * and the drive going on. Each phase reports fps (from the rAF intervals) and the whole
 * frame's p50 / p95 / max (the hook's frame log: the App's work and every frame listener).
 */
import type { Page } from 'playwright-core';
import { DEFAULT_PRESET } from '../packages/car-physics-engine/src/physics/presets';
import { startSession } from '../tests/e2e/harness';

/** One measured phase. */
export interface ShadowPhase {
  /** 'live' (three shadows, driven), 'replay' (three shadows, replayed), 'live, none' (the
   * shadows removed, driven on: the same page's cost without them, for comparison). */
  phase: string;
  seconds: number;
  frames: number;
  fps: number;
  wholeFrameMs: { p50: number; p95: number; max: number };
  /** Comparison chart lines at the end (one per shadow). */
  lines: string[];
}

/** What the case measured. */
export interface ShadowBench {
  viewport: string;
  shadows: string[];
  chartsLive: string[];
  phases: ShadowPhase[];
  /** Why a phase was left out (no replay transport on the page), or ''. */
  note: string;
}

const wait = (ms: number): Promise<void> => new Promise((r) => setTimeout(r, ms));

function percentile(xs: number[], p: number): number {
  if (xs.length === 0) return Number.NaN;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))]!;
}

/** Drives a slalom with the keys for `ms`. */
async function slalom(page: Page, ms: number): Promise<void> {
  const end = Date.now() + ms;
  await page.keyboard.down('ArrowUp');
  let left = true;
  while (Date.now() < end) {
    const k = left ? 'ArrowLeft' : 'ArrowRight';
    await page.keyboard.down(k);
    await wait(700);
    await page.keyboard.up(k);
    await wait(500);
    left = !left;
  }
  await page.keyboard.up('ArrowUp');
}

async function measure(
  page: Page,
  phase: string,
  seconds: number,
  during: (ms: number) => Promise<void>,
): Promise<ShadowPhase> {
  const f0 = await page.evaluate(() => window.__sandbox!.frameStats().frames);
  const t0 = Date.now();
  await during(seconds * 1000);
  const wall = (Date.now() - t0) / 1000;
  const r = await page.evaluate((f) => {
    const h = window.__sandbox!;
    const lines = Array.from(document.querySelectorAll('.compare-lines p'), (p) => p.textContent);
    return { log: h.frameLog(h.frameStats().frames - f), lines };
  }, f0);
  const intervals = r.log.intervalMs.filter((x) => Number.isFinite(x));
  const sum = intervals.reduce((a, b) => a + b, 0);
  const out: ShadowPhase = {
    phase,
    seconds: wall,
    frames: intervals.length,
    fps: (1000 * intervals.length) / sum,
    wholeFrameMs: {
      p50: percentile(r.log.frameMs, 0.5),
      p95: percentile(r.log.frameMs, 0.95),
      max: percentile(r.log.frameMs, 1),
    },
    lines: r.lines.map((l) => l ?? ''),
  };
  console.log(
    `shadows, ${phase}: ${out.fps.toFixed(1)} fps; whole frame p50 ${out.wholeFrameMs.p50.toFixed(2)} ms, ` +
      `p95 ${out.wholeFrameMs.p95.toFixed(2)} ms, max ${out.wholeFrameMs.max.toFixed(1)} ms ` +
      `(target: 60 fps, p95 < 8 ms); ${out.lines.join(' | ')}`,
  );
  return out;
}

/** Runs the case for `seconds` per phase on a `width` × `height` viewport. */
export async function shadowBrowserBench(
  seconds: number,
  width = 1400,
  height = 900,
): Promise<ShadowBench> {
  const shadows = [DEFAULT_PRESET, 'hatchback', 'rally-gravel'];
  const session = await startSession({ width, height });
  try {
    const page = session.context.pages()[0] ?? (await session.context.newPage());
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${session.url}#${shadows.map((s) => `shadow=${s}`).join('&')}`, {
      waitUntil: 'load',
    });
    await page.waitForFunction(
      () =>
        window.__sandbox?.telemetry.mounted === true &&
        window.__sandbox.shadows.length === 3 &&
        document.querySelector('.compare-lines') !== null,
    );
    if (await page.evaluate(() => window.__sandbox!.helpVisible)) await page.keyboard.press('h');
    // Every telemetry chart on.
    for (const box of await page.locator('#telemetry input[type=checkbox]').all()) {
      if (!(await box.isChecked())) await box.check();
    }
    const chartsLive = await page.evaluate(() => window.__sandbox!.telemetry.visibleCharts());
    await page.locator('#view-canvas').focus();
    await slalom(page, 6000);
    const phases = [await measure(page, 'live', seconds, (ms) => slalom(page, ms))];
    let note = '';
    const replay = page.getByRole('button', { name: 'Replay', exact: true });
    if ((await replay.count()) > 0) {
      await replay.click();
      await page.getByRole('button', { name: 'Jump to start' }).click();
      await page.getByRole('button', { name: 'Play' }).click();
      await wait(1000);
      phases.push(await measure(page, 'replay', seconds, (ms) => wait(ms)));
    } else note = 'no replay transport on the page: the replay phase was left out';
    if (note) console.log(`shadows ×3: ${note}`);
    // The same page without them: leave the replay, remove the three, drive on.
    const live = page.getByRole('button', { name: 'Drive from here' });
    if (await live.isVisible()) await live.click();
    for (const label of shadows)
      await page.getByRole('button', { name: `Remove ${label}` }).click();
    await page.locator('#view-canvas').focus();
    if (await page.evaluate(() => window.__sandbox!.paused)) await page.keyboard.press('p');
    await slalom(page, 2000);
    phases.push(await measure(page, 'live, none', seconds, (ms) => slalom(page, ms)));
    if (errors.length > 0) {
      console.error(`page errors in the shadow case: ${errors.join('; ')}`);
      process.exitCode = 1;
    }
    return { viewport: `${width}x${height} @1x`, shadows, chartsLive, phases, note };
  } finally {
    await session.close();
  }
}
