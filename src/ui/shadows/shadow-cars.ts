/**
 * The page's shadow cars (docs/page.md#recording-a-drive): the fleet (src/sim/shadow-fleet.ts)
 * following the App's steps, seeks and new recordings, its see-through cars on the driving
 * view (a GhostCarsLayer of its own), and the comparison's samples (the compare recorder).
 *
 *     App.onStep           ─► fleet.step(controls, dt, step index) ─► compare.record
 *     App.onSeek(j)        ─► fleet.seek(j, recording)
 *     App.onRecordingStart ─► fleet.restart(from)   (reset, loaded recording, setup change)
 *
 * A shadow is added from a setup choice of the lab's pickers (src/ui/lab/lab-setups.ts:
 * `preset:ID`, `current`, `chapter:ID`, `change:group.key=value`), resolved against the setup
 * as it is at that moment: "current" is a copy, which does not follow later changes. The link
 * carries them as tokens (`shadow=hatchback`, `shadow=current`, …; `linkToken`).
 *
 * DOM-free (the panel is ./shadow-panel). Nothing allocates per step.
 */
import type { ShadowCarsHost } from '../session-hosts';
import { carDims } from '../../render/car-view';
import { type GhostCar, GhostCarsLayer, ghostCar } from '../../render/ghost-cars';
import { MAX_SHADOWS, type Shadow, ShadowFleet } from '../../sim/shadow-fleet';
import { CompareRecorder } from '../../telemetry/compare-recorder';
import { type LabSetupSource, resolveLabSetup } from '../lab/lab-setups';

/** The colours of the shadow slots, in order (none is the driver's red). */
export const SHADOW_COLOURS = ['#2fb8ff', '#ffb000', '#c45cff'] as const;

/** The hook's view of one shadow. */
export interface ShadowInfo {
  readonly label: string;
  /** Its setup choice (`preset:hatchback`, `current`, …). */
  readonly source: string;
  readonly preset: string;
  readonly colour: string;
  readonly xM: number;
  readonly yM: number;
  readonly headingRad: number;
  readonly speedMps: number;
  /** Distance along the driver's path, m (+ ahead), at the last sample; NaN before one. */
  readonly deltaM: number;
  /** Time delta, s (+ ahead), at the last sample; NaN before one. */
  readonly deltaS: number;
}

/** The link token of a setup choice (`preset:ID` → `ID`; the rest as they are). */
export function linkToken(choice: string): string {
  return choice.startsWith('preset:') ? choice.slice('preset:'.length) : choice;
}

/** The setup choice of a link token (`hatchback` → `preset:hatchback`). */
export function choiceOfToken(token: string): string {
  return token === 'current' || /^(chapter|change):/.test(token) ? token : `preset:${token}`;
}

/** The shadow cars of the page. */
export class ShadowCars {
  /** The shadows; their keyframes on the replay's own step indices. */
  readonly fleet: ShadowFleet;
  /** Drawn on the view (added to the renderer by the constructor). */
  readonly layer = new GhostCarsLayer();
  readonly compare: CompareRecorder;
  private readonly cars: GhostCar[] = [];
  private readonly colours = new Map<Shadow, string>();
  private readonly listeners: (() => void)[] = [];
  private readonly offs: (() => void)[] = [];

  constructor(
    private readonly app: ShadowCarsHost,
    private readonly source: LabSetupSource,
    options: { readonly windowS?: number } = {},
  ) {
    const dtS = app.stepS;
    this.fleet = new ShadowFleet(app.keyframeEverySteps);
    this.compare = new CompareRecorder({
      dtS,
      every: Math.max(1, Math.round(0.01 / dtS)),
      windowS: options.windowS ?? 10,
    });
    for (let k = 0; k < MAX_SHADOWS; k++) this.cars.push(ghostCar('', SHADOW_COLOURS[k]!));
    this.offs.push(
      app.addLayer(this.layer),
      app.onStep((state, _cfg, dt, controls) => {
        const step = app.recording.stepCount;
        this.fleet.step(controls, dt, step);
        this.compare.record(step, state, this.fleet.shadows);
        this.place();
      }),
      app.onSeek((j) => {
        this.fleet.seek(j, app.recording);
        this.compare.clear();
        this.place();
      }),
      app.onRecordingStart((from) => {
        this.fleet.restart(from);
        this.compare.clear();
        this.place();
      }),
    );
  }

  /** The shadows, in order. */
  get shadows(): readonly Shadow[] {
    return this.fleet.shadows;
  }

  /** Whether another shadow can be added. */
  get full(): boolean {
    return this.fleet.full;
  }

