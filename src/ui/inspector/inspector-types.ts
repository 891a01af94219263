/**
 * What the equation inspector asks of the page (inspector.ts, the switch, and inspector-panel.ts,
 * the panel, both read them): the driving session, which the App implements, and the charts.
 */
import type { InputAction } from '../../input/bindings';
import type { MomentSource } from '../../inspect/moment-follower';
import type { Keyframes } from '../../sim/keyframes';

/** The driving session as the inspector sees it (the App implements it). */
export interface InspectorSession extends MomentSource {
  readonly paused: boolean;
  readonly replay: { readonly mode: 'live' | 'replay'; readonly keyframes: Keyframes };
  /** Stops the loop (the inspector pauses the car when it opens). */
  pause(): void;
  /** Pause, resume and single steps; returns the unsubscribe function. */
  onLoop(fn: (e: 'pause' | 'resume' | 'step') => void): () => void;
  /** Every drawn frame (subscribed only while the panel is open); returns the unsubscribe function. */
  onFrame(fn: (info: { readonly nowMs: number }) => void): () => void;
  /** A new recording starts (reset, setup change, load); returns the unsubscribe function. */
  onRecordingStart(fn: () => void): () => void;
  /** The one-shot actions (keys, gamepad, touch); returns the unsubscribe function. */
  onInputAction(fn: (action: InputAction) => void): () => void;
}

/** What the inspector asks of the telemetry charts (TelemetryCharts has it). */
export interface InspectorCharts {
  /** Subscribes to the time cursor's sample time, s (NaN off the charts); returns the unsubscribe function. */
  onCursorTime(fn: (timeS: number) => void): () => void;
  /** The time under the cursor now, s (NaN when it is off the charts). */
  readonly cursorTimeS: number;
  /** Highlights a channel's series (null clears); returns its chart, or null when none plots it. */
  highlightChannel(channel: string | null): string | null;
  /** Whether a time chart plots the channel (CLI name; `@prev` allowed). */
  plotsChannel(channel: string): boolean;
}
