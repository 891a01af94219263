// @vitest-environment happy-dom
/**
 * The lessons on the page (src/ui/lessons/lessons/lessons.ts, lessons-panel.ts, lesson-session.ts,
 * lesson-progress.ts) with a real App, its shadow cars and a fake link and charts:
 *  - closed, nothing is loaded; the link's lesson opens at once; an unknown id shows the list
 *    and says so;
 *  - the demonstration plays through the replay: the car ends exactly where the headless run of
 *    the same scenario ends, and the numbers are `runLesson`'s (the CLI's); the lesson's first
 *    charted channel is highlighted;
 *  - "now you": the task collects the live drive's telemetry only while it is open, and a drive
 *    that does it marks the lesson done in local storage (a storage that throws falls back and
 *    says so);
 *  - a lesson on the steady-speed rig shows its numbers without the replay; "try changing" adds
 *    its shadow car; "Back to my setup" restores the setup from before the demonstration.
 */
import 'vitest-canvas-mock';
import { afterEach, describe, expect, it } from 'vitest';
import { LESSONS, findLesson } from '../../src/lessons/catalogue';
import { lessonScenario, runLesson } from '../../src/lessons/run';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import { ScenarioRun } from '../../packages/car-physics-engine/src/sim/runner';
import { LESSON_PROGRESS_KEY, LessonProgress } from '../../src/ui/lessons/lesson-progress';
import { type LessonLink, mountLessons } from '../../src/ui/lessons/lessons';
import { formatNumber } from '../../src/ui/lessons/lessons-panel';
import { ShadowCars } from '../../src/ui/shadows/shadow-cars';
import { disposeApps, makeApp } from '../unit/app-fixture';

afterEach(() => disposeApps());

function fakeLink(start: string | null = null) {
  const listeners: ((id: string | null) => void)[] = [];
  const link: LessonLink & { set: (string | null)[]; open(id: string | null): void } = {
    lesson: start,
    set: [],
    setLesson(id) {
      this.set.push(id);
      (this as { lesson: string | null }).lesson = id;
    },
    onLessonLinkChange(fn) {
      listeners.push(fn);
      return () => listeners.splice(listeners.indexOf(fn), 1);
    },
    open(id) {
      (this as { lesson: string | null }).lesson = id;
      for (const fn of listeners) fn(id);
    },
  };
  return link;
}

function mount(options: { link?: string | null; storageThrows?: boolean } = {}) {
  const { app, setup, frames } = makeApp();
  const panelColumn = document.createElement('aside');
  const compare = document.createElement('section');
  panelColumn.append(compare);
  const bar = document.createElement('div');
  document.body.append(panelColumn, bar);
  const items = new Map<string, string>();
  const storage = options.storageThrows
    ? {
        getItem(): string | null {
          throw new DOMException('blocked', 'SecurityError');
        },
        setItem(): void {
          throw new DOMException('blocked', 'SecurityError');
        },
      }
    : {
        getItem: (k: string) => items.get(k) ?? null,
        setItem: (k: string, v: string) => void items.set(k, v),
      };
  const highlighted: (string | null)[] = [];
  const link = fakeLink(options.link ?? null);
  const shadows = new ShadowCars(app, setup);
  const lessons = mountLessons({
    container: panelColumn,
    before: compare,
    toolbar: { addTools: (live, replay) => bar.append(live, replay) },
    link,
    driving: app,
    store: setup,
    shadows,
    charts: () => ({
      highlightChannel(ch: string | null) {
        highlighted.push(ch);
        return ch;
      },
    }),
    storage,
    loadPanel: () => import('../../src/ui/lessons/lessons-panel'),
  });
  const host = lessons.host;
  const button = (text: string) =>
    Array.from(host.querySelectorAll('button')).find((b) => b.textContent === text)!;
  /** Runs frames until `pred` holds (at most `max`). */
  const until = (pred: () => boolean, max = 2000) => {
    for (let i = 0; i < max && !pred(); i++) frames(1);
    expect(pred()).toBe(true);
  };
  return {
    app,
    setup,
    frames,
    lessons,
    host,
    link,
    items,
    highlighted,
    shadows,
    button,
    until,
    bar,
  };
}

const key = (type: 'keydown' | 'keyup', code: string) =>
  window.dispatchEvent(new KeyboardEvent(type, { code, key: code, cancelable: true }));

