/**
 * Every key and gamepad button of the sandbox, in one table: the keyboard reads it and the
 * help overlay lists it, so the two cannot disagree.
 */

/** A one-shot command (a key press, not a held key). */
export type InputAction =
  | 'shiftUp'
  | 'shiftDown'
  | 'toggleAutoShift'
  | 'toggleAbs'
  | 'toggleTcs'
  | 'toggleEsc'
  | 'cycleDifferential'
  | 'reset'
  | 'pause'
  | 'stepFrame'
  | 'help'
  | 'closeHelp'
  | 'camera'
  | 'zoomIn'
  | 'zoomOut'
  | 'units'
  | 'debug'
  | 'inspect'
  | 'shaping'
  | 'sound';

/** A held control: read every step while the key is down. */
export type HeldControl = 'accelerate' | 'brake' | 'steerLeft' | 'steerRight' | 'handbrake';

/** One line of the key table. */
export interface KeyBinding {
  /** `KeyboardEvent.code` values (layout independent: the key's position). */
  readonly codes: readonly string[];
  /** `KeyboardEvent.key` values that also match (characters such as "?"). */
  readonly keys?: readonly string[];
  /** What the help overlay shows for the key. */
  readonly label: string;
  /** What the key does, for the help overlay. */
  readonly description: string;
  /** A held control, or a one-shot action. */
  readonly hold?: HeldControl;
  readonly action?: InputAction;
  /** The action repeats while the key is held (auto-repeat); default false. */
  readonly repeat?: boolean;
}

/** Every key, in the order the help lists them. */
export const KEY_BINDINGS: readonly KeyBinding[] = [
  {
    codes: ['ArrowUp', 'KeyW'],
    label: '↑ / W',
    description: 'throttle (brake while reversing)',
    hold: 'accelerate',
  },
  {
    codes: ['ArrowDown', 'KeyS'],
    label: '↓ / S',
    description: 'brake; hold at a stop to reverse',
    hold: 'brake',
  },
  { codes: ['ArrowLeft', 'KeyA'], label: '← / A', description: 'steer left', hold: 'steerLeft' },
  {
    codes: ['ArrowRight', 'KeyD'],
    label: '→ / D',
    description: 'steer right',
    hold: 'steerRight',
  },
  { codes: ['Space'], label: 'Space', description: 'handbrake', hold: 'handbrake' },
  { codes: ['KeyE', 'PageUp'], label: 'E / PgUp', description: 'shift up', action: 'shiftUp' },
  {
    codes: ['KeyQ', 'PageDown'],
    label: 'Q / PgDn',
    description: 'shift down (… N, R)',
    action: 'shiftDown',
  },
  {
    codes: ['KeyT'],
    label: 'T',
    description: 'automatic / manual gearbox',
    action: 'toggleAutoShift',
  },
  {
    codes: ['Digit1'],
    label: '1',
    description: 'ABS on / off (anti-lock brakes)',
    action: 'toggleAbs',
  },
  {
    codes: ['Digit2'],
    label: '2',
    description: 'TCS on / off (traction control)',
    action: 'toggleTcs',
  },
  {
    codes: ['Digit3'],
    label: '3',
    description: 'ESC on / off (stability control)',
    action: 'toggleEsc',
  },
  {
    codes: ['Digit4'],
    label: '4',
    description: 'differential: open → locked → limited slip',
    action: 'cycleDifferential',
  },
  { codes: ['KeyR'], label: 'R', description: 'reset the car', action: 'reset' },
  { codes: ['KeyP'], label: 'P', description: 'pause / resume', action: 'pause' },
  {
    codes: ['Period'],
    label: '.',
    description: 'step one frame (while paused)',
    action: 'stepFrame',
    repeat: true,
  },
  { codes: ['KeyC'], label: 'C', description: 'camera: north-up / rotating', action: 'camera' },
  {
    codes: ['Equal', 'NumpadAdd'],
    label: '+ / wheel',
    description: 'zoom in',
    action: 'zoomIn',
    repeat: true,
  },
  {
    codes: ['Minus', 'NumpadSubtract'],
    label: '− / wheel',
    description: 'zoom out',
    action: 'zoomOut',
    repeat: true,
  },
  { codes: ['KeyU'], label: 'U', description: 'speed in km/h / mph', action: 'units' },
  {
    codes: ['KeyF'],
    label: 'F',
    description: 'debug overlay: tyre forces, friction circles',
    action: 'debug',
  },
  {
    codes: ['KeyX'],
    label: 'X',
    description: 'equation inspector: the step’s formulas and numbers (pauses)',
    action: 'inspect',
  },
  {
    codes: ['KeyI'],
    label: 'I',
    description: 'input shaping on / off (ramps, steering at speed)',
    action: 'shaping',
  },
  { codes: ['KeyM'], label: 'M', description: 'engine sound on / off', action: 'sound' },
  { codes: ['KeyH'], keys: ['?'], label: 'H / ?', description: 'this help', action: 'help' },
  {
    codes: ['Escape'],
    label: 'Esc',
    description: 'close the help, the inspector',
    action: 'closeHelp',
  },
];

/** One line of the gamepad table (standard mapping button indices). */
export interface PadBinding {
  readonly label: string;
  readonly description: string;
}

/**
 * Standard-mapping button indices (https://w3c.github.io/gamepad/#remapping) used by the
 * gamepad reader.
 */
export const PAD = {
  a: 0,
  b: 1,
  x: 2,
  y: 3,
  lb: 4,
  rb: 5,
  lt: 6,
  rt: 7,
  back: 8,
  start: 9,
  dpadUp: 12,
  dpadDown: 13,
} as const;

/** Gamepad buttons that fire one-shot actions, with their standard-mapping index. */
export const PAD_ACTIONS: readonly { readonly button: number; readonly action: InputAction }[] = [
  { button: PAD.rb, action: 'shiftUp' },
  { button: PAD.lb, action: 'shiftDown' },
  { button: PAD.y, action: 'reset' },
  { button: PAD.start, action: 'pause' },
  { button: PAD.back, action: 'camera' },
  { button: PAD.x, action: 'debug' },
  { button: PAD.dpadUp, action: 'zoomIn' },
  { button: PAD.dpadDown, action: 'zoomOut' },
];

/** The gamepad's controls, for the help (the reader is in gamepad.ts). */
export const PAD_BINDINGS: readonly PadBinding[] = [
  { label: 'RT / LT', description: 'throttle / brake (analog)' },
  { label: 'left stick', description: 'steer' },
  { label: 'A', description: 'handbrake' },
  { label: 'RB / LB', description: 'shift up / down' },
  { label: 'Y', description: 'reset' },
  { label: 'Start', description: 'pause' },
  { label: 'Back', description: 'camera' },
  { label: 'X', description: 'debug overlay' },
  { label: 'D-pad ↑ / ↓', description: 'zoom' },
];
