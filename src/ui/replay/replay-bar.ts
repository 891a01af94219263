/**
 * The replay's transport bar on the driving view (docs/page.md#recording-a-drive):
 *
 *     live:    [Replay] [Load recording] [Save recording]
 *     replay:  [Jump to start] [Step back] [Play/Pause] [Step forward] [Jump to end]
 *              timeline  12.3 / 45.6 s  [speed]  [Drive from here] [Load] [Save]
 *
 * It only asks the App (src/app.ts: enterReplay, driveFromHere, loadRecording, stepFrame,
 * pause, resume) and its replay (src/sim/replay.ts: seek, speed); what it shows it reads back
 * from them ten times a second. Scrubbing the timeline asks for one seek per frame at most.
 * A file comes from the Load button's picker or dropped on the view; a bad one is refused
 * with a message (role alert) naming what was wrong and changes nothing.
 */
import { REPLAY_SPEEDS } from '../../sim/replay';
import { downloadText } from '../../telemetry/download';
import { type CheckedRecording, loadedText, readRecording } from './replay-file';
import './replay.css';
import { el, setText } from '../dom-el';
import type { ReplayBarHost } from '../session-hosts';

/** How often the bar's text and timeline follow the car, ms. */
const REFRESH_MS = 100;

/** The transport bar. */
export class ReplayBar {
  readonly playButton: HTMLButtonElement;
  readonly timeline: HTMLInputElement;
  readonly speedSelect: HTMLSelectElement;
  readonly fileInput: HTMLInputElement;
  /** Says what was loaded (role status). */
  readonly status: HTMLElement;
  /** Says why a file was refused (role alert). */
  readonly alert: HTMLElement;
  private readonly liveGroup: HTMLElement;
  private readonly replayGroup: HTMLElement;
  private readonly clock: HTMLElement;
  private readonly liveClock: HTMLElement;
  private statusTimer = 0;
  private pendingSeek = -1;
  private lastRefreshMs = Number.NEGATIVE_INFINITY;
  private shownMode = '';
  private readonly offs: (() => void)[] = [];

