/**
 * The inspector's stages of the tyres across the wheel: the lateral forces and the friction
 * circle (lecture chapters 5 and 6), and the Magic Formula's coefficients (chapter 7).
 */
import { mfPureForceN, RL } from 'car-physics-engine/model';
import type { MomentContext } from './moment-context';
import { WHEELS } from './moment-context';
import { termsFor } from './terms';
import type { InspectFormula, InspectStage } from './types';

/** Lecture chapters 5 and 6: lateral forces as F_y = −K·α, K limited by the friction circle. */
export function lateralStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const f = T.formula;
  const x = m.x;
  const p = m.p;
  const formulas: InspectFormula[] = [];
  if (!x.dynamic) {
    return {
      id: 'lateral',
      chapter: 'high-speed-curves',
      chapterNumber: 5,
      title: 'Lateral forces',
      active: false,
      note: 'Curves at a high speed are off: no lateral tyre forces; the kinematic turn sets the yaw rate (the body stage).',
      formulas,
    };
  }
  const share = T.step(
    'phi',
    '\\varphi',
    'dynamicShare',
    x.share,
    '',
    'the dynamic share of the blend (1 outside it)',
  );
  for (let k = 0; k < 4; k++) {
    const w = WHEELS[k]!;
    const front = k < RL;
    const K = T.step(
      'K',
      `K_{${w}}`,
      `latStiffness${w}`,
      x.latK[k]!,
      'N/rad',
      `lateral secant stiffness, ${w}`,
    );
    if (!x.mfTyre) {
      const ca = T.param(
        'C_a',
        `C_{\\alpha,${front ? 'f' : 'r'}}`,
        front ? 'tyres.corneringStiffnessFront' : 'tyres.corneringStiffnessRear',
        '1/rad',
        'cornering stiffness per newton of load',
      );
      const load = T.chan('W', `W_{${w}}`, `load${w}`, 'N', `load, ${w}`);
      const grip = T.chan('s', `\\lvert s_{${w}}\\rvert`, `grip${w}`, '', `grip demand, ${w}`);
      const slide = x.slideOn[k] !== 0;
      const rho = T.step(
        'rho',
        `\\rho_{${w}}`,
        `slideRatio${w}`,
        x.slideRatio[k]!,
        '',
        `the slide’s share of the demand, ${w}`,
      );
      formulas.push(
        f(
          K,
          slide ? 'phi * C_a * W / max(1, s) * rho' : 'phi * C_a * W / max(1, s)',
          slide ? [share, ca, load, grip, rho] : [share, ca, load, grip],
          'Lecture: F_lat = C_a·α·W, saturating: K = C_a·W / max(1, |s|) keeps |F| on the friction circle.',
        ),
      );
    } else {
      const gy = T.step(
        'G_y',
        `G_{y,${w}}`,
        `mfLatSecant${w}`,
        x.latSecant[k]!,
        'N/rad',
        `Magic Formula lateral secant, ${w}`,
      );
      formulas.push(
        f(
          K,
          'phi * G_y',
          [share, gy],
          'The Magic Formula’s combined-slip secant F_y/α at the start of the step.',
        ),
      );
    }
    const a = T.chan(
      'alpha',
      `\\alpha_${front ? 'f' : 'r'}'`,
      front ? 'slipAngleFront' : 'slipAngleRear',
      'rad',
      'slip angle at the step’s end',
    );
    const Fy = T.chan(
      'F_y',
      `F_{y,${w}}`,
      `forceLat${w}`,
      'N',
      `tyre force across the wheel, ${w}`,
    );
    if (!x.relax) {
      formulas.push(
        f(
          Fy,
          '-K * alpha',
          [K, a],
          'Lecture eq. for the lateral force, F_lat = −C_a·α, at the end-of-step slip angle.',
        ),
      );
    } else {
      const cd = T.step(
        'c_d',
        `c_{d,${front ? 'f' : 'r'}}`,
        front ? 'carcassDampingFront' : 'carcassDampingRear',
        x.latRelax[front ? 4 : 5]!,
        'N·s/m',
        'the carcass’s low-speed damping',
      );
      const vA = T.step(
        'v_a',
        `v_{\\perp}'`,
        front ? 'vAcrossFrontEnd' : 'vAcrossRearEnd',
        front
          ? x.frontLat - x.sinD * x.dvx + x.cosD * x.dvy + p.chassis.cgToFrontAxleM * x.cosD * x.dyr
          : x.rearLat + x.dvy - p.chassis.cgToRearAxleM * x.dyr,
        'm/s',
        'velocity across the axle at the step’s end',
      );
      formulas.push(f(Fy, '-K * alpha - 0.5 * c_d * v_a', [K, a, cd, vA]));
    }
  }
  return {
    id: 'lateral',
    chapter: p.model.frictionCircle ? 'friction-circle' : 'high-speed-curves',
    chapterNumber: p.model.frictionCircle ? 6 : 5,
    title: 'Lateral forces and the friction circle',
    active: true,
    ...(p.model.frictionCircle
      ? {}
      : {
          note: 'The friction circle is off: the lateral force saturates at μ·W on its own, independent of the longitudinal one.',
        }),
    formulas,
  };
}

/** Lecture chapter 7 (beyond the lecture): the Magic Formula's B, C, D, E at each wheel. */
export function magicFormulaStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const f = T.formula;
  const p = m.p;
  const formulas: InspectFormula[] = [];
  const on = p.model.tyre === 'magicFormula';
  if (on) {
    const B = T.param('B', 'B_x', 'tyres.mfLongB', '', 'stiffness factor');
    const C = T.param('C', 'C_x', 'tyres.mfLongC', '', 'shape factor');
    const E = T.param('E', 'E_x', 'tyres.mfLongE', '', 'curvature factor');
    for (let k = 0; k < 4; k++) {
      const w = WHEELS[k]!;
      const D = T.step(
        'D',
        `D_{${w}}`,
        `friction${w}`,
        m.x.frictionN[k]!,
        'N',
        `peak force μ(F_z)·F_z, ${w}`,
      );
      const kap = T.chan('kappa', `\\kappa_{${w}}`, `slipRatio${w}`, '', `slip ratio, ${w}`);
      const t = p.tyres;
      const pure = mfPureForceN(
        m.cfg.mfLong,
        t.frictionCoefficient * m.pre.wheelGrip[k]!,
        t.loadSensitivity,
        t.nominalLoadN,
        m.post.wheelLoadN[k]!,
        m.channel(`slipRatio${w}`),
      );
      formulas.push(
        f(
          T.step(
            'F_x0',
            `F_{x0,${w}}`,
            `mfPureLong${w}`,
            pure,
            'N',
            `the pure-slip curve at this slip, ${w}`,
          ),
          'D * sin(C * atan(B * kappa - E * (B * kappa - atan(B * kappa))))',
          [D, C, B, kap, E],
          'Pacejka’s Magic Formula at the wheel’s slip ratio, before combined slip shares the friction with the lateral force.',
        ),
      );
    }
  }
  return {
    id: 'magic-formula',
    chapter: 'magic-formula',
    chapterNumber: 7,
    title: 'Magic Formula tyre',
    active: on,
    ...(on
      ? {}
      : {
          note: 'The Magic Formula tyre is off: the lecture’s linear tyre saturating at μ·W is used.',
        }),
    formulas,
  };
}
