/**
 * The page's read-only test hook (`window.__sandbox`), for end-to-end tests, benchmarks and
 * the console: the car's state, the controls and the view settings, the telemetry, the setup
 * and the on-screen layout. Nothing on it changes the simulation or the setup;
 * `telemetry.resetRedrawStats` only restarts the measurement of the redraw times.
 *
 * The state is read through the telemetry channels (CHANNELS, the CLI's names):
 * `channels.slipRatioRL`, `channel('loadFront')`. The hook's older names for some of them
 * (`xM`, `yM`, `headingRad`, `speedMps`, `timeS`, …) are a contract that tests and tools use:
 * they are aliases of channels in one table here, and names are added, never renamed.
 */
import type { App } from './app';
import type { InspectMoment } from './inspect/types';
import { type CarParams, channelIndex, CHANNELS } from 'car-physics-engine';
import { writeSample } from 'car-physics-engine/model';
import type { RecordedScenario } from './sim/drive-recording';
import type { Rect } from './render/hud';
import { CHART_IDS } from './telemetry/chart-series';
import type { RedrawStats } from './telemetry/charts';
import type { LiveTelemetry } from './telemetry/live';
import { setupToObject } from './setup/setup-codec';
import { type SetupPersistence, fragmentOf } from './setup/setup-persistence';
import type { SetupStore } from './setup/setup-store';
import type { ShadowInfo } from './ui/shadows/shadow-cars';
import type { LapsHook } from './ui/laps/lap-session';
import type { LessonsHook } from './ui/lessons/lessons';

/** Frame figures for tests and tools. */
export interface FrameStatsSnapshot {
  /** Frames drawn in total. */
  frames: number;
  /** Frames per second over the last second. */
  fps: number;
  /** The App's work in the frames of the ring (input, physics, drawing), ms: median, 95th percentile, maximum. */
  p50WorkMs: number;
  p95WorkMs: number;
  maxWorkMs: number;
  /** Whole frames (the App's work and the frame listeners: telemetry, panel), ms. */
  p50FrameMs: number;
  p95FrameMs: number;
  maxFrameMs: number;
  /** End of the first drawn frame after navigation start, ms. */
  firstFrameMs: number;
  stepsLastFrame: number;
  totalSteps: number;
  clampedFrames: number;
  bailouts: number;
}

/**
 * The hook's names for channels of the car's state: hook name → channel (CHANNELS). A
 * contract: add names, never rename one.
 */
export const CHANNEL_ALIASES = {
  speedMps: 'speed',
  vLongMps: 'vLong',
  headingRad: 'heading',
  xM: 'x',
  yM: 'y',
  gear: 'gear',
  engineRpm: 'engineRpm',
  steerAngleRad: 'steerAngle',
  timeS: 't',
} as const;

/** Where things are on screen, CSS px in the page's viewport. */
export interface ScreenLayout {
  /** The view (the canvas). */
  readonly view: Rect;
  /** The HUD's parts drawn on the canvas: 'tach', 'speed', 'scale', 'chips', 'hint', 'paused' (those shown). */
  readonly hud: Readonly<Record<string, Rect>>;
  /**
   * Each switch chip by name ('drive', 'wheels', …, 'tyre', 'shaping', 'camera', 'sound',
   * 'gamepad'), and the drivetrain chips above the speed ('abs', 'tcs', 'esc' for an aid
   * switched on, 'differential' for one that is not open).
   */
  readonly chips: Readonly<Record<string, Rect>>;
  /** The drivetrain chips as drawn, in order: name, text ('ABS', 'LSD'), lit (the aid acts). */
  readonly drivetrainChips: readonly { name: string; text: string; lit: boolean }[];
  /** The touch buttons by accessible name ('Throttle', 'Brake', …, 'Help'), when shown. */
  readonly touch: Readonly<Record<string, Rect>>;
  /** DOM bars laid over the view, by name: 'replay' (the replay's bar, the part shown). */
  readonly overlays: Readonly<Record<string, Rect>>;
}

