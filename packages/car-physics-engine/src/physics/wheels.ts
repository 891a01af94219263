/**
 * Step stage 4: the longitudinal tyre forces and the wheels' spin (lecture: wheel angular
 * velocity and slip ratio; docs/model.md#errata-and-sources, errata 1, 2 and 8), or rolling wheels
 * limited
 * by their grip (lecture: weight transfer).
 */
import * as config from './config';
import type { CarConfig } from './config';
import * as magicFormula from './magic-formula';
import * as relaxation from './relaxation';
import type { CarState } from './state';
import type { StepContext } from './step-context';
import * as tyre from './tyre';
import type { WheelSolve } from './tyre';
import * as differential from './differential';
import * as clutch from './clutch';
import * as centre from './centre-differential';
import * as slideStage from './slide-demands';

// Imports bound once to module constants (see step.ts).
const { FL, FR, RL, RR, WHEEL_COUNT, copyWheels } = config;
const { solveWheelOmega } = tyre;
const { mfWheel, mfSecants, MF_IO } = magicFormula;
const { carcassDamping, damping } = relaxation;
const { solveAxle, AXLE_SLIPS } = differential;
const { clutchBeforeWheels, clutchAfterWheels } = clutch;
const { solveCentre } = centre;
const { slideDemands } = slideStage;

// Stryker disable next-line ObjectLiteral: the record's first values: stageWheels and solveWheels write every field a solver reads before it reads it, and the outputs are written by the solvers
const wheel: WheelSolve = {
  omegaRadps: 0,
  groundSpeedMps: 0,
  slipDenomMps: 1,
  loadN: 0,
  lateralDemand: 0,
  driveNm: 0,
  brakeNm: 0,
  radiusM: 1,
  inertiaPerStep: 1000,
  slipGain: 1,
  mu: 1,
  // Stryker disable next-line BooleanLiteral: a first value: stageWheels writes `circle` once a step before any solver reads it
  circle: true,
  // Stryker disable next-line BooleanLiteral: a first value: stageWheels writes `slideBlend` once a step before any solver reads it
  slideBlend: false,
  patchLatMps: 0,
  dt: 0.001,
  omegaOutRadps: 0,
  forceN: 0,
  demand: 0,
  slopeNPerMps: 0,
  forceAtRestN: 0,
  slopeAtRestNPerMps: 0,
  // Stryker disable next-line BooleanLiteral: `held` is an output, written by every solver before it is read
  held: false,
  slipAngleRad: 0,
  frictionN: 0,
  latSecantNPerRad: 0,
  relaxLengthM: 0,
  relaxSlip: 0,
  floorMps: 0.5,
  relaxQc: 0,
  relaxGain: 0,
  dampNsPerM: 0,
  mfK: 0,
  mfFc: 0,
  mfCap: 0,
};

/**
 * Each wheel's spin by a backward-Euler step and its longitudinal tyre force. For the body
 * solve, each wheel also gives the stiffness c = −∂F_x/∂v it shows the body once its own spin
 * has responded (the two in series): a free wheel c = k·(I/dt)/(I/dt + r²·k), a wheel the
 * brake holds c = k; and its spin's response to the ground speed, x.wheelResp. A driven axle
 * with a locked or limited-slip differential is then solved again as one (differential.ts).
 */
export function stageWheels(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  x.centreHeld = false;
  const slideOn = x.slideOn;
  slideOn[0] = 0;
  slideOn[1] = 0;
  slideOn[2] = 0;
  slideOn[3] = 0;
  if (p.model.wheels === 'slip') {
    // What every wheel's solve shares, set once a step.
    wheel.radiusM = p.wheels.radiusM;
    wheel.circle = p.model.frictionCircle;
    wheel.dt = x.dt;
    wheel.floorMps = p.tyres.slipSpeedFloorMps;
    wheel.relaxLengthM = x.sigma;
    wheel.slideBlend = wheel.circle && x.dynamic;
    // The lecture tyre past its peak: its lateral demands turned towards the sliding velocity.
    if (wheel.slideBlend && !x.mfTyre) slideDemands(s, cfg, x);
    copyWheels(x.omega0, s.wheelOmegaRadps);
    // x.wheelInertia is I_w, or more for the driven wheels (torques.ts, clutch.ts). An engine with inertia (clutch.ts): the locked clutch's try merges it into the driven
    // wheels; if it asks more than the clutch holds, the wheels are solved again, slipping.
    if (x.clutchOn) clutchBeforeWheels(cfg, x);
    solveAll(s, cfg, x);
    if (x.clutchOn && clutchAfterWheels(s, cfg, x)) solveAll(s, cfg, x);
  } else {
    rollingWheels(s, cfg, x);
  }
}

