/**
 * The HUD's switch chips, what they say: the model switches (one per chapter of the lecture),
 * then the view settings, each with a long label and a short one for a phone, and whether it
 * is on. The HUD (./hud) lays them out and draws them.
 */
import type { HudInfo } from './hud-types';

/** One switch chip: a stable name, its label (long and short), and whether it is on. */
export interface Chip {
  name: string;
  text: string;
  on: boolean;
  group: 0 | 1;
}

/** The chips of a HUD info: the model switches, then the view settings. */
export function chipList(info: HudInfo, short: boolean): Chip[] {
  const m = info.model;
  const c = (name: string, long: string, brief: string, on: boolean, group: 0 | 1): Chip => ({
    name,
    text: short ? brief : long,
    on,
    group,
  });
  const lateral =
    m.lateral === 'blend'
      ? ['blended cornering', 'blend']
      : m.lateral === 'dynamic'
        ? ['slip-angle cornering', 'slip angles']
        : ['kinematic cornering', 'kinematic'];
  return [
    c(
      'drive',
      m.drive === 'engine' ? 'engine + gearbox' : 'constant drive force',
      m.drive === 'engine' ? 'engine' : 'const. force',
      true,
      0,
    ),
    c(
      'wheels',
      m.wheels === 'slip' ? 'wheel spin + slip ratio' : 'rolling wheels',
      m.wheels === 'slip' ? 'slip ratio' : 'rolling',
      true,
      0,
    ),
    c(
      'brakes',
      m.brakes === 'torque' ? 'brake torque' : 'constant brake force',
      m.brakes === 'torque' ? 'brake torque' : 'const. brake',
      true,
      0,
    ),
    c('weightTransfer', 'weight transfer', 'weight', m.weightTransfer, 0),
    c('lateral', lateral[0]!, lateral[1]!, true, 0),
    c('drag', 'drag', 'drag', m.drag, 0),
    c('rollingResistance', 'rolling resistance', 'rolling res.', m.rollingResistance, 0),
    c('frictionCircle', 'friction circle', 'circle', m.frictionCircle, 0),
    c(
      'tyre',
      m.tyre === 'magicFormula' ? 'Magic Formula tyre' : 'lecture tyre',
      m.tyre === 'magicFormula' ? 'MF tyre' : 'lecture tyre',
      true,
      0,
    ),
    c(
      'shaping',
      info.shaping ? 'input shaping on' : 'input shaping off',
      'shaping',
      info.shaping,
      1,
    ),
    c(
      'camera',
      info.camera === 'northUp' ? 'camera north-up' : 'camera rotating',
      info.camera === 'northUp' ? 'north-up' : 'rotating',
      true,
      1,
    ),
    c('sound', info.sound ? 'sound on' : 'sound off (M)', 'sound', info.sound, 1),
    c(
      'gamepad',
      info.gamepad ? `gamepad: ${info.gamepad.slice(0, 28)}` : 'no gamepad',
      info.gamepad ? 'gamepad' : 'no pad',
      !!info.gamepad,
      1,
    ),
  ];
}
