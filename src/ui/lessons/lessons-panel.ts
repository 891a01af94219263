/**
 * The lessons panel (docs/lessons.md), loaded with its lessons the first time it opens
 * (./lessons.ts imports it dynamically): the list of lessons with those done, and a lesson's
 * view, which shows what its LessonSession (./lesson-session.ts) says:
 *
 *     the chapter, its text and key formula (KaTeX, the inspector's typesetter, loaded here)
 *     the charts to watch (buttons that highlight a channel's series)
 *     [Play the demonstration]               → the replay plays it, its first channel highlighted
 *     the question: prediction | measurement, the tolerance and why, whether they agree
 *     Now you: the task  [Drive it]          → checked from the live telemetry, then done
 *     Try changing: the parameter  [Add a shadow car]
 *     [Back to my setup]
 *
 * Wide screens have it at the top of the side panel; a phone has it as a sheet over the lower
 * part of the screen, clear of the driving view and its touch buttons (lessons.css).
 */
import { LESSONS } from '../../lessons/catalogue';
import { MODEL_CHAPTERS } from 'car-physics-engine/schema';
import type { Lesson, Quantity } from '../../lessons/types';
import {
  CHART_IDS,
  CHART_TITLES,
  type ChartId,
  TIME_CHART_IDS,
  TIME_SERIES,
} from '../../telemetry/chart-series';
import { el, setText } from '../dom-el';
import { LessonProgress, type ProgressStorage } from './lesson-progress';
import {
  type LessonDriving,
  LessonSession,
  type LessonShadows,
  type LessonState,
} from './lesson-session';
import type { SetupStore } from '../../setup/setup-store';
import './lessons.css';

/** What the panel asks of the telemetry charts (TelemetryCharts has it). */
export interface LessonCharts {
  /** Highlights a channel's series (null clears); returns its chart, or null when none plots it. */
  highlightChannel(channel: string | null): string | null;
}

/** Whether a time chart plots channel `name` (CLI name): the charts' own series lists. */
export function charted(name: string): boolean {
  return TIME_CHART_IDS.some((id) => TIME_SERIES[id].some((s) => s.channel === name));
}

/** What the panel is built with. */
export interface LessonsPanelOptions {
  driving: LessonDriving;
  store: SetupStore;
  shadows: LessonShadows | null;
  /** The telemetry charts once they are built (null before). */
  charts: () => LessonCharts | null;
  /** Local storage for the lessons done (null: none). */
  storage: ProgressStorage | null;
  /** The address's lesson entry: told when a lesson opens (its id) and when none is open. */
  setLink: (id: string | null) => void;
  /** The Hide button. */
  onClose: () => void;
}

/** A lesson entry of the list (the hook's `list()`). */
export interface LessonEntry {
  readonly id: string;
  readonly chapter: string;
  readonly title: string;
  readonly done: boolean;
}

/** "Chapter 2" for a chapter of the lecture, "Beyond the lecture" for the differentials and aids. */
export function chapterLabel(chapter: string): string {
  const i = MODEL_CHAPTERS.findIndex((c) => c.id === chapter);
  return i >= 0 ? `Chapter ${i + 1}` : 'Beyond the lecture';
}

/** "Chapter 2 · Weight transfer"; "Beyond the lecture · the drivetrain". */
function chapterLine(chapter: string): string {
  const ch = MODEL_CHAPTERS.find((c) => c.id === chapter);
  return `${chapterLabel(chapter)} · ${ch ? ch.title : `the ${chapter}`}`;
}

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/**
 * A number for the panel: five significant digits (one decimal from 1000), four below 1, a
 * power of ten below 0.0001 ("1.3×10⁻¹²"), '—' for none.
 */
export function formatNumber(v: number): string {
  if (!Number.isFinite(v)) return '—';
  const a = Math.abs(v);
  if (a === 0) return '0';
  if (a >= 1000) return v.toFixed(1);
  if (a < 1e-4) {
    const [m, e] = v.toExponential(1).split('e') as [string, string];
    const exp = String(Number(e)).replace('-', '⁻');
    return `${m}×10${exp.replace(/\d/g, (d) => SUPERSCRIPT[Number(d)]!)}`;
  }
  return String(Number(v.toPrecision(a >= 1 ? 5 : 4)));
}

const withUnit = (q: Quantity): string =>
  q.unit ? `${formatNumber(q.value)} ${q.unit}` : formatNumber(q.value);

type Typesetter = import('../inspector/inspector-typeset').Typesetter;

