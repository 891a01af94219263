/**
 * Benchmarks of the physics and the headless simulator (`npm run bench`).
 *
 *  - step throughput of one car on a mixed drive and on a worst case (a long power drift), on
 *    the lecture tyre and on the Magic Formula tyre (its rate as a share of the lecture's), and
 *    with every driver's aid on and a limited-slip differential (as a share of the plain step's
 *    rate in the same run);
 *  - allocation in the step: garbage collections and heap growth over a million steps, on
 *    each tyre and with the aids (bytes per step);
 *  - the CLI's work for 60 s at 1 kHz: simulation alone, and with CSV text for every step;
 *  - the test-track lab's `--test all` on the default car.
 *
 *  - what each feature beyond the lecture costs the step while it is off (bench/feature-cost.ts);
 *  - after the shadow cars' and the replay's figures, what the page's driving and replaying
 *    allocate per step: the App on a headless page, and its step chain alone
 *    (bench/page-loop-bench.ts);
 *  - with `--against REV`: the default car's step here against commit REV's, built in a git
 *    worktree and run in alternating rounds in this process (bench/against.ts).
 *
 * The targets are ratios measured in one run on one machine, never absolute rates from another
 * machine. `npm run bench -- --quick` runs shorter loops (for CI). Figures are printed as a
 * table and as one JSON line at the end.
 */
import { PerformanceObserver } from 'node:perf_hooks';
import { type CarConfig, compileConfig } from '../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../packages/car-physics-engine/src/physics/presets';
import type { ModelParams } from '../packages/car-physics-engine/src/physics/schema';
import type { Controls } from '../packages/car-physics-engine/src/physics/state';
import { createState } from '../packages/car-physics-engine/src/physics/create-state';
import { step } from '../packages/car-physics-engine/src/physics/step';
import { runAll } from '../src/lab/lab';
import { DEFAULT_PRESET } from '../packages/car-physics-engine/src/physics/presets';
import { TelemetryWriter } from '../src/sim/format';
import { runScenario } from '../packages/car-physics-engine/src/sim/runner';
import { parseScenario } from '../packages/car-physics-engine/src/sim/scenario';
import { shadowBench } from './shadow-bench';
import { replayBench } from './replay-bench';
import { pageLoopBench } from './page-loop-bench';
import { againstCommit } from './against';
import { detMathCost, featureCosts } from './feature-cost';
import { controlTable, mixedDrive } from './physics-tree';
import { execFileSync } from 'node:child_process';

const quick = process.argv.includes('--quick');
const againstAt = process.argv.indexOf('--against');
const againstRev = againstAt >= 0 ? process.argv[againstAt + 1] : undefined;
if (againstAt >= 0 && (againstRev === undefined || againstRev.startsWith('--'))) {
  console.error('bench: --against needs a commit, e.g. --against d6b45e4');
  process.exit(2);
}
const DT = 0.001;

/** Full throttle with the steering swapped every 4 s: rear tyres sliding most of the time. */
function drift(i: number, c: Controls): void {
  c.throttle = 1;
  c.brake = 0;
  c.steer = (i & 4095) < 2048 ? 0.2 : -0.2;
  c.handbrake = 0;
}

type Tyre = ModelParams['tyre'];
/** A tyre model, `relaxed` (the MF tyre with a 0.3 m relaxation length) or `aids` (below). */
type Car = Tyre | 'relaxed' | 'aids';

/**
 * The default car on a tyre model (`relaxed`: the MF tyre with a 0.3 m relaxation length;
 * `aids`: the lecture tyre with ABS, traction and stability control on and a limited-slip
 * differential).
 */
function carOn(tyre: Car): CarConfig {
  const p = presetParams('corvette');
  if (tyre === 'aids') {
    p.aids.abs = true;
    p.aids.tcs = true;
    p.aids.esc = true;
    p.drivetrain.differential = 'limitedSlip';
    return compileConfig(p);
  }
  p.model.tyre = tyre === 'relaxed' ? 'magicFormula' : tyre;
  if (tyre === 'relaxed') p.tyres.relaxationLengthM = 0.3;
  return compileConfig(p);
}

