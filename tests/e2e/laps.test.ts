/**
 * A lap is timed in headless Chromium. With traction and stability control on, the car
 * reverses over the start line from the start position (backwards, which starts nothing);
 * then a path-following key controller in this test reads the car's pose from the hook every
 * ~30 ms and presses ArrowLeft/ArrowRight and ArrowUp/Down to follow the circuit's centre
 * line (pure pursuit at 22 m/s) for a whole lap. The lap time from the hook must be the lap
 * length over the average speed the hook's samples show (within 5 %); after the lap the
 * ghost is on the track and the delta is live; Export gives a file that Import takes back,
 * and a bad file is refused with a role="alert" message that changes nothing. Screenshots:
 * desktop 1400×900, phone 390×844. */
import { readFileSync, writeFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import {
  CIRCUIT_LENGTH_M,
  centrePoint,
  centrePointAt,
  trackPosition,
  trackPositionOut,
} from '../../src/sim/circuit';
import {
  type Session,
  axeViolations,
  browserAvailability,
  openPage,
  resultPath,
  until,
  wait,
} from './harness';

const { available } = browserAvailability();

interface Pose {
  x: number;
  y: number;
  heading: number;
  v: number;
  vLong: number;
  t: number;
  lapS: number;
  count: number;
}

const readPose = (page: Page): Promise<Pose> =>
  page.evaluate(() => {
    const h = window.__sandbox!;
    return {
      x: h.xM,
      y: h.yM,
      heading: h.headingRad,
      v: h.speedMps,
      vLong: h.vLongMps,
      t: h.timeS,
      lapS: h.laps!.currentLapS,
      count: h.laps!.count,
    };
  });

/** Keys held, so that each change is one key event. */
class Keys {
  private readonly down = new Set<string>();
  constructor(private readonly page: Page) {}
  async set(key: string, on: boolean): Promise<void> {
    if (on === this.down.has(key)) return;
    if (on) {
      this.down.add(key);
      await this.page.keyboard.down(key);
    } else {
      this.down.delete(key);
      await this.page.keyboard.up(key);
    }
  }
  async releaseAll(): Promise<void> {
    for (const k of [...this.down]) await this.set(k, false);
  }
}

const wrap = (a: number): number => Math.atan2(Math.sin(a), Math.cos(a));
/** The controller's speed, m/s (the bends' limit is about 26 m/s at 1 g). */
const V_TARGET_MPS = 22;

/**
 * One control decision: steer towards a point ahead on the centre line (bang-bang with a dead
 * band; the page's input shaping ramps the steering), and hold 22 m/s with the throttle alone
 * (lifting off is enough to slow down; hard braking with the steering on would lock wheels).
 */
async function control(keys: Keys, p: Pose): Promise<void> {
  const tp = trackPosition(p.x, p.y, trackPositionOut());
  const target = centrePointAt(tp.sM + 15 + 0.6 * p.v, centrePoint());
  const err = wrap(Math.atan2(target.yM - p.y, target.xM - p.x) - p.heading);
  // Steer only going forwards (reversing, the keys would turn the other way).
  const forward = p.vLong > 0.5;
  await keys.set('ArrowLeft', forward && err > 0.02);
  await keys.set('ArrowRight', forward && err < -0.02);
  // Off the throttle while far off line, so that the power does not turn a correction into a spin.
  await keys.set('ArrowUp', p.v < V_TARGET_MPS - 0.3 && Math.abs(err) < 0.25);
  await keys.set('ArrowDown', p.v > V_TARGET_MPS + 4);
}

describe.skipIf(!available)('laps', () => {
  let session: Session;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    ({ session, page, errors } = await openPage({ width: 1400, height: 900 }));
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('times a lap driven by keys, shows the ghost after it, exports and imports it', async () => {
    const keys = new Keys(page);
    await page.locator('#view-canvas').focus();
    // Traction and stability control on (keys 2 and 3), as a careful driver would.
    await page.keyboard.press('2');
    await page.keyboard.press('3');
    await until(page, 'h.setup.params().aids.tcs && h.setup.params().aids.esc');
    await page.keyboard.press('r');
    await until(page, 'h.speedMps === 0 && h.laps && h.laps.count === 0');
    // Backwards over the start line, straight: no lap starts.
    await keys.set('ArrowDown', true);
    await until(page, 'h.xM < -6', 20_000);
    await keys.set('ArrowDown', false);
    // ↑ brakes the reverse, then drives forwards; no steering until the car moves forwards.
    await keys.set('ArrowUp', true);
    await until(page, 'h.vLongMps > 1', 20_000);
    expect(await page.evaluate(() => Number.isNaN(window.__sandbox!.laps!.currentLapS))).toBe(true);

    // Drive until the first lap is done; sample the speed over the lap.
    const samples: { t: number; v: number }[] = [];
    const path: Pose[] = [];
    let p = await readPose(page);
    const t0 = Date.now();
    while (p.count < 1) {
      if (Date.now() - t0 > 80_000) {
        writeFileSync(resultPath('laps-drive.json'), JSON.stringify(path));
        throw new Error(`no lap after 80 s: at ${JSON.stringify(p)}`);
      }
      if (Math.abs(trackPosition(p.x, p.y, trackPositionOut()).offsetM) > 12) {
        writeFileSync(resultPath('laps-drive.json'), JSON.stringify(path));
        throw new Error(`the controller left the track: at ${JSON.stringify(p)}`);
      }
      await control(keys, p);
      await wait(25);
      p = await readPose(page);
      path.push(p);
      if (Number.isFinite(p.lapS)) samples.push({ t: p.t, v: p.v });
    }
    writeFileSync(resultPath('laps-drive.json'), JSON.stringify(path));
    const laps = await page.evaluate(() => {
      const l = window.__sandbox!.laps!;
      return { last: l.lastLapS, best: l.bestLapS, sectors: l.sectorsS, table: l.table() };
    });
    expect(laps.table).toHaveLength(1);
    expect(laps.table[0]!.valid).toBe(true);
    expect(laps.best).toBe(laps.last);
    const [s1, s2, s3] = laps.sectors;
    expect(s1 + s2 + s3).toBeCloseTo(laps.last, 6);
    // The average speed of the lap from the hook's samples (trapezoids over simulated time).
    let dist = 0;
    for (let i = 1; i < samples.length; i++) {
      const a = samples[i - 1]!;
      const b = samples[i]!;
      dist += 0.5 * (a.v + b.v) * (b.t - a.t);
    }
    const avgMps = dist / (samples[samples.length - 1]!.t - samples[0]!.t);
    const expected = CIRCUIT_LENGTH_M / avgMps;
    writeFileSync(
      resultPath('laps.json'),
      JSON.stringify({ lapS: laps.last, sectorsS: laps.sectors, avgMps, expectedS: expected }),
    );
    expect(Math.abs(laps.last - expected) / expected).toBeLessThan(0.05);
    expect(laps.last).toBeGreaterThan(25);

    // The second lap: the ghost is on the track beside the car, and the delta is live.
    for (let i = 0; i < 40; i++) {
      await control(keys, p);
      await wait(25);
      p = await readPose(page);
    }
    const g = await page.evaluate(() => window.__sandbox!.laps!.ghost);
    expect(g).not.toBeNull();
    expect(g!.shown).toBe(true);
    expect(Math.abs(trackPosition(g!.xM, g!.yM, trackPositionOut()).offsetM)).toBeLessThan(10);
    await until(page, 'Number.isFinite(h.laps.deltaS) && Math.abs(h.laps.deltaS) < 5');
    // Zoomed out, so that the ghost shows beside the car.
    for (let i = 0; i < 5; i++) await page.keyboard.press('Minus');
    await wait(200);
    await page.screenshot({ path: resultPath('laps-desktop.png') });
    await keys.releaseAll();
    await page.keyboard.press('p');
    await until(page, 'h.paused');

    // Export, clear, import back.
    const panel = page.locator('details.laps');
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      panel.getByRole('button', { name: 'Export best lap' }).click(),
    ]);
    const file = (await download.path())!;
    const json = JSON.parse(readFileSync(file, 'utf8')) as { format: string; lapTimeS: number };
    expect(json.format).toBe('car-sandbox-ghost');
    expect(json.lapTimeS).toBeCloseTo(laps.best, 3);
    await panel.getByRole('button', { name: 'Clear best lap' }).click();
    await until(page, 'h.laps.ghost === null');
    const input = panel.getByLabel('Best lap file to import');
    await input.setInputFiles(file);
    await until(page, 'h.laps.ghost !== null');
    expect(await page.evaluate(() => window.__sandbox!.laps!.ghost!.lapTimeS)).toBeCloseTo(
      laps.best,
      3,
    );
    // A bad file: a message naming the field, and the ghost stays.
    await input.setInputFiles({
      name: 'bad.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify({ ...json, version: 7 })),
    });
    const alert = panel.getByRole('alert');
    await expect
      .poll(() => alert.textContent())
      .toBe('bad.json was not imported: "version" is 7; this page reads version 1.');
    expect(await page.evaluate(() => window.__sandbox!.laps!.ghost!.lapTimeS)).toBeCloseTo(
      laps.best,
      3,
    );
    expect(await panel.locator('tr.laps-best').count()).toBe(1);
    await panel.screenshot({ path: resultPath('laps-panel.png') });
    expect(await axeViolations(page)).toEqual([]);

    // The phone layout.
    await page.setViewportSize({ width: 390, height: 844 });
    await wait(300);
    await page.screenshot({ path: resultPath('laps-phone.png') });
    await panel.scrollIntoViewIfNeeded();
    await page.screenshot({ path: resultPath('laps-phone-panel.png') });
    expect(errors).toEqual([]);
  }, 120_000);
});
