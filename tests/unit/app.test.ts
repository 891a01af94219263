// @vitest-environment happy-dom
import 'vitest-canvas-mock';
import { afterEach, describe, expect, it } from 'vitest';
import { App, START } from '../../src/app';
import { createTestHook } from '../../src/page-hook';
import { PAD } from '../../src/input/bindings';
import type { PadLike } from '../../src/input/gamepad';
import { ValidationError } from '../../packages/car-physics-engine/src/physics/validate';

const apps: App[] = [];
afterEach(() => {
  while (apps.length) apps.pop()!.dispose();
  document.body.replaceChildren();
});

function makeApp(getGamepads?: () => (PadLike | null)[]) {
  const canvas = document.createElement('canvas');
  const help = document.createElement('div');
  document.body.append(canvas, help);
  const store = new Map<string, string>();
  const storage = {
    getItem: (k: string) => store.get(k) ?? null,
    setItem: (k: string, v: string) => void store.set(k, v),
  };
  const app = new App({ canvas, help }, { window, storage, getGamepads: getGamepads ?? null });
  apps.push(app);
  let now = 1000;
  const frames = (n: number, ms = 1000 / 60) => {
    for (let i = 0; i < n; i++) app.runFrame((now += ms));
  };
  app.runFrame(now);
  return { app, canvas, help, frames, store };
}

const press = (type: 'keydown' | 'keyup', code: string) =>
  window.dispatchEvent(new KeyboardEvent(type, { code, key: code, cancelable: true }));

