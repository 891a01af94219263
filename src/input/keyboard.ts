/**
 * Keyboard input: held keys become a digital DriverIntent, one-shot keys become actions.
 *
 * Keys act only while the page has focus: the browser sends key events only to a focused
 * page, and every held key is released when the window loses focus or the tab is hidden
 * (otherwise a key released elsewhere would leave the throttle stuck). Keys typed into a text
 * field (a number in the parameter panel) are left alone, as are shortcuts with Ctrl, Alt or
 * Meta.
 *
 * The listeners are on the window's capture phase, so they see every key before the page's
 * widgets do: lil-gui stops key events inside its rows, and a button, checkbox or select
 * that was just clicked keeps the focus. Driving keys then still drive, and their default
 * (pressing the button, changing the select) is prevented.
 */
import { type HeldControl, type InputAction, KEY_BINDINGS, type KeyBinding } from './bindings';
import type { DriverIntent } from './intent';

const HELD: readonly HeldControl[] = [
  'accelerate',
  'brake',
  'steerLeft',
  'steerRight',
  'handbrake',
];

/** What the keyboard listens to: a window (key and focus events) and its document. */
export interface KeyboardTargets {
  readonly window: Pick<Window, 'addEventListener' | 'removeEventListener'>;
  readonly document: Pick<Document, 'addEventListener' | 'removeEventListener' | 'hidden'>;
}

/** Input types that do not take typed text: keys on them may drive. */
const NON_TEXT_INPUTS: ReadonlySet<string> = new Set([
  'button',
  'checkbox',
  'color',
  'file',
  'image',
  'radio',
  'range',
  'reset',
  'submit',
]);

/**
 * True for an element that takes typed text (text-like inputs, text areas, editable
 * content): keys typed there are the field's. Buttons, checkboxes and selects are not.
 */
export function isTextEntry(t: EventTarget | null): boolean {
  const el = t as (Partial<HTMLElement> & { tagName?: string; type?: unknown }) | null;
  if (!el || typeof el.tagName !== 'string') return false;
  const tag = el.tagName.toUpperCase();
  if (tag === 'TEXTAREA') return true;
  if (tag === 'INPUT') {
    const type = typeof el.type === 'string' ? el.type.toLowerCase() : 'text';
    return !NON_TEXT_INPUTS.has(type);
  }
  return el.isContentEditable === true;
}

/**
 * True for an element inside an open modal dialog (the lab), or marked `data-own-keys` (the
 * replay's timeline and speed): its keys are the element's (Space ticks, arrows move through a
 * list or along a slider), not the car's.
 */
export function inModalDialog(t: EventTarget | null): boolean {
  const el = t as (Partial<Element> & { closest?: (s: string) => Element | null }) | null;
  if (!el || typeof el.closest !== 'function') return false;
  return el.closest('dialog[open], [aria-modal="true"], [data-own-keys]') !== null;
}

/** Keyboard state and listeners; call `dispose()` to detach. */
export class KeyboardInput {
  private readonly byCode = new Map<string, KeyBinding>();
  private readonly byKey = new Map<string, KeyBinding>();
  /** Codes currently held (so a second keydown of the same key does not count twice). */
  private readonly down = new Set<string>();
  /** Number of held keys per HeldControl (ArrowUp and W both hold "accelerate"). */
  private readonly heldCount = new Int32Array(HELD.length);
  private readonly onKeyDown = (e: KeyboardEvent): void => this.keyDown(e);
  private readonly onKeyUp = (e: KeyboardEvent): void => this.keyUp(e);
  private readonly onBlur = (): void => this.releaseAll();
  private readonly onVisibility = (): void => {
    if (this.targets.document.hidden) this.releaseAll();
  };

  /**
   * @param targets the window and document to listen on
   * @param onAction called at once for every one-shot key press
   */
  constructor(
    private readonly targets: KeyboardTargets,
    private readonly onAction: (action: InputAction) => void,
  ) {
    for (const b of KEY_BINDINGS) {
      for (const c of b.codes) this.byCode.set(c, b);
      for (const k of b.keys ?? []) this.byKey.set(k, b);
    }
    targets.window.addEventListener('keydown', this.onKeyDown, true);
    targets.window.addEventListener('keyup', this.onKeyUp, true);
    targets.window.addEventListener('blur', this.onBlur);
    targets.document.addEventListener('visibilitychange', this.onVisibility);
  }

  /** Detaches every listener and releases every key. */
  dispose(): void {
    const { window: w, document: d } = this.targets;
    w.removeEventListener('keydown', this.onKeyDown, true);
    w.removeEventListener('keyup', this.onKeyUp, true);
    w.removeEventListener('blur', this.onBlur);
    d.removeEventListener('visibilitychange', this.onVisibility);
    this.releaseAll();
  }

  /** Releases every held key (focus lost, tab hidden). */
  releaseAll(): void {
    this.down.clear();
    this.heldCount.fill(0);
  }

  /** Whether any key is held. */
  get anyHeld(): boolean {
    return this.down.size > 0;
  }

  /** Whether a held control is active. */
  isHeld(control: HeldControl): boolean {
    return this.heldCount[HELD.indexOf(control)]! > 0;
  }

  /** Writes the digital intent of the held keys into `out` (every field). */
  readIntent(out: DriverIntent): void {
    const h = this.heldCount;
    out.accelerate = h[0]! > 0 ? 1 : 0;
    out.brake = h[1]! > 0 ? 1 : 0;
    out.steer = (h[2]! > 0 ? 1 : 0) - (h[3]! > 0 ? 1 : 0);
    out.handbrake = h[4]! > 0 ? 1 : 0;
    out.analogPedals = false;
    out.analogSteer = false;
  }

  private binding(e: KeyboardEvent): KeyBinding | undefined {
    return this.byCode.get(e.code) ?? this.byKey.get(e.key);
  }

  private keyDown(e: KeyboardEvent): void {
    if (e.ctrlKey || e.altKey || e.metaKey || isTextEntry(e.target) || inModalDialog(e.target))
      return;
    const b = this.binding(e);
    if (!b) return;
    e.preventDefault();
    if (b.hold) {
      if (!this.down.has(e.code)) {
        this.down.add(e.code);
        this.heldCount[HELD.indexOf(b.hold)]!++;
      }
    } else if (b.action && (!e.repeat || b.repeat)) {
      this.onAction(b.action);
    }
  }

  private keyUp(e: KeyboardEvent): void {
    const b = this.binding(e);
    // A focused button or checkbox acts on the key's release (Space): not for a driving key.
    const own = isTextEntry(e.target) || inModalDialog(e.target);
    if (b && !own && !(e.ctrlKey || e.altKey || e.metaKey)) e.preventDefault();
    if (!b?.hold || !this.down.delete(e.code)) return;
    const i = HELD.indexOf(b.hold);
    if (this.heldCount[i]! > 0) this.heldCount[i]!--;
  }
}
