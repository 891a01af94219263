/**
 * An engine that spins, and a clutch (beyond the lecture; `engine.inertiaKgM2` > 0 with the
 * engine drive and slip-ratio wheels). The lecture's engine has no inertia: its rpm is the
 * driven wheels' spin × x_g·x_d. Here the engine's speed ω_e is a state of its own,
 *
 *   I_e·dω_e/dt = τ_e(ω_e, u) − τ_c,
 *
 * coupled to the gearbox input, ω_g = G·ω̄ (G = x_g·x_d signed, ω̄ = Σ share_k·ω_k over the
 * driven wheels), by a dry clutch: Coulomb friction that holds ω_e = ω_g while the torque that
 * takes, |τ_c|, stays within its capacity, and otherwise slips with τ_c = ±capacity (the sign
 * of the slip ω_e − ω_g), the way the brake is treated (tyre.ts): backward Euler, locked when
 * the slip would cross zero, the slip never reversed. Capacity:
 *
 *   C = clutchMaxTorqueNm · ramp · clamp((rpm_e − idle)/LAUNCH_BAND_RPM, 0, 1),
 *
 * ramp = 1 − (time left of the shift)/shiftTimeS: a shift opens the clutch and closes it
 * linearly over gearbox.shiftTimeS. The rpm factor is the automatic launch (a centrifugal
 * clutch, or a driver slipping it): at idle the clutch carries nothing, so the engine never
 * stalls, and pulling away it slips at the rpm where C equals the engine's torque. An idle
 * governor holds ω_e ≥ idle. (Estimates, not from the lecture: the 1500 rpm band puts a V8's
 * full-throttle launch near 2000 rpm, a torque converter's typical stall speed.)
 *
 * Power through the gearbox. The lecture's wheel torque from the engine is η·G·τ_e (η the
 * gearbox efficiency, engine braking included); that stays. Slipping, the gearbox gets τ_c and
 * gives G·η·τ_c to the wheels while power flows to them (τ_c·ω_g ≥ 0), G·τ_c when the wheels
 * drive the engine (no loss charged, so no energy is made either way). Locked, the wheels get
 * G·(η·τ_e − I_e·dω_e/dt): the engine's inertia is reflected through the gearing without
 * loss, I_e·G², so the kinetic energy ½·I_e·ω_e² (state.ts kineticEnergyJ) is accounted
 * exactly while the driven wheels turn together (see below), and coasting never gains any.
 * (Engine inertias in TORCS and Speed Dreams car files are 0.1–0.2 kg·m², their shift times
 * 0.15–0.18 s; the defaults here, 0.2 s and 700 N·m ≈ 1.5 × the LS1's peak, are estimates.)
 *
 * Numerics: the locked engine enters the wheel solve implicitly (wheels.ts, tyre.ts and
 * differential.ts read x.wheelInertia and x.omega0): each driven wheel k gets
 *
 *   I_k = I_w + J_k,  J_k = share_k·G²·Î,  Î = I_e − η·min(∂τ_e/∂ω, 0)·dt,
 *   start spin ω_k + J_k·(ω_e − ω_g)/(G·I_k),  drive share_k·η·G·τ_e(ω_e),
 *
 * which is backward Euler for the engine and wheels together with the engine's torque
 * linearised (its falling parts, the limiter and engine braking, implicitly), the engine's
 * change taken as G·(ω_k' − ω_k) at each wheel and its lead over the gearbox (at the step
 * that locks) shared out as momentum. The engine is coupled to ω̄, a weighted mean of the
 * driven spins; giving each wheel the share J_k of its inertia is exact for the mode where the
 * driven wheels change together (straight on, or the one spin of a locked axle of a two-wheel
 * drive) and adds the engine's inertia where it does not belong, to the open differential's
 * left/right mode: the inner wheel of a turn spins up under power as if ≈ J_k heavier (in
 * first gear of the default car I_w 4.3 kg·m² + J_k 10.4). A steady difference of the two
 * spins is not resisted. Exact would be one more unknown, the clutch's torque, shared by all
 * driven wheels in the wheel solve and in the body solve's stiffness (a rank-one term like a
 * locked axle's), which is not done.
 * Slipping, the engine is solved alone, implicitly in τ_e and in the rpm factor of C, and the
 * wheels with the clutch's torque and their own inertia. Which of the two applies is decided
 * as for the brake: solve locked, and if that asks more than C of the clutch, slip.
 */
import * as config from './config';
import type { CarConfig } from './config';
import * as engine from './engine';
import type { CarState } from './state';
import type { StepContext } from './step-context';

// Imports bound once to module constants (see step.ts).
const { WHEEL_COUNT, copyWheels } = config;
const { RADPS_TO_RPM, evalEngineTorqueSlope } = engine;

