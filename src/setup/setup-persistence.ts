/**
 * Where the page keeps the user's setup: the URL fragment (so that the address is a link to
 * it) and local storage (so that a reload keeps it), and the other way round, the setup to
 * start with and a link that changes while the page is open (`hashchange`).
 *
 * Writes are coalesced: `schedule` asks for a save and the last setup asked for is written
 * `delayMs` later (250 ms by default), so that dragging a slider does not rewrite the address
 * and storage sixty times a second (browsers also throttle `history.replaceState`). A pending
 * save is written at once when the page is hidden or left (`pagehide`), so a reload right
 * after a change keeps it. The fragment is replaced, never pushed: a change of a parameter is
 * not a page in the history.
 *
 * The fragment also carries the shadow cars to compare with (`shadow=hatchback`, repeatable;
 * `shadow=current` for the current setup; docs/page.md#recording-a-drive): this module keeps those
 * entries apart from the setup (the codec never sees them), checks them (`readShadowEntries`:
 * unknown presets and more than MAX_LINK_SHADOWS are left out with a note), exposes them
 * (`shadows`, `onShadowLinkChange`) and writes them back after the setup whenever it rewrites
 * the address (`setShadows` when the shadows change).
 *
 * It keeps the open lesson apart the same way (`lesson=weight-transfer`, one entry, written last;
 * docs/lessons.md): `lesson` and `onLessonLinkChange` give it, `setLesson` when a lesson opens
 * or closes. Which ids are lessons is the lessons' business (src/ui/lessons/lessons/lessons.ts), not this one's.
 *
 * The encoding and every check of untrusted input are the codec's (./setup-codec); this
 * module never throws on what it reads.
 */
import { DEFAULT_PRESET, PRESETS } from 'car-physics-engine';
import { MODEL_CHAPTERS } from 'car-physics-engine/schema';
import {
  type DecodedSetup,
  type Setup,
  type SetupSource,
  type SetupStorage,
  STORAGE_KEY,
  changeCount,
  decodeFragment,
  encodeFragment,
  ignoredNotes,
  initialSetup,
  saveStoredSetup,
} from './setup-codec';
import type { SetupStore } from './setup-store';

/** The browser services the store uses (handed in, so that tests can replace them). */
export interface SetupStoreEnv {
  /** The page's address: the fragment is read, the path and query are kept when it is rewritten. */
  readonly location: Pick<Location, 'hash' | 'pathname' | 'search'>;
  /** Rewrites the address without a navigation. */
  readonly history: Pick<History, 'replaceState' | 'state'>;
  /** Local storage; null where it is unavailable (blocked, private mode). */
  readonly storage: SetupStorage | null;
  /** `hashchange` and `pagehide` events, and the timer of the coalesced save. */
  readonly window: Pick<
    Window,
    'addEventListener' | 'removeEventListener' | 'setTimeout' | 'clearTimeout'
  >;
}

/** Options of the store. */
export interface SetupStoreOptions {
  /** Delay of a coalesced save, ms. Default 250. Range [0, 5000]. */
  delayMs?: number;
  /** Storage key. Default `STORAGE_KEY`. */
  key?: string;
}

/** The setup to start with, where it came from, and what the user should be told. */
export interface StartSetup extends DecodedSetup {
  /** The link (fragment), the stored setup, or the default preset. */
  readonly from: SetupSource;
  /** One line per part of the link or stored setup that was left out (empty when none). */
  readonly notes: readonly string[];
  /** The link's shadow cars (`shadow=` tokens that check out), in order. */
  readonly shadows: readonly string[];
  /** The link's lesson (`lesson=` value, unchecked), or null. */
  readonly lesson: string | null;
}

/** What a changed link brought. */
export interface LinkSetup extends DecodedSetup {
  /** The new fragment, as the address shows it. */
  readonly fragment: string;
}

/** Keeps the setup in the address and in local storage. Create one per page. */
export class SetupPersistence {
  private readonly delayMs: number;
  private readonly key: string;
  private pending: (() => Setup) | null = null;
  private timer: number | null = null;
  /** The fragment last written or read (without '#'), to recognise our own address. */
  private lastFragment: string | null = null;
  private readonly linkListeners: ((d: LinkSetup) => void)[] = [];
  private readonly shadowListeners: ((tokens: readonly string[], notes: string[]) => void)[] = [];
  private shadowTokens: string[] = [];
  private readonly lessonListeners: ((id: string | null) => void)[] = [];
  private lessonValue: string | null = null;
  private storageOkValue = true;
  private savesValue = 0;

