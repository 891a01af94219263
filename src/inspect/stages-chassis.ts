/**
 * The inspector's stages of the chassis: the wheel loads (weight transfer), each tyre's friction
 * limit, drag and rolling resistance, and the body's sums (F = m·a, M = I·ψ̈) with the new
 * velocities, yaw rate and pose.
 */
import { GRAVITY_MPS2, loadSensitiveMu, RL } from 'car-physics-engine/model';
import type { MomentContext } from './moment-context';
import { WHEELS } from './moment-context';
import { derived } from './formula';
import { as, termsFor } from './terms';
import type { InspectFormula, InspectStage, InspectTerm } from './types';

/** Lecture chapter 2 (weight transfer): the static and transferred loads of each wheel. */
export function loadsStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const f = T.formula;
  const on = m.p.model.weightTransfer;
  const mass = T.param('m', 'm', 'chassis.massKg', 'kg', 'mass');
  const g = T.konst('g', 'g', 'gravity', GRAVITY_MPS2, 'm/s²', 'gravity');
  const b = T.param('b', 'b', 'chassis.cgToFrontAxleM', 'm', 'CG to front axle');
  const c = T.param('c', 'c', 'chassis.cgToRearAxleM', 'm', 'CG to rear axle');
  const W = f(T.step('W', 'W', 'weight', m.cfg.weightN, 'N', 'weight'), 'm * g', [mass, g]);
  const L = f(T.step('L', 'L', 'wheelbase', m.cfg.wheelbaseM, 'm', 'wheelbase'), 'b + c', [b, c]);
  const formulas: InspectFormula[] = [W, L];
  const loadF = T.chan('W_f', 'W_f', 'loadFront', 'N', 'front axle load');
  const loadR = T.chan('W_r', 'W_r', 'loadRear', 'N', 'rear axle load');
  const wheel = (k: number): InspectTerm =>
    T.chan(`W_${WHEELS[k]}`, `W_{${WHEELS[k]}}`, `load${WHEELS[k]}`, 'N', `load, ${WHEELS[k]}`);
  if (!on) {
    formulas.push(
      f(loadF, 'W * c / L', [T.of(W), c, T.of(L)], 'Lecture eq. 7: the static front axle load.'),
      f(loadR, 'W * b / L', [T.of(W), b, T.of(L)], 'Lecture eq. 8: the static rear axle load.'),
    );
    for (let k = 0; k < 4; k++) {
      const axle = k < RL ? as(loadF, 'W_a', 'W_{axle}') : as(loadR, 'W_a', 'W_{axle}');
      formulas.push(f(wheel(k), 'W_a / 2', [axle]));
    }
    return {
      id: 'loads',
      chapter: 'weight-transfer',
      chapterNumber: 2,
      title: 'Wheel loads',
      active: false,
      note: 'Weight transfer is off: every wheel carries its static share, whatever the car does.',
      formulas,
    };
  }
  const h = T.param('h', 'h', 'chassis.cgHeightM', 'm', 'CG height');
  const t = T.param('t', 't', 'chassis.trackWidthM', 'm', 'track width');
  const ax = T.chan(
    'a_x',
    'a_x',
    'accelLong@prev',
    'm/s²',
    'forward acceleration of the last step',
  );
  const ay = T.chan(
    'a_y',
    'a_y',
    'accelLat@prev',
    'm/s²',
    'leftward acceleration of the last step',
  );
  const Wf = f(
    loadF,
    'min(max(c / L * W - h / L * m * a_x, 0), W)',
    [c, T.of(L), T.of(W), h, mass, ax],
    'Lecture eq. 9, with the previous step’s acceleration (docs/model.md#errata-and-sources, erratum 9); kept in [0, W].',
  );
  const Wr = f(loadR, 'W - W_f', [T.of(W), T.of(Wf)], 'Lecture eq. 10: the rest of the weight.');
  const lam = f(
    T.step(
      'lambda',
      '\\lambda',
      'lateralTransfer',
      (m.pre.accelLatMps2 * m.p.chassis.cgHeightM) / (GRAVITY_MPS2 * m.p.chassis.trackWidthM),
      '',
      'share moved to the right',
    ),
    'a_y * h / (g * t)',
    [ay, h, g, t],
    'The roll moment m·a_y·h carried by the track t: this share of each axle’s load moves to the outer (right, for a left turn) wheel.',
  );
  formulas.push(Wf, Wr, lam);
  for (const [axle, k] of [
    [Wf, 0],
    [Wr, 2],
  ] as const) {
    const Wa = as(T.of(axle), 'W_a', k === 0 ? 'W_f' : 'W_r');
    const left = f(wheel(k), 'min(max(W_a * (0.5 - lambda), 0), W_a)', [Wa, T.of(lam)]);
    const right = f(wheel(k + 1), 'W_a - W_L', [Wa, as(T.of(left), 'W_L', `W_{${WHEELS[k]}}`)]);
    formulas.push(left, right);
  }
  return {
    id: 'loads',
    chapter: 'weight-transfer',
    chapterNumber: 2,
    title: 'Wheel loads',
    active: true,
    formulas,
  };
}

