/**
 * The shadow cars' cost per physics step (`npm run bench`, after the physics figures): three
 * shadows (the default preset, the hatchback, the rally car) stepped with the driver's
 * controls through the fleet (src/sim/shadow-fleet.ts), and the comparison's sampling (every
 * 10th step: every channel of four cars, three projections onto 30 s of the driver's path;
 * src/telemetry/compare-recorder.ts), in ns per driver step, best of five rounds; and the
 * allocation over a round: on a first pass the keyframes clone one state per car per 1000
 * steps (their first save), on a second pass over the same steps (after a seek to 0, as a
 * replay does) they are overwritten in place and nothing is allocated.
 */
import { PerformanceObserver } from 'node:perf_hooks';
import { compileConfig } from '../packages/car-physics-engine/src/physics/config';
import { DEFAULT_PRESET, presetParams } from '../packages/car-physics-engine/src/physics/presets';
import { type Controls, neutralControls } from '../packages/car-physics-engine/src/physics/state';
import { createState } from '../packages/car-physics-engine/src/physics/create-state';
import { step } from '../packages/car-physics-engine/src/physics/step';
import { ShadowFleet } from '../src/sim/shadow-fleet';
import { CompareRecorder } from '../src/telemetry/compare-recorder';

const DT = 0.001;

/** Full throttle with a slalom of the steering, braking every 8 s. */
function script(i: number, c: Controls): void {
  const t = i * DT;
  c.throttle = t % 8 < 6 ? 1 : 0;
  c.brake = t % 8 >= 6 ? 0.6 : 0;
  c.steer = 0.3 * Math.sin(t * 0.9);
}

interface Rig {
  run(from: number, n: number): void;
  fleet: ShadowFleet;
}

function rig(withCompare: boolean): Rig {
  const cfg = compileConfig(presetParams(DEFAULT_PRESET));
  const driver = createState(cfg);
  const fleet = new ShadowFleet();
  const drive = {
    initialState: { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 },
    stepS: () => DT,
    cursor: () => ({ controlsAt: () => undefined }),
  };
  for (const id of [DEFAULT_PRESET, 'hatchback', 'rally-gravel']) {
    fleet.add(
      { label: id, source: `preset:${id}`, presetId: id, params: presetParams(id) },
      drive,
      0,
    );
  }
  const compare = new CompareRecorder({ dtS: DT, every: 10 });
  const c = neutralControls();
  return {
    fleet,
    run(from: number, n: number) {
      for (let i = from; i < from + n; i++) {
        script(i, c);
        step(driver, c, cfg, DT);
        fleet.step(c, DT, i + 1);
        if (withCompare) compare.record(i + 1, driver, fleet.shadows);
      }
      if (!Number.isFinite(driver.xM)) throw new Error('non-finite state in the benchmark');
    },
  };
}

/** Best-of-five ns per step of `n` steps of `r` (after a warm-up), restarting at 0 each round. */
function nsPerStep(r: Rig, n: number): number {
  r.run(0, 100_000);
  let best = Infinity;
  for (let round = 0; round < 5; round++) {
    r.fleet.seek(0);
    const t0 = process.hrtime.bigint();
    r.run(0, n);
    best = Math.min(best, Number(process.hrtime.bigint() - t0) / n);
  }
  return best;
}

async function allocation(
  r: Rig,
  n: number,
  seekFirst: boolean,
): Promise<{ gcs: number; bytesPerStep: number }> {
  let gcs = 0;
  const obs = new PerformanceObserver((list) => {
    gcs += list.getEntries().length;
  });
  obs.observe({ entryTypes: ['gc'] });
  await new Promise((res) => setTimeout(res, 50));
  if (seekFirst) r.fleet.seek(0);
  const heap0 = process.memoryUsage().heapUsed;
  r.run(0, n);
  const heap1 = process.memoryUsage().heapUsed;
  await new Promise((res) => setTimeout(res, 50));
  obs.disconnect();
  return { gcs, bytesPerStep: Math.max(0, heap1 - heap0) / n };
}

/** Runs the shadow benchmark; returns its table rows and its JSON figures. */
export async function shadowBench(quick: boolean): Promise<{
  rows: [string, string, string][];
  json: Record<string, number>;
}> {
  const n = quick ? 100_000 : 300_000;
  // The driver alone, for the ratio.
  const cfg = compileConfig(presetParams(DEFAULT_PRESET));
  const alone = createState(cfg);
  const c = neutralControls();
  let driverNs = Infinity;
  for (let round = 0; round < 5; round++) {
    const t0 = process.hrtime.bigint();
    for (let i = 0; i < n; i++) {
      script(i, c);
      step(alone, c, cfg, DT);
    }
    driverNs = Math.min(driverNs, Number(process.hrtime.bigint() - t0) / n);
  }
  const fleetNs = nsPerStep(rig(false), n) - driverNs;
  const allNs = nsPerStep(rig(true), n) - driverNs;
  // A fresh rig (the code is compiled by now): the first pass saves new keyframes; the
  // second, after seek(0), overwrites them.
  const a = rig(true);
  const first = await allocation(a, n, false);
  const again = await allocation(a, n, true);
  return {
    rows: [
      ['3 shadows, fleet step per driver step', `${fleetNs.toFixed(0)} ns`, '(3 physics steps)'],
      [
        '3 shadows + comparison sampling (100 Hz)',
        `${allNs.toFixed(0)} ns per step (${((allNs + driverNs) / driverNs).toFixed(2)} × the driver alone)`,
        '< 1 ms per 16 steps',
      ],
      [
        'shadows, allocation, first pass',
        `${first.gcs} GCs / ${first.bytesPerStep.toFixed(2)} B per step`,
        '(keyframes: 1 state per car per 1000 steps)',
      ],
      [
        'shadows, allocation, after a seek',
        `${again.gcs} GCs / ${again.bytesPerStep.toFixed(3)} B per step`,
        '0 / 0 B per step',
      ],
    ],
    json: {
      shadowFleetNsPerStep: +fleetNs.toFixed(1),
      shadowFleetAndCompareNsPerStep: +allNs.toFixed(1),
      shadowGcsFirstPass: first.gcs,
      shadowBytesPerStepFirstPass: +first.bytesPerStep.toFixed(3),
      shadowGcsAfterSeek: again.gcs,
      shadowBytesPerStepAfterSeek: +again.bytesPerStep.toFixed(4),
    },
  };
}
