/**
 * The lessons, one per chapter of the lecture (1–7) and one each for the differentials and the
 * driver's aids (docs/lessons.md). Each prediction is the chapter's formula evaluated for the
 * demonstration's parameters (the learner's setup with the lesson's switches), never fixed text;
 * each tolerance says which of the formula's assumptions the step does not make.
 */
import { GRAVITY_MPS2, mfShape, RL } from 'car-physics-engine/model';
import { MODEL_CHAPTERS, type ModelParams } from 'car-physics-engine/schema';
import type { TelemetryTable } from './table';
import type { Lesson } from './types';

/** The model switches of the panel's chapter `id` (every chapter before it on). */
function chapter(id: string): ModelParams {
  const ch = MODEL_CHAPTERS.find((c) => c.id === id);
  if (!ch) throw new Error(`lessons: no chapter "${id}"`);
  return { ...ch.model };
}

const f3 = (v: number): string => (Math.abs(v) >= 1000 ? v.toFixed(0) : v.toPrecision(3));
const RPM = 60 / (2 * Math.PI);

/** Whether some window of `lengthS` has `ok` on every row (rows at the table's rate). */
function held(t: TelemetryTable, lengthS: number, ok: (i: number) => boolean): boolean {
  let since = Number.NaN;
  for (let i = 0; i < t.length; i++) {
    if (!ok(i)) {
      since = Number.NaN;
      continue;
    }
    if (Number.isNaN(since)) since = t.value(i, 't');
    if (t.value(i, 't') - since >= lengthS) return true;
  }
  return false;
}

const maxSpeed = (t: TelemetryTable): number =>
  t.max(-Infinity, Infinity, (i) => t.value(i, 'speed'));
const last = (t: TelemetryTable, ch: string): number => t.value(t.length - 1, ch);