/** Each tyre's friction limit at its load: μ·W, or μ(F_z)·F_z on the Magic Formula tyre. */
export function frictionStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const mf = m.p.model.tyre === 'magicFormula';
  const mu = T.param('mu', '\\mu', 'tyres.frictionCoefficient', '', 'friction coefficient');
  const formulas: InspectFormula[] = [];
  for (let k = 0; k < 4; k++) {
    const w = WHEELS[k]!;
    const load = T.chan('W', `W_{${w}}`, `load${w}`, 'N', `load, ${w}`);
    const res = T.step(
      'F_max',
      `F_{max,${w}}`,
      `friction${w}`,
      m.x.frictionN[k]!,
      'N',
      `friction limit, ${w}`,
    );
    const g = T.step(
      'g',
      `g_{${w}}`,
      `wheelGrip${w}`,
      m.pre.wheelGrip[k]!,
      '',
      `the surface’s friction factor under the wheel, ${w}`,
    );
    if (!mf) {
      formulas.push(
        T.formula(
          res,
          'mu * g * W',
          [mu, g, load],
          'What the tyre can transmit in any direction: the road’s μ times the surface factor under the wheel.',
        ),
      );
    } else {
      const ks = T.param('k_s', 'k_s', 'tyres.loadSensitivity', '', 'load sensitivity');
      const z0 = T.param('F_0', 'F_{z0}', 'tyres.nominalLoadN', 'N', 'nominal load');
      formulas.push(
        T.formula(
          res,
          'mu * g * max(1 - k_s * (W - F_0) / F_0, 0.2) * W',
          [mu, g, ks, load, z0],
          'Load sensitivity: μ(F_z) = μ·(1 − k_s·(F_z − F_z0)/F_z0), at least 0.2·μ; D = μ(F_z)·F_z is the Magic Formula’s peak.',
        ),
      );
    }
  }
  void loadSensitiveMu;
  return {
    id: 'friction',
    chapter: mf ? 'magic-formula' : 'weight-transfer',
    chapterNumber: mf ? 7 : 2,
    title: 'Friction limits',
    active: true,
    formulas,
  };
}

/** Lecture chapter 1: drag and rolling resistance on the start-of-step velocity. */
export function resistanceStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const f = T.formula;
  const vx = T.step(
    'v_x',
    'v_x',
    'vLongStart',
    m.x.vx,
    'm/s',
    'forward velocity at the step’s start (turned by r·dt)',
  );
  const vy = T.step(
    'v_y',
    'v_y',
    'vLatStart',
    m.x.vy,
    'm/s',
    'leftward velocity at the step’s start (turned by r·dt)',
  );
  const speed = f(
    T.step(
      'v',
      '\\lvert v \\rvert',
      'speedStart',
      Math.sqrt(m.x.vx * m.x.vx + m.x.vy * m.x.vy),
      'm/s',
      'speed',
    ),
    'sqrt(v_x * v_x + v_y * v_y)',
    [vx, vy],
  );
  const formulas: InspectFormula[] = [speed];
  const dragOn = m.p.model.drag;
  const rollOn = m.p.model.rollingResistance;
  const drag = T.chan('F_drag', 'F_{drag}', 'dragForce', 'N', 'drag along the body');
  const roll = T.chan('F_rr', 'F_{rr}', 'rollingForce', 'N', 'rolling resistance');
  if (dragOn) {
    const cd = T.param('C_d', 'C_{drag}', 'aero.dragCoefficient', 'kg/m', 'drag constant');
    formulas.push(
      f(
        drag,
        '-C_d * v_x * v',
        [cd, vx, T.of(speed)],
        'Lecture eq. 3: F_drag = −C_drag·v·|v|, along the body.',
      ),
      f(
        T.step('F_dy', 'F_{drag,y}', 'dragLat', m.x.dragY, 'N', 'drag across the body'),
        '-C_d * v_y * v',
        [cd, vy, T.of(speed)],
      ),
    );
  }
  if (rollOn) {
    const crr = T.param(
      'C_rr',
      'C_{rr}',
      'aero.rollingResistance',
      'kg/s',
      'rolling resistance constant',
    );
    formulas.push(f(roll, '-C_rr * v_x', [crr, vx], 'Lecture eq. 4: F_rr = −C_rr·v.'));
  }
  return {
    id: 'resistance',
    chapter: 'basic',
    chapterNumber: 1,
    title: 'Drag and rolling resistance',
    active: dragOn || rollOn,
    ...(dragOn && rollOn
      ? {}
      : {
          note: `${dragOn ? '' : 'Drag is off (0). '}${rollOn ? '' : 'Rolling resistance is off (0).'}`.trim(),
        }),
    formulas,
  };
}

