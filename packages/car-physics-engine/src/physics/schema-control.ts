/**
 * Parameter groups of the controls and the model: brakes, driver aids, steering and the model
 * switches, one per chapter of the lecture (schema.ts).
 */
import { bool, choice, num, type ParamSpec } from './schema-spec';

export const CONTROL_GROUPS = {
  brakes: {
    constantForceN: num('constant brake force', 'N', 10000, 0, 100000, 10),
    maxTorqueNm: num('brake torque', 'N·m', 5000, 0, 50000, 10),
    frontBias: num('front bias', '', 0.7, 0, 1, 0.01),
    handbrakeTorqueNm: num('handbrake torque', 'N·m', 2500, 0, 20000, 10),
  },
  aids: {
    abs: bool('ABS', false),
    tcs: bool('traction control', false),
    esc: bool('stability control', false),
    absSlipFactor: num('ABS target slip', '× peak slip', 1, 0.5, 3, 0.01),
    tcsSlipFactor: num('TCS target slip', '× peak slip', 1, 0.5, 3, 0.01),
    escGainNmPerRadps: num('ESC gain', 'N·m/(rad/s)', 20000, 0, 200000, 100),
    escDeadbandRadps: num('ESC deadband', 'rad/s', 0.1, 0, 1, 0.005),
  },
  steering: {
    maxAngleRad: num('max steer angle', 'rad', 0.6, 0.05, 1, 0.01),
    blendSpeedMps: num('blend speed', 'm/s', 5, 0.5, 30, 0.1),
  },
  model: {
    drive: choice('drive', ['engine', 'constantForce'] as const, 'engine'),
    wheels: choice('wheels', ['slip', 'rolling'] as const, 'slip'),
    brakes: choice('brakes', ['torque', 'constantForce'] as const, 'torque'),
    weightTransfer: bool('weight transfer', true),
    lateral: choice('lateral', ['blend', 'dynamic', 'kinematic'] as const, 'blend'),
    drag: bool('drag', true),
    rollingResistance: bool('rolling resistance', true),
    frictionCircle: bool('friction circle', true),
    tyre: choice('tyre', ['lecture', 'magicFormula'] as const, 'lecture'),
  },
} as const satisfies Record<string, Record<string, ParamSpec>>;
