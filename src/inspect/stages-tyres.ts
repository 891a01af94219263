/**
 * The inspector's stages of the tyres: the slip angles (lecture chapter 5), each wheel's slip
 * ratio and longitudinal force (chapter 4); the lateral forces and the Magic Formula are in
 * stages-lateral.ts.
 */
import { RL } from 'car-physics-engine/model';
import type { MomentContext } from './moment-context';
import { WHEELS } from './moment-context';
import { as, termsFor } from './terms';
import type { InspectFormula, InspectStage, InspectTerm } from './types';

/** Lecture chapter 5: the axles' slip angles from the body's velocity, yaw rate and steer. */
export function slipAnglesStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const f = T.formula;
  const x = m.x;
  const p = m.p;
  const dynamic = p.model.lateral !== 'kinematic';
  const formulas: InspectFormula[] = [];
  if (!dynamic) {
    return {
      id: 'slip-angles',
      chapter: 'high-speed-curves',
      chapterNumber: 5,
      title: 'Slip angles',
      active: false,
      note: 'Curves at a high speed are off: the car turns kinematically at r = v·sin δ / L (the body stage), so there are no slip angles and no lateral tyre forces.',
      formulas,
    };
  }
  const vx = T.step(
    'v_x',
    'v_x',
    'vLongStart',
    x.vx,
    'm/s',
    'forward velocity at the step’s start (turned by r·dt)',
  );
  const vy = T.step(
    'v_y',
    'v_y',
    'vLatStart',
    x.vy,
    'm/s',
    'leftward velocity at the step’s start (turned by r·dt)',
  );
  const r = T.chan('r', 'r', 'yawRate@prev', 'rad/s', 'yaw rate');
  const b = T.param('b', 'b', 'chassis.cgToFrontAxleM', 'm', 'CG to front axle');
  const c = T.param('c', 'c', 'chassis.cgToRearAxleM', 'm', 'CG to rear axle');
  const delta = T.chan('delta', '\\delta', 'steerAngle', 'rad', 'front wheel angle');
  const floor = T.param('v_0', 'v_0', 'tyres.slipSpeedFloorMps', 'm/s', 'slip speed floor');
  const fwx = x.vx * x.cosD + (x.vy + x.yr * p.chassis.cgToFrontAxleM) * x.sinD;
  const across = f(
    T.step(
      'v_af',
      'v_{\\perp f}',
      'vAcrossFront',
      x.frontLat,
      'm/s',
      'front axle’s velocity across its wheels',
    ),
    '-v_x * sin(delta) + (v_y + r * b) * cos(delta)',
    [vx, delta, vy, r, b],
  );
  const along = f(
    T.step(
      'v_lf',
      'v_{\\parallel f}',
      'vAlongFront',
      fwx,
      'm/s',
      'front axle’s velocity along its wheels',
    ),
    'v_x * cos(delta) + (v_y + r * b) * sin(delta)',
    [vx, delta, vy, r, b],
  );
  const acrossR = f(
    T.step(
      'v_ar',
      'v_{\\perp r}',
      'vAcrossRear',
      x.rearLat,
      'm/s',
      'rear axle’s velocity across its wheels',
    ),
    'v_y - r * c',
    [vy, r, c],
  );
  formulas.push(across, along, acrossR);
  const relax = x.relax;
  const aF0 = T.step(
    'alpha_f',
    '\\alpha_f',
    'slipAngleFrontStart',
    x.alphaF,
    'rad',
    'front slip angle at the step’s start',
  );
  const aR0 = T.step(
    'alpha_r',
    '\\alpha_r',
    'slipAngleRearStart',
    x.alphaR,
    'rad',
    'rear slip angle at the step’s start',
  );
  if (!relax) {
    formulas.push(
      f(
        aF0,
        'atan2(v_af, max(abs(v_lf), v_0))',
        [T.of(across), T.of(along), floor],
        'The angle between the wheel’s heading and its velocity (docs/model.md#errata-and-sources, erratum 5: atan2(v_y + r·b, |v_x|) − δ, in the wheel’s frame).',
      ),
      f(aR0, 'atan2(v_ar, max(abs(v_x), v_0))', [T.of(acrossR), vx, floor]),
    );
  } else {
    const lr = x.latRelax;
    const q = (i: number, sym: string, tex: string, what: string): InspectTerm =>
      T.step(sym, tex, `relax${what}`, lr[i]!, i % 2 === 0 ? '' : 's/m', what);
    formulas.push(
      f(
        aF0,
        'atan(q_cf + g_f * v_af)',
        [q(0, 'q_cf', 'q_{c,f}', 'StartFront'), q(1, 'g_f', 'g_f', 'GainFront'), T.of(across)],
        'The relaxed slip angle: tan α relaxes towards v_⊥/|v| over the relaxation length (Magic Formula tyre).',
      ),
      f(aR0, 'atan(q_cr + g_r * v_ar)', [
        q(2, 'q_cr', 'q_{c,r}', 'StartRear'),
        q(3, 'g_r', 'g_r', 'GainRear'),
        T.of(acrossR),
      ]),
    );
  }
  // End of step: the slip angle at the solved velocities (the body solve's Δv), as the step
  // reports it (the lateral force is a damper on v_⊥ with its coefficient frozen).
  const dvx = T.step(
    'dv_x',
    '\\Delta v_x',
    'dvLong',
    x.dvx,
    'm/s',
    'the body solve’s change of v_x',
  );
  const dvy = T.step(
    'dv_y',
    '\\Delta v_y',
    'dvLat',
    x.dvy,
    'm/s',
    'the body solve’s change of v_y',
  );
  const dr = T.step('dr', '\\Delta r', 'dYawRate', x.dyr, 'rad/s', 'the body solve’s change of r');
  const kF = T.step(
    'k_f',
    '\\partial\\alpha_f/\\partial v_\\perp',
    'slipAngleGainFront',
    x.daF,
    's/m',
    'front slip angle per velocity across',
  );
  const kR = T.step(
    'k_r',
    '\\partial\\alpha_r/\\partial v_\\perp',
    'slipAngleGainRear',
    x.daR,
    's/m',
    'rear slip angle per velocity across',
  );
  const aF = T.chan(
    'alpha_fn',
    "\\alpha_f'",
    'slipAngleFront',
    'rad',
    'front slip angle at the step’s end',
  );
  const aR = T.chan(
    'alpha_rn',
    "\\alpha_r'",
    'slipAngleRear',
    'rad',
    'rear slip angle at the step’s end',
  );
  if (!relax) {
    formulas.push(
      f(
        aF,
        'k_f * (v_af - sin(delta) * dv_x + cos(delta) * dv_y + b * cos(delta) * dr)',
        [kF, T.of(across), delta, dvx, dvy, b, dr],
        'k_f = α_f / v_⊥f, the secant frozen over the step.',
      ),
      f(aR, 'k_r * (v_ar + dv_y - c * dr)', [kR, T.of(acrossR), dvy, c, dr]),
    );
  } else {
    formulas.push(
      f(aF, 'alpha_f + k_f * (-sin(delta) * dv_x + cos(delta) * dv_y + b * cos(delta) * dr)', [
        aF0,
        kF,
        delta,
        dvx,
        dvy,
        b,
        dr,
      ]),
      f(aR, 'alpha_r + k_r * (dv_y - c * dr)', [aR0, kR, dvy, c, dr]),
    );
  }
  return {
    id: 'slip-angles',
    chapter: 'high-speed-curves',
    chapterNumber: 5,
    title: 'Slip angles',
    active: true,
    formulas,
  };
}

