// @vitest-environment happy-dom
/**
 * A setup import or apply on the running App, through the panel as the user does it:
 *  - one that leaves every parameter as it was keeps the recording, the replay and the car
 *    (the drive so far is not thrown away), and the status says so;
 *  - one that changes a single parameter restarts the recording from the car as it is, as
 *    before.
 */
import 'vitest-canvas-mock';
import { afterEach, describe, expect, it } from 'vitest';
import type { App } from '../../src/app';
import { type Panel, mountPanel } from '../../src/ui/panel/panel';
import { encodeSetupJson } from '../../src/setup/setup-codec';
import { disposeApps, makeApp } from '../unit/app-fixture';

let panel: Panel | null = null;
afterEach(() => {
  panel?.destroy();
  panel = null;
  disposeApps();
});

const key = (type: 'keydown' | 'keyup', code: string) =>
  window.dispatchEvent(new KeyboardEvent(type, { code, key: code, cancelable: true }));

/** An App with the panel on its store (subscribed after the App, as on the page), driven 3 s. */
function driven() {
  const made = makeApp();
  const container = document.createElement('div');
  document.body.appendChild(container);
  panel = mountPanel(container, { store: made.app.setup });
  key('keydown', 'ArrowUp');
  made.frames(180);
  key('keyup', 'ArrowUp');
  made.frames(10);
  const status = (): string => container.querySelector('.cp-status')!.textContent ?? '';
  return { ...made, panel, status };
}

/** What a restart of the recording or the car would change. */
function snapshot(app: App) {
  return {
    epoch: app.recording.epoch,
    lengthSteps: app.recording.lengthSteps,
    durationS: app.recording.durationS,
    initial: { ...app.recording.initialState },
    mode: app.replay.mode,
    stepIndex: app.replay.stepIndex,
    xM: app.state.xM,
    yM: app.state.yM,
    vLongMps: app.state.vLongMps,
    timeS: app.state.timeS,
  };
}

describe('a setup import or apply on the running App', () => {
  it('that changes nothing keeps the recording and the car, and says so', () => {
    const { app, panel, frames, status } = driven();
    const before = snapshot(app);
    expect(before.lengthSteps).toBeGreaterThan(3000);
    expect(before.xM).toBeGreaterThan(app.recording.initialState.xM + 10);

    const text = encodeSetupJson(app.setup.setup);
    panel.importSetupText(text, 'same.json');
    expect(snapshot(app)).toEqual(before);
    expect(status()).toContain('Imported same.json');
    expect(status()).toContain('0 changes');
    expect(status()).toContain('the recording and the drive so far are kept');

    // An apply of a parameter to the value it has: the same.
    const massKg = app.params.chassis.massKg;
    const change = app.setup.apply(
      { kind: 'params', patch: { chassis: { massKg } } },
      'hook',
      'mass',
    );
    expect(change.changed).toEqual([]);
    expect(snapshot(app)).toEqual(before);

    // The drive goes on in the same recording.
    frames(30);
    expect(app.recording.epoch).toBe(before.epoch);
    expect(app.recording.lengthSteps).toBeGreaterThan(before.lengthSteps);

    // In the replay: it stays where it was.
    app.enterReplay();
    app.replay.seek(1234);
    const replaying = snapshot(app);
    expect(replaying.mode).toBe('replay');
    panel.importSetupText(text, 'same.json');
    expect(snapshot(app)).toEqual(replaying);
  });

  it('that changes one parameter restarts the recording from the car as it is', () => {
    const { app, panel, status } = driven();
    const before = snapshot(app);
    const massKg = app.params.chassis.massKg + 1;
    const text = JSON.stringify({ preset: app.setup.presetId, params: { chassis: { massKg } } });
    panel.importSetupText(text, 'heavier.json');
    expect(app.params.chassis.massKg).toBe(massKg);
    const after = snapshot(app);
    expect(after.epoch).not.toBe(before.epoch);
    expect(after.lengthSteps).toBe(0);
    expect(after.durationS).toBe(0);
    // The car is not put back: the new recording starts where it is.
    expect(after.xM).toBe(before.xM);
    expect(after.initial.xM).toBe(before.xM);
    expect(after.initial.speedMps).toBe(before.vLongMps);
    expect(status()).toContain('Imported heavier.json');
    expect(status()).not.toContain('kept');
  });
});
