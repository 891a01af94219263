// @vitest-environment happy-dom
import 'vitest-canvas-mock';
import { afterEach, describe, expect, it } from 'vitest';
import { App } from '../../src/app';
import {
  DEFAULT_PRESET,
  MODEL_CHAPTERS,
} from '../../packages/car-physics-engine/src/physics/presets';
import { mountCompareCharts } from '../../src/telemetry/compare-charts';
import { ShadowCars } from '../../src/ui/shadows/shadow-cars';
import { mountShadowPanel } from '../../src/ui/shadows/shadow-panel';
import { SetupStore } from '../../src/setup/setup-store';
import { choose } from './dom-helpers';

const apps: App[] = [];
afterEach(() => {
  while (apps.length) apps.pop()!.dispose();
  document.body.replaceChildren();
});

function mount() {
  const canvas = document.createElement('canvas');
  const help = document.createElement('div');
  const host = document.createElement('section');
  document.body.append(canvas, help, host);
  const setup = new SetupStore({ presetId: DEFAULT_PRESET });
  const app = new App({ canvas, help }, { window }, { setup });
  apps.push(app);
  let now = 1000;
  const frames = (n: number) => {
    for (let i = 0; i < n; i++) app.runFrame((now += 1000 / 60));
  };
  app.runFrame(now);
  const shadows = new ShadowCars(app, setup);
  const panel = mountShadowPanel(host, shadows, setup);
  const q = <T extends Element>(sel: string) => host.querySelector<T>(sel)!;
  const addButton = () =>
    Array.from(host.querySelectorAll('button')).find((b) => b.textContent === 'Add shadow car')!;
  return { app, setup, shadows, panel, host, q, addButton, frames };
}

describe('the Shadow cars panel', () => {
  it('adds from the picker, a row per shadow with its Remove button; at most three, saying why', () => {
    const { shadows, host, q, addButton } = mount();
    expect(host.querySelector('details')!.open).toBe(true);
    expect(host.querySelector('summary')!.textContent).toBe('Shadow cars');
    const pick = q<HTMLSelectElement>('select[aria-label="Setup of the shadow car"]');
    choose(pick, 'preset:hatchback');
    addButton().click();
    choose(pick, 'current');
    addButton().click();
    const rows = () => Array.from(host.querySelectorAll('.shadow-list li'));
    expect(rows().map((li) => li.querySelector('.shadow-label')!.textContent)).toEqual([
      'hatchback',
      'Current (copy)',
    ]);
    expect(rows().map((li) => li.querySelector('button')!.getAttribute('aria-label'))).toEqual([
      'Remove hatchback',
      'Remove Current (copy)',
    ]);
    choose(pick, 'preset:rally-gravel');
    addButton().click();
    expect(addButton().disabled).toBe(true);
    expect(q('.shadow-msg').textContent).toMatch(/At most 3 shadow cars/);
    (rows()[0]!.querySelector('button') as HTMLButtonElement).click();
    expect(shadows.shadows.map((s) => s.label)).toEqual(['Current (copy)', 'rally-gravel']);
    expect(addButton().disabled).toBe(false);
    expect(q('.shadow-msg').textContent).toBe('');
  });

  it('offers the chapter below the current one, and one number changed (a refused value says why)', () => {
    const { setup, shadows, q, addButton } = mount();
    const pick = q<HTMLSelectElement>('select[aria-label="Setup of the shadow car"]');
    const values = () => Array.from(pick.options, (o) => o.value);
    // The default car is at the friction circle: the chapter below is the one before it.
    const i = MODEL_CHAPTERS.findIndex((c) => c.id === 'friction-circle');
    expect(values()).toContain(`chapter:${MODEL_CHAPTERS[i - 1]!.id}`);
    expect(values().filter((v) => v.startsWith('chapter:'))).toHaveLength(1);
    // At chapter 1 there is none below.
    setup.apply({ kind: 'preset', presetId: 'lecture-basic' }, 'panel', 'preset');
    expect(values().filter((v) => v.startsWith('chapter:'))).toEqual([]);
    choose(pick, 'change');
    expect(q<HTMLElement>('.shadow-change').hidden).toBe(false);
    choose(q<HTMLSelectElement>('select[aria-label="Parameter to change"]'), 'chassis.massKg');
    const value = q<HTMLInputElement>('input[aria-label="New value"]');
    value.value = '-5';
    addButton().click();
    expect(shadows.shadows).toHaveLength(0);
    expect(q('.shadow-msg').textContent).toMatch(/chassis.*mass.*-5/i);
    value.value = '1600';
    addButton().click();
    expect(shadows.shadows.map((s) => s.params.chassis.massKg)).toEqual([1600]);
    expect(shadows.tokens()).toEqual(['change:chassis.massKg=1600']);
  });

  it('the comparison charts: a channel per car, the deltas, a line per shadow', () => {
    const { app, shadows, panel, frames } = mount();
    shadows.add('preset:lecture-basic');
    const charts = mountCompareCharts(panel.chartsHost, shadows, { now: () => 0 });
    const key = (type: string) =>
      window.dispatchEvent(new KeyboardEvent(type, { code: 'ArrowUp', key: 'ArrowUp' }));
    key('keydown');
    frames(180);
    key('keyup');
    charts.redraw();
    const select = panel.chartsHost.querySelector<HTMLSelectElement>(
      'select[aria-label="Compare channel"]',
    )!;
    expect(select.value).toBe('speed');
    const [line] = charts.lines();
    const sampleT = shadows.compare.rings[0]!.last(0);
    expect(sampleT).toBeGreaterThan(2.9);
    // The basic model's constant force against the Corvette's engine: metres apart after 3 s.
    const d = shadows.info()[0]!;
    expect(Math.abs(d.deltaM)).toBeGreaterThan(1);
    expect(line).toBe(
      `lecture-basic: ${d.deltaM < 0 ? '−' : '+'}${Math.abs(d.deltaM).toFixed(1)} m, ` +
        `${d.deltaS < 0 ? '−' : '+'}${Math.abs(d.deltaS).toFixed(2)} s at ${sampleT.toFixed(1)} s`,
    );
    // Along a straight line, the delta is the difference of the x positions.
    expect(Math.abs(d.deltaM - (d.xM - app.state.xM))).toBeLessThan(0.2);
    choose(select, 'slipAngleRear');
    expect(charts.channel).toBe('slipAngleRear');
    expect(panel.chartsHost.querySelector('.compare-lines')!.children).toHaveLength(1);
    charts.destroy();
  });
});