/** Every wheel on its own, then each driven axle with a locked or limited-slip differential. */
function solveAll(s: CarState, cfg: CarConfig, x: StepContext): void {
  x.centreHeld = false;
  if (x.centreDiff) {
    // A locked or limited-slip centre differential: each axle solved at trial torques
    // (centre-differential.ts).
    solveCentre(s, cfg, x, solveAxleWheels);
    return;
  }
  // A driven axle held by its differential on the lecture tyre is solved as one first
  // (differential.ts), which needs only its tyres' coefficients, not their open solutions.
  // Stryker disable next-line ConditionalExpression: a paired axle's wheels solved on their own first as well: solveAxle then overwrites every output the step reads, and spinInvDen, left, is zeroed by the centre's branch
  const paired = x.axleDiff && !x.mfTyre;
  // Stryker disable next-line ConditionalExpression: a paired axle's wheels solved on their own first as well: solveAxle then overwrites every output the step reads, and spinInvDen, left, is zeroed by the centre's branch
  if (!paired) solveWheels(s, cfg, x, 0, WHEEL_COUNT);
  else {
    // Stryker disable next-line EqualityOperator: driveShare[4] is undefined, so the extra pass does nothing (`undefined > 0` is false)
    for (let k = 0; k < WHEEL_COUNT; k++) {
      // Stryker disable next-line ConditionalExpression: solveWheels writes the same a, μ·W and s_y for a driven wheel (lectureTyreCoefficients' formulas) before solveAxle overwrites its outputs
      if (cfg.driveShare[k]! > 0) lectureTyreCoefficients(s, cfg, x, k);
      else solveWheels(s, cfg, x, k, k + 1);
    }
  }
  x.pairOn[0] = 0;
  x.pairOn[1] = 0;
  if (x.axleDiff) {
    // A limited-slip axle past its bound goes back to its wheels, with the biased torques.
    if (cfg.driveShare[FL]! > 0 && solveAxle(s, cfg, x, 0) === AXLE_SLIPS) {
      solveWheels(s, cfg, x, FL, FR + 1);
    }
    if (cfg.driveShare[RL]! > 0 && solveAxle(s, cfg, x, 1) === AXLE_SLIPS) {
      solveWheels(s, cfg, x, RL, RR + 1);
    }
  }
}

/**
 * Driven axle `axle` (0 front, 1 rear) on its own at its wheels' drive torques x.driveNm, as
 * solveAll solves it: two wheels on their own (an open differential), or as one (differential.ts,
 * its limited-slip axle past its bound on its own again). x.spinInvDen is 0 for an axle solved
 * as one (x.pairOn and x.pairDen give its response).
 */
function solveAxleWheels(s: CarState, cfg: CarConfig, x: StepContext, axle: number): void {
  const k1 = 2 * axle;
  const k2 = k1 + 1;
  if (!x.axleDiff) {
    solveWheels(s, cfg, x, k1, k2 + 1);
    x.pairOn[axle] = 0;
    return;
  }
  // Stryker disable next-line ConditionalExpression: a lecture-tyre axle solved on its own first as well: solveAxle then overwrites every output the step reads (see `paired` above)
  if (x.mfTyre) {
    solveWheels(s, cfg, x, k1, k2 + 1);
  } else {
    lectureTyreCoefficients(s, cfg, x, k1);
    lectureTyreCoefficients(s, cfg, x, k2);
  }
  x.pairOn[axle] = 0;
  if (solveAxle(s, cfg, x, axle) === AXLE_SLIPS) {
    solveWheels(s, cfg, x, k1, k2 + 1);
  } else {
    x.spinInvDen[k1] = 0;
    x.spinInvDen[k2] = 0;
  }
}

