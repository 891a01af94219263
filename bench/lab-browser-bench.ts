/**
 * The lab's case of `npm run bench:browser` (the "the page's lab running all tests for
 * two setups drops no frame below 55 fps"): on a desktop viewport at 1×, the car driven in
 * circles (full throttle, steering left: the rear tyres sliding), the frame intervals of
 *
 *  - 5 s of the drive alone and 5 s with a bare worker spinning (what any busy worker costs
 *    on the machine at the time: a 2-core machine shares its cores with the lab's worker);
 *  - the job (every test on the current setup and the hatchback, `window.__lab`) on a fresh
 *    worker; then, on the page reloaded, after its lab dialog was opened (which warms the
 *    worker, as choosing the tests does) and closed; then the same job again;
 *
 * each as fps, the worst 1-second window's fps and the longest frame, from the page's frame
 * log (read every 250 ms; it keeps 1024 frames).
 */
import type { Page } from 'playwright-core';
import { TEST_NAMES } from '../src/lab/types';
import { startSession, wait } from '../tests/e2e/harness';

/** Frame figures of one stretch of the lab case. */
export interface FrameFigures {
  seconds: number;
  frames: number;
  fps: number;
  /** The fewest frames in any 1 s window of the stretch (a window ending at each frame). */
  worst1sFps: number;
  longestFrameMs: number;
  over25MsPct: number;
}

/** What the lab case measured. */
export interface LabBench {
  viewport: string;
  setups: string[];
  tests: number;
  /** Runs reported by each job. */
  runs: number;
  /** The drive alone for 5 s just before the lab (the machine's state at the time). */
  alone: FrameFigures;
  /** The drive with a bare worker spinning for 5 s (what any busy worker costs here). */
  spin: FrameFigures;
  /** The first job (a fresh worker: its code is compiled as it goes). */
  cold: FrameFigures;
  /**
   * The job on a fresh page whose lab dialog was opened first (which warms its worker, as a
   * user's choosing tests does) and closed again.
   */
  warmedByDialog: FrameFigures;
  /** The same job again on the same worker. */
  warm: FrameFigures;
}

/** The figures of a run of rAF intervals, ms. */
function frameFigures(intervals: number[], seconds: number): FrameFigures {
  let worst = Infinity;
  let acc = 0;
  let lo = 0;
  let t = 0;
  for (let i = 0; i < intervals.length; i++) {
    t += intervals[i]!;
    acc += intervals[i]!;
    while (acc - intervals[lo]! >= 1000) acc -= intervals[lo++]!;
    if (t >= 1000) worst = Math.min(worst, ((i - lo + 1) * 1000) / acc);
  }
  const sum = intervals.reduce((a, b) => a + b, 0);
  return {
    seconds,
    frames: intervals.length,
    fps: (1000 * intervals.length) / sum,
    worst1sFps: worst,
    longestFrameMs: Math.max(...intervals),
    over25MsPct: (100 * intervals.filter((x) => x > 25).length) / intervals.length,
  };
}

/**
 * The lab case: the car is driven; first 5 s of the drive alone, then the page's lab runs
 * every test on two setups in its worker, twice (a fresh worker, then the same one warm). The
 * rAF intervals (read every 250 ms from the page's frame log, which keeps 1024 frames) give
 * each stretch's fps, worst 1-second window and longest frame.
 */
