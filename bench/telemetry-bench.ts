/**
 * Benchmarks of the telemetry path outside the browser (`npx tsx bench/telemetry-bench.ts`):
 *
 *  - `recorder.record` per physics step: every step sampled (k = 1) and the page's default
 *    (k = 10 at 1 kHz, 100 Hz), against the cost of the physics step itself;
 *  - garbage collections and heap growth over the record loop (expected: none);
 *  - the ordered read-out of the charts' window (every time-chart column, 10 s at 100 Hz)
 *    into the preallocated uPlot arrays, per redraw, with its GCs in steady state: exact
 *    (every sample, as paused charts read it) and decimated to 270 points (as live charts
 *    360 px wide read it, 0.75 points per pixel);
 *  - the CSV export of a full 60 s history.
 *
 * The browser redraw (uPlot drawing) is not measured here: `TelemetryCharts.redrawStats()`
 * keeps the durations in the page. `--quick` runs shorter loops. Figures are printed as a
 * table and as one JSON line at the end.
 */
import { PerformanceObserver } from 'node:perf_hooks';
import { compileConfig } from '../packages/car-physics-engine/src/physics/config';
import { presetParams } from '../packages/car-physics-engine/src/physics/presets';
import type { CarState, Controls } from '../packages/car-physics-engine/src/physics/state';
import { createState } from '../packages/car-physics-engine/src/physics/create-state';
import { step } from '../packages/car-physics-engine/src/physics/step';
import { TIME_CHART_IDS, TIME_SERIES } from '../src/telemetry/chart-series';
import { TelemetryRecorder } from '../src/telemetry/recorder';
import { WindowReader } from '../src/telemetry/window-reader';

const quick = process.argv.includes('--quick');
const DT = 0.001;

/** A car warmed up on a launch and a turn, so that the sampled values are realistic. */
function drivenState(): CarState {
  const cfg = compileConfig(presetParams('corvette'));
  const s = createState(cfg);
  const c: Controls = { throttle: 1, brake: 0, steer: 0.2, handbrake: 0 };
  for (let i = 0; i < 5000; i++) step(s, c, cfg, DT);
  return s;
}

function nsPerPhysicsStep(n: number): number {
  const cfg = compileConfig(presetParams('corvette'));
  const s = createState(cfg);
  const c: Controls = { throttle: 1, brake: 0, steer: 0.2, handbrake: 0 };
  for (let i = 0; i < 50_000; i++) step(s, c, cfg, DT);
  const t0 = process.hrtime.bigint();
  for (let i = 0; i < n; i++) step(s, c, cfg, DT);
  return Number(process.hrtime.bigint() - t0) / n;
}

/** ns per `record` call, fed a step time that advances by dt each call. */
function nsPerRecord(every: number, n: number): number {
  const s = drivenState();
  const rec = new TelemetryRecorder({ dtS: DT, every, historyS: 60 });
  // Warm up (and fill the ring, so that the measured loop overwrites, as in steady state).
  for (let i = 0; i < 200_000; i++) {
    s.timeS += DT;
    rec.record(s);
  }
  const t0 = process.hrtime.bigint();
  for (let i = 0; i < n; i++) {
    s.timeS += DT;
    rec.record(s);
  }
  return Number(process.hrtime.bigint() - t0) / n;
}

/** Counts GCs and heap growth while `fn` runs (after letting earlier garbage settle). */
async function gcDuring(fn: () => void): Promise<{ gcs: number; heapGrowthBytes: number }> {
  let gcs = 0;
  const obs = new PerformanceObserver((list) => {
    gcs += list.getEntries().length;
  });
  // Let the earlier phases' garbage (tens of MB of dropped recorders) be collected first.
  await new Promise((r) => setTimeout(r, 300));
  obs.observe({ entryTypes: ['gc'] });
  const heap0 = process.memoryUsage().heapUsed;
  fn();
  const heap1 = process.memoryUsage().heapUsed;
  await new Promise((r) => setTimeout(r, 50));
  obs.disconnect();
  return { gcs, heapGrowthBytes: heap1 - heap0 };
}

