/**
 * The equation inspector's panel (docs/page.md#the-equation-inspector), loaded by ./inspector.ts
 * the
 * first time the inspector opens, with KaTeX (./inspector-typeset).
 *
 * It shows one moment (src/inspect: one physics step, every stage's formulas with the step's own
 * numbers) and follows what the user looks at:
 *  - paused live: the last step driven (`recording.stepCount`);
 *  - in a replay: the replay's step;
 *  - while the charts' time cursor is on a sample: the step of the recording that ends nearest
 *    that sample's time, following the cursor as it moves.
 * A change (the cursor, a single step, a seek, a new recording) marks the moment due, and it is
 * computed in the next animation frame, once however many changes came in between: a moment
 * re-simulates up to a keyframe's spacing of steps (1000) and shows its numbers; the formulas
 * in sight are typeset in the frames after, a few milliseconds' worth per frame (./inspector-view).
 * While the car runs the moment stays as it was (the panel says so): the drive's frames are not
 * spent on it. Open, the panel listens to the frames, the loop, new recordings and the cursor;
 * closed, to nothing.
 *
 * A number that has a telemetry chart is a button: pressing it highlights its series in the
 * charts (TelemetryCharts.highlightChannel), pressing it again clears the highlight. (The charts
 * say which channels they plot: the panel's chunk imports nothing of theirs, so the two lazy
 * chunks share none.)
 */
import { MomentFollower } from '../../inspect/moment-follower';
import type { InspectMoment } from '../../inspect/types';
import type { InspectorCharts, InspectorSession } from './inspector-types';
import { Typesetter } from './inspector-typeset';
import { MomentView, plainNumber } from './inspector-view';
import './inspector.css';

/** Time for typesetting per frame, ms: a formula or two (KaTeX takes 1–5 ms for one). */
const TYPESET_BUDGET_MS = 6;

/** The panel in its host element (./inspector.ts makes the host and opens and closes it). */
export class InspectorPanel {
  private readonly follower: MomentFollower;
  private readonly typesetter = new Typesetter();
  private readonly view: MomentView;
  private readonly when: HTMLElement;
  private readonly empty: HTMLElement;
  private readonly offs: (() => void)[] = [];
  private cursorOff: (() => void) | null = null;
  private openValue = false;
  private due = false;
  private cursorT = Number.NaN;
  private shown: InspectMoment | null = null;
  private pressedKey: string | null = null;
  private updates = 0;

  /**
   * @param host The panel's element (on the view; ./inspector.ts's `host`).
   * @param session The driving session (the App).
   * @param charts The telemetry charts once built (null before).
   * @param requestClose Closes the inspector (its Close button).
   */
  constructor(
    private readonly host: HTMLElement,
    private readonly session: InspectorSession,
    private readonly charts: () => InspectorCharts | null,
    requestClose: () => void,
  ) {
    this.follower = new MomentFollower(session);
    const d = host.ownerDocument;
    host.tabIndex = -1;
    host.setAttribute('aria-labelledby', 'inspector-title');
    host.removeAttribute('aria-label');
    const head = d.createElement('div');
    head.className = 'insp-head';
    const h = d.createElement('h2');
    h.id = 'inspector-title';
    h.textContent = 'Equation inspector';
    const close = d.createElement('button');
    close.type = 'button';
    close.className = 'insp-close';
    close.textContent = 'Close';
    close.title = 'Close the inspector (X or Esc)';
    close.addEventListener('click', requestClose);
    head.append(h, close);
    this.when = d.createElement('p');
    this.when.className = 'insp-when';
    const hint = d.createElement('p');
    hint.className = 'insp-hint';
    hint.textContent =
      'The step’s own numbers, stage by stage in the order the step runs. Hover the charts to inspect another moment; a number with a chart highlights its series.';
    const body = d.createElement('div');
    body.className = 'insp-body';
    this.empty = d.createElement('p');
    this.empty.className = 'insp-empty';
    this.empty.hidden = true;
    this.view = new MomentView(d, {
      typeset: (tex, display) => this.typesetter.html(tex, display),
      charted: (key) => this.charts()?.plotsChannel(key) ?? false,
      onTerm: (key) => this.pressTerm(key),
      scrollRoot: body,
    });
    body.append(hint, this.empty, this.view.element);
    host.replaceChildren(head, this.when, body);
  }

  /** Whether the panel is open. */
  get isOpen(): boolean {
    return this.openValue;
  }

  /** Shows the panel and the moment now, and follows the session until `close`. */
  open(): void {
    if (this.openValue) return;
    this.openValue = true;
    this.host.hidden = false;
    const s = this.session;
    const due = (): void => {
      this.due = true;
    };
    this.offs.push(
      s.onFrame(() => this.frame()),
      s.onLoop(due),
      s.onRecordingStart(() => {
        this.follower.invalidate();
        this.due = true;
      }),
    );
    this.followCursor();
    this.refresh();
    this.host.focus({ preventScroll: true });
  }

