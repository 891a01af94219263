/**
 * Step stage 3b: the driver's aids (beyond the lecture): ABS, traction control and stability
 * control, controllers that run in the step between the torques (torques.ts) and the wheels
 * (wheels.ts). Each reads the state of the last step and may change this step's brake
 * torques (x.brakeNm) and drive torques (x.driveNm); each reports how much it acts in
 * s.absActive, s.tcsActive, s.escActive (0…1). With every aid off the stage changes nothing.
 *
 * Order: traction control trims the drive (tcs.ts); then, for that drive, ABS caps each braked
 * wheel's service brake at its brake limit, the torque that ends the step at the tyre's peak
 * slip (abs.ts); stability control adds single-wheel braking up to that limit (esc.ts). All three need the slip-ratio wheel model (`model.wheels: "slip"`): rolling wheels
 * have no slip, and their brakes act on the body.
 */
import * as abs from './abs';
import type { CarConfig } from './config';
import * as esc from './esc';
import type { CarState } from './state';
import type { StepContext } from './step-context';
import * as tcs from './tcs';

// Imports bound once to module constants (see step.ts).
const { stageAbs } = abs;
const { stageTcs } = tcs;
const { stageEsc } = esc;

export function stageAids(s: CarState, cfg: CarConfig, x: StepContext): void {
  const p = cfg.params;
  const a = p.aids;
  s.absActive = 0;
  s.tcsActive = 0;
  s.escActive = 0;
  // x.aids: an aid is on, and the wheels have slip ratios (step.ts).
  if (!x.aids) return;
  if (a.tcs) stageTcs(s, cfg, x);
  if (a.abs) stageAbs(s, cfg, x);
  if (a.esc) stageEsc(s, cfg, x);
}
