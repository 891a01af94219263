/**
 * Sine with dwell: FMVSS 126 (49 CFR 571.126, S7.6 and S7.9; the criteria S5.2.1–S5.2.3), as
 * src/sim/sine-with-dwell.ts scripts and judges it: A, the road-wheel angle for 0.3 g in a
 * slowly increasing steer at 80 km/h; then at 80 km/h with the throttle released and the
 * automatic on, a 0.7 Hz sine with a 500 ms dwell at its second peak, amplitudes 1.5·A, 2·A, …
 * 6.5·A, each steered left first and right first.
 *
 * Results: `amplitudes`, one record per run: { factor, direction ("left" | "right"), steer
 * (the amplitude, degrees of road-wheel angle), yawRatio1s and yawRatio175s (the yaw rate
 * 1.0 s and 1.75 s after the completion of steer as fractions of its first peak after the
 * steering changes sign; 1 = still turning as fast), lateralDisplacementM (of the CG 1.07 s
 * after the beginning of steer), pass }; `pass` when every run meets the yaw-rate limits (35 %
 * and 20 %) and, from 5·A, the 1.83 m displacement; `steerADeg`, A itself.
 * Theory: A from the bicycle model, 0.3·g·(L/v² + K).
 */
import type { Controls } from 'car-physics-engine';
import {
  type CarConfig,
  createState,
  GRAVITY_MPS2,
  neutralControls,
  step,
} from 'car-physics-engine/model';
import {
  SIS_FIT_BAND_G,
  SWD_AMPLITUDE_FACTORS,
  SWD_RUN_S,
  SWD_SPEED_MPS,
  coastingGear,
  runSineWithDwell,
  sineWithDwellSteer,
  slowlyIncreasingSteerA,
} from '../sim/sine-with-dwell';
import { SeriesRecorder, finiteOrNull, stepsPer } from './fit';
import { cannotCorner } from './skidpad';
import { DEG, steerForLateralRad } from './theory';
import { type LabRunHooks, NO_HOOKS } from './run-hooks';
import { LabError, type LabOutcome, type LabSetup, type LabValue } from './types';

/** The yaw rate and steer of one sine-with-dwell run over time, for the plot. */
function swdSeries(
  cfg: CarConfig,
  dt: number,
  amplitudeRad: number,
  hooks: LabRunHooks,
): Record<string, number[]> {
  const maxAngle = cfg.params.steering.maxAngleRad;
  const s = createState(cfg, { speedMps: SWD_SPEED_MPS, gear: coastingGear(cfg) });
  const c: Controls = neutralControls();
  const rec = new SeriesRecorder(
    ['tS', 'steerDeg', 'yawRateDegps', 'lateralM'],
    stepsPer(0.01, dt),
  );
  rec.add(0, 0, 0, 0);
  const n = Math.round(SWD_RUN_S / dt);
  for (let i = 1; i <= n; i++) {
    const t = i * dt;
    const d = sineWithDwellSteer(t, amplitudeRad, 1);
    c.steer = d / maxAngle;
    step(s, c, cfg, dt);
    rec.add(t, d * DEG, s.yawRateRadps * DEG, s.yM);
    hooks.trace?.add(t, s);
  }
  return rec.done();
}

/**
 * Why `cfg` cannot fly the sine with dwell, or undefined: it needs the dynamic lateral model,
 * and tyres that can hold the slowly increasing steer's fit band (up to 0.375 g) at all.
 */
export function cannotSineWithDwell(cfg: CarConfig): string | undefined {
  const why = cannotCorner(cfg);
  if (why) return why;
  const mu = cfg.params.tyres.frictionCoefficient;
  if (mu < SIS_FIT_BAND_G[1]) {
    return `tyres.frictionCoefficient ${mu} gives at most ${mu} g; FMVSS 126's A is the steer for 0.3 g, found from a line fitted up to ${SIS_FIT_BAND_G[1]} g`;
  }
  return undefined;
}

/**
 * Flies the FMVSS 126 series on `cfg` at the setup's step. Progress: the runs flown, of the
 * slowly increasing steer, the 2 × 11 amplitudes and the largest left one again for its plot.
 */
export function runSineWithDwellTest(
  setup: LabSetup,
  cfg: CarConfig,
  hooks: LabRunHooks = NO_HOOKS,
): LabOutcome {
  const why = cannotSineWithDwell(cfg);
  if (why) throw new LabError(`sineWithDwell: ${why}`);
  const dt = setup.dtS;
  let a: number;
  try {
    a = slowlyIncreasingSteerA(cfg, dt);
  } catch (e) {
    throw new LabError(`sineWithDwell: ${(e as Error).message}`);
  }
  const planned = 2 + 2 * SWD_AMPLITUDE_FACTORS.length;
  let flown = 1;
  hooks.progress?.(flown / planned);
  if (!(a > 0)) {
    throw new LabError(
      'sineWithDwell: the slowly increasing steer found no steer for 0.3 g (the car does not hold 0.3 g steadily at 80 km/h)',
    );
  }
  const runs: LabValue[] = [];
  const ratios: Record<string, number[]> = {
    factor: [],
    yawRatio1sLeft: [],
    yawRatio175sLeft: [],
    yawRatio1sRight: [],
    yawRatio175sRight: [],
  };
  let pass = true;
  for (const factor of SWD_AMPLITUDE_FACTORS) {
    ratios.factor!.push(factor);
    for (const direction of [1, -1] as const) {
      const r = runSineWithDwell(cfg, factor * a, direction, factor, dt);
      hooks.progress?.(++flown / planned);
      const ok = r.yawPass && r.lateralPass;
      pass &&= ok;
      runs.push({
        factor,
        direction: direction === 1 ? 'left' : 'right',
        steer: factor * a * DEG,
        yawRatio1s: finiteOrNull(r.ratio1s),
        yawRatio175s: finiteOrNull(r.ratio175s),
        lateralDisplacementM: finiteOrNull(r.lateralM),
        pass: ok,
      });
      const side = direction === 1 ? 'Left' : 'Right';
      ratios[`yawRatio1s${side}`]!.push(r.ratio1s);
      ratios[`yawRatio175s${side}`]!.push(r.ratio175s);
    }
  }
  const last = SWD_AMPLITUDE_FACTORS.at(-1)!;
  return {
    results: { amplitudes: runs, pass, steerADeg: a * DEG },
    theory: { steerADeg: steerForLateralRad(cfg, SWD_SPEED_MPS, 0.3 * GRAVITY_MPS2) * DEG },
    series: { ratios, largestLeft: swdSeries(cfg, dt, last * a, hooks) },
  };
}
