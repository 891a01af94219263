/**
 * The replay in headless Chromium: drive with the keys while the car's pose is sampled with its
 * step index from the hook; enter replay; scrub the timeline to sampled steps and find the car
 * exactly where it was then; a frame forward and back; play at 2×; drive on from a step (the
 * recording of the whole drive runs through the CLI's runner to the page's position); load a
 * good file through the file input (the runner's final position at its end) and bad ones (the
 * alert names the field; car, setup and recording unchanged), and one dropped on the view. Screenshots on a desktop and a
 * phone.
 */
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { runScenario } from '../../packages/car-physics-engine/src/sim/runner';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';
import {
  type Session,
  browserAvailability,
  openPage,
  overlaps,
  resultPath,
  until,
  wait,
} from './harness';

const { available } = browserAvailability();

type Sample = [step: number, x: number, y: number, heading: number];

const pose = (page: Page) =>
  page.evaluate(() => {
    const h = window.__sandbox!;
    return { step: h.replay.stepIndex, x: h.xM, y: h.yM, heading: h.headingRad };
  });

const bar = (page: Page) => page.getByRole('toolbar', { name: 'Replay' });
const btn = (page: Page, name: string) => bar(page).getByRole('button', { name, exact: true });

describe.skipIf(!available)('the replay', () => {
  let session: Session;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    ({ session, page, errors } = await openPage({ width: 1400, height: 900 }));
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('replays a keyboard drive: scrub, step, play at 2×, drive from here', async () => {
    await page.keyboard.press('r');
    await until(page, "h.speedMps === 0 && h.replay.mode === 'live'");
    // Sample the pose with its step index every 40 ms while driving (in the page: atomic).
    await page.evaluate(() => {
      const w = window as unknown as { samples: Sample[]; sampler: number };
      w.samples = [];
      w.sampler = window.setInterval(() => {
        const h = window.__sandbox!;
        w.samples.push([h.replay.stepIndex, h.xM, h.yM, h.headingRad]);
      }, 40);
    });
    await page.keyboard.down('ArrowUp');
    await wait(1200);
    await page.keyboard.down('ArrowLeft');
    await wait(600);
    await page.keyboard.up('ArrowLeft');
    await page.keyboard.down('ArrowRight');
    await wait(500);
    await page.keyboard.up('ArrowRight');
    await page.keyboard.up('ArrowUp');
    await wait(600);
    const samples = await page.evaluate(() => {
      const w = window as unknown as { samples: Sample[]; sampler: number };
      window.clearInterval(w.sampler);
      return w.samples;
    });
    await btn(page, 'Replay').click();
    await until(page, "h.replay.mode === 'replay' && h.paused");
    const end = await page.evaluate(() => window.__sandbox!.replay);
    expect(end.stepIndex).toBe(Math.round(end.durationS / 0.001));
    expect(end.durationS).toBeGreaterThan(2.5);
    await expect
      .poll(() =>
        bar(page)
          .getByText(/ \/ \d+\.\d s$/)
          .textContent(),
      )
      .toMatch(new RegExp(`^${end.durationS.toFixed(1)} / ${end.durationS.toFixed(1)} s$`));

    // Scrub to sampled steps (moving, at the start, after the turns): exactly where it was.
    const moving = samples.filter((s) => s[0] > 300 && s[0] < end.stepIndex - 20);
    const picks = [moving[5]!, moving[Math.floor(moving.length / 2)]!, moving.at(-3)!];
    const timeline = bar(page).getByRole('slider', { name: 'Timeline' });
    for (const [step, x, y, heading] of picks) {
      await timeline.fill(String(step));
      await until(page, `h.replay.stepIndex === ${step}`);
      expect(await pose(page)).toEqual({ step, x, y, heading });
    }
    const travelled = Math.hypot(picks[2]![1] - picks[0]![1], picks[2]![2] - picks[0]![2]);
    expect(travelled).toBeGreaterThan(5);

    // A frame forward (17 steps of 1 ms), a frame back: the same pose.
    const [s1, x1, y1, h1] = picks[1]!;
    await timeline.fill(String(s1));
    await until(page, `h.replay.stepIndex === ${s1}`);
    await btn(page, 'Step forward').click();
    await until(page, `h.replay.stepIndex === ${s1 + 17}`);
    expect((await pose(page)).x).not.toBe(x1);
    await btn(page, 'Step back').click();
    await until(page, `h.replay.stepIndex === ${s1}`);
    expect(await pose(page)).toEqual({ step: s1, x: x1, y: y1, heading: h1 });

    // Play at 2× from the start: against the real time the page counted (its frame intervals,
    // each clamped to 0.1 s as the replay does), however fast the frames come.
    await bar(page).getByRole('combobox', { name: 'Replay speed' }).selectOption('2');
    await btn(page, 'Jump to start').click();
    await until(page, 'h.replay.stepIndex === 0');
    await btn(page, 'Play').click();
    await until(page, 'h.replay.playing && h.replay.stepIndex > 0');
    // The steps and the frames since `since` frames, with their counted time, read at once.
    const mark = (since: number) =>
      page.evaluate((from) => {
        const h = window.__sandbox!;
        const frames = h.frameStats().frames;
        const counted = h
          .frameLog(frames - from)
          .intervalMs.reduce((sum, iv) => sum + Math.min(iv, 100), 0);
        return { step: h.replay.stepIndex, frames, counted };
      }, since);
    const a = await mark(0);
    await wait(800);
    const b = await mark(a.frames);
    const counted = b.counted;
    expect(counted).toBeGreaterThan(100);
    // Twice the counted time, to the accumulator's carry (a step either way).
    expect(Math.abs(b.step - a.step - 2 * counted)).toBeLessThanOrEqual(2);
    expect(await btn(page, 'Pause').isVisible()).toBe(true);
    await btn(page, 'Pause').click();
    await until(page, '!h.replay.playing && h.paused');

    // Drive from here: live again from this step, the recording cut there and extended.
    await btn(page, 'Drive from here').click();
    await until(page, "h.replay.mode === 'live' && !h.paused");
    await page.keyboard.down('ArrowUp');
    await wait(500);
    await page.keyboard.up('ArrowUp');
    await page.keyboard.press('p');
    await until(page, 'h.paused');
    const { scenario, x, y, heading } = await page.evaluate(() => {
      const h = window.__sandbox!;
      return { scenario: h.run.scenario(), x: h.xM, y: h.yM, heading: h.headingRad };
    });
    const run = runScenario(parseScenario(JSON.parse(JSON.stringify(scenario))), 1, () => {});
    // Exactly: the step is bit-identical in Chromium and Node (docs/model.md#determinism).
    expect(x).toBe(run.state.xM);
    expect(y).toBe(run.state.yM);
    expect(heading).toBe(run.state.headingRad);
    await page.keyboard.press('p');
    expect(errors).toEqual([]);
  }, 90_000);

  it('loads a good recording file and refuses bad ones, changing nothing', async () => {
    const good = {
      preset: 'hatchback',
      params: { chassis: { massKg: 1000 } },
      initial: { speed: 5, gear: 2, x: 0, y: -3.5, heading: 0 },
      dt: 0.001,
      duration: 3,
      controls: [
        { t: 0, throttle: 0.8 },
        { t: 1.5, steer: 0.3 },
      ],
    };
    const input = page.locator('#replay input[type=file]');
    await input.setInputFiles({
      name: 'good.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify(good)),
    });
    const status = bar(page).getByRole('status');
    await expect
      .poll(() => status.textContent())
      .toBe('Loaded good.json: 3.0 s, preset hatchback, 1 parameter changed');
    await until(page, "h.replay.mode === 'replay' && h.replay.stepIndex === 0 && h.paused");
    expect(await page.evaluate(() => window.__sandbox!.setup.current())).toEqual({
      preset: 'hatchback',
      params: { chassis: { massKg: 1000 } },
    });
    await btn(page, 'Jump to end').click();
    await until(page, 'h.replay.stepIndex === 3000');
    const run = runScenario(parseScenario(good), 1, () => {});
    const p = await pose(page);
    // Exactly, not to 1e-9: the step uses det-math.ts, not the engines' Math, so Chromium and
    // Node agree to the bit (tests/determinism/, docs/model.md#determinism).
    expect(p.x).toBe(run.state.xM);
    expect(p.y).toBe(run.state.yM);
    expect(p.heading).toBe(run.state.headingRad);
    expect(Math.hypot(p.x - good.initial.x, p.y - good.initial.y)).toBeGreaterThan(10);
    await page.screenshot({ path: resultPath('replay-desktop.png') });

    const before = await page.evaluate(() => {
      const h = window.__sandbox!;
      return {
        pose: [h.xM, h.yM, h.headingRad],
        setup: h.setup.current(),
        scenario: JSON.stringify(h.run.scenario()),
        replay: { ...h.replay },
      };
    });
    const alert = bar(page).getByRole('alert');
    const bad: [string, string, RegExp][] = [
      [
        'mass.json',
        JSON.stringify({ ...good, params: { chassis: { massKg: 99999 } } }),
        /params\.chassis\.massKg: 99999 is not allowed/,
      ],
      [
        'preset.json',
        JSON.stringify({ ...good, preset: 'tractor' }),
        /preset: "tractor" is not allowed; expected one of "corvette"/,
      ],
      [
        'long.json',
        JSON.stringify({ ...good, duration: 4000 }),
        /duration: 4000 is not allowed; expected a number from 0 to 3600/,
      ],
      ['broken.json', '{"preset": "corvette",', /broken\.json: not valid JSON/],
      [
        'steer.json',
        JSON.stringify({ ...good, controls: [{ t: 0, steer: 2 }] }),
        /controls\[0\]\.steer: 2 is not allowed/,
      ],
    ];
    for (const [name, text, why] of bad) {
      await input.setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
      await expect.poll(() => alert.textContent()).toMatch(why);
      expect(await alert.textContent()).toContain(name);
      const now = await page.evaluate(() => {
        const h = window.__sandbox!;
        return {
          pose: [h.xM, h.yM, h.headingRad],
          setup: h.setup.current(),
          scenario: JSON.stringify(h.run.scenario()),
          replay: { ...h.replay },
        };
      });
      expect(now).toEqual(before);
    }
    // A file dropped on the driving view loads the same way.
    await page.evaluate(
      (text) => {
        const dt = new DataTransfer();
        dt.items.add(new File([text], 'dropped.json', { type: 'application/json' }));
        const view = document.getElementById('view')!;
        view.dispatchEvent(
          new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }),
        );
        view.dispatchEvent(
          new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }),
        );
      },
      JSON.stringify({ ...good, duration: 2 }),
    );
    await expect
      .poll(() => status.textContent())
      .toBe('Loaded dropped.json: 2.0 s, preset hatchback, 1 parameter changed');
    // The alert line is cleared (and, empty, hidden).
    expect(await page.locator('#replay [role=alert]').textContent()).toBe('');
    await until(page, "h.replay.mode === 'replay' && h.replay.durationS === 2");
    expect(errors).toEqual([]);
  }, 60_000);
});