/**
 * The automatic launch: the clutch's capacity rises from 0 at idle to its full value this many
 * rpm above idle (an estimate; see the module comment).
 */
export const LAUNCH_BAND_RPM = 1500;

/** True when the engine spins on its own: engine drive, slip-ratio wheels, inertia > 0. */
export function engineSpins(cfg: CarConfig): boolean {
  const p = cfg.params;
  return p.engine.inertiaKgM2 > 0 && p.model.drive === 'engine' && p.model.wheels === 'slip';
}

/** The step's clutch work: what stageEngineDrive finds and the later stages use. */
interface ClutchWork {
  /** Signed overall ratio G of the gear. */
  ratio: number;
  /** Engine speed and gearbox input speed G·ω̄ at the start of the step, rad/s. */
  engine0: number;
  gearbox0: number;
  /** Engine torque at ω_e (the driver's throttle), N·m, and its slope, N·m per rad/s. */
  torque0: number;
  slope: number;
  /** The aids' trim of the drive, read as a cut of the engine's torque (0…1; 1 without). */
  trim: number;
  /** Drive torque at the wheels written for the locked try, before the aids, N·m. */
  driveSum: number;
  /** The clutch's capacity with the shift's ramp, before its rpm factor, N·m. */
  capMax: number;
  /** Whether the locked try was solved, whether it held, the slip's sign (±1). */
  tried: boolean;
  locked: boolean;
  sigma: number;
  /** Slipping: the engine's speed at the end of the step, rad/s. */
  engineOut: number;
}

const cw: ClutchWork = {
  ratio: 0,
  engine0: 0,
  gearbox0: 0,
  torque0: 0,
  slope: 0,
  trim: 1,
  driveSum: 0,
  capMax: 0,
  tried: false,
  locked: false,
  sigma: 1,
  engineOut: 0,
};

/** The driven wheels' spins at the start of the step (x.omega0 holds the merged ones). */
const spin0 = new Float64Array(WHEEL_COUNT);

const engineIo: engine.EngineEval = engine.createEngineEval();

/**
 * Numbers in and out of the helpers below (a call that is not inlined would box a number
 * argument or result on the heap): [0] the launch factor and [1] its slope per rad/s at the
 * engine speed [2]; [3] the driven wheels' mean spin Σ share_k·ω_k, rad/s.
 */
const io2 = new Float64Array(4);

/** Σ share_k·ω_k over the driven wheels, rad/s, into io2[3]. */
function drivenSpin(s: CarState, cfg: CarConfig): void {
  let w = 0;
  for (let k = 0; k < WHEEL_COUNT; k++) w += cfg.driveShare[k]! * s.wheelOmegaRadps[k]!;
  io2[3] = w;
}

/** A new car's engine turns at the rpm its wheels impose, at least idle. */
export function startEngine(s: CarState, cfg: CarConfig): void {
  const idle = cfg.params.engine.idleRpm / RADPS_TO_RPM;
  const ratio = cfg.overallRatioByGear[s.gear + 1] ?? 0;
  drivenSpin(s, cfg);
  const w = io2[3]! * ratio;
  s.engineOmegaRadps = ratio !== 0 && w > idle ? w : idle;
  s.clutchShiftS = 0;
  s.clutchSlipRpm = 0;
}

/** The engine's rpm and the clutch's slip for telemetry (the spinning engine's writeEngineRpm). */
export function writeSpinningRpm(s: CarState, cfg: CarConfig): void {
  const ratio = cfg.overallRatioByGear[s.gear + 1] ?? 0;
  const we = s.engineOmegaRadps;
  s.engineRpm = we * RADPS_TO_RPM;
  drivenSpin(s, cfg);
  s.clutchSlipRpm = ratio !== 0 ? (we - io2[3]! * ratio) * RADPS_TO_RPM : 0;
}

/** A shift starts: the clutch opens, to close again over gearbox.shiftTimeS. */
export function openClutch(s: CarState, cfg: CarConfig): void {
  s.clutchShiftS = cfg.params.gearbox.shiftTimeS;
}

/** The clutch's rpm factor at the engine speed io2[2] (rad/s) into io2[0], its slope into io2[1]. */
function launchFactor(cfg: CarConfig): void {
  const f = (io2[2]! * RADPS_TO_RPM - cfg.params.engine.idleRpm) / LAUNCH_BAND_RPM;
  if (f <= 0) {
    io2[0] = 0;
    io2[1] = 0;
  } else if (f >= 1) {
    io2[0] = 1;
    io2[1] = 0;
  } else {
    io2[0] = f;
    io2[1] = RADPS_TO_RPM / LAUNCH_BAND_RPM;
  }
}