/** The share of the steps of one mixed-drive cycle (20 s) in which an aid acts, 0…1. */
function aidsActingShare(): number {
  const cfg = carOn('aids');
  const s = createState(cfg);
  const c: Controls = { throttle: 0, brake: 0, steer: 0, handbrake: 0 };
  const n = Math.round(20 / DT);
  let acting = 0;
  for (let i = 0; i < n; i++) {
    mixedDrive(i, c);
    step(s, c, cfg, DT);
    if (s.absActive > 0 || s.tcsActive > 0 || s.escActive > 0) acting++;
  }
  return acting / n;
}

function stepsPerSecond(script: (i: number, c: Controls) => void, n: number, tyre: Car): number {
  const cfg = carOn(tyre);
  const s = createState(cfg);
  const period = 20_000;
  const controls = controlTable(script, period);
  for (let i = 0; i < 200_000; i++) step(s, controls[i % period]!, cfg, DT);
  // The best of five rounds: other work on a shared machine only ever slows a round down.
  let best = 0;
  for (let round = 0; round < 5; round++) {
    const t0 = process.hrtime.bigint();
    for (let i = 0; i < n; i++) step(s, controls[i % period]!, cfg, DT);
    const ns = Number(process.hrtime.bigint() - t0);
    best = Math.max(best, n / (ns / 1e9));
  }
  if (!Number.isFinite(s.xM)) throw new Error('non-finite state in the benchmark');
  return best;
}

/**
 * The step rates of two cars on one script, measured in alternating rounds (best of seven
 * each), so that a busy machine slows both alike: for a ratio of the two in the same run.
 */
function pairedStepsPerSecond(
  script: (i: number, c: Controls) => void,
  n: number,
  a: Car,
  b: Car,
): [number, number] {
  const period = 20_000;
  const controls = controlTable(script, period);
  const runs = [a, b].map((tyre) => {
    const cfg = carOn(tyre);
    const s = createState(cfg);
    for (let i = 0; i < 200_000; i++) step(s, controls[i % period]!, cfg, DT);
    return { cfg, s, best: 0 };
  });
  for (let round = 0; round < 7; round++) {
    for (const r of runs) {
      const t0 = process.hrtime.bigint();
      for (let i = 0; i < n; i++) step(r.s, controls[i % period]!, r.cfg, DT);
      const ns = Number(process.hrtime.bigint() - t0);
      r.best = Math.max(r.best, n / (ns / 1e9));
    }
  }
  for (const r of runs) if (!Number.isFinite(r.s.xM)) throw new Error('non-finite state');
  return [runs[0]!.best, runs[1]!.best];
}

/**
 * Garbage collections and heap growth over `n` steps of the optimised step. Measured in five
 * rounds, keeping the quietest: until the JIT has compiled the step (later on a busy
 * machine), interpreted code boxes its numbers on the heap, which says nothing about it.
 */
async function allocation(n: number, tyre: Car): Promise<{ gcs: number; heapGrowthBytes: number }> {
  const cfg = carOn(tyre);
  const s = createState(cfg);
  const c: Controls = { throttle: 0, brake: 0, steer: 0, handbrake: 0 };
  let gcs = 0;
  const obs = new PerformanceObserver((list) => {
    gcs += list.getEntries().length;
  });
  obs.observe({ entryTypes: ['gc'] });
  let best = { gcs: Infinity, heapGrowthBytes: Infinity };
  for (let round = 0; round < 5; round++) {
    // Let earlier garbage settle before counting.
    await new Promise((r) => setTimeout(r, 50));
    const gcs0 = gcs;
    const heap0 = process.memoryUsage().heapUsed;
    for (let i = 0; i < n; i++) {
      mixedDrive(i, c);
      step(s, c, cfg, DT);
    }
    const heap1 = process.memoryUsage().heapUsed;
    await new Promise((r) => setTimeout(r, 50));
    const r = { gcs: gcs - gcs0, heapGrowthBytes: heap1 - heap0 };
    if (r.gcs < best.gcs || (r.gcs === best.gcs && r.heapGrowthBytes < best.heapGrowthBytes)) {
      best = r;
    }
  }
  obs.disconnect();
  return best;
}

