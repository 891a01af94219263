/**
 * The centre differential of an all-wheel-drive car (`drivetrain.centreDifferential`, beyond
 * the lecture). Open (the default, not handled here): the front axle gets the fixed share
 * `frontTorqueShare` of the drive torque τ_in, the rear the rest (config.ts driveShare). Locked:
 * the two axles' carriers turn at one speed, ω̄_F = ω̄_R, where an axle's carrier speed is the
 * mean spin of its two wheels (an open axle differential; a locked axle's shared spin is that
 * mean too). Limited slip: held as locked while the torque it moves between the axles,
 * |τ_f − τ_f0|, stays within centreLsdPreloadNm + centreLsdLockingRatio·|τ_in| (τ_f0 the fixed
 * split); past that it carries the bound, τ_f = τ_f0 ± bound, and the axles go their own ways.
 * (Its own preload and ratio, not the axle LSD's: the centre carries the whole drive torque and
 * is a different device — a viscous or clutch centre with an open or Torsen rear axle.)
 *
 * The locked centre is a constraint in the implicit step, not a stiff spring. Wheel solve: the
 * unknown is the front axle's torque τ_f (the rear gets τ_in − τ_f). Each axle's backward-Euler
 * solve (two wheels, or differential.ts's solveAxle) gives a carrier speed that rises with its
 * torque: summed over an axle's wheels, I_w·(ω̄' − ω̄)·2/dt = τ − r·ΣF(ω') − Σ brake, and every
 * tyre force rises with its spin. So
 *
 *   g(τ_f) = ω̄_F'(τ_f) − ω̄_R'(τ_in − τ_f)
 *
 * rises with τ_f and has one root (an interval where brakes hold wheels), bracketed because
 * |r·ΣF + Σ brake| ≤ A per axle: ω̄_F0 + c_F·(τ_f − A_F) ≤ ω̄_F' ≤ ω̄_F0 + c_F·(τ_f + A_F),
 * c = dt/(2·I_w); it is found by the Illinois false-position method kept in the bracket. Drive
 * torques the aids trimmed wheel by wheel keep their differences: each wheel of the front gets
 * (τ_f − τ_f0)/2 more than it had, each of the rear as much less.
 *
 * Body solve: with the axles' solutions fixed, a change δV of the body velocity (v_long,
 * v_lat, r) changes each wheel's ground speed by δv_k = e_k·δV (body-solve.ts) and the
 * centre's torque by λ. Each axle's carrier then changes by
 *
 *   δω̄_a = σ_a·α_a·λ + Σ_{k∈a} q_k·δv_k    (σ = +1 front, −1 rear),
 *
 * open axle: a wheel responds as (I/dt + r²·k_k)·δω_k = σ·λ/2 + r·k_k·δv_k, so with
 * D_k = I/dt + r²·k_k, p_k = 1/(2·D_k), q_k = r·k_k/(2·D_k) (half x.wheelResp); an axle solved as
 * one (D = x.pairDen): p_k = 1/D, q_k = r·k_k/D; α_a = ½·Σ_{k∈a} p_k in both. The tyre forces
 * change by σ·q_k·λ on top of the wheels' own response (reciprocity: the same q_k), and the
 * constraint δω̄_F = δω̄_R gives λ = −(uᵀ·δV)/(α_F + α_R), u = Σ_k σ_k·q_k·e_k. The body force
 * gains λ·u = −u·uᵀ·δV/(α_F + α_R): the stiffness S gains +G·u·uᵀ, G = 1/(α_F + α_R) > 0,
 * symmetric and positive semi-definite, so the body step stays dissipative. (The axle pair's
 * −g·(Σk·e)(Σk·e)ᵀ is the same construction from wheels held at their shared spin; here the
 * starting point is the axles' free response, and a constraint between two free parts adds
 * stiffness.) stageEndForces applies λ to the spins (σ·p_k·λ) and forces (σ·q_k·λ), so the
 * carriers stay equal at the end of the step up to rounding. A wheel a brake holds has
 * p_k = q_k = 0. Should the body's solve turn a braked wheel backwards (its spin with λ's
 * share would cross zero), body-solve.ts holds the whole drivetrain at ω = 0 for the step, all
 * four wheels with their tyres as dampers on the ground speed, as it holds a braked axle pair:
 * holding one wheel alone would move one carrier, and letting it turn back would let the
 * brake do positive work (a limit cycle near rest that makes energy).
 */
import * as config from './config';
import type { CarConfig } from './config';
import type { CarState } from './state';
import type { StepContext } from './step-context';

// Imports bound once to module constants (see step.ts).
const { copyWheels } = config;

