/**
 * One moment of the equation inspector as DOM (docs/page.md#the-equation-inspector): the step's
 * stages in the order the step runs them, consecutive stages of one lecture chapter under its
 * heading ("2 · Weight transfer"); a stage whose chapter is switched off says so and what the
 * step does instead; each formula typeset (display mode) in a box that scrolls sideways when it
 * is wider than the panel, its note in small text, and its numbers as a list, the result first:
 * "W_FL = 1479 N — load FL". A number that has a telemetry chart is a button (the panel then
 * highlights its series).
 *
 * The next moment usually has the same stages and formulas with other numbers: a stage's DOM is
 * then kept and only its texts change (a number that is another quantity, the torque curve's
 * next point, gets a new row); a stage with other formulas (an aid that starts to act) is built
 * anew, the others kept.
 * Formulas are typeset only when their box is within (or near) the scrolled view of the panel,
 * and not in `show` (which changes the numbers, a millisecond or two) but by `typesetPending`
 * within a time budget, which the panel calls in the frames after: a formula costs KaTeX a few
 * milliseconds in the browser, a dozen in sight would make one long frame per moment while the
 * view follows the charts' cursor. (Without an IntersectionObserver, `show` typesets them all.)
 */
import type { InspectFormula, InspectMoment, InspectStage, InspectTerm } from '../../inspect/types';
import { MODEL_CHAPTERS } from 'car-physics-engine/schema';

/** What the view needs from the panel. */
export interface MomentViewOptions {
  /** TeX to HTML (display: a formula on its own line; otherwise inline, a symbol). */
  typeset(tex: string, display: boolean): string;
  /** Whether a term's key has a telemetry series (its term becomes a button). */
  charted(key: string): boolean;
  /** A term's button was pressed. */
  onTerm(key: string, button: HTMLButtonElement): void;
  /** The element that scrolls the view (formulas out of its sight wait); null: typeset all. */
  scrollRoot: HTMLElement | null;
}

/** Formulas typeset at once when the view is built, before the observer reports what is in sight. */
const FIRST_TYPESET = 8;

/** Titles of the chapters beyond the lecture's (MODEL_CHAPTERS has the lecture's). */
const OTHER_CHAPTERS: Readonly<Record<string, string>> = {
  drivetrain: 'Drivetrain: differentials and clutch',
  aids: 'Driver’s aids',
};

/** The heading of a chapter: its number and title, as the panel's chapter chooser names it. */
export function chapterHeading(stage: Pick<InspectStage, 'chapter' | 'chapterNumber'>): string {
  const title =
    MODEL_CHAPTERS.find((c) => c.id === stage.chapter)?.title ??
    OTHER_CHAPTERS[stage.chapter] ??
    stage.chapter;
  return `${stage.chapterNumber} · ${title}`;
}

const SUPERSCRIPT: Readonly<Record<string, string>> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};

/**
 * A number as the formulas write it (expr.ts texNumber: about four significant digits, fixed
 * between 0.001 and 10⁶), in plain text: 1479, 0.2959, 1.25×10⁻⁵.
 */
export function plainNumber(v: number): string {
  if (v === 0) return '0';
  if (!Number.isFinite(v)) return String(v);
  const a = Math.abs(v);
  if (a >= 1e-3 && a < 1e6) {
    const digits =
      a >= 1000 ? 0 : a >= 100 ? 1 : a >= 10 ? 2 : a >= 1 ? 3 : 4 + Math.floor(-Math.log10(a));
    let s = v.toFixed(Math.min(digits, 8));
    if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
    return s === '-0' ? '0' : s.replace('-', '−');
  }
  const [m, e] = v.toExponential(3).split('e');
  const mant = m!.replace(/\.?0+$/, '').replace('-', '−');
  const exp = String(Number(e))
    .split('')
    .map((c) => SUPERSCRIPT[c] ?? c)
    .join('');
  return `${mant}×10${exp}`;
}

/** A number with its unit: '1479 N', '0.2959' (a pure number), '12.5 m/s²'. */
export function withUnit(v: number, unit: string): string {
  return unit === '' ? plainNumber(v) : `${plainNumber(v)} ${unit}`;
}

/** One number's row: its value changes from moment to moment, its quantity seldom. */
interface TermRow {
  readonly li: HTMLElement;
  readonly value: HTMLElement;
  /** The quantity it shows (another one: the row is built anew). */
  readonly key: string;
  readonly tex: string;
  readonly label: string;
}

/** One formula's box and rows. */
interface FormulaRow {
  readonly tex: HTMLElement;
  readonly note: HTMLElement | null;
  readonly rows: TermRow[];
  /** The TeX it should show, and the one it shows. */
  want: string;
  shown: string;
}

/** One stage's element, its shape (./shapeOf) and its rows. */
interface StageRow {
  readonly el: HTMLElement;
  readonly shape: string;
  readonly note: HTMLElement | null;
  readonly formulas: FormulaRow[];
}

