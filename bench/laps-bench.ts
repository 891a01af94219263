/**
 * Laps benchmark (`npx tsx bench/laps-bench.ts`, `-- --no-match` without the delta): what
 * timing laps costs per physics step. A car on the circuit's centre line at 25 m/s (its path
 * precomputed) feeds the lap timer and the lap's pose trace at 1 kHz as the page's lap
 * session does (src/ui/laps/lap-session.ts), and every 16th step (a frame) places the ghost and
 * matches the delta (the page matches it four times a second). Reports the time per step
 * (best of five rounds) and the garbage collections and heap growth in the quietest round,
 * all inside one lap (a finished lap adds a row to the table, and a trace may grow; the
 * rounds start with a trace large enough). */
import { PerformanceObserver } from 'node:perf_hooks';
import { CIRCUIT_LENGTH_M, centrePoint, centrePointAt } from '../src/sim/circuit';
import { ghostFromTrace } from '../src/sim/ghost-file';
import { GhostMatcher, ghostPoseAt } from '../src/sim/ghost-player';
import { LapTimer } from '../src/sim/laps';
import { PoseTrace, type TimedPose, timedPose } from '../src/sim/pose-trace';

const DT = 0.001;
/** Match the delta in the rounds (`--no-match`: the step's work alone). */
const MATCH = !process.argv.includes('--no-match');
const V = 25;
const lapS = CIRCUIT_LENGTH_M / V;
const p = centrePoint();

/** Writes the car at arc length sM at time tS into `out` (on the centre line, at V). */
function place(sM: number, tS: number, out: TimedPose): void {
  centrePointAt(sM, p);
  out.tS = tS;
  out.xM = p.xM;
  out.yM = p.yM;
  out.headingRad = Math.atan2(p.ty, p.tx);
  out.speedMps = V;
}

/** A ghost of one lap at V, traced the way the session traces. */
function makeGhost() {
  const trace = new PoseTrace();
  const a = timedPose();
  const b = timedPose();
  trace.begin(0);
  place(0, 0, a);
  for (let k = 1; k * DT <= lapS + DT; k++) {
    place(V * k * DT, k * DT, b);
    trace.add(a, b, lapS);
    Object.assign(a, b);
  }
  return ghostFromTrace(trace, 'corvette', lapS, [lapS / 3, lapS / 3, lapS / 3]);
}

const ghost = makeGhost();
const pose = { xM: 0, yM: 0, headingRad: 0 };
const a = timedPose();
const b = timedPose();

const steps = Math.floor((lapS - 1) / DT);
/** The car at every step of a round, precomputed (so that the round itself calls nothing with a fresh number). */
const path = new Float64Array(3 * (steps + 1));
for (let k = 0; k <= steps; k++) {
  place(-2 + V * k * DT, k * DT, b);
  path[3 * k] = b.xM;
  path[3 * k + 1] = b.yM;
  path[3 * k + 2] = b.headingRad;
}

/** Reads step k of the path into `out`. */
function at(k: number, out: TimedPose): void {
  out.tS = k * DT;
  out.xM = path[3 * k]!;
  out.yM = path[3 * k + 1]!;
  out.headingRad = path[3 * k + 2]!;
  out.speedMps = V;
}

/**
 * `steps` steps from 2 m before the line (the first lap, not finished), as the session's
 * step listener takes them; returns a checksum.
 */
function round(timer: LapTimer, trace: PoseTrace, m: GhostMatcher): number {
  at(0, a);
  timer.drop(a);
  trace.clear();
  m.restart();
  let sum = 0;
  for (let k = 1; k <= steps; k++) {
    at(k, b);
    const ev = timer.update(b);
    if (ev !== 0) {
      trace.add(a, b, timer.lastEventS);
      trace.begin(timer.lastEventS);
    }
    trace.add(a, b);
    a.tS = b.tS;
    a.xM = b.xM;
    a.yM = b.yM;
    a.headingRad = b.headingRad;
    a.speedMps = b.speedMps;
    // A frame: the ghost's pose (the delta is matched at 4 Hz on the page; here every frame).
    if (k % 16 === 0 && timer.running) {
      if (ghostPoseAt(ghost, b.tS - timer.lapStartS, pose)) sum += pose.xM;
      if (MATCH) sum += m.timeAt(ghost, b.xM, b.yM);
    }
  }
  return sum + trace.length;
}

const timer = new LapTimer();
const trace = new PoseTrace(Math.ceil(lapS / 0.01) + 16);
const m = new GhostMatcher();
let gcs = 0;
const obs = new PerformanceObserver((list) => {
  gcs += list.getEntries().length;
});
obs.observe({ entryTypes: ['gc'] });
round(timer, trace, m); // warm-up
let bestNs = Infinity;
let quietGcs = Infinity;
let heapGrowth = Infinity;
for (let r = 0; r < 5; r++) {
  const g0 = gcs;
  const h0 = process.memoryUsage().heapUsed;
  const t0 = performance.now();
  round(timer, trace, m);
  const ms = performance.now() - t0;
  const h1 = process.memoryUsage().heapUsed;
  // Let the observer report this round's collections.
  await new Promise((res) => setTimeout(res, 10));
  bestNs = Math.min(bestNs, (ms * 1e6) / steps);
  if (gcs - g0 < quietGcs || (gcs - g0 === quietGcs && h1 - h0 < heapGrowth)) {
    quietGcs = gcs - g0;
    heapGrowth = h1 - h0;
  }
}
obs.disconnect();
console.log(`laps: ${steps} steps in one lap at ${V} m/s, 1 kHz, ghost matched every 16 steps`);
console.log(`  time per step (best of 5): ${bestNs.toFixed(0)} ns`);
console.log(
  `  GCs in the quietest round: ${quietGcs}; heap growth ${(heapGrowth / 1024).toFixed(1)} KiB`,
);
