/**
 * Parameter groups of the controls and the model: brakes, driver aids, steering and the model
 * switches, one per chapter of the lecture (schema.ts).
 */
import { bool, choice, num, type ParamSpec } from './schema-spec';

export const CONTROL_GROUPS = {
  /**
   * The brakes: the constant-force model's force, the torque model's total torque and its front
   * bias (model.brakes), and the handbrake.
   */
  brakes: {
    /**
     * Brake force at full pedal in the "constantForce" brake model (C_brake of the lecture). Range
     * 0…100000 N, default 10000 (UI step 10).
     */
    constantForceN: num('constant brake force', 'N', 10000, 0, 100000, 10),
    /**
     * Total brake torque of all four wheels at full pedal in the "torque" brake model. The default,
     * split 70/30, brings each axle to its grip limit near 1 g. Range 0…50000 N·m, default 5000 (UI
     * step 10).
     */
    maxTorqueNm: num('brake torque', 'N·m', 5000, 0, 50000, 10),
    /**
     * Share of the brake torque (or force) on the front axle. Dimensionless, range 0…1, default 0.7
     * (UI step 0.01).
     */
    frontBias: num('front bias', '', 0.7, 0, 1, 0.01),
    /**
     * Total handbrake torque on the rear axle at full pull. Range 0…20000 N·m, default 2500 (UI
     * step 10).
     */
    handbrakeTorqueNm: num('handbrake torque', 'N·m', 2500, 0, 20000, 10),
  },
  /**
   * The driver's aids, beyond the lecture: ABS, traction control and stability control (aids.ts)
   * with their targets and gains; they act only with slip-ratio wheels (model.wheels "slip").
   */
  aids: {
    /**
     * Anti-lock brakes: each wheel’s brake torque is modulated so that its slip stays near the
     * tyre’s peak, and the car steers while it brakes. On/off (default off).
     */
    abs: bool('ABS', false),
    /**
     * Traction control: trims the drive torque so that the driven wheels’ slip stays near the
     * tyre’s peak. On/off (default off).
     */
    tcs: bool('traction control', false),
    /**
     * Electronic stability control: brakes single wheels to bring the yaw rate back to what the
     * steering asks for. On/off (default off).
     */
    esc: bool('stability control', false),
    /**
     * ABS holds each braked wheel’s slip ratio at this multiple of the tyre’s peak slip (μ/C_t on
     * the lecture tyre, the Magic Formula curve’s peak on that tyre). Below 1 it gives up braking
     * force for steering; above 1 the reverse. Range 0.5…3 × peak slip, default 1 (UI step 0.01).
     */
    absSlipFactor: num('ABS target slip', '× peak slip', 1, 0.5, 3, 0.01),
    /**
     * Traction control holds each driven wheel’s slip ratio at or below this multiple of the tyre’s
     * peak slip, by trimming the drive torque and braking a wheel that spins alone. Range 0.5…3 ×
     * peak slip, default 1 (UI step 0.01).
     */
    tcsSlipFactor: num('TCS target slip', '× peak slip', 1, 0.5, 3, 0.01),
    /**
     * Stability control: brake torque on the wheel it brakes per rad/s of yaw-rate error beyond the
     * deadband (at most what keeps that wheel at its peak slip). Range 0…200000 N·m/(rad/s),
     * default 20000 (UI step 100).
     */
    escGainNmPerRadps: num('ESC gain', 'N·m/(rad/s)', 20000, 0, 200000, 100),
    /**
     * Stability control: the yaw-rate error (measured minus what the steering asks for) it leaves
     * alone. Range 0…1 rad/s, default 0.1 (UI step 0.005).
     */
    escDeadbandRadps: num('ESC deadband', 'rad/s', 0.1, 0, 1, 0.005),
  },
  /** The steering: the front wheel angle at full lock and the blend lateral model's speed. */
  steering: {
    /** Front wheel angle δ at full steering input. Range 0.05…1 rad, default 0.6 (UI step 0.01). */
    maxAngleRad: num('max steer angle', 'rad', 0.6, 0.05, 1, 0.01),
    /**
     * In the "blend" lateral model, the speed above which the car is fully dynamic. Range 0.5…30
     * m/s, default 5 (UI step 0.1).
     */
    blendSpeedMps: num('blend speed', 'm/s', 5, 0.5, 30, 0.1),
  },
  /** The model switches, one per chapter of the lecture (ModelParams). */
  model: {
    /**
     * Drive from the engine torque curve through the gearbox, or a constant force × throttle. One
     * of "engine", "constantForce" (default "engine").
     */
    drive: choice('drive', ['engine', 'constantForce'] as const, 'engine'),
    /**
     * Integrate each wheel’s spin with slip ratio, or let the wheels roll (ω = v/r). One of "slip",
     * "rolling" (default "slip").
     */
    wheels: choice('wheels', ['slip', 'rolling'] as const, 'slip'),
    /**
     * Brake torque on the wheels, or a constant force on the body (lecture chapter 1). One of
     * "torque", "constantForce" (default "torque").
     */
    brakes: choice('brakes', ['torque', 'constantForce'] as const, 'torque'),
    /** Shift load front/rear and left/right with acceleration. On/off (default on). */
    weightTransfer: bool('weight transfer', true),
    /**
     * Kinematic turning (R = L/sin δ: the car follows its steering with no tyre forces at all, so
     * even locked wheels steer it), slip angles and lateral forces, or a blend of the two. One of
     * "blend", "dynamic", "kinematic" (default "blend").
     */
    lateral: choice('lateral', ['blend', 'dynamic', 'kinematic'] as const, 'blend'),
    /** Aerodynamic drag −C_drag·v·|v|. On/off (default on). */
    drag: bool('drag', true),
    /** Rolling resistance −C_rr·v. On/off (default on). */
    rollingResistance: bool('rolling resistance', true),
    /**
     * Combine longitudinal and lateral slip so a tyre never exceeds μ·W in any direction; past the
     * peak the force turns towards the sliding velocity, so a locked wheel cannot steer. On/off
     * (default on).
     */
    frictionCircle: bool('friction circle', true),
    /**
     * The lecture’s linear tyre that saturates at μ·W, or the Magic Formula tyre (beyond the
     * lecture): a curve that peaks and falls, with load sensitivity. One of "lecture",
     * "magicFormula" (default "lecture").
     */
    tyre: choice('tyre', ['lecture', 'magicFormula'] as const, 'lecture'),
  },
} as const satisfies Record<string, Record<string, ParamSpec>>;