/** A moment, built into `element`. */
export class MomentView {
  readonly element: HTMLElement;
  private readonly doc: Document;
  /** The stages' ids and chapters in order: another list builds the view anew. */
  private listShape = '';
  private stages: StageRow[] = [];
  private readonly byBox = new Map<Element, FormulaRow>();
  /** Boxes within the scroll root's sight (plus a margin). */
  private readonly inSight = new Set<Element>();
  private readonly observer: IntersectionObserver | null;

  constructor(
    doc: Document,
    private readonly options: MomentViewOptions,
  ) {
    this.doc = doc;
    this.element = doc.createElement('div');
    this.element.className = 'insp-stages';
    const IO = doc.defaultView?.IntersectionObserver;
    this.observer =
      IO && options.scrollRoot
        ? new IO((entries) => this.onSight(entries), {
            root: options.scrollRoot,
            rootMargin: '300px 0px',
          })
        : null;
  }

  /**
   * Shows moment `m`: a stage of the shape shown keeps its DOM and changes its numbers; one of
   * another shape is built anew (all of them when the list of stages differs).
   */
  show(m: InspectMoment): void {
    const list = m.stages.map((st) => `${st.id}:${st.chapterNumber}:${st.chapter}`).join('|');
    if (list !== this.listShape) {
      this.build(m, list);
      return;
    }
    m.stages.forEach((st, i) => {
      const row = this.stages[i]!;
      const shape = shapeOf(st);
      if (shape === row.shape) this.update(st, row);
      else this.rebuildStage(st, i, shape);
    });
  }

  /** Stops watching the boxes. */
  dispose(): void {
    this.observer?.disconnect();
    this.byBox.clear();
    this.inSight.clear();
  }

  private build(m: InspectMoment, list: string): void {
    this.observer?.disconnect();
    this.byBox.clear();
    this.inSight.clear();
    this.listShape = list;
    this.stages = [];
    const d = this.doc;
    const parts: HTMLElement[] = [];
    let chapter: HTMLElement | null = null;
    let chapterKey = '';
    for (const st of m.stages) {
      const key = `${st.chapterNumber}:${st.chapter}`;
      if (!chapter || key !== chapterKey) {
        chapterKey = key;
        chapter = d.createElement('section');
        chapter.className = 'insp-chapter';
        const h = d.createElement('h3');
        h.textContent = chapterHeading(st);
        chapter.append(h);
        parts.push(chapter);
      }
      const row = this.buildStage(st, shapeOf(st));
      this.stages.push(row);
      chapter.append(row.el);
    }
    this.element.replaceChildren(...parts);
    // The first formulas at once (the observer reports the boxes in sight a frame later).
    let first = FIRST_TYPESET;
    for (const f of this.byBox.values()) {
      if (first-- <= 0 && this.observer) break;
      this.typeset(f);
    }
    if (this.observer) for (const box of this.byBox.keys()) this.observer.observe(box);
  }

  /** Builds stage `i` anew in place of the one shown (its formulas typeset if that was in sight). */
  private rebuildStage(st: InspectStage, i: number, shape: string): void {
    const old = this.stages[i]!;
    let seen = !this.observer;
    for (const f of old.formulas) {
      seen ||= this.inSight.has(f.tex);
      this.observer?.unobserve(f.tex);
      this.inSight.delete(f.tex);
      this.byBox.delete(f.tex);
    }
    const row = this.buildStage(st, shape);
    old.el.replaceWith(row.el);
    this.stages[i] = row;
    for (const f of row.formulas) {
      // In sight before: in sight now, until the observer says otherwise (typesetPending).
      if (seen) this.inSight.add(f.tex);
      if (!this.observer) this.typeset(f);
      this.observer?.observe(f.tex);
    }
  }

  private buildStage(st: InspectStage, shape: string): StageRow {
    const d = this.doc;
    const el = d.createElement('article');
    el.className = st.active ? 'insp-stage' : 'insp-stage insp-off';
    el.dataset.stage = st.id;
    const h = d.createElement('h4');
    h.textContent = st.title;
    if (!st.active) {
      const badge = d.createElement('span');
      badge.className = 'insp-badge';
      badge.textContent = 'switched off';
      h.append(' ', badge);
    }
    el.append(h);
    let note: HTMLElement | null = null;
    if (st.note !== undefined) {
      note = d.createElement('p');
      note.className = 'insp-stage-note';
      note.textContent = st.note;
      el.append(note);
    }
    const formulas = st.formulas.map((f) => this.buildFormula(f, el));
    return { el, shape, note, formulas };
  }

