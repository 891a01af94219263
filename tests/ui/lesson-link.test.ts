/**
 * What the lessons need of the address and of the shadow cars' setups:
 *  - the fragment's `lesson=<id>` entry is kept apart from the setup (the codec never sees it,
 *    so no "ignored" note), written last whenever the address is rewritten, and a link that
 *    changes it goes to its listeners (src/setup/setup-persistence.ts);
 *  - `change:group.key=value` also takes a switch (`true`/`false`) or a choice's option, as a
 *    lesson's "try changing" does, and refuses a value the parameter does not take
 *    (src/ui/lab/lab-setups.ts); the link keeps those tokens.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { resolveLabSetup } from '../../src/ui/lab/lab-setups';
import {
  SetupPersistence,
  type SetupStoreEnv,
  joinShadows,
  readShadowEntries,
  splitShadows,
} from '../../src/setup/setup-persistence';
import { SetupStore } from '../../src/setup/setup-store';
import { LESSONS } from '../../src/lessons/catalogue';

function fakeEnv(hash = '') {
  const location = { hash, pathname: '/', search: '' };
  const history = {
    state: null as unknown,
    replaceState(_s: unknown, _t: string, url?: string | URL | null) {
      const u = String(url);
      const i = u.indexOf('#');
      location.hash = i < 0 ? '' : u.slice(i);
    },
  };
  const items = new Map<string, string>();
  const storage = {
    getItem: (k: string) => items.get(k) ?? null,
    setItem: (k: string, v: string) => void items.set(k, v),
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
  const openLink = (h: string) => {
    location.hash = h;
    target.dispatchEvent(new Event('hashchange'));
  };
  return { env, location, openLink };
}

beforeEach(() => {
  vi.useFakeTimers();
});
afterEach(() => {
  vi.useRealTimers();
});

describe('the lesson in the link', () => {
  it('is split from the setup and the shadows, and joined back last', () => {
    expect(splitShadows('v=1&preset=hatchback&lesson=basic&shadow=corvette')).toEqual({
      setup: 'v=1&preset=hatchback',
      shadows: ['corvette'],
      lesson: 'basic',
    });
    expect(splitShadows('lesson=a&lesson=b').lesson).toBe('a');
    expect(splitShadows('lesson=%E0').lesson).toBe('%E0');
    expect(joinShadows('v=1&preset=hatchback', ['corvette'], 'weight-transfer')).toBe(
      'v=1&preset=hatchback&shadow=corvette&lesson=weight-transfer',
    );
    expect(joinShadows('', [], 'basic')).toBe('lesson=basic');
  });

  it('starts on the link’s lesson without a note, the setup as the rest says', () => {
    const { env } = fakeEnv('#v=1&preset=hatchback&lesson=weight-transfer');
    const start = new SetupPersistence(env).initial();
    expect(start.lesson).toBe('weight-transfer');
    expect(start.setup.presetId).toBe('hatchback');
    expect(start.notes).toEqual([]);
    expect(start.from).toBe('link');
    // A link of a lesson only is a plain address for the setup (the stored one, or the default).
    const only = new SetupPersistence(fakeEnv('#lesson=basic').env).initial();
    expect(only.lesson).toBe('basic');
    expect(only.notes).toEqual([]);
    expect(only.setup.presetId).toBe('corvette');
  });

  it('stays in the address through saves and shadow changes, and goes when set to null', () => {
    const { env, location } = fakeEnv('#lesson=basic');
    const p = new SetupPersistence(env);
    p.initial();
    p.save({ presetId: 'hatchback', changes: {} });
    expect(location.hash).toBe('#v=1&preset=hatchback&lesson=basic');
    p.setShadows(['corvette']);
    expect(location.hash).toBe('#v=1&preset=hatchback&shadow=corvette&lesson=basic');
    p.setLesson('aids');
    expect(p.lesson).toBe('aids');
    expect(location.hash).toBe('#v=1&preset=hatchback&shadow=corvette&lesson=aids');
    p.setLesson(null);
    expect(location.hash).toBe('#v=1&preset=hatchback&shadow=corvette');
    p.setShadows([]);
    p.save({ presetId: 'corvette', changes: {} });
    expect(location.hash).toBe('');
  });

  it('a link opened later: a changed lesson goes to its listeners, the setup only if it changed', () => {
    const { env, openLink } = fakeEnv('#v=1&preset=hatchback');
    const p = new SetupPersistence(env);
    p.initial();
    const lessons: (string | null)[] = [];
    const setups: string[] = [];
    p.onLessonLinkChange((id) => lessons.push(id));
    p.onLinkChange((d) => setups.push(d.setup.presetId));
    openLink('#v=1&preset=hatchback&lesson=engine');
    expect(lessons).toEqual(['engine']);
    expect(setups).toEqual([]);
    openLink('#v=1&preset=hatchback&lesson=engine&shadow=corvette');
    expect(lessons).toEqual(['engine']);
    openLink('#v=1&preset=hatchback');
    expect(lessons).toEqual(['engine', null]);
    expect(setups).toEqual([]);
  });
});

describe('a shadow car with one switch or choice changed', () => {
  const store = new SetupStore({ presetId: 'corvette' });

  it('takes true/false for a switch and an option for a choice', () => {
    const abs = resolveLabSetup('change:aids.abs=false', store, 0.001);
    if (!abs || typeof abs === 'string') throw new Error(String(abs));
    expect(abs.setup.params.aids.abs).toBe(false);
    expect(abs.label).toMatch(/^Current, aids .* off$/);
    const diff = resolveLabSetup('change:drivetrain.differential=locked', store, 0.001);
    if (!diff || typeof diff === 'string') throw new Error(String(diff));
    expect(diff.setup.params.drivetrain.differential).toBe('locked');
    expect(diff.label).toMatch(/locked$/);
    // The store's own setup is untouched.
    expect(store.params.drivetrain.differential).not.toBe('locked');
  });

  it('refuses a value the parameter does not take, naming it', () => {
    expect(resolveLabSetup('change:aids.abs=maybe', store, 0.001)).toMatch(/is refused: /);
    expect(resolveLabSetup('change:drivetrain.differential=spool', store, 0.001)).toMatch(
      /is refused: /,
    );
  });

  it('every lesson’s "try changing" resolves on every lesson’s setup, and its link token is kept', () => {
    for (const l of LESSONS) {
      const token = `change:${l.tryChanging.key}=${String(l.tryChanging.value)}`;
      const r = resolveLabSetup(token, store, 0.001);
      expect(typeof r, `${l.id}: ${String(r)}`).toBe('object');
      expect(readShadowEntries([token])).toEqual({ tokens: [token], notes: [] });
    }
  });
});
