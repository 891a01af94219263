/**
 * The steady-speed test rig (scenario `test.holdSpeed`): it holds the car's forward speed at a
 * set value from outside the physics, as a rolling road with a towing arm would, so that
 * steady-state cornering can be measured at a chosen speed. The step itself knows no rigs.
 *
 * Before each step the forward speed is set to the held value; after it, set back again (the
 * step's own change of it, whatever the forces, is what the rig's arm absorbs), and the
 * reported forward acceleration is that of the held motion, dv_long/dt − v_lat·r = −v_lat·r.
 */
import type { CarConfig } from '../physics/config';
import type { CarState, Controls } from '../physics/state';
import { step } from '../physics/step';

/** One step of `s` on the rig at `speedMps` (m/s, along the body). */
export function stepHeld(
  s: CarState,
  controls: Controls,
  cfg: CarConfig,
  dt: number,
  speedMps: number,
): void {
  s.vLongMps = speedMps;
  step(s, controls, cfg, dt);
  s.vLongMps = speedMps;
  s.accelLongMps2 = -s.vLatMps * s.yawRateRadps;
}
