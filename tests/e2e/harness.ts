/**
 * End-to-end harness: builds the page with vite's build() API, serves it with vite's
 * preview() API in this process (127.0.0.1, a free port), and drives Debian's Chromium through
 * playwright-core with a fresh profile (docs/tests.md). Never downloads a browser.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { type BrowserContext, type CDPSession, type Page, chromium } from 'playwright-core';
import { type PreviewServer, preview } from 'vite';

export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
/** Vite's command line, run with this Node. */
const VITE_BIN = join(ROOT, 'node_modules', 'vite', 'bin', 'vite.js');
/** Where screenshots and perf.json go (gitignored). */
export const RESULTS_DIR = join(ROOT, 'test-results');

/** The browser: $CHROMIUM_PATH or Debian's. */
export const CHROMIUM_PATH = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** Chromium flags (docs/tests.md): headless, no sandbox in containers, no network chatter. */
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/** Whether the browser is there, and whether its absence must fail the run (CI=true). */
export function browserAvailability(): { available: boolean; required: boolean } {
  return {
    available: existsSync(CHROMIUM_PATH),
    required: /^(1|true|yes)$/i.test(process.env.CI ?? ''),
  };
}

/** A built and served page, and a browser on it. */
export interface Session {
  url: string;
  context: BrowserContext;
  close(): Promise<void>;
}

/**
 * The build's environment: this process's, less what Vitest sets (NODE_ENV=test would make
 * Vite build the page in a test mode, not the production build a user gets).
 */
function buildEnv(): NodeJS.ProcessEnv {
  const env: NodeJS.ProcessEnv = { ...process.env, NODE_ENV: 'production' };
  for (const k of Object.keys(env)) if (k.startsWith('VITEST') || k === 'TEST') delete env[k];
  return env;
}

