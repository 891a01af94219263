/**
 * Top speed: full throttle, the automatic shifting, steering straight, until the speed changes
 * by less than 0.1 km/h over 10 s. Measured: that speed and the gear it is held in. Theory:
 * where the full-throttle force at the wheels meets the road load (theory.ts
 * theoreticalTopSpeed), which leaves out only the tyres' slip.
 *
 * The run starts from rest in first gear, as a magazine's would: the speed nears its limit
 * exponentially (a time constant m/(dF/dv) of about 20 s), so the stopping rule ends the run
 * some 0.2 km/h below the car's own equilibrium after two or three simulated minutes, a few
 * tenths of a second of computing. Starting from rest also lets the test find what theory
 * cannot: a gear the automatic will not leave, or a speed the car never reaches.
 *
 * Progress (for the page's bar) is measured against the stopping rule itself: the first 10 s
 * are the first 5 %, then the share of the way, on a log scale, from the first 10-second
 * change of speed down to the 0.1 km/h that ends the run (the change falls roughly
 * exponentially, so the bar moves at a roughly even pace).
 */
import type { Controls } from 'car-physics-engine';
import { type CarConfig, createState, neutralControls, step } from 'car-physics-engine/model';
import { cannotDrive } from './acceleration';
import { SeriesRecorder } from './fit';
import { theoreticalTopSpeed } from './theory';
import { type LabRunHooks, NO_HOOKS } from './run-hooks';
import { LabError, type LabOutcome, type LabSetup } from './types';

/** The settling criterion: less than this change of speed, km/h … */
export const TOP_SPEED_SETTLED_KMH = 0.1;
/** … over this long, s. */
export const TOP_SPEED_WINDOW_S = 10;
/** The longest top-speed run, s (then the speed reached is reported as it is). */
export const TOP_SPEED_MAX_S = 900;

/** Flies the top-speed test on `cfg` at the setup's step. */
export function runTopSpeed(
  setup: LabSetup,
  cfg: CarConfig,
  hooks: LabRunHooks = NO_HOOKS,
): LabOutcome {
  const why = cannotDrive(cfg);
  if (why) throw new LabError(`topSpeed: ${why}`);
  const dt = setup.dtS;
  const theory = theoreticalTopSpeed(cfg);
  // Stryker disable next-line ObjectLiteral: createState's defaults (DEFAULT_INITIAL) are speed 0 in gear 1, the same start
  const s = createState(cfg, { speedMps: 0, gear: 1 });
  const c: Controls = { ...neutralControls(), throttle: 1 };
  // The speed once a second, to compare with the one TOP_SPEED_WINDOW_S earlier.
  // Stryker disable next-line ArithmeticOperator: the run starts from rest, and 0·3.6 = 0/3.6
  const perSecond: number[] = [s.vLongMps * 3.6];
  const rec = new SeriesRecorder(['tS', 'speedKmh', 'gear'], 1);
  // Stryker disable next-line ArithmeticOperator: the run starts from rest, and 0·3.6 = 0/3.6
  rec.add(0, s.vLongMps * 3.6, s.gear);
  let nextMark = 1;
  let settled = false;
  let firstChangeKmh = 0;
  const n = Math.ceil(TOP_SPEED_MAX_S / dt);
  for (let i = 1; i <= n; i++) {
    step(s, c, cfg, dt);
    hooks.trace?.add(i * dt, s);
    if (i * dt + 1e-9 * dt >= nextMark) {
      const v = s.vLongMps * 3.6;
      perSecond.push(v);
      rec.add(nextMark, v, s.gear);
      nextMark++;
      const k = perSecond.length - 1;
      if (hooks.progress) {
        if (k < TOP_SPEED_WINDOW_S) hooks.progress((0.05 * k) / TOP_SPEED_WINDOW_S);
        else {
          const change = Math.abs(v - perSecond[k - TOP_SPEED_WINDOW_S]!);
          if (k === TOP_SPEED_WINDOW_S)
            firstChangeKmh = Math.max(change, TOP_SPEED_SETTLED_KMH * 2);
          // The progress bar's estimate only (the stopping rule below never reads it).
          /* eslint-disable no-restricted-properties */
          const span = Math.log(firstChangeKmh / TOP_SPEED_SETTLED_KMH);
          const got = Math.log(firstChangeKmh / Math.max(change, TOP_SPEED_SETTLED_KMH));
          /* eslint-enable no-restricted-properties */
          hooks.progress(0.05 + 0.95 * Math.max(0, Math.min(1, got / span)));
        }
      }
      if (
        // Stryker disable next-line ConditionalExpression: before the first window perSecond[k − 10] is undefined, the difference NaN and the test below false anyway
        k >= TOP_SPEED_WINDOW_S &&
        Math.abs(v - perSecond[k - TOP_SPEED_WINDOW_S]!) < TOP_SPEED_SETTLED_KMH
      ) {
        settled = true;
        break;
      }
    }
  }
  return {
    results: {
      topSpeedKmh: s.vLongMps * 3.6,
      topSpeedGear: s.gear,
      settled,
    },
    theory: {
      topSpeedKmh: Number.isFinite(theory.speedMps) ? theory.speedMps * 3.6 : null,
      topSpeedGear: theory.gear,
    },
    series: { speed: rec.done() },
  };
}
