/**
 * The page on a phone (390 × 844 CSS px, a touch screen, pixel ratio 3) in headless Chromium,
 * driven by touch alone: the on-screen buttons accelerate, steer both ways while accelerating
 * (two fingers at once), brake to a stop and pull the handbrake. The HUD's parts, its chips
 * and the buttons must not overlap (the hook's `layout()`), and axe-core must find no
 * accessibility violation, on the phone (touch controls and help shown) and on a desktop.
 * A desktop without a touch screen shows the buttons on the first touch.
 *
 * Touches are sent through CDP `Input.dispatchTouchEvent` with every finger that is down, so
 * the page sees real multi-touch pointer events. Screenshots go to test-results/.
 */
import type { CDPSession, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { ScreenLayout } from '../../src/page-hook';
import {
  type Rect,
  type Session,
  axeViolations,
  browserAvailability,
  openPage,
  overlaps,
  resultPath,
  startSession,
  until,
  wait,
  watchErrors,
} from './harness';

const { available } = browserAvailability();
const PHONE = { width: 390, height: 844 };

const layout = (page: Page): Promise<ScreenLayout> =>
  page.evaluate(() => window.__sandbox!.layout());

/** Every rectangle of the layout that must not overlap another, by name. */
function drawnRects(l: ScreenLayout): [string, Rect][] {
  return [
    // The chips' block holds the chips; each chip counts on its own.
    ...Object.entries(l.hud)
      .filter(([name]) => name !== 'chips')
      .map(([name, r]): [string, Rect] => [`hud ${name}`, r]),
    ...Object.entries(l.chips).map(([name, r]): [string, Rect] => [`chip ${name}`, r]),
    ...Object.entries(l.touch).map(([name, r]): [string, Rect] => [`button ${name}`, r]),
    ...Object.entries(l.overlays).map(([name, r]): [string, Rect] => [`bar ${name}`, r]),
  ];
}

/** The fingers on the screen, by id, and the CDP calls that move them. */
class Fingers {
  private readonly down = new Map<number, { x: number; y: number }>();
  private nextId = 1;

  constructor(
    private readonly cdp: CDPSession,
    private readonly page: Page,
  ) {}

  /** Puts a finger on the centre of the touch button `name`; returns its id. */
  async press(name: string): Promise<number> {
    const r = (await layout(this.page)).touch[name];
    if (!r) throw new Error(`no touch button ${name}`);
    const id = this.nextId++;
    this.down.set(id, { x: r.x + r.width / 2, y: r.y + r.height / 2 });
    await this.cdp.send('Input.dispatchTouchEvent', {
      type: 'touchStart',
      touchPoints: this.points(),
    });
    return id;
  }

  /** Lifts one finger (the others stay down). */
  async lift(id: number): Promise<void> {
    const p = this.down.get(id);
    if (!p) return;
    this.down.delete(id);
    // Chromium releases the points a touchEnd names (all of them when it names none).
    await this.cdp.send('Input.dispatchTouchEvent', {
      type: 'touchEnd',
      touchPoints: [{ x: p.x, y: p.y, id }],
    });
  }

  /** Lifts every finger. */
  async liftAll(): Promise<void> {
    if (this.down.size === 0) return;
    this.down.clear();
    await this.cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  }

  /** Taps the touch button or element centre at (x, y). */
  async tapAt(x: number, y: number): Promise<void> {
    const id = this.nextId++;
    await this.cdp.send('Input.dispatchTouchEvent', {
      type: 'touchStart',
      touchPoints: [{ x, y, id }],
    });
    await this.cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  }

  private points() {
    return [...this.down].map(([id, p]) => ({
      x: p.x,
      y: p.y,
      id,
      radiusX: 8,
      radiusY: 8,
      force: 1,
    }));
  }
}

describe.skipIf(!available)('the page on a phone, driven by touch', () => {
  let session: Session;
  let page: Page;
  let cdp: CDPSession;
  let fingers: Fingers;
  let errors: string[];

  beforeAll(async () => {
    session = await startSession(PHONE, { hasTouch: true, isMobile: true, deviceScaleFactor: 3 });
    page = session.context.pages()[0] ?? (await session.context.newPage());
    errors = watchErrors(page);
    cdp = await session.context.newCDPSession(page);
    fingers = new Fingers(cdp, page);
    await page.goto(session.url, { waitUntil: 'load' });
    await until(page, 'h.telemetry.mounted && h.frameStats().frames > 5', 30_000);
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('shows the touch controls and a help that explains them, with a Close button', async () => {
    expect(await page.evaluate(() => window.__sandbox!.touchShown)).toBe(true);
    for (const name of ['Throttle', 'Brake', 'Steer left', 'Steer right', 'Handbrake']) {
      await expect(page.getByRole('button', { name, exact: true }).isVisible()).resolves.toBe(true);
    }
    expect(await page.evaluate(() => window.__sandbox!.helpVisible)).toBe(true);
    const help = await page.locator('#help').innerText();
    expect(help).toContain('Touch screen');
    expect(help).toContain('THROTTLE');
    expect(await axeViolations(page)).toEqual([]);
    await page.screenshot({ path: resultPath('touch-phone-help.png') });
    const close = await page.getByRole('button', { name: 'Close' }).boundingBox();
    await fingers.tapAt(close!.x + close!.width / 2, close!.y + close!.height / 2);
    await until(page, '!h.helpVisible');
  });

  it('draws the charts, the G–G diagram and the view at 2 device px per CSS px; the page still sees 3', async () => {
    const r = await page.evaluate(() => {
      const ratio = (c: HTMLCanvasElement) => c.width / c.getBoundingClientRect().width;
      // The charts laid out (hidden ones have no box).
      const charts = [
        ...document.querySelectorAll<HTMLCanvasElement>('.tm-root .uplot canvas'),
      ].filter((c) => c.getBoundingClientRect().width > 0);
      const gg = document.querySelector<HTMLCanvasElement>('canvas.tm-gg-canvas')!;
      const view = document.getElementById('view-canvas')!;
      return {
        page: window.devicePixelRatio,
        charts: charts.map(ratio),
        gg: ratio(gg),
        view: window.__sandbox!.renderScale.fullPx.width / view.getBoundingClientRect().width,
      };
    });
    expect(r.page).toBe(3);
    expect(r.charts.length).toBeGreaterThan(3);
    for (const x of r.charts) expect(x).toBeCloseTo(2, 1);
    expect(r.gg).toBeCloseTo(2, 1);
    expect(r.view).toBeCloseTo(2, 1);
  });

  it('fits the HUD, its chips and the buttons in the view without overlaps, and leaves the road', async () => {
    const l = await layout(page);
    const rects = drawnRects(l);
    expect(Object.keys(l.chips).length).toBeGreaterThanOrEqual(12);
    expect(Object.keys(l.touch)).toEqual(
      expect.arrayContaining([
        'Throttle',
        'Brake',
        'Steer left',
        'Steer right',
        'Handbrake',
        'Help',
      ]),
    );
    const v = l.view;
    expect(v.width).toBe(PHONE.width);
    let covered = 0;
    for (const [name, r] of rects) {
      expect(r.x, name).toBeGreaterThanOrEqual(v.x - 0.5);
      expect(r.y, name).toBeGreaterThanOrEqual(v.y - 0.5);
      expect(r.x + r.width, name).toBeLessThanOrEqual(v.x + v.width + 0.5);
      expect(r.y + r.height, name).toBeLessThanOrEqual(v.y + v.height + 0.5);
      covered += r.width * r.height;
    }
    for (let i = 0; i < rects.length; i++) {
      for (let j = i + 1; j < rects.length; j++) {
        const [a, ra] = rects[i]!;
        const [b, rb] = rects[j]!;
        expect(overlaps(ra, rb), `${a} overlaps ${b}`).toBe(false);
      }
    }
    // Most of the road stays in sight: the HUD and the buttons cover well under half the view,
    // and none of them the middle, where the car is.
    expect(covered / (v.width * v.height)).toBeLessThan(0.4);
    const mid = { x: v.x + v.width / 2 - 40, y: v.y + v.height / 2 - 40, width: 80, height: 80 };
    for (const [name, r] of rects) expect(overlaps(r, mid), name).toBe(false);
    // The telemetry and the panel stack below the view.
    const below = await page.evaluate(() => ({
      view: document.getElementById('view')!.getBoundingClientRect().bottom,
      telemetry: document.getElementById('telemetry')!.getBoundingClientRect().top,
      panel: document.getElementById('panel')!.getBoundingClientRect().top,
    }));
    expect(below.telemetry).toBeGreaterThanOrEqual(below.view - 1);
    expect(below.panel).toBeGreaterThan(below.telemetry);
  });

  it('has no accessibility violations with the touch controls on screen', async () => {
    expect(await axeViolations(page)).toEqual([]);
  });

  it('drives by touch: accelerate, steer left and right while accelerating, brake to a stop', async () => {
    const go = await fingers.press('Throttle');
    await until(page, 'h.speedMps > 4');
    const s0 = await page.evaluate(() => ({
      h: window.__sandbox!.headingRad,
      t: window.__sandbox!.throttle,
    }));
    expect(s0.t).toBeGreaterThan(0.9);
    // A second finger steers left while the first stays on the throttle.
    const left = await fingers.press('Steer left');
    await until(page, `h.headingRad > ${s0.h + 0.25}`);
    const l = await page.evaluate(() => ({
      intent: window.__sandbox!.intent,
      steer: window.__sandbox!.steer,
      throttle: window.__sandbox!.throttle,
      h: window.__sandbox!.headingRad,
    }));
    expect(l.intent.accelerate).toBe(1);
    expect(l.intent.steer).toBe(1);
    expect(l.steer).toBeGreaterThan(0);
    expect(l.throttle).toBeGreaterThan(0.9);
    await fingers.lift(left);
    const right = await fingers.press('Steer right');
    await until(page, `h.headingRad < ${l.h - 0.25}`);
    const r = await page.evaluate(() => window.__sandbox!.intent);
    expect(r.accelerate).toBe(1);
    expect(r.steer).toBe(-1);
    await fingers.lift(right);
    await fingers.lift(go);
    await until(page, 'h.intent.accelerate === 0 && h.intent.steer === 0');
    await page.screenshot({ path: resultPath('touch-phone-driving.png') });
    // Brake to a stop, and let go before the hold at a stop selects reverse.
    const brake = await fingers.press('Brake');
    await until(page, 'h.speedMps < 0.3', 15_000);
    await fingers.lift(brake);
    await wait(500);
    const stopped = await page.evaluate(() => ({
      v: window.__sandbox!.speedMps,
      gear: window.__sandbox!.gear,
    }));
    expect(stopped.v).toBeLessThan(0.5);
  });

  it('pulls the handbrake by touch: the rear wheels lock and the car slows', async () => {
    const go = await fingers.press('Throttle');
    await until(page, 'h.speedMps > 6');
    await fingers.lift(go);
    const v0 = await page.evaluate(() => window.__sandbox!.speedMps);
    const hb = await fingers.press('Handbrake');
    await until(page, 'h.handbrake > 0.9 && h.intent.handbrake === 1');
    await wait(600);
    const v1 = await page.evaluate(() => window.__sandbox!.speedMps);
    expect(v1).toBeLessThan(v0 - 1);
    await fingers.lift(hb);
    await until(page, 'h.intent.handbrake === 0');
    await fingers.liftAll();
  });

  it('replaying, the transport bar keeps clear of the HUD, its chips, PAUSED and the buttons', async () => {
    await page.getByRole('button', { name: 'Replay', exact: true }).click();
    await until(page, "h.replay.mode === 'replay' && h.paused");
    // The HUD follows the bar's size on the next frames (a ResizeObserver sets its inset).
    await wait(300);
    const l = await layout(page);
    expect(l.overlays.replay, 'the replay bar is shown').toBeDefined();
    expect(l.hud.paused, 'PAUSED is drawn').toBeDefined();
    const rects = drawnRects(l);
    for (let i = 0; i < rects.length; i++) {
      for (let j = i + 1; j < rects.length; j++) {
        const [a, ra] = rects[i]!;
        const [b, rb] = rects[j]!;
        expect(overlaps(ra, rb), `${a} overlaps ${b}`).toBe(false);
      }
    }
    await page.screenshot({ path: resultPath('touch-phone-replay.png') });
    await page.getByRole('button', { name: 'Drive from here' }).click();
    await until(page, "h.replay.mode === 'live'");
    if (await page.evaluate(() => window.__sandbox!.paused)) await page.keyboard.press('p');
  });

  it('logged no console errors, page errors or failed requests', () => {
    expect(errors).toEqual([]);
  });
});

describe.skipIf(!available)('the page on a desktop', () => {
  let session: Session;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    ({ session, page, errors } = await openPage({ width: 1280, height: 800 }, undefined, {
      ready: 'h.telemetry.mounted && h.frameStats().frames > 5',
      closeHelp: false,
    }));
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('has no accessibility violations, with the help open and closed', async () => {
    expect(await page.evaluate(() => window.__sandbox!.helpVisible)).toBe(true);
    expect(await axeViolations(page)).toEqual([]);
    await page.getByRole('button', { name: 'Close' }).click();
    expect(await page.evaluate(() => window.__sandbox!.helpVisible)).toBe(false);
    expect(await axeViolations(page)).toEqual([]);
  });

  it('shows no touch controls until the first touch, then shows them', async () => {
    expect(await page.evaluate(() => window.__sandbox!.touchShown)).toBe(false);
    expect(await page.getByRole('button', { name: 'Throttle' }).isVisible()).toBe(false);
    const cdp = await session.context.newCDPSession(page);
    await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 5 });
    const box = (await layout(page)).view;
    await cdp.send('Input.dispatchTouchEvent', {
      type: 'touchStart',
      touchPoints: [{ x: box.x + box.width / 2, y: box.y + box.height / 2, id: 1 }],
    });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await until(page, 'h.touchShown');
    expect(await page.getByRole('button', { name: 'Throttle' }).isVisible()).toBe(true);
    const l = await layout(page);
    const rects = drawnRects(l);
    for (let i = 0; i < rects.length; i++) {
      for (let j = i + 1; j < rects.length; j++) {
        expect(overlaps(rects[i]![1], rects[j]![1]), `${rects[i]![0]} / ${rects[j]![0]}`).toBe(
          false,
        );
      }
    }
    expect(await axeViolations(page)).toEqual([]);
    await page.screenshot({ path: resultPath('touch-desktop-after-first-touch.png') });
  });

  it('logged no console errors, page errors or failed requests', () => {
    expect(errors).toEqual([]);
  });
});