/**
 * Step stage 3 with a spinning engine (torques.ts calls it in place of the lecture's drive):
 * the engine's torque at its own speed, the clutch's capacity, and the drive torque of the
 * locked try into x.driveNm (share_k·η·G·τ_e), or none when the clutch cannot hold at all
 * (neutral, or fully open at the start of a shift).
 */
export function stageEngineDrive(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const gb = p.gearbox;
  const ratio = cfg.overallRatioByGear[s.gear + 1]!;
  const we = s.engineOmegaRadps;
  engineIo.coupledRpm = we * RADPS_TO_RPM;
  engineIo.throttle = x.throttle;
  evalEngineTorqueSlope(cfg, engineIo);
  const slope = engineIo.slopeNmPerRpm * RADPS_TO_RPM;
  let ramp = 1;
  if (s.clutchShiftS > 0 && gb.shiftTimeS > 0) {
    ramp = 1 - s.clutchShiftS / gb.shiftTimeS;
    ramp = ramp < 0 ? 0 : ramp > 1 ? 1 : ramp;
  }
  cw.ratio = ratio;
  cw.engine0 = we;
  drivenSpin(s, cfg);
  cw.gearbox0 = io2[3]! * ratio;
  cw.torque0 = engineIo.torqueNm;
  cw.slope = slope < 0 ? slope : 0;
  cw.capMax = gb.clutchMaxTorqueNm * ramp;
  cw.tried = ratio !== 0 && cw.capMax > 0;
  cw.locked = false;
  cw.trim = 1;
  const wheelTorque = cw.tried ? engineIo.torqueNm * ratio * gb.efficiency : 0;
  if (cw.tried) {
    // The locked try's inertia of the driven wheels, for the aids (refined after them).
    const iHat = p.engine.inertiaKgM2 - gb.efficiency * cw.slope * x.dt;
    for (let k = 0; k < WHEEL_COUNT; k++) {
      const share = cfg.driveShare[k]!;
      if (share > 0) x.wheelInertia[k] = cfg.wheelInertiaKgM2 + share * ratio * ratio * iHat;
    }
  }
  const driveNm = x.driveNm;
  for (let k = 0; k < WHEEL_COUNT; k++) driveNm[k] = wheelTorque * cfg.driveShare[k]!;
  cw.driveSum = wheelTorque;
  x.wheelTorque = wheelTorque;
  x.clutchOn = true;
}

/**
 * Before the wheel solve (wheels.ts, after the aids): reads the aids' trim; for the locked
 * try merges the engine into the driven wheels (inertia J_k, start spin with the engine's
 * momentum); without one, solves the slipping engine now and writes the clutch's drive.
 */
export function clutchBeforeWheels(cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  copyWheels(spin0, x.omega0);
  let sum = 0;
  for (let k = 0; k < WHEEL_COUNT; k++) sum += x.driveNm[k]!;
  const trim = cw.driveSum !== 0 ? sum / cw.driveSum : 1;
  cw.trim = trim > 0 ? trim : 0;
  if (!cw.tried) {
    cw.sigma = cw.engine0 >= cw.gearbox0 ? 1 : -1;
    slip(cfg, x);
    return;
  }
  const g = cw.ratio;
  const iHat = p.engine.inertiaKgM2 - p.gearbox.efficiency * cw.trim * cw.slope * x.dt;
  const iw = cfg.wheelInertiaKgM2;
  // The engine's lead over the gearbox, as a wheel spin (0 once locked): its momentum is shared
  // out as the same shift of every driven wheel's start spin, not a pull towards their mean.
  const lead = (cw.engine0 - cw.gearbox0) / g;
  for (let k = 0; k < WHEEL_COUNT; k++) {
    const share = cfg.driveShare[k]!;
    if (share === 0) continue;
    const j = share * g * g * iHat;
    const ik = iw + j;
    x.wheelInertia[k] = ik;
    x.omega0[k] = spin0[k]! + (j * lead) / ik;
  }
}

/**
 * After the wheel solve: does the locked try hold? The clutch torque it asks is
 * τ_c = τ_e + (∂τ_e/∂ω − I_e/dt)·(ω_e' − ω_e), ω_e' = G·ω̄'; it holds if |τ_c| ≤ C(ω_e').
 * If not, the clutch slips the way τ_c pushes: the engine is solved alone, the wheels get
 * their start spins, own inertia and the clutch's torque back, and true is returned for the
 * caller to solve them again.
 */
