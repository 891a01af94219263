import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import { STORAGE_KEY, type Setup } from '../../src/setup/setup-codec';
import {
  SetupPersistence,
  type SetupStoreEnv,
  fragmentOf,
} from '../../src/setup/setup-persistence';

/** A page's address, history, storage and window events, without a browser. */
function fakeEnv(hash = '', stored: string | null = null) {
  const location = { hash, pathname: '/sandbox/', search: '?x=1' };
  const urls: string[] = [];
  const history = {
    state: { kept: true } as unknown,
    replaceState(state: unknown, _title: string, url?: string | URL | null) {
      expect(state).toEqual({ kept: true });
      const u = String(url);
      urls.push(u);
      const i = u.indexOf('#');
      location.hash = i < 0 ? '' : u.slice(i);
    },
  };
  const items = new Map<string, string>();
  if (stored !== null) items.set(STORAGE_KEY, stored);
  const storage = {
    full: false,
    getItem: (k: string) => items.get(k) ?? null,
    setItem(k: string, v: string) {
      if (storage.full) throw new DOMException('full', 'QuotaExceededError');
      items.set(k, v);
    },
  };
  const target = new EventTarget();
  const win = {
    addEventListener: target.addEventListener.bind(target),
    removeEventListener: target.removeEventListener.bind(target),
    setTimeout: ((fn: () => void, ms: number) =>
      setTimeout(fn, ms)) as unknown as Window['setTimeout'],
    clearTimeout: ((id: number) => clearTimeout(id)) as Window['clearTimeout'],
  };
  const env: SetupStoreEnv = { location, history, storage, window: win };
  /** The user edits the address (a hashchange event follows, as in a browser). */
  const openLink = (h: string) => {
    location.hash = h;
    target.dispatchEvent(new Event('hashchange'));
  };
  const pagehide = () => target.dispatchEvent(new Event('pagehide'));
  return { env, location, urls, items, storage, openLink, pagehide };
}

const hatch = (massKg: number): Setup => ({
  presetId: 'hatchback',
  changes: { chassis: { massKg } },
});

beforeEach(() => {
  vi.useFakeTimers();
});
afterEach(() => {
  vi.useRealTimers();
});

describe('the setup to start with', () => {
  it('is the link’s when the address has a fragment, even with a stored setup', () => {
    const { env } = fakeEnv('#v=1&preset=hatchback&chassis.massKg=1000', 'v=1&preset=rally-gravel');
    const start = new SetupPersistence(env).initial();
    expect(start.from).toBe('link');
    expect(start.setup).toEqual(hatch(1000));
    expect(start.params.chassis.massKg).toBe(1000);
    expect(start.notes).toEqual([]);
  });

  it('is the stored one without a fragment, and the default preset without either', () => {
    const stored = new SetupPersistence(fakeEnv('', 'v=1&preset=rally-gravel').env).initial();
    expect(stored.from).toBe('storage');
    expect(stored.params).toEqual(presetParams('rally-gravel'));
    const none = new SetupPersistence(fakeEnv('').env).initial();
    expect(none.from).toBe('default');
    expect(none.params).toEqual(presetParams('corvette'));
  });

  it('names every ignored part of a hostile link or stored value, and applies the rest', () => {
    const link = new SetupPersistence(
      fakeEnv('#v=1&preset=hatchback&__proto__.x=1&chassis.massKg=heavy&chassis.cgHeightM=0.6').env,
    ).initial();
    expect(link.params.chassis.cgHeightM).toBe(0.6);
    expect(link.params.chassis.massKg).toBe(presetParams('hatchback').chassis.massKg);
    expect(link.notes).toHaveLength(2);
    expect(link.notes.every((n) => n.startsWith('From the link, ignored: '))).toBe(true);
    expect(link.notes.join(' ')).toContain('__proto__');
    expect(link.notes.join(' ')).toContain('chassis.massKg');
    expect(({} as Record<string, unknown>).x).toBeUndefined();

    const stored = new SetupPersistence(
      fakeEnv('', 'v=1&tyres.frictionCoefficient=99').env,
    ).initial();
    expect(stored.notes).toHaveLength(1);
    expect(stored.notes[0]).toMatch(/^From the stored setup, ignored: .*frictionCoefficient/);
  });

  it('survives storage that throws on reading (blocked cookies)', () => {
    const { env } = fakeEnv('');
    const broken = {
      getItem: () => {
        throw new DOMException('denied', 'SecurityError');
      },
      setItem: () => undefined,
    };
    const start = new SetupPersistence({ ...env, storage: broken }).initial();
    expect(start.from).toBe('default');
  });
});

