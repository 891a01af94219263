/**
 * The Magic Formula tyre (beyond the lecture; `model.tyre: "magicFormula"`).
 *
 * Pure slip (Pacejka's "Magic Formula", the simplified form with four coefficients):
 *
 *   F(x) = D·sin(C·Math.atan(B·x − E·(B·x − Math.atan(B·x)))),   D = μ(F_z)·F_z,
 *
 * x the slip ratio σ (longitudinal) or the slip angle α in rad (lateral). The curve rises with
 * slope B·C·D at x = 0, peaks where C·Math.atan(…) = π/2 and falls after it towards D·sin(C·π/2).
 * The schema keeps 1.1 ≤ C ≤ 2 (a finite peak, and a force that never turns against the slip)
 * and E ≤ 1 (B·x − E·(B·x − atan B·x) then rises monotonically in x, so there is one peak).
 *
 * Load sensitivity: μ(F_z) = μ·max(0.2, 1 − k·(F_z − F_z0)/F_z0), k = `tyres.loadSensitivity`,
 * F_z0 = `tyres.nominalLoadN`: a tyre's friction coefficient falls as its load rises, which is
 * why moving load from one wheel to another costs grip (the linear lecture tyre cannot show it).
 *
 * Combined slip (with `model.frictionCircle` on): the normalised-slip ("similarity") method of
 * Bakker, Nyborg and Pacejka, "Tyre modelling for use in vehicle dynamics studies", SAE 870421
 * (1987), as described in Pacejka, "Tire and Vehicle Dynamics", ch. 4. Each slip is scaled by
 * the slip of its own curve's peak, σ* = σ/σ_p, α* = α/α_p, their resultant ρ = √(σ*² + α*²)
 * is fed to both curves, and each force takes its share of the direction:
 *
 *   F_x = (σ* / ρ)·F_x0(ρ·σ_p),   F_y = −(α* / ρ)·F_y0(ρ·α_p).
 *
 * With α = 0 this is the pure longitudinal curve, with σ = 0 the pure lateral one; it is
 * continuous in the slip direction, and |F|² ≤ D²·(σ*² + α*²)/ρ² = D², so a tyre never exceeds
 * μ(F_z)·F_z in any direction. Written as secants it is F_x = G_x·σ, F_y = −G_y·α with
 * G_x = F_x0(ρσ_p)/(ρσ_p) and G_y = F_y0(ρα_p)/(ρα_p) (→ B·C·D as ρ → 0), which is the form
 * the implicit step uses (see `mfWheel`). Without the friction circle the two curves act
 * independently on σ and α (the lecture's independent model, with this tyre's curves).
 */
import * as slide from './slide';
import type { WheelSolve } from './tyre';
import * as detMath from './det-math';

// Imports bound once to module constants (see step.ts).
const {
  atan: detAtan,
  sin: detSin,
  cos: detCos,
  DET_IO,
  atanIO: detAtanIO,
  sinIO: detSinIO,
  cosIO: detCosIO,
} = detMath;
const { slideWeight } = slide;

/**
 * In/out record of `mfSecants` and `mfSlopeRatio`: numbers pass through its fields so that no
 * call boxes one (a double argument or result of a call V8 does not inline is put on the heap;
 * a write to a field that already holds a double is not).
 */
export interface MfIo {
  /** In: σ, the slip ratio. */
  sigma: number;
  /** In: α, the slip angle, rad. */
  alpha: number;
  /** In: D = μ(F_z)·F_z, the peak force, N. */
  peakN: number;
  /** Out: G_x, the longitudinal secant, N per unit slip. */
  gx: number;
  /** Out: G_y, the lateral secant, N/rad. */
  gy: number;
  /** Out: ρ, the normalised combined slip (≥ 0). */
  rho: number;
  /** In of mfSlopeRatio: the slip x at which the curve's slope is taken. */
  slopeAt: number;
  /** Out of mfSlopeRatio: g'(|x|)/(B·C), the local slope over the initial one (≥ 0). */
  slopeRatio: number;
  /** Scratch of mfSecants: the normalised secants h(ρ) of the two curves. */
  secantLong: number;
  secantLat: number;
  /** In and out of tableSecant: ρ, and h(ρ). */
  secantIn: number;
  secantOut: number;
}

