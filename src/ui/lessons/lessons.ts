/**
 * The lessons' switch (docs/lessons.md): the Lessons buttons in the replay bar (live and in a
 * replay), the panel's empty host at the top of the side panel, the `#lesson=<id>` link, and
 * the test hook. The panel and the lessons themselves (./lessons-panel: the catalogue, the
 * session, its stylesheet; KaTeX after them) load the first time it opens, by a button or a
 * link; until then the page holds only this. Closed, it listens to nothing but the link.
 */
import type { LessonEntry, LessonsPanel, LessonsPanelOptions } from './lessons-panel';
import type { LessonState } from './lesson-session';

/** The address's lesson entry (SetupPersistence has it). */
export interface LessonLink {
  /** The lesson the address carries (unchecked), or null. */
  readonly lesson: string | null;
  setLesson(id: string | null): void;
  onLessonLinkChange(fn: (id: string | null) => void): () => void;
}

/** Where the switch puts its buttons (the replay bar). */
export interface LessonsToolbar {
  addTools(live: HTMLElement, replay: HTMLElement): void;
}

/** How the lessons are built into the page. */
export interface LessonsOptions extends Omit<LessonsPanelOptions, 'setLink' | 'onClose'> {
  /** The side panel (#panel): the host goes at its top, before `before`. */
  container: HTMLElement;
  before?: HTMLElement | null;
  toolbar: LessonsToolbar;
  link: LessonLink;
  /** Loads the panel module (default: the dynamic import of ./lessons-panel). */
  loadPanel?: () => Promise<typeof import('./lessons-panel')>;
}

/** `window.__sandbox.lessons` (docs/lessons.md). */
export interface LessonsHook {
  /** Every lesson, with whether it is done (loads the lessons the first time). */
  list(): Promise<LessonEntry[]>;
  /** Opens the panel on lesson `id`; false (the list shown, saying so) for an unknown id. */
  open(id: string): Promise<boolean>;
  /**
   * Plays the open lesson's demonstration as fast as the page can simulate it (the replay jumps
   * to its end); resolves to why not, or null.
   */
  play(): Promise<string | null>;
  /** Where the learner is; `open`: whether the panel is shown. */
  state(): LessonState & { readonly open: boolean };
  /** Closes the panel (the open lesson and its task stay). */
  close(): void;
}

/** The id of the panel's host element (the buttons' aria-controls). */
export const LESSONS_ID = 'lessons';

const CLOSED: LessonState & { readonly open: boolean } = Object.freeze({
  id: null,
  step: 'closed',
  prediction: null,
  measured: null,
  tolerance: null,
  passed: null,
  done: false,
  open: false,
});

/** The lessons' switch and, once opened, its panel. */
export class Lessons {
  readonly liveButton: HTMLButtonElement;
  readonly replayButton: HTMLButtonElement;
  /** The panel's host (empty and hidden until the first open). */
  readonly host: HTMLElement;
  readonly hook: LessonsHook;
  private panel: LessonsPanel | null = null;
  private loading: Promise<LessonsPanel | null> | null = null;
  private readonly offs: (() => void)[] = [];

  constructor(private readonly options: LessonsOptions) {
    const doc = options.container.ownerDocument;
    const button = (): HTMLButtonElement => {
      const b = doc.createElement('button');
      b.type = 'button';
      b.textContent = 'Lessons';
      b.title = 'Guided lessons: one per chapter of the lecture';
      b.setAttribute('aria-controls', LESSONS_ID);
      b.setAttribute('aria-expanded', 'false');
      b.addEventListener('click', () => this.toggle());
      return b;
    };
    this.liveButton = button();
    this.replayButton = button();
    this.host = doc.createElement('section');
    this.host.id = LESSONS_ID;
    this.host.hidden = true;
    options.container.insertBefore(this.host, options.before ?? options.container.firstChild);
    options.toolbar.addTools(this.liveButton, this.replayButton);
    this.offs.push(
      options.link.onLessonLinkChange((id) => {
        if (id !== null) void this.open(id);
        else if (this.panel?.session.lesson) this.panel.showList();
      }),
    );
    this.hook = Object.freeze({
      list: async () => (await this.load())?.entries() ?? [],
      open: (id: string) => this.open(id),
      play: async () => {
        const p = await this.load();
        return p ? p.play(true) : 'The lessons could not be loaded.';
      },
      state: () => this.panel?.state() ?? CLOSED,
      close: () => this.close(),
    });
    if (options.link.lesson !== null) void this.open(options.link.lesson);
  }

  /** Whether the panel is shown. */
  get isOpen(): boolean {
    return !this.host.hidden;
  }

  /** The panel, once loaded (for tests). */
  get panelOrNull(): LessonsPanel | null {
    return this.panel;
  }

  /**
   * Shows the panel (loading it the first time): on lesson `id` if given (an unknown one shows
   * the list and says so), else as it was. Resolves to whether that lesson opened.
   */
  async open(id: string | null = null): Promise<boolean> {
    const p = await this.load();
    if (!p) return false;
    this.show(true);
    const opened = id === null ? true : id === p.session.lesson?.id || p.openLesson(id);
    const win = this.host.ownerDocument.defaultView;
    // On a wide screen the host is at the top of the side panel: bring it into sight.
    if (win?.matchMedia?.('(min-width: 900px)').matches) this.host.scrollIntoView?.();
    p.focus();
    return opened;
  }

  /** Hides the panel; the open lesson and its task stay (the buttons open it again). */
  close(): void {
    if (this.host.hidden) return;
    const hadFocus = this.host.contains(this.host.ownerDocument.activeElement);
    this.show(false);
    if (hadFocus) this.focusButton();
  }

  toggle(): void {
    if (this.isOpen) this.close();
    else void this.open();
  }

  /** Detaches from the link and removes the buttons and the panel. */
  dispose(): void {
    for (const off of this.offs) off();
    this.offs.length = 0;
    this.panel?.dispose();
    this.liveButton.remove();
    this.replayButton.remove();
    this.host.remove();
  }

  private focusButton(): void {
    const b = this.liveButton.offsetParent !== null ? this.liveButton : this.replayButton;
    b.focus();
  }

  private show(shown: boolean): void {
    this.host.hidden = !shown;
    for (const b of [this.liveButton, this.replayButton])
      b.setAttribute('aria-expanded', String(shown));
  }

  private load(): Promise<LessonsPanel | null> {
    if (this.panel) return Promise.resolve(this.panel);
    this.loading ??= (this.options.loadPanel ?? (() => import('./lessons-panel')))().then(
      (m) => {
        const o = this.options;
        this.panel = new m.LessonsPanel(this.host, {
          driving: o.driving,
          store: o.store,
          shadows: o.shadows,
          charts: o.charts,
          storage: o.storage,
          setLink: (id) => {
            if (o.link.lesson !== id) o.link.setLesson(id);
          },
          onClose: () => this.close(),
        });
        return this.panel;
      },
      (e: unknown) => {
        this.loading = null;
        console.error('The lessons failed to load:', e);
        return null;
      },
    );
    return this.loading;
  }
}

/** Builds the lessons' switch into the page (see `Lessons`). */
export function mountLessons(options: LessonsOptions): Lessons {
  return new Lessons(options);
}