/**
 * The lecture tyre's coefficients of wheel k for an axle solve, as `solveWheel` leaves them:
 * x.aSlip = C_t/(max(|v|, floor)·μ_k), x.fmaxN = μ_k·W, x.sySlip (the lateral demand on the
 * circle), with μ_k = μ·g_k the friction of the surface under the wheel (s.wheelGrip).
 */
function lectureTyreCoefficients(s: CarState, cfg: CarConfig, x: StepContext, k: number): void {
  const p = cfg.params;
  const floor = p.tyres.slipSpeedFloorMps;
  const mu = p.tyres.frictionCoefficient * s.wheelGrip[k]!;
  const gs = x.groundSpeed[k]!;
  // Stryker disable next-line EqualityOperator: at |v| = floor both branches give the same denominator
  const d = Math.abs(gs) > floor ? Math.abs(gs) : floor;
  x.aSlip[k] = p.tyres.tractionStiffness / (d * mu);
  x.fmaxN[k] = mu * s.wheelLoadN[k]!;
  x.sySlip[k] = p.model.frictionCircle ? x.lateralDemand[k]! : 0;
}

/**
 * Solves wheels `from` … `to − 1` each on its own (an open differential, or a wheel without
 * drive) from its spin at the start of the step, x.omega0[k], and its drive torque x.driveNm[k].
 * One call for a range: the four wheels of a car with open differentials cost one call, not four.
 */
export function solveWheels(
  s: CarState,
  cfg: CarConfig,
  x: StepContext,
  from: number,
  to: number,
): void {
  // The module's record in a local: V8 reloads and re-checks a module-level object at every
  // use after a store (about 100 ns a step here); a local it checks once.
  const w = wheel;
  // w.radiusM, .circle, .dt, .floorMps and .relaxLengthM are set by stageWheels; .mu per wheel.
  const r = w.radiusM;
  const floor = w.floorMps;
  const relax = x.relax;
  const mfTyre = x.mfTyre;
  const loads = s.wheelLoadN;
  const grip = s.wheelGrip;
  const ct = cfg.params.tyres.tractionStiffness;
  const muRoad = cfg.params.tyres.frictionCoefficient;
  for (let k = from; k < to; k++) {
    // I_w, or with a locked clutch I_w + the wheel's share of the engine's (x.wheelInertia).
    const iwOverDt = x.wheelInertia[k]! / x.dt;
    w.inertiaPerStep = iwOverDt;
    const gs = x.groundSpeed[k]!;
    // Stryker disable next-line EqualityOperator: at v = ±floor both branches give the same denominator
    const d = gs > floor ? gs : gs < -floor ? -gs : floor;
    const load = loads[k]!;
    w.omegaRadps = x.omega0[k]!;
    w.groundSpeedMps = gs;
    w.slipDenomMps = d;
    w.loadN = load;
    w.driveNm = x.driveNm[k]!;
    w.brakeNm = x.brakeNm[k]!;
    w.patchLatMps = x.patchLat[k]!;
    if (mfTyre) {
      const mfLong = cfg.mfLong;
      const frictionN = x.frictionN[k]!;
      w.slipAngleRad = k < RL ? x.alphaF : x.alphaR;
      w.frictionN = frictionN;
      w.relaxSlip = s.relaxedSlipRatio[k]!;
      // Stryker disable next-line ConditionalExpression: the carcass damping is computed without relaxation too, but w.dampNsPerM takes 0 then (below)
      if (relax) {
        damping[1] = frictionN;
        damping[2] = load;
        damping[3] = x.sigma;
        // Stryker disable next-line EqualityOperator: at ±0 both give a zero, which relaxation.ts reads as a speed in 1 − speed/floor, where its sign is lost
        damping[4] = gs < 0 ? -gs : gs;
        damping[5] = floor;
        carcassDamping(mfLong);
      }
      w.dampNsPerM = relax ? damping[0]! : 0;
      mfWheel(w, mfLong, cfg.mfLat);
      x.latSecant[k] = w.latSecantNPerRad;
      x.relaxQc[k] = w.relaxQc;
      x.relaxGain[k] = w.relaxGain;
      x.mfK[k] = w.mfK;
      x.mfFc[k] = w.mfFc;
      x.mfCap[k] = w.mfCap;
    } else {
      // μ_k = μ·g_k, the friction of the surface under the wheel (× 1 is exact).
      const mu = muRoad * grip[k]!;
      w.mu = mu;
      const a = ct / (d * mu);
      const sy = x.lateralDemand[k]!;
      w.slipGain = a;
      w.lateralDemand = sy;
      solveWheelOmega(w);
      // The tyre's coefficients for an axle solved as one (differential.ts).
      x.aSlip[k] = a;
      x.fmaxN[k] = mu * load;
      x.sySlip[k] = w.circle ? sy : 0;
    }
    const om = w.omegaOutRadps;
    const force = w.forceN;
    s.wheelOmegaRadps[k] = om;
    x.forceLong[k] = force;
    s.gripDemand[k] = w.demand;
    // The tyre as a damper on the slip velocity u = ω·r − v: F_x = k·u with the secant
    // k = F_x/u frozen over the step (the tangent where u = 0). A sliding tyre then slows
    // the slip without ever pushing it through zero within a step, as Coulomb friction does.
    x.restForce[k] = w.forceAtRestN;
    x.restSlope[k] = w.slopeAtRestNPerMps;
    const u = om * r - gs;
    // With relaxation the force is affine in u (it remembers its slip): its tangent.
    const kk = relax ? w.slopeNPerMps : u > 1e-9 || u < -1e-9 ? force / u : w.slopeNPerMps;
    if (w.held) {
      x.longC[k] = kk;
      x.wheelResp[k] = 0;
      x.spinInvDen[k] = 0;
    } else {
      const inv = 1 / (iwOverDt + r * r * kk);
      x.longC[k] = kk * iwOverDt * inv;
      x.wheelResp[k] = r * kk * inv;
      x.spinInvDen[k] = inv;
    }
  }
}

