// @vitest-environment happy-dom
import 'vitest-canvas-mock';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { App } from '../../src/app';
import { createPageHook } from '../../src/page-hook';
import { CHANNELS } from '../../packages/car-physics-engine/src/physics/channels';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import { mountTelemetry } from '../../src/telemetry/charts';
import { LiveTelemetry } from '../../src/telemetry/live';
import { LivePanel } from '../../src/ui/live-panel';
import { type Panel, mountPanel } from '../../src/ui/panel/panel';
import { STORAGE_KEY } from '../../src/setup/setup-codec';
import { SetupPersistence, persistSetup } from '../../src/setup/setup-persistence';
import { SetupStore } from '../../src/setup/setup-store';

const disposers: (() => void)[] = [];
beforeEach(() => {
  vi.useFakeTimers();
});
afterEach(() => {
  while (disposers.length) disposers.pop()!();
  document.body.replaceChildren();
  vi.useRealTimers();
});

/** The page's pieces on happy-dom: the App on a fake clock, the store on a fake address. */
function makePage(hash = '') {
  const canvas = document.createElement('canvas');
  const help = document.createElement('div');
  const host = document.createElement('div');
  document.body.append(canvas, help, host);
  const location = { hash, pathname: '/', search: '' };
  const history = {
    state: null,
    replaceState(_s: unknown, _t: string, url?: string | URL | null) {
      const u = String(url);
      location.hash = u.includes('#') ? u.slice(u.indexOf('#')) : '';
    },
  };
  const items = new Map<string, string>();
  const storage = {
    getItem: (k: string) => items.get(k) ?? null,
    setItem: (k: string, v: string) => void items.set(k, v),
  };
  // Wired as the page wires them (src/main.ts): the store, the App, persistence, the panel.
  const persistence = new SetupPersistence({ location, history, storage, window });
  const start = persistence.initial();
  const store = new SetupStore(start);
  const app = new App(
    { canvas, help },
    { window, storage: null, getGamepads: null },
    { setup: store },
  );
  const unpersist = persistSetup(store, persistence);
  const live = new LivePanel(app, store, { rpmHz: 10, notes: start.notes });
  // Count the live-rpm calls through a wrapped panel.
  const rpmCalls: (number | null)[] = [];
  const build: typeof mountPanel = (el, opts) => {
    const p: Panel = mountPanel(el, opts);
    const set = p.setLiveRpm.bind(p);
    p.setLiveRpm = (rpm) => {
      rpmCalls.push(rpm);
      set(rpm);
    };
    return p;
  };
  const panel = live.mount(host, build);
  disposers.push(
    () => live.dispose(),
    unpersist,
    () => persistence.dispose(),
    () => app.dispose(),
  );
  let now = 1000;
  const frames = (n: number, ms = 1000 / 60) => {
    for (let i = 0; i < n; i++) app.runFrame((now += ms));
  };
  app.runFrame(now);
  const openLink = (h: string) => {
    location.hash = h;
    window.dispatchEvent(new Event('hashchange'));
  };
  return {
    app,
    live,
    panel,
    store,
    persistence,
    host,
    items,
    location,
    frames,
    openLink,
    rpmCalls,
    canvas,
  };
}

const key = (code: string, target: EventTarget = window) =>
  target.dispatchEvent(
    new KeyboardEvent('keydown', { code, key: code, bubbles: true, cancelable: true }),
  );

function typeInto(host: HTMLElement, param: string, text: string): void {
  const input = host.querySelector<HTMLInputElement>(`[data-param="${param}"] .lil-widget input`)!;
  input.focus();
  input.value = text;
  input.dispatchEvent(new Event('input', { bubbles: true }));
  input.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
  input.blur();
}

const status = (host: HTMLElement) =>
  Array.from(host.querySelectorAll('.cp-status-line')).map((p) => p.textContent ?? '');

