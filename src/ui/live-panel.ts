/**
 * The parameter panel on the running sandbox: built on the page's setup store (which the car,
 * the telemetry and the address follow too), with the start's notes (what a link or the
 * stored setup had that was left out), and the engine rpm marked on the torque curve a few
 * times a second.
 *
 *     panel edit ─► store.apply(patch, 'panel') ─► App, telemetry, panel, persistence
 *     App.onFrame ─► panel.setLiveRpm(rpm)        (at `rpmHz`, rounded to 10 rpm)
 */
import type { Panel, PanelOptions, mountPanel } from './panel/panel';
import type { SetupStore } from '../setup/setup-store';

/** What the panel glue reads from the sandbox (the App has all of it). */
export interface PanelTarget {
  /** The car (its engine rpm is marked on the torque curve). */
  readonly state: { readonly engineRpm: number };
  /** Subscribes to every drawn frame (its clock time, ms); returns the unsubscribe function. */
  onFrame(fn: (info: { readonly nowMs: number }) => void): () => void;
}

/** Options of the live panel. */
export interface LivePanelOptions {
  /** Rate of the live rpm mark on the torque curve, Hz. Default 15. Range [1, 60]. */
  rpmHz?: number;
  /** Lines to show when the panel is built (parts of the start setup left out). */
  notes?: readonly string[];
  /** Panel options other than the store and the notes (title, width, saveFile). */
  panel?: Omit<PanelOptions, 'store' | 'notes'>;
}

/** The panel of the running sandbox and its connections. */
export class LivePanel {
  private panelValue: Panel | null = null;
  private readonly offs: (() => void)[] = [];
  private readonly rpmIntervalMs: number;
  private lastRpmMs = -Infinity;

  constructor(
    private readonly target: PanelTarget,
    private readonly store: SetupStore,
    private readonly options: LivePanelOptions = {},
  ) {
    this.rpmIntervalMs = 1000 / Math.min(60, Math.max(1, options.rpmHz ?? 15));
  }

  /** The panel, or null before `mount`. */
  get panel(): Panel | null {
    return this.panelValue;
  }

  /**
   * Builds the panel into `container` with `build` (`mountPanel` of ./panel, handed in so
   * that the page can load lil-gui after its first frame); once, later calls return the same
   * panel.
   */
  mount(container: HTMLElement, build: typeof mountPanel): Panel {
    if (this.panelValue) return this.panelValue;
    const panel = build(container, {
      ...this.options.panel,
      store: this.store,
      notes: this.options.notes ?? [],
    });
    this.panelValue = panel;
    this.offs.push(this.target.onFrame(this.onFrame));
    return panel;
  }

  /** Disconnects and removes the panel. */
  dispose(): void {
    for (const off of this.offs) off();
    this.offs.length = 0;
    this.panelValue?.destroy();
    this.panelValue = null;
  }

  private readonly onFrame = (info: { readonly nowMs: number }): void => {
    if (info.nowMs - this.lastRpmMs < this.rpmIntervalMs) return;
    this.lastRpmMs = info.nowMs;
    const panel = this.panelValue;
    if (!panel) return;
    // The torque curve drives the car only in the engine model; else there is nothing to mark.
    if (this.store.params.model.drive !== 'engine') panel.setLiveRpm(null);
    else panel.setLiveRpm(Math.round(this.target.state.engineRpm / 10) * 10);
  };
}