  /** Hides the panel, clears a highlight and stops following. */
  close(): void {
    if (!this.openValue) return;
    this.openValue = false;
    this.host.hidden = true;
    for (const off of this.offs) off();
    this.offs.length = 0;
    this.cursorOff?.();
    this.cursorOff = null;
    this.cursorT = Number.NaN;
    if (this.pressedKey !== null) this.pressTerm(this.pressedKey);
  }

  /** The moment shown, as a plain object (a copy), or null when there is none. */
  snapshot(): InspectMoment | null {
    return this.openValue && this.shown ? structuredClone(this.shown) : null;
  }

  /** The step shown (0 for none), and how often the shown moment changed (probes for tests). */
  get probe(): { step: number; updates: number; computed: number; typeset: number } {
    return {
      step: this.shown ? this.follower.step : 0,
      updates: this.updates,
      computed: this.follower.computedCount,
      typeset: this.typesetter.renderCount,
    };
  }

  /** Closes and detaches the panel's parts. */
  dispose(): void {
    this.close();
    this.view.dispose();
    this.host.replaceChildren();
  }

  /**
   * A frame: the moment when one is due (its numbers at once), else the formulas in sight that
   * still show the last moment's TeX, within the frame's typesetting budget.
   */
  private frame(): void {
    if (!this.cursorOff) this.followCursor();
    if (this.due) {
      this.due = false;
      this.refresh();
    } else if (this.view.pending) {
      this.view.typesetPending(TYPESET_BUDGET_MS, () => performance.now());
    }
  }

  /** Listens to the charts' cursor once they are built. */
  private followCursor(): void {
    const c = this.charts();
    if (!c) return;
    this.cursorT = c.cursorTimeS;
    this.cursorOff = c.onCursorTime((t) => {
      if (t === this.cursorT || (Number.isNaN(t) && Number.isNaN(this.cursorT))) return;
      this.cursorT = t;
      this.due = true;
    });
  }

  /** Shows the moment due now (while paused), and says which it is. */
  private refresh(): void {
    const s = this.session;
    if (!s.paused) {
      const t = this.shown ? ` (shown: t = ${this.shown.timeS.toFixed(3)} s)` : '';
      this.setWhen(`The car is running: pause (P) to inspect the step now${t}.`);
      return;
    }
    const cursor = Number.isFinite(this.cursorT);
    const n = this.follower.stepFor(this.cursorT);
    const m = n > 0 ? this.follower.momentAt(n) : null;
    if (m !== this.shown) {
      this.shown = m;
      this.updates++;
      if (m) {
        this.view.show(m);
        this.markPressed();
      }
      this.view.element.hidden = m === null;
      this.empty.hidden = m !== null;
    }
    if (!m) {
      const why =
        cursor && n === 0 && s.recording.lengthSteps > 0
          ? 'The charts’ cursor is before this recording (the setup changed there): no step to show.'
          : n === 0
            ? 'No step to show yet: drive a little, then pause.'
            : `No keyframe before step ${n}: play the replay up to it first.`;
      this.empty.textContent = why;
      this.setWhen('');
      return;
    }
    const where = cursor
      ? 'at the charts’ cursor'
      : s.replay.mode === 'replay'
        ? 'the replay’s step'
        : 'the last step driven';
    this.setWhen(
      `Step ${n}, t = ${m.timeS.toFixed(3)} s, dt = ${plainNumber(m.dtS * 1000)} ms: ${where}`,
    );
  }

  private setWhen(text: string): void {
    if (this.when.textContent !== text) this.when.textContent = text;
  }

  /** A number's button: highlights its series in the charts, or clears it when pressed again. */
  private pressTerm(key: string): void {
    const c = this.charts();
    const channel = key.replace(/@prev$/, '');
    if (this.pressedKey === channel || !c) {
      c?.highlightChannel(null);
      this.pressedKey = null;
    } else {
      this.pressedKey = c.highlightChannel(channel) !== null ? channel : null;
    }
    this.markPressed();
  }

  /** Every button of the highlighted channel pressed (also `@prev` of it), the others not. */
  private markPressed(): void {
    const k = this.pressedKey;
    for (const b of this.host.querySelectorAll<HTMLButtonElement>('button.insp-term')) {
      const on = k !== null && b.dataset.key!.replace(/@prev$/, '') === k;
      const want = on ? 'true' : 'false';
      if (b.getAttribute('aria-pressed') !== want) b.setAttribute('aria-pressed', want);
    }
  }
}