/** Lecture chapter 4: each wheel's ground speed, slip, longitudinal force and spin. */
export function wheelsStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const f = T.formula;
  const x = m.x;
  const p = m.p;
  const formulas: InspectFormula[] = [];
  const rr = T.param('R', 'r_w', 'wheels.radiusM', 'm', 'wheel radius');
  const mf = x.mfTyre;
  const circle = p.model.frictionCircle;
  if (p.model.wheels !== 'slip') {
    for (let k = 0; k < 4; k++) {
      const w = WHEELS[k]!;
      const Td = T.step(
        'T_d',
        `T_{d,${w}}`,
        `driveTorque${w}Open`,
        x.driveNm[k]!,
        'N·m',
        `drive torque, ${w}`,
      );
      const Fm = T.step(
        'F_max',
        `F_{max,${w}}`,
        `friction${w}`,
        x.frictionN[k]!,
        'N',
        `friction limit, ${w}`,
      );
      formulas.push(
        f(
          T.chan('F_x', `F_{x,${w}}`, `forceLong${w}`, 'N', `tyre force along the wheel, ${w}`),
          'min(max(T_d / R, -F_max), F_max)',
          [Td, rr, Fm],
          'A rolling wheel passes its drive force up to its friction limit (lecture, weight transfer).',
        ),
      );
    }
    return {
      id: 'wheels',
      chapter: 'slip-ratio',
      chapterNumber: 4,
      title: 'Wheels and longitudinal forces',
      active: false,
      note: 'Slip ratio is off: the wheels roll with the ground (ω = v/r) and each passes its drive force up to μ·W; the brakes act on the body.',
      formulas,
    };
  }
  const floor = T.param('v_0', 'v_0', 'tyres.slipSpeedFloorMps', 'm/s', 'slip speed floor');
  const ct = T.param('C_t', 'C_t', 'tyres.tractionStiffness', '', 'traction stiffness');
  const mu = T.param('mu', '\\mu', 'tyres.frictionCoefficient', '', 'friction coefficient');
  for (let k = 0; k < 4; k++) {
    const w = WHEELS[k]!;
    const v = T.step(
      'v',
      `v_{${w}}`,
      `groundSpeed${w}`,
      x.groundSpeed[k]!,
      'm/s',
      `contact patch speed along the wheel, ${w}`,
    );
    const om = T.step(
      'omega_s',
      `\\omega_{${w}}`,
      `omegaSolve${w}`,
      x.omegaSolve[k]!,
      'rad/s',
      `spin from the wheel solve, ${w}`,
    );
    const Fs = T.step(
      'F_s',
      `F_{x,${w}}`,
      `forceSolve${w}`,
      x.forceSolve[k]!,
      'N',
      `tyre force at the solved spin, ${w}`,
    );
    if (!mf) {
      const load = T.chan('W', `W_{${w}}`, `load${w}`, 'N', `load, ${w}`);
      const g = T.step(
        'g',
        `g_{${w}}`,
        `wheelGrip${w}`,
        m.pre.wheelGrip[k]!,
        '',
        `the surface’s friction factor, ${w}`,
      );
      const sx = f(
        T.step(
          's_x',
          `s_{x,${w}}`,
          `longDemand${w}`,
          x.aSlip[k]! * (x.omegaSolve[k]! * p.wheels.radiusM - x.groundSpeed[k]!),
          '',
          `longitudinal demand, ${w} (fraction of μ·W)`,
        ),
        'C_t / (max(abs(v), v_0) * (mu * g)) * (omega_s * R - v)',
        [ct, v, floor, mu, g, om, rr],
        'The slip ratio (ω·r − v)/max(|v|, v_0) times the traction stiffness C_t, as a fraction of μ·W (docs/model.md#errata-and-sources, errata 1, 2).',
      );
      formulas.push(sx);
      if (circle) {
        const sy = T.step(
          's_y',
          `s_{y,${w}}`,
          `latDemand${w}`,
          x.sySlip[k]!,
          '',
          `lateral demand, ${w}${x.slideOn[k] ? ' (turned towards the slide)' : ''}`,
        );
        formulas.push(
          f(
            Fs,
            'mu * g * W * s_x / max(1, sqrt(s_x * s_x + s_y * s_y))',
            [mu, g, load, T.of(sx), sy],
            'The friction circle: the demand vector (s_x, s_y) scaled back onto |s| ≤ 1, so |F| ≤ μ·W.',
          ),
        );
        const grip = T.chan('s', `\\lvert s_{${w}}\\rvert`, `grip${w}`, '', `grip demand, ${w}`);
        formulas.push(
          f(grip, 'sqrt(s_x * s_x + s_y * s_y)', [T.of(sx), sy], '> 1: the tyre slides.'),
        );
      } else {
        formulas.push(
          f(
            Fs,
            'mu * g * W * min(max(s_x, -1), 1)',
            [mu, g, load, T.of(sx)],
            'Lecture: F_long = C_t·σ·W, clamped at μ·W (docs/model.md#errata-and-sources, erratum 1).',
          ),
        );
      }
    }
    const c = T.step(
      'c_k',
      `c_{${w}}`,
      `longStiffness${w}`,
      x.longC[k]!,
      'N·s/m',
      `the body’s longitudinal stiffness through the wheel, ${w}`,
    );
    const dv = T.step(
      'dv',
      `\\Delta v_{${w}}`,
      `dGroundSpeed${w}`,
      x.dvWheel[k]!,
      'm/s',
      `change of the patch speed over the step, ${w}`,
    );
    const Fend = T.chan(
      'F_x',
      `F_{x,${w}}'`,
      `forceLong${w}`,
      'N',
      `tyre force along the wheel, ${w}`,
    );
    const pair = x.pairOn[k < RL ? 0 : 1] !== 0;
    if (!pair && !x.centreHeld) {
      formulas.push(
        f(
          Fend,
          'F_s - c_k * dv',
          [Fs, c, dv],
          'The force at the step’s end, linearised in the solved change of the patch speed.',
        ),
      );
      const resp = T.step(
        'q',
        `q_{${w}}`,
        `spinResponse${w}`,
        x.wheelResp[k]!,
        '1/m',
        `spin response to the patch speed, ${w}`,
      );
      formulas.push(
        f(
          T.chan('omega', `\\omega_{${w}}'`, `wheelOmega${w}`, 'rad/s', `wheel spin, ${w}`),
          'omega_s + q * dv',
          [om, resp, dv],
        ),
      );
    }
    const vEnd = f(
      T.step(
        'v_n',
        `v_{${w}}'`,
        `groundSpeedEnd${w}`,
        x.groundSpeed[k]! + x.dvWheel[k]!,
        'm/s',
        `patch speed at the step’s end, ${w}`,
      ),
      'v + dv',
      [v, dv],
    );
    formulas.push(
      vEnd,
      f(
        T.chan('sigma', `\\sigma_{${w}}`, `slipRatio${w}`, '', `slip ratio, ${w}`),
        '(omega * R - v_n) / max(abs(v_n), v_0)',
        [
          as(
            T.chan('omega', `\\omega_{${w}}'`, `wheelOmega${w}`, 'rad/s', `wheel spin, ${w}`),
            'omega',
            `\\omega_{${w}}'`,
          ),
          rr,
          T.of(vEnd),
          floor,
        ],
        'Lecture: σ = (ω·r − v)/|v|, with the floor v_0 below which the slip ratio stays finite.',
      ),
    );
  }
  return {
    id: 'wheels',
    chapter: 'slip-ratio',
    chapterNumber: 4,
    title: 'Wheels: slip ratio and longitudinal forces',
    active: true,
    formulas,
  };
}
