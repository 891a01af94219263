/**
 * The inspector's stages of the drivetrain: the drive torque from the engine curve, gearbox,
 * final drive and efficiency (lecture chapter 3) or the constant force (chapter 1), the brakes,
 * what the aids and differentials changed, and the engine rpm and gear at the step's end.
 */
import { LIMITER_BAND_RPM, RADPS_TO_RPM } from 'car-physics-engine/model';
import type { MomentContext } from './moment-context';
import { WHEELS } from './moment-context';
import { derived } from './formula';
import { termsFor } from './terms';
import type { InspectFormula, InspectStage, InspectTerm } from './types';

/** The overall ratio x_g·x_d of `gear` as a formula, or null in neutral. */
function ratioFormula(m: MomentContext, gear: number, sym: string): InspectFormula | null {
  const T = termsFor(m);
  const xd = T.param('x_d', 'x_d', 'gearbox.differentialRatio', '', 'final drive ratio');
  const value = m.cfg.overallRatioByGear[gear + 1]!;
  const res = T.step(sym, 'x', 'overallRatio', value, '', `overall ratio in gear ${gear}`);
  if (gear === 0) return null;
  if (gear < 0) {
    const xr = T.param('x_r', 'x_r', 'gearbox.reverseRatio', '', 'reverse ratio');
    return T.formula(
      res,
      '-x_r * x_d',
      [xr, xd],
      'Reverse turns the wheels the other way: a negative ratio.',
    );
  }
  const xg = T.param(
    'x_g',
    `x_{g${gear}}`,
    `gearbox.ratios[${gear - 1}]`,
    '',
    `gear ${gear} ratio`,
  );
  return T.formula(
    res,
    'x_g * x_d',
    [xg, xd],
    'Lecture: gear ratio × differential (final drive) ratio.',
  );
}

/** Σ share_k·ω_k over the driven wheels, as the step sums it. */
function drivenSpin(m: MomentContext, omegas: Float64Array, when: 'prev' | 'end'): InspectFormula {
  const T = termsFor(m);
  const terms: InspectTerm[] = [];
  const parts: string[] = [];
  let value = 0;
  for (let k = 0; k < 4; k++) {
    const q = m.cfg.driveShare[k]!;
    value += q * omegas[k]!;
    if (q === 0) continue;
    const w = WHEELS[k]!;
    terms.push(T.step(`q_${w}`, `q_{${w}}`, `driveShare${w}`, q, '', `drive share, ${w}`));
    terms.push(
      T.chan(
        `w_${w}`,
        `\\omega_{${w}}`,
        when === 'prev' ? `wheelOmega${w}@prev` : `wheelOmega${w}`,
        'rad/s',
        `wheel spin, ${w}`,
      ),
    );
    parts.push(`q_${w} * w_${w}`);
  }
  return T.formula(
    T.step(
      'omega_d',
      '\\omega_d',
      when === 'prev' ? 'drivenSpin' : 'drivenSpinEnd',
      value,
      'rad/s',
      'the driven wheels’ mean spin (by their drive shares)',
    ),
    parts.join(' + '),
    terms,
  );
}