/** The panel in its host (the #lessons section). */
export class LessonsPanel {
  readonly session: LessonSession;
  private readonly doc: Document;
  private readonly title: HTMLHeadingElement;
  private readonly back: HTMLButtonElement;
  private readonly listView: HTMLElement;
  private readonly listNote: HTMLElement;
  private readonly listItems: HTMLUListElement;
  private readonly lessonView: HTMLElement;
  private readonly status: HTMLElement;
  private view: LessonView | null = null;
  private typesetter: Typesetter | null = null;
  private typesetting: Promise<void> | null = null;
  private readonly offs: (() => void)[] = [];

  constructor(
    private readonly host: HTMLElement,
    private readonly options: LessonsPanelOptions,
  ) {
    this.doc = host.ownerDocument;
    const d = this.doc;
    this.session = new LessonSession(
      options.driving,
      options.store,
      options.shadows,
      // A stored id that is no lesson of the catalogue is dropped.
      new LessonProgress(
        options.storage,
        LESSONS.map((l) => l.id),
      ),
    );
    host.classList.add('lsn');
    const head = el(d, 'div', { className: 'lsn-head' });
    this.title = el(d, 'h2', { id: 'lessons-title', textContent: 'Lessons', tabIndex: -1 });
    this.back = el(d, 'button', {
      type: 'button',
      className: 'lsn-small',
      textContent: 'All lessons',
    });
    this.back.addEventListener('click', () => this.showList());
    const close = el(d, 'button', {
      type: 'button',
      className: 'lsn-small',
      // Not "Close": the help's Close button keeps its name to itself.
      textContent: 'Hide',
      label: 'Hide the lessons',
    });
    close.addEventListener('click', () => options.onClose());
    head.append(this.title, this.back, close);
    host.setAttribute('aria-labelledby', this.title.id);

    this.listView = el(d, 'div', { className: 'lsn-list' });
    this.listNote = el(d, 'p', { className: 'lsn-note' });
    this.listItems = el(d, 'ul', { className: 'lsn-items' });
    this.listView.append(
      el(d, 'p', {
        className: 'lsn-intro',
        textContent:
          'One short lesson per chapter of the lecture: what it adds, a demonstration in the replay, its formula’s prediction beside the measurement, then a task to drive.',
      }),
      this.listItems,
      this.listNote,
    );
    this.lessonView = el(d, 'div', { className: 'lsn-lesson' });
    this.status = el(d, 'p', { className: 'lsn-status' });
    this.status.setAttribute('role', 'status');
    const body = el(d, 'div', { className: 'lsn-body' });
    body.append(this.listView, this.lessonView, this.status);
    host.replaceChildren(head, body);
    this.offs.push(
      this.session.onChange(() => this.render()),
      options.store.subscribe(() => this.render()),
    );
    this.showList();
  }

  /** Shows the list (a lesson open is closed; `message` says why, e.g. an unknown link). */
  showList(message = ''): void {
    this.session.close();
    this.view = null;
    this.options.setLink(null);
    this.options.charts()?.highlightChannel(null);
    this.render();
    setText(this.status, message);
  }

  /** Opens lesson `id`; an unknown id shows the list and says so. Returns whether it opened. */
  openLesson(id: string): boolean {
    if (!this.session.open(id)) {
      const shown = id.length > 40 ? `${id.slice(0, 37)}...` : id;
      this.showList(`There is no lesson “${shown}”: choose one from the list.`);
      return false;
    }
    const lesson = this.session.lesson!;
    this.view = new LessonView(this.doc, lesson, {
      play: () => this.play(false),
      drive: () => this.drive(),
      tryChanging: () => this.session.tryChanging(),
      restore: () => this.session.restoreSetup(),
      highlight: (ch) => this.highlight(ch),
    });
    this.lessonView.replaceChildren(this.view.root);
    this.options.setLink(id);
    this.render();
    void this.typeset();
    return true;
  }

  /** Plays the open lesson's demonstration (`fast`: straight to its end); why not, or null. */
  play(fast: boolean): string | null {
    const why = this.session.play(fast);
    if (why === null) {
      const first = this.session.lesson?.watch.channels.find(charted);
      if (first && this.view?.highlighted !== first) this.highlight(first);
    }
    return why;
  }

  /** Focuses the panel's heading (after it opens). */
  focus(): void {
    this.title.focus();
  }

  /** The hook's view, with whether the panel is shown. */
  state(): LessonState & { readonly open: boolean } {
    const s = this.session.snapshot();
    const open = !this.host.hidden;
    return { ...s, step: !open && s.id === null ? 'closed' : s.step, open };
  }