interface ReadOut {
  points: number;
  samples: number;
  columns: number;
  p50Us: number;
  p95Us: number;
  meanUs: number;
  gcs: number;
  heapGrowthBytes: number;
}

/**
 * The charts' per-redraw read-out: a recorder at 100 Hz with more than the window recorded,
 * then, per "redraw", 1/20 s of new steps and one `read()` of every time-chart column.
 */
async function readOut(redraws: number, maxPoints: number): Promise<ReadOut> {
  const s = drivenState();
  const rec = new TelemetryRecorder({ dtS: DT, every: 10, historyS: 60, windowS: 10 });
  const reader = new WindowReader(
    rec,
    TIME_CHART_IDS.map((id) => TIME_SERIES[id]),
  );
  // The time lives in the state (a double field, updated in place): a double in a closure's
  // variable would be boxed anew on every write and show up as garbage of the benchmark's own.
  const advance = (steps: number): void => {
    for (let i = 0; i < steps; i++) {
      s.timeS += DT;
      rec.record(s);
    }
  };
  advance(15_000); // 15 s: the 10 s window is full
  for (let i = 0; i < 500; i++) {
    advance(50);
    reader.read(maxPoints);
    for (let g = 0; g < reader.groupCount; g++) reader.data(g);
  }
  // Timed loop: each read on its own (hrtime.bigint allocates, so GCs are counted apart).
  const times = new Float64Array(redraws);
  for (let i = 0; i < redraws; i++) {
    advance(50);
    const t0 = process.hrtime.bigint();
    reader.read(maxPoints);
    for (let g = 0; g < reader.groupCount; g++) reader.data(g);
    times[i] = Number(process.hrtime.bigint() - t0) / 1000;
  }
  // Untimed loop: steps recorded and windows read, nothing else, while counting GCs.
  const alloc = await gcDuring(() => {
    for (let i = 0; i < redraws; i++) {
      advance(50);
      reader.read(maxPoints);
      for (let g = 0; g < reader.groupCount; g++) reader.data(g);
    }
  });
  times.sort();
  let sum = 0;
  for (const v of times) sum += v;
  const columns = TIME_CHART_IDS.reduce((n, id) => n + TIME_SERIES[id].length, 1);
  return {
    points: reader.count,
    samples: reader.samples,
    columns,
    p50Us: times[Math.floor(0.5 * (redraws - 1))]!,
    p95Us: times[Math.ceil(0.95 * redraws) - 1]!,
    meanUs: sum / redraws,
    gcs: alloc.gcs,
    heapGrowthBytes: alloc.heapGrowthBytes,
  };
}

/** CSV export of a full 60 s history at 100 Hz. */
function exportCsv(): { ms: number; rows: number; mb: number } {
  const s = drivenState();
  const rec = new TelemetryRecorder({ dtS: DT, every: 10, historyS: 60 });
  for (let i = 0; i < 70_000; i++) {
    s.timeS += DT;
    rec.record(s);
  }
  rec.exportCsv(); // warm-up
  const t0 = process.hrtime.bigint();
  const text = rec.exportCsv();
  const ms = Number(process.hrtime.bigint() - t0) / 1e6;
  return { ms, rows: rec.length, mb: text.length / 1e6 };
}