  private buildFormula(f: InspectFormula, parent: HTMLElement): FormulaRow {
    const d = this.doc;
    const box = d.createElement('div');
    box.className = 'insp-formula';
    const tex = d.createElement('div');
    tex.className = 'insp-tex';
    // Keyboard users scroll a wide formula with the arrow keys once it has the focus.
    tex.tabIndex = 0;
    tex.setAttribute('role', 'group');
    tex.setAttribute('aria-label', `Formula for ${f.result.label}`);
    box.append(tex);
    let note: HTMLElement | null = null;
    if (f.note !== undefined) {
      note = d.createElement('p');
      note.className = 'insp-note';
      note.textContent = f.note;
      box.append(note);
    }
    const list = d.createElement('ul');
    list.className = 'insp-terms';
    list.setAttribute('aria-label', `Numbers of ${f.result.label}`);
    const rows = [f.result, ...f.terms].map((t, i) => {
      const r = this.buildTerm(t, i === 0);
      list.append(r.li);
      return r;
    });
    box.append(list);
    parent.append(box);
    const row: FormulaRow = { tex, note, rows, want: f.tex, shown: '' };
    this.byBox.set(tex, row);
    return row;
  }

  private buildTerm(t: InspectTerm, isResult: boolean): TermRow {
    const d = this.doc;
    const li = d.createElement('li');
    if (isResult) li.className = 'insp-result';
    const charted = this.options.charted(t.key);
    const body: HTMLElement = charted ? d.createElement('button') : d.createElement('span');
    body.className = 'insp-term';
    if (body instanceof HTMLButtonElement) {
      body.type = 'button';
      body.dataset.key = t.key;
      body.setAttribute('aria-pressed', 'false');
      body.title = `Highlight ${t.key.replace(/@prev$/, '')} in the charts`;
      body.addEventListener('click', () => this.options.onTerm(t.key, body as HTMLButtonElement));
    } else {
      body.title = t.key;
    }
    const sym = d.createElement('span');
    sym.className = 'insp-sym';
    sym.innerHTML = this.options.typeset(t.tex, false);
    const value = d.createElement('span');
    value.className = 'insp-val';
    value.textContent = withUnit(t.value, t.unit);
    const label = d.createElement('span');
    label.className = 'insp-label';
    label.textContent = t.key.endsWith('@prev') ? `${t.label} (the step before)` : t.label;
    body.append(sym, ' = ', value, ' — ', label);
    li.append(body);
    return { li, value, key: t.key, tex: t.tex, label: t.label };
  }

  /** A stage of the shape shown: its texts and numbers. */
  private update(st: InspectStage, row: StageRow): void {
    if (row.note && st.note !== undefined && row.note.textContent !== st.note) {
      row.note.textContent = st.note;
    }
    st.formulas.forEach((f, j) => {
      const fr = row.formulas[j]!;
      fr.want = f.tex;
      const name = `Formula for ${f.result.label}`;
      if (fr.tex.getAttribute('aria-label') !== name) fr.tex.setAttribute('aria-label', name);
      if (fr.note && f.note !== undefined && fr.note.textContent !== f.note) {
        fr.note.textContent = f.note;
      }
      [f.result, ...f.terms].forEach((t, k) => {
        const r = fr.rows[k]!;
        if (r.key !== t.key || r.tex !== t.tex || r.label !== t.label) {
          // Another quantity in this place (the torque curve's next segment): a new row.
          const fresh = this.buildTerm(t, k === 0);
          r.li.replaceWith(fresh.li);
          fr.rows[k] = fresh;
          return;
        }
        const text = withUnit(t.value, t.unit);
        if (r.value.textContent !== text) r.value.textContent = text;
      });
      if (!this.observer) this.typeset(fr);
    });
  }

  /** Whether a formula in sight shows another moment's TeX (`typesetPending` has work). */
  get pending(): boolean {
    for (const box of this.inSight) {
      const f = this.byBox.get(box);
      if (f && f.shown !== f.want) return true;
    }
    return false;
  }

  /**
   * Typesets the formulas in sight that show another moment's TeX, in document order, until
   * `budgetMs` of `now()` is spent (at least one). Returns whether some are left.
   */
  typesetPending(budgetMs: number, now: () => number): boolean {
    const t0 = now();
    for (const st of this.stages) {
      for (const f of st.formulas) {
        if (f.shown === f.want || !this.inSight.has(f.tex)) continue;
        if (now() - t0 >= budgetMs) return true;
        this.typeset(f);
      }
    }
    return false;
  }

  private typeset(f: FormulaRow): void {
    if (f.shown === f.want) return;
    f.tex.innerHTML = this.options.typeset(f.want, true);
    f.shown = f.want;
  }

  private onSight(entries: IntersectionObserverEntry[]): void {
    for (const e of entries) {
      if (e.isIntersecting) this.inSight.add(e.target);
      else this.inSight.delete(e.target);
    }
  }
}

/**
 * What must match for a stage to keep the DOM shown: its switch, its note's presence, and how
 * many formulas it has, each with or without a note and how many numbers (a number that is
 * another quantity gets a new row; the TeX is typeset anew anyway).
 */
function shapeOf(st: InspectStage): string {
  let out = `${st.active ? 1 : 0}${st.note === undefined ? 0 : 1}`;
  for (const f of st.formulas) out += `|${f.note === undefined ? 0 : 1}${f.terms.length}`;
  return out;
}