/** The record (one for every car: the step is single-threaded and uses it within a call). */
// Stryker disable next-line ObjectLiteral: every field of the record is written before it is read (checked by hand: `{}` passes magic-formula-mutation.test.ts)
export const MF_IO: MfIo = {
  sigma: 0.5,
  alpha: 0.5,
  peakN: 0.5,
  gx: 0.5,
  gy: 0.5,
  rho: 0.5,
  slopeAt: 0.5,
  slopeRatio: 0.5,
  secantLong: 0.5,
  secantLat: 0.5,
  secantIn: 0.5,
  secantOut: 0.5,
};

/**
 * The relaxation length's factor at slip x = MF_IO.slopeAt on `curve`: MF_IO.slopeRatio =
 * max(0, g'(|x|)/(B·C)),
 * g the normalised curve. With g(x) = sin(C·atan ψ), ψ = B·x − E·(B·x − atan B·x):
 * g'(x) = C·cos(C·atan ψ)·ψ'/(1 + ψ²), ψ' = B·(1 − E + E/(1 + (B·x)²)). 1 at zero slip, 0 at and
 * past the peak.
 */
export function mfSlopeRatio(curve: MfCurve): void {
  const io = MF_IO;
  // Stryker disable next-line ConditionalExpression,EqualityOperator,UnaryOperator: g′ is even (ψ odd; ψ′, 1 + ψ² and cos even; det-math's atan odd and cos even to the bit on 200,000 arguments), so |x| or x give the same ratio
  const x = io.slopeAt < 0 ? -io.slopeAt : io.slopeAt;
  const b = curve.b;
  const e = curve.e;
  const bx = b * x;
  // det-math through its record: no double crosses a call in the step (det-math.ts DET_IO).
  const dio = DET_IO;
  dio[0] = bx;
  detAtanIO();
  const psi = bx - e * (bx - dio[0]!);
  const dpsi = b * (1 - e + e / (1 + bx * bx));
  dio[0] = psi;
  detAtanIO();
  dio[0] = curve.c * dio[0]!;
  detCosIO();
  const r = (dio[0]! * dpsi) / ((1 + psi * psi) * b);
  // Stryker disable next-line EqualityOperator: at r = ±0 both give a zero ratio (only the zero's sign may differ, which compares and adds alike)
  io.slopeRatio = r > 0 ? r : 0;
}

/** A compiled Magic Formula curve: coefficients and the slip of its peak. */
export interface MfCurve {
  /** Stiffness factor B, per unit slip (per rad for the lateral curve). */
  readonly b: number;
  /** Shape factor C, 1.1…2. */
  readonly c: number;
  /** Curvature factor E, ≤ 1. */
  readonly e: number;
  /** Slip of the curve's maximum on (0, xMax], unit slip or rad. */
  readonly peakSlip: number;
  /** The normalised curve's value there, ≤ 1 (1 when the peak lies inside the range). */
  readonly peakValue: number;
  /**
   * The secant h(ρ) = g(ρ·x_p)/(ρ·x_p) per unit slip and its derivative dh/dρ, interleaved, at
   * ρ = i·MF_TABLE_STEP for i = 0…MF_TABLE_SIZE: the step reads the curve from here by cubic
   * Hermite interpolation (much cheaper than two arctangents and a sine; error about 1e-10 of
   * B·C), and evaluates it directly beyond the table's end.
   */
  readonly secantTable: Float64Array;
}

/** The secant table's reach in normalised slip ρ, and its resolution. */
export const MF_TABLE_RHO_MAX = 16;
export const MF_TABLE_SIZE = 4096;
const MF_TABLE_STEP = MF_TABLE_RHO_MAX / MF_TABLE_SIZE;

/** h(ρ) and dh/dρ of a curve at ρ > 0, from the closed forms (g' as in mfSlopeRatio). */
function secantAndSlope(
  b: number,
  c: number,
  e: number,
  xp: number,
  rho: number,
): [number, number] {
  const x = rho * xp;
  const bx = b * x;
  const psi = bx - e * (bx - detAtan(bx));
  const phi = c * detAtan(psi);
  const g = detSin(phi);
  const dg = (c * detCos(phi) * b * (1 - e + e / (1 + bx * bx))) / (1 + psi * psi);
  return [g / x, ((dg * x - g) / (x * x)) * xp];
}