/** The read-only test hook: getters on the App's state, no way to change anything. */
export type SandboxHook = {
  readonly [K in keyof typeof CHANNEL_ALIASES]: number;
} & {
  /** Every channel of the car's state by its CLI name, now (not the recorder's last sample). */
  readonly channels: Readonly<Record<string, number>>;
  /** One channel now by its CLI name; NaN for an unknown name. */
  channel(name: string): number;
  readonly speedKmh: number;
  /** The controls the physics saw in the last step. */
  readonly throttle: number;
  readonly brake: number;
  readonly steer: number;
  readonly handbrake: number;
  /** The driver's raw request (keys, touch and gamepad merged, before the assist and shaping). */
  readonly intent: {
    readonly accelerate: number;
    readonly brake: number;
    readonly steer: number;
    readonly handbrake: number;
  };
  readonly paused: boolean;
  readonly autoShift: boolean;
  readonly shaping: boolean;
  readonly camera: string;
  readonly pxPerM: number;
  readonly debug: boolean;
  readonly units: string;
  readonly helpVisible: boolean;
  /** Whether the touch controls are on screen. */
  readonly touchShown: boolean;
  readonly sound: { readonly enabled: boolean; readonly state: string; readonly hz: number };
  readonly skidSegments: number;
  readonly smokePuffs: number;
  readonly canvasPx: { readonly width: number; readonly height: number };
  /**
   * The view's dynamic resolution (src/render/render-scale.ts): the backing store is drawn at
   * `scale` × its full-resolution size `fullPx` (CSS box × devicePixelRatio), after `changes`
   * level changes; `canvasPx` is what it is now.
   */
  readonly renderScale: {
    readonly scale: number;
    readonly changes: number;
    readonly fullPx: { readonly width: number; readonly height: number };
    /** The share of the charts' redraw rate the page affords now, (0, 1]. */
    readonly chartRate: number;
  };
  /**
   * The ground's cache (src/render/ground-cache.ts): whether it is used, and how often the
   * ground was drawn anew. `enabled` switches it (for tests that compare the two pictures).
   */
  groundCache(enabled?: boolean): { enabled: boolean; redraws: number };
  frameStats(): FrameStatsSnapshot;
  /**
   * The last `n` frames (oldest first): the App's work, the whole frame (with the frame
   * listeners) and the interval before each, ms.
   */
  frameLog(n: number): { workMs: number[]; frameMs: number[]; intervalMs: number[] };
  /**
   * The main thread's busy time of the last `n` frames measured (oldest first), ms: from the
   * start of each frame's callback to the next task, the browser's rendering included
   * (src/render/frame-busy.ts; what the quality ladder reads).
   */
  busyLog(n: number): number[];
  /** Where the view, the HUD's parts, its chips and the touch buttons are on screen. */
  layout(): ScreenLayout;
};

const toRect = (r: { x: number; y: number; width: number; height: number }): Rect => ({
  x: r.x,
  y: r.y,
  width: r.width,
  height: r.height,
});

