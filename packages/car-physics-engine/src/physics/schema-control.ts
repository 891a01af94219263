/**
 * Parameter groups of the controls and the model: brakes, driver aids, steering and the model
 * switches, one per chapter of the lecture (schema.ts).
 */
import { bool, choice, num, type ParamSpec } from './schema-spec';

export const CONTROL_GROUPS = {
  brakes: {
    constantForceN: num(
      'constant brake force',
      'N',
      10000,
      0,
      100000,
      10,
      'Brake force at full pedal in the "constantForce" brake model (C_brake of the lecture).',
    ),
    maxTorqueNm: num(
      'brake torque',
      'N·m',
      5000,
      0,
      50000,
      10,
      'Total brake torque of all four wheels at full pedal in the "torque" brake model. The default, split 70/30, brings each axle to its grip limit near 1 g.',
    ),
    frontBias: num(
      'front bias',
      '',
      0.7,
      0,
      1,
      0.01,
      'Share of the brake torque (or force) on the front axle.',
    ),
    handbrakeTorqueNm: num(
      'handbrake torque',
      'N·m',
      2500,
      0,
      20000,
      10,
      'Total handbrake torque on the rear axle at full pull.',
    ),
  },
  aids: {
    abs: bool(
      'ABS',
      false,
      'Anti-lock brakes: each wheel’s brake torque is modulated so that its slip stays near the tyre’s peak, and the car steers while it brakes.',
    ),
    tcs: bool(
      'traction control',
      false,
      'Traction control: trims the drive torque so that the driven wheels’ slip stays near the tyre’s peak.',
    ),
    esc: bool(
      'stability control',
      false,
      'Electronic stability control: brakes single wheels to bring the yaw rate back to what the steering asks for.',
    ),
    absSlipFactor: num(
      'ABS target slip',
      '× peak slip',
      1,
      0.5,
      3,
      0.01,
      'ABS holds each braked wheel’s slip ratio at this multiple of the tyre’s peak slip (μ/C_t on the lecture tyre, the Magic Formula curve’s peak on that tyre). Below 1 it gives up braking force for steering; above 1 the reverse.',
    ),
    tcsSlipFactor: num(
      'TCS target slip',
      '× peak slip',
      1,
      0.5,
      3,
      0.01,
      'Traction control holds each driven wheel’s slip ratio at or below this multiple of the tyre’s peak slip, by trimming the drive torque and braking a wheel that spins alone.',
    ),
    escGainNmPerRadps: num(
      'ESC gain',
      'N·m/(rad/s)',
      20000,
      0,
      200000,
      100,
      'Stability control: brake torque on the wheel it brakes per rad/s of yaw-rate error beyond the deadband (at most what keeps that wheel at its peak slip).',
    ),
    escDeadbandRadps: num(
      'ESC deadband',
      'rad/s',
      0.1,
      0,
      1,
      0.005,
      'Stability control: the yaw-rate error (measured minus what the steering asks for) it leaves alone.',
    ),
  },
  steering: {
    maxAngleRad: num(
      'max steer angle',
      'rad',
      0.6,
      0.05,
      1,
      0.01,
      'Front wheel angle δ at full steering input.',
    ),
    blendSpeedMps: num(
      'blend speed',
      'm/s',
      5,
      0.5,
      30,
      0.1,
      'In the "blend" lateral model, the speed above which the car is fully dynamic.',
    ),
  },
  model: {
    drive: choice(
      'drive',
      ['engine', 'constantForce'] as const,
      'engine',
      'Drive from the engine torque curve through the gearbox, or a constant force × throttle.',
    ),
    wheels: choice(
      'wheels',
      ['slip', 'rolling'] as const,
      'slip',
      'Integrate each wheel’s spin with slip ratio, or let the wheels roll (ω = v/r).',
    ),
    brakes: choice(
      'brakes',
      ['torque', 'constantForce'] as const,
      'torque',
      'Brake torque on the wheels, or a constant force on the body (lecture chapter 1).',
    ),
    weightTransfer: bool(
      'weight transfer',
      true,
      'Shift load front/rear and left/right with acceleration.',
    ),
    lateral: choice(
      'lateral',
      ['blend', 'dynamic', 'kinematic'] as const,
      'blend',
      'Kinematic turning (R = L/sin δ: the car follows its steering with no tyre forces at all, so even locked wheels steer it), slip angles and lateral forces, or a blend of the two.',
    ),
    drag: bool('drag', true, 'Aerodynamic drag −C_drag·v·|v|.'),
    rollingResistance: bool('rolling resistance', true, 'Rolling resistance −C_rr·v.'),
    frictionCircle: bool(
      'friction circle',
      true,
      'Combine longitudinal and lateral slip so a tyre never exceeds μ·W in any direction; past the peak the force turns towards the sliding velocity, so a locked wheel cannot steer.',
    ),
    tyre: choice(
      'tyre',
      ['lecture', 'magicFormula'] as const,
      'lecture',
      'The lecture’s linear tyre that saturates at μ·W, or the Magic Formula tyre (beyond the lecture): a curve that peaks and falls, with load sensitivity.',
    ),
  },
} as const satisfies Record<string, Record<string, ParamSpec>>;