function secantTable(b: number, c: number, e: number, xp: number): Float64Array {
  const t = new Float64Array(2 * (MF_TABLE_SIZE + 1));
  t[0] = b * c;
  t[1] = 0;
  for (let i = 1; i <= MF_TABLE_SIZE; i++) {
    const [h, dh] = secantAndSlope(b, c, e, xp, i * MF_TABLE_STEP);
    t[2 * i] = h;
    t[2 * i + 1] = dh;
  }
  return t;
}

/**
 * The normalised secant h(ρ) of `curve` at ρ = MF_IO.secantIn (≥ 0) into MF_IO.secantOut: cubic
 * Hermite between the table's points, the closed form beyond them.
 */
function tableSecant(curve: MfCurve): void {
  const io = MF_IO;
  const rho = io.secantIn;
  const u = rho / MF_TABLE_STEP;
  if (u < MF_TABLE_SIZE) {
    const i = u | 0;
    const f = u - i;
    const t = curve.secantTable;
    const h0 = t[2 * i]!;
    const d0 = t[2 * i + 1]! * MF_TABLE_STEP;
    const h1 = t[2 * i + 2]!;
    const d1 = t[2 * i + 3]! * MF_TABLE_STEP;
    const f2 = f * f;
    const f3 = f2 * f;
    io.secantOut =
      (2 * f3 - 3 * f2 + 1) * h0 + (f3 - 2 * f2 + f) * d0 + (3 * f2 - 2 * f3) * h1 + (f3 - f2) * d1;
    return;
  }
  const x = rho * curve.peakSlip;
  const bx = curve.b * x;
  const dio = DET_IO;
  dio[0] = bx;
  detAtanIO();
  dio[0] = bx - curve.e * (bx - dio[0]!);
  detAtanIO();
  dio[0] = curve.c * dio[0]!;
  detSinIO();
  io.secantOut = dio[0]! / x;
}

/** The normalised pure-slip curve g(x) = F(x)/D for any x (odd in x). Allocates nothing. */
export function mfShape(b: number, c: number, e: number, x: number): number {
  const bx = b * x;
  return detSin(c * detAtan(bx - e * (bx - detAtan(bx))));
}

/**
 * Compiles a curve: finds its peak on (0, xMax] (a scan, then golden-section refinement;
 * once per parameter change, not per step). When the peak lies beyond xMax (a C near 1 with
 * E near 1 rises all the way) the end of the range stands for it, so that the normalised slips
 * of the combined model stay finite.
 */
export function compileMfCurve(b: number, c: number, e: number, xMax: number): MfCurve {
  const n = 400;
  let best = 0;
  let bestX = xMax;
  // Stryker disable next-line EqualityOperator: the peak's scan: without the last point (x = x_max) the golden-section window still reaches x_max, the same peak to 0.618⁶⁰ of the window
  for (let i = 1; i <= n; i++) {
    const x = (xMax * i) / n;
    const g = mfShape(b, c, e, x);
    // Stryker disable next-line EqualityOperator: the peak's scan: a tie taken later moves the window by one scan step, around the same peak of a unimodal curve
    if (g > best) {
      best = g;
      bestX = x;
    }
  }
  // Stryker disable next-line MethodExpression,ArithmeticOperator: the refinement's window, wider: golden section on a unimodal curve ends on the same peak (to 0.618⁶⁰ of its window)
  let lo = Math.max(0, bestX - xMax / n);
  // Stryker disable next-line ArithmeticOperator: the refinement's window, wider: golden section on a unimodal curve ends on the same peak (to 0.618⁶⁰ of its window)
  let hi = Math.min(xMax, bestX + xMax / n);
  const phi = (Math.sqrt(5) - 1) / 2;
  // Stryker disable next-line EqualityOperator: one more golden-section step, below 0.618⁶⁰ of the window: the same peak
  for (let i = 0; i < 60; i++) {
    const x1 = hi - phi * (hi - lo);
    const x2 = lo + phi * (hi - lo);
    // Stryker disable next-line EqualityOperator: a tie of the two probes, which a unimodal curve meets only at its peak, kept on the other side: the same peak
    if (mfShape(b, c, e, x1) < mfShape(b, c, e, x2)) lo = x1;
    else hi = x2;
  }
  const peakSlip = 0.5 * (lo + hi);
  return {
    b,
    c,
    e,
    peakSlip,
    peakValue: mfShape(b, c, e, peakSlip),
    secantTable: secantTable(b, c, e, peakSlip),
  };
}