async function main(): Promise<void> {
  const n = quick ? 1_000_000 : 5_000_000;
  const physicsNs = nsPerPhysicsStep(quick ? 300_000 : 1_000_000);
  const rec1 = nsPerRecord(1, n);
  const rec10 = nsPerRecord(10, n);
  // GCs of the record loop alone, on a recorder made beforehand (its columns are one-off).
  const s = drivenState();
  const rec = new TelemetryRecorder({ dtS: DT, every: 1, historyS: 60 });
  const page = new TelemetryRecorder({ dtS: DT }); // the page's default: 100 Hz, 60 s
  const mb = (r: TelemetryRecorder): string =>
    ((r.ring.capacity * r.ring.width * 8) / 1e6).toFixed(1);
  const loopAlloc = await gcDuring(() => {
    for (let i = 0; i < n; i++) {
      s.timeS += DT;
      rec.record(s);
    }
  });
  const ro = await readOut(quick ? 2000 : 10_000, Infinity);
  const live = await readOut(quick ? 2000 : 10_000, 270);
  const csv = exportCsv();
  const rows: [string, string, string][] = [
    ['physics step (context)', `${physicsNs.toFixed(0)} ns`, ''],
    [
      'record, every step sampled (k = 1)',
      `${rec1.toFixed(1)} ns/step`,
      `${((100 * rec1) / physicsNs).toFixed(0)} % of a step`,
    ],
    [
      'record, k = 10 (100 Hz at 1 kHz)',
      `${rec10.toFixed(1)} ns/step`,
      `${((100 * rec10) / physicsNs).toFixed(0)} % of a step`,
    ],
    [
      'record loop: GCs, heap growth',
      `${loopAlloc.gcs}, ${(loopAlloc.heapGrowthBytes / 1024).toFixed(1)} KiB`,
      '0 (no allocation)',
    ],
    ['ring memory (60 s history)', `${mb(page)} MB at 100 Hz`, `${mb(rec)} MB at 1 kHz (k = 1)`],
    [
      `read-out: ${ro.samples} samples × ${ro.columns} columns, exact`,
      `p50 ${ro.p50Us.toFixed(1)} µs, p95 ${ro.p95Us.toFixed(1)} µs`,
      'per redraw',
    ],
    [
      'read-out loop: GCs, heap growth',
      `${ro.gcs}, ${(ro.heapGrowthBytes / 1024).toFixed(1)} KiB`,
      '0 (no allocation)',
    ],
    [
      `live read-out: ${live.samples} samples → ${live.points} points`,
      `p50 ${live.p50Us.toFixed(1)} µs, p95 ${live.p95Us.toFixed(1)} µs`,
      'per redraw (decimated)',
    ],
    [
      'live read-out loop: GCs, heap growth',
      `${live.gcs}, ${(live.heapGrowthBytes / 1024).toFixed(1)} KiB`,
      '0 (no allocation)',
    ],
    [
      'CSV export, 60 s at 100 Hz',
      `${csv.ms.toFixed(0)} ms (${csv.rows} rows, ${csv.mb.toFixed(1)} MB)`,
      'on click',
    ],
  ];
  const w0 = Math.max(...rows.map((r) => r[0].length));
  const w1 = Math.max(...rows.map((r) => r[1].length));
  console.log(`node ${process.version}, ${quick ? 'quick' : 'full'} run`);
  for (const [a, b, c] of rows) console.log(`${a.padEnd(w0)}  ${b.padEnd(w1)}  ${c}`);
  console.log(
    JSON.stringify({
      physicsStepNs: +physicsNs.toFixed(1),
      recordNsEveryStep: +rec1.toFixed(2),
      recordNsEvery10: +rec10.toFixed(2),
      recordLoopGcs: loopAlloc.gcs,
      recordLoopHeapGrowthBytes: loopAlloc.heapGrowthBytes,
      readOutSamples: ro.samples,
      readOutColumns: ro.columns,
      readOutP50Us: +ro.p50Us.toFixed(2),
      readOutP95Us: +ro.p95Us.toFixed(2),
      readOutMeanUs: +ro.meanUs.toFixed(2),
      readOutGcs: ro.gcs,
      liveReadOutPoints: live.points,
      liveReadOutP50Us: +live.p50Us.toFixed(2),
      liveReadOutP95Us: +live.p95Us.toFixed(2),
      liveReadOutGcs: live.gcs,
      readOutHeapGrowthBytes: ro.heapGrowthBytes,
      csvExportMs: +csv.ms.toFixed(1),
      csvRows: csv.rows,
    }),
  );
}

await main();