export async function labBrowserBench(width = 1400, height = 900): Promise<LabBench> {
  const vp = { viewport: { width, height }, label: `${width}x${height} @1x` };
  const session = await startSession(vp.viewport, {});
  try {
    const page: Page = session.context.pages()[0] ?? (await session.context.newPage());
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(session.url, { waitUntil: 'load' });
    await page.waitForFunction(
      () => window.__sandbox?.telemetry.mounted === true && !!window.__lab,
    );
    if (await page.evaluate(() => window.__sandbox!.helpVisible)) await page.keyboard.press('h');
    // The drive: full throttle and left held throughout (circles, the rear tyres sliding).
    await page.locator('#view-canvas').focus();
    await page.keyboard.down('ArrowUp');
    await page.keyboard.down('ArrowLeft');
    const drive = async (ms: number): Promise<void> => {
      const end = Date.now() + ms;
      while (Date.now() < end) {
        await wait(250);
      }
    };
    /** Drives while `busy()` (or for `ms`), collecting the frame intervals. */
    const stretch = async (opts: {
      ms?: number;
      lab?: boolean;
      spin?: boolean;
    }): Promise<FrameFigures> => {
      const setups = ['current', 'preset:hatchback'];
      const s0 = await page.evaluate(
        ({ lab, spin, ms, ids, tests }) => {
          if (spin) {
            const src = `const e = Date.now() + ${ms}; let x = 0; while (Date.now() < e) x += Math.sqrt(x + 1); postMessage(x);`;
            const w = new Worker(URL.createObjectURL(new Blob([src], { type: 'text/javascript' })));
            w.onmessage = () => w.terminate();
          }
          if (lab) {
            const l = window.__lab!;
            l.chooseTests(tests);
            l.chooseSetups(ids);
            l.run();
          }
          return { frames: window.__sandbox!.frameStats().frames, atMs: performance.now() };
        },
        {
          lab: opts.lab ?? false,
          spin: opts.spin ?? false,
          ms: opts.ms ?? 0,
          ids: setups,
          tests: [...TEST_NAMES],
        },
      );
      const intervals: number[] = [];
      let last = s0.frames;
      let nowMs: number;
      const endWall = Date.now() + (opts.ms ?? 300_000);
      for (;;) {
        await wait(250);
        const r = await page.evaluate((f0) => {
          const h = window.__sandbox!;
          const frames = h.frameStats().frames;
          return {
            frames,
            intervalMs: h.frameLog(frames - f0).intervalMs,
            running: window.__lab!.running,
            nowMs: performance.now(),
          };
        }, last);
        last = r.frames;
        nowMs = r.nowMs;
        intervals.push(...r.intervalMs.filter((x) => Number.isFinite(x)));
        if (opts.lab ? !r.running : Date.now() >= endWall) break;
        if (Date.now() >= endWall) throw new Error('the lab took more than 5 minutes');
      }
      return frameFigures(intervals, (nowMs - s0.atMs) / 1000);
    };
    await drive(5000);
    const alone = await stretch({ ms: 5000 });
    const spin = await stretch({ ms: 5000, spin: true });
    const cold = await stretch({ lab: true });
    // A fresh page: open the dialog (its worker warms while the user would choose), close it.
    await page.reload({ waitUntil: 'load' });
    await page.waitForFunction(
      () => window.__sandbox?.telemetry.mounted === true && !!window.__lab,
    );
    if (await page.evaluate(() => window.__sandbox!.helpVisible)) await page.keyboard.press('h');
    await page.evaluate(() => window.__lab!.open());
    await wait(3000);
    await page.evaluate(() => window.__lab!.close());
    await drive(2000);
    const warmedByDialog = await stretch({ lab: true });
    const warm = await stretch({ lab: true });
    await page.keyboard.up('ArrowLeft');
    await page.keyboard.up('ArrowUp');
    const info = await page.evaluate(() => ({
      runs: window.__lab!.columns.reduce((n, c) => n + c.reports.length, 0),
      tests: window.__lab!.chosenTests().length,
    }));
    const out: LabBench = {
      viewport: vp.label,
      setups: ['current', 'preset:hatchback'],
      tests: info.tests,
      runs: info.runs,
      alone,
      spin,
      cold,
      warmedByDialog,
      warm,
    };
    const line = (name: string, f: FrameFigures): string =>
      `  ${name}: ${f.seconds.toFixed(1)} s, ${f.fps.toFixed(1)} fps, worst 1 s window ${f.worst1sFps.toFixed(1)} fps, ` +
      `longest frame ${f.longestFrameMs.toFixed(1)} ms, ${f.over25MsPct.toFixed(2)} % over 25 ms` +
      (name.startsWith('lab') && f.worst1sFps < 55 ? ' (below the 55 fps target)' : '');
    console.log(
      [
        `lab, ${out.tests} tests × ${out.setups.length} setups (${out.runs} runs a job) while driving, ${vp.label}:`,
        line('drive alone', alone),
        line('a bare worker spinning', spin),
        line('lab, fresh worker', cold),
        line('lab, worker warmed by opening the dialog', warmedByDialog),
        line('lab, the same job again', warm),
      ].join('\n'),
    );
    if (errors.length > 0) {
      console.error(`page errors in the lab case: ${errors.join('; ')}`);
      process.exitCode = 1;
    }
    return out;
  } finally {
    await session.close();
  }
}
