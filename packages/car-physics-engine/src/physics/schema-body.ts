/** Parameter groups of the car's body: chassis, aerodynamics, tyres and wheels (schema.ts). */
import { num, type ParamSpec } from './schema-spec';

export const BODY_GROUPS = {
  /**
   * The body: mass, yaw inertia, the CG's position (b, c) and height (h), the track and the drawn
   * width.
   */
  chassis: {
    /**
     * Total mass of the car with driver. Range 500…10000 kg, default 1500 (UI step 10). Its lower
     * bound, against wheels.massKg ≤ 100 kg, keeps the step stable at any dt up to 1/30 s
     * (step.ts).
     */
    massKg: num('mass', 'kg', 1500, 500, 10000, 10),
    /**
     * Moment of inertia about the vertical axis through the centre of gravity. Range 500…50000
     * kg·m², default 2500 (UI step 10). Its lower bound, with trackWidthM ≤ 2.5 m, keeps the yaw
     * mode of the step stable (step.ts).
     */
    yawInertiaKgM2: num('yaw inertia', 'kg·m²', 2500, 500, 50000, 10),
    /**
     * Distance from the centre of gravity to the front axle. Range 0.3…3 m, default 1.3 (UI step
     * 0.01).
     */
    cgToFrontAxleM: num('CG to front axle (b)', 'm', 1.3, 0.3, 3, 0.01),
    /**
     * Distance from the centre of gravity to the rear axle. Range 0.3…3 m, default 1.35 (UI step
     * 0.01).
     */
    cgToRearAxleM: num('CG to rear axle (c)', 'm', 1.35, 0.3, 3, 0.01),
    /**
     * Height of the centre of gravity above the ground; sets the weight transfer. Range 0…1.5 m,
     * default 0.5 (UI step 0.01).
     */
    cgHeightM: num('CG height (h)', 'm', 0.5, 0, 1.5, 0.01),
    /**
     * Distance between the left and right wheels (same front and rear). Range 0.5…2.5 m, default
     * 1.57 (UI step 0.01). Its upper bound is part of the step's stability argument (step.ts).
     */
    trackWidthM: num('track width', 'm', 1.57, 0.5, 2.5, 0.01),
    /**
     * Overall width of the body (without mirrors): what the view draws and what the lab’s
     * lane-change gates are sized for (ISO 3888-2). No effect on the physics. Default: the Corvette
     * C5’s 1.87 m. Range 0.5…3 m, default 1.87 (UI step 0.01).
     */
    widthM: num('body width', 'm', 1.87, 0.5, 3, 0.01),
  },
  /**
   * Aerodynamic drag and rolling resistance (switched by model.drag and model.rollingResistance).
   */
  aero: {
    /**
     * Aerodynamic drag F = −C_drag·v·|v|; ½·Cd·A·ρ = ½·0.30·2.2·1.29 for the Corvette. Range 0…5
     * N/(m/s)², default 0.4257 (UI step 0.0001).
     */
    dragCoefficient: num('C_drag', 'N/(m/s)²', 0.4257, 0, 5, 0.0001),
    /**
     * Rolling resistance F = −C_rr·v (about 30 × C_drag, per the tutorial). Range 0…200 N/(m/s),
     * default 12.8 (UI step 0.1).
     */
    rollingResistance: num('C_rr', 'N/(m/s)', 12.8, 0, 200, 0.1),
  },
  /**
   * The tyres: the lecture's linear tyre (μ, C_t, C_a), the slip speed floor, and the Magic Formula
   * tyre's curves, load sensitivity and relaxation length (model.tyre).
   */
  tyres: {
    /**
     * Peak friction: a tyre transmits at most μ × its load. 1.0 street, 1.5 racing, 0.5 gravel.
     * Dimensionless, range 0.05…2.5, default 1 (UI step 0.01).
     */
    frictionCoefficient: num('μ', '', 1, 0.05, 2.5, 0.01),
    /**
     * Longitudinal force per unit slip ratio, per newton of load, before it saturates at μ. Range
     * 1…100 1/unit slip, default 22 (UI step 0.1).
     */
    tractionStiffness: num('C_t', '1/unit slip', 22, 1, 100, 0.1),
    /**
     * Front lateral force per radian of slip angle, per newton of load, before it saturates at μ.
     * Range 1…100 1/rad, default 26 (UI step 0.1).
     */
    corneringStiffnessFront: num('C_a front', '1/rad', 26, 1, 100, 0.1),
    /**
     * Rear lateral force per radian of slip angle, per newton of load. Above the front: understeer.
     * Range 1…100 1/rad, default 28 (UI step 0.1).
     */
    corneringStiffnessRear: num('C_a rear', '1/rad', 28, 1, 100, 0.1),
    /**
     * Slip ratio and slip angle divide by max(|v|, this), so that they stay finite at rest. Range
     * 0.05…5 m/s, default 0.5 (UI step 0.01).
     */
    slipSpeedFloorMps: num('slip speed floor', 'm/s', 0.5, 0.05, 5, 0.01),
    /**
     * Magic Formula stiffness factor B of the longitudinal curve (slip ratio). Default: the "dry
     * tarmac" fit B 10, C 1.9, E 0.97 that MathWorks publishes for its Tire-Road Interaction (Magic
     * Formula) block after Pacejka, "Tire and Vehicle Dynamics". Range 1…50 1/unit slip, default 10
     * (UI step 0.1).
     */
    mfLongB: num('MF long. B', '1/unit slip', 10, 1, 50, 0.1),
    /**
     * Magic Formula shape factor C of the longitudinal curve. 1.1…2 keeps a finite peak and a force
     * that never turns against the slip. Dimensionless, range 1.1…2, default 1.9 (UI step 0.01).
     */
    mfLongC: num('MF long. C', '', 1.9, 1.1, 2, 0.01),
    /**
     * Magic Formula curvature factor E of the longitudinal curve; up to 1 the curve has a single
     * peak. Near 1 the force falls slowly after the peak. Dimensionless, range −10…1, default 0.97
     * (UI step 0.01).
     */
    mfLongE: num('MF long. E', '', 0.97, -10, 1, 0.01),
    /**
     * Magic Formula stiffness factor B of the lateral curve (slip angle, rad). Default 20: with C
     * 1.3, B·C ≈ 26/rad, the lecture’s cornering stiffness per newton of load. Range 1…50 1/rad,
     * default 20 (UI step 0.1).
     */
    mfLatB: num('MF lat. B', '1/rad', 20, 1, 50, 0.1),
    /**
     * Magic Formula shape factor C of the lateral curve; 1.3 is the typical side-force value
     * (Bakker, Nyborg and Pacejka, SAE 870421, 1987). Dimensionless, range 1.1…2, default 1.3 (UI
     * step 0.01).
     */
    mfLatC: num('MF lat. C', '', 1.3, 1.1, 2, 0.01),
    /**
     * Magic Formula curvature factor E of the lateral curve; −1 puts the peak near 5°, a passenger
     * tyre’s 4–6° (chosen, not fitted). Dimensionless, range −10…1, default −1 (UI step 0.01).
     */
    mfLatE: num('MF lat. E', '', -1, -10, 1, 0.01),
    /**
     * Magic Formula tyre: μ(F_z) = μ·max(0.2, 1 − k·(F_z − F_z0)/F_z0). 0 turns it off; a loaded
     * tyre grips less per newton, so weight transfer costs grip. Dimensionless, range 0…0.5,
     * default 0.1 (UI step 0.01).
     */
    loadSensitivity: num('load sensitivity', '', 0.1, 0, 0.5, 0.01),
    /**
     * Magic Formula tyre: the load at which the tyre has exactly μ (the F_z0 of the load
     * sensitivity). Range 500…20000 N, default 4000 (UI step 10).
     */
    nominalLoadN: num('nominal load F_z0', 'N', 4000, 500, 20000, 10),
    /**
     * Magic Formula tyre: the rolling distance over which slip builds up (a first-order lag whose
     * length shrinks to 0 at the curve’s peak, as a real carcass’s does). 0 turns it off; passenger
     * tyres are about 0.2–0.5 m. Range 0…2 m, default 0 (UI step 0.01).
     */
    relaxationLengthM: num('relaxation length', 'm', 0, 0, 2, 0.01),
  },
  /** Each wheel's rolling radius and mass (the same four wheels). */
  wheels: {
    /** Rolling radius of every wheel. Range 0.1…1 m, default 0.34 (UI step 0.01). */
    radiusM: num('wheel radius', 'm', 0.34, 0.1, 1, 0.01),
    /**
     * Mass of one wheel with its brake and hub; inertia I_w = m·r²/2. Range 1…100 kg, default 75
     * (UI step 1). Its upper bound, against chassis.massKg ≥ 500 kg, keeps the step stable
     * (step.ts).
     */
    massKg: num('wheel mass', 'kg', 75, 1, 100, 1),
  },
} as const satisfies Record<string, Record<string, ParamSpec>>;
