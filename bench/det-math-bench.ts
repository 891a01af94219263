/**
 * ns per call of the deterministic transcendental functions (packages/car-physics-engine/src/physics/det-math.ts) against
 * Math.* on the step's typical inputs (`npx tsx bench/det-math-bench.ts`): slip angles
 * (|x| < 1 for atan, |y| < x for atan2), steering-sized angles (|x| < π/4, the kernel
 * polynomial alone) and headings up to a few hundred radians for sin and cos (the Cody–Waite
 * reduction). Each loop calls one function directly, as the step does, so that V8 can inline the
 * call. Garbage collections during the timed runs are counted for both sides (expected: none,
 * nothing is allocated per call). CALLS=… in the environment changes the number of calls
 * (default 20 million a side).
 */
import { PerformanceObserver } from 'node:perf_hooks';
import { atan, atan2, cos, sin } from '../packages/car-physics-engine/src/physics/det-math';

const N = 2048; // inputs per pass (a power of two)
const CALLS = Number(process.env.CALLS ?? 20_000_000);
let seed = 0x2545f491;
/** xorshift32 in [0, 1). */
function rand(): number {
  seed ^= seed << 13;
  seed ^= seed >>> 17;
  seed ^= seed << 5;
  return (seed >>> 0) / 4294967296;
}
const fill = (lo: number, hi: number): Float64Array =>
  Float64Array.from({ length: N }, () => lo + (hi - lo) * rand());

const slip = fill(-1, 1);
const vx = fill(0.5, 50);
const vy = vx.map((x) => x * (2 * rand() - 1));
const steer = fill(-Math.PI / 4, Math.PI / 4);
const heading = fill(-300, 300);

let sink = 0;
let gcs = 0;
new PerformanceObserver((list) => (gcs += list.getEntries().length)).observe({
  entryTypes: ['gc'],
});

/** Lets the GC observer report what happened so far. */
const flush = (): Promise<void> => new Promise((r) => setTimeout(r, 10));

/**
 * ns per call of `loop(n)` (which makes n calls), best of 5 after a warm-up, and the GCs during
 * the 5 timed runs (none when nothing is allocated).
 */
async function time(loop: (n: number) => number): Promise<{ ns: number; gcs: number }> {
  // Warm-up in several calls: the first runs on-stack-replaced code (which boxes the loop's
  // sum), the later ones the optimized function.
  for (let k = 0; k < 10; k++) sink += loop(CALLS / 50);
  await flush();
  const before = gcs;
  let best = Infinity;
  for (let k = 0; k < 5; k++) {
    const t0 = process.hrtime.bigint();
    sink += loop(CALLS / 5);
    best = Math.min(best, Number(process.hrtime.bigint() - t0) / (CALLS / 5));
  }
  await flush();
  return { ns: best, gcs: gcs - before };
}

// One loop per function and input set, each with a direct call.
const loops: [string, (n: number) => number, (n: number) => number][] = [
  [
    'atan, |x| < 1',
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += atan(slip[i & (N - 1)]!);
      return s;
    },
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += Math.atan(slip[i & (N - 1)]!);
      return s;
    },
  ],
  [
    'atan2, |y| < x',
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += atan2(vy[i & (N - 1)]!, vx[i & (N - 1)]!);
      return s;
    },
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += Math.atan2(vy[i & (N - 1)]!, vx[i & (N - 1)]!);
      return s;
    },
  ],
  [
    'sin, |x| < pi/4',
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += sin(steer[i & (N - 1)]!);
      return s;
    },
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += Math.sin(steer[i & (N - 1)]!);
      return s;
    },
  ],
  [
    'cos, |x| < pi/4',
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += cos(steer[i & (N - 1)]!);
      return s;
    },
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += Math.cos(steer[i & (N - 1)]!);
      return s;
    },
  ],
  [
    'sin, |x| < 300',
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += sin(heading[i & (N - 1)]!);
      return s;
    },
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += Math.sin(heading[i & (N - 1)]!);
      return s;
    },
  ],
  [
    'cos, |x| < 300',
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += cos(heading[i & (N - 1)]!);
      return s;
    },
    (n) => {
      let s = 0;
      for (let i = 0; i < n; i++) s += Math.cos(heading[i & (N - 1)]!);
      return s;
    },
  ],
];

console.log(`ns per call (best of 5 runs of ${CALLS / 5} calls; GCs during them)`);
console.log('function, inputs     det-math   Math.*   ratio');
const rows: Record<string, { det: number; math: number; detGcs: number; mathGcs: number }> = {};
for (const [name, det, math] of loops) {
  const d = await time(det);
  const m = await time(math);
  rows[name] = { det: d.ns, math: m.ns, detGcs: d.gcs, mathGcs: m.gcs };
  console.log(
    `${name.padEnd(18)} ${d.ns.toFixed(1).padStart(6)} ns ${m.ns.toFixed(1).padStart(6)} ns ` +
      `${(d.ns / m.ns).toFixed(2).padStart(6)}   GCs ${d.gcs} / ${m.gcs}`,
  );
}
console.log(JSON.stringify({ nsPerCall: rows, sink: sink !== 0 }));
