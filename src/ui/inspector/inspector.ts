/**
 * The equation inspector's switch (docs/page.md#the-equation-inspector): the Inspect button in the
 * replay bar (live only while paused, always in a replay), the X key (and Esc to close), and the
 * panel's empty host on the view. Opening pauses the car and loads the panel (./inspector-panel:
 * KaTeX, its fonts and stylesheet, the inspector's formulas) the first time; until then the page
 * holds none of it. Closed, it does nothing per frame or per step: its only listeners are the
 * App's loop events (pause, resume, a single step: to show or hide the live button) and the
 * one-shot actions.
 */
import type { InspectMoment } from '../../inspect/types';
import type { InspectorPanel } from './inspector-panel';
import type { InspectorCharts, InspectorSession } from './inspector-types';

export type { InspectorCharts, InspectorSession } from './inspector-types';

/** Where the inspector puts its buttons (the replay bar). */
export interface InspectorToolbar {
  addTools(live: HTMLElement, replay: HTMLElement): void;
}

/** How the inspector is built into the page. */
export interface InspectorOptions {
  /** The driving view: the panel's host is added to it. */
  view: HTMLElement;
  /** The replay bar, for the Inspect buttons. */
  toolbar: InspectorToolbar;
  session: InspectorSession;
  /** The telemetry charts once they are built (null before). */
  charts: () => InspectorCharts | null;
  /** Loads the panel module (default: the dynamic import of ./inspector-panel). */
  loadPanel?: () => Promise<typeof import('./inspector-panel')>;
}

/** The id of the panel's host element (the buttons' aria-controls). */
export const INSPECTOR_ID = 'inspector';

/** The inspector's switch and, once opened, its panel. */
export class Inspector {
  /** The Inspect button of the live group (shown while paused). */
  readonly liveButton: HTMLButtonElement;
  /** The Inspect button of the transport (shown in a replay). */
  readonly replayButton: HTMLButtonElement;
  /** The panel's host on the view (empty and hidden until the first open). */
  readonly host: HTMLElement;
  private panel: InspectorPanel | null = null;
  private loading: Promise<void> | null = null;
  private wanted = false;
  private readonly offs: (() => void)[] = [];

  constructor(private readonly options: InspectorOptions) {
    const doc = options.view.ownerDocument;
    const button = (): HTMLButtonElement => {
      const b = doc.createElement('button');
      b.type = 'button';
      b.textContent = 'Inspect';
      b.title = 'Equation inspector: the step’s formulas and numbers (X)';
      b.setAttribute('aria-controls', INSPECTOR_ID);
      b.setAttribute('aria-expanded', 'false');
      b.addEventListener('click', () => this.toggle());
      return b;
    };
    this.liveButton = button();
    this.replayButton = button();
    this.host = doc.createElement('section');
    this.host.id = INSPECTOR_ID;
    this.host.className = 'insp';
    this.host.hidden = true;
    this.host.setAttribute('aria-label', 'Equation inspector');
    options.view.append(this.host);
    options.toolbar.addTools(this.liveButton, this.replayButton);
    const s = options.session;
    this.offs.push(
      s.onLoop(() => this.showButtons()),
      s.onInputAction((a) => {
        if (a === 'inspect') this.toggle();
        else if (a === 'closeHelp') this.close();
      }),
    );
    this.showButtons();
  }

  /** Whether the panel is open (or opening: its module is loading). */
  get isOpen(): boolean {
    return this.wanted;
  }

  /** Opens the panel: pauses the car and shows the moment (loads the panel the first time). */
  open(): Promise<void> {
    this.wanted = true;
    this.options.session.pause();
    this.showButtons();
    if (this.panel) {
      this.panel.open();
      return Promise.resolve();
    }
    this.loading ??= (this.options.loadPanel ?? (() => import('./inspector-panel')))().then(
      (m) => {
        this.panel = new m.InspectorPanel(
          this.host,
          this.options.session,
          this.options.charts,
          () => this.close(),
        );
        if (this.wanted) this.panel.open();
      },
      (e: unknown) => {
        this.loading = null;
        this.wanted = false;
        this.showButtons();
        console.error('The equation inspector failed to load:', e);
      },
    );
    return this.loading;
  }

  /** Closes the panel (the focus goes back to the Inspect button shown). */
  close(): void {
    if (!this.wanted) return;
    const hadFocus = this.host.contains(this.host.ownerDocument.activeElement);
    this.wanted = false;
    this.panel?.close();
    this.showButtons();
    if (hadFocus) {
      const b = this.options.session.replay.mode === 'replay' ? this.replayButton : this.liveButton;
      (b.hidden ? (this.options.view.querySelector('canvas') ?? b) : b).focus();
    }
  }

  toggle(): void {
    if (this.wanted) this.close();
    else void this.open();
  }

  /**
   * The moment shown, as a plain object (a copy), or null when the panel is closed, still
   * loading, or has no step to show (the hook's `inspect()`).
   */
  inspect(): InspectMoment | null {
    return this.wanted && this.panel ? this.panel.snapshot() : null;
  }

  /** The panel, once loaded (for tests). */
  get panelOrNull(): InspectorPanel | null {
    return this.panel;
  }

  /** Detaches from the session and removes the buttons and the panel. */
  dispose(): void {
    for (const off of this.offs) off();
    this.offs.length = 0;
    this.panel?.dispose();
    this.liveButton.remove();
    this.replayButton.remove();
    this.host.remove();
  }

  /** The live button only while paused (or open); each shows whether the panel is open. */
  private showButtons(): void {
    const s = this.options.session;
    this.liveButton.hidden = !(s.paused || this.wanted);
    const expanded = String(this.wanted);
    this.liveButton.setAttribute('aria-expanded', expanded);
    this.replayButton.setAttribute('aria-expanded', expanded);
  }
}

/** Builds the inspector's switch into the page (see `Inspector`). */
export function mountInspector(options: InspectorOptions): Inspector {
  return new Inspector(options);
}