/** Slip ranges searched for the peak: slip ratio 0…1 (a locked wheel), slip angle 0…π/2. */
export const MF_LONG_SLIP_MAX = 1;
export const MF_LAT_SLIP_MAX_RAD = Math.PI / 2;

/**
 * The load-sensitive friction coefficient μ(F_z) = μ·max(0.2, 1 − k·(F_z − F_z0)/F_z0).
 * k = 0 gives μ at every load.
 */
export function loadSensitiveMu(mu: number, k: number, nominalN: number, loadN: number): number {
  const f = 1 - (k * (loadN - nominalN)) / nominalN;
  // Stryker disable next-line EqualityOperator: at f = 0.2 both branches give 0.2
  return mu * (f > 0.2 ? f : 0.2);
}

/**
 * Pure-slip force of a curve at slip x under load `loadN`, N (for charts and tests; the step
 * evaluates the same formula inline). Positive slip gives a positive force.
 */
export function mfPureForceN(
  curve: MfCurve,
  mu: number,
  k: number,
  nominalN: number,
  loadN: number,
  x: number,
): number {
  return loadSensitiveMu(mu, k, nominalN, loadN) * loadN * mfShape(curve.b, curve.c, curve.e, x);
}

/**
 * Combined-slip secants G_x (N per unit slip ratio) and G_y (N per rad) and the resultant
 * normalised slip ρ of one tyre, through `MF_IO` (in: sigma, alpha, peakN; out: gx, gy, rho).
 * `circle` false evaluates the two curves independently. Allocates nothing: numbers go in and
 * out through the record, so the call boxes none.
 */
export function mfSecants(lon: MfCurve, lat: MfCurve, circle: boolean): void {
  const io = MF_IO;
  const d = io.peakN;
  const sn = io.sigma / lon.peakSlip;
  const an = io.alpha / lat.peakSlip;
  // G = D·h(ρ)·(1 per unit slip): the secants from the curves' tables (see MfCurve).
  if (circle) {
    io.rho = Math.sqrt(sn * sn + an * an);
    io.secantIn = io.rho;
    tableSecant(lon);
    io.secantLong = io.secantOut;
    io.secantIn = io.rho;
    tableSecant(lat);
    io.secantLat = io.secantOut;
    io.gx = d * io.secantLong;
    io.gy = d * io.secantLat;
    return;
  }
  // Stryker disable next-line EqualityOperator: at s_n = ±0 both give a zero, which the table reads as ρ = 0 whatever its sign
  const as = sn < 0 ? -sn : sn;
  // Stryker disable next-line EqualityOperator: at a_n = ±0 both give a zero, which the table reads as ρ = 0 whatever its sign
  const aa = an < 0 ? -an : an;
  // Stryker disable next-line EqualityOperator: at |s_n| = |a_n| both give the same ρ
  io.rho = as > aa ? as : aa;
  io.secantIn = as;
  tableSecant(lon);
  io.secantLong = io.secantOut;
  io.secantIn = aa;
  tableSecant(lat);
  io.secantLat = io.secantOut;
  io.gx = d * io.secantLong;
  io.gy = d * io.secantLat;
}

/**
 * Past the peak (ρ = MF_IO.rho > 1), turns the combined-slip force (G_x·σ, −G_y·α) towards the
 * contact patch's sliding velocity (u, v_across) = (`slipMps`, `w.patchLatMps`) by the weight of
 * slide.ts, keeping its magnitude, and writes the secants that give it into MF_IO.gx, MF_IO.gy
 * (docs/model.md#a-sliding-tyre). A secant stays ≥ 0 (a slip whose sign differs from its sliding
 * velocity's, as a relaxed slip can, keeps a force of its own sign, or none), so the tyre is a
 * damper still; where a slip is ~0 its secant is left as it was.
 */
