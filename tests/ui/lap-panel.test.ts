// @vitest-environment happy-dom
/**
 * The lap session and the Laps panel on a stand-in App whose car follows the circuit's centre
 * line at set speeds: laps and the table against L/v, the best lap kept as the ghost (stored,
 * on the track at its own pace), the live delta against its closed form (−0.2·t at 1.2 times
 * the ghost's speed), a reset dropping the lap in progress, a damaged stored ghost noted, and
 * Import / Clear (a bad file refused in the alert line, changing nothing).
 */
import 'vitest-canvas-mock';
import { afterEach, describe, expect, it } from 'vitest';
import { CIRCUIT_LENGTH_M, centrePoint, centrePointAt } from '../../src/sim/circuit';
import { GHOST_STORAGE_KEY, parseGhostJson } from '../../src/sim/ghost-file';
import { mountLapPanel } from '../../src/ui/laps/lap-panel';
import { LapSession, createLapsHook } from '../../src/ui/laps/lap-session';
import type { LapSessionHost } from '../../src/ui/session-hosts';

const L = CIRCUIT_LENGTH_M;
const DT = 0.001;

afterEach(() => {
  document.body.replaceChildren();
});

type Fn = (...a: never[]) => void;
const sub = (list: Fn[], fn: Fn) => {
  list.push(fn);
  return () => list.splice(list.indexOf(fn), 1);
};

/**
 * A stand-in for the session (LapSessionHost, what the App implements): the listener API and a
 * car placed on the centre line by the test.
 */
function page(stored?: string) {
  const state = { xM: 0, yM: 0, headingRad: 0, vLongMps: 0, vLatMps: 0 };
  const lists = {
    step: [] as Fn[],
    reset: [] as Fn[],
    rec: [] as Fn[],
    seek: [] as Fn[],
    frame: [] as Fn[],
  };
  const app = {
    state,
    stepS: DT,
    addLayer: () => () => undefined,
    presetId: 'corvette',
    onStep: (fn: Fn) => sub(lists.step, fn),
    onReset: (fn: Fn) => sub(lists.reset, fn),
    onRecordingStart: (fn: Fn) => sub(lists.rec, fn),
    onSeek: (fn: Fn) => sub(lists.seek, fn),
    onFrame: (fn: Fn) => sub(lists.frame, fn),
  };
  const items = new Map<string, string>();
  if (stored !== undefined) items.set(GHOST_STORAGE_KEY, stored);
  const storage = {
    getItem: (k: string) => items.get(k) ?? null,
    setItem: (k: string, v: string) => void items.set(k, v),
    removeItem: (k: string) => void items.delete(k),
  };
  const host = document.createElement('section');
  document.body.append(host);
  const session = new LapSession(app as unknown as LapSessionHost, { storage });
  const panel = mountLapPanel(host, session);
  const hook = createLapsHook(session, () => panel.map.draws);
  const p = centrePoint();
  let k = 0;
  let s = -5;
  const place = () => {
    centrePointAt(s, p);
    state.xM = p.xM;
    state.yM = p.yM;
    state.headingRad = Math.atan2(p.ty, p.tx);
  };
  place();
  /** Drives `seconds` at `v` m/s, stepping at 1 kHz and drawing a frame every 16 steps. */
  const drive = (v: number, seconds: number) => {
    const n = Math.round(seconds / DT);
    state.vLongMps = v;
    for (let i = 0; i < n; i++) {
      s += v * DT;
      place();
      k++;
      for (const fn of lists.step) (fn as () => void)();
      if (k % 16 === 0) for (const fn of lists.frame) (fn as (i: object) => void)({ nowMs: k });
    }
  };
  const reset = () => {
    s = -5;
    k = 0;
    place();
    for (const fn of lists.rec) (fn as () => void)();
    for (const fn of lists.reset) (fn as () => void)();
  };
  return { host, session, panel, hook, items, drive, reset };
}

const text = (host: HTMLElement, sel: string) => host.querySelector(sel)!.textContent!;

