/**
 * An engine that spins, and a clutch (beyond the lecture; `engine.inertiaKgM2` > 0 with the
 * engine drive and slip-ratio wheels): the engine's speed ω_e is a state of its own,
 * I_e·dω_e/dt = τ_e(ω_e, u) − τ_c, coupled to the gearbox input ω_g = G·ω̄ by a dry clutch
 * that holds while |τ_c| stays within its capacity
 * C = clutchMaxTorqueNm · ramp · clamp((rpm_e − idle)/LAUNCH_BAND_RPM, 0, 1) and otherwise slips
 * at τ_c = ±C (backward Euler, locked when the slip would cross zero, as the brake). Locked, the
 * engine enters the wheel solve implicitly as inertia J_k = share_k·G²·Î on each driven wheel
 * (x.wheelInertia, x.omega0); slipping, it is solved alone. Solve locked first, and slip if that
 * asks more than C. The derivation, the power through the gearbox, the numerics and what is left
 * out: docs/model.md#the-clutchs-equations. The stages hand over through x.clutch
 * (step-context.ts ClutchWork).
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

/**
 * Numbers in and out of the helpers below, within one stage (a call that is not inlined would
 * box a number argument or result on the heap). The hand-over between stages is x.clutch
 * (step-context.ts ClutchWork).
 */
interface ClutchIo {
  /** In: the engine speed at which launchFactor evaluates, rad/s. */
  engineRadps: number;
  /** Out of launchFactor: the clutch's rpm factor, 0…1, and its slope per rad/s. */
  launch: number;
  launchSlope: number;
  /** Out of drivenSpin: the driven wheels' mean spin Σ share_k·ω_k, rad/s. */
  drivenRadps: number;
}

// Stryker disable next-line ObjectLiteral: every field of io is written before it is read (drivenSpin, launchFactor, the callers' io.engineRadps)
const io: ClutchIo = { engineRadps: 0, launch: 0, launchSlope: 0, drivenRadps: 0 };

/** Σ share_k·ω_k over the driven wheels, rad/s, into io.drivenRadps. */
function drivenSpin(s: CarState, cfg: CarConfig): void {
  let w = 0;
  for (let k = 0; k < WHEEL_COUNT; k++) w += cfg.driveShare[k]! * s.wheelOmegaRadps[k]!;
  io.drivenRadps = w;
}

/** A new car's engine turns at the rpm its wheels impose, at least idle. */
export function startEngine(s: CarState, cfg: CarConfig): void {
  const idle = cfg.params.engine.idleRpm / RADPS_TO_RPM;
  const ratio = cfg.overallRatioByGear[s.gear + 1] ?? 0;
  drivenSpin(s, cfg);
  const w = io.drivenRadps * ratio;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: in neutral w = ω̄·0 = ±0 is never above idle, and at w = idle both give idle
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
  s.clutchSlipRpm = ratio !== 0 ? (we - io.drivenRadps * ratio) * RADPS_TO_RPM : 0;
}

/** A shift starts: the clutch opens, to close again over gearbox.shiftTimeS. */
export function openClutch(s: CarState, cfg: CarConfig): void {
  s.clutchShiftS = cfg.params.gearbox.shiftTimeS;
}

/** The clutch's rpm factor at io.engineRadps into io.launch, its slope per rad/s into io.launchSlope. */
function launchFactor(cfg: CarConfig): void {
  const f = (io.engineRadps * RADPS_TO_RPM - cfg.params.engine.idleRpm) / LAUNCH_BAND_RPM;
  // Stryker disable next-line EqualityOperator: search cost: at f = 0 the factor is 0 either way; only its one-sided slope differs, which steers the slipping engine's Newton alone (same root)
  if (f <= 0) {
    io.launch = 0;
    io.launchSlope = 0;
  } else if (
    // Stryker disable next-line EqualityOperator: search cost: at f = 1 the factor is 1 either way; only its one-sided slope differs, which steers the slipping engine's Newton alone (same root)
    f >= 1
  ) {
    io.launch = 1;
    io.launchSlope = 0;
  } else {
    io.launch = f;
    io.launchSlope = RADPS_TO_RPM / LAUNCH_BAND_RPM;
  }
}