/** Builds the read-only hook for `app` (the page's hook adds the telemetry and the setup). */
export function createTestHook(app: App, canvas: HTMLCanvasElement): SandboxHook {
  const s = app.state;
  const sample = new Float64Array(CHANNELS.length);
  const read = (i: number): number => {
    writeSample(s, sample, 0);
    return sample[i]!;
  };
  const channels = {} as Record<string, number>;
  CHANNELS.forEach((c, i) =>
    Object.defineProperty(channels, c.name, { get: () => read(i), enumerable: true }),
  );
  Object.freeze(channels);
  const hook: Record<string, unknown> = {};
  for (const [name, channel] of Object.entries(CHANNEL_ALIASES)) {
    const i = channelIndex(channel);
    Object.defineProperty(hook, name, { get: () => read(i), enumerable: true });
  }
  const getters: Record<string, () => unknown> = {
    channels: () => channels,
    speedKmh: () => read(channelIndex('speed')) * 3.6,
    throttle: () => app.controls.throttle,
    brake: () => app.controls.brake,
    steer: () => app.controls.steer,
    handbrake: () => app.controls.handbrake,
    intent: () => {
      const i = app.input.intent;
      return { accelerate: i.accelerate, brake: i.brake, steer: i.steer, handbrake: i.handbrake };
    },
    paused: () => app.paused,
    autoShift: () => app.params.gearbox.autoShift,
    shaping: () => app.input.shaper.options.enabled,
    camera: () => app.renderer.camera.mode,
    pxPerM: () => app.renderer.camera.pxPerM,
    debug: () => app.debug,
    units: () => app.units,
    helpVisible: () => app.help.visible,
    touchShown: () => app.touch?.shown ?? false,
    sound: () => ({
      enabled: app.sound.enabled,
      state: app.sound.contextState,
      hz: app.sound.frequencyHz,
    }),
    skidSegments: () => app.renderer.skids.count,
    smokePuffs: () => app.renderer.smoke.count,
    canvasPx: () => ({ width: canvas.width, height: canvas.height }),
    renderScale: () => ({
      scale: app.renderer.renderScale,
      changes: app.renderScale.changes,
      fullPx: app.renderer.fullResolutionPx,
      chartRate: app.renderScale.chartRate,
    }),
  };
  for (const [name, get] of Object.entries(getters)) {
    Object.defineProperty(hook, name, { get, enumerable: true });
  }
  hook.groundCache = (enabled?: boolean) => {
    if (typeof enabled === 'boolean') app.renderer.groundCache = enabled;
    return { enabled: app.renderer.groundCache, redraws: app.renderer.groundRedraws };
  };
  hook.channel = (name: string): number => {
    const i = channelIndex(name);
    return i < 0 ? Number.NaN : read(i);
  };
  hook.frameStats = (): FrameStatsSnapshot => {
    const st = app.stats;
    return {
      frames: st.frames,
      fps: st.fps(),
      p50WorkMs: st.workPercentile(0.5),
      p95WorkMs: st.workPercentile(0.95),
      maxWorkMs: st.workPercentile(1),
      p50FrameMs: app.wholeFrameStats.workPercentile(0.5),
      p95FrameMs: app.wholeFrameStats.workPercentile(0.95),
      maxFrameMs: app.wholeFrameStats.workPercentile(1),
      firstFrameMs: app.firstFrameMs,
      stepsLastFrame: app.loop.stepsLastFrame,
      totalSteps: app.loop.totalSteps,
      clampedFrames: app.loop.clampedFrames,
      bailouts: app.loop.bailouts,
    };
  };
  hook.busyLog = (n: number) => {
    const b = app.frameBusy;
    const out: number[] = [];
    for (let k = Math.min(Math.floor(n), b.count) - 1; k >= 0; k--) out.push(b.ago(k));
    return out;
  };
  hook.frameLog = (n: number) => {
    const st = app.stats;
    const whole = app.wholeFrameStats;
    const m = Math.max(0, Math.min(Math.floor(n), st.count, whole.count));
    const workMs: number[] = [];
    const frameMs: number[] = [];
    const intervalMs: number[] = [];
    for (let k = m - 1; k >= 0; k--) {
      workMs.push(st.workAgo(k));
      frameMs.push(whole.workAgo(k));
      intervalMs.push(st.intervalAgo(k));
    }
    return { workMs, frameMs, intervalMs };
  };
  hook.layout = (): ScreenLayout => {
    const box = canvas.getBoundingClientRect();
    const shift = (r: Rect): Rect => ({ ...r, x: r.x + box.left, y: r.y + box.top });
    const hl = app.renderer.hudLayout;
    const hud: Record<string, Rect> = {};
    for (const [name, r] of Object.entries(hl.parts)) {
      if (r.width > 0 && r.height > 0) hud[name] = shift(r);
    }
    const chips: Record<string, Rect> = {};
    for (const [name, r] of hl.chipRects) chips[name] = shift(r);
    const touch: Record<string, Rect> = {};
    if (app.touch?.shown) {
      for (const [name, el] of app.touch.buttons) touch[name] = toRect(el.getBoundingClientRect());
    }
    const overlays: Record<string, Rect> = {};
    const bar = canvas.ownerDocument.querySelectorAll<HTMLElement>('#replay > .replay-group');
    for (const g of bar) {
      const r = g.getBoundingClientRect();
      if (!g.hidden && r.width > 0) overlays.replay = toRect(r);
    }
    return { view: toRect(box), hud, chips, touch, overlays, drivetrainChips: hl.aidChipStates() };
  };
  return Object.freeze(hook) as SandboxHook;
}

