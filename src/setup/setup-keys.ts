/**
 * Setup switches on keys: the driver's aids toggle and the differential steps through its
 * kinds while driving. Each key sends the setup store a patch (cause 'keys'), like T for the
 * automatic gearbox; the store validates it, and the panel, the HUD and the telemetry follow.
 *
 * The table is data: which action flips which parameter. The key itself is the binding
 * table's (../input/bindings), so the help, the panel's "Key: …" lines and the keyboard
 * cannot disagree.
 */
import { type InputAction, KEY_BINDINGS } from '../input/bindings';
import { type CarParams, type ParamPatch, ValidationError } from 'car-physics-engine';
import { type ParamGroup, type ParamSpec, SCHEMA } from 'car-physics-engine/schema';
import { valueAt } from './param-values';
import type { SetupStore } from './setup-store';

/** One setup switch on a key: the action and the parameter it flips or steps. */
export interface SetupKey {
  readonly action: InputAction;
  readonly group: ParamGroup;
  readonly key: string;
}

/** The setup switches on keys (a boolean toggles, a choice steps to its next option). */
export const SETUP_KEYS: readonly SetupKey[] = [
  { action: 'toggleAbs', group: 'aids', key: 'abs' },
  { action: 'toggleTcs', group: 'aids', key: 'tcs' },
  { action: 'toggleEsc', group: 'aids', key: 'esc' },
  { action: 'cycleDifferential', group: 'drivetrain', key: 'differential' },
];

/** The key label of an action as the help shows it ('1'), or '' when no key has it. */
export function keyLabelOf(action: InputAction): string {
  return KEY_BINDINGS.find((b) => b.action === action)?.label ?? '';
}

/** The key that flips `group.key`, as the help shows it, or '' when none does. */
export function keyForParam(group: string, key: string): string {
  const k = SETUP_KEYS.find((s) => s.group === group && s.key === key);
  return k ? keyLabelOf(k.action) : '';
}

/** The value after a key press: a boolean flipped, a choice's next option (round). */
export function nextValue(spec: ParamSpec, current: unknown): unknown {
  if (spec.kind === 'boolean') return !current;
  if (spec.kind === 'choice') {
    const i = spec.options.indexOf(current as string);
    return spec.options[(i + 1) % spec.options.length];
  }
  return current;
}

/** The patch and the note of pressing the key of `k` on `params`. */
export function setupKeyPatch(
  params: Readonly<CarParams>,
  k: SetupKey,
): { patch: ParamPatch; note: string } {
  const spec = (SCHEMA[k.group] as Record<string, ParamSpec>)[k.key]!;
  const v = nextValue(spec, valueAt(params, k.group, k.key));
  const shown = typeof v === 'boolean' ? (v ? 'on' : 'off') : String(v);
  const key = keyLabelOf(k.action);
  return {
    patch: { [k.group]: { [k.key]: v } } as ParamPatch,
    note: `${spec.label} (${k.group}.${k.key}) ${shown}${key ? ` (${key})` : ''}.`,
  };
}

/**
 * Runs the setup switch of `action` on `store`: sends the patch (cause 'keys'). Returns
 * false when the action is not a setup switch. A patch the store refuses changes nothing.
 */
export function runSetupKey(store: SetupStore, action: InputAction): boolean {
  const k = SETUP_KEYS.find((s) => s.action === action);
  if (!k) return false;
  const { patch, note } = setupKeyPatch(store.params, k);
  try {
    store.apply({ kind: 'params', patch }, 'keys', note);
  } catch (e) {
    // Refused by the validator (a rule between parameters): the setup stays as it was.
    if (!(e instanceof ValidationError)) throw e;
  }
  return true;
}
