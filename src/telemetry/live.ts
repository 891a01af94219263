/**
 * Live telemetry on the running sandbox: the recorder fed on the fixed physics step, the
 * charts drawn from the animation frames (they throttle themselves to 10–30 Hz), and the
 * loop's events and the setup's changes passed on.
 *
 *     App.onStep  ─► recorder.record(state)          every step (it samples every k-th)
 *     App.onFrame ─► charts.frame(nowMs, rate)       every frame (draws at ~20 Hz × rate)
 *                    gg.frame(nowMs, rate)           the G–G diagram (./gg-diagram, ~15 Hz × rate)
 *     App.onLoop  ─► charts.setPaused / redraw       pause, resume, a single step
 *     setup store ─► charts.setParams(p)             peaks, static loads, tyre curves
 *     App.onReset ─► recorder.clear()                a new run starts at t = 0
 *     App.onSeek  ─► recorder.clear()                the replay jumped; its steps refill the window
 *
 * The recorder records every step the loop takes, single steps while paused included: it
 * follows the loop, and there is nothing to record while the loop stands. The charts are a
 * view: paused, they show the frozen window for reading and zooming. The charts are built
 * by `mount`, which the page calls once uPlot has loaded, after its first frame, and then
 * show everything recorded since the start. Nothing here allocates per step or per frame.
 */
import type { CarParams, CarState } from 'car-physics-engine';
import { cloneParams } from 'car-physics-engine/schema';
import type { TelemetryCharts, TelemetryOptions, mountTelemetry } from './charts';
import { GgDiagram } from './gg-diagram';
import { type RecorderOptions, TelemetryRecorder } from './recorder';

/** What the live telemetry reads from the sandbox (the App has all of it). */
export interface TelemetrySource {
  /** Whether the simulation is paused (when the charts are built). */
  readonly paused: boolean;
  /** Subscribes to every physics step; returns the unsubscribe function. */
  onStep(fn: (state: Readonly<CarState>) => void): () => void;
  /**
   * Subscribes to every drawn frame (its clock time, ms, and the share of the charts' redraw
   * rate the page affords, (0, 1]); returns the unsubscribe function.
   */
  onFrame(fn: (info: { readonly nowMs: number; readonly chartRate?: number }) => void): () => void;
  /** Subscribes to the loop's pause, resume and single steps; returns the unsubscribe function. */
  onLoop(fn: (e: 'pause' | 'resume' | 'step') => void): () => void;
  /** Subscribes to resets of the car; returns the unsubscribe function. */
  onReset(fn: () => void): () => void;
  /** Subscribes to the replay's jumps (the App's onSeek); returns the unsubscribe function. */
  onSeek?(fn: (stepIndex: number) => void): () => void;
}

/** The setup the charts follow (the page's setup store). */
export interface TelemetrySetup {
  readonly params: Readonly<CarParams>;
  /** Subscribes to every change of the setup; returns the unsubscribe function. */
  subscribe(fn: (change: { readonly params: Readonly<CarParams> }) => void): () => void;
}

/** Options of the live telemetry. */
export interface LiveTelemetryOptions {
  /** The physics step the recorder is fed on, s (the loop's dtS). */
  dtS: number;
  /** Recorder options other than dtS (sample rate 100 Hz, history 60 s, window 10 s). */
  recorder?: Omit<RecorderOptions, 'dtS'>;
  /** Chart options other than the parameters (redraw 20 Hz, chart height 170 px, …). */
  charts?: Omit<TelemetryOptions, 'params'>;
}

/** The recorder and (once mounted) the charts of the running sandbox. */
export class LiveTelemetry {
  /** Samples of every CLI channel, taken on the physics step. */
  readonly recorder: TelemetryRecorder;
  private chartsValue: TelemetryCharts | null = null;
  private ggValue: GgDiagram | null = null;
  private readonly offs: (() => void)[] = [];

  constructor(
    private readonly source: TelemetrySource,
    private readonly setup: TelemetrySetup,
    private readonly options: LiveTelemetryOptions,
  ) {
    this.recorder = new TelemetryRecorder({ ...options.recorder, dtS: options.dtS });
    this.offs.push(
      source.onStep(this.onStep),
      source.onFrame(this.onFrame),
      source.onLoop(this.onLoop),
      setup.subscribe((c) => {
        this.chartsValue?.setParams(cloneParams(c.params as CarParams));
        this.ggValue?.setParams(c.params);
      }),
      source.onReset(this.onReset),
      source.onSeek?.(this.onReset) ?? (() => {}),
    );
  }

  /** The charts, or null before `mount`. */
  get charts(): TelemetryCharts | null {
    return this.chartsValue;
  }

  /** The G–G diagram (built with the charts), or null before `mount`. */
  get gg(): GgDiagram | null {
    return this.ggValue;
  }

  /**
   * Builds the charts and the G–G diagram into `container` with `build` (`mountTelemetry` of ./charts, handed in
   * so that the page can load uPlot after its first frame); once, later calls return the same
   * charts.
   */
  mount(container: HTMLElement, build: typeof mountTelemetry): TelemetryCharts {
    if (this.chartsValue) return this.chartsValue;
    const charts = build(container, this.recorder, {
      ...this.options.charts,
      params: cloneParams(this.setup.params as CarParams),
    });
    this.chartsValue = charts;
    this.ggValue = new GgDiagram(container, this.recorder, { params: this.setup.params });
    if (this.source.paused) charts.setPaused(true);
    return charts;
  }

  /** Detaches from the sandbox and removes the charts. */
  dispose(): void {
    for (const off of this.offs) off();
    this.offs.length = 0;
    this.chartsValue?.destroy();
    this.chartsValue = null;
    this.ggValue?.destroy();
    this.ggValue = null;
  }

  private readonly onStep = (state: Readonly<CarState>): void => {
    this.recorder.record(state as CarState);
  };

  private readonly onFrame = (info: {
    readonly nowMs: number;
    readonly chartRate?: number;
  }): void => {
    const rate = info.chartRate ?? 1;
    this.chartsValue?.frame(info.nowMs, rate);
    // Paused, the recorder stands still and the diagram has nothing new to draw.
    this.ggValue?.frame(info.nowMs, rate);
  };

  private readonly onLoop = (e: 'pause' | 'resume' | 'step'): void => {
    const c = this.chartsValue;
    if (!c) return;
    if (e === 'step') {
      c.redraw();
      this.ggValue?.redraw();
    } else c.setPaused(e === 'pause');
  };

  private readonly onReset = (): void => {
    this.recorder.clear();
    if (this.chartsValue?.paused) this.chartsValue.redraw();
  };
}
