/**
 * What each one-shot key or button does, as a table: the keyboard, the gamepad and the
 * on-screen buttons name an action, the App runs its entry. Nothing here keeps state of its
 * own: the setup changes go to the setup store (cause 'keys'; the aids and the differential
 * through ./setup-keys), time to the loop's owner.
 */
import type { InputAction } from '../input/bindings';
import type { CarParams } from 'car-physics-engine';
import type { SpeedUnit } from '../render/hud-types';
import { runSetupKey } from '../setup/setup-keys';
import type { SetupStore } from '../setup/setup-store';

/**
 * What the actions use of the page (the App has all of it): the setup store, time (pause, a
 * single step, reset), the gear, the view's camera, help, the display settings, shaping, sound.
 */
export interface ActionHost {
  readonly setup: SetupStore;
  readonly params: Readonly<CarParams>;
  readonly paused: boolean;
  shift(delta: number): void;
  reset(): void;
  togglePause(): void;
  stepFrame(): void;
  readonly help: { toggle(): void; setVisible(visible: boolean): void };
  readonly renderer: { readonly camera: { toggleMode(): void; zoomBy(factor: number): void } };
  /** The HUD's speed unit and the debug overlay (display settings the App owns). */
  units: SpeedUnit;
  debug: boolean;
  readonly input: { readonly shaper: { readonly options: { enabled: boolean } } };
  readonly sound: { toggle(): void };
}

/** The handler of every action. */
export const ACTIONS: Readonly<Record<InputAction, (app: ActionHost) => void>> = {
  shiftUp: (app) => app.shift(1),
  shiftDown: (app) => app.shift(-1),
  toggleAutoShift: (app) => {
    const on = !app.params.gearbox.autoShift;
    app.setup.apply(
      { kind: 'params', patch: { gearbox: { autoShift: on } } },
      'keys',
      `Automatic gearbox ${on ? 'on' : 'off'} (T).`,
    );
  },
  toggleAbs: (app) => runSetupKey(app.setup, 'toggleAbs'),
  toggleTcs: (app) => runSetupKey(app.setup, 'toggleTcs'),
  toggleEsc: (app) => runSetupKey(app.setup, 'toggleEsc'),
  cycleDifferential: (app) => runSetupKey(app.setup, 'cycleDifferential'),
  reset: (app) => app.reset(),
  pause: (app) => app.togglePause(),
  stepFrame: (app) => {
    if (app.paused) app.stepFrame();
  },
  help: (app) => app.help.toggle(),
  closeHelp: (app) => app.help.setVisible(false),
  camera: (app) => app.renderer.camera.toggleMode(),
  zoomIn: (app) => app.renderer.camera.zoomBy(1.25),
  zoomOut: (app) => app.renderer.camera.zoomBy(1 / 1.25),
  units: (app) => {
    app.units = app.units === 'kmh' ? 'mph' : 'kmh';
  },
  debug: (app) => {
    app.debug = !app.debug;
  },
  // The equation inspector's panel (src/ui/inspector/inspector/inspector.ts) listens through app.onInputAction.
  inspect: () => undefined,
  shaping: (app) => {
    const o = app.input.shaper.options;
    o.enabled = !o.enabled;
  },
  sound: (app) => app.sound.toggle(),
};
