/**
 * The App's hooks on the page (src/app.ts): a hidden tab stops the clock and the sound, a lost
 * focus releases held gamepad and touch controls, a gamepad wakes on connection, the wheel
 * zooms, and the canvas follows the window. Returns the functions that remove them.
 */
import type { EngineSound } from './audio/engine-sound';
import type { GamepadInput } from './input/gamepad';
import type { TouchInput } from './input/touch';
import { attachWheelZoom } from './input/wheel-zoom';
import { fitCanvas } from './render/canvas-fit';
import type { Renderer } from './render/renderer';
import type { FixedStepLoop, FrameStats } from 'car-physics-engine';

/** What the hooks act on: the App's own parts. */
export interface PageEventTargets {
  readonly win: Window;
  readonly canvas: HTMLCanvasElement;
  readonly sound: EngineSound;
  readonly loop: FixedStepLoop;
  /** The frame statistics whose clocks restart after a hidden tab. */
  readonly stats: readonly FrameStats[];
  readonly gamepad: GamepadInput | null;
  readonly touch: TouchInput | null;
  readonly renderer: Renderer;
}

/** Attaches the hooks; returns their removers. */
export function attachPageEvents(t: PageEventTargets): (() => void)[] {
  const { win, canvas } = t;
  const doc = win.document;
  const onVisibility = (): void => {
    t.sound.setHidden(doc.hidden);
    // The clock stood still for the simulation while the tab was away: no catch-up.
    t.loop.resync();
    for (const s of t.stats) s.resync();
  };
  doc.addEventListener('visibilitychange', onVisibility);
  const onBlur = (): void => {
    t.gamepad?.releaseAll();
    t.touch?.releaseAll();
  };
  win.addEventListener('blur', onBlur);
  const cleanups: (() => void)[] = [];
  const pad = t.gamepad;
  if (pad) {
    pad.awake = false;
    const onPad = (): void => {
      pad.awake = true;
    };
    win.addEventListener('gamepadconnected', onPad);
    cleanups.push(() => win.removeEventListener('gamepadconnected', onPad));
  }
  cleanups.push(
    attachWheelZoom(canvas, t.renderer.camera),
    () => doc.removeEventListener('visibilitychange', onVisibility),
    () => win.removeEventListener('blur', onBlur),
    fitCanvas(win, canvas, t.renderer),
  );
  return cleanups;
}