/** Lecture chapter 3 (engine force), or chapter 1's constant force when the engine is off. */
export function driveStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const f = T.formula;
  const x = m.x;
  const p = m.p;
  const formulas: InspectFormula[] = [];
  const gear = Math.min(m.pre.gear, m.cfg.gearCount);
  const u = T.chan('u', 'u', 'throttle', '', 'throttle');
  const rr = T.param('R', 'r_w', 'wheels.radiusM', 'm', 'wheel radius');
  const Tgot = T.step(
    'T_d',
    'T_{drive}',
    'wheelTorque',
    x.wheelTorque,
    'N·m',
    'drive torque at the driven wheels, in total',
  );
  if (p.model.drive === 'engine' && x.spinning) {
    return {
      id: 'drive',
      chapter: 'engine',
      chapterNumber: 3,
      title: 'Engine and drive torque',
      active: true,
      note: 'The engine spins on its own behind a clutch (engine inertia > 0, beyond the lecture): its torque is integrated with its inertia and the clutch’s slip (docs/model.md#engine-inertia-and-the-clutch). The differentials stage shows what each wheel got.',
      formulas: [
        f(T.chan('F_d', 'F_{drive}', 'driveForce', 'N', 'drive force'), 'T_d / R', [Tgot, rr]),
      ],
    };
  }
  // The drive torque asked of the wheels, before traction control trims it (the aids stage).
  const ask = askedFormulas(m, gear);
  formulas.push(...ask);
  const Tw = T.of(ask[ask.length - 1]!);
  if (!x.aids)
    formulas.push(
      f(
        T.chan('F_d', 'F_{drive}', 'driveForce', 'N', 'drive force before the grip limit'),
        'T_d / R',
        [Tgot, rr],
      ),
    );
  const modified = x.aids || x.axleDiff || x.centreDiff;
  for (let k = 0; k < 4; k++) {
    const q = m.cfg.driveShare[k]!;
    if (q === 0) continue;
    const w = WHEELS[k]!;
    const share = T.step('q', `q_{${w}}`, `driveShare${w}`, q, '', `drive share, ${w}`);
    const note = 'An open differential splits the torque by the drive shares.';
    formulas.push(
      modified
        ? derived(
            T.step(
              'T_k',
              `T_{d,${w}}^{open}`,
              `driveTorqueOpen${w}`,
              0,
              'N·m',
              `drive torque, ${w}, as an open differential splits it`,
            ),
            'T_d * q',
            [Tw, share],
            note,
          )
        : f(
            T.chan('T_k', `T_{d,${w}}`, `driveTorque${w}`, 'N·m', `drive torque, ${w}`),
            'T_d * q',
            [Tw, share],
            note,
          ),
    );
  }
  void u;
  return {
    id: 'drive',
    chapter: 'engine',
    chapterNumber: 3,
    title: 'Engine and drive torque',
    active: p.model.drive === 'engine',
    ...(p.model.drive === 'engine'
      ? {}
      : {
          note: 'Engine force is off: the lecture’s constant force × throttle drives the car (chapter 1).',
        }),
    formulas,
  };
}

/**
 * The formulas of the drive torque asked of the wheels (the last one), from the engine's curve
 * or the constant force.
 */