/**
 * Rolling wheels: each transmits its drive force up to μ·W (lecture, weight transfer); the
 * brakes act on the body as Coulomb friction, each wheel's share limited by μ·W too.
 */
function rollingWheels(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const r = p.wheels.radiusM;
  const mu = p.tyres.frictionCoefficient;
  const circle = p.model.frictionCircle;
  const mfTyre = x.mfTyre;
  const loads = s.wheelLoadN;
  const longF = x.forceLong;
  const demand = s.gripDemand;
  const { lateralDemand, driveNm, brakeNm, frictionN, latSecant, longC, wheelResp } = x;
  let bodyBrakeN = x.bodyBrakeN;
  for (let k = 0; k < WHEEL_COUNT; k++) {
    const lim = mfTyre ? frictionN[k]! : mu * s.wheelGrip[k]! * loads[k]!;
    const f = driveNm[k]! / r;
    // Stryker disable next-line EqualityOperator: at f = ±lim the clamp gives the same value
    longF[k] = f > lim ? lim : f < -lim ? -lim : f;
    const bf = brakeNm[k]! / r;
    // Stryker disable next-line EqualityOperator: at bf = lim both branches give the same number
    bodyBrakeN += bf < lim ? bf : lim;
    s.slipRatio[k] = 0;
    if (mfTyre) {
      // A rolling wheel has no slip ratio: the pure lateral curve.
      MF_IO.sigma = 0;
      MF_IO.alpha = k < RL ? x.alphaF : x.alphaR;
      MF_IO.peakN = lim;
      mfSecants(cfg.mfLong, cfg.mfLat, circle);
      latSecant[k] = MF_IO.gy;
      demand[k] = MF_IO.rho;
    } else {
      demand[k] = Math.abs(lateralDemand[k]!);
    }
    longC[k] = 0;
    wheelResp[k] = 0;
  }
  x.bodyBrakeN = bodyBrakeN;
}