/** Solves driven axle `axle` (0 front, 1 rear) at its wheels' drive torques x.driveNm. */
export type AxleSolver = (s: CarState, cfg: CarConfig, x: StepContext, axle: number) => void;

/** The drive torques as the centre got them (after the aids), N·m. */
const base = new Float64Array(4);

/**
 * Numbers in and out of `trial` (a call that is not inlined would box them): [0] the front
 * axle's torque τ_f, N·m; [1] g(τ_f), rad/s; [2] the fixed split τ_f0, N·m.
 */
const io = new Float64Array(3);

/** Both axles at the front torque io[0]: g into io[1]. */
function trial(s: CarState, cfg: CarConfig, x: StepContext, solve: AxleSolver): void {
  const d = 0.5 * (io[0]! - io[2]!);
  const drive = x.driveNm;
  drive[0] = base[0]! + d;
  drive[1] = base[1]! + d;
  drive[2] = base[2]! - d;
  drive[3] = base[3]! - d;
  solve(s, cfg, x, 0);
  solve(s, cfg, x, 1);
  const w = s.wheelOmegaRadps;
  io[1] = 0.5 * (w[0]! + w[1]!) - 0.5 * (w[2]! + w[3]!);
}

/**
 * The wheel solve of an AWD car with a locked or limited-slip centre (wheels.ts solveAll):
 * writes the wheels' spins and forces, x.driveNm with the centre's split, and, while the centre
 * holds the axles together, x.centreHeld with the body solve's coefficients.
 */