export function clutchAfterWheels(s: CarState, cfg: CarConfig, x: StepContext): boolean {
  if (!cw.tried) return false;
  const p = cfg.params;
  drivenSpin(s, cfg);
  const we1 = io2[3]! * cw.ratio;
  const d = we1 - cw.engine0;
  const tc = cw.trim * cw.torque0 + (cw.trim * cw.slope - p.engine.inertiaKgM2 / x.dt) * d;
  io2[2] = we1;
  launchFactor(cfg);
  const cap = cw.capMax * io2[0]!;
  if (tc <= cap && tc >= -cap) {
    cw.locked = true;
    return false;
  }
  cw.sigma = tc > 0 ? 1 : -1;
  copyWheels(x.omega0, spin0);
  const iw = cfg.wheelInertiaKgM2;
  for (let k = 0; k < WHEEL_COUNT; k++) x.wheelInertia[k] = iw;
  slip(cfg, x);
  return true;
}

/**
 * The slipping clutch: the engine alone by backward Euler,
 *
 *   I_e·(ω' − ω_e)/dt = trim·τ_e(ω') − σ·C(ω'),
 *
 * kept at idle if it would fall below (the idle governor), then the clutch's torque
 * σ·C(ω') through the gearbox to the driven wheels (η while the engine drives them).
 */
function slip(cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const e = p.engine;
  const g = cw.ratio;
  const ie = e.inertiaKgM2;
  const iOverDt = ie / x.dt;
  const w0 = cw.engine0;
  const trim = cw.trim;
  const c = g !== 0 ? cw.sigma * cw.capMax : 0;
  const idle = e.idleRpm / RADPS_TO_RPM;
  engineIo.throttle = x.throttle;
  let om = idle;
  engineIo.coupledRpm = e.idleRpm;
  evalEngineTorqueSlope(cfg, engineIo);
  // At idle the clutch carries nothing (its rpm factor is 0).
  const gIdle = iOverDt * (idle - w0) - trim * engineIo.torqueNm;
  if (gIdle < 0) {
    // A root above idle: the torque is at most u·max(curve) + |C|, which brackets it.
    let top = 0;
    const ys = cfg.curveNm;
    for (let i = 0; i < ys.length; i++) if (ys[i]! > top) top = ys[i]!;
    let lo = idle;
    let hi = w0 + (trim * x.throttle * top + (c < 0 ? -c : c)) / iOverDt;
    if (hi < lo) hi = lo;
    om = w0 < lo ? lo : w0 > hi ? hi : w0;
    for (let iter = 0; iter < 60; iter++) {
      engineIo.coupledRpm = om * RADPS_TO_RPM;
      evalEngineTorqueSlope(cfg, engineIo);
      io2[2] = om;
      launchFactor(cfg);
      const res = iOverDt * (om - w0) - trim * engineIo.torqueNm + c * io2[0]!;
      const der = iOverDt - trim * engineIo.slopeNmPerRpm * RADPS_TO_RPM + c * io2[1]!;
      if (res === 0) break;
      if (res > 0) hi = om;
      else lo = om;
      const scale = 1 + om;
      let next = der > 0 ? om - res / der : 0.5 * (lo + hi);
      // The residual is piecewise linear: Newton is exact within a segment; bisect when it
      // leaves the bracket (a kink between).
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const step = next > om ? next - om : om - next;
      om = next;
      if (step <= 1e-12 * scale || hi - lo <= 1e-12 * scale) break;
    }
  }
  io2[2] = om;
  launchFactor(cfg);
  const tc = c * io2[0]!;
  cw.engineOut = om;
  cw.locked = false;
  // Power into the gearbox τ_c·ω_g ≥ 0: the engine drives the wheels, through the efficiency.
  const eta = tc * cw.gearbox0 >= 0 ? p.gearbox.efficiency : 1;
  const wheelTorque = g * tc * eta;
  const driveNm = x.driveNm;
  for (let k = 0; k < WHEEL_COUNT; k++) driveNm[k] = wheelTorque * cfg.driveShare[k]!;
  x.wheelTorque = wheelTorque;
}

/**
 * The end of the step (gearbox.ts, before the automatic): the engine's new speed, locked
 * ω_e' = G·ω̄' from the wheels' final spins; slipping its own, unless the slip crossed zero
 * (then it locks); at least idle. The drive at the wheels for telemetry; the shift's clock.
 */
export function clutchEndStep(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const g = cw.ratio;
  drivenSpin(s, cfg);
  const wg = io2[3]! * g;
  let we: number;
  if (cw.locked) {
    we = wg;
    const ie = p.engine.inertiaKgM2;
    x.wheelTorque =
      g * (p.gearbox.efficiency * cw.trim * cw.torque0 - (ie / x.dt) * (we - cw.engine0));
  } else {
    we = cw.engineOut;
    if (g !== 0 && (cw.sigma > 0 ? we < wg : we > wg)) we = wg;
  }
  const idle = p.engine.idleRpm / RADPS_TO_RPM;
  s.engineOmegaRadps = we > idle ? we : idle;
  if (s.clutchShiftS > 0) {
    const left = s.clutchShiftS - x.dt;
    s.clutchShiftS = left > 0 ? left : 0;
  }
}