describe('saving', () => {
  it('coalesces a run of changes into one write, delayMs after the first', () => {
    const { env, urls, items } = fakeEnv('');
    const store = new SetupPersistence(env, { delayMs: 250 });
    let current = hatch(1000);
    for (let m = 1000; m <= 1100; m += 10) {
      current = hatch(m);
      store.schedule(() => current);
      vi.advanceTimersByTime(20);
    }
    // 11 requests over 220 ms: nothing yet, then one write of the last.
    expect(urls).toEqual([]);
    expect(store.hasPending).toBe(true);
    vi.advanceTimersByTime(30);
    expect(urls).toEqual(['/sandbox/?x=1#v=1&preset=hatchback&chassis.massKg=1100']);
    expect(items.get(STORAGE_KEY)).toBe('v=1&preset=hatchback&chassis.massKg=1100');
    expect(store.hasPending).toBe(false);
    expect(store.saves).toBe(1);
    expect(store.storageOk).toBe(true);
  });

  it('writes the default preset without changes as a plain address', () => {
    const { env, urls, location } = fakeEnv('#v=1&preset=hatchback');
    const store = new SetupPersistence(env);
    store.save({ presetId: 'corvette', changes: {} });
    expect(urls).toEqual(['/sandbox/?x=1']);
    expect(location.hash).toBe('');
    expect(fragmentOf({ presetId: 'corvette', changes: {} })).toBe('');
    expect(fragmentOf({ presetId: 'hatchback', changes: {} })).toBe('v=1&preset=hatchback');
  });

  it('does not rewrite an address that already says the same', () => {
    const { env, urls } = fakeEnv('#v=1&preset=hatchback&chassis.massKg=1000');
    const store = new SetupPersistence(env);
    store.initial();
    store.save(hatch(1000));
    expect(urls).toEqual([]);
    store.save(hatch(1001));
    expect(urls).toHaveLength(1);
  });

  it('writes a pending save at once when the page is hidden or left (a reload keeps it)', () => {
    const { env, items, pagehide } = fakeEnv('');
    const store = new SetupPersistence(env);
    store.schedule(() => hatch(1234));
    pagehide();
    expect(items.get(STORAGE_KEY)).toBe('v=1&preset=hatchback&chassis.massKg=1234');
    vi.advanceTimersByTime(1000);
    expect(store.saves).toBe(1);
  });

  it('reports full storage, and still keeps the address', () => {
    const { env, storage, location } = fakeEnv('');
    storage.full = true;
    const store = new SetupPersistence(env);
    expect(store.save(hatch(1500))).toBe(false);
    expect(store.storageOk).toBe(false);
    expect(location.hash).toBe('#v=1&preset=hatchback&chassis.massKg=1500');
  });
});

describe('links opened while the page is open', () => {
  it('hands the decoded setup (and its ignored parts) to the listeners', () => {
    const { env, openLink } = fakeEnv('');
    const store = new SetupPersistence(env);
    store.initial();
    const got: { preset: string; ignored: number; fragment: string }[] = [];
    store.onLinkChange((d) =>
      got.push({ preset: d.setup.presetId, ignored: d.ignored.length, fragment: d.fragment }),
    );
    openLink('#v=1&preset=rally-gravel&chassis.massKg=oops');
    expect(got).toEqual([
      {
        preset: 'rally-gravel',
        ignored: 1,
        fragment: 'v=1&preset=rally-gravel&chassis.massKg=oops',
      },
    ]);
  });

  it('ignores the address it wrote itself, and drops a save overtaken by a new link', () => {
    const { env, openLink, items } = fakeEnv('');
    const store = new SetupPersistence(env);
    let calls = 0;
    const off = store.onLinkChange(() => calls++);
    store.save(hatch(1000));
    openLink('#v=1&preset=hatchback&chassis.massKg=1000');
    expect(calls).toBe(0);
    store.schedule(() => hatch(2000));
    openLink('#v=1&preset=rally-gravel');
    expect(calls).toBe(1);
    expect(store.hasPending).toBe(false);
    vi.advanceTimersByTime(1000);
    expect(items.get(STORAGE_KEY)).toBe('v=1&preset=hatchback&chassis.massKg=1000');
    off();
    openLink('#v=1&preset=hatchback');
    expect(calls).toBe(1);
  });

  it('stops listening on dispose (after writing what was pending)', () => {
    const { env, openLink, items } = fakeEnv('');
    const store = new SetupPersistence(env);
    let calls = 0;
    store.onLinkChange(() => calls++);
    store.schedule(() => hatch(1111));
    store.dispose();
    expect(items.get(STORAGE_KEY)).toBe('v=1&preset=hatchback&chassis.massKg=1111');
    openLink('#v=1&preset=rally-gravel');
    expect(calls).toBe(0);
  });
});