/** Wall time of the lab's `--test all` on the default car at 1 ms (what the CLI runs), s. */
function labWork(): number {
  const t0 = performance.now();
  const reports = runAll({
    presetId: DEFAULT_PRESET,
    params: presetParams(DEFAULT_PRESET),
    dtS: DT,
  });
  const t = (performance.now() - t0) / 1000;
  if (reports.some((r) => 'skipped' in r && r.skipped)) throw new Error('lab: a test was skipped');
  return t;
}

function cliWork(): { simulateS: number; withCsvS: number; rows: number; csvMB: number } {
  const controls = [];
  for (let t = 0; t < 60; t += 5) {
    controls.push({ t, throttle: t % 20 < 10 ? 1 : 0.3, brake: t % 20 === 15 ? 0.6 : 0 });
    controls.push({ t: t + 2.5, steer: t % 10 === 0 ? 0.2 : -0.15 });
  }
  const scenario = parseScenario({ duration: 60, dt: 0.001, controls });
  // Warm up, then time.
  runScenario(scenario, 1, () => {});
  const t0 = process.hrtime.bigint();
  let rows = 0;
  runScenario(scenario, 1, () => rows++);
  const simulateS = Number(process.hrtime.bigint() - t0) / 1e9;
  let chars = 0;
  const t1 = process.hrtime.bigint();
  const w = new TelemetryWriter('csv', (chunk) => (chars += chunk.length));
  runScenario(scenario, 1, (sample) => w.write(sample));
  w.end();
  const withCsvS = Number(process.hrtime.bigint() - t1) / 1e9;
  return { simulateS, withCsvS, rows, csvMB: chars / 1e6 };
}

/** The commit `rev` names, or exit 2 with a message that says why not. */
function resolveCommit(rev: string): string {
  try {
    return execFileSync('git', ['rev-parse', '--verify', '--quiet', `${rev}^{commit}`], {
      encoding: 'utf8',
    }).trim();
  } catch {
    console.error(`bench: --against ${rev}: no such commit in this repository`);
    process.exit(2);
  }
}