describe('the panel on the running sandbox', () => {
  it('applies a change to the car at once and saves it (address and storage) a moment later', () => {
    const { app, host, items, location } = makePage();
    vi.advanceTimersByTime(300);
    const before = app.state.timeS;
    typeInto(host, 'tyres.frictionCoefficient', '0.6');
    expect(app.params.tyres.frictionCoefficient).toBe(0.6);
    expect(app.cfg.params.tyres.frictionCoefficient).toBe(0.6);
    // Live: the car was not reset.
    expect(app.state.timeS).toBe(before);
    expect(location.hash).toBe('');
    vi.advanceTimersByTime(300);
    expect(location.hash).toBe('#v=1&preset=corvette&tyres.frictionCoefficient=0.6');
    expect(items.get(STORAGE_KEY)).toBe('v=1&preset=corvette&tyres.frictionCoefficient=0.6');
  });

  it('says so when the car cannot keep its gear: the top gear removed while in it', () => {
    const { app, host } = makePage();
    app.shift(5);
    app.stepFrame();
    expect(app.state.gear).toBe(6);
    const remove = host.querySelector<HTMLButtonElement>('.cp-list-remove button')!;
    remove.click();
    expect(app.cfg.gearCount).toBe(5);
    app.stepFrame();
    expect(app.state.gear).toBe(5);
    expect(status(host)).toContain('The car was in 6th gear, which no longer exists: now in 5th.');
    // Without a gear to lose, no note.
    host.querySelector<HTMLButtonElement>('.cp-list-add button')!.click();
    expect(status(host).join(' ')).not.toContain('no longer exists');
  });

  it('shows a change the sandbox makes itself (T: automatic gearbox), applied once', () => {
    const { app, panel, host, store } = makePage();
    let applied = 0;
    store.subscribe(() => void applied++);
    key('KeyT');
    expect(app.params.gearbox.autoShift).toBe(false);
    expect(applied).toBe(1);
    expect(panel.getParams().gearbox.autoShift).toBe(false);
    expect(status(host)[0]).toBe('Changed from the keyboard: automatic (gearbox.autoShift) → off.');
    const box = host.querySelector<HTMLInputElement>(
      '[data-param="gearbox.autoShift"] input[type="checkbox"]',
    )!;
    expect(box.checked).toBe(false);
  });

  it('takes a link opened while the page is open, and names what it ignored', () => {
    const { app, host, openLink } = makePage();
    openLink('#v=1&preset=hatchback&chassis.massKg=1000&chassis.__proto__=1');
    const expected = presetParams('hatchback');
    expected.chassis.massKg = 1000;
    expect(app.params).toEqual(expected);
    const lines = status(host);
    expect(lines[0]).toContain('Setup from the link');
    expect(lines.some((l) => l.includes('__proto__'))).toBe(true);
  });

  it('starts from a hostile link with the good parts, tells the user, and cleans the address', () => {
    const { app, host, location } = makePage(
      '#v=1&preset=hatchback&tyres.frictionCoefficient=99&chassis.cgHeightM=0.6',
    );
    expect(app.params.chassis.cgHeightM).toBe(0.6);
    expect(app.params.tyres.frictionCoefficient).toBe(
      presetParams('hatchback').tyres.frictionCoefficient,
    );
    expect(status(host).join('\n')).toMatch(/From the link, ignored: .*frictionCoefficient.*99/);
    vi.advanceTimersByTime(300);
    expect(location.hash).toBe('#v=1&preset=hatchback&chassis.cgHeightM=0.6');
  });

  it('marks the engine rpm on the torque curve at the given rate, rounded to 10 rpm', () => {
    const { rpmCalls, frames } = makePage();
    frames(60);
    // 10 Hz over a second of 60 Hz frames.
    expect(rpmCalls.length).toBeGreaterThanOrEqual(9);
    expect(rpmCalls.length).toBeLessThanOrEqual(11);
    expect(rpmCalls.every((r) => r !== null && r % 10 === 0)).toBe(true);
  });

  it('the page hook reads telemetry and setup, and is frozen', () => {
    const { app, store, persistence, canvas, host, frames } = makePage();
    const tm = new LiveTelemetry(app, store, { dtS: app.loop.options.dtS });
    disposers.push(() => tm.dispose());
    const hook = createPageHook(app, canvas, tm, store, persistence);
    expect(Object.isFrozen(hook)).toBe(true);
    expect(Object.isFrozen(hook.telemetry)).toBe(true);
    expect(hook.telemetry.mounted).toBe(false);
    tm.mount(host, mountTelemetry);
    frames(30);
    expect(hook.telemetry.mounted).toBe(true);
    expect(hook.telemetry.samples).toBe(tm.recorder.length);
    expect(hook.telemetry.latest('engineRpm')).toBe(app.state.engineRpm);
    expect(hook.telemetry.latest('no such channel')).toBeNaN();
    expect(hook.telemetry.visibleCharts()).toHaveLength(6);
    expect(hook.telemetry.exportCsv().split('\n')[0]).toMatch(/^t,x,y,heading,/);
    expect(hook.setup.current()).toEqual({ preset: 'corvette', params: {} });
    expect(hook.setup.params()).toEqual(app.params);
    expect(hook.setup.params()).not.toBe(app.params);
    expect(hook.gear).toBe(1);
    // The state through the channels, by the CLI's names; the hook's own names are aliases.
    expect(hook.channels.x).toBe(app.state.xM);
    expect(hook.xM).toBe(hook.channel('x'));
    expect(hook.timeS).toBe(app.state.timeS);
    expect(hook.channel('loadFront')).toBeCloseTo(
      app.state.wheelLoadN[0]! + app.state.wheelLoadN[1]!,
      9,
    );
    expect(hook.channel('nope')).toBeNaN();
    expect(Object.keys(hook.channels)).toHaveLength(CHANNELS.length);
    const layout = hook.layout();
    expect(Object.keys(layout.chips)).toContain('tyre');
    expect(layout.hud.tach!.width).toBeGreaterThan(0);
    expect(() => {
      (hook as unknown as { telemetry: unknown }).telemetry = null;
    }).toThrow();
  });
});