  constructor(
    private readonly root: HTMLElement,
    view: HTMLElement,
    private readonly app: ReplayBarHost,
  ) {
    const doc = root.ownerDocument;
    root.classList.add('replay-bar');
    const button = (text: string, label: string, onClick: () => void): HTMLButtonElement => {
      const b = el(doc, 'button', { type: 'button', textContent: text, label });
      b.addEventListener('click', onClick);
      return b;
    };
    this.fileInput = el(doc, 'input', { type: 'file', accept: '.json,application/json' });
    this.fileInput.hidden = true;
    this.fileInput.addEventListener('change', () => {
      const f = this.fileInput.files?.[0];
      if (f) void this.loadFile(f);
      this.fileInput.value = '';
    });
    const load = (): HTMLButtonElement =>
      button('Load', 'Load recording', () => this.fileInput.click());
    const save = (): HTMLButtonElement => button('Save', 'Save recording', () => this.save());

    this.liveGroup = el(doc, 'div', { className: 'replay-group' });
    this.liveClock = el(doc, 'span', { className: 'replay-live-clock' });
    this.liveGroup.append(
      this.liveClock,
      button('Replay', 'Replay', () => this.enter()),
      load(),
      save(),
    );

    this.replayGroup = el(doc, 'div', { className: 'replay-group' });
    this.playButton = button('▶', 'Play', () => this.togglePlay());
    this.timeline = el(doc, 'input', { type: 'range', min: '0', max: '0', step: '1' });
    this.timeline.setAttribute('aria-label', 'Timeline');
    this.timeline.dataset.ownKeys = '';
    this.timeline.addEventListener('input', () => {
      this.app.pause();
      this.pendingSeek = Number(this.timeline.value);
    });
    this.clock = el(doc, 'span', { className: 'replay-clock' });
    this.speedSelect = el(doc, 'select', { label: 'Replay speed' });
    this.speedSelect.dataset.ownKeys = '';
    for (const s of REPLAY_SPEEDS) {
      this.speedSelect.append(el(doc, 'option', { value: String(s), textContent: `${s}×` }));
    }
    this.speedSelect.value = String(app.replaySpeed);
    this.speedSelect.addEventListener('change', () => {
      this.app.replaySpeed = Number(this.speedSelect.value);
    });
    this.replayGroup.append(
      button('|◀', 'Jump to start', () => this.jump(0)),
      button('◀|', 'Step back', () => this.stepBack()),
      this.playButton,
      button('|▶', 'Step forward', () => this.stepForward()),
      button('▶|', 'Jump to end', () => this.jump(Number.POSITIVE_INFINITY)),
      this.timeline,
      this.clock,
      this.speedSelect,
      button('Drive from here', 'Drive from here', () => this.app.driveFromHere()),
      load(),
      save(),
    );
    this.status = el(doc, 'p', { className: 'replay-status' });
    this.status.setAttribute('role', 'status');
    this.alert = el(doc, 'p', { className: 'replay-alert' });
    this.alert.setAttribute('role', 'alert');
    root.replaceChildren(this.liveGroup, this.replayGroup, this.fileInput, this.status, this.alert);

    const onDragOver = (e: DragEvent): void => {
      if (!e.dataTransfer?.types.includes('Files')) return;
      e.preventDefault();
      e.dataTransfer.dropEffect = 'copy';
    };
    const onDrop = (e: DragEvent): void => {
      const f = e.dataTransfer?.files[0];
      if (!f) return;
      e.preventDefault();
      void this.loadFile(f);
    };
    view.addEventListener('dragover', onDragOver);
    view.addEventListener('drop', onDrop);
    this.offs.push(
      () => view.removeEventListener('dragover', onDragOver),
      () => view.removeEventListener('drop', onDrop),
      app.onFrame((f) => this.frame(f.nowMs)),
      app.onLoop(() => this.refresh()),
    );
    // The HUD keeps clear of the bar: its chips and the PAUSED banner start below the group
    // shown (followed as the bar changes size: live or replaying, wrapping on a phone).
    const canvas = view.querySelector('canvas');
    const RO = doc.defaultView?.ResizeObserver;
    if (canvas && RO) {
      const fit = (): void => {
        const group = this.replayGroup.hidden ? this.liveGroup : this.replayGroup;
        const inset = group.getBoundingClientRect().bottom - canvas.getBoundingClientRect().top;
        app.setHudTopInset(inset > 0 ? inset + 4 : 0);
      };
      const ro = new RO(fit);
      ro.observe(this.liveGroup);
      ro.observe(this.replayGroup);
      this.offs.push(() => ro.disconnect());
    }
    this.refresh();
  }

  /**
   * Puts another part's buttons in the bar (the equation inspector's Inspect): `live` at the end
   * of the live group, `replay` at the end of the transport. Their owner handles, shows and
   * hides them; the bar only lays them out.
   */
  addTools(live: HTMLElement, replay: HTMLElement): void {
    this.liveGroup.append(live);
    this.replayGroup.append(replay);
  }

  /** Detaches the bar from the App and the view. */
  dispose(): void {
    for (const off of this.offs) off();
    this.offs.length = 0;
    this.root.replaceChildren();
  }

  private frame(nowMs: number): void {
    if (this.pendingSeek >= 0) {
      const k = this.pendingSeek;
      this.pendingSeek = -1;
      this.app.seekReplay(k);
      this.refresh();
    } else if (nowMs - this.lastRefreshMs >= REFRESH_MS) {
      this.lastRefreshMs = nowMs;
      this.refresh();
    }
  }