/**
 * The body's sums (lecture chapter 1, F = m·a; chapter 5 for the yaw): the end-of-step tyre
 * forces turned into the body frame, drag, rolling resistance and the blend's pull, over the
 * mass and the yaw inertia; then the new velocities (the rest of the step's turn of the body
 * frame applied exactly) and the pose.
 */
export function bodyStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const f = T.formula;
  const x = m.x;
  const p = m.p;
  const dynamic = p.model.lateral !== 'kinematic';
  const mass = T.param('m', 'm', 'chassis.massKg', 'kg', 'mass');
  const dt = T.step('dt', '\\Delta t', 'dt', m.dtS, 's', 'step length');
  const delta = T.chan('delta', '\\delta', 'steerAngle', 'rad', 'front wheel angle');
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
  const r0 = T.chan('r', 'r', 'yawRate@prev', 'rad/s', 'yaw rate at the step’s start');
  const formulas: InspectFormula[] = [];
  const vxp = T.chan(
    'v_xp',
    'v_x^{prev}',
    'vLong@prev',
    'm/s',
    'forward velocity of the last step',
  );
  const vyp = T.chan(
    'v_yp',
    'v_y^{prev}',
    'vLat@prev',
    'm/s',
    'leftward velocity of the last step',
  );
  if (dynamic) {
    formulas.push(
      f(
        vx,
        'v_xp * cos(r * dt) + v_yp * sin(r * dt)',
        [vxp, r0, dt, vyp],
        'The body frame turns by r·dt over the step (the ω×v term), applied first as an exact rotation, so |v| is kept.',
      ),
      f(vy, '-v_xp * sin(r * dt) + v_yp * cos(r * dt)', [vxp, r0, dt, vyp]),
    );
  }
  const fx: InspectTerm[] = [];
  const fy: InspectTerm[] = [];
  for (let k = 0; k < 4; k++) {
    const w = WHEELS[k]!;
    fx.push(
      T.chan(`Fx_${w}`, `F_{x,${w}}`, `forceLong${w}`, 'N', `tyre force along the wheel, ${w}`),
    );
    fy.push(
      T.chan(`Fy_${w}`, `F_{y,${w}}`, `forceLat${w}`, 'N', `tyre force across the wheel, ${w}`),
    );
  }
  const drag = T.chan('F_drag', 'F_{drag}', 'dragForce', 'N', 'drag along the body');
  const roll = T.chan('F_rr', 'F_{rr}', 'rollingForce', 'N', 'rolling resistance');
  const dragY = T.step('F_dy', 'F_{drag,y}', 'dragLat', x.dragY, 'N', 'drag across the body');
  const b = T.param('b', 'b', 'chassis.cgToFrontAxleM', 'm', 'CG to front axle');
  const c = T.param('c', 'c', 'chassis.cgToRearAxleM', 'm', 'CG to rear axle');
  const half = T.step('t_h', 't/2', 'halfTrack', p.chassis.trackWidthM / 2, 'm', 'half the track');
  const sumX =
    'Fx_FL * cos(delta) - Fy_FL * sin(delta) + Fx_FR * cos(delta) - Fy_FR * sin(delta) + Fx_RL + Fx_RR';
  const sumY =
    'Fx_FL * sin(delta) + Fy_FL * cos(delta) + Fx_FR * sin(delta) + Fy_FR * cos(delta) + Fy_RL + Fy_RR';
  // Body-frame force of each wheel: F_x,body = F_x·cos δ − F_y·sin δ, F_y,body = F_x·sin δ + F_y·cos δ.
  const bodyX = (k: number): string =>
    k < RL ? `(Fx_${WHEELS[k]} * cos(delta) - Fy_${WHEELS[k]} * sin(delta))` : `Fx_${WHEELS[k]}`;
  const bodyY = (k: number): string =>
    k < RL ? `(Fx_${WHEELS[k]} * sin(delta) + Fy_${WHEELS[k]} * cos(delta))` : `Fy_${WHEELS[k]}`;
  const leverX = ['b', 'b', '(-c)', '(-c)'];
  const leverY = ['t_h', '(-t_h)', 't_h', '(-t_h)'];
  const moment = [0, 1, 2, 3]
    .map((k) => `${leverX[k]} * ${bodyY(k)} - ${leverY[k]} * ${bodyX(k)}`)
    .join(' + ');

  // The blend's kinematic pull across the axles, at its end-of-step errors (lateral.ts).
  const pullOn = dynamic && (x.pullF !== 0 || x.pullR !== 0);
  const pullTerms: InspectTerm[] = [];
  let pullY = '';
  let pullM = '';
  if (pullOn) {
    const eF = x.errF + x.dvy + p.chassis.cgToFrontAxleM * x.dyr;
    const eR = x.errR + x.dvy - p.chassis.cgToRearAxleM * x.dyr;
    pullTerms.push(
      T.step(
        'k_pf',
        'k_{pull,f}',
        'pullFront',
        x.pullF,
        'N·s/m',
        'the blend’s pull at the front axle',
      ),
      T.step(
        'k_pr',
        'k_{pull,r}',
        'pullRear',
        x.pullR,
        'N·s/m',
        'the blend’s pull at the rear axle',
      ),
      T.step(
        'e_f',
        'e_f',
        'pullErrorFront',
        eF,
        'm/s',
        'front axle’s error from the kinematic turn, end of step',
      ),
      T.step(
        'e_r',
        'e_r',
        'pullErrorRear',
        eR,
        'm/s',
        'rear axle’s error from the kinematic turn, end of step',
      ),
    );
    pullY = ' - (k_pf * e_f + k_pr * e_r)';
    pullM = ' - (k_pf * b * e_f - k_pr * c * e_r)';
  }

  const ax = T.chan('a_x', 'a_x', 'accelLong', 'm/s²', 'forward acceleration');
  const ay = T.chan('a_y', 'a_y', 'accelLat', 'm/s²', 'leftward acceleration');
  const body = x.bodyBrakeN;
  const vxEnd = x.vx + x.dvx;
  const dvBrake = (body * m.dtS) / p.chassis.massKg;
  const stopped = body > 0 && vxEnd <= dvBrake && vxEnd >= -dvBrake;
  const FxF = derived(
    T.step('F_x', '\\Sigma F_x', 'forceBodyX', 0, 'N', 'sum of the forces along the body'),
    `${sumX} + F_drag + F_rr`,
    [...fx, ...fy, delta, drag, roll],
    'The end-of-step tyre forces (the body solve is implicit: m·Δv/Δt equals the forces at the step’s end), drag and rolling resistance.',
  );
  formulas.push(FxF);
  if (stopped) {
    formulas.push(
      f(
        ax,
        '-v_x / dt',
        [vx, dt],
        'The body brake (Coulomb friction) stops the car within this step, at 0: it never pushes it backwards (erratum 10).',
      ),
    );
  } else if (body > 0) {
    const Fb = T.step('F_b', 'F_b', 'bodyBrake', body, 'N', 'brake force on the body');
    const sgn = vxEnd > 0 ? 'F_x - F_b' : 'F_x + F_b';
    formulas.push(
      f(
        ax,
        `(${sgn}) / m`,
        [T.of(FxF), Fb, mass],
        'Newton’s second law along the body; the body brake opposes the motion (lecture eq. 5).',
      ),
    );
  } else {
    formulas.push(
      f(
        ax,
        'F_x / m',
        [T.of(FxF), mass],
        'Newton’s second law along the body (lecture eq. 5: a = F/m).',
      ),
    );
  }
  const rEnd = T.chan('r_n', "r'", 'yawRate', 'rad/s', 'yaw rate at the step’s end');
  if (dynamic) {
    const iz = T.param('I_z', 'I_z', 'chassis.yawInertiaKgM2', 'kg·m²', 'yaw inertia');
    const FyF = derived(
      T.step('F_y', '\\Sigma F_y', 'forceBodyY', 0, 'N', 'sum of the forces across the body'),
      `${sumY} + F_dy${pullY}`,
      [...fx, ...fy, delta, dragY, ...pullTerms],
    );
    const MzF = derived(
      T.step('M_z', 'M_z', 'yawMoment', 0, 'N·m', 'yaw moment about the CG'),
      `${moment}${pullM}`,
      [...fx, ...fy, delta, b, c, half, ...pullTerms],
      'τ = x·F_y − y·F_x at each contact patch (docs/model.md#errata-and-sources, erratum 6).',
    );
    const fromForces = derived(
      T.step(
        'psi_ddf',
        '\\ddot\\psi_{F}',
        'yawAccelFromForces',
        0,
        'rad/s²',
        'yaw acceleration from the wheel-by-wheel moment',
      ),
      'M_z / I_z',
      [T.of(MzF), iz],
      'Lecture: the angular acceleration is the torque over the inertia.',
    );
    const solved = x.dyr / m.dtS;
    const gap = fromForces.result.value - solved;
    const yawAcc = T.step(
      'psi_dd',
      '\\ddot\\psi',
      'yawAccel',
      solved,
      'rad/s²',
      'yaw acceleration of the body solve',
    );
    formulas.push(
      FyF,
      f(ay, 'F_y / m', [T.of(FyF), mass]),
      MzF,
      fromForces,
      f(
        rEnd,
        'r + psi_dd * dt',
        [r0, yawAcc, dt],
        `The body solve’s ψ̈ differs from M_z/I_z above by ${Math.abs(gap) < 5e-4 ? 'less than 0.0005' : gap.toPrecision(2)} rad/s²: it takes each axle’s lateral stiffness at the axle’s centre, so the left and right tyres’ different loads (and forces) have no track lever in its linearisation.`,
      ),
    );
    const vxN = T.chan('v_xn', "v_x'", 'vLong', 'm/s', 'forward velocity at the step’s end');
    const vyN = T.chan('v_yn', "v_y'", 'vLat', 'm/s', 'leftward velocity at the step’s end');
    formulas.push(
      f(
        vxN,
        '(v_x + a_x * dt) * cos((r_n - r) * dt) + (v_y + a_y * dt) * sin((r_n - r) * dt)',
        [vx, ax, dt, rEnd, r0, vy, ay],
        'Euler on the accelerations, then the rest of the step’s turn of the body frame, (r′ − r)·Δt, as an exact rotation.',
      ),
      f(vyN, '-(v_x + a_x * dt) * sin((r_n - r) * dt) + (v_y + a_y * dt) * cos((r_n - r) * dt)', [
        vx,
        ax,
        dt,
        rEnd,
        r0,
        vy,
        ay,
      ]),
    );
  } else {
    const L = T.step('L', 'L', 'wheelbase', m.cfg.wheelbaseM, 'm', 'wheelbase');
    const vxN = T.chan('v_xn', "v_x'", 'vLong', 'm/s', 'forward velocity at the step’s end');
    formulas.push(
      f(vxN, 'v_x + a_x * dt', [vx, ax, dt]),
      f(
        rEnd,
        'v_xn * sin(delta) / L',
        [vxN, delta, L],
        'Lecture, curves at a low speed: R = L / sin δ, so r = v / R.',
      ),
      f(ay, 'v_xn * r_n', [vxN, rEnd], 'The centripetal acceleration v·r of the kinematic turn.'),
    );
  }
  const h0 = T.chan('psi', '\\psi', 'heading@prev', 'rad', 'heading of the last step');
  const h1 = T.chan('psi_n', "\\psi'", 'heading', 'rad', 'heading');
  const vxN = T.chan('v_xn', "v_x'", 'vLong', 'm/s', 'forward velocity at the step’s end');
  const vyN = T.chan('v_yn', "v_y'", 'vLat', 'm/s', 'leftward velocity at the step’s end');
  formulas.push(
    f(
      h1,
      'psi + r_n * dt',
      [h0, rEnd, dt],
      'Semi-implicit Euler: the new velocities move the car.',
    ),
    f(
      T.chan('X_n', "x'", 'x', 'm', 'position east'),
      'X + (v_xn * cos(psi_n) - v_yn * sin(psi_n)) * dt',
      [T.chan('X', 'x', 'x@prev', 'm', 'position east of the last step'), vxN, h1, vyN, dt],
    ),
    f(
      T.chan('Y_n', "y'", 'y', 'm', 'position north'),
      'Y + (v_xn * sin(psi_n) + v_yn * cos(psi_n)) * dt',
      [T.chan('Y', 'y', 'y@prev', 'm', 'position north of the last step'), vxN, h1, vyN, dt],
    ),
  );
  return {
    id: 'body',
    chapter: 'basic',
    chapterNumber: 1,
    title: dynamic ? 'The body: F = m·a, M = I·ψ̈' : 'The body: F = m·a, kinematic turn',
    active: true,
    formulas,
  };
}