/** Builds the app into a temporary directory and serves it on 127.0.0.1. */
export async function buildAndServe(): Promise<{
  url: string;
  server: PreviewServer;
  outDir: string;
}> {
  const outDir = mkdtempSync(join(tmpdir(), 'sandbox-e2e-dist-'));
  const configFile = join(ROOT, 'vite.config.ts');
  // The build runs in a child Node process: under tsx (the benchmarks) Vite's own code is
  // transformed with esbuild's keepNames, and the preload helper Vite copies into the page as
  // source text (Function.prototype.toString) would then call a `__name` the page lacks.
  execFileSync(
    process.execPath,
    [
      VITE_BIN,
      'build',
      '--config',
      configFile,
      '--outDir',
      outDir,
      '--emptyOutDir',
      '--bypass-lock',
      '--logLevel',
      'warn',
    ],
    { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'], env: buildEnv() },
  );
  const server = await preview({
    root: ROOT,
    configFile,
    logLevel: 'warn',
    build: { outDir },
    preview: { host: '127.0.0.1', port: 0, strictPort: false, open: false },
  });
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('vite preview did not report a URL');
  return { url, server, outDir };
}

/** How the browser presents itself: a touch screen (a phone), its pixel ratio. */
export interface DeviceOptions {
  /** Touch events and touch points (`navigator.maxTouchPoints`). Default false. */
  hasTouch?: boolean;
  /** A mobile viewport (the meta viewport is honoured, `pointer: coarse`). Default false. */
  isMobile?: boolean;
  /** Device pixel ratio. Default 1. */
  deviceScaleFactor?: number;
}

/** Builds, serves and launches Chromium with a fresh profile in a temporary directory. */
export async function startSession(
  viewport = { width: 1280, height: 720 },
  device: DeviceOptions = {},
): Promise<Session> {
  const { url, server, outDir } = await buildAndServe();
  const profile = mkdtempSync(join(tmpdir(), 'sandbox-e2e-profile-'));
  let context: BrowserContext;
  try {
    context = await chromium.launchPersistentContext(profile, {
      executablePath: CHROMIUM_PATH,
      headless: true,
      args: CHROMIUM_ARGS,
      viewport,
      deviceScaleFactor: device.deviceScaleFactor ?? 1,
      hasTouch: device.hasTouch ?? false,
      isMobile: device.isMobile ?? false,
    });
  } catch (e) {
    await server.close();
    throw e;
  }
  return {
    url,
    context,
    async close() {
      await context.close().catch(() => undefined);
      await server.close();
      rmSync(profile, { recursive: true, force: true });
      rmSync(outDir, { recursive: true, force: true });
    },
  };
}

/** Makes sure test-results/ exists and returns a path in it. */
export function resultPath(name: string): string {
  mkdirSync(RESULTS_DIR, { recursive: true });
  return join(RESULTS_DIR, name);
}

/** The axe-core script (node_modules), to inject into a page. */
export function axeSource(): string {
  return readFileSync(join(ROOT, 'node_modules/axe-core/axe.min.js'), 'utf8');
}

/** One accessibility violation axe-core found: the rule, its impact and where. */
export interface AxeViolation {
  id: string;
  impact: string | null;
  help: string;
  targets: string[];
}

/** Runs axe-core on the page as it is now (WCAG 2 A/AA and best practices); returns the violations. */
export async function axeViolations(page: Page): Promise<AxeViolation[]> {
  const loaded = await page.evaluate(() => 'axe' in window);
  if (!loaded) await page.addScriptTag({ content: axeSource() });
  return page.evaluate(async () => {
    const axe = (
      window as unknown as {
        axe: {
          run(ctx: Document): Promise<{
            violations: {
              id: string;
              impact: string | null;
              help: string;
              nodes: { target: string[] }[];
            }[];
          }>;
        };
      }
    ).axe;
    const r = await axe.run(document);
    return r.violations.map((v) => ({
      id: v.id,
      impact: v.impact,
      help: v.help,
      targets: v.nodes.map((n) => n.target.join(' ')),
    }));
  });
}

/** Collects console errors, page errors and failed requests of a page. */
export function watchErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console.error: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) =>
    errors.push(`request failed: ${r.url()} ${r.failure()?.errorText}`),
  );
  page.on('response', (r) => {
    if (r.status() >= 400) errors.push(`HTTP ${r.status()}: ${r.url()}`);
  });
  return errors;
}

interface TraceEvent {
  name: string;
  ph: string;
  ts: number;
  dur?: number;
  pid: number;
  tid: number;
  args?: { name?: string };
}

/** Main-thread time per frame from a Chromium trace, ms. */
export interface MainThreadFigures {
  frames: number;
  p50Ms: number;
  p95Ms: number;
  maxMs: number;
  meanMs: number;
}

/**
 * Records a trace of `ms` milliseconds and returns the renderer main thread's busy time per
 * frame: the sum of its top-level tasks between successive animation-frame callbacks. This
 * counts everything the main thread does for a frame, including Blink's paint and commit and
 * the canvas's rasterisation, which the page's own clock around its frame callback cannot see.
 */