  /** Every lesson with whether it is done. */
  entries(): LessonEntry[] {
    return this.session.lessons.map((l) => ({
      id: l.id,
      chapter: l.chapter,
      title: l.title,
      done: this.session.progress.isDone(l.id),
    }));
  }

  /** Detaches from the session, the store and the App. */
  dispose(): void {
    for (const off of this.offs) off();
    this.offs.length = 0;
    this.session.dispose();
    this.host.replaceChildren();
  }

  private drive(): void {
    this.session.driveTask();
    // The keys drive the car from the view.
    this.doc.getElementById('view-canvas')?.focus({ preventScroll: true });
  }

  /**
   * Highlights `channel` in the charts (null clears). On a phone the charts are below the view,
   * and the highlight would scroll the page to them, away from the car: the page stays where
   * it was.
   */
  private highlight(channel: string | null): void {
    const charts = this.options.charts();
    if (!charts) return;
    const win = this.doc.defaultView;
    const narrow = win?.matchMedia?.('(max-width: 899px)').matches ?? false;
    const y = win?.scrollY ?? 0;
    const was = this.view?.highlighted ?? null;
    const next = channel === was ? null : channel;
    const chart = charts.highlightChannel(next);
    if (narrow && win) win.scrollTo({ top: y, behavior: 'instant' });
    this.view?.setHighlighted(chart === null ? null : next);
  }

  /** KaTeX (the inspector's typesetter) for the formulas, loaded with the first lesson shown. */
  private typeset(): Promise<void> {
    if (this.typesetter) {
      this.view?.typeset(this.typesetter);
      return Promise.resolve();
    }
    this.typesetting ??= import('../inspector/inspector-typeset').then(
      (m) => {
        this.typesetter = new m.Typesetter({ capacity: 64 });
        this.view?.typeset(this.typesetter);
      },
      (e: unknown) => {
        // The TeX stays shown as text.
        this.typesetting = null;
        console.error('The formulas could not be typeset:', e);
      },
    );
    return this.typesetting;
  }

  private render(): void {
    const s = this.session;
    const lesson = s.lesson;
    this.listView.hidden = lesson !== null;
    this.lessonView.hidden = lesson === null;
    this.back.hidden = lesson === null;
    setText(this.status, s.message);
    if (lesson === null) this.renderList();
    else {
      this.view?.render(s);
      if (this.typesetter) this.view?.typeset(this.typesetter);
    }
  }

  private renderList(): void {
    const d = this.doc;
    const s = this.session;
    const items = s.lessons.map((l) => {
      const done = s.progress.isDone(l.id);
      const li = el(d, 'li', { className: done ? 'lsn-item lsn-done' : 'lsn-item' });
      const b = el(d, 'button', { type: 'button', className: 'lsn-open' });
      b.dataset.lesson = l.id;
      b.append(
        el(d, 'span', { className: 'lsn-chapter', textContent: chapterLabel(l.chapter) }),
        el(d, 'span', { className: 'lsn-title', textContent: l.title }),
        el(d, 'span', { className: 'lsn-mark', textContent: done ? '✓ done' : '' }),
      );
      b.addEventListener('click', () => this.openLesson(l.id));
      li.append(b);
      return li;
    });
    this.listItems.replaceChildren(...items);
    const n = s.progress.ids.length;
    const note = s.progress.storageOk
      ? `${n} of ${s.lessons.length} done.`
      : `${n} of ${s.lessons.length} done. Local storage is unavailable (blocked or full): what you do is remembered only until the page closes.`;
    setText(this.listNote, note);
    if (s.canRestore) {
      const b = el(d, 'button', {
        type: 'button',
        className: 'lsn-small',
        textContent: 'Back to my setup',
      });
      b.addEventListener('click', () => s.restoreSetup());
      this.listNote.append(' ', b);
    }
  }
}

/** What the lesson's buttons do. */
interface LessonActions {
  play(): void;
  drive(): void;
  tryChanging(): void;
  restore(): void;
  highlight(channel: string): void;
}

