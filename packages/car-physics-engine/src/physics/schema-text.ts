/**
 * What each parameter is, in words: the panel's and the CLI's description of every entry of
 * the schema (./schema.ts). Kept apart from the schema's numbers so that a program that only
 * steps a car does not carry the text: the package exports these from its `/schema` subpath
 * (../engine/schema.ts), and a bundler leaves this file out of a build that never imports it.
 */
import type { ParamGroup, Schema } from './schema';

/** The description of every parameter, by group and key (a missing one is a type error). */
export const PARAM_DESCRIPTIONS: {
  readonly [G in ParamGroup]: { readonly [K in keyof Schema[G]]: string };
} = {
  chassis: {
    massKg: 'Total mass of the car with driver.',
    yawInertiaKgM2: 'Moment of inertia about the vertical axis through the centre of gravity.',
    cgToFrontAxleM: 'Distance from the centre of gravity to the front axle.',
    cgToRearAxleM: 'Distance from the centre of gravity to the rear axle.',
    cgHeightM: 'Height of the centre of gravity above the ground; sets the weight transfer.',
    trackWidthM: 'Distance between the left and right wheels (same front and rear).',
    widthM:
      'Overall width of the body (without mirrors): what the view draws and what the lab’s lane-change gates are sized for (ISO 3888-2). No effect on the physics. Default: the Corvette C5’s 1.87 m.',
  },
  aero: {
    dragCoefficient:
      'Aerodynamic drag F = −C_drag·v·|v|; ½·Cd·A·ρ = ½·0.30·2.2·1.29 for the Corvette.',
    rollingResistance: 'Rolling resistance F = −C_rr·v (about 30 × C_drag, per the tutorial).',
  },
  tyres: {
    frictionCoefficient:
      'Peak friction: a tyre transmits at most μ × its load. 1.0 street, 1.5 racing, 0.5 gravel.',
    tractionStiffness:
      'Longitudinal force per unit slip ratio, per newton of load, before it saturates at μ.',
    corneringStiffnessFront:
      'Front lateral force per radian of slip angle, per newton of load, before it saturates at μ.',
    corneringStiffnessRear:
      'Rear lateral force per radian of slip angle, per newton of load. Above the front: understeer.',
    slipSpeedFloorMps:
      'Slip ratio and slip angle divide by max(|v|, this), so that they stay finite at rest.',
    mfLongB:
      'Magic Formula stiffness factor B of the longitudinal curve (slip ratio). Default: the "dry tarmac" fit B 10, C 1.9, E 0.97 that MathWorks publishes for its Tire-Road Interaction (Magic Formula) block after Pacejka, "Tire and Vehicle Dynamics".',
    mfLongC:
      'Magic Formula shape factor C of the longitudinal curve. 1.1…2 keeps a finite peak and a force that never turns against the slip.',
    mfLongE:
      'Magic Formula curvature factor E of the longitudinal curve; up to 1 the curve has a single peak. Near 1 the force falls slowly after the peak.',
    mfLatB:
      'Magic Formula stiffness factor B of the lateral curve (slip angle, rad). Default 20: with C 1.3, B·C ≈ 26/rad, the lecture’s cornering stiffness per newton of load.',
    mfLatC:
      'Magic Formula shape factor C of the lateral curve; 1.3 is the typical side-force value (Bakker, Nyborg and Pacejka, SAE 870421, 1987).',
    mfLatE:
      'Magic Formula curvature factor E of the lateral curve; −1 puts the peak near 5°, a passenger tyre’s 4–6° (chosen, not fitted).',
    loadSensitivity:
      'Magic Formula tyre: μ(F_z) = μ·max(0.2, 1 − k·(F_z − F_z0)/F_z0). 0 turns it off; a loaded tyre grips less per newton, so weight transfer costs grip.',
    nominalLoadN:
      'Magic Formula tyre: the load at which the tyre has exactly μ (the F_z0 of the load sensitivity).',
    relaxationLengthM:
      'Magic Formula tyre: the rolling distance over which slip builds up (a first-order lag whose length shrinks to 0 at the curve’s peak, as a real carcass’s does). 0 turns it off; passenger tyres are about 0.2–0.5 m.',
  },
  wheels: {
    radiusM: 'Rolling radius of every wheel.',
    massKg: 'Mass of one wheel with its brake and hub; inertia I_w = m·r²/2.',
  },
  brakes: {
    constantForceN:
      'Brake force at full pedal in the "constantForce" brake model (C_brake of the lecture).',
    maxTorqueNm:
      'Total brake torque of all four wheels at full pedal in the "torque" brake model. The default, split 70/30, brings each axle to its grip limit near 1 g.',
    frontBias: 'Share of the brake torque (or force) on the front axle.',
    handbrakeTorqueNm: 'Total handbrake torque on the rear axle at full pull.',
  },
  aids: {
    abs: 'Anti-lock brakes: each wheel’s brake torque is modulated so that its slip stays near the tyre’s peak, and the car steers while it brakes.',
    tcs: 'Traction control: trims the drive torque so that the driven wheels’ slip stays near the tyre’s peak.',
    esc: 'Electronic stability control: brakes single wheels to bring the yaw rate back to what the steering asks for.',
    absSlipFactor:
      'ABS holds each braked wheel’s slip ratio at this multiple of the tyre’s peak slip (μ/C_t on the lecture tyre, the Magic Formula curve’s peak on that tyre). Below 1 it gives up braking force for steering; above 1 the reverse.',
    tcsSlipFactor:
      'Traction control holds each driven wheel’s slip ratio at or below this multiple of the tyre’s peak slip, by trimming the drive torque and braking a wheel that spins alone.',
    escGainNmPerRadps:
      'Stability control: brake torque on the wheel it brakes per rad/s of yaw-rate error beyond the deadband (at most what keeps that wheel at its peak slip).',
    escDeadbandRadps:
      'Stability control: the yaw-rate error (measured minus what the steering asks for) it leaves alone.',
  },
  steering: {
    maxAngleRad: 'Front wheel angle δ at full steering input.',
    blendSpeedMps: 'In the "blend" lateral model, the speed above which the car is fully dynamic.',
  },
  model: {
    drive:
      'Drive from the engine torque curve through the gearbox, or a constant force × throttle.',
    wheels: 'Integrate each wheel’s spin with slip ratio, or let the wheels roll (ω = v/r).',
    brakes: 'Brake torque on the wheels, or a constant force on the body (lecture chapter 1).',
    weightTransfer: 'Shift load front/rear and left/right with acceleration.',
    lateral:
      'Kinematic turning (R = L/sin δ: the car follows its steering with no tyre forces at all, so even locked wheels steer it), slip angles and lateral forces, or a blend of the two.',
    drag: 'Aerodynamic drag −C_drag·v·|v|.',
    rollingResistance: 'Rolling resistance −C_rr·v.',
    frictionCircle:
      'Combine longitudinal and lateral slip so a tyre never exceeds μ·W in any direction; past the peak the force turns towards the sliding velocity, so a locked wheel cannot steer.',
    tyre: 'The lecture’s linear tyre that saturates at μ·W, or the Magic Formula tyre (beyond the lecture): a curve that peaks and falls, with load sensitivity.',
  },
  engine: {
    torqueCurve:
      'Full-throttle engine torque against rpm, linearly interpolated, held flat beyond the ends.',
    idleRpm: 'The engine never turns slower than this (the clutch slips below it).',
    redlineRpm: 'The rev limiter cuts the throttle over the last 100 rpm below this.',
    brakingTorqueNm:
      'Engine drag torque off throttle at the redline, falling linearly to zero at idle.',
    inertiaKgM2:
      'Engine and flywheel spin inertia, beyond the lecture: 0 keeps the lecture’s engine, whose rpm follows the wheels; above 0 the engine spins on its own and drives the gearbox through a clutch (TORCS and Speed Dreams cars use 0.1–0.2; a V8 with its flywheel ≈ 0.2–0.3). Acts with the engine drive and slip-ratio wheels.',
    constantForceN:
      'Drive force at full throttle in the "constantForce" drive model (lecture chapter 1).',
  },
  gearbox: {
    ratios: 'Forward gear ratios x_g, first gear first.',
    reverseRatio: 'Ratio of the reverse gear.',
    differentialRatio: 'Final drive ratio.',
    efficiency: 'Transmission efficiency: wheel torque = engine torque × x_g × x_d × n.',
    clutchMaxTorqueNm:
      'With engine inertia: the most torque the clutch passes before it slips (≈ 1.5 × the engine’s peak). Pulling away it engages with the engine’s rpm over 1500 rpm above idle, so the engine never stalls.',
    shiftTimeS:
      'With engine inertia: a shift opens the clutch and closes it again linearly over this time (0: it stays closed and slips).',
    autoShift: 'Shift up and down automatically at the rpm below.',
    upshiftRpm: 'The automatic shifts up above this rpm.',
    downshiftRpm:
      'The automatic shifts down below this rpm (if the lower gear stays under the upshift rpm).',
  },
  drivetrain: {
    layout:
      'Driven wheels: rear (the lecture), front, or all four; open differentials split torque equally.',
    differential:
      'Each driven axle’s differential: open (equal torque to both wheels, the lecture’s), locked (both wheels turn together), or a clutch-type limited slip.',
    lsdPreloadNm:
      'Limited-slip differential: the torque difference across the axle the clutches carry with no drive torque.',
    lsdLockingRatio:
      'Limited-slip differential: the torque difference across the axle may reach preload + this × |input torque| (0 open, 1 near locked).',
    centreDifferential:
      'All-wheel drive only: the differential between the front and rear axles. Open: the front torque share below, always, so one axle on ice can spin while the other has grip; locked: both axles turn together (their differentials’ carriers at one speed), whatever torque that takes from either; limited slip: held together while the torque moved between the axles stays within the centre preload + ratio × |drive torque|.',
    centreLsdPreloadNm:
      'Limited-slip centre differential: the torque it may move between the front and rear axles (beyond the front torque share) with no drive torque.',
    centreLsdLockingRatio:
      'Limited-slip centre differential: the torque moved between the axles may reach the centre preload + this × |drive torque| (0 open, 1 near locked).',
    frontTorqueShare:
      'All-wheel drive only: the share of the drive torque the centre differential sends to the front axle.',
  },
};

/** The description of parameter `group.key`; throws for a key the schema does not have. */
export function paramDescription(group: string, key: string): string {
  const g = (PARAM_DESCRIPTIONS as Record<string, Record<string, string> | undefined>)[group];
  const text = g && Object.hasOwn(g, key) ? g[key] : undefined;
  if (text === undefined) throw new Error(`no parameter ${group}.${key} in the schema`);
  return text;
}