  /** The colour of shadow `index` (each keeps its own while others come and go). */
  colour(index: number): string {
    const s = this.fleet.shadows[index];
    return (s && this.colours.get(s)) ?? SHADOW_COLOURS[0];
  }

  /** The link's tokens of the shadows, in order. */
  tokens(): string[] {
    return this.fleet.shadows.map((s) => linkToken(s.source));
  }

  /**
   * Adds a shadow on setup choice `choice` (see the module comment), where the driver's setup
   * would be had it driven the recording so far. Returns null when added, else why not (full,
   * an unknown choice, a setup that does not fit), naming the choice; nothing changes then.
   */
  add(choice: string): string | null {
    if (this.fleet.full) {
      return `At most ${MAX_SHADOWS} shadow cars: remove one to add another.`;
    }
    const r = resolveLabSetup(choice, this.source, this.app.stepS);
    if (r === null) return 'Choose a setup for the shadow car.';
    if (typeof r === 'string') return `Shadow car "${choice}" not added: ${r}.`;
    // Presets by their id (short on the view, and what the link says); the rest by the label.
    const base =
      choice === 'current'
        ? 'Current (copy)'
        : choice.startsWith('preset:')
          ? r.setup.presetId
          : r.label;
    const label = this.uniqueLabel(base);
    try {
      this.fleet.add(
        { label, source: choice, presetId: r.setup.presetId, params: r.setup.params },
        this.app.recording,
        this.app.recording.stepCount,
      );
    } catch (e) {
      return `Shadow car "${label}" not added: ${e instanceof Error ? e.message : String(e)}.`;
    }
    // Its own colour for its life: the first one no other shadow has.
    const taken = new Set(this.colours.values());
    const shadow = this.fleet.shadows[this.fleet.size - 1]!;
    this.colours.set(shadow, SHADOW_COLOURS.find((c) => !taken.has(c)) ?? SHADOW_COLOURS[0]);
    this.compare.added(this.fleet.size);
    this.sync();
    return null;
  }

  /** Removes shadow `index` (0-based); returns whether there was one. */
  remove(index: number): boolean {
    const shadow = this.fleet.shadows[index];
    if (!shadow || !this.fleet.remove(index)) return false;
    this.colours.delete(shadow);
    this.compare.removed(index);
    this.sync();
    return true;
  }

  /** Subscribes to additions and removals; returns the unsubscribe function. */
  onChange(fn: () => void): () => void {
    this.listeners.push(fn);
    return () => {
      const i = this.listeners.indexOf(fn);
      if (i >= 0) this.listeners.splice(i, 1);
    };
  }

  /** Each shadow as the hook shows it. */
  info(): ShadowInfo[] {
    return this.fleet.shadows.map((s, k) => {
      const d = this.compare.deltas[k]!;
      return {
        label: s.label,
        source: s.source,
        preset: s.presetId,
        colour: this.colour(k),
        xM: s.state.xM,
        yM: s.state.yM,
        headingRad: s.state.headingRad,
        speedMps: Math.hypot(s.state.vLongMps, s.state.vLatMps),
        deltaM: d.deltaM,
        deltaS: d.deltaS,
      };
    });
  }

  /** Detaches from the App and the view. */
  dispose(): void {
    for (const off of this.offs) off();
    this.offs.length = 0;
    this.listeners.length = 0;
  }

  private uniqueLabel(base: string): string {
    const taken = new Set(this.fleet.shadows.map((s) => s.label));
    let label = base;
    for (let n = 2; taken.has(label); n++) label = `${base} ${n}`;
    return label;
  }

  /** Rebuilds the layer's cars (bodies sized from each config) and tells the listeners. */
  private sync(): void {
    const list = this.fleet.shadows;
    this.layer.cars.length = 0;
    list.forEach((s, k) => {
      const car = this.cars[k]!;
      const dims = carDims(s.cfg);
      car.label = s.label;
      car.colour = this.colour(k);
      car.lengthM = s.cfg.wheelbaseM + dims.frontOverhangM + dims.rearOverhangM;
      car.widthM = dims.bodyWidthM;
      car.visible = true;
      this.layer.cars.push(car);
    });
    this.place();
    for (const fn of this.listeners.slice()) fn();
  }

  /** Writes the shadows' poses into the layer. */
  private place(): void {
    const list = this.fleet.shadows;
    for (let k = 0; k < list.length; k++) {
      const s = list[k]!.state;
      const car = this.cars[k]!;
      car.xM = s.xM;
      car.yM = s.yM;
      car.headingRad = s.headingRad;
    }
  }
}
