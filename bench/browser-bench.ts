/**
 * The page in headless Chromium, with every telemetry chart live (`npm run bench:browser`).
 *
 * By default it profiles the page on a desktop (1400 × 900 @1x) and a phone (390 × 844 @3x,
 * touch) viewport, each at 1× and at 4× CPU throttling (CDP `Emulation.setCPUThrottlingRate`,
 * a phone-class CPU): the drive below for `--seconds` (default 20) after a warm-up, and reports
 *
 *  - the frame rate (requestAnimationFrame intervals) and the share of frames longer than
 *    25 ms (the target at 4×: ≥ 58 fps, under 1 % over 25 ms);
 *  - the whole frame on the page's clock (input, physics, drawing, telemetry, panel), p50 and
 *    p95, and the telemetry redraw;
 *  - the main thread's busy time per frame, to the next task after the frame (the hook's
 *    `busyLog`, src/render/frame-busy.ts): mean, p90 and the share over the quality ladder's
 *    VIEW_RAISE_BUSY_MS;
 *  - where the main thread's time goes (CDP `Performance.getMetrics` over the window): busy
 *    (TaskDuration), script, layout and style recalculation, per second, and the layouts and
 *    style recalculations per second (a forced layout shows as a layout count that follows
 *    the redraws).
 *
 * With `--trace`, each profile also traces 3 s (CDP Tracing) and lists the main thread's
 * busiest trace events by self time (./trace-breakdown.ts): the view's raster, script,
 * layout, paint.
 *
 * Then the lab case (./lab-browser-bench.ts): the page's test-track lab running every test on
 * two setups in its worker while the car is driven, against the drive alone and a bare busy
 * worker: fps, the worst 1-second window, the longest frame (the target: no 1 s window below
 * 55 fps). `--no-lab` leaves it out, `--viewports ''` runs it alone.
 *
 * Then the shadow cars' case (./shadow-browser-bench.ts): three `shadow=` cars, every chart
 * and the comparison charts, driven live and then replayed, fps and the whole frame's p95
 * (the target: 60 fps, p95 < 8 ms); `--no-shadows` leaves it out.
 *
 * Options: --seconds S, --throttle R (the rates to profile, comma-separated; default 1,4),
 * --viewports desktop,phone, --out FILE (test-results/browser-bench.json). `--minutes N` runs
 * the soak instead: N minutes of the drive on the desktop viewport, with
 *
 *  - the JS heap before and after (each reading after a forced full garbage collection,
 *    CDP HeapProfiler.collectGarbage, then Runtime.getHeapUsage), and the DOM node and
 *    listener counts (Memory.getDOMCounters): flat means no leak;
 *  - the frame rate, the whole frame and the telemetry redraw over the whole run, and the
 *    worst 10 s window; the heap after a forced collection every minute.
 *
 * The drive: circles with the rear tyres sliding, left and right, a stretch of braking, a
 * shift now and then, and (in the soak) a reset every 100 s. Never downloads a browser:
 * Chromium at $CHROMIUM_PATH or /usr/bin/chromium. Timings live here, not in the tests: a
 * test asserts only bounds that no busy machine can miss.
 */
import { writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import type { CDPSession, Page } from 'playwright-core';
import { type DeviceOptions, resultPath, startSession } from '../tests/e2e/harness';
import { VIEW_RAISE_BUSY_MS } from '../src/render/render-scale';
import { labBrowserBench } from './lab-browser-bench';
import { type BreakdownRow, mainThreadBreakdown } from './trace-breakdown';
import { shadowBrowserBench } from './shadow-browser-bench';

function arg(name: string, fallback: number): number {
  const i = process.argv.indexOf(`--${name}`);
  const v = i >= 0 ? Number(process.argv[i + 1]) : fallback;
  if (!(v > 0) || !Number.isFinite(v)) throw new Error(`--${name} wants a positive number`);
  return v;
}

function listArg(name: string, fallback: string): string[] {
  const i = process.argv.indexOf(`--${name}`);
  return (i >= 0 ? process.argv[i + 1]! : fallback).split(',').filter((x) => x !== '');
}

const width = arg('width', 1400);
const height = arg('height', 900);
const outIndex = process.argv.indexOf('--out');
const outPath = outIndex >= 0 ? process.argv[outIndex + 1]! : resultPath('browser-bench.json');

const wait = (ms: number) => new Promise((r) => setTimeout(r, ms));

/** Nearest-rank percentile of `xs` (sorted in place). */
function percentile(xs: number[], p: number): number {
  if (xs.length === 0) return Number.NaN;
  xs.sort((a, b) => a - b);
  return xs[Math.min(xs.length - 1, Math.max(0, Math.ceil(p * xs.length) - 1))]!;
}

interface HeapReading {
  usedBytes: number;
  totalBytes: number;
  nodes: number;
  jsEventListeners: number;
}

async function heapAfterGc(cdp: CDPSession): Promise<HeapReading> {
  // Twice: the first collection may leave objects whose finalizers free more.
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  const h = await cdp.send('Runtime.getHeapUsage');
  const d = await cdp.send('Memory.getDOMCounters');
  return {
    usedBytes: h.usedSize,
    totalBytes: h.totalSize,
    nodes: d.nodes,
    jsEventListeners: d.jsEventListeners,
  };
}

/** Keys held in this 20 s step of the drive (t in s from the start of the run). */
function keysAt(t: number): string[] {
  const c = t % 20;
  if (c < 8) return ['ArrowUp', 'ArrowLeft'];
  if (c < 10) return ['ArrowUp'];
  if (c < 12) return ['ArrowDown'];
  if (c < 18) return ['ArrowUp', 'ArrowRight'];
  return [];
}

/** Holds the keys of the drive at time `t`, s (releases the others). */
function driver(page: Page): { drive(t: number): Promise<void>; release(): Promise<void> } {
  const held = new Set<string>();
  return {
    async drive(t: number) {
      const want = new Set(keysAt(t));
      for (const k of [...held]) {
        if (!want.has(k)) {
          await page.keyboard.up(k);
          held.delete(k);
        }
      }
      for (const k of want) {
        if (!held.has(k)) {
          await page.keyboard.down(k);
          held.add(k);
        }
      }
    },
    async release() {
      for (const k of held) await page.keyboard.up(k);
      held.clear();
    },
  };
}

/** The CDP Performance metrics, by name. */
async function metrics(cdp: CDPSession): Promise<Record<string, number>> {
  const r = await cdp.send('Performance.getMetrics');
  return Object.fromEntries(r.metrics.map((m) => [m.name, m.value]));
}

const VIEWPORTS: Record<
  string,
  { viewport: { width: number; height: number }; device: DeviceOptions; label: string }
> = {
  desktop: { viewport: { width, height }, device: {}, label: `${width}x${height} @1x` },
  phone: {
    viewport: { width: 390, height: 844 },
    device: { hasTouch: true, isMobile: true, deviceScaleFactor: 3 },
    label: '390x844 @3x, touch',
  },
};

/** One profile: a viewport at one CPU throttling rate. */
interface Profile {
  viewport: string;
  cpuThrottle: number;
  seconds: number;
  chartsLive: string[];
  frames: number;
  fps: number;
  /** Share of rAF intervals over 25 ms, %. */
  over25MsPct: number;
  wholeFrameMs: { p50: number; p95: number; max: number };
  telemetryRedrawMs: { count: number; p50: number; p95: number; max: number };
  chartUpdatesPerS: number;
  /** Main thread per second of the window, ms (CDP Performance.getMetrics). */
  perSecond: {
    busyMs: number;
    scriptMs: number;
    layoutMs: number;
    styleMs: number;
    layouts: number;
    styleRecalcs: number;
  };
  /**
   * The main thread's busy time per frame, ms: from the frame's callback to the next task,
   * the browser's rendering included (the hook's busyLog; what the quality ladder reads),
   * and the share of frames busier than the ladder's VIEW_RAISE_BUSY_MS, %.
   */
  busyMs: { mean: number; p50: number; p90: number; overLimitPct: number };
  /** The quality ladder at the end of the window: the view's scale, the charts' rate, its changes. */
  renderScale: { scale: number; changes: number; chartRate: number };
  /** With --trace: the main thread's busiest trace events, self ms per s (./trace-breakdown.ts). */
  breakdown?: BreakdownRow[];
}

/** Profiles every throttling rate on one viewport (one browser, warmed up once). */
async function profileViewport(name: string, rates: number[], seconds: number): Promise<Profile[]> {
  const vp = VIEWPORTS[name];
  if (!vp)
    throw new Error(`unknown viewport ${name}; expected ${Object.keys(VIEWPORTS).join(', ')}`);
  const session = await startSession(vp.viewport, vp.device);
  const out: Profile[] = [];
  try {
    const page: Page = session.context.pages()[0] ?? (await session.context.newPage());
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    const cdp = await session.context.newCDPSession(page);
    await cdp.send('Performance.enable', { timeDomain: 'timeTicks' });
    await page.goto(session.url, { waitUntil: 'load' });
    await page.waitForFunction(() => window.__sandbox?.telemetry.mounted === true);
    if (await page.evaluate(() => window.__sandbox!.helpVisible)) await page.keyboard.press('h');
    const charts = await page.evaluate(() => window.__sandbox!.telemetry.visibleCharts());
    const d = driver(page);
    const t0 = Date.now();
    const run = async (ms: number): Promise<void> => {
      const end = Date.now() + ms;
      while (Date.now() < end) {
        await d.drive((Date.now() - t0) / 1000);
        await wait(250);
      }
    };
    await run(8000);
    for (const rate of rates) {
      await cdp.send('Emulation.setCPUThrottlingRate', { rate });
      await run(3000);
      const s0 = await page.evaluate(() => {
        const h = window.__sandbox!;
        h.telemetry.resetRedrawStats();
        return { frames: h.frameStats().frames, redraws: h.telemetry.redrawCount };
      });
      const m0 = await metrics(cdp);
      const w0 = Date.now();
      await run(seconds * 1000);
      const m1 = await metrics(cdp);
      const wall = (Date.now() - w0) / 1000;
      const r = await page.evaluate((f0) => {
        const h = window.__sandbox!;
        const n = h.frameStats().frames - f0;
        return {
          renderScale: {
            scale: h.renderScale.scale,
            changes: h.renderScale.changes,
            chartRate: h.renderScale.chartRate,
          },
          log: h.frameLog(n),
          busy: h.busyLog(n),
          redraws: h.telemetry.redrawDurations(),
          count: h.telemetry.redrawCount,
        };
      }, s0.frames);
      const intervals = r.log.intervalMs.filter((x) => Number.isFinite(x));
      const busy = r.busy.filter((x) => Number.isFinite(x));
      const sum = intervals.reduce((a, b) => a + b, 0);
      const dm = (k: string): number => (m1[k] ?? 0) - (m0[k] ?? 0);
      const span = dm('Timestamp') || wall;
      const p: Profile = {
        viewport: vp.label,
        cpuThrottle: rate,
        seconds: wall,
        chartsLive: charts,
        frames: intervals.length,
        fps: (1000 * intervals.length) / sum,
        over25MsPct: (100 * intervals.filter((x) => x > 25).length) / intervals.length,
        wholeFrameMs: {
          p50: percentile(r.log.frameMs, 0.5),
          p95: percentile(r.log.frameMs, 0.95),
          max: percentile(r.log.frameMs, 1),
        },
        telemetryRedrawMs: {
          count: r.redraws.length,
          p50: percentile(r.redraws, 0.5),
          p95: percentile(r.redraws, 0.95),
          max: percentile(r.redraws, 1),
        },
        chartUpdatesPerS: (r.count - s0.redraws) / wall,
        busyMs: {
          mean: busy.reduce((a, b) => a + b, 0) / busy.length,
          p50: percentile(busy, 0.5),
          p90: percentile(busy, 0.9),
          overLimitPct: (100 * busy.filter((x) => x > VIEW_RAISE_BUSY_MS).length) / busy.length,
        },
        perSecond: {
          busyMs: (1000 * dm('TaskDuration')) / span,
          scriptMs: (1000 * dm('ScriptDuration')) / span,
          layoutMs: (1000 * dm('LayoutDuration')) / span,
          styleMs: (1000 * dm('RecalcStyleDuration')) / span,
          layouts: dm('LayoutCount') / span,
          styleRecalcs: dm('RecalcStyleCount') / span,
        },
        renderScale: r.renderScale,
      };
      if (process.argv.includes('--trace')) p.breakdown = await mainThreadBreakdown(cdp, 3000);
      out.push(p);
      const ps = p.perSecond;
      console.log(
        `${vp.label}, CPU ${rate}×: ${p.fps.toFixed(1)} fps, ${p.over25MsPct.toFixed(2)} % of frames over 25 ms; ` +
          `whole frame p50 ${p.wholeFrameMs.p50.toFixed(2)} ms, p95 ${p.wholeFrameMs.p95.toFixed(2)} ms; ` +
          `redraw p95 ${p.telemetryRedrawMs.p95.toFixed(2)} ms, ${p.chartUpdatesPerS.toFixed(1)} chart updates/s; ` +
          `busy per frame mean ${p.busyMs.mean.toFixed(1)} ms, p90 ${p.busyMs.p90.toFixed(1)} ms, ` +
          `${p.busyMs.overLimitPct.toFixed(0)} % over ${VIEW_RAISE_BUSY_MS} ms; ` +
          `main thread per s: busy ${ps.busyMs.toFixed(0)} ms (script ${ps.scriptMs.toFixed(0)}, layout ${ps.layoutMs.toFixed(1)}, style ${ps.styleMs.toFixed(1)}), ` +
          `${ps.layouts.toFixed(1)} layouts/s, ${ps.styleRecalcs.toFixed(1)} style recalcs/s; ` +
          `view drawn at ${p.renderScale.scale} of full resolution, charts at ${p.renderScale.chartRate} of their rate (${p.renderScale.changes} changes)`,
      );
      for (const row of p.breakdown ?? [])
        console.log(`    ${row.msPerS.toFixed(1).padStart(7)} ms/s  ${row.name}`);
    }
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
    await d.release();
    if (errors.length > 0) {
      console.error(`page errors on ${name}: ${errors.join('; ')}`);
      process.exitCode = 1;
    }
  } finally {
    await session.close();
  }
  return out;
}

async function main(): Promise<void> {
  if (process.argv.includes('--minutes')) {
    await soak(arg('minutes', 5));
    return;
  }
  const seconds = arg('seconds', 20);
  const rates = listArg('throttle', '1,4').map(Number);
  const profiles: Profile[] = [];
  for (const v of listArg('viewports', 'desktop,phone')) {
    profiles.push(...(await profileViewport(v, rates, seconds)));
  }
  // The lab running all tests on two setups while the car is driven (./lab-browser-bench.ts).
  const lab = process.argv.includes('--no-lab') ? null : await labBrowserBench(width, height);
  // Three shadow cars, the replay and every chart (bench/shadow-browser-bench.ts).
  const shadows = process.argv.includes('--no-shadows')
    ? null
    : await shadowBrowserBench(seconds, width, height);
  const result = { profiles, lab, shadows, loadAverage: loadavg() };
  writeFileSync(outPath, `${JSON.stringify(result, null, 2)}\n`);
  console.log(`written to ${outPath} (machine load average ${loadavg()[0]!.toFixed(2)})`);
  for (const p of profiles) {
    if (p.cpuThrottle === 4 && (p.fps < 58 || p.over25MsPct >= 1)) {
      console.log(`  below the 4× target on ${p.viewport}: ≥ 58 fps and < 1 % over 25 ms`);
    }
  }
}

/** The soak: minutes of the drive on the desktop viewport, heap and frame figures over time. */
async function soak(minutes: number): Promise<void> {
  const session = await startSession({ width, height });
  const page: Page = session.context.pages()[0] ?? (await session.context.newPage());
  const errors: string[] = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  try {
    const cdp = await session.context.newCDPSession(page);
    await cdp.send('HeapProfiler.enable');
    await page.goto(session.url, { waitUntil: 'load' });
    await page.waitForFunction(() => window.__sandbox?.telemetry.mounted === true);
    if (await page.evaluate(() => window.__sandbox!.helpVisible)) await page.keyboard.press('h');
    const charts = await page.evaluate(() => window.__sandbox!.telemetry.visibleCharts());
    const firstFrameMs = await page.evaluate(() => window.__sandbox!.frameStats().firstFrameMs);

    // Warm-up: 20 s of the drive, so that the code is compiled and the charts are full.
    const held = new Set<string>();
    const drive = async (t: number): Promise<void> => {
      const want = new Set(keysAt(t));
      for (const k of [...held]) {
        if (!want.has(k)) {
          await page.keyboard.up(k);
          held.delete(k);
        }
      }
      for (const k of want) {
        if (!held.has(k)) {
          await page.keyboard.down(k);
          held.add(k);
        }
      }
    };
    const warmEnd = Date.now() + 20_000;
    while (Date.now() < warmEnd) {
      await drive((Date.now() - warmEnd + 20_000) / 1000);
      await wait(250);
    }
    const before = await heapAfterGc(cdp);
    console.log(
      `heap before: ${(before.usedBytes / 2 ** 20).toFixed(2)} MiB used, ${before.nodes} DOM nodes, ${before.jsEventListeners} listeners`,
    );

    const frameMs: number[] = [];
    const intervals: number[] = [];
    const redrawMs: number[] = [];
    const windows: { atS: number; fps: number; frameP95Ms: number; redrawP95Ms: number }[] = [];
    const heapTrace: { atS: number; usedMiB: number; nodes: number }[] = [];
    let lastFrames = await page.evaluate(() => window.__sandbox!.frameStats().frames);
    await page.evaluate(() => window.__sandbox!.telemetry.resetRedrawStats());
    const t0 = Date.now();
    const endMs = t0 + minutes * 60_000;
    let nextRead = t0 + 5000;
    let nextHeap = t0 + 60_000;
    let nextReset = t0 + 100_000;
    let windowFrames: number[] = [];
    let windowIntervals: number[] = [];
    let windowRedraws: number[] = [];
    let nextWindow = t0 + 10_000;
    let shifts = 0;
    while (Date.now() < endMs) {
      const now = Date.now();
      const t = (now - t0) / 1000;
      await drive(t);
      // A manual shift down and up again now and then (the automatic is on: it takes over).
      if (Math.floor(t / 7) > shifts) {
        shifts = Math.floor(t / 7);
        await page.keyboard.press(shifts % 2 === 0 ? 'e' : 'q');
      }
      if (now >= nextReset) {
        nextReset += 100_000;
        await page.keyboard.press('r');
      }
      if (now >= nextRead) {
        nextRead += 5000;
        const r = await page.evaluate((f0) => {
          const h = window.__sandbox!;
          const frames = h.frameStats().frames;
          const log = h.frameLog(frames - f0);
          const redraws = h.telemetry.redrawDurations();
          h.telemetry.resetRedrawStats();
          return { frames, log, redraws };
        }, lastFrames);
        lastFrames = r.frames;
        frameMs.push(...r.log.frameMs);
        windowFrames.push(...r.log.frameMs);
        const iv = r.log.intervalMs.filter((x) => Number.isFinite(x));
        intervals.push(...iv);
        windowIntervals.push(...iv);
        redrawMs.push(...r.redraws);
        windowRedraws.push(...r.redraws);
      }
      if (now >= nextWindow) {
        nextWindow += 10_000;
        const sum = windowIntervals.reduce((a, b) => a + b, 0);
        windows.push({
          atS: Math.round(t),
          fps: sum > 0 ? (1000 * windowIntervals.length) / sum : 0,
          frameP95Ms: percentile(windowFrames, 0.95),
          redrawP95Ms: percentile(windowRedraws, 0.95),
        });
        windowFrames = [];
        windowIntervals = [];
        windowRedraws = [];
      }
      if (now >= nextHeap && now + 30_000 < endMs) {
        nextHeap += 60_000;
        const h = await heapAfterGc(cdp);
        heapTrace.push({
          atS: Math.round(t),
          usedMiB: +(h.usedBytes / 2 ** 20).toFixed(3),
          nodes: h.nodes,
        });
        console.log(
          `${Math.round(t)} s: heap after GC ${(h.usedBytes / 2 ** 20).toFixed(3)} MiB, ${h.nodes} DOM nodes; last 10 s window ${windows[windows.length - 1]?.fps.toFixed(1) ?? '?'} fps`,
        );
      }
      await wait(250);
    }
    for (const k of held) await page.keyboard.up(k);
    const seconds = (Date.now() - t0) / 1000;
    const after = await heapAfterGc(cdp);
    const sum = intervals.reduce((a, b) => a + b, 0);
    const result = {
      minutes,
      seconds,
      viewport: `${width}x${height} @1x`,
      chartsLive: charts,
      firstFrameMs,
      frames: frameMs.length,
      fps: (1000 * intervals.length) / sum,
      framesOver20Ms: intervals.filter((x) => x > 20).length,
      wholeFrameMs: {
        p50: percentile(frameMs, 0.5),
        p95: percentile(frameMs, 0.95),
        max: percentile(frameMs, 1),
      },
      telemetryRedrawMs: {
        count: redrawMs.length,
        p50: percentile(redrawMs, 0.5),
        p95: percentile(redrawMs, 0.95),
        max: percentile(redrawMs, 1),
      },
      worstWindow: {
        fps: Math.min(...windows.map((w) => w.fps)),
        frameP95Ms: Math.max(...windows.map((w) => w.frameP95Ms)),
        redrawP95Ms: Math.max(...windows.map((w) => w.redrawP95Ms)),
      },
      heapBefore: before,
      heapAfter: after,
      heapChange: (after.usedBytes - before.usedBytes) / before.usedBytes,
      heapTrace,
      windows,
      loadAverage: loadavg(),
      errors,
      chromium: await page.evaluate(() => navigator.userAgent),
    };
    writeFileSync(outPath, `${JSON.stringify(result, null, 2)}\n`);
    const mib = (b: number) => (b / 2 ** 20).toFixed(2);
    console.log(
      [
        `browser bench, ${minutes} min drive (${seconds.toFixed(0)} s), ${charts.length} charts live, ${width}×${height}; written to ${outPath}`,
        `  heap after GC: before ${mib(before.usedBytes)} MiB, after ${mib(after.usedBytes)} MiB (${(result.heapChange * 100).toFixed(1)} %); DOM nodes ${before.nodes} → ${after.nodes}, listeners ${before.jsEventListeners} → ${after.jsEventListeners}`,
        `  ${result.fps.toFixed(2)} fps over ${result.frames} frames (${result.framesOver20Ms} intervals over 20 ms); worst 10 s window ${result.worstWindow.fps.toFixed(1)} fps`,
        `  whole frame (page's clock): p50 ${result.wholeFrameMs.p50.toFixed(2)} ms, p95 ${result.wholeFrameMs.p95.toFixed(2)} ms, max ${result.wholeFrameMs.max.toFixed(2)} ms; worst window p95 ${result.worstWindow.frameP95Ms.toFixed(2)} ms`,
        `  telemetry redraw: p50 ${result.telemetryRedrawMs.p50.toFixed(2)} ms, p95 ${result.telemetryRedrawMs.p95.toFixed(2)} ms, max ${result.telemetryRedrawMs.max.toFixed(2)} ms over ${result.telemetryRedrawMs.count} frames; worst window p95 ${result.worstWindow.redrawP95Ms.toFixed(2)} ms`,
        `  first frame ${firstFrameMs.toFixed(1)} ms after navigation; console errors: ${errors.length}`,
      ].join('\n'),
    );
    if (errors.length > 0) process.exitCode = 1;
  } finally {
    await session.close();
  }
}

await main();