async function main(): Promise<void> {
  const n = quick ? 300_000 : 1_000_000;
  // This tree against another commit's physics, first, on a machine as quiet as it gets.
  const against =
    againstRev === undefined
      ? []
      : (resolveCommit(againstRev),
        await againstCommit(
          againstRev,
          [
            { name: 'mixed drive', script: mixedDrive },
            { name: 'power drift', script: drift },
          ],
          DT,
          quick ? 150_000 : 300_000,
          quick ? 7 : 11,
        ));
  const features = await featureCosts(mixedDrive, DT, quick ? 100_000 : 300_000, quick ? 5 : 9);
  const detMath = await detMathCost(mixedDrive, DT, quick ? 100_000 : 300_000, quick ? 5 : 9);
  const mixed = stepsPerSecond(mixedDrive, n, 'lecture');
  const worst = stepsPerSecond(drift, n, 'lecture');
  const mfMixed = stepsPerSecond(mixedDrive, n, 'magicFormula');
  const mfWorst = stepsPerSecond(drift, n, 'magicFormula');
  const relaxedMixed = stepsPerSecond(mixedDrive, n, 'relaxed');
  // Plain and aided in alternating rounds: the ratio is the figure (the issue's ≥ 0.7).
  const [plainPaired, aidsMixed] = pairedStepsPerSecond(mixedDrive, n / 2, 'lecture', 'aids');
  const aidsShare = aidsActingShare();
  const alloc = await allocation(quick ? 500_000 : 1_000_000, 'lecture');
  const mfAlloc = await allocation(quick ? 500_000 : 1_000_000, 'magicFormula');
  const relaxedAlloc = await allocation(quick ? 500_000 : 1_000_000, 'relaxed');
  const aidsSteps = quick ? 500_000 : 1_000_000;
  const aidsAlloc = await allocation(aidsSteps, 'aids');
  // Heap growth over a round without a collection is what the round allocated; with one, the
  // growth says nothing (the collector took some back) and the step is reported as allocating.
  const aidsBytesPerStep =
    aidsAlloc.gcs === 0 ? Math.max(0, aidsAlloc.heapGrowthBytes) / aidsSteps : NaN;
  const cli = cliWork();
  const lab = labWork();
  const rows: [string, string, string][] = [
    [
      'physics step, mixed drive (best of 5)',
      `${(mixed / 1e6).toFixed(2)} M steps/s`,
      '(the figure to compare is the ratio against d6b45e4: --against)',
    ],
    ['physics step, power drift', `${(worst / 1e6).toFixed(2)} M steps/s`, '(worst case)'],
    ['ns per step, mixed drive', `${(1e9 / mixed).toFixed(0)} ns`, ''],
    [
      'Magic Formula tyre, mixed drive',
      `${(mfMixed / 1e6).toFixed(2)} M steps/s (${(mfMixed / mixed).toFixed(2)} × lecture)`,
      '≥ 0.85 × lecture',
    ],
    [
      'Magic Formula tyre, power drift',
      `${(mfWorst / 1e6).toFixed(2)} M steps/s (${(mfWorst / worst).toFixed(2)} × lecture)`,
      '≥ 0.85 × lecture',
    ],
    [
      'MF tyre, relaxation 0.3 m, mixed drive',
      `${(relaxedMixed / 1e6).toFixed(2)} M steps/s (${(relaxedMixed / mixed).toFixed(2)} × lecture)`,
      '',
    ],
    [
      'all aids + LSD, mixed drive',
      `${(aidsMixed / 1e6).toFixed(2)} M steps/s (${(aidsMixed / plainPaired).toFixed(2)} × plain, in alternating rounds; an aid acts in ${(aidsShare * 100).toFixed(0)} % of the steps)`,
      '≥ 0.8 × plain',
    ],
    ['GCs in 1 round of steps (quietest of 5)', String(alloc.gcs), '0 (no allocation)'],
    ['heap growth during the loop', `${(alloc.heapGrowthBytes / 1024).toFixed(1)} KiB`, '≈ 0'],
    ['GCs, Magic Formula tyre', String(mfAlloc.gcs), '0 (no allocation)'],
    [
      'heap growth, Magic Formula tyre',
      `${(mfAlloc.heapGrowthBytes / 1024).toFixed(1)} KiB`,
      '≈ 0',
    ],
    [
      'GCs / heap growth, MF with relaxation',
      `${relaxedAlloc.gcs} / ${(relaxedAlloc.heapGrowthBytes / 1024).toFixed(1)} KiB`,
      '0 / ≈ 0',
    ],
    [
      'GCs / allocation, all aids + LSD',
      aidsAlloc.gcs === 0
        ? `0 / ${aidsBytesPerStep.toFixed(3)} B per step`
        : `${aidsAlloc.gcs} / allocates`,
      '0 / 0 B per step',
    ],
    ['CLI: 60 s at 1 kHz, simulate', `${(cli.simulateS * 1000).toFixed(1)} ms`, '< 100 ms'],
    [
      'CLI: 60 s at 1 kHz, with CSV text',
      `${(cli.withCsvS * 1000).toFixed(0)} ms (${cli.rows} rows, ${cli.csvMB.toFixed(1)} MB)`,
      '',
    ],
    ['lab: --test all, default car', `${lab.toFixed(2)} s`, '< 3 s'],
    ...features.map((f): [string, string, string] => [
      `switched off: ${f.feature}`,
      `${f.ratio.toFixed(3)} × the step without its code (${f.nsFull.toFixed(0)} / ${f.nsStripped.toFixed(0)} ns)`,
      '≤ 1.02 ×',
    ]),
    ...detMath.map((d): [string, string, string] => [
      `det-math (deterministic trig), ${d.car}`,
      `${d.ratio.toFixed(3)} × the step on the engine's Math (${d.nsDet.toFixed(0)} / ${d.nsMath.toFixed(0)} ns)`,
      '(a few per cent)',
    ]),
    ...against.map((a): [string, string, string] => [
      `default car vs ${againstRev}, ${a.drive}`,
      `${a.ratio.toFixed(3)} × (${a.nsHere.toFixed(0)} ns here, ${a.nsThere.toFixed(0)} ns there; alternating rounds)`,
      '≤ 1.0 × d6b45e4 (aim 0.8 ×)',
    ]),
  ];
  const w0 = Math.max(...rows.map((r) => r[0].length));
  const w1 = Math.max(...rows.map((r) => r[1].length));
  console.log(`node ${process.version}, ${quick ? 'quick' : 'full'} run`);
  for (const [a, b, c] of rows) console.log(`${a.padEnd(w0)}  ${b.padEnd(w1)}  ${c}`);
  console.log(
    JSON.stringify({
      stepsPerSecondMixed: Math.round(mixed),
      stepsPerSecondDrift: Math.round(worst),
      stepsPerSecondMixedMagicFormula: Math.round(mfMixed),
      stepsPerSecondDriftMagicFormula: Math.round(mfWorst),
      magicFormulaShareMixed: +(mfMixed / mixed).toFixed(3),
      magicFormulaShareDrift: +(mfWorst / worst).toFixed(3),
      stepsPerSecondMixedRelaxed: Math.round(relaxedMixed),
      gcsInStepLoopRelaxed: relaxedAlloc.gcs,
      stepsPerSecondMixedAids: Math.round(aidsMixed),
      aidsShareOfPlain: +(aidsMixed / plainPaired).toFixed(3),
      aidsActingShare: +aidsShare.toFixed(3),
      gcsInStepLoopAids: aidsAlloc.gcs,
      heapGrowthBytesPerStepAids: aidsAlloc.gcs === 0 ? +aidsBytesPerStep.toFixed(4) : null,
      gcsInStepLoop: alloc.gcs,
      heapGrowthBytes: alloc.heapGrowthBytes,
      gcsInStepLoopMagicFormula: mfAlloc.gcs,
      heapGrowthBytesMagicFormula: mfAlloc.heapGrowthBytes,
      cliSimulate60sMs: +(cli.simulateS * 1000).toFixed(2),
      cliWithCsv60sMs: +(cli.withCsvS * 1000).toFixed(1),
      labAllDefaultCarS: +lab.toFixed(3),
      switchedOffCost: Object.fromEntries(features.map((f) => [f.feature, +f.ratio.toFixed(4)])),
      detMathCost: Object.fromEntries(detMath.map((d) => [d.car, +d.ratio.toFixed(4)])),
      ...(againstRev === undefined
        ? {}
        : {
            against: againstRev,
            againstRatio: Object.fromEntries(against.map((a) => [a.drive, +a.ratio.toFixed(4)])),
          }),
    }),
  );
}

await main();
// The shadow cars' cost per step (bench/shadow-bench.ts).
await printShadowBench();
// The recording's memory and the replay's seeks (bench/replay-bench.ts).
printRows(replayBench(quick));
// What the page's driving and replaying allocate per step (bench/page-loop-bench.ts).
printRows(await pageLoopBench(quick));

function printRows({ rows, json }: { rows: [string, string, string][]; json: object }): void {
  const w0 = Math.max(...rows.map((r) => r[0].length));
  const w1 = Math.max(...rows.map((r) => r[1].length));
  for (const [a, b, c] of rows) console.log(`${a.padEnd(w0)}  ${b.padEnd(w1)}  ${c}`);
  console.log(JSON.stringify(json));
}

async function printShadowBench(): Promise<void> {
  const { rows, json } = await shadowBench(quick);
  const w0 = Math.max(...rows.map((r) => r[0].length));
  const w1 = Math.max(...rows.map((r) => r[1].length));
  for (const [a, b, c] of rows) console.log(`${a.padEnd(w0)}  ${b.padEnd(w1)}  ${c}`);
  console.log(JSON.stringify(json));
}