  /** Shows the mode, the play state, the time and the timeline's position. */
  refresh(): void {
    const app = this.app;
    const mode = app.replayMode;
    if (mode !== this.shownMode) {
      this.shownMode = mode;
      this.liveGroup.hidden = mode !== 'live';
      this.replayGroup.hidden = mode !== 'replay';
      this.root.dataset.mode = mode;
    }
    const rec = app.recording;
    if (mode !== 'replay') {
      // Whole seconds: a tenth ticking ten times a second cost a layout and a paint each time.
      const text = `Recording ${Math.floor(rec.durationS)} s`;
      setText(this.liveClock, text);
      return;
    }
    const playing = !app.paused;
    const want = playing ? 'Pause' : 'Play';
    if (this.playButton.getAttribute('aria-label') !== want) {
      this.playButton.setAttribute('aria-label', want);
      this.playButton.title = `${want} (P)`;
      this.playButton.textContent = playing ? '❚❚' : '▶';
    }
    const max = String(rec.lengthSteps);
    if (this.timeline.max !== max) this.timeline.max = max;
    if (this.pendingSeek < 0) this.timeline.value = String(rec.stepCount);
    const t = rec.timeAt(rec.stepCount).toFixed(1);
    const text = `${t} / ${rec.durationS.toFixed(1)} s`;
    if (this.clock.textContent !== text) {
      this.clock.textContent = text;
      this.timeline.setAttribute('aria-valuetext', `${t} s`);
    }
  }

  private enter(): void {
    this.app.enterReplay();
    this.refresh();
  }

  private togglePlay(): void {
    const app = this.app;
    if (app.paused && app.replayAtEnd) app.seekReplay(0);
    app.togglePause();
    this.refresh();
  }

  private jump(k: number): void {
    this.app.pause();
    this.app.seekReplay(Math.min(k, this.app.recording.lengthSteps));
    this.refresh();
  }

  /** One frame's steps (the loop's single step, 1/60 s). */
  private frameSteps(): number {
    const app = this.app;
    return Math.max(1, Math.round(app.singleStepS / app.stepS));
  }

  private stepBack(): void {
    this.jump(Math.max(0, this.app.recording.stepCount - this.frameSteps()));
  }

  private stepForward(): void {
    this.app.pause();
    this.app.stepFrame();
    this.refresh();
  }

  private save(): void {
    const rec = this.app.recording;
    const text = `${JSON.stringify(rec.scenario())}\n`;
    const name = `drive-${rec.durationS.toFixed(1)}s.json`;
    downloadText(this.root.ownerDocument, name, text, 'application/json');
    this.say(`Saved ${name}: ${rec.durationS.toFixed(1)} s`, false);
  }

  /** Reads and loads file `f`; a refused one changes nothing and says why. */
  async loadFile(f: Blob & { name?: string }): Promise<void> {
    const name = f.name ?? 'the file';
    let text: string;
    try {
      text = await f.text();
    } catch {
      this.say(`${name}: could not be read`, true);
      return;
    }
    this.loadText(text, name);
  }

  /** Loads a recording file's text; returns whether it was taken. */
  loadText(text: string, name: string): boolean {
    const r = readRecording(text, name, this.app.stepS);
    if (!r.ok) {
      this.say(r.message, true);
      return false;
    }
    return this.apply(r.recording);
  }

  private apply(r: CheckedRecording): boolean {
    try {
      this.app.loadRecording(r.scenario, r.file);
    } catch (e) {
      this.say(`${r.name}: ${e instanceof Error ? e.message : String(e)}`, true);
      return false;
    }
    this.say(loadedText(r), false);
    this.refresh();
    return true;
  }

  /** Says `text` (an error in the alert line, kept; news in the status line, for 8 s). */
  private say(text: string, isError: boolean): void {
    this.alert.textContent = isError ? text : '';
    this.status.textContent = isError ? '' : text;
    const win = this.root.ownerDocument.defaultView;
    if (!win) return;
    win.clearTimeout(this.statusTimer);
    if (!isError) this.statusTimer = win.setTimeout(() => (this.status.textContent = ''), 8000);
  }
}

/** Builds the transport bar into `root` (#replay), with drops taken on `view` (#view). */
export function mountReplayBar(
  root: HTMLElement,
  view: HTMLElement,
  app: ReplayBarHost,
): ReplayBar {
  return new ReplayBar(root, view, app);
}