  constructor(
    private readonly env: SetupStoreEnv,
    options: SetupStoreOptions = {},
  ) {
    this.delayMs = Math.min(5000, Math.max(0, options.delayMs ?? 250));
    this.key = options.key ?? STORAGE_KEY;
    env.window.addEventListener('hashchange', this.onHashChange);
    env.window.addEventListener('pagehide', this.onPageHide);
  }

  /**
   * The setup to start with: the link's if the address has a fragment, else the stored one,
   * else the default preset. Never throws; bad parts are left out and listed in `notes`.
   */
  initial(): StartSetup {
    let stored: string | null;
    try {
      stored = this.env.storage ? this.env.storage.getItem(this.key) : null;
    } catch {
      // Storage that cannot be read (blocked, private mode) holds nothing for us.
      stored = null;
    }
    const hash = this.readHash();
    const split = splitShadows(stripHash(hash));
    const start = initialSetup(split.setup, stored);
    const shadows = readShadowEntries(split.shadows);
    this.shadowTokens = shadows.tokens;
    this.lessonValue = split.lesson;
    this.lastFragment = stripHash(hash);
    const from = start.from === 'link' ? 'link' : 'stored setup';
    return {
      ...start,
      notes: [...ignoredNotes(start.ignored, from), ...shadows.notes],
      shadows: shadows.tokens,
      lesson: split.lesson,
    };
  }

  /** The shadow cars the address carries, as `shadow=` tokens, in order. */
  get shadows(): readonly string[] {
    return this.shadowTokens;
  }

  /**
   * The shadow cars changed (added, removed on the page): the address carries `tokens` from
   * now on (at once; the setup part stays as it is).
   */
  setShadows(tokens: readonly string[]): void {
    this.shadowTokens = tokens.slice();
    const setupPart = splitShadows(stripHash(this.readHash())).setup;
    this.writeAddress(joinShadows(setupPart, this.shadowTokens, this.lessonValue));
  }

  /** The lesson the address carries (`lesson=` value), or null. */
  get lesson(): string | null {
    return this.lessonValue;
  }

  /**
   * A lesson opened (its id) or closed (null) on the page: the address carries it from now on
   * (at once; the setup and the shadow cars stay as they are).
   */
  setLesson(id: string | null): void {
    this.lessonValue = id;
    const setupPart = splitShadows(stripHash(this.readHash())).setup;
    this.writeAddress(joinShadows(setupPart, this.shadowTokens, id));
  }

  /**
   * Subscribes to links opened while the page is open whose lesson differs from the page's:
   * the new `lesson=` value (unchecked), or null for none; returns the unsubscribe function.
   */
  onLessonLinkChange(fn: (id: string | null) => void): () => void {
    this.lessonListeners.push(fn);
    return () => {
      const i = this.lessonListeners.indexOf(fn);
      if (i >= 0) this.lessonListeners.splice(i, 1);
    };
  }

  /**
   * Subscribes to links opened while the page is open whose shadow cars differ from the
   * page's: the tokens that check out and a note for each left out; returns the unsubscribe
   * function.
   */
  onShadowLinkChange(fn: (tokens: readonly string[], notes: string[]) => void): () => void {
    this.shadowListeners.push(fn);
    return () => {
      const i = this.shadowListeners.indexOf(fn);
      if (i >= 0) this.shadowListeners.splice(i, 1);
    };
  }

  /**
   * Asks for `current()` to be saved; it is called and written `delayMs` after the first of
   * a run of requests (one write however many requests come in between).
   */
  schedule(current: () => Setup): void {
    this.pending = current;
    if (this.timer !== null) return;
    this.timer = this.env.window.setTimeout(() => {
      this.timer = null;
      this.flush();
    }, this.delayMs);
  }