describe('App', () => {
  it('drives: ArrowUp accelerates, the car moves east from the start', () => {
    const { app, frames } = makeApp();
    expect(app.state.xM).toBe(START.xM);
    press('keydown', 'ArrowUp');
    frames(120);
    press('keyup', 'ArrowUp');
    expect(app.state.vLongMps).toBeGreaterThan(5);
    expect(app.state.xM).toBeGreaterThan(START.xM + 3);
    // Two seconds of frames are two seconds of simulated time.
    expect(app.state.timeS).toBeCloseTo(2, 1);
  });

  it('calls onStep after every physics step and onFrame after every frame', () => {
    const { app, frames } = makeApp();
    let steps = 0;
    let frameCount = 0;
    const offStep = app.onStep((s, _cfg, dt) => {
      steps++;
      expect(dt).toBeCloseTo(0.001, 15); // the runner's step: dt to within an ulp
      expect(s).toBe(app.state);
    });
    app.onFrame((f) => {
      frameCount++;
      expect(f.alpha).toBeGreaterThanOrEqual(0);
      expect(f.alpha).toBeLessThan(1);
    });
    frames(60);
    expect(frameCount).toBe(60);
    expect(steps).toBeGreaterThanOrEqual(999);
    expect(steps).toBeLessThanOrEqual(1000);
    offStep();
    frames(10);
    expect(steps).toBeLessThanOrEqual(1000);
  });

  it('pauses (P), single-steps (.) one frame, and resumes', () => {
    const { app, frames } = makeApp();
    frames(10);
    press('keydown', 'KeyP');
    expect(app.paused).toBe(true);
    const t = app.state.timeS;
    frames(100);
    expect(app.state.timeS).toBe(t);
    press('keydown', 'Period');
    expect(app.state.timeS).toBeCloseTo(t + 0.017, 9);
    press('keydown', 'KeyP');
    frames(1);
    expect(app.paused).toBe(false);
    expect(app.state.timeS).toBeGreaterThan(t + 0.017);
  });

  it('resets (R) to the start at rest, keeping the same state object', () => {
    const { app, frames } = makeApp();
    const state = app.state;
    press('keydown', 'ArrowUp');
    frames(60);
    press('keydown', 'KeyR');
    expect(app.state).toBe(state);
    expect(app.state.xM).toBe(START.xM);
    expect(app.state.vLongMps).toBe(0);
    expect(app.state.timeS).toBe(0);
    // The held key stays released until it is pressed again.
    frames(30);
    expect(app.state.vLongMps).toBe(0);
  });

  it('shifts with E and Q through N to R: requests in the controls, applied by the next step', () => {
    const { app } = makeApp();
    press('keydown', 'KeyE');
    // The step is the only writer of the gear: until it runs, the gear is only asked for.
    expect(app.state.gear).toBe(1);
    expect(app.controls.gearRequest).toBe(2);
    app.stepFrame();
    expect(app.state.gear).toBe(2);
    // Two presses before a step count twice.
    press('keydown', 'KeyQ');
    press('keydown', 'KeyQ');
    app.stepFrame();
    expect(app.state.gear).toBe(0);
    press('keydown', 'KeyQ');
    app.stepFrame();
    expect(app.state.gear).toBe(-1);
  });

  it('follows the setup store live (the store validates); T sends the store a patch', () => {
    const { app, frames } = makeApp();
    app.setup.apply({ kind: 'params', patch: { chassis: { massKg: 3000 } } }, 'hook', 'mass');
    expect(app.cfg.weightN).toBeCloseTo(3000 * 9.81, 6);
    expect(() =>
      app.setup.apply({ kind: 'params', patch: { chassis: { massKg: -1 } } }, 'hook', 'bad'),
    ).toThrow(ValidationError);
    expect(app.params.chassis.massKg).toBe(3000);
    const causes: string[] = [];
    app.setup.subscribe((c) => void causes.push(c.cause));
    press('keydown', 'KeyT');
    expect(app.params.gearbox.autoShift).toBe(false);
    expect(app.setup.params.gearbox.autoShift).toBe(false);
    expect(causes).toEqual(['keys']);
    frames(5);
  });

  it('says when the car had to be adapted to a change: a gear that no longer exists', () => {
    const { app } = makeApp();
    const mass = app.setup.apply(
      { kind: 'params', patch: { chassis: { massKg: 1600 } } },
      'hook',
      'mass',
    );
    expect(mass.replies).toEqual([]);
    app.shift(5);
    app.stepFrame();
    expect(app.state.gear).toBe(6);
    const ratios = app.params.gearbox.ratios.slice(0, 4);
    const four = app.setup.apply({ kind: 'params', patch: { gearbox: { ratios } } }, 'hook', '4');
    expect(four.replies).toEqual([
      { text: 'The car was in 6th gear, which no longer exists: now in 4th.', kind: 'note' },
    ]);
    app.stepFrame();
    expect(app.state.gear).toBe(4);
    // The same ratios again change nothing: no adaptation, and the recording is kept.
    expect(
      app.setup.apply({ kind: 'params', patch: { gearbox: { ratios } } }, 'hook', '4').replies,
    ).toEqual([
      { text: 'Nothing changed: the recording and the drive so far are kept.', kind: 'note' },
    ]);
  });

  it('announces pause, resume and single steps as loop events', () => {
    const { app } = makeApp();
    const events: string[] = [];
    app.onLoop((e) => events.push(e));
    app.pause();
    app.pause();
    app.stepFrame();
    app.togglePause();
    expect(events).toEqual(['pause', 'step', 'resume']);
  });

  it('times the whole frame (frame listeners included) apart from its own work', () => {
    const canvas = document.createElement('canvas');
    const help = document.createElement('div');
    document.body.append(canvas, help);
    let clock = 0;
    const app = new App({ canvas, help }, { window, now: () => clock });
    apps.push(app);
    // The listener (say, the charts) takes 3 ms of the fake clock.
    app.onFrame(() => {
      clock += 3;
    });
    for (let i = 0; i < 20; i++) app.runFrame((clock += 16));
    expect(app.stats.workPercentile(1)).toBe(0);
    expect(app.wholeFrameStats.workPercentile(0.5)).toBe(3);
    const hook = createTestHook(app, canvas);
    expect(hook.frameStats().p95FrameMs).toBe(3);
    expect(hook.frameLog(5).frameMs).toEqual([3, 3, 3, 3, 3]);
    expect(hook.frameLog(5).workMs).toEqual([0, 0, 0, 0, 0]);
  });

  it('shows the help on the first visit only, and the hook is read-only', () => {
    const { app, store, canvas, help } = makeApp();
    expect(app.help.visible).toBe(true);
    app.help.mount();
    expect(help.hidden).toBe(false);
    expect(help.querySelectorAll('tr').length).toBeGreaterThan(20);
    press('keydown', 'KeyH');
    expect(app.help.visible).toBe(false);
    expect(help.hidden).toBe(true);
    expect(store.get('carSandbox.helpSeen')).toBe('1');
    const hook = createTestHook(app, canvas);
    expect(Object.isFrozen(hook)).toBe(true);
    expect(() => {
      (hook as unknown as { gear: number }).gear = 5;
    }).toThrow();
    expect(hook.gear).toBe(1);
    expect(hook.frameStats().frames).toBe(1);
  });

  it('reads a gamepad once the browser announces it (gamepadconnected), hot-plug', () => {
    const buttons = Array.from({ length: 17 }, () => ({ pressed: false, value: 0 }));
    const pad = {
      connected: true,
      id: 'pad',
      index: 0,
      mapping: 'standard',
      axes: [0, 0],
      buttons,
    };
    let pads: (PadLike | null)[] = [];
    let polls = 0;
    const { app, frames } = makeApp(() => {
      polls++;
      return pads;
    });
    frames(5);
    // Asleep until the event: no getGamepads() per frame on a page without a pad.
    expect(polls).toBe(0);
    pads = [pad];
    buttons[PAD.rt]!.value = 1;
    window.dispatchEvent(new Event('gamepadconnected'));
    frames(60);
    expect(polls).toBe(60);
    expect(app.state.vLongMps).toBeGreaterThan(2);
    expect(app.controls.throttle).toBe(1);
    pads = [];
    frames(5);
    expect(app.controls.throttle).toBeLessThan(1);
    expect(app.input.intent.accelerate).toBe(0);
  });

  it('a 2 s frame (debugger pause) advances the car by at most the clamp', () => {
    const { app, frames } = makeApp();
    press('keydown', 'ArrowUp');
    frames(60);
    const t = app.state.timeS;
    frames(1, 2000);
    expect(app.state.timeS - t).toBeLessThanOrEqual(0.1 + 1e-9);
    expect(app.loop.clampedFrames).toBe(1);
  });
});
