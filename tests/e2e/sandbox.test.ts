/**
 * The driving sandbox in a real headless Chromium: load the built page, drive it from the
 * keyboard, and read the state through the page's read-only hook `window.__sandbox` (not
 * through pixels). Screenshots go to test-results/. The speed figures (fps, main-thread time
 * per frame, first frame) are `npm run bench:browser`'s: a test keeps only bounds that no busy
 * machine can miss.
 *
 * Without Chromium at $CHROMIUM_PATH (default /usr/bin/chromium) these tests are skipped with
 * a message, unless CI=true, where a missing browser fails the run.
 */
import { writeFileSync } from 'node:fs';
import type { CDPSession, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { START } from '../../src/app';
import {
  CHROMIUM_PATH,
  type Session,
  browserAvailability,
  resultPath,
  startSession,
  until,
  wait,
  watchErrors,
} from './harness';

const { available, required } = browserAvailability();
if (!available) {
  console.warn(
    required
      ? `CI=true and Chromium is missing at ${CHROMIUM_PATH}: the browser tests fail.`
      : `Chromium not found at ${CHROMIUM_PATH}: skipping the browser tests ` +
          '(install it with `apt-get install -y chromium`, or set CHROMIUM_PATH; under CI=true this is a failure).',
  );
}

describe.runIf(!available && required)('browser tests under CI', () => {
  it(`need Chromium at ${CHROMIUM_PATH}`, () => {
    throw new Error(
      `CI=true but no Chromium at ${CHROMIUM_PATH}; install it (apt-get install -y chromium).`,
    );
  });
});

/** Everything the hook shows, read in one round trip. */
function snapshot(page: Page) {
  return page.evaluate(() => {
    const h = window.__sandbox!;
    return {
      speedMps: h.speedMps,
      vLongMps: h.vLongMps,
      headingRad: h.headingRad,
      xM: h.xM,
      yM: h.yM,
      gear: h.gear,
      engineRpm: h.engineRpm,
      steerAngleRad: h.steerAngleRad,
      timeS: h.timeS,
      throttle: h.throttle,
      brake: h.brake,
      paused: h.paused,
      autoShift: h.autoShift,
      camera: h.camera,
      pxPerM: h.pxPerM,
      debug: h.debug,
      units: h.units,
      helpVisible: h.helpVisible,
      skidSegments: h.skidSegments,
      smokePuffs: h.smokePuffs,
      canvasPx: h.renderScale.fullPx,
      stats: h.frameStats(),
    };
  });
}

/** The view's CSS box, px (rounded as the canvas backing store is at ratio 1). */
function viewBox(page: Page): Promise<{ width: number; height: number }> {
  return page.evaluate(() => {
    const r = document.getElementById('view')!.getBoundingClientRect();
    return { width: Math.round(r.width), height: Math.round(r.height) };
  });
}

describe.skipIf(!available)('the sandbox in headless Chromium', () => {
  let session: Session;
  let page: Page;
  let cdp: CDPSession;
  let errors: string[];
  const perf: Record<string, unknown> = {};

  beforeAll(async () => {
    session = await startSession();
    page = session.context.pages()[0] ?? (await session.context.newPage());
    errors = watchErrors(page);
    cdp = await session.context.newCDPSession(page);
    // A running browser, as a user's is: the measured load is the page's, not Chromium's start.
    await page.goto('about:blank');
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('loads the built page and draws the first frame', async () => {
    await page.goto(session.url, { waitUntil: 'load' });
    await until(page, 'h.frameStats().frames >= 10');
    const s = await snapshot(page);
    const paint = await page.evaluate(() =>
      Object.fromEntries(
        [...performance.getEntriesByType('paint'), ...performance.getEntriesByType('mark')].map(
          (p) => [p.name, p.startTime],
        ),
      ),
    );
    const nav = await page.evaluate(() => {
      const n = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming;
      return {
        requestStart: n.requestStart,
        responseEnd: n.responseEnd,
        domInteractive: n.domInteractive,
      };
    });
    perf.firstFrameBreakdownMs = {
      ...nav,
      scriptStart: paint['sandbox:script'] ?? null,
      appConstructed: paint['sandbox:constructed'] ?? null,
      firstFrameDrawn: s.stats.firstFrameMs,
    };
    perf.firstFrameMs = s.stats.firstFrameMs;
    perf.firstContentfulPaintMs = paint['first-contentful-paint'] ?? null;
    console.log(
      `first frame drawn ${s.stats.firstFrameMs.toFixed(1)} ms after navigation start; ` +
        `first contentful paint ${String(paint['first-contentful-paint']?.toFixed(1))} ms ` +
        `(${JSON.stringify(perf.firstFrameBreakdownMs)})`,
    );
    // Drawn, and soon: a bound no busy machine misses (the speed is `npm run bench:browser`'s).
    expect(s.stats.firstFrameMs).toBeGreaterThan(0);
    expect(s.stats.firstFrameMs).toBeLessThan(15_000);
    // The first visit shows the help; the car waits at the start.
    expect(s.helpVisible).toBe(true);
    expect(s.xM).toBeCloseTo(START.xM, 6);
    expect(s.speedMps).toBe(0);
    expect(s.gear).toBe(1);
    // The canvas fills the view (the viewport less the telemetry and panel columns) at the
    // device pixel ratio (1 here).
    const box = await viewBox(page);
    expect(box.width).toBeGreaterThan(500);
    expect(box.height).toBe(720);
    expect(s.canvasPx).toEqual(box);
    // The quality ladder's measure of each frame's main-thread time (to the next task) runs
    // in the browser: a reading for most frames, none negative or absurd.
    const busy = await page.evaluate(() => window.__sandbox!.busyLog(8));
    expect(busy.length).toBeGreaterThanOrEqual(5);
    for (const ms of busy) expect(ms >= 0 && ms < 10_000).toBe(true);
    await page.screenshot({ path: resultPath('e2e-first-visit.png') });
    await page.keyboard.press('h');
    expect((await snapshot(page)).helpVisible).toBe(false);
  });

  it('holding ArrowUp: the speed rises and the automatic shifts up', async () => {
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 8');
    await page.screenshot({ path: resultPath('e2e-driving.png') });
    await until(page, 'h.gear >= 2 && h.speedMps > 15', 15_000);
    const s = await snapshot(page);
    await page.keyboard.up('ArrowUp');
    expect(s.throttle).toBeGreaterThan(0.9);
    expect(Math.abs(s.headingRad)).toBeLessThan(0.05);
    expect(s.xM).toBeGreaterThan(START.xM + 10);
  });

  it('steering changes the heading: left counter-clockwise, right clockwise', async () => {
    await page.keyboard.press('r');
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 12');
    await page.keyboard.up('ArrowUp');
    const h0 = (await snapshot(page)).headingRad;
    await page.keyboard.down('ArrowLeft');
    await wait(800);
    const left = await snapshot(page);
    await page.keyboard.up('ArrowLeft');
    expect(left.steerAngleRad).toBeGreaterThan(0);
    expect(left.headingRad - h0).toBeGreaterThan(0.3);
    await page.keyboard.down('ArrowRight');
    await wait(1200);
    const right = await snapshot(page);
    await page.keyboard.up('ArrowRight');
    expect(right.steerAngleRad).toBeLessThan(0);
    expect(right.headingRad).toBeLessThan(left.headingRad - 0.2);
  });

  it('braking stops the car; holding the brake at a stop reverses; "go" brings first gear back', async () => {
    await page.keyboard.press('r');
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 10');
    await page.keyboard.up('ArrowUp');
    await page.keyboard.down('ArrowDown');
    await until(page, 'h.brake > 0.9');
    await until(page, 'Math.abs(h.vLongMps) < 0.05');
    expect((await snapshot(page)).gear).toBeGreaterThanOrEqual(1);
    await until(page, 'h.gear === -1 && h.vLongMps < -0.5');
    await page.keyboard.up('ArrowDown');
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.gear === 1 && h.vLongMps > 0.5');
    await page.keyboard.up('ArrowUp');
  });

  it('shifts with E and Q (through N and R), and in manual the rpm follows the ratio', async () => {
    await page.keyboard.press('r');
    await until(page, 'h.speedMps === 0 && h.gear === 1');
    // Each press is a gear request that the next physics step applies.
    const steps: [string, number][] = [
      ['e', 2],
      ['q', 1],
      ['q', 0],
      ['q', -1],
      ['e', 0],
      ['e', 1],
    ];
    for (const [k, gear] of steps) {
      await page.keyboard.press(k);
      await until(page, `h.gear === ${gear}`);
    }
    // Manual gearbox: first gear up to the rev limiter, then shift up.
    await page.keyboard.press('t');
    expect((await snapshot(page)).autoShift).toBe(false);
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.engineRpm > 5700');
    const before = await snapshot(page);
    expect(before.gear).toBe(1);
    await page.keyboard.press('e');
    await until(page, 'h.gear === 2');
    const after = await snapshot(page);
    await page.keyboard.up('ArrowUp');
    expect(after.gear).toBe(2);
    // rpm' = rpm · x₂/x₁ (the lecture's shift rule), within the few ms between the reads.
    expect(after.engineRpm / before.engineRpm).toBeCloseTo(1.78 / 2.66, 1);
    await page.keyboard.press('t');
    expect((await snapshot(page)).autoShift).toBe(true);
  });

  it('pauses (P), single-steps one frame (.), and resumes', async () => {
    await page.keyboard.press('p');
    const p0 = await snapshot(page);
    expect(p0.paused).toBe(true);
    await wait(300);
    const p1 = await snapshot(page);
    expect(p1.timeS).toBe(p0.timeS);
    await page.keyboard.press('Period');
    const p2 = await snapshot(page);
    expect(p2.timeS - p1.timeS).toBeCloseTo(0.017, 6);
    expect(p2.paused).toBe(true);
    await page.keyboard.press('p');
    await wait(200);
    const p3 = await snapshot(page);
    expect(p3.paused).toBe(false);
    expect(p3.timeS).toBeGreaterThan(p2.timeS + 0.1);
  });

  it('resets the car (R) to the start, at rest', async () => {
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 5');
    await page.keyboard.up('ArrowUp');
    await page.keyboard.press('r');
    const s = await snapshot(page);
    expect(s.xM).toBe(START.xM);
    expect(s.yM).toBe(START.yM);
    expect(s.headingRad).toBe(START.headingRad);
    expect(s.speedMps).toBe(0);
    expect(s.gear).toBe(1);
  });

  it('releases held keys when the window loses focus (no stuck throttle)', async () => {
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.throttle > 0.5');
    await page.evaluate(() => window.dispatchEvent(new Event('blur')));
    await until(page, 'h.throttle === 0', 2000);
    await page.keyboard.up('ArrowUp');
  });

  it('a 2 s frame (a debugger pause, a long task) is clamped: no jump, no freeze', async () => {
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.speedMps > 5');
    const r = await page.evaluate(async () => {
      const h = window.__sandbox!;
      const before = {
        t: h.timeS,
        x: h.xM,
        y: h.yM,
        v: h.speedMps,
        clamped: h.frameStats().clampedFrames,
      };
      const end = performance.now() + 2000;
      while (performance.now() < end) {
        // Block the main thread for 2 s, as a breakpoint would.
      }
      // The first frame after the block, and one more.
      await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
      return {
        before,
        after: { t: h.timeS, x: h.xM, y: h.yM, clamped: h.frameStats().clampedFrames },
      };
    });
    await page.keyboard.up('ArrowUp');
    const dt = r.after.t - r.before.t;
    const moved = Math.hypot(r.after.x - r.before.x, r.after.y - r.before.y);
    console.log(
      `2 s block: ${dt.toFixed(3)} s simulated, ${moved.toFixed(2)} m moved at ${r.before.v.toFixed(1)} m/s`,
    );
    expect(r.after.clamped).toBe(r.before.clamped + 1);
    // At most the clamp (0.1 s) plus the one normal frame after it.
    expect(dt).toBeLessThan(0.1 + 0.04);
    expect(moved).toBeLessThan((r.before.v + 2) * 0.14);
    const f = (await snapshot(page)).stats.frames;
    await until(page, `h.frameStats().frames > ${f + 10}`);
  });

  it('a hidden tab releases the keys and costs no simulated time when it comes back', async () => {
    // Headless Chromium keeps a background tab "visible" (and its rAF running), so the
    // browser's visibilitychange is simulated; a 1.5 s block stands for the stopped frames.
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.throttle > 0.9');
    const r = await page.evaluate(async () => {
      const h = window.__sandbox!;
      const setHidden = (hidden: boolean) => {
        Object.defineProperty(document, 'hidden', { configurable: true, get: () => hidden });
        Object.defineProperty(document, 'visibilityState', {
          configurable: true,
          get: () => (hidden ? 'hidden' : 'visible'),
        });
        document.dispatchEvent(new Event('visibilitychange'));
      };
      const before = { t: h.timeS, clamped: h.frameStats().clampedFrames };
      setHidden(true);
      const end = performance.now() + 1500;
      while (performance.now() < end) {
        // No frames while hidden.
      }
      setHidden(false);
      await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
      const after = {
        t: h.timeS,
        clamped: h.frameStats().clampedFrames,
        request: h.intent.accelerate,
        throttle: h.throttle,
      };
      delete (document as unknown as Record<string, unknown>).hidden;
      delete (document as unknown as Record<string, unknown>).visibilityState;
      return { before, after };
    });
    await page.keyboard.up('ArrowUp');
    // The key is still down in the browser, but the page released it when hidden; the
    // shaped throttle is on its way down (its release ramp runs on simulated time).
    expect(r.after.request).toBe(0);
    expect(r.after.throttle).toBeLessThan(1);
    expect(r.after.clamped).toBe(r.before.clamped);
    // Counted, the 1.5 s would add at least one clamped frame, maxFrameS = 0.1 s; two frames of
    // a loaded machine stay below that (0.04 s failed at a load average of 30).
    expect(r.after.t - r.before.t).toBeLessThan(0.1);
    // Pressed again after coming back, it drives again.
    await page.keyboard.down('ArrowUp');
    await until(page, 'h.throttle > 0.5');
    await page.keyboard.up('ArrowUp');
  });

  it('follows the window size, the side columns and the pixel ratio (crisp on high-DPI screens)', async () => {
    await cdp.send('Emulation.setDeviceMetricsOverride', {
      width: 1000,
      height: 600,
      deviceScaleFactor: 2,
      mobile: false,
    });
    // 1000 px: one side column of 380 px (telemetry above the panel) beside the view.
    await until(
      page,
      'h.renderScale.fullPx.width === 2 * 620 && h.renderScale.fullPx.height === 1200',
    );
    // Straight from the emulated screen (2000 × 1200 device pixels).
    const shot = await cdp.send('Page.captureScreenshot', { format: 'png' });
    writeFileSync(resultPath('e2e-hidpi.png'), Buffer.from(shot.data, 'base64'));
    await cdp.send('Emulation.clearDeviceMetricsOverride');
    await page.setViewportSize({ width: 1280, height: 720 });
    // 1280 px: two columns beside the view, the telemetry (30 % of the width, at least
    // 360 px) and the panel (300 px).
    const telemetryPx = Math.max(360, 0.3 * 1280);
    await until(
      page,
      `Math.abs(h.renderScale.fullPx.width - (1280 - ${telemetryPx} - 300)) <= 1 && h.renderScale.fullPx.height === 720`,
    );
    expect(await viewBox(page)).toEqual((await snapshot(page)).canvasPx);
    // Below 900 px the columns go below the view, which keeps the whole width.
    await page.setViewportSize({ width: 800, height: 720 });
    await until(
      page,
      'h.renderScale.fullPx.width === 800 && h.renderScale.fullPx.height === Math.round(0.6 * 720)',
    );
    await page.setViewportSize({ width: 1280, height: 720 });
    await until(page, `Math.abs(h.renderScale.fullPx.width - (1280 - ${telemetryPx} - 300)) <= 1`);
  });

  it('debug overlay (F), rotating camera (C), wheel zoom, mph (U); skid marks and smoke', async () => {
    await page.keyboard.press('r');
    const z0 = (await snapshot(page)).pxPerM;
    // Over the middle of the view (the side columns scroll under the wheel).
    const box = await viewBox(page);
    await page.mouse.move(box.width / 2, box.height / 2);
    await page.mouse.wheel(0, -400);
    await until(page, `h.pxPerM > ${z0 * 1.3}`);
    await page.keyboard.press('f');
    await page.keyboard.press('c');
    await page.keyboard.press('u');
    // A power slide: full throttle and full lock lights up the rear tyres.
    await page.keyboard.down('ArrowUp');
    await wait(1200);
    await page.keyboard.down('ArrowLeft');
    await until(page, 'h.skidSegments > 20 && h.smokePuffs > 5');
    const s = await snapshot(page);
    expect(s.debug).toBe(true);
    expect(s.camera).toBe('rotating');
    expect(s.units).toBe('mph');
    await page.screenshot({ path: resultPath('e2e-debug-rotating.png') });
    await page.keyboard.up('ArrowLeft');
    await page.keyboard.up('ArrowUp');
    for (const k of ['f', 'c', 'u']) await page.keyboard.press(k);
    await page.mouse.wheel(0, 400);
    const t = await snapshot(page);
    expect([t.debug, t.camera, t.units]).toEqual([false, 'northUp', 'kmh']);
  });

  it('the cached ground (north-up) is the picture drawn anew, skid marks included', async () => {
    await page.keyboard.press('r');
    const r0 = await page.evaluate(() => window.__sandbox!.groundCache().redraws);
    const f0 = (await snapshot(page)).stats.frames;
    // A power slide lays skid marks; the cache adds them to its drawing as they come.
    await page.keyboard.down('ArrowUp');
    await wait(1000);
    await page.keyboard.down('ArrowLeft');
    await until(page, 'h.skidSegments > 60');
    await page.keyboard.press('p');
    await until(page, 'h.paused');
    const used = await page.evaluate(() => window.__sandbox!.groundCache());
    const frames = (await snapshot(page)).stats.frames - f0;
    expect(used.enabled).toBe(true);
    // The cache has drawn (a canvas without a 2-D context would leave it at 0 and the view
    // drawn directly, and the comparison below would compare that with itself), and during
    // the drive it was drawn anew now and then, not every frame.
    expect(used.redraws).toBeGreaterThan(0);
    expect(used.redraws - r0).toBeLessThan(frames / 2);
    await page.keyboard.up('ArrowLeft');
    await page.keyboard.up('ArrowUp');
    const diff = await page.evaluate(async () => {
      const h = window.__sandbox!;
      const canvas = document.getElementById('view-canvas') as HTMLCanvasElement;
      const ctx = canvas.getContext('2d')!;
      const frame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      await frame();
      const a = ctx.getImageData(0, 0, canvas.width, canvas.height).data.slice();
      h.groundCache(false);
      await frame();
      const b = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
      h.groundCache(true);
      let sum = 0;
      let big = 0;
      for (let i = 0; i < a.length; i += 4) {
        const d = Math.max(
          Math.abs(a[i]! - b[i]!),
          Math.abs(a[i + 1]! - b[i + 1]!),
          Math.abs(a[i + 2]! - b[i + 2]!),
        );
        sum += d;
        if (d > 40) big++;
      }
      return { mean: sum / (a.length / 4), bigShare: big / (a.length / 4) };
    });
    // The same picture but for the skid marks' joints and a fade step (one of eight levels);
    // a copy off by one pixel would differ along every grid line and kerb. (The marks added
    // one by one are checked in tests/unit/ground-cache.test.ts: here the car covers them.)
    expect(diff.mean).toBeLessThan(1);
    expect(diff.bigShare).toBeLessThan(0.002);
    await page.keyboard.press('p');
  });

  it('engine sound: off until M, then follows the rpm (V8 firing frequency rpm/15 Hz)', async () => {
    const off = await page.evaluate(() => window.__sandbox!.sound);
    expect(off.enabled).toBe(false);
    expect(off.state).toBe('none');
    await page.keyboard.press('m');
    await until(page, 'h.sound.enabled && h.sound.state === "running"', 5000);
    const on = await page.evaluate(() => ({
      ...window.__sandbox!.sound,
      rpm: window.__sandbox!.engineRpm,
    }));
    expect(on.hz).toBeCloseTo(on.rpm / 15, 0);
    await page.keyboard.press('m');
    await until(page, '!h.sound.enabled && h.sound.state !== "running"', 5000);
  });

  it('logged no console errors, page errors or failed requests', () => {
    expect(errors).toEqual([]);
  });
});