describe.skipIf(!available)('the replay bar on a phone', () => {
  it('fits beside the touch controls and the HUD', async () => {
    const { session, page, errors } = await openPage(
      { width: 390, height: 844 },
      { hasTouch: true, isMobile: true, deviceScaleFactor: 2 },
    );
    try {
      await until(page, 'h.touchShown');
      const live = await bar(page).boundingBox();
      await btn(page, 'Replay').click();
      await until(page, "h.replay.mode === 'replay'");
      await wait(200);
      const box = (await bar(page).boundingBox())!;
      const layout = await page.evaluate(() => window.__sandbox!.layout());
      expect(live).not.toBeNull();
      expect(box.x).toBeGreaterThanOrEqual(0);
      expect(box.x + box.width).toBeLessThanOrEqual(390);
      // Over the top of the view, clear of the bottom half where the HUD and the pedals are.
      expect(box.y).toBeGreaterThanOrEqual(layout.view.y);
      expect(box.y + box.height).toBeLessThan(layout.view.y + layout.view.height / 2);
      const controls = bar(page).locator('button:visible, select:visible, input:visible');
      // The transport's ten, the equation inspector's Inspect and the lessons' Lessons.
      expect(await controls.count()).toBe(12);
      for (const c of await controls.all()) {
        const r = (await c.boundingBox())!;
        expect(r.x + r.width).toBeLessThanOrEqual(390);
        for (const [name, t] of Object.entries(layout.touch)) {
          expect(overlaps(r, t), `${await c.getAttribute('aria-label')} under ${name}`).toBe(false);
        }
      }
      await page.screenshot({ path: resultPath('replay-phone.png') });
      expect(errors).toEqual([]);
    } finally {
      await session.close();
    }
  }, 120_000);
});