describe('the lessons panel', () => {
  it('loads nothing until opened; the buttons and the host are there, hidden', async () => {
    const { lessons, host, bar } = mount();
    expect(lessons.panelOrNull).toBeNull();
    expect(host.hidden).toBe(true);
    expect(host.id).toBe('lessons');
    expect(host.nextElementSibling?.tagName).toBe('SECTION'); // before #compare
    expect(Array.from(bar.querySelectorAll('button')).map((b) => b.textContent)).toEqual([
      'Lessons',
      'Lessons',
    ]);
    expect(lessons.hook.state().step).toBe('closed');
    const list = await lessons.hook.list();
    expect(list.map((l) => l.id)).toEqual([
      'basic',
      'weight-transfer',
      'engine',
      'slip-ratio',
      'high-speed-curves',
      'friction-circle',
      'magic-formula',
      'differentials',
      'aids',
    ]);
    expect(list.every((l) => !l.done && l.title.length > 0)).toBe(true);
  });

  it('the Lessons button opens the list; a lesson opens from it and the address follows', async () => {
    const { lessons, host, link, bar, button } = mount();
    bar.querySelector('button')!.click();
    await lessons.open();
    expect(host.hidden).toBe(false);
    expect(bar.querySelector('button')!.getAttribute('aria-expanded')).toBe('true');
    const items = host.querySelectorAll('.lsn-items button');
    expect(items).toHaveLength(9);
    expect(items[1]!.textContent).toContain('Chapter 2');
    (items[1] as HTMLButtonElement).click();
    expect(lessons.hook.state()).toMatchObject({
      id: 'weight-transfer',
      step: 'intro',
      open: true,
    });
    expect(link.lesson).toBe('weight-transfer');
    expect(host.querySelector('.lsn-lesson-title')!.textContent).toBe(
      'Weight transfer under braking',
    );
    button('All lessons').click();
    expect(lessons.hook.state()).toMatchObject({ id: null, step: 'list' });
    expect(link.lesson).toBeNull();
    host.querySelector<HTMLButtonElement>('[aria-label="Hide the lessons"]')!.click();
    expect(host.hidden).toBe(true);
    expect(lessons.hook.state().step).toBe('closed');
  });

  it('opens the link’s lesson at once; an unknown id opens the list and says so', async () => {
    const a = mount({ link: 'engine' });
    await a.lessons.hook.list();
    expect(a.lessons.hook.state()).toMatchObject({ id: 'engine', step: 'intro', open: true });
    disposeApps();
    const b = mount({ link: 'nope' });
    await b.lessons.hook.list();
    expect(b.lessons.hook.state()).toMatchObject({ id: null, step: 'list', open: true });
    expect(b.host.querySelector('.lsn-status')!.textContent).toBe(
      'There is no lesson “nope”: choose one from the list.',
    );
    expect(b.link.lesson).toBeNull();
    // A link opened later.
    b.link.open('aids');
    await b.lessons.hook.list();
    expect(b.lessons.hook.state().id).toBe('aids');
  });

  it('plays the demonstration in the replay: the headless run’s car and numbers, the chart highlighted', async () => {
    const { app, lessons, host, highlighted, button, until } = mount();
    await lessons.hook.open('weight-transfer');
    button('Play the demonstration').click();
    expect(lessons.hook.state().step).toBe('demo');
    expect(app.replay.mode).toBe('replay');
    expect(app.paused).toBe(false);
    expect(highlighted.at(-1)).toBe('loadFront');
    expect(host.querySelector<HTMLElement>('.lsn-question')!.hidden).toBe(true);
    until(() => lessons.hook.state().step === 'question');
    // The replay ended where the same scenario run headless ends, bit for bit.
    const lesson = findLesson('weight-transfer')!;
    const base = presetParams('corvette');
    const run = new ScenarioRun(lessonScenario(lesson, 'corvette', base));
    while (!run.done) run.advance();
    expect(app.state.xM).toBe(run.state.xM);
    expect(app.state.vLongMps).toBe(run.state.vLongMps);
    expect(app.state.wheelLoadN).toEqual(run.state.wheelLoadN);
    // And the numbers are the CLI's.
    const r = runLesson(lesson, 'corvette', base);
    const s = lessons.hook.state();
    expect(s.prediction).toEqual({ value: r.prediction.value, unit: 'N' });
    expect(s.measured).toEqual({ value: r.measured.value, unit: 'N' });
    expect(s.tolerance).toEqual(r.tolerance);
    expect(s.passed).toBe(true);
    const shown = host.querySelector<HTMLElement>('[data-role="prediction"]')!;
    expect(shown.textContent).toBe(`${formatNumber(r.prediction.value)} N`);
    expect(Number(shown.dataset.value)).toBe(r.prediction.value);
    expect(host.querySelector('.lsn-verdict')!.textContent).toMatch(/^They agree/);
    expect(host.querySelector<HTMLElement>('.lsn-task')!.hidden).toBe(false);
  });

  it('the task: the live drive’s telemetry, only while it is open; done in local storage', async () => {
    const { app, lessons, host, items, button, until, frames } = mount();
    await lessons.hook.open('basic');
    expect(await lessons.hook.play()).toBeNull();
    expect(lessons.hook.state().step).toBe('question');
    const session = lessons.panelOrNull!.session;
    // In the replay nothing is collected.
    app.stepFrame();
    expect(session.taskRows).toBe(0);
    button('Drive it').click();
    expect(app.replay.mode).toBe('live');
    expect(app.paused).toBe(false);
    frames(3);
    expect(lessons.hook.state().step).toBe('task');
    expect(session.taskRows).toBeGreaterThan(0);
    key('keydown', 'ArrowUp');
    until(() => app.state.vLongMps > 20.5, 4000);
    key('keyup', 'ArrowUp');
    key('keydown', 'ArrowDown');
    until(() => app.state.vLongMps < 0.2, 4000);
    key('keyup', 'ArrowDown');
    until(() => lessons.hook.state().step === 'done', 200);
    expect(lessons.hook.state().done).toBe(true);
    expect(JSON.parse(items.get(LESSON_PROGRESS_KEY)!)).toEqual({
      format: 'car-sandbox-lessons',
      version: 1,
      done: ['basic'],
    });
    expect(host.querySelector('.lsn-status')!.textContent).toMatch(/^Done/);
    // Done, it listens to the steps no more.
    frames(10);
    expect(session.taskRows).toBe(0);
    button('All lessons').click();
    expect(host.querySelector('[data-lesson="basic"] .lsn-mark')!.textContent).toBe('✓ done');
    expect(host.querySelector('.lsn-note')!.textContent).toMatch(/^1 of 9 done\./);
  });

  it('storage that throws: progress in memory, and the panel says so', async () => {
    const { lessons, host } = mount({ storageThrows: true });
    await lessons.open();
    expect(host.querySelector('.lsn-note')!.textContent).toMatch(/Local storage is unavailable/);
    const p = new LessonProgress(null, ['basic']);
    expect(p.markDone('basic')).toBe(false);
    expect(p.isDone('basic')).toBe(true);
    // A stored value that does not check out is nothing done; unknown ids are dropped.
    const bad = { getItem: () => '{"format":"x"}', setItem: () => undefined };
    expect(new LessonProgress(bad, ['basic']).ids).toEqual([]);
    const mixed = {
      getItem: () => '{"format":"car-sandbox-lessons","version":1,"done":["basic","gone",3]}',
      setItem: () => undefined,
    };
    expect(new LessonProgress(mixed, ['basic']).ids).toEqual(['basic']);
  });

  it('high-speed curves plays in the replay too (no lesson needs the steady-speed rig now)', async () => {
    const { app, setup, lessons } = mount();
    await lessons.hook.open('high-speed-curves');
    await lessons.hook.play();
    const lesson = findLesson('high-speed-curves')!;
    const r = runLesson(lesson, 'corvette', presetParams('corvette'));
    expect(lessons.hook.state()).toMatchObject({
      step: 'question',
      prediction: { value: r.prediction.value },
      measured: { value: r.measured.value },
      passed: true,
    });
    expect(app.replay.mode).toBe('replay');
    expect(setup.params.model).toEqual(lesson.setup.model);
    expect(LESSONS.every((l) => !l.holdSpeed)).toBe(true);
  });

  it('try changing adds its shadow car and replays from the start; back to my setup', async () => {
    const { app, setup, lessons, shadows, button } = mount();
    setup.apply({ kind: 'params', patch: { chassis: { massKg: 1400 } } }, 'panel', 'mass');
    await lessons.hook.open('weight-transfer');
    await lessons.hook.play();
    expect(setup.params.model.weightTransfer).toBe(true);
    expect(setup.params.model.drive).toBe('constantForce');
    button('Add a shadow car').click();
    expect(shadows.tokens()).toEqual(['change:chassis.cgHeightM=0.8']);
    expect(app.replay.mode).toBe('replay');
    expect(app.recording.stepCount).toBe(0);
    expect(app.paused).toBe(false);
    button('Back to my setup').click();
    expect(setup.presetId).toBe('corvette');
    expect(setup.params).toEqual({
      ...presetParams('corvette'),
      chassis: { ...presetParams('corvette').chassis, massKg: 1400 },
    });
  });

  it('formats its numbers: five digits, one decimal from 1000, a power of ten when tiny', () => {
    expect(
      [1.292e-12, -3.4e-6, 0.51142, 1941.09, -0.0857, 0, 4500.31, 12.3456, NaN].map(formatNumber),
    ).toEqual([
      '1.3×10⁻¹²',
      '-3.4×10⁻⁶',
      '0.5114',
      '1941.1',
      '-0.0857',
      '0',
      '4500.3',
      '12.346',
      '—',
    ]);
  });
});