describe('Laps panel', () => {
  it('times laps, keeps the best as the ghost and shows the delta to it', () => {
    const { host, hook, items, drive } = page();
    expect(text(host, '.laps-state')).toMatch(/^A lap starts when you cross the chequered start/);
    // Two laps at 25 m/s from 5 m behind the line, then 10 s at 30 m/s.
    drive(25, (2 * L + 5) / 25 + 0.3);
    expect(hook.count).toBe(2);
    const lapS = L / 25;
    for (const lap of hook.table()) {
      expect(lap.valid).toBe(true);
      expect(Math.abs(lap.timeS - lapS)).toBeLessThanOrEqual(DT);
    }
    const rows = host.querySelectorAll('.laps-table tbody tr');
    expect(rows).toHaveLength(2);
    expect(host.querySelectorAll('.laps-table tr.laps-best')).toHaveLength(1);
    expect(rows[0]!.querySelector('td')!.textContent).toBe(hook.lastLapS.toFixed(3));
    // Stored after the first lap (the second, as fast to the step, does not replace it).
    const stored = parseGhostJson(items.get(GHOST_STORAGE_KEY)!);
    expect(stored.ghost!.lapTimeS).toBeCloseTo(hook.table()[0]!.timeS, 4);

    drive(30, 10);
    const t = hook.currentLapS;
    expect(t).toBeGreaterThan(9.9);
    const g = hook.ghost!;
    expect(g.shown).toBe(true);
    // The ghost drives at its own pace: at s = 25·t.
    const q = centrePointAt(25 * t, centrePoint());
    expect(Math.hypot(g.xM - q.xM, g.yM - q.yM)).toBeLessThan(0.5);
    // The lap's first 0.3 s at 25 m/s, then 30 m/s: at lap time τ the car is at 30·τ − 1.5 m,
    // where the ghost was at 1.2·τ − 0.06 s: the delta is −0.2·τ + 0.06, τ the last tick's
    // lap time (at most 0.25 s before now).
    expect(hook.deltaS).toBeGreaterThan(-0.2 * t + 0.06 - 0.01);
    expect(hook.deltaS).toBeLessThan(-0.2 * (t - 0.25) + 0.06 + 0.01);
    const delta = host.querySelector('.laps-delta')!;
    expect(delta.classList.contains('laps-ahead')).toBe(true);
    expect(delta.textContent).toMatch(/^−\d\.\d\d s$/);
    expect(hook.mapDraws).toBeGreaterThan(10);
    // Sector 1 done at 30 m/s (at 10.27 s against the best lap's L/3/25 = 12.26 s): green.
    drive(30, 1);
    const s1 = host.querySelectorAll('.laps-sectors tbody tr')[0]!.querySelectorAll('td');
    expect(Number(s1[0]!.textContent)).toBeCloseTo(0.3 + (L / 3 - 7.5) / 30, 2);
    expect(s1[0]!.classList.contains('laps-faster')).toBe(true);
    expect(s1[1]!.classList.contains('laps-running')).toBe(true);
  });

  it('drops the lap in progress on a reset', () => {
    const { hook, drive, reset } = page();
    drive(25, 5);
    expect(hook.currentLapS).toBeGreaterThan(4.7);
    reset();
    expect(Number.isNaN(hook.currentLapS)).toBe(true);
    expect(hook.valid).toBe(false);
    // Lap 1 starts again from the line, 0.2 s later.
    drive(25, 1);
    expect(hook.currentLapS).toBeCloseTo(0.8, 2);
    expect(hook.count).toBe(0);
  });

  it('ignores a damaged stored ghost and says why', () => {
    const { host, hook } = page('{"format":"car-sandbox-ghost","version":1,"preset":"kart"}');
    expect(hook.ghost).toBeNull();
    expect(text(host, '.laps-ghost')).toBe(
      'The stored best lap was ignored: "preset" is "kart"; it must be the id of a preset.',
    );
  });

  it('imports a ghost file, refuses a bad one without change, and clears', async () => {
    const { host, hook, items, drive } = page();
    drive(25, (L + 5) / 25 + 0.3);
    const good = items.get(GHOST_STORAGE_KEY)!;
    const lapS = hook.ghost!.lapTimeS;
    const input = host.querySelector<HTMLInputElement>('input[type=file]')!;
    const load = async (name: string, body: string) => {
      Object.defineProperty(input, 'files', {
        value: [new File([body], name, { type: 'application/json' })],
        configurable: true,
      });
      input.dispatchEvent(new Event('change'));
      await new Promise((r) => setTimeout(r, 20));
    };
    const alert = host.querySelector('[role=alert]')!;
    await load('bad.json', good.replace('"lapTimeS":', '"lapTimeS":-1,"x":'));
    expect(alert.textContent).toBe(
      'bad.json was not imported: "lapTimeS" is -1; it must be a time in (0, 600] s.',
    );
    expect(hook.ghost!.lapTimeS).toBe(lapS);
    expect(items.get(GHOST_STORAGE_KEY)).toBe(good);

    const clear = [...host.querySelectorAll('button')].find(
      (b) => b.textContent === 'Clear best lap',
    )!;
    clear.click();
    expect(hook.ghost).toBeNull();
    expect(items.has(GHOST_STORAGE_KEY)).toBe(false);
    const exportBtn = [...host.querySelectorAll('button')].find(
      (b) => b.textContent === 'Export best lap',
    )!;
    expect(exportBtn.disabled).toBe(true);

    await load('best.json', good);
    expect(alert.textContent).toBe('');
    expect(hook.ghost!.lapTimeS).toBeCloseTo(lapS, 4);
    expect(exportBtn.disabled).toBe(false);
    expect(items.has(GHOST_STORAGE_KEY)).toBe(true);
  });
});
