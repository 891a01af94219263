/**
 * A recorded drive as the App keeps one (a recording, the replay's keyframes, the car at the
 * recording's position), for the inspector's page-side tests. The car may have driven before the
 * recording started (a setup change mid-drive restarts the recording, not the car's clock).
 */
import {
  type CarConfig,
  compileConfig,
} from '../../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  type CarState,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';
import { createState } from '../../packages/car-physics-engine/src/physics/create-state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { DriveRecording } from '../../src/sim/drive-recording';
import { Keyframes } from '../../src/sim/keyframes';

/** The drive: what MomentSource and the inspector's session read. */
export interface RecordedFixture {
  cfg: CarConfig;
  state: CarState;
  recording: DriveRecording;
  replay: { mode: 'live' | 'replay'; keyframes: Keyframes };
  /** Drives `steps` more steps, recorded. */
  drive(steps: number): void;
}

/**
 * A Corvette driven `beforeSteps` unrecorded steps, then `steps` recorded ones (throttle, a
 * swerve), keyframes every 1000 steps, as the App records.
 */
export function recordedDrive(steps: number, beforeSteps = 0): RecordedFixture {
  const cfg = compileConfig(presetParams('corvette'));
  const initial = { speedMps: 5, gear: 1, xM: 0, yM: 0, headingRad: 0 };
  const state = createState(cfg, initial);
  const c = neutralControls();
  let k = 0;
  const controlsAt = (): void => {
    c.throttle = k % 3000 < 2000 ? 1 : 0.3;
    c.steer = Math.sin(k / 300) * 0.4;
    k++;
  };
  for (let i = 0; i < beforeSteps; i++) {
    controlsAt();
    step(state, c, cfg, 0.001);
  }
  const recording = new DriveRecording();
  recording.start('corvette', {}, initial, 0.001);
  const keyframes = new Keyframes(1000);
  keyframes.offer(0, state);
  const fx: RecordedFixture = {
    cfg,
    state,
    recording,
    replay: { mode: 'live', keyframes },
    drive(n: number) {
      for (let i = 0; i < n; i++) {
        controlsAt();
        const dt = recording.nextStepS;
        recording.record(c);
        step(state, c, cfg, dt);
        keyframes.offer(recording.stepCount, state);
      }
    },
  };
  fx.drive(steps);
  return fx;
}