  /** Writes a pending save now (nothing if none is pending). */
  flush(): void {
    if (this.timer !== null) {
      this.env.window.clearTimeout(this.timer);
      this.timer = null;
    }
    const current = this.pending;
    this.pending = null;
    if (current) this.save(current());
  }

  /** Writes `setup` to the address and to storage now. Returns whether storage took it. */
  save(setup: Setup): boolean {
    this.writeAddress(joinShadows(fragmentOf(setup), this.shadowTokens, this.lessonValue));
    this.storageOkValue = saveStoredSetup(this.env.storage, setup, this.key);
    this.savesValue++;
    return this.storageOkValue;
  }

  /** Whether the last save reached storage (false: blocked or full; the address still has it). */
  get storageOk(): boolean {
    return this.storageOkValue;
  }

  /** Saves written so far. */
  get saves(): number {
    return this.savesValue;
  }

  /** Whether a save is waiting for its delay. */
  get hasPending(): boolean {
    return this.pending !== null;
  }

  /**
   * Subscribes to links opened while the page is open (the fragment changed by the user or
   * by a link on the page, not by this store); returns the unsubscribe function.
   */
  onLinkChange(fn: (d: LinkSetup) => void): () => void {
    this.linkListeners.push(fn);
    return () => {
      const i = this.linkListeners.indexOf(fn);
      if (i >= 0) this.linkListeners.splice(i, 1);
    };
  }

  /** Writes a pending save and removes the listeners. */
  dispose(): void {
    this.flush();
    this.env.window.removeEventListener('hashchange', this.onHashChange);
    this.env.window.removeEventListener('pagehide', this.onPageHide);
    this.linkListeners.length = 0;
    this.lessonListeners.length = 0;
  }

  /** Puts `fragment` (without '#'; '' for none) into the address, unless it is there. */
  private writeAddress(fragment: string): void {
    if (fragment === this.lastFragment && stripHash(this.readHash()) === fragment) return;
    const { pathname, search } = this.env.location;
    const url = fragment === '' ? `${pathname}${search}` : `${pathname}${search}#${fragment}`;
    try {
      this.env.history.replaceState(this.env.history.state, '', url);
    } catch {
      // A sandboxed frame may refuse; storage still keeps the setup.
    }
    this.lastFragment = fragment;
  }

  private readHash(): string {
    try {
      const h = this.env.location.hash;
      return typeof h === 'string' ? h : '';
    } catch {
      return '';
    }
  }

  private readonly onHashChange = (): void => {
    const hash = this.readHash();
    const fragment = stripHash(hash);
    if (fragment === this.lastFragment) return;
    const previous = splitShadows(this.lastFragment ?? '').setup;
    this.lastFragment = fragment;
    const split = splitShadows(fragment);
    const shadows = readShadowEntries(split.shadows);
    if (shadows.tokens.join('&') !== this.shadowTokens.join('&') || shadows.notes.length > 0) {
      this.shadowTokens = shadows.tokens;
      for (const fn of this.shadowListeners.slice()) fn(shadows.tokens, shadows.notes);
    }
    if (split.lesson !== this.lessonValue) {
      this.lessonValue = split.lesson;
      for (const fn of this.lessonListeners.slice()) fn(split.lesson);
    }
    if (split.setup === previous) return;
    // A change made by hand is newer than one still waiting to be written: drop the latter.
    this.pending = null;
    const decoded = decodeFragment(split.setup, 'link');
    for (const fn of this.linkListeners.slice()) fn({ ...decoded, fragment });
  };

  private readonly onPageHide = (): void => this.flush();
}

/**
 * The fragment for a setup (without '#'): the link format, or '' for the default preset
 * without changes (a plain address).
 */
export function fragmentOf(setup: Setup): string {
  return setup.presetId === DEFAULT_PRESET && changeCount(setup) === 0 ? '' : encodeFragment(setup);
}

function stripHash(h: string): string {
  return h.startsWith('#') ? h.slice(1) : h;
}

/**
 * Keeps `store`'s setup in the address and local storage (every change, coalesced), from the
 * start (a stored setup becomes a link to share; the bad parts of a link are dropped at
 * once), and hands a link opened while the page is open to the store as a patch. Returns the
 * function that disconnects the two.
 */