export const LESSONS: readonly Lesson[] = [
  {
    id: 'basic',
    chapter: 'basic',
    title: 'Drag and rolling resistance',
    text: [
      'Chapter 1 treats the car as one mass pushed by the engine and held back by two forces: aerodynamic drag, which grows with the square of the speed, and rolling resistance, which grows with the speed.',
      'Let go of the throttle at speed and only these two are left: they set how fast the car coasts down, and where they balance the engine, its top speed.',
    ],
    formula: 'a = \\frac{C_{drag} v^2 + C_{rr} v}{m}',
    setup: { model: chapter('basic') },
    initial: { speedMps: 30, gear: 1 },
    script: [{ t: 0, throttle: 0, brake: 0, steer: 0 }],
    durationS: 3,
    watch: { chart: 'motion', channels: ['speed', 'accelLong', 'dragForce', 'rollingForce'] },
    question: 'Coasting at 30 m/s, how hard do drag and rolling resistance slow the car?',
    predict(p) {
      const v = 30;
      const a = (p.aero.dragCoefficient * v * v + p.aero.rollingResistance * v) / p.chassis.massKg;
      return {
        value: a,
        unit: 'm/s²',
        tex: 'a = (C_{drag} v^2 + C_{rr} v)/m',
        text: `(${f3(p.aero.dragCoefficient)}·30² + ${f3(p.aero.rollingResistance)}·30) / ${f3(p.chassis.massKg)} = ${f3(a)} m/s²`,
      };
    },
    measure: (t) => ({ value: -t.value(1, 'accelLong'), unit: 'm/s²' }),
    tolerance: {
      relative: 0.001,
      why: 'None of the formula’s assumptions is broken: the step takes drag on the velocity at its start; the first step’s speed is 30 m/s to within a·Δt.',
    },
    task: {
      text: 'Reach 20 m/s, then stop with the brakes.',
      check: (t) => maxSpeed(t) >= 20 && last(t, 'speed') < 0.3,
    },
    tryChanging: {
      key: 'aero.dragCoefficient',
      value: 1,
      text: 'Double the drag (C_drag ≈ 1): the shadow car coasts down faster, and its top speed falls.',
    },
  },
  {
    id: 'weight-transfer',
    chapter: 'weight-transfer',
    title: 'Weight transfer under braking',
    text: [
      'A braking car pitches forward: the deceleration acts at the centre of gravity, h above the road, and the tyres hold it at road level, so load moves from the rear axle to the front.',
      'The front tyres can then brake harder and the rear ones less: this is why brakes are biased to the front.',
    ],
    formula: '\\Delta W = \\frac{h}{L} m a',
    setup: { model: chapter('weight-transfer') },
    initial: { speedMps: 20, gear: 1 },
    script: [{ t: 0, throttle: 0, brake: 1, steer: 0 }],
    durationS: 2,
    watch: { chart: 'weight', channels: ['loadFront', 'loadRear', 'accelLong'] },
    question:
      'Braking with the constant brake force, at 15 m/s, how much load moves onto the front axle?',
    predict(p) {
      const v = 15;
      const L = p.chassis.cgToFrontAxleM + p.chassis.cgToRearAxleM;
      const force =
        p.brakes.constantForceN + p.aero.dragCoefficient * v * v + p.aero.rollingResistance * v;
      const dw = (p.chassis.cgHeightM / L) * force;
      return {
        value: dw,
        unit: 'N',
        tex: '\\Delta W = \\frac{h}{L} m a,\\quad m a = F_{brake} + C_{drag} v^2 + C_{rr} v',
        text: `${f3(p.chassis.cgHeightM)} / ${f3(L)} × (${f3(p.brakes.constantForceN)} + drag + rolling at 15 m/s) = ${f3(dw)} N`,
      };
    },
    measure(t, cfg) {
      const i = t.crossing('speed', 15, 'down');
      const p = cfg.params;
      const staticFront = (cfg.weightN * p.chassis.cgToRearAxleM) / cfg.wheelbaseM;
      return { value: i < 0 ? Number.NaN : t.value(i, 'loadFront') - staticFront, unit: 'N' };
    },
    tolerance: {
      relative: 0.005,
      why: 'The loads take the acceleration of the step before (docs/model.md#errata-and-sources, erratum 9), when the speed and so the drag were a step’s worth higher.',
    },
    task: {
      text: 'Brake from above 15 m/s to a stop: watch the front load rise by the predicted amount.',
      check: (t) => t.crossing('speed', 15, 'down') >= 0 && last(t, 'speed') < 0.5,
    },
    tryChanging: {
      key: 'chassis.cgHeightM',
      value: 0.8,
      text: 'Raise the centre of gravity to 0.8 m: more load moves forward for the same braking.',
    },
  },
  {
    id: 'engine',
    chapter: 'engine',
    title: 'Engine rpm through the gearbox',
    text: [
      'Chapter 3 drives the car with an engine: its torque comes from a curve over the rpm, and the rpm comes from the wheels through the gearbox and the final drive.',
      'Each gear multiplies the engine’s torque by its ratio and divides its speed by it.',
    ],
    formula: 'n = \\frac{v}{r_w} x_g x_d \\frac{60}{2\\pi}',
    setup: { model: chapter('engine'), gearbox: { autoShift: false } },
    initial: { speedMps: 8, gear: 2 },
    script: [{ t: 0, throttle: 1, brake: 0, steer: 0 }],
    durationS: 8,
    watch: { chart: 'engine', channels: ['engineRpm', 'gear', 'speed'] },
    question: 'In second gear at 15 m/s, how fast does the engine turn?',
    predict(p) {
      const v = 15;
      const n = (v / p.wheels.radiusM) * p.gearbox.ratios[1]! * p.gearbox.differentialRatio * RPM;
      const rpm = Math.max(n, p.engine.idleRpm);
      return {
        value: rpm,
        unit: 'rpm',
        tex: 'n = \\frac{v}{r_w}\\, x_2\\, x_d\\, \\frac{60}{2\\pi}',
        text: `15 / ${f3(p.wheels.radiusM)} × ${f3(p.gearbox.ratios[1]!)} × ${f3(p.gearbox.differentialRatio)} × 60/2π = ${f3(rpm)} rpm`,
      };
    },
    measure(t) {
      const i = t.crossing('speed', 15, 'up');
      return { value: i < 0 ? Number.NaN : t.value(i, 'engineRpm'), unit: 'rpm' };
    },
    tolerance: {
      relative: 0.002,
      why: 'The wheels roll with the ground in this chapter, so the formula is exact; the sample is within one step (a·Δt) past 15 m/s.',
    },
    task: {
      text: 'Shift up through the gears yourself to 30 m/s without reaching the redline.',
      check: (t, cfg) =>
        maxSpeed(t) >= 30 &&
        t.max(-Infinity, Infinity, (i) => t.value(i, 'engineRpm')) < cfg.params.engine.redlineRpm,
    },
    tryChanging: {
      key: 'gearbox.differentialRatio',
      value: 4.1,
      text: 'A shorter final drive (4.1): the engine turns faster at every speed, and pulls harder.',
    },
  },
  {
    id: 'slip-ratio',
    chapter: 'slip-ratio',
    title: 'Wheel spin and the grip limit',
    text: [
      'Chapter 4 lets each wheel spin on its own: the tyre’s force follows its slip ratio, the difference between how fast the tread moves and how fast the road passes under it.',
      'Past the grip limit a spinning wheel pushes with μ·W and no more, whatever the engine gives; weight transfer moves load onto the rear wheels and so raises their limit.',
    ],
    formula: 'F = \\mu W_r,\\quad W_r = \\frac{b}{L} W + \\frac{h}{L} F',
    setup: { model: chapter('slip-ratio'), tyres: { frictionCoefficient: 0.3 } },
    initial: { speedMps: 0, gear: 1 },
    script: [{ t: 0, throttle: 1, brake: 0, steer: 0 }],
    durationS: 4,
    watch: {
      chart: 'slip',
      channels: ['slipRatioRL', 'slipRatioRR', 'forceLongRL', 'forceLongRR'],
    },
    question:
      'Launching on ice (μ = 0.3) at full throttle, how hard do the spinning driven wheels push, at 2 m/s?',
    predict(p, cfg) {
      const { cgToFrontAxleM: b, cgToRearAxleM: c, cgHeightM: h } = p.chassis;
      const L = b + c;
      const mu = p.tyres.frictionCoefficient;
      const W = cfg.weightN;
      const layout = p.drivetrain.layout;
      const F =
        layout === 'rwd'
          ? (mu * (b / L) * W) / (1 - (mu * h) / L)
          : layout === 'fwd'
            ? (mu * (c / L) * W) / (1 + (mu * h) / L)
            : mu * W;
      const tex =
        layout === 'rwd'
          ? 'F = \\frac{\\mu (b/L) W}{1 - \\mu h / L}'
          : layout === 'fwd'
            ? 'F = \\frac{\\mu (c/L) W}{1 + \\mu h / L}'
            : 'F = \\mu W';
      return {
        value: F,
        unit: 'N',
        tex,
        text: `${layout}: μ = ${f3(mu)}, W = ${f3(W)} N → ${f3(F)} N`,
      };
    },
    measure(t, cfg) {
      const i = t.crossing('speed', 2, 'up');
      let F = 0;
      for (const [k, w] of ['FL', 'FR', 'RL', 'RR'].entries())
        if (cfg.driveShare[k]! > 0 && i >= 0) F += t.value(i, `forceLong${w}`);
      return { value: i < 0 ? Number.NaN : F, unit: 'N' };
    },
    tolerance: {
      relative: 0.01,
      why: 'The formula takes the load transfer of the full force; the step takes the last step’s acceleration, which drag and rolling resistance reduce a little.',
    },
    task: {
      text: 'Launch on ice to 10 m/s without wheel spin: keep the driven wheels’ slip ratio under 0.1.',
      check(t, cfg) {
        const i = t.crossing('speed', 10, 'up');
        if (i < 0) return false;
        const driven = ['FL', 'FR', 'RL', 'RR'].filter((_, k) => cfg.driveShare[k]! > 0);
        return (
          t.max(-Infinity, t.value(i, 't'), (j) =>
            Math.max(...driven.map((w) => t.value(j, `slipRatio${w}`))),
          ) < 0.1
        );
      },
    },
    tryChanging: {
      key: 'tyres.frictionCoefficient',
      value: 0.6,
      text: 'Twice the grip (μ = 0.6): the wheels push twice as hard before they spin.',
    },
  },
  {
    id: 'high-speed-curves',
    chapter: 'high-speed-curves',
    title: 'Understeer: slip angles at speed',
    text: [
      'At speed a car does not turn where its wheels point: each tyre runs at a slip angle, and the lateral force it makes grows with that angle.',
      'If the front tyres need a larger angle than the rear ones for their share of the turn, the car turns less than the steering asks: it understeers, more the faster it goes.',
    ],
    formula:
      'r = \\frac{v\\,\\delta}{L + K v^2 / g},\\quad K = \\frac{W_f^0 / W_f}{C_{\\alpha f}} - \\frac{W_r^0 / W_r}{C_{\\alpha r}}',
    setup: { model: chapter('high-speed-curves') },
    // In neutral: no engine braking, so only drag and rolling resistance slow the car.
    initial: { speedMps: 20, gear: 0 },
    script: [{ t: 0, throttle: 0, brake: 0, steer: 0.03 }],
    durationS: 3.5,
    watch: { chart: 'slip', channels: ['slipAngleFront', 'slipAngleRear', 'yawRate'] },
    question:
      'Coasting at about 20 m/s with the wheels turned a little, what yaw rate does the car settle to?',
    predict(p, cfg, t) {
      // The conditions of the moment, from the drive: its speed and its axle loads.
      const mean = (ch: string): number =>
        t ? t.mean(2.5, 3.5, (i) => t.value(i, ch)) : Number.NaN;
      const v = t ? mean('vLong') : 20;
      const delta = 0.03 * p.steering.maxAngleRad;
      const L = p.chassis.cgToFrontAxleM + p.chassis.cgToRearAxleM;
      // The share of the weight each axle's lateral force must carry (W_f^0 = W·c/L), over the
      // load it has now: a car that slows carries more load at the front, and understeers less.
      const wf0 = (cfg.weightN * p.chassis.cgToRearAxleM) / L;
      const wr0 = cfg.weightN - wf0;
      const wf = t ? mean('loadFront') : wf0;
      const wr = t ? mean('loadRear') : wr0;
      const K =
        wf0 / wf / p.tyres.corneringStiffnessFront - wr0 / wr / p.tyres.corneringStiffnessRear;
      const r = (v * delta) / (L + (K * v * v) / GRAVITY_MPS2);
      return {
        value: r,
        unit: 'rad/s',
        tex: 'r = \\frac{v\\,\\delta}{L + K v^2/g},\\quad K = \\frac{W_f^0/W_f}{C_{\\alpha f}} - \\frac{W_r^0/W_r}{C_{\\alpha r}}',
        text: `v = ${f3(v)} m/s, δ = ${f3(delta)} rad, K = ${f3(K)} rad → r = ${f3(r)} rad/s (the kinematic turn would give ${f3((v * delta) / L)})`,
      };
    },
    measure: (t) => ({ value: t.mean(2.5, 3.5, (i) => t.value(i, 'yawRate')), unit: 'rad/s' }),
    tolerance: {
      relative: 0.01,
      why: 'The formula is the linear bicycle model (tan α ≈ α, sin δ ≈ δ, one tyre per axle) in a steady turn, and the car slows a little over the second it is measured; it takes the speed and the axle loads of that second from the drive.',
    },
    task: {
      text: 'A corner without sliding: hold a turn above 15 m/s for 3 s with every tyre’s grip demand under 1.',
      check: (t) =>
        held(
          t,
          3,
          (i) =>
            t.value(i, 'speed') > 15 &&
            Math.abs(t.value(i, 'yawRate')) > 0.1 &&
            ['FL', 'FR', 'RL', 'RR'].every((w) => t.value(i, `grip${w}`) < 1),
        ),
    },
    tryChanging: {
      key: 'tyres.corneringStiffnessRear',
      value: 12,
      text: 'Softer rear tyres (C_α,r = 12): the rear needs the larger angle, and the car oversteers.',
    },
  },
  {
    id: 'friction-circle',
    chapter: 'friction-circle',
    title: 'The friction circle',
    text: [
      'A tyre has one grip limit for every direction together: what it uses to brake it cannot use to turn.',
      'Brake hard in a turn and the front tyres reach the circle μ·W: the car runs wide.',
    ],
    formula: '\\sqrt{F_x^2 + F_y^2} \\le \\mu W',
    setup: { model: chapter('friction-circle'), brakes: { maxTorqueNm: 12000 } },
    initial: { speedMps: 20, gear: 2 },
    script: [{ t: 0, throttle: 0, brake: 1, steer: 0.4 }],
    durationS: 1.5,
    watch: { chart: 'slip', channels: ['gripFL', 'gripFR', 'forceLongFL', 'forceLatFL'] },
    question:
      'Braking hard in a turn, how much of its friction limit does a front tyre use at most?',
    predict: () => ({
      value: 1,
      unit: '',
      tex: '\\frac{\\sqrt{F_x^2 + F_y^2}}{\\mu W} = 1',
      text: 'at the limit, all of it: 1',
    }),
    measure(t, cfg) {
      const mu = cfg.params.tyres.frictionCoefficient;
      const use = (i: number, w: string): number =>
        Math.hypot(t.value(i, `forceLong${w}`), t.value(i, `forceLat${w}`)) /
        (mu * t.value(i, `load${w}`));
      return { value: t.max(0.1, 1.5, (i) => Math.max(use(i, 'FL'), use(i, 'FR'))), unit: '' };
    },
    tolerance: {
      relative: 0.02,
      why: 'The step reports each force at the end of the step, linearised from its start, so a sliding tyre can be a little off the circle.',
    },
    task: {
      text: 'Brake in a turn from above 15 m/s to a stop while every tyre’s grip demand stays under 1 (down to 2 m/s).',
      check(t) {
        const i = t.crossing('speed', 15, 'down');
        if (i < 0 || last(t, 'speed') > 0.5) return false;
        return (
          t.max(t.value(i, 't'), Infinity, (j) =>
            t.value(j, 'speed') < 2
              ? 0
              : Math.max(...['FL', 'FR', 'RL', 'RR'].map((w) => t.value(j, `grip${w}`))),
          ) < 1
        );
      },
    },
    tryChanging: {
      key: 'tyres.frictionCoefficient',
      value: 0.6,
      text: 'A wet road (μ = 0.6): the circle shrinks, and the car runs wider.',
    },
  },
  {
    id: 'magic-formula',
    chapter: 'magic-formula',
    title: 'The Magic Formula: past the peak',
    text: [
      'A real tyre’s force rises with slip to a peak and then falls: a locked wheel brakes less than one just short of locking.',
      'Pacejka’s Magic Formula draws that curve from four numbers, B, C, D and E; its peak D = μ(F_z)·F_z grows less than the load does (load sensitivity).',
    ],
    formula: 'F = D \\sin(C \\arctan(B\\kappa - E(B\\kappa - \\arctan B\\kappa)))',
    setup: {
      model: chapter('magic-formula'),
      brakes: { maxTorqueNm: 20000 },
      tyres: { relaxationLengthM: 0 },
    },
    initial: { speedMps: 25, gear: 3 },
    script: [{ t: 0, throttle: 0, brake: 1, steer: 0 }],
    durationS: 1,
    watch: { chart: 'slip', channels: ['slipRatioFL', 'forceLongFL', 'loadFL'] },
    question: 'A locked front wheel (κ = −1) at its load now: what force does it brake with?',
    predict(p, cfg, t) {
      const ty = p.tyres;
      const W = t ? t.value(t.at(0.5), 'loadFL') : cfg.weightN / 4;
      const mu =
        ty.frictionCoefficient *
        Math.max(1 - (ty.loadSensitivity * (W - ty.nominalLoadN)) / ty.nominalLoadN, 0.2);
      const D = mu * W;
      const F = D * mfShape(ty.mfLongB, ty.mfLongC, ty.mfLongE, 1);
      return {
        value: F,
        unit: 'N',
        tex: 'F = \\mu(F_z) F_z \\sin(C \\arctan(B - E(B - \\arctan B)))',
        text: `F_z = ${f3(W)} N, μ(F_z) = ${f3(mu)}, B = ${f3(ty.mfLongB)}, C = ${f3(ty.mfLongC)}, E = ${f3(ty.mfLongE)} → ${f3(F)} N (the peak D is ${f3(D)} N)`,
      };
    },
    measure: (t) => ({ value: -t.value(t.at(0.5), 'forceLongFL'), unit: 'N' }),
    tolerance: {
      relative: 0.01,
      why: 'The formula takes the wheel’s load at that moment; the step took it from the step before, and reports the force at the step’s end.',
    },
    task: {
      text: 'Brake from 20 m/s to a stop without locking a wheel: keep every slip ratio above −0.3 down to 2 m/s.',
      check(t) {
        const i = t.crossing('speed', 20, 'down');
        if (i < 0 || last(t, 'speed') > 0.5) return false;
        return (
          t.max(t.value(i, 't'), Infinity, (j) =>
            t.value(j, 'speed') < 2
              ? 0
              : -Math.min(...['FL', 'FR', 'RL', 'RR'].map((w) => t.value(j, `slipRatio${w}`))),
          ) < 0.3
        );
      },
    },
    tryChanging: {
      key: 'tyres.loadSensitivity',
      value: 0.3,
      text: 'More load sensitivity (0.3): the loaded front tyres grip less per newton.',
    },
  },
  {
    id: 'differentials',
    chapter: 'drivetrain',
    title: 'Why a car needs a differential',
    text: [
      'In a turn the outer wheels travel a longer path than the inner ones, so they must spin faster.',
      'An open differential lets the two wheels of an axle turn at different speeds; a locked one forces them together, and a tyre has to scrub.',
    ],
    formula: '\\omega_{out} - \\omega_{in} = \\frac{r\\, t}{r_w}',
    setup: {
      model: chapter('magic-formula'),
      drivetrain: { differential: 'open' },
      aids: { abs: false, tcs: false, esc: false },
    },
    initial: { speedMps: 10, gear: 0 },
    script: [{ t: 0, throttle: 0, brake: 0, steer: 0.15 }],
    durationS: 4,
    watch: { chart: 'wheels', channels: ['wheelOmegaRL', 'wheelOmegaRR', 'yawRate'] },
    question:
      'Turning at 10 m/s in neutral, how much faster does the outer driven wheel spin than the inner one?',
    predict(p, _cfg, t) {
      const r = t ? t.mean(3, 4, (i) => t.value(i, 'yawRate')) : 0;
      const front = p.drivetrain.layout === 'fwd';
      const cos = front ? Math.cos(0.15 * p.steering.maxAngleRad) : 1;
      const dw = (r * p.chassis.trackWidthM * cos) / p.wheels.radiusM;
      return {
        value: dw,
        unit: 'rad/s',
        tex: front
          ? '\\Delta\\omega = \\frac{r\\, t \\cos\\delta}{r_w}'
          : '\\Delta\\omega = \\frac{r\\, t}{r_w}',
        text: `at the yaw rate r = ${f3(r)} rad/s: ${f3(r)} × ${f3(p.chassis.trackWidthM)} / ${f3(p.wheels.radiusM)} = ${f3(dw)} rad/s`,
      };
    },
    measure(t, cfg) {
      const front = cfg.params.drivetrain.layout === 'fwd';
      const [inner, outer] = front ? ['FL', 'FR'] : ['RL', 'RR'];
      return {
        value: t.mean(
          3,
          4,
          (i) => t.value(i, `wheelOmega${outer}`) - t.value(i, `wheelOmega${inner}`),
        ),
        unit: 'rad/s',
      };
    },
    tolerance: {
      relative: 0.03,
      why: 'The formula takes the wheels as rolling without slip; a free wheel still slips a little (its bearing-free inertia, the lateral slip of its tyre).',
    },
    task: {
      text: 'Drive a circle at more than 5 m/s for 3 s and watch the two driven wheels’ spins part.',
      check: (t) =>
        held(t, 3, (i) => t.value(i, 'speed') > 5 && Math.abs(t.value(i, 'yawRate')) > 0.2),
    },
    tryChanging: {
      key: 'drivetrain.differential',
      value: 'locked',
      text: 'Lock the differential: both wheels turn together, and the car pushes on in the turn.',
    },
  },
  {
    id: 'aids',
    chapter: 'aids',
    title: 'ABS: braking at the peak',
    text: [
      'A locked wheel slides: it brakes with less than its peak force and cannot steer.',
      'ABS trims each wheel’s brake torque so that its slip ratio stays at the tyre’s peak: on the lecture’s tyre, where the force reaches μ·W, at σ = −μ/C_t.',
    ],
    formula: '\\sigma^* = -\\frac{\\mu}{C_t}',
    setup: {
      model: chapter('friction-circle'),
      aids: { abs: true, tcs: false, esc: false },
      brakes: { maxTorqueNm: 20000 },
    },
    initial: { speedMps: 25, gear: 3 },
    script: [{ t: 0, throttle: 0, brake: 1, steer: 0 }],
    durationS: 2,
    watch: {
      chart: 'slip',
      channels: ['slipRatioFL', 'slipRatioRL', 'brakeTorqueFL', 'absActive'],
    },
    question: 'Braking hard with ABS, which slip ratio do the front wheels hold?',
    predict(p) {
      const s = -p.tyres.frictionCoefficient / p.tyres.tractionStiffness;
      return {
        value: s,
        unit: '',
        tex: '\\sigma^* = -\\mu / C_t',
        text: `−${f3(p.tyres.frictionCoefficient)} / ${f3(p.tyres.tractionStiffness)} = ${f3(s)}`,
      };
    },
    measure: (t) => ({
      value: t.mean(0.3, 1.5, (i) => 0.5 * (t.value(i, 'slipRatioFL') + t.value(i, 'slipRatioFR'))),
      unit: '',
    }),
    tolerance: {
      relative: 0.05,
      why: 'ABS aims at the peak from the state at the step’s start; the car slows within the step, which moves the slip a little off its target.',
    },
    task: {
      text: 'Brake from 20 m/s to a stop without a wheel locking (slip ratio above −0.5 down to 2 m/s).',
      check(t) {
        const i = t.crossing('speed', 20, 'down');
        if (i < 0 || last(t, 'speed') > 0.5) return false;
        return (
          t.max(t.value(i, 't'), Infinity, (j) =>
            t.value(j, 'speed') < 2
              ? 0
              : -Math.min(...['FL', 'FR', 'RL', 'RR'].map((w) => t.value(j, `slipRatio${w}`))),
          ) < 0.5
        );
      },
    },
    tryChanging: {
      key: 'aids.abs',
      value: false,
      text: 'Switch ABS off: the wheels lock (σ = −1) and the car slides straight on.',
    },
  },
];

/** The lesson `id`, or undefined. */
export function findLesson(id: string): Lesson | undefined {
  return LESSONS.find((l) => l.id === id);
}

void RL;