export function solveCentre(s: CarState, cfg: CarConfig, x: StepContext, solve: AxleSolver): void {
  const p = cfg.params;
  const dt = x.dt;
  const r = p.wheels.radiusM;
  copyWheels(base, x.driveNm);
  const tIn = base[0]! + base[1]! + base[2]! + base[3]!;
  const tF0 = base[0]! + base[1]!;
  io[2] = tF0;
  x.centreHeld = false;

  // The bracket: per axle |r·ΣF + Σ brake| ≤ A (the tyres' limits with a margin; the MF tyre's
  // cap may sit a little above them); widened below until g changes sign.
  const cF = dt / (2 * x.wheelInertia[0]!);
  const cR = dt / (2 * x.wheelInertia[2]!);
  const w0 = x.omega0;
  const wF0 = 0.5 * (w0[0]! + w0[1]!);
  const wR0 = 0.5 * (w0[2]! + w0[3]!);
  const fr = x.frictionN;
  // Stryker disable next-line ArithmeticOperator: search cost: 1.5/r > 1.5·r for r < 1 m, only a wider first bracket around the same root (5,000 centres, equivalent-mutants.md)
  const aF = 1.5 * r * (fr[0]! + fr[1]!) + x.brakeNm[0]! + x.brakeNm[1]!;
  // Stryker disable next-line ArithmeticOperator: search cost: 1.5/r > 1.5·r for r < 1 m, only a wider first bracket around the same root (5,000 centres)
  const aR = 1.5 * r * (fr[2]! + fr[3]!) + x.brakeNm[2]! + x.brakeNm[3]!;
  const c = cF + cR;
  let lo = (wR0 - wF0 - cF * aF + cR * (tIn - aR)) / c;
  let hi = (wR0 - wF0 + cF * aF + cR * (tIn + aR)) / c;
  // Stryker disable next-line ArithmeticOperator,ConditionalExpression,EqualityOperator,UnaryOperator: search cost: the tolerance's scale, tighter or looser by the carriers' speeds; same split to 1e-7 on 5,000 centres
  const tol = 1e-13 * (1 + (wF0 < 0 ? -wF0 : wF0) + (wR0 < 0 ? -wR0 : wR0));
  io[0] = lo;
  trial(s, cfg, x, solve);
  let gLo = io[1]!;
  // Stryker disable next-line ConditionalExpression,EqualityOperator,UpdateOperator: search cost: the widening's cap, which g's sign change reaches first (the bracket triples per widening; 5,000 centres)
  for (let i = 0; i < 60 && gLo > 0; i++) {
    // Stryker disable next-line ArithmeticOperator: search cost: a widening by another width; the loops still end on a bracket with a sign change (5,000 centres, same root)
    const width = hi - lo + 1;
    hi = lo;
    // Stryker disable next-line AssignmentOperator: search cost: a widening the wrong way first; the upward loop and false position still close on the root (5,000 centres)
    lo -= 2 * width;
    io[0] = lo;
    trial(s, cfg, x, solve);
    gLo = io[1]!;
  }
  let gHi = 0;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: after the downward widening gLo ≤ 0 < tol, so `gLo <= tol` is true anyway; `gLo > -tol` only takes a root at the end one trial later
  let found = gLo <= tol && gLo >= -tol;
  if (!found) {
    io[0] = hi;
    trial(s, cfg, x, solve);
    gHi = io[1]!;
    // Stryker disable next-line ConditionalExpression,EqualityOperator,UpdateOperator: search cost: the upward widening's cap and its test at gHi = 0 (a root on the end, taken one trial later); 5,000 centres
    for (let i = 0; i < 60 && gHi < 0; i++) {
      const width = hi - lo + 1;
      lo = hi;
      gLo = gHi;
      // Stryker disable next-line AssignmentOperator: search cost: a widening the wrong way first; false position still closes on the root (5,000 centres, same split to 1e-7)
      hi += 2 * width;
      io[0] = hi;
      trial(s, cfg, x, solve);
      gHi = io[1]!;
    }
    // Stryker disable next-line ConditionalExpression,EqualityOperator,UnaryOperator: after the upward widening gHi ≥ 0 > −tol; a root within tol on the end not taken there is taken by false position's next trial, within tol
    found = gHi <= tol && gHi >= -tol;
  }
  if (!found) {
    // Illinois false position in [lo, hi], g(lo) < 0 < g(hi); the last trial is the answer.
    let side = 0;
    // Stryker disable next-line EqualityOperator,UpdateOperator: search cost: the Illinois loop's cap, which the tolerance on g reaches first (5,000 centres)
    for (let iter = 0; iter < 100; iter++) {
      let t = hi - (gHi * (hi - lo)) / (gHi - gLo);
      // Stryker disable next-line ConditionalExpression,LogicalOperator,EqualityOperator,ArithmeticOperator: search cost: false position leaves the bracket only by rounding at an end; the updates that follow keep the sign change (5,000 centres)
      if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
      io[0] = t;
      trial(s, cfg, x, solve);
      const g = io[1]!;
      // Stryker disable next-line EqualityOperator: search cost: |g| = tol exactly taken one trial later or sooner, within the tolerance either way (5,000 centres)
      if (g <= tol && g >= -tol) break;
      // Stryker disable next-line EqualityOperator: g = 0 has stopped at the tolerance test above
      if (g > 0) {
        hi = t;
        gHi = g;
        // Stryker disable next-line ConditionalExpression: search cost: the Illinois halving on every step, not only a repeated side: slower or faster, the same root (5,000 centres)
        if (side === 1) gLo *= 0.5;
        side = 1;
      } else {
        lo = t;
        gLo = g;
        // Stryker disable next-line ConditionalExpression: search cost: the Illinois halving on every step, not only a repeated side: slower or faster, the same root (5,000 centres)
        if (side === -1) gHi *= 0.5;
        side = -1;
      }
      // Stryker disable next-line ArithmeticOperator,ConditionalExpression,EqualityOperator,UnaryOperator: search cost: the width stop's scale; the tolerance on g stops first on all 5,000 centres
      const scale = 1 + (lo < 0 ? -lo : lo) + (hi < 0 ? -hi : hi);
      // Stryker disable next-line ConditionalExpression,EqualityOperator,ArithmeticOperator: search cost: the width stop (1e-15 of the ends), never reached before the tolerance on g on 5,000 centres
      if (hi - lo <= 1e-15 * scale) break;
    }
  }

  if (p.drivetrain.centreDifferential === 'limitedSlip') {
    const moved = io[0]! - tF0;
    const d = p.drivetrain;
    // Stryker disable next-line EqualityOperator: |±0| is 0 either way
    const bound = d.centreLsdPreloadNm + d.centreLsdLockingRatio * (tIn < 0 ? -tIn : tIn);
    if (moved > bound || moved < -bound) {
      // The clutches slip: they carry their bound, towards the slower axle.
      // Stryker disable next-line EqualityOperator: |moved| > bound ≥ 0 here, so moved ≠ 0
      io[0] = tF0 + (moved > 0 ? bound : -bound);
      trial(s, cfg, x, solve);
      return;
    }
  }

  // Held: the body solve's coefficients (see the module comment).
  let alpha = 0;
  for (let a = 0; a < 2; a++) {
    const sign = a === 0 ? 1 : -1;
    for (let k = 2 * a; k <= 2 * a + 1; k++) {
      let pk: number;
      let qk: number;
      if (x.pairOn[a] !== 0) {
        pk = 1 / x.pairDen[a]!;
        qk = r * x.longC[k]! * pk;
      } else {
        pk = 0.5 * x.spinInvDen[k]!;
        qk = 0.5 * x.wheelResp[k]!;
      }
      x.centreP[k] = sign * pk;
      x.centreQ[k] = sign * qk;
      alpha += 0.5 * pk;
    }
  }
  if (alpha > 0) {
    x.centreGain = 1 / alpha;
    x.centreHeld = true;
  }
}