export async function traceMainThread(cdp: CDPSession, ms: number): Promise<MainThreadFigures> {
  const events: TraceEvent[] = [];
  const onData = (e: { value: object[] }) => events.push(...(e.value as TraceEvent[]));
  cdp.on('Tracing.dataCollected', onData);
  const done = new Promise<void>((r) => cdp.once('Tracing.tracingComplete', () => r()));
  await cdp.send('Tracing.start', {
    traceConfig: { includedCategories: ['devtools.timeline', 'toplevel'] },
    transferMode: 'ReportEvents',
  });
  await new Promise((r) => setTimeout(r, ms));
  await cdp.send('Tracing.end');
  await done;
  cdp.off('Tracing.dataCollected', onData);

  // The page's renderer main thread is the one that ran the animation-frame callbacks.
  const rafs = events.filter((e) => e.name === 'FireAnimationFrame' && e.ph === 'X');
  if (rafs.length < 3) throw new Error(`trace holds only ${rafs.length} animation frames`);
  const pid = rafs[0]!.pid;
  const tid = rafs[0]!.tid;
  const starts = rafs
    .filter((e) => e.pid === pid && e.tid === tid)
    .map((e) => e.ts)
    .sort((a, b) => a - b);
  const tasks = events
    .filter(
      (e) =>
        e.pid === pid &&
        e.tid === tid &&
        e.ph === 'X' &&
        e.name === 'ThreadControllerImpl::RunTask' &&
        e.dur !== undefined,
    )
    .sort((a, b) => a.ts - b.ts);
  const perFrame = new Array<number>(starts.length - 1).fill(0);
  // A frame's window runs from a callback's start to the next one's (the rAF task itself
  // starts a little before its callback: shift the window back by a millisecond).
  let f = 0;
  for (const t of tasks) {
    const ts = t.ts + 1000;
    while (f < starts.length - 1 && ts >= starts[f + 1]!) f++;
    if (ts >= starts[0]! && f < perFrame.length) perFrame[f]! += t.dur! / 1000;
  }
  const sorted = perFrame.slice().sort((a, b) => a - b);
  const q = (p: number) => sorted[Math.min(sorted.length - 1, Math.ceil(p * sorted.length) - 1)]!;
  return {
    frames: perFrame.length,
    p50Ms: q(0.5),
    p95Ms: q(0.95),
    maxMs: sorted[sorted.length - 1]!,
    meanMs: perFrame.reduce((a, b) => a + b, 0) / perFrame.length,
  };
}

/** Resolves after `ms` milliseconds. */
export const wait = (ms: number): Promise<void> => new Promise((r) => setTimeout(r, ms));

/**
 * Waits until `pred` holds, polled in the page every 20 ms. The predicate sees the page's hook
 * as `h` (`window.__sandbox`, which must be there) and the lab's hook as `lab` (`window.__lab`,
 * possibly undefined).
 */
export async function until(page: Page, pred: string, timeoutMs = 10_000): Promise<void> {
  await page.waitForFunction(
    `(() => { const h = window.__sandbox; const lab = window.__lab; return !!h && (${pred}); })()`,
    undefined,
    { timeout: timeoutMs, polling: 20 },
  );
}

/** Closes the help with its Close button if it is open, and waits until it is gone. */
export async function closeHelp(page: Page): Promise<void> {
  if (await page.evaluate(() => window.__sandbox!.helpVisible)) {
    await page.getByRole('button', { name: 'Close' }).click();
    await until(page, '!h.helpVisible');
  }
}

/** A rectangle in CSS px. */
export type Rect = { x: number; y: number; width: number; height: number };

/** Whether two rectangles share some area (touching edges do not count). */
export const overlaps = (a: Rect, b: Rect): boolean =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

/** How `openPage` waits for the page once it has loaded. */
export interface OpenPageOptions {
  /** The `until` predicate that says the page is ready. Default: more than 5 frames drawn. */
  ready?: string;
  /** How long to wait for `ready`, ms. Default 30 000. */
  readyTimeoutMs?: number;
  /** Close the help once the page is ready. Default true. */
  closeHelp?: boolean;
}

/**
 * Starts a session (`startSession`), opens its page with the errors watched (`watchErrors`),
 * loads the app, waits until it is ready and closes the help. If any of that fails, the
 * session is closed before the error is thrown.
 */
export async function openPage(
  viewport?: { width: number; height: number },
  device?: DeviceOptions,
  options: OpenPageOptions = {},
): Promise<{ session: Session; page: Page; errors: string[] }> {
  const session = await startSession(viewport, device);
  try {
    const page = session.context.pages()[0] ?? (await session.context.newPage());
    const errors = watchErrors(page);
    await page.goto(session.url, { waitUntil: 'load' });
    await until(
      page,
      options.ready ?? 'h.frameStats().frames > 5',
      options.readyTimeoutMs ?? 30_000,
    );
    if (options.closeHelp ?? true) await closeHelp(page);
    return { session, page, errors };
  } catch (e) {
    await session.close();
    throw e;
  }
}
