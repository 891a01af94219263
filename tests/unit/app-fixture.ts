/**
 * An App on a happy-dom page for unit tests: a canvas and a help element in the body, driven
 * by `frames(n)` on a fake clock (60 Hz by default). `disposeApps` (call it in `afterEach`)
 * disposes every App made and empties the body.
 */
import { App } from '../../src/app';
import { DEFAULT_PRESET } from '../../packages/car-physics-engine/src/physics/presets';
import { SetupStore } from '../../src/setup/setup-store';

const apps: App[] = [];

/** Disposes every App `makeApp` made and empties the page. */
export function disposeApps(): void {
  while (apps.length) apps.pop()!.dispose();
  document.body.replaceChildren();
}

/** An App on `setup` (default: a store on the default preset), one frame drawn at t = 1 s. */
export function makeApp(setup = new SetupStore({ presetId: DEFAULT_PRESET })) {
  const canvas = document.createElement('canvas');
  const help = document.createElement('div');
  document.body.append(canvas, help);
  const app = new App({ canvas, help }, { window }, { setup });
  apps.push(app);
  let now = 1000;
  /** Runs `n` frames `ms` apart on the fake clock. */
  const frames = (n: number, ms = 1000 / 60): void => {
    for (let i = 0; i < n; i++) app.runFrame((now += ms));
  };
  app.runFrame(now);
  return { app, setup, frames, canvas, help };
}
