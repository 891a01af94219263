/**
 * `npx tsx bench/engine-bench.ts`: the engine package's Car as a game steps it (packages/car-physics-engine/src/engine),
 * four cars of different setups stepped in turn with their events and a telemetry row each:
 * ns per car step against the bare physics step on the same drive, and the heap growth and
 * garbage collections over a million car steps (the engine promises none).
 */
import { PerformanceObserver } from 'node:perf_hooks';
import { createCar } from '../packages/car-physics-engine/src/engine/car';
import { CHANNEL_COUNT } from '../packages/car-physics-engine/src/physics/channels';
import { compileConfig } from '../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../packages/car-physics-engine/src/physics/presets';
import type { Controls } from '../packages/car-physics-engine/src/physics/state';
import { createState } from '../packages/car-physics-engine/src/physics/create-state';
import { step } from '../packages/car-physics-engine/src/physics/step';

const DT = 0.001;
const N = 1_000_000;

function drive(i: number, c: Controls): void {
  const t = (i * DT) % 20;
  c.throttle = t < 5 ? 1 : t < 9 ? 0.4 : t < 12 ? 0 : t < 16 ? 0.6 : 0;
  c.brake = t >= 9 && t < 12 ? 0.8 : 0;
  c.steer = t < 5 ? 0 : t < 9 ? 0.25 : t < 12 ? 0 : t < 16 ? -0.3 : 0.1;
  c.handbrake = 0;
}

const cars = [
  createCar(),
  createCar({ preset: 'hatchback', params: { model: { tyre: 'magicFormula' } } }),
  createCar({ preset: 'rally-gravel', params: { aids: { abs: true, tcs: true, esc: true } } }),
  createCar({ params: { drivetrain: { differential: 'limitedSlip' } } }),
];
cars[1]!.setWheelGrip(0, 0.4);
const row = new Float64Array(CHANNEL_COUNT);
const c: Controls = { throttle: 0, brake: 0, steer: 0, handbrake: 0 };
let events = 0;

function carSteps(n: number): void {
  for (let i = 0; i < n; i++) {
    drive(i, c);
    const car = cars[i & 3]!;
    car.step(DT, c);
    if (car.events.wheelLocked !== 0 || car.events.gearChanged) events++;
    car.sample(row);
  }
}

const cfgs = [
  compileConfig(presetParams('corvette')),
  compileConfig(presetParams('hatchback')),
  compileConfig(presetParams('rally-gravel')),
  compileConfig(presetParams('corvette')),
];
const states = cfgs.map((cfg) => createState(cfg));
function bareSteps(n: number): void {
  for (let i = 0; i < n; i++) {
    drive(i, c);
    step(states[i & 3]!, c, cfgs[i & 3]!, DT);
  }
}

function nsPer(f: (n: number) => void, n: number): number {
  const t0 = process.hrtime.bigint();
  f(n);
  return Number(process.hrtime.bigint() - t0) / n;
}

async function main(): Promise<void> {
  carSteps(200_000);
  bareSteps(200_000);
  let car = Infinity;
  let bare = Infinity;
  for (let r = 0; r < 5; r++) {
    car = Math.min(car, nsPer(carSteps, 200_000));
    bare = Math.min(bare, nsPer(bareSteps, 200_000));
  }
  let gcs = 0;
  const obs = new PerformanceObserver((list) => (gcs += list.getEntries().length));
  obs.observe({ entryTypes: ['gc'] });
  await new Promise((r) => setTimeout(r, 50));
  const heap0 = process.memoryUsage().heapUsed;
  carSteps(N);
  const heap1 = process.memoryUsage().heapUsed;
  await new Promise((r) => setTimeout(r, 50));
  obs.disconnect();
  console.log(`engine: four cars stepped in turn (Car.step, events, sample), mixed drive`);
  console.log(`  Car.step + events + sample   ${car.toFixed(0)} ns per car step`);
  console.log(
    `  bare physics step            ${bare.toFixed(0)} ns per car step (same cars' presets)`,
  );
  console.log(
    `  heap growth                  ${((heap1 - heap0) / N).toFixed(2)} B per car step over ${N} steps, ${gcs} GCs`,
  );
  console.log(`  (events seen: ${events})`);
}

await main();