export function persistSetup(store: SetupStore, persistence: SetupPersistence): () => void {
  const current = (): Setup => store.setup;
  persistence.schedule(current);
  const offs = [
    store.subscribe(() => persistence.schedule(current)),
    persistence.onLinkChange((d) => {
      store.apply(
        { kind: 'setup', setup: d.setup, ignored: d.ignored },
        'link',
        'Setup from the link: every parameter set to it.',
      );
    }),
  ];
  return () => {
    for (const off of offs) off();
  };
}

/** Most shadow cars a link adds (the page's most). */
export const MAX_LINK_SHADOWS = 3;

/** Name of the fragment's shadow entries. */
const SHADOW_NAME = 'shadow';
/** Name of the fragment's lesson entry. */
const LESSON_NAME = 'lesson';

/** A fragment entry's value, percent-decoded (an undecodable one as written, so that a check names it). */
function entryValue(piece: string, name: string): string {
  const raw = piece.slice(name.length + 1);
  try {
    return decodeURIComponent(raw);
  } catch {
    return raw;
  }
}

/**
 * Splits a fragment (without '#') into its setup part (every other entry, in order, as
 * written), the values of its `shadow=` entries and the value of its first `lesson=` entry
 * (null without one), percent-decoded.
 */
export function splitShadows(fragment: string): {
  setup: string;
  shadows: string[];
  lesson: string | null;
} {
  const rest: string[] = [];
  const shadows: string[] = [];
  let lesson: string | null = null;
  if (fragment === '') return { setup: '', shadows, lesson };
  for (const piece of fragment.split('&')) {
    if (piece.startsWith(`${SHADOW_NAME}=`)) shadows.push(entryValue(piece, SHADOW_NAME));
    else if (piece.startsWith(`${LESSON_NAME}=`)) lesson ??= entryValue(piece, LESSON_NAME);
    else rest.push(piece);
  }
  return { setup: rest.join('&'), shadows, lesson };
}

/**
 * `setup` (a setup fragment, '' for none) with a `shadow=` entry per token after it, and the
 * `lesson=` entry last when `lesson` is not null.
 */
export function joinShadows(
  setup: string,
  tokens: readonly string[],
  lesson: string | null = null,
): string {
  const parts = setup === '' ? [] : [setup];
  for (const t of tokens) {
    parts.push(`${SHADOW_NAME}=${encodeURIComponent(t).replace(/%3A/g, ':')}`);
  }
  if (lesson !== null) parts.push(`${LESSON_NAME}=${encodeURIComponent(lesson)}`);
  return parts.join('&');
}

const CHANGE_TOKEN =
  /^change:[A-Za-z]+\.[A-Za-z]+=([+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?|[A-Za-z][A-Za-z0-9-]*)$/;

/**
 * Checks a link's `shadow=` values: a preset id, `current`, `chapter:<id>` (a lecture chapter
 * of the current setup) or `change:<group.key>=<value>` (the current setup with one parameter
 * changed: a number, `true`/`false` for a switch, an option's name for a choice; whether the
 * parameter takes it is the shadow cars' check when they add it). The first MAX_LINK_SHADOWS that check out are kept; a note says what was left out.
 */
export function readShadowEntries(values: readonly string[]): {
  tokens: string[];
  notes: string[];
} {
  const tokens: string[] = [];
  const notes: string[] = [];
  const presets = PRESETS.map((p) => p.id);
  for (const v of values) {
    const ok =
      v === 'current' ||
      presets.includes(v) ||
      (v.startsWith('chapter:') && MODEL_CHAPTERS.some((ch) => `chapter:${ch.id}` === v)) ||
      CHANGE_TOKEN.test(v);
    if (!ok) {
      const shown = v.length > 40 ? `${v.slice(0, 37)}...` : v;
      notes.push(
        `From the link, ignored: shadow: "${shown}" is not a preset; allowed: ${presets.join(', ')} or current`,
      );
    } else tokens.push(v);
  }
  if (tokens.length > MAX_LINK_SHADOWS) {
    notes.push(
      `From the link, ignored: shadow: ${tokens.length} shadow cars given; only the first ${MAX_LINK_SHADOWS} are added`,
    );
    tokens.length = MAX_LINK_SHADOWS;
  }
  return { tokens, notes };
}