/**
 * Step stage 3 with a spinning engine (torques.ts calls it in place of the lecture's drive):
 * the engine's torque at its own speed, the clutch's capacity, and the drive torque of the
 * locked try into x.driveNm (share_k·η·G·τ_e), or none when the clutch cannot hold at all
 * (neutral, or fully open at the start of a shift).
 */
export function stageEngineDrive(s: CarState, cfg: CarConfig, x: StepContext): void {
  const cw = x.clutch;
  const engineIo = x.clutch.engine;
  const p = cfg.params;
  const gb = p.gearbox;
  const ratio = cfg.overallRatioByGear[s.gear + 1]!;
  const we = s.engineOmegaRadps;
  engineIo.coupledRpm = we * RADPS_TO_RPM;
  engineIo.throttle = x.throttle;
  evalEngineTorqueSlope(cfg, engineIo);
  const slope = engineIo.slopeNmPerRpm * RADPS_TO_RPM;
  let ramp = 1;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: a clock of 0 gives ramp = 1 − 0/T = 1 either way (T > 0 still guarded), and the clock is never below 0
  if (s.clutchShiftS > 0 && gb.shiftTimeS > 0) {
    // Below 1 for a clock > 0; below 0 when the clock outlasts T (T shortened mid-shift).
    ramp = 1 - s.clutchShiftS / gb.shiftTimeS;
    // Stryker disable next-line EqualityOperator: at a ramp of 0 both give 0
    ramp = ramp < 0 ? 0 : ramp;
  }
  cw.ratio = ratio;
  cw.engine0 = we;
  drivenSpin(s, cfg);
  cw.gearbox0 = io.drivenRadps * ratio;
  cw.torque0 = engineIo.torqueNm;
  // Stryker disable next-line EqualityOperator: at a slope of ±0 both give a zero, which multiplies and adds as 0
  cw.slope = slope < 0 ? slope : 0;
  cw.capMax = gb.clutchMaxTorqueNm * ramp;
  cw.tried = ratio !== 0 && cw.capMax > 0;
  // Stryker disable next-line BooleanLiteral: every path writes cw.locked again before clutchEndStep reads it (the hold writes true, slip() false)
  cw.locked = false;
  cw.trim = 1;
  const wheelTorque = cw.tried ? engineIo.torqueNm * ratio * gb.efficiency : 0;
  if (cw.tried) {
    // The locked try's inertia of the driven wheels, for the aids (refined after them).
    const iHat = p.engine.inertiaKgM2 - gb.efficiency * cw.slope * x.dt;
    // Stryker disable next-line EqualityOperator: the pass at k = 4 reads driveShare[4], undefined, and writes past a 4-element Float64Array, which ignores it
    for (let k = 0; k < WHEEL_COUNT; k++) {
      const share = cfg.driveShare[k]!;
      if (share > 0) x.wheelInertia[k] = cfg.wheelInertiaKgM2 + share * ratio * ratio * iHat;
    }
  }
  const driveNm = x.driveNm;
  // Stryker disable next-line EqualityOperator: the pass at k = 4 writes past a 4-element Float64Array, which ignores it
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
  const cw = x.clutch;
  const spin0 = x.clutch.spin0;
  const p = cfg.params;
  copyWheels(spin0, x.omega0);
  let sum = 0;
  for (let k = 0; k < WHEEL_COUNT; k++) sum += x.driveNm[k]!;
  const trim = cw.driveSum !== 0 ? sum / cw.driveSum : 1;
  // Stryker disable next-line EqualityOperator: at a trim of ±0 it keeps −0 rather than 0, which multiplies and adds as 0
  cw.trim = trim > 0 ? trim : 0;
  if (!cw.tried) {
    // Stryker disable next-line EqualityOperator: without a try the capacity is 0 (neutral or fully open), so c = σ·0 and no crossing can lock: σ at equality changes nothing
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
  // Stryker disable next-line EqualityOperator: the pass at k = 4 reads driveShare[4], undefined, and writes past a 4-element Float64Array, which ignores it
  for (let k = 0; k < WHEEL_COUNT; k++) {
    const share = cfg.driveShare[k]!;
    // Stryker disable next-line ConditionalExpression: an undriven wheel gets j = 0: the same inertia I_w and start spin + 0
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
  const cw = x.clutch;
  const spin0 = x.clutch.spin0;
  if (!cw.tried) return false;
  const p = cfg.params;
  drivenSpin(s, cfg);
  const we1 = io.drivenRadps * cw.ratio;
  const d = we1 - cw.engine0;
  const tc = cw.trim * cw.torque0 + (cw.trim * cw.slope - p.engine.inertiaKgM2 / x.dt) * d;
  io.engineRadps = we1;
  launchFactor(cfg);
  const cap = cw.capMax * io.launch;
  if (tc <= cap && tc >= -cap) {
    cw.locked = true;
    return false;
  }
  // Stryker disable next-line EqualityOperator: tc = 0 has held above (the capacity is ≥ 0), so tc is not 0 here
  cw.sigma = tc > 0 ? 1 : -1;
  copyWheels(x.omega0, spin0);
  const iw = cfg.wheelInertiaKgM2;
  // Stryker disable next-line EqualityOperator: the pass at k = 4 writes past a 4-element Float64Array, which ignores it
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
  const cw = x.clutch;
  const engineIo = x.clutch.engine;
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
  // Stryker disable next-line ConditionalExpression,EqualityOperator: the residual at idle is gIdle ≥ 0, so a search ends at or below idle, where the rpm factor and the drive are 0 and the end holds the engine at idle
  if (gIdle < 0) {
    // A root above idle: the torque is at most u·max(curve) + |C|, which brackets it.
    let top = 0;
    const ys = cfg.curveNm;
    // Stryker disable next-line EqualityOperator: ys[n] is undefined and undefined > top is false; >= assigns an equal value
    for (let i = 0; i < ys.length; i++) if (ys[i]! > top) top = ys[i]!;
    let lo = idle;
    // Stryker disable next-line EqualityOperator: at c = ±0 both give a zero
    let hi = w0 + (trim * x.throttle * top + (c < 0 ? -c : c)) / iOverDt;
    // Stryker disable next-line ConditionalExpression,EqualityOperator: a rounding guard: with gIdle < 0, I/dt·(idle − ω_e) < trim·τ_e(idle) ≤ trim·u·max(curve), so hi > lo in exact arithmetic
    if (hi < lo) hi = lo;
    // The start: ω_e, raised to idle; hi ≥ ω_e already (a sum ≥ 0 added to it).
    // Stryker disable next-line ConditionalExpression,EqualityOperator: search cost: the start at idle or at ω_e below it, whose residual only moves lo (same root)
    om = w0 < lo ? lo : w0;
    // Stryker disable next-line EqualityOperator,UpdateOperator: search cost: the iteration cap, which the tolerances reach first (same root)
    for (let iter = 0; iter < 60; iter++) {
      engineIo.coupledRpm = om * RADPS_TO_RPM;
      evalEngineTorqueSlope(cfg, engineIo);
      io.engineRadps = om;
      launchFactor(cfg);
      const res = iOverDt * (om - w0) - trim * engineIo.torqueNm + c * io.launch;
      const der = iOverDt - trim * engineIo.slopeNmPerRpm * RADPS_TO_RPM + c * io.launchSlope;
      // Stryker disable next-line ConditionalExpression: at a residual of 0 Newton's step is 0 and the stop below ends on the same ω
      if (res === 0) break;
      // Stryker disable next-line EqualityOperator: a residual of 0 has stopped the search just above
      if (res > 0) hi = om;
      else lo = om;
      const scale = 1 + om;
      // Stryker disable next-line ConditionalExpression,EqualityOperator,ArithmeticOperator: search cost: a Newton step on a slope ≤ 0, or a midpoint below lo, is bisected by the bracket's guard (same root)
      let next = der > 0 ? om - res / der : 0.5 * (lo + hi);
      // The residual is piecewise linear: Newton is exact within a segment, so from the root
      // its step is a rounding's. Stop on it before the bracket's guard: that step can land on
      // the end just moved to om, which the guard would bisect away.
      // Stryker disable next-line EqualityOperator,ArithmeticOperator: search cost: a step measured too long only skips the stop on Newton's step (same root, more steps)
      let step = next > om ? next - om : om - next;
      // Stryker disable next-line EqualityOperator,ArithmeticOperator: search cost: the Newton stop, stricter or looser by its scale (same root to the tolerance)
      if (step <= 1e-12 * scale) {
        om = next;
        break;
      }
      // Bisect when Newton leaves the bracket (a kink between).
      // Stryker disable next-line ConditionalExpression,EqualityOperator: search cost: the bracket's guard, stronger or weaker; each iterate still moves an end by its residual's sign (same root)
      if (!(next > lo && next < hi)) {
        next = 0.5 * (lo + hi);
        // Stryker disable next-line EqualityOperator,ArithmeticOperator: search cost: the bisection's step, read only by the stop below (same root, more steps)
        step = next > om ? next - om : om - next;
      }
      om = next;
      // Stryker disable next-line ConditionalExpression,LogicalOperator,EqualityOperator,ArithmeticOperator: search cost: the stops after a bisection, stricter or gone; Newton's own stop ends the search (same root)
      if (step <= 1e-12 * scale || hi - lo <= 1e-12 * scale) break;
    }
  }
  io.engineRadps = om;
  launchFactor(cfg);
  const tc = c * io.launch;
  cw.engineOut = om;
  // Stryker disable next-line BooleanLiteral: every path writes cw.locked again before clutchEndStep reads it (the hold writes true, slip() false)
  cw.locked = false;
  // Power into the gearbox τ_c·ω_g ≥ 0: the engine drives the wheels, through the efficiency.
  const eta = tc * cw.gearbox0 >= 0 ? p.gearbox.efficiency : 1;
  const wheelTorque = g * tc * eta;
  const driveNm = x.driveNm;
  // Stryker disable next-line EqualityOperator: the pass at k = 4 writes past a 4-element Float64Array, which ignores it
  for (let k = 0; k < WHEEL_COUNT; k++) driveNm[k] = wheelTorque * cfg.driveShare[k]!;
  x.wheelTorque = wheelTorque;
}

/**
 * The end of the step (gearbox.ts, before the automatic): the engine's new speed, locked
 * ω_e' = G·ω̄' from the wheels' final spins; slipping its own, unless the slip crossed zero
 * with some capacity at that speed (then it locks); at least idle. The drive at the wheels for telemetry; the shift's clock.
 */
export function clutchEndStep(s: CarState, cfg: CarConfig, x: StepContext): void {
  const cw = x.clutch;
  const p = cfg.params;
  const g = cw.ratio;
  drivenSpin(s, cfg);
  const wg = io.drivenRadps * g;
  let we: number;
  if (cw.locked) {
    we = wg;
    const ie = p.engine.inertiaKgM2;
    x.wheelTorque =
      g * (p.gearbox.efficiency * cw.trim * cw.torque0 - (ie / x.dt) * (we - cw.engine0));
  } else {
    we = cw.engineOut;
    // The slip crossed zero: the clutch grabs and locks, as the brake does, if it can carry a
    // torque at that speed at all; fully open (a shift's first step) or below its launch band,
    // the engine keeps its own speed and passes the gearbox's.
    // Stryker disable next-line ConditionalExpression,EqualityOperator: in neutral σ = +1 and the engine ≥ idle > 0 = G·ω̄, so no crossing; σ is ±1; at we = wg both give wg
    if (g !== 0 && (cw.sigma > 0 ? we < wg : we > wg)) {
      io.engineRadps = we;
      launchFactor(cfg);
      if (cw.capMax * io.launch > 0) we = wg;
    }
  }
  const idle = p.engine.idleRpm / RADPS_TO_RPM;
  // Stryker disable next-line EqualityOperator: at an engine speed of idle both give idle
  s.engineOmegaRadps = we > idle ? we : idle;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: a clock of 0 gives max(0 − dt, 0) = 0 again
  if (s.clutchShiftS > 0) {
    const left = s.clutchShiftS - x.dt;
    // Stryker disable next-line EqualityOperator: at a time left of 0 both give 0
    s.clutchShiftS = left > 0 ? left : 0;
  }
}