describe('shadow cars in the link', () => {
  it('keeps shadow= entries apart from the setup: no note, the setup as the rest says', () => {
    const { env } = fakeEnv('#v=1&preset=hatchback&shadow=corvette&shadow=current');
    const start = new SetupPersistence(env).initial();
    expect(start.setup.presetId).toBe('hatchback');
    expect(start.notes).toEqual([]);
    expect(start.shadows).toEqual(['corvette', 'current']);
  });

  it('a link of shadows only starts on the stored setup (as a plain address does)', () => {
    const { env } = fakeEnv('#shadow=rally-gravel', 'v=1&preset=hatchback');
    const start = new SetupPersistence(env).initial();
    expect(start.setup.presetId).toBe('hatchback');
    expect(start.shadows).toEqual(['rally-gravel']);
  });

  it('ignores an unknown preset naming it and the allowed ones, and more than three', () => {
    const { env } = fakeEnv(
      '#shadow=nope&shadow=hatchback&shadow=corvette&shadow=current&shadow=rally-gravel',
    );
    const start = new SetupPersistence(env).initial();
    expect(start.shadows).toEqual(['hatchback', 'corvette', 'current']);
    expect(start.notes).toHaveLength(2);
    expect(start.notes[0]).toContain('"nope"');
    expect(start.notes[0]).toContain('corvette, lecture-basic, hatchback, rally-gravel or current');
    expect(start.notes[1]).toMatch(/4 shadow cars given; only the first 3/);
  });

  it('writes them back after the setup when the setup is saved, and when they change', () => {
    const { env, location } = fakeEnv('#shadow=hatchback');
    const p = new SetupPersistence(env);
    p.initial();
    p.save(hatch(1000));
    expect(location.hash).toBe('#v=1&preset=hatchback&chassis.massKg=1000&shadow=hatchback');
    p.setShadows(['hatchback', 'change:chassis.massKg=900']);
    expect(location.hash).toBe(
      '#v=1&preset=hatchback&chassis.massKg=1000&shadow=hatchback&shadow=change:chassis.massKg%3D900',
    );
    // And it reads its own address back to the same tokens.
    const again = new SetupPersistence(fakeEnv(location.hash).env).initial();
    expect(again.shadows).toEqual(['hatchback', 'change:chassis.massKg=900']);
    expect(again.notes).toEqual([]);
    p.setShadows([]);
    expect(location.hash).toBe('#v=1&preset=hatchback&chassis.massKg=1000');
    p.save({ presetId: 'corvette', changes: {} });
    expect(location.hash).toBe('');
  });

  it('a link opened later: changed shadows go to their listeners, the setup only if it changed', () => {
    const { env, openLink } = fakeEnv('#v=1&preset=hatchback');
    const p = new SetupPersistence(env);
    p.initial();
    const setups: string[] = [];
    const shadows: string[][] = [];
    p.onLinkChange((d) => setups.push(d.setup.presetId));
    p.onShadowLinkChange((t, notes) => shadows.push([...t, ...notes]));
    openLink('#v=1&preset=hatchback&shadow=corvette');
    expect(setups).toEqual([]);
    expect(shadows).toEqual([['corvette']]);
    openLink('#v=1&preset=rally-gravel&shadow=corvette');
    expect(setups).toEqual(['rally-gravel']);
    expect(shadows).toHaveLength(1);
    expect(p.shadows).toEqual(['corvette']);
  });
});
