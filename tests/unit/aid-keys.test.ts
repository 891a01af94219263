// @vitest-environment happy-dom
/**
 * The keys of the driver's aids and the differential: 1 ABS, 2 TCS, 3 ESC, 4 the
 * differential (open → locked → limited slip → open). Each press is a patch to the setup
 * store with cause 'keys'; the car follows the store; the help lists the keys; a digit typed
 * into a text field is the field's; the HUD's chips follow.
 */
import 'vitest-canvas-mock';
import { afterEach, describe, expect, it } from 'vitest';
import { KEY_BINDINGS } from '../../src/input/bindings';
import { defaultParams } from '../../packages/car-physics-engine/src/physics/schema';
import { createTestHook } from '../../src/page-hook';
import { SETUP_KEYS, nextValue, setupKeyPatch } from '../../src/setup/setup-keys';
import { type SetupChange, SetupStore } from '../../src/setup/setup-store';
import { disposeApps, makeApp } from './app-fixture';

afterEach(disposeApps);

function makeAidApp() {
  const setup = new SetupStore({ presetId: 'corvette' });
  const changes: SetupChange[] = [];
  setup.subscribe((c) => void changes.push(c));
  return { ...makeApp(setup), changes };
}

const press = (code: string, target: EventTarget = window) =>
  target.dispatchEvent(
    new KeyboardEvent('keydown', { code, key: code.slice(-1), cancelable: true, bubbles: true }),
  );

describe('aid keys', () => {
  it('1, 2, 3 toggle ABS, TCS, ESC through the store (cause keys); the car follows', () => {
    const { app, setup, changes } = makeAidApp();
    for (const [code, key] of [
      ['Digit1', 'abs'],
      ['Digit2', 'tcs'],
      ['Digit3', 'esc'],
    ] as const) {
      press(code);
      const c = changes.at(-1)!;
      expect(c.cause).toBe('keys');
      expect(c.changed).toEqual([`aids.${key}`]);
      expect(setup.params.aids[key]).toBe(true);
      expect(app.params.aids[key]).toBe(true);
      expect(app.cfg.params.aids[key]).toBe(true);
    }
    press('Digit1');
    expect(setup.params.aids.abs).toBe(false);
    expect(changes.at(-1)!.note).toBe('ABS (aids.abs) off (1).');
    expect(changes).toHaveLength(4);
  });

  it('4 steps the differential through its kinds and back to open', () => {
    const { setup, changes } = makeAidApp();
    const seen: string[] = [];
    for (let i = 0; i < 3; i++) {
      press('Digit4');
      seen.push(setup.params.drivetrain.differential);
    }
    expect(seen).toEqual(['locked', 'limitedSlip', 'open']);
    expect(changes.every((c) => c.cause === 'keys')).toBe(true);
    expect(changes[0]!.note).toBe('differential (drivetrain.differential) locked (4).');
  });

  it('a digit typed into a text field is the field’s', () => {
    const { setup, changes } = makeAidApp();
    const input = document.createElement('input');
    input.type = 'text';
    document.body.append(input);
    press('Digit1', input);
    expect(changes).toHaveLength(0);
    expect(setup.params.aids.abs).toBe(false);
  });

  it('the help lists the keys from the binding table', () => {
    const { app, help } = makeAidApp();
    app.help.setVisible(true);
    const text = help.textContent ?? '';
    for (const k of SETUP_KEYS) {
      const b = KEY_BINDINGS.find((x) => x.action === k.action)!;
      expect(b, k.action).toBeDefined();
      expect(text).toContain(b.description);
    }
    expect(text).toContain('ABS on / off');
  });

  it('each key is bound once and no two bindings share a key', () => {
    const codes = KEY_BINDINGS.flatMap((b) => b.codes);
    expect(new Set(codes).size).toBe(codes.length);
    for (const k of SETUP_KEYS) {
      expect(KEY_BINDINGS.filter((b) => b.action === k.action)).toHaveLength(1);
    }
  });

  it('the HUD shows a chip for an aid switched on (in the hook’s layout) and one for the diff', () => {
    const { app, frames, canvas } = makeAidApp();
    const hook = createTestHook(app, canvas);
    frames(2);
    expect(hook.layout().drivetrainChips).toEqual([]);
    expect(hook.layout().chips.abs).toBeUndefined();
    press('Digit1');
    press('Digit4');
    frames(2);
    const l = hook.layout();
    expect(l.drivetrainChips.map((c) => c.text)).toEqual(['ABS', 'LOCKED DIFF']);
    expect(l.chips.abs).toBeDefined();
    expect(l.chips.differential).toBeDefined();
  });
});

describe('setup key patches', () => {
  it('a boolean flips, a choice steps round its options', () => {
    expect(nextValue({ kind: 'boolean', label: '', unit: '', default: false }, false)).toBe(true);
    const p = defaultParams();
    const diff = SETUP_KEYS.find((k) => k.key === 'differential')!;
    p.drivetrain.differential = 'limitedSlip';
    expect(setupKeyPatch(p, diff).patch).toEqual({ drivetrain: { differential: 'open' } });
  });
});