/** One lesson's view: its fixed parts built once, the rest shown by `render`. */
class LessonView {
  readonly root: HTMLElement;
  private highlightedValue: string | null = null;
  private readonly formula: HTMLElement;
  private readonly playButton: HTMLButtonElement;
  private readonly playNote: HTMLElement;
  private readonly doneBadge: HTMLElement;
  private readonly watchButtons: HTMLButtonElement[] = [];
  private readonly question: HTMLElement;
  private readonly predictionValue: HTMLElement;
  private readonly predictionHow: HTMLElement;
  private readonly predictionTex: HTMLElement;
  private readonly measuredValue: HTMLElement;
  private readonly tolerance: HTMLElement;
  private readonly verdict: HTMLElement;
  private readonly stale: HTMLElement;
  private readonly task: HTMLElement;
  private readonly taskState: HTMLElement;
  private readonly restore: HTMLButtonElement;
  /** Each formula's node, its TeX and whether it is a display formula (else inline, wrapping). */
  private readonly texShown = new Map<HTMLElement, { tex: string; display: boolean }>();

  constructor(
    private readonly doc: Document,
    private readonly lesson: Lesson,
    actions: LessonActions,
  ) {
    const d = doc;
    const section = (title: string, cls: string): HTMLElement => {
      const s = el(d, 'section', { className: `lsn-section ${cls}` });
      s.append(el(d, 'h4', { textContent: title }));
      return s;
    };
    const button = (text: string, onClick: () => void, cls = 'lsn-action'): HTMLButtonElement => {
      const b = el(d, 'button', { type: 'button', className: cls, textContent: text });
      b.addEventListener('click', onClick);
      return b;
    };
    this.root = el(d, 'div', { className: 'lsn-view' });
    this.root.dataset.lesson = lesson.id;
    const head = el(d, 'p', { className: 'lsn-kicker' });
    this.doneBadge = el(d, 'span', { className: 'lsn-badge', textContent: '✓ done' });
    head.append(chapterLine(lesson.chapter), ' ', this.doneBadge);
    const title = el(d, 'h3', { className: 'lsn-lesson-title', textContent: lesson.title });
    const text = lesson.text.map((t) => el(d, 'p', { textContent: t }));
    this.formula = el(d, 'div', { className: 'lsn-tex lsn-formula' });
    this.setTex(this.formula, lesson.formula, true);

    const watch = el(d, 'p', { className: 'lsn-watch' });
    const chart = (CHART_IDS as readonly string[]).includes(lesson.watch.chart)
      ? CHART_TITLES[lesson.watch.chart as ChartId]
      : null;
    watch.append(chart ? `Watch the chart “${chart}”: ` : 'Watch: ');
    for (const ch of lesson.watch.channels) {
      if (!charted(ch)) {
        // A channel no chart plots is named, not a button that would do nothing.
        const c = el(d, 'code', { className: 'lsn-channel', textContent: ch });
        c.title = 'No chart plots this channel: the inspector and the CSV export have it';
        watch.append(c, ' ');
        continue;
      }
      const b = button(ch, () => actions.highlight(ch), 'lsn-channel');
      b.title = 'Highlight it in the charts';
      b.dataset.channel = ch;
      b.setAttribute('aria-pressed', 'false');
      this.watchButtons.push(b);
      watch.append(b, ' ');
    }

    this.playButton = button('Play the demonstration', () => actions.play());
    this.playNote = el(d, 'p', { className: 'lsn-hint' });

    this.question = section('The question', 'lsn-question');
    const nums = el(d, 'div', { className: 'lsn-numbers' });
    const num = (label: string): [HTMLElement, HTMLElement] => {
      const box = el(d, 'div', { className: 'lsn-number' });
      const v = el(d, 'p', { className: 'lsn-value' });
      box.append(el(d, 'p', { className: 'lsn-label', textContent: label }), v);
      nums.append(box);
      return [box, v];
    };
    const [predBox, predValue] = num('Prediction');
    this.predictionValue = predValue;
    this.predictionValue.dataset.role = 'prediction';
    predBox.append(el(d, 'p', { className: 'lsn-how', textContent: 'the formula, this setup' }));
    const [measBox, measValue] = num('Measured');
    this.measuredValue = measValue;
    this.measuredValue.dataset.role = 'measured';
    measBox.append(el(d, 'p', { className: 'lsn-how', textContent: 'the demonstration' }));
    this.predictionTex = el(d, 'div', { className: 'lsn-tex lsn-small-tex' });
    this.predictionHow = el(d, 'p', { className: 'lsn-how' });
    this.tolerance = el(d, 'p', { className: 'lsn-tolerance' });
    this.verdict = el(d, 'p', { className: 'lsn-verdict' });
    this.stale = el(d, 'p', {
      className: 'lsn-hint',
      textContent:
        'The setup has changed since the demonstration: play it again for the numbers of this setup.',
    });
    this.question.append(
      el(d, 'p', { className: 'lsn-ask', textContent: lesson.question }),
      nums,
      this.predictionTex,
      this.predictionHow,
      this.tolerance,
      this.verdict,
      this.stale,
    );

    this.task = section('Now you', 'lsn-task');
    this.taskState = el(d, 'p', { className: 'lsn-task-state' });
    this.task.append(
      el(d, 'p', { textContent: lesson.task.text }),
      button('Drive it', () => actions.drive()),
      this.taskState,
    );

    const tryIt = section('Try changing', 'lsn-try');
    tryIt.append(
      el(d, 'p', { textContent: lesson.tryChanging.text }),
      button('Add a shadow car', () => actions.tryChanging()),
    );
    this.restore = button('Back to my setup', () => actions.restore(), 'lsn-small');
    this.root.append(
      head,
      title,
      ...text,
      this.formula,
      watch,
      this.playButton,
      this.playNote,
      this.question,
      this.task,
      tryIt,
      this.restore,
    );
  }

