/** Parameter groups of the car's body: chassis, aerodynamics, tyres and wheels (schema.ts). */
import { num, type ParamSpec } from './schema-spec';

export const BODY_GROUPS = {
  chassis: {
    massKg: num('mass', 'kg', 1500, 500, 10000, 10),
    yawInertiaKgM2: num('yaw inertia', 'kg·m²', 2500, 500, 50000, 10),
    cgToFrontAxleM: num('CG to front axle (b)', 'm', 1.3, 0.3, 3, 0.01),
    cgToRearAxleM: num('CG to rear axle (c)', 'm', 1.35, 0.3, 3, 0.01),
    cgHeightM: num('CG height (h)', 'm', 0.5, 0, 1.5, 0.01),
    trackWidthM: num('track width', 'm', 1.57, 0.5, 2.5, 0.01),
    widthM: num('body width', 'm', 1.87, 0.5, 3, 0.01),
  },
  aero: {
    dragCoefficient: num('C_drag', 'N/(m/s)²', 0.4257, 0, 5, 0.0001),
    rollingResistance: num('C_rr', 'N/(m/s)', 12.8, 0, 200, 0.1),
  },
  tyres: {
    frictionCoefficient: num('μ', '', 1, 0.05, 2.5, 0.01),
    tractionStiffness: num('C_t', '1/unit slip', 22, 1, 100, 0.1),
    corneringStiffnessFront: num('C_a front', '1/rad', 26, 1, 100, 0.1),
    corneringStiffnessRear: num('C_a rear', '1/rad', 28, 1, 100, 0.1),
    slipSpeedFloorMps: num('slip speed floor', 'm/s', 0.5, 0.05, 5, 0.01),
    mfLongB: num('MF long. B', '1/unit slip', 10, 1, 50, 0.1),
    mfLongC: num('MF long. C', '', 1.9, 1.1, 2, 0.01),
    mfLongE: num('MF long. E', '', 0.97, -10, 1, 0.01),
    mfLatB: num('MF lat. B', '1/rad', 20, 1, 50, 0.1),
    mfLatC: num('MF lat. C', '', 1.3, 1.1, 2, 0.01),
    mfLatE: num('MF lat. E', '', -1, -10, 1, 0.01),
    loadSensitivity: num('load sensitivity', '', 0.1, 0, 0.5, 0.01),
    nominalLoadN: num('nominal load F_z0', 'N', 4000, 500, 20000, 10),
    relaxationLengthM: num('relaxation length', 'm', 0, 0, 2, 0.01),
  },
  wheels: {
    radiusM: num('wheel radius', 'm', 0.34, 0.1, 1, 0.01),
    massKg: num('wheel mass', 'kg', 75, 1, 100, 1),
  },
} as const satisfies Record<string, Record<string, ParamSpec>>;