function slideSecants(w: WheelSolve, slipMps: number): void {
  const io = MF_IO;
  const sw = slideWeight(io.rho);
  const sigma = io.sigma;
  const alpha = io.alpha;
  const fx = io.gx * sigma;
  const fy = io.gy * alpha;
  const mag = Math.sqrt(fx * fx + fy * fy);
  const sv = w.patchLatMps;
  const sl = Math.sqrt(slipMps * slipMps + sv * sv);
  // Stryker disable next-line ConditionalExpression,LogicalOperator,EqualityOperator: redundant with the `!(dn > 0)` return below: a zero force or sliding speed makes dx, dy 0/0 = NaN, which returns there with nothing written
  if (!(mag > 0) || !(sl > 0)) return;
  const dx = ((1 - sw) * fx) / mag + (sw * slipMps) / sl;
  const dy = ((1 - sw) * fy) / mag + (sw * sv) / sl;
  const dn = Math.sqrt(dx * dx + dy * dy);
  if (!(dn > 0)) return;
  if (sigma > 1e-12 || sigma < -1e-12) {
    const gx = (mag * dx) / (dn * sigma);
    // Stryker disable next-line EqualityOperator: gx = ±0 gives a secant of ±0 either way (only the zero's sign differs, which compares and adds alike)
    io.gx = gx > 0 ? gx : 0;
  }
  if (alpha > 1e-12 || alpha < -1e-12) {
    const gy = (mag * dy) / (dn * alpha);
    // Stryker disable next-line EqualityOperator: gy = ±0 gives a secant of ±0 either way (only the zero's sign differs, which compares and adds alike)
    io.gy = gy > 0 ? gy : 0;
  }
}

/**
 * One wheel's spin update on the Magic Formula tyre, with the same inputs and outputs as the
 * lecture tyre's `solveWheelOmega` plus `w.slipAngleRad` and `w.frictionN` (D = μ(F_z)·F_z) in
 * and `w.latSecantNPerRad` (G_y) out.
 *
 * The curve falls after its peak, so I/dt·ω' + r·F_x(ω') need not be monotone and a full
 * backward-Euler solve could have several roots. Instead the tyre enters the step as its secant
 * at the start of the step, F_x = k·u with u = ω·r − v and k = G_x/d (d the slip denominator),
 * which is positive on the whole curve: the spin update
 *
 *   I_w·(ω' − ω)/dt = τ_drive − r·k·(ω'·r − v) − τ_brake·Sign(ω')
 *
 * is then linear in ω', has one root, and is a damper on the slip velocity: stable at any dt
 * and never a source of energy (the argument of tyre.ts, with k frozen over the step). The
 * brake is Coulomb friction as there: it holds the wheel at ω' = 0 when it can. The force is
 * kept within what the tyre can give in that direction, √(D² − F_y²), so that a large drive
 * torque at a large dt cannot push the secant past the friction limit.
 *
 * With a relaxation length σ > 0 (`w.relaxLengthM`) the tyre sees the transient slip q instead
 * of (ω·r − v)/|v|: σ_e·dq/dt = u − |v|·q, u = ω·r − v, taken by backward Euler over the step,
 * q' = (σ_e·q + dt·u')/(σ_e + dt·|v|). It is the contact-point model with carcass compliance
 * (Pacejka, "Tire and Vehicle Dynamics", ch. 7): the carcass deflects by σ·g(q)/(B·C) (force over
 * its stiffness B·C·D/σ), so the length that relaxes is σ_e = σ·g'(q)/(B·C): σ in the linear
 * range, shrinking to 0 at the peak, where the patch slides and the slip follows u/|v| at once
 * (a locked wheel then keeps no memory of its −100 % when the car stops). The denominator is
 * kept at least dt·floor, so that as σ_e → 0 it becomes dt·max(|v|, floor) and the tyre the
 * no-relaxation one of the same step. The force is then affine in u',
 * F = G_x·(q_c + g·u') with q_c = σ_e·q/den, g = dt/den, and the wheel and body solves use its
 * tangent k = G_x·g (plus the low-speed carcass damping `w.dampNsPerM`, step.ts
 * carcassDampingNsPerM); `w.relaxQc` and `w.relaxGain` go out for the end-of-step update of q.
 */