  /** The channel highlighted now (null: none). */
  get highlighted(): string | null {
    return this.highlightedValue;
  }

  setHighlighted(channel: string | null): void {
    this.highlightedValue = channel;
    for (const b of this.watchButtons)
      b.setAttribute('aria-pressed', String(b.dataset.channel === channel));
  }

  render(s: LessonSession): void {
    const step = s.step;
    const r = s.result;
    const done = s.progress.isDone(this.lesson.id);
    this.doneBadge.hidden = !done;
    setText(this.playButton, r ? 'Play it again' : 'Play the demonstration');
    setText(
      this.playNote,
      s.rig
        ? 'This demonstration holds the speed on the test rig, which the replay cannot play: the numbers come from the same drive run in the background, as npm run sim -- --lesson runs it.'
        : step === 'demo'
          ? 'Playing in the replay: pause, scrub and inspect it in the bar above the view.'
          : '',
    );
    this.question.hidden = r === null || step === 'intro' || step === 'demo';
    if (r) {
      setText(this.predictionValue, withUnit(r.prediction));
      this.predictionValue.dataset.value = String(r.prediction.value);
      this.predictionValue.dataset.unit = r.prediction.unit;
      setText(this.predictionHow, r.prediction.text);
      this.setTex(this.predictionTex, r.prediction.tex, false);
      setText(this.measuredValue, withUnit(r.measured));
      this.measuredValue.dataset.value = String(r.measured.value);
      this.measuredValue.dataset.unit = r.measured.unit;
      const diff = Math.abs(r.measured.value - r.prediction.value);
      const unit = r.prediction.unit ? ` ${r.prediction.unit}` : '';
      setText(
        this.tolerance,
        `Tolerance ±${formatNumber(r.tolerance.value)}${unit}: ${r.tolerance.why}`,
      );
      setText(
        this.verdict,
        r.passed
          ? `They agree: ${formatNumber(diff)}${unit} apart, within the tolerance.`
          : `They differ by ${formatNumber(diff)}${unit}, more than the tolerance.`,
      );
      this.verdict.dataset.passed = String(r.passed);
      this.stale.hidden = s.resultCurrent;
    }
    this.task.hidden = step === 'intro' || step === 'demo';
    setText(
      this.taskState,
      done && step === 'done'
        ? 'Done ✓'
        : step === 'task'
          ? 'Driving: checked from the telemetry as you drive.'
          : done
            ? 'You have done this one before; drive it again if you like.'
            : '',
    );
    this.restore.hidden = !s.canRestore;
  }

  /** Typesets every formula of the view not yet typeset as it stands. */
  typeset(t: Typesetter): void {
    for (const [node, { tex, display }] of this.texShown) {
      if (node.dataset.typeset === tex) continue;
      // KaTeX's own HTML of our own TeX (the catalogue's), not the user's.
      node.innerHTML = t.html(tex, display);
      node.dataset.typeset = tex;
    }
  }

  /**
   * Shows `tex` in `node`: as text until KaTeX is there, then typeset by `typeset`, centred on
   * its line (`display`) or inline, where KaTeX breaks a long formula after = and +.
   */
  private setTex(node: HTMLElement, tex: string, display: boolean): void {
    if (this.texShown.get(node)?.tex === tex) return;
    this.texShown.set(node, { tex, display });
    delete node.dataset.typeset;
    node.replaceChildren(el(this.doc, 'code', { textContent: tex }));
  }
}
