/**
 * The inspector's stages of the brakes (lecture chapter 1's constant force, or torques on the
 * wheels) and of what the driver's aids changed.
 */
import { RL } from 'car-physics-engine/model';
import type { MomentContext } from './moment-context';
import { WHEELS } from './moment-context';
import { driveChanges } from './stages-drive';
import { termsFor } from './terms';
import type { InspectFormula, InspectStage, InspectTerm } from './types';

/** The brakes: torque on the wheels by the front bias, or chapter 1's constant force on the body. */
export function brakesStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const f = T.formula;
  const p = m.p;
  const formulas: InspectFormula[] = [];
  const br = T.chan('beta', '\\beta', 'brake', '', 'brake pedal');
  const torque = p.model.brakes === 'torque';
  if (torque) {
    const tmax = T.param(
      'T_b',
      'T_{b,max}',
      'brakes.maxTorqueNm',
      'N·m',
      'brake torque at full pedal',
    );
    const bias = T.param('f_b', 'f_b', 'brakes.frontBias', '', 'front bias');
    const hb = T.chan('h', 'h', 'handbrake', '', 'handbrake');
    const thb = T.param('T_h', 'T_{hb}', 'brakes.handbrakeTorqueNm', 'N·m', 'handbrake torque');
    for (let k = 0; k < 4; k++) {
      const w = WHEELS[k]!;
      const res = m.x.aids
        ? T.step(
            'T_bk',
            `T_{b,${w}}`,
            `brakeRequest${w}`,
            requested(m, k),
            'N·m',
            `brake torque asked, ${w}`,
          )
        : T.chan('T_bk', `T_{b,${w}}`, `brakeTorque${w}`, 'N·m', `brake torque, ${w}`);
      formulas.push(
        k < RL
          ? f(
              res,
              '0.5 * beta * T_b * f_b',
              [br, tmax, bias],
              'Half of the front axle’s share on each front wheel.',
            )
          : f(
              res,
              '0.5 * beta * T_b * (1 - f_b) + 0.5 * h * T_h',
              [br, tmax, bias, hb, thb],
              'The rear axle’s share, plus the handbrake on the rear wheels.',
            ),
      );
    }
  } else {
    const fb = T.param(
      'F_b',
      'F_{brake}',
      'brakes.constantForceN',
      'N',
      'brake force at full pedal',
    );
    formulas.push(
      f(
        T.step(
          'F_bk',
          'F_b',
          'bodyBrakeRequest',
          m.p.brakes.constantForceN * m.channel('brake'),
          'N',
          'brake force on the body',
        ),
        'beta * F_b',
        [br, fb],
        'Lecture eq. 2: F_braking = −u_b·C_braking, on the body; it stops the car at 0 (erratum 10).',
      ),
    );
  }
  return {
    id: 'brakes',
    chapter: 'basic',
    chapterNumber: 1,
    title: 'Brakes',
    active: true,
    ...(torque
      ? {}
      : {
          note: 'Brakes as a constant force on the body (lecture chapter 1), not as torques on the wheels.',
        }),
    formulas,
  };
}

/** The brake torque the driver asked of wheel k (the step's arithmetic of torques.ts). */
function requested(m: MomentContext, k: number): number {
  const b = m.p.brakes;
  const brake = m.channel('brake');
  const hb = m.channel('handbrake');
  return k < RL
    ? 0.5 * brake * b.maxTorqueNm * b.frontBias
    : 0.5 * brake * b.maxTorqueNm * (1 - b.frontBias) + 0.5 * hb * b.handbrakeTorqueNm;
}

/** Beyond the lecture: what ABS, traction and stability control did to the wheels' torques. */
export function aidsStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const f = T.formula;
  const on = m.x.aids;
  const formulas: InspectFormula[] = [];
  if (on && m.p.model.brakes === 'torque') {
    for (let k = 0; k < 4; k++) {
      const w = WHEELS[k]!;
      const asked = T.step(
        'T_req',
        `T_{b,${w}}^{asked}`,
        `brakeRequest${w}`,
        requested(m, k),
        'N·m',
        `brake torque asked, ${w}`,
      );
      const got = T.chan(
        'T_b',
        `T_{b,${w}}`,
        `brakeTorque${w}`,
        'N·m',
        `brake torque after the aids, ${w}`,
      );
      formulas.push(
        f(
          T.step(
            'dT',
            `\\Delta T_{b,${w}}`,
            `brakeByAids${w}`,
            m.post.brakeTorqueNm[k]! - requested(m, k),
            'N·m',
            `brake torque the aids added (−: released), ${w}`,
          ),
          'T_b - T_req',
          [got, asked],
        ),
      );
    }
  }
  if (on) {
    const Tgot = T.step(
      'T_d',
      'T_{drive}',
      'wheelTorque',
      m.x.wheelTorque,
      'N·m',
      'drive torque after traction control, in total',
    );
    const rr = T.param('R', 'r_w', 'wheels.radiusM', 'm', 'wheel radius');
    formulas.push(
      f(
        T.chan('F_d', 'F_{drive}', 'driveForce', 'N', 'drive force before the grip limit'),
        'T_d / R',
        [Tgot, rr],
      ),
    );
    if (!(m.x.axleDiff || m.x.centreDiff || m.x.spinning)) formulas.push(...driveChanges(m));
  }
  const act = (name: string, tex: string): InspectTerm =>
    T.chan('a', tex, name, '', `how much it acts, 0…1`);
  if (on) {
    const a = m.p.aids;
    if (a.abs)
      formulas.push(
        f(
          T.step('A', 'ABS', 'abs', m.channel('absActive'), '', 'ABS acting'),
          'a',
          [act('absActive', 'a_{ABS}')],
          'ABS releases a wheel’s brake when its slip ratio passes the target, before it locks.',
        ),
      );
    if (a.tcs)
      formulas.push(
        f(
          T.step('A', 'TCS', 'tcs', m.channel('tcsActive'), '', 'traction control acting'),
          'a',
          [act('tcsActive', 'a_{TCS}')],
          'Traction control takes drive torque off a spinning wheel.',
        ),
      );
    if (a.esc)
      formulas.push(
        f(
          T.step('A', 'ESC', 'esc', m.channel('escActive'), '', 'stability control acting'),
          'a',
          [act('escActive', 'a_{ESC}')],
          'Stability control brakes one wheel to turn the car towards the yaw rate the driver asks.',
        ),
      );
  }
  return {
    id: 'aids',
    chapter: 'aids',
    chapterNumber: 9,
    title: 'Driver’s aids',
    active: on,
    ...(on
      ? {}
      : {
          note: 'No aid is on (or the wheels roll without slip): the torques go to the wheels as asked.',
        }),
    formulas,
  };
}