export function mfWheel(w: WheelSolve, lon: MfCurve, lat: MfCurve): void {
  const r = w.radiusM;
  const v = w.groundSpeedMps;
  const dSlip = w.slipDenomMps;
  const w0 = w.omegaRadps;
  const drive = w.driveNm;
  const iOverDt = w.inertiaPerStep;
  const dN = w.frictionN;
  const io = MF_IO;
  const sigma = w.relaxLengthM;
  let gain = 0;
  let qc = 0;
  if (sigma > 0) {
    io.slopeAt = w.relaxSlip;
    mfSlopeRatio(lon);
    const se = sigma * io.slopeRatio;
    // Stryker disable next-line EqualityOperator: at v = ±0 both give a zero, added to se and floored by dt·floor > 0 below, where its sign is lost
    const av = v < 0 ? -v : v;
    // At least the no-relaxation denominator dt·max(|v|, floor): σ → 0 gives that tyre back.
    const den0 = se + w.dt * av;
    const den1 = w.dt * w.floorMps;
    // Stryker disable next-line EqualityOperator: at den0 = den1 both give the same denominator
    const den = den0 > den1 ? den0 : den1;
    gain = w.dt / den;
    qc = (se * w.relaxSlip) / den;
    io.sigma = qc + gain * (w0 * r - v);
  } else {
    io.sigma = (w0 * r - v) / dSlip;
  }
  io.alpha = w.slipAngleRad;
  io.peakN = dN;
  mfSecants(lon, lat, w.circle);
  if (w.slideBlend && io.rho > 1) slideSecants(w, w0 * r - v);
  // F = fc + k·u: k N per m/s of slip velocity u = ω·r − v, fc N (the relaxed slip's memory).
  const k = sigma > 0 ? io.gx * gain + w.dampNsPerM : io.gx / dSlip;
  const fc = io.gx * qc;
  w.relaxGain = gain;
  w.relaxQc = qc;
  const gy = io.gy;
  w.latSecantNPerRad = gy;
  const fy = gy * w.slipAngleRad;
  const cap2 = dN * dN - (w.circle ? fy * fy : 0);
  // Stryker disable next-line EqualityOperator: at cap2 = 0 (D·D − F_y·F_y, +0 when equal) √0 = 0 is the 0 of the other branch
  const cap = cap2 > 0 ? Math.sqrt(cap2) : 0;
  // For an axle solved as one (differential.ts): F = clamp(fc + k·u, ±cap).
  w.mfK = k;
  w.mfFc = fc;
  w.mfCap = cap;
  const tb = w.brakeNm;
  let target = 0;
  // Stryker disable next-line BooleanLiteral: `forward` is set again below whenever τ_b > 0 and read only after a `tb > 0` test
  let forward = true;
  w.held = false;
  w.forceAtRestN = 0;
  w.slopeAtRestNPerMps = 0;
  if (tb > 0) {
    // The force were the wheel held at ω = 0 (secant, capped), and whether the brake holds it.
    let f0 = fc - k * v;
    // Stryker disable next-line EqualityOperator: at f0 = ±cap the clamp gives the same value
    f0 = f0 > cap ? cap : f0 < -cap ? -cap : f0;
    w.forceAtRestN = f0;
    w.slopeAtRestNPerMps =
      sigma > 0 ? (f0 === cap || f0 === -cap ? 0 : k) : v > 1e-9 || v < -1e-9 ? -f0 / v : k;
    const h0 = -iOverDt * w0 + r * f0 - drive;
    if (h0 <= tb && h0 >= -tb) w.held = true;
    // Stryker disable next-line EqualityOperator,UnaryOperator: `forward` is read only when the brake does not hold, |h0| > τ_b: there h0 < −τ_b, h0 ≤ −τ_b and h0 < +τ_b agree
    forward = h0 < -tb;
    target = forward ? -tb : tb;
  }
  let om = 0;
  let f: number;
  if (w.held) {
    f = w.forceAtRestN;
    w.slopeNPerMps = w.slopeAtRestNPerMps;
  } else {
    const rhs = target + drive + iOverDt * w0;
    om = (rhs - r * fc + r * k * v) / (iOverDt + r * r * k);
    f = fc + k * (om * r - v);
    w.slopeNPerMps = k;
    if (f > cap || f < -cap) {
      // Past the friction left in this direction: the tyre slides at that force.
      // Stryker disable next-line EqualityOperator: |f| > cap ≥ 0 here, so f ≠ 0
      f = f > 0 ? cap : -cap;
      om = (rhs - r * f) / iOverDt;
      const u = om * r - v;
      w.slopeNPerMps = sigma > 0 ? 0 : u > 1e-9 || u < -1e-9 ? f / u : 0;
    }
    // The brake never reverses a wheel.
    // Stryker disable next-line ConditionalExpression,EqualityOperator,BlockStatement: a guard that never acted: the closed-form root lies on the brake's side; no test reaches the block, and 12,000 MF wheels braked within 1e-15..1e-9 of their hold gave the same spin and force to the bit
    if (tb > 0 && (forward ? om < 0 : om > 0)) {
      om = 0;
      f = w.forceAtRestN;
    }
  }
  w.omegaOutRadps = om;
  w.forceN = f;
  w.demand = io.rho;
}