function askedFormulas(m: MomentContext, gear: number): InspectFormula[] {
  const T = termsFor(m);
  const f = T.formula;
  const x = m.x;
  const u = T.chan('u', 'u', 'throttle', '', 'throttle');
  const rr = T.param('R', 'r_w', 'wheels.radiusM', 'm', 'wheel radius');
  const asked = (expr: string, terms: InspectTerm[], note: string): InspectFormula =>
    derived(
      T.step(
        'T_d',
        'T_{drive}',
        'driveTorqueAsked',
        0,
        'N·m',
        'drive torque asked of the driven wheels, in total',
      ),
      expr,
      terms,
      note,
    );
  if (m.p.model.drive !== 'engine') {
    const F = T.param(
      'F_e',
      'F_{engine}',
      'engine.constantForceN',
      'N',
      'the constant engine force',
    );
    const dir = T.step(
      'd',
      'd',
      'direction',
      gear > 0 ? 1 : gear < 0 ? -1 : 0,
      '',
      'direction of the gear (1, 0 neutral, −1 reverse)',
    );
    return [
      asked(
        'd * u * F_e * R',
        [dir, u, F, rr],
        'Lecture eq. 1: F_traction = u·F_engine, here as the torque r·F on the driven wheels.',
      ),
    ];
  }
  const ratio = ratioFormula(m, gear, 'x');
  if (ratio === null) return [asked('0 * u', [u], 'Neutral: no drive torque reaches the wheels.')];
  const out: InspectFormula[] = [ratio];
  const e = x.engine;
  const om = drivenSpin(m, m.pre.wheelOmegaRadps, 'prev');
  const K = T.konst(
    'K',
    '\\tfrac{60}{2\\pi}',
    'radpsToRpm',
    RADPS_TO_RPM,
    'rpm·s/rad',
    'rad/s to rpm',
  );
  const nc = f(
    T.step('n_c', 'n_c', 'coupledRpm', e.coupledRpm, 'rpm', 'crank speed the wheels impose'),
    'omega_d * x * K',
    [T.of(om), T.of(ratio), K],
    'Lecture: rpm = ω_wheel·x_g·x_d·60/2π (docs/model.md#errata-and-sources, erratum 3: the lecture lacks the 60/2π).',
  );
  const idle = T.param('n_idle', 'n_{idle}', 'engine.idleRpm', 'rpm', 'idle');
  const red = T.param('n_red', 'n_{red}', 'engine.redlineRpm', 'rpm', 'redline');
  const n = f(
    T.step('n', 'n', 'lookupRpm', e.lookupRpm, 'rpm', 'the rpm looked up on the curve'),
    'max(n_c, n_idle)',
    [T.of(nc), idle],
  );
  out.push(om, nc, n);
  // The torque curve: linear between its points, flat beyond its ends (lecture eq. 11).
  const xs = m.cfg.curveRpm;
  const tmax = T.step(
    'T_max',
    'T_{max}(n)',
    'curveTorque',
    e.curveNm,
    'N·m',
    'full-throttle torque at n',
  );
  const last = xs.length - 1;
  const rpm = e.lookupRpm;
  if (rpm <= xs[0]! || rpm >= xs[last]!) {
    const i = rpm <= xs[0]! ? 0 : last;
    out.push(
      f(
        tmax,
        'T_i + 0 * n',
        [
          T.param('T_i', `T_{${i}}`, `engine.torqueCurve[${i}][1]`, 'N·m', `curve point ${i}`),
          T.of(n),
        ],
        'Beyond the curve’s ends its torque is held flat.',
      ),
    );
  } else {
    let i = 0;
    while (xs[i + 1]! <= rpm) i++;
    out.push(
      f(
        tmax,
        'T_i + (T_j - T_i) * (n - n_i) / (n_j - n_i)',
        [
          T.param(
            'T_i',
            `T_{${i}}`,
            `engine.torqueCurve[${i}][1]`,
            'N·m',
            `curve point ${i}, torque`,
          ),
          T.param(
            'T_j',
            `T_{${i + 1}}`,
            `engine.torqueCurve[${i + 1}][1]`,
            'N·m',
            `curve point ${i + 1}, torque`,
          ),
          T.of(n),
          T.param('n_i', `n_{${i}}`, `engine.torqueCurve[${i}][0]`, 'rpm', `curve point ${i}, rpm`),
          T.param(
            'n_j',
            `n_{${i + 1}}`,
            `engine.torqueCurve[${i + 1}][0]`,
            'rpm',
            `curve point ${i + 1}, rpm`,
          ),
        ],
        'LookupCurve (lecture eq. 11): linear between the curve’s points.',
      ),
    );
  }
  const te = f(
    T.step('T_e', 'T_{engine}', 'engineTorque', e.torqueNm, 'N·m', 'crankshaft torque'),
    `u * T_max * min(max((n_red - n) / ${LIMITER_BAND_RPM}, 0), 1) - (1 - u) * T_eb * min(max((n_c - n_idle) / (n_red - n_idle), 0), 1)`,
    [
      u,
      tmax,
      red,
      T.of(n),
      T.param('T_eb', 'T_{eb}', 'engine.brakingTorqueNm', 'N·m', 'engine braking at the redline'),
      T.of(nc),
      idle,
    ],
    'Lecture eq. 12: throttle × the curve, with a soft limiter over the last 100 rpm; off the throttle, engine braking that grows from idle to the redline.',
  );
  const eta = T.param('eta', '\\eta', 'gearbox.efficiency', '', 'transmission efficiency');
  out.push(
    te,
    asked('T_e * x * eta', [T.of(te), T.of(ratio), eta], 'Lecture: T_drive = T_engine·x_g·x_d·n.'),
  );
  return out;
}

/** Beyond the lecture: what the axle and centre differentials did to the drive torques. */
export function differentialsStage(m: MomentContext): InspectStage {
  const x = m.x;
  const on = x.axleDiff || x.centreDiff || x.spinning;
  const formulas: InspectFormula[] = [];
  if (on) formulas.push(...driveChanges(m));
  const d = m.p.drivetrain;
  return {
    id: 'differentials',
    chapter: 'drivetrain',
    chapterNumber: 8,
    title: 'Differentials and clutch',
    active: on,
    note: on
      ? `Axle differential: ${d.differential}; layout ${d.layout}${d.layout === 'awd' ? `, centre ${d.centreDifferential}` : ''}${x.spinning ? '; an engine with inertia behind a clutch' : ''}. A locked or limited-slip differential moves torque between its wheels to hold them together (docs/model.md#differentials).`
      : 'Open differentials: each driven wheel gets its share of the drive torque, whatever its grip.',
    formulas,
  };
}