/** The telemetry as the hook shows it. */
export interface TelemetryHook {
  /** Whether the charts are built. */
  readonly mounted: boolean;
  /** Samples held by the recorder. */
  readonly samples: number;
  /** The rolling window of the charts, s. */
  readonly windowS: number;
  /** Complete chart updates so far. */
  readonly redrawCount: number;
  /** Newest recorded value of a channel (CLI name, e.g. 'slipRatioRL'); NaN if none or unknown. */
  latest(channel: string): number;
  /** The recorded telemetry as CSV (what the Export button downloads). */
  exportCsv(): string;
  /** Durations of the last telemetry updates (reading the window and drawing), ms. */
  redrawStats(): RedrawStats;
  /** The kept redraw durations, ms, oldest first (at most the last 600). */
  redrawDurations(): number[];
  /** Forgets the kept redraw durations (measurement only). */
  resetRedrawStats(): void;
  /** The charts shown, in display order. */
  visibleCharts(): string[];
  /** Each chart's canvas size in CSS px, by chart id (0 × 0 when hidden or not built). */
  chartSizes(): Record<string, { width: number; height: number }>;
}

/** The setup as the hook shows it. */
export interface SetupHook {
  /** The setup in the scenario format's shape ({ preset, params }). */
  current(): { preset: string; params: unknown } | null;
  /** A copy of the parameters the car runs with. */
  params(): CarParams;
  /** The fragment the setup is kept under ('' for the default preset unchanged). */
  fragment(): string;
  /** Saves written to the address and storage so far. */
  readonly saves: number;
  /** Whether a save is waiting for its delay. */
  readonly savePending: boolean;
  /** Whether the last save reached local storage. */
  readonly storageOk: boolean;
}

/** The drive being recorded (src/sim/drive-recording.ts). */
export interface RunHook {
  /** The drive since the last reset (or setup change) as a scenario object for `npm run sim`. */
  scenario(): RecordedScenario;
  /** Simulated time recorded, s. */
  readonly durationS: number;
}

/** One shadow car as the hook shows it: its label, setup, colour, pose and deltas. */
export type ShadowHookEntry = ShadowInfo;

/** The replay (src/sim/replay.ts) as the hook shows it. */
export interface ReplayHook {
  /** 'live': driving and recording; 'replay': the steps take the recording's controls. */
  readonly mode: 'live' | 'replay';
  /** Replaying and not paused. */
  readonly playing: boolean;
  /** The step index of the car in the recording (steps from its start). */
  readonly stepIndex: number;
  /** The time of the car in the recording, s (stepIndex × dt). */
  readonly timeS: number;
  /** The recording's length, s. */
  readonly durationS: number;
  /** Playback speed, × real time (0.1, 0.25, 0.5, 1, 2, 4). */
  readonly speed: number;
  /** The last keyframe's step index (−1 with none). */
  readonly lastKeyframe: number;
}

/** The whole page's hook. */
export interface PageHook extends SandboxHook {
  readonly telemetry: TelemetryHook;
  readonly setup: SetupHook;
  readonly run: RunHook;
  readonly replay: ReplayHook;
  /** The laps, the best lap's ghost and the live delta (src/ui/laps/lap-session.ts); null without. */
  readonly laps: LapsHook | null;
  /** The shadow cars now, in order (empty with none). */
  readonly shadows: readonly ShadowHookEntry[];
  /**
   * The equation inspector's open moment (docs/page.md#the-equation-inspector) as a plain object,
   * `{ timeS, dtS, stages: [{ id, chapter, chapterNumber, title, active, note?, formulas:
   * [{ tex, expr, result, terms, note? }] }] }` with `result` and `terms` `{ symbol, tex, key,
   * value, unit, label }`; null when the inspector is closed (or loading) or has no step.
   */
  inspect(): InspectMoment | null;
  /**
   * The lessons (docs/lessons.md): `list()`, `open(id)`, `play()` (as fast as the page can) and
   * `state()` → `{ id, step, prediction, measured, tolerance, passed, done, open }`; null without.
   * Unlike the rest of the hook, `open` and `play` act (as the lessons' buttons do).
   */
  readonly lessons: LessonsHook | null;
}

