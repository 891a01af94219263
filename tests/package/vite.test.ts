/**
 * The engine in a browser game: a project installs the packed tarball, Vite builds two pages
 * from it (the drive of examples/engine-node.mjs, and examples/vite-canvas), a small static
 * server serves them and headless Chromium runs them. The drive ends where `npm run sim` ends
 * it, bit for bit; the canvas page drives the car with the keyboard and draws it.
 */
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { type Server, createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize, sep } from 'node:path';
import { type Browser, type Page, chromium } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { CHROMIUM_ARGS, CHROMIUM_PATH, browserAvailability } from '../e2e/harness';
import { ROOT, packEngine, projectWith, simEnd } from './helpers';

const { available, required } = browserAvailability();
const SCENARIO = join(ROOT, 'examples/launch.json');
const VITE_BIN = join(ROOT, 'node_modules/vite/bin/vite.js');

/**
 * The page's script: examples/engine-node.mjs with the scenario imported (Vite bundles the
 * JSON) instead of read from a file; from `parseScenario` on, the same lines.
 */
function pageScript(): string {
  const example = readFileSync(join(ROOT, 'examples/engine-node.mjs'), 'utf8');
  const script = example
    .replace("import { readFileSync } from 'node:fs';\n", '')
    .replace(/^const path = .*\n/m, "import json from './launch.json';\n")
    .replace("JSON.parse(readFileSync(path, 'utf8'))", 'json');
  if (/readFileSync|process\.|node:/.test(script))
    throw new Error(
      'examples/engine-node.mjs changed: update pageScript() in tests/package/vite.test.ts',
    );
  return script;
}

/** The build's environment: without Vitest's NODE_ENV=test, the production build a game gets. */
function buildEnv(): NodeJS.ProcessEnv {
  const env: NodeJS.ProcessEnv = { ...process.env, NODE_ENV: 'production' };
  for (const k of Object.keys(env)) if (k.startsWith('VITEST') || k === 'TEST') delete env[k];
  return env;
}

const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.json': 'application/json',
  '.map': 'application/json',
};

/** Serves the files under `dir` on 127.0.0.1 at a free port. */
function serve(dir: string): Promise<{ server: Server; url: string }> {
  const server = createServer((req, res) => {
    const path = normalize(
      join(dir, decodeURIComponent(new URL(req.url ?? '/', 'http://h').pathname)),
    );
    let body: Buffer | undefined;
    try {
      if (path.startsWith(dir + sep)) body = readFileSync(path);
    } catch {
      body = undefined;
    }
    if (body === undefined) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(path)] ?? 'application/octet-stream' });
    res.end(body);
  });
  return new Promise((done) =>
    server.listen(0, '127.0.0.1', () =>
      done({ server, url: `http://127.0.0.1:${(server.address() as AddressInfo).port}` }),
    ),
  );
}

/** A Float64's bits, as 16 hex digits. */
const bits = (x: number): string => {
  const v = new DataView(new ArrayBuffer(8));
  v.setFloat64(0, x);
  return v.getBigUint64(0).toString(16).padStart(16, '0');
};

describe.runIf(!available && required)('the package in a Vite page under CI', () => {
  it(`needs Chromium at ${CHROMIUM_PATH}`, () => {
    throw new Error(`CI=true but no Chromium at ${CHROMIUM_PATH}`);
  });
});

describe.skipIf(!available)('the car-physics-engine package in a Vite page in Chromium', () => {
  let project = '';
  let url = '';
  let server: Server | undefined;
  let browser: Browser | undefined;

  beforeAll(async () => {
    project = projectWith(packEngine(), 'a-vite-game');
    const drive = join(project, 'drive');
    mkdirSync(drive);
    writeFileSync(
      join(drive, 'index.html'),
      '<!doctype html><title>drive</title><link rel="icon" href="data:,"><script type="module" src="./main.js"></script>',
    );
    writeFileSync(join(drive, 'main.js'), pageScript());
    copyFileSync(SCENARIO, join(drive, 'launch.json'));
    const canvas = join(project, 'canvas');
    mkdirSync(canvas);
    for (const f of ['index.html', 'main.js'])
      copyFileSync(join(ROOT, 'examples/vite-canvas', f), join(canvas, f));
    for (const page of ['drive', 'canvas']) {
      execFileSync(
        process.execPath,
        [VITE_BIN, 'build', page, '--base', './', '--logLevel', 'warn'],
        { cwd: project, stdio: ['ignore', 'ignore', 'inherit'], env: buildEnv() },
      );
    }
    ({ server, url } = await serve(project));
    browser = await chromium.launch({
      executablePath: CHROMIUM_PATH,
      headless: true,
      args: CHROMIUM_ARGS,
    });
  }, 180_000);

  afterAll(async () => {
    await browser?.close();
    await new Promise((done) => (server ? server.close(done) : done(undefined)));
    if (project) rmSync(project, { recursive: true, force: true });
  });

  /** A page of the built project, with its errors collected. */
  async function open(path: string): Promise<{ page: Page; errors: string[] }> {
    const page = await browser!.newPage({ viewport: { width: 800, height: 600 } });
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(m.text());
    });
    page.on('requestfailed', (r) => errors.push(`${r.url()} ${r.failure()?.errorText}`));
    await page.goto(`${url}/${path}`);
    return { page, errors };
  }

  it('prints the x, y and heading npm run sim ends the scenario with, bit for bit', async () => {
    const page = await browser!.newPage();
    const printed = page.waitForEvent('console', {
      predicate: (m) => m.type() === 'log',
      timeout: 30_000,
    });
    await page.goto(`${url}/drive/dist/index.html`);
    const text = (await printed).text();
    await page.close();
    const cli = simEnd(SCENARIO);
    expect(text).toBe(JSON.stringify(cli));
    const got = JSON.parse(text) as typeof cli;
    expect([got.x, got.y, got.heading].map(bits)).toEqual([cli.x, cli.y, cli.heading].map(bits));
    expect(Math.abs(got.x)).toBeGreaterThan(10);
  });

  it('examples/vite-canvas: the arrow keys drive the car, drawn at the view’s centre', async () => {
    const { page, errors } = await open('canvas/dist/index.html');
    const kmh = async () => parseFloat((await page.textContent('#hud')) ?? '');
    await page.waitForFunction(() => /km\/h/.test(document.getElementById('hud')!.textContent!));
    expect(Math.abs(await kmh())).toBeLessThan(1);
    await page.keyboard.down('ArrowUp');
    await page.waitForFunction(
      () => parseFloat(document.getElementById('hud')!.textContent!) >= 30,
      undefined,
      { timeout: 20_000 },
    );
    await page.keyboard.up('ArrowUp');
    // The camera follows the car: its red body is under the view's centre.
    const [r, g, b] = await page.evaluate(() => {
      const c = document.getElementById('view') as HTMLCanvasElement;
      return Array.from(c.getContext('2d')!.getImageData(c.width / 2, c.height / 2, 1, 1).data);
    });
    expect(r).toBeGreaterThan(150);
    expect(g! + b!).toBeLessThan(150);
    // ↓ brakes to a stop, then reverses.
    await page.keyboard.down('ArrowDown');
    await page.waitForFunction(
      () => /gear R/.test(document.getElementById('hud')!.textContent!),
      undefined,
      { timeout: 20_000 },
    );
    await page.waitForFunction(
      () => parseFloat(document.getElementById('hud')!.textContent!) <= -3,
      undefined,
      { timeout: 20_000 },
    );
    await page.keyboard.up('ArrowDown');
    await page.close();
    expect(errors).toEqual([]);
  });
});