/** Lecture chapter 3: the engine rpm from the wheels at the step's end, and the gear. */
export function gearboxStage(m: MomentContext): InspectStage {
  const T = termsFor(m);
  const f = T.formula;
  const formulas: InspectFormula[] = [];
  const engine = m.p.model.drive === 'engine';
  const gear = m.post.gear;
  const rpm = T.chan('n_e', 'n_{engine}', 'engineRpm', 'rpm', 'engine speed');
  const idle = T.param('n_idle', 'n_{idle}', 'engine.idleRpm', 'rpm', 'idle');
  if (!m.x.spinning) {
    const ratio = ratioFormula(m, gear, 'x');
    if (ratio === null) {
      formulas.push(f(rpm, 'n_idle', [idle], 'In neutral the engine idles.'));
    } else {
      const om = drivenSpin(m, m.post.wheelOmegaRadps, 'end');
      const K = T.konst(
        'K',
        '\\tfrac{60}{2\\pi}',
        'radpsToRpm',
        RADPS_TO_RPM,
        'rpm·s/rad',
        'rad/s to rpm',
      );
      formulas.push(
        ratio,
        om,
        f(
          rpm,
          'max(omega_d * x * K, n_idle)',
          [T.of(om), T.of(ratio), K, idle],
          'The engine turns with the driven wheels, never below idle.',
        ),
      );
    }
  }
  const g0 = T.chan('g0', 'g', 'gear@prev', '', 'gear before the step');
  const g1 = T.chan('g1', "g'", 'gear', '', 'gear after the step');
  formulas.push(
    f(
      g1,
      `g0 + ${gear - m.pre.gear}`,
      [g0],
      gear !== m.pre.gear
        ? `The gear changed in this step (${m.p.gearbox.autoShift ? 'the automatic, or the driver' : 'the driver'}).`
        : 'No shift in this step.',
    ),
  );
  return {
    id: 'gearbox',
    chapter: 'engine',
    chapterNumber: 3,
    title: 'Engine rpm and gear',
    active: engine,
    ...(m.x.spinning
      ? {
          note: 'The engine has its own speed behind the clutch (engine inertia): its rpm is the clutch’s, not the wheels’.',
        }
      : {}),
    formulas,
  };
}

/**
 * Each driven wheel's drive torque after the aids and differentials against the open split of
 * the torque asked (T_asked·q_k): what they moved to or from it.
 */
export function driveChanges(m: MomentContext): InspectFormula[] {
  const T = termsFor(m);
  const out: InspectFormula[] = [];
  const asked = driveAsked(m);
  for (let k = 0; k < 4; k++) {
    const q = m.cfg.driveShare[k]!;
    if (q === 0) continue;
    const w = WHEELS[k]!;
    const open = T.step(
      'T_o',
      `T_{d,${w}}^{open}`,
      `driveTorqueOpen${w}`,
      asked * q,
      'N·m',
      `drive torque an open differential gives, ${w}`,
    );
    const got = T.chan(
      'T_dk',
      `T_{d,${w}}`,
      `driveTorque${w}`,
      'N·m',
      `drive torque after the aids and differentials, ${w}`,
    );
    out.push(
      derived(
        T.step(
          'dT',
          `\\Delta T_{d,${w}}`,
          `driveMoved${w}`,
          0,
          'N·m',
          `drive torque moved to the wheel, ${w}`,
        ),
        'T_dk - T_o',
        [got, open],
      ),
    );
  }
  return out;
}

/** The drive torque asked, as the drive stage derives it (before the aids trim it). */
function driveAsked(m: MomentContext): number {
  if (m.x.spinning) return m.x.wheelTorque;
  const f = askedFormulas(m, Math.min(m.pre.gear, m.cfg.gearCount));
  return f[f.length - 1]!.result.value;
}