/** Builds the page's hook (frozen; every member reads, none writes the simulation). */
export function createPageHook(
  app: App,
  canvas: HTMLCanvasElement,
  telemetry: LiveTelemetry,
  store: SetupStore,
  persistence: SetupPersistence,
  laps: LapsHook | null = null,
  shadows: { info(): ShadowHookEntry[] } | null = null,
  inspector: { inspect(): InspectMoment | null } | null = null,
  lessons: LessonsHook | null = null,
): PageHook {
  const rec = telemetry.recorder;
  const tm: TelemetryHook = Object.freeze({
    get mounted() {
      return telemetry.charts !== null;
    },
    get samples() {
      return rec.length;
    },
    get windowS() {
      return rec.windowS;
    },
    get redrawCount() {
      return telemetry.charts?.redrawCount ?? 0;
    },
    latest(channel: string) {
      const i = channelIndex(channel);
      return i < 0 ? Number.NaN : rec.latest(i);
    },
    exportCsv() {
      return rec.exportCsv();
    },
    redrawStats() {
      return (
        telemetry.charts?.redrawStats() ?? {
          count: 0,
          meanMs: Number.NaN,
          p50Ms: Number.NaN,
          p95Ms: Number.NaN,
          maxMs: Number.NaN,
        }
      );
    },
    redrawDurations() {
      return Array.from(telemetry.charts?.redrawDurationsMs() ?? []);
    },
    resetRedrawStats() {
      telemetry.charts?.resetRedrawStats();
    },
    visibleCharts() {
      const c = telemetry.charts;
      return c ? CHART_IDS.filter((id) => c.isChartVisible(id)) : [];
    },
    chartSizes() {
      const out: Record<string, { width: number; height: number }> = {};
      const c = telemetry.charts;
      for (const id of CHART_IDS) {
        const visible = c?.isChartVisible(id) ?? false;
        const u = visible ? c!.chart(id) : null;
        out[id] = u ? { width: u.width, height: u.height } : { width: 0, height: 0 };
      }
      return out;
    },
  });
  const setup: SetupHook = Object.freeze({
    current() {
      return setupToObject(store.setup);
    },
    params() {
      return JSON.parse(JSON.stringify(app.params)) as CarParams;
    },
    fragment() {
      return fragmentOf(store.setup);
    },
    get saves() {
      return persistence.saves;
    },
    get savePending() {
      return persistence.hasPending;
    },
    get storageOk() {
      return persistence.storageOk;
    },
  });
  const run: RunHook = Object.freeze({
    scenario() {
      return app.recording.scenario();
    },
    get durationS() {
      return app.recording.durationS;
    },
  });
  const replay: ReplayHook = Object.freeze({
    get mode() {
      return app.replay.mode;
    },
    get playing() {
      return app.replay.mode === 'replay' && !app.paused;
    },
    get stepIndex() {
      return app.recording.stepCount;
    },
    get timeS() {
      return app.recording.timeAt(app.recording.stepCount);
    },
    get durationS() {
      return app.recording.durationS;
    },
    get speed() {
      return app.replay.speed;
    },
    get lastKeyframe() {
      return app.replay.keyframes.lastStep;
    },
  });
  const base = createTestHook(app, canvas);
  return Object.freeze(
    Object.create(base, {
      telemetry: { value: tm, enumerable: true },
      setup: { value: setup, enumerable: true },
      run: { value: run, enumerable: true },
      replay: { value: replay, enumerable: true },
      laps: { value: laps, enumerable: true },
      shadows: { get: () => shadows?.info() ?? [], enumerable: true },
      inspect: { value: () => inspector?.inspect() ?? null, enumerable: true },
      lessons: { value: lessons, enumerable: true },
    }) as PageHook,
  );
}
