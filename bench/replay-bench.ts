/**
 * The recording and the replay (`npm run bench`, after the physics figures):
 *
 *  - memory of an hour of realistic keyboard driving at 1 kHz: keys held for 0.3–3 s (throttle
 *    most of the time, steering half of it, braking, now and then the handbrake) through the
 *    page's input shaping (src/input/shaping.ts: ramps, rate-limited steering whose range
 *    shrinks with speed, so the steering changes on most steps while a key is held) on the
 *    default car, the controls put on the page's grid as the App does, recorded step by step
 *    in a DriveRecording (src/sim/drive-recording.ts). Reported: the packed records' bytes,
 *    the heap the same changes took as one object per change (the earlier format, measured
 *    after a collection), and the keyframes' heap (one state a second);
 *  - scrubbing a 10-minute drive of the same kind: random seeks through the Replay
 *    (src/sim/replay.ts) with the telemetry recorder and three shadow cars following each
 *    re-simulated step (as on the page, minus drawing), p50 / p95 / max ms; and the first
 *    jump to the end of a loaded 10-minute recording (no keyframes yet: it simulates all of
 *    it once, making them); and what playing allocates: the replay's frames at 4 × over a
 *    million steps or more (from the start to the end of the drive, again and again),
 *    collections and bytes per step counted by V8's GC profiler (`allocationOf`). Each step's
 *    length, the runner's (k + 1)·dt − k·dt, reaches the physics step as a number kept boxed
 *    (StepLengths in src/sim/replay.ts): computed in the step, V8 boxed it anew (16 B).
 */
import v8 from 'node:v8';
import vm from 'node:vm';
import { steerRefSpeedMps, InputShaper, type PedalRequest } from '../src/input/shaping';
import { compileConfig } from '../packages/car-physics-engine/src/physics/config';
import { DEFAULT_PRESET, presetParams } from '../packages/car-physics-engine/src/physics/presets';
import {
  type CarState,
  type Controls,
  neutralControls,
} from '../packages/car-physics-engine/src/physics/state';
import { createState } from '../packages/car-physics-engine/src/physics/create-state';
import { step } from '../packages/car-physics-engine/src/physics/step';
import { quantizeControls } from '../src/sim/control-stream';
import { DriveRecording } from '../src/sim/drive-recording';
import { Keyframes } from '../src/sim/keyframes';
import { Replay } from '../src/sim/replay';
import type { ControlEvent } from '../packages/car-physics-engine/src/sim/scenario';
import { ShadowFleet } from '../src/sim/shadow-fleet';
import { TelemetryRecorder } from '../src/telemetry/recorder';

const DT = 0.001;

v8.setFlagsFromString('--expose-gc');
const gc = vm.runInNewContext('gc') as () => void;

/** A seeded uniform [0, 1) (mulberry32). */
function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A keyboard driver: key states held for 0.3–3 s, shaped as the page shapes keys. */
class KeyDriver {
  private readonly rand: () => number;
  private readonly shaper: InputShaper;
  private readonly req: PedalRequest = {
    throttle: 0,
    brake: 0,
    steer: 0,
    handbrake: 0,
    analogPedals: false,
    analogSteer: false,
  };
  private holdSteps = 0;

  constructor(seed: number, wheelbaseM: number, mu: number, maxSteerRad: number) {
    this.rand = rng(seed);
    this.shaper = new InputShaper({
      steerSpeedRefMps: steerRefSpeedMps(wheelbaseM, mu, maxSteerRad),
    });
  }

  /** Writes the controls of the next step for a car at `speedMps` into `out`. */
  next(speedMps: number, out: Controls): void {
    if (this.holdSteps-- <= 0) {
      const r = this.rand;
      this.holdSteps = Math.round((0.3 + 2.7 * r()) / DT);
      const q = this.req;
      const pedal = r();
      q.throttle = pedal < 0.65 ? 1 : 0;
      q.brake = pedal >= 0.65 && pedal < 0.8 ? 1 : 0;
      const s = r();
      q.steer = s < 0.25 ? 1 : s < 0.5 ? -1 : 0;
      q.handbrake = r() < 0.03 ? 1 : 0;
    }
    this.shaper.update(this.req, speedMps, DT, out);
    quantizeControls(out);
  }
}

/** Drives `steps` steps on the default car, recording; calls `after` after each step. */
function driveRecorded(
  steps: number,
  seed: number,
  rec: DriveRecording,
  after: (s: CarState, c: Controls) => void = () => {},
): CarState {
  const params = presetParams(DEFAULT_PRESET);
  const cfg = compileConfig(params);
  const s = createState(cfg, { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 });
  rec.start(DEFAULT_PRESET, {}, { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 }, DT);
  const kd = new KeyDriver(
    seed,
    cfg.wheelbaseM,
    params.tyres.frictionCoefficient,
    params.steering.maxAngleRad,
  );
  const c = neutralControls();
  for (let i = 0; i < steps; i++) {
    kd.next(s.vLongMps, c);
    const dt = rec.nextStepS;
    rec.record(c);
    step(s, c, cfg, dt);
    after(s, c);
  }
  return s;
}

/** The JS heap and the array buffers' memory (typed arrays' contents live outside the heap). */
function used(): number {
  const m = process.memoryUsage();
  return m.heapUsed + m.arrayBuffers;
}

/** Memory the value made by `make` holds, bytes (after collections). */
function heapOf(make: () => unknown): { bytes: number; keep: unknown } {
  gc();
  gc();
  const before = used();
  const keep = make();
  gc();
  gc();
  return { bytes: used() - before, keep };
}

/**
 * Collections and bytes allocated while `run` takes `steps` steps, by V8's GC profiler: the
 * heap's growth plus what each collection on the way freed (so a run with collections still
 * says what it allocated).
 */
export function allocationOf(
  steps: number,
  run: () => void,
): { gcs: number; bytesPerStep: number } {
  const profiler = new v8.GCProfiler();
  const used0 = v8.getHeapStatistics().used_heap_size;
  profiler.start();
  run();
  const used1 = v8.getHeapStatistics().used_heap_size;
  const gcs = profiler.stop().statistics;
  let freed = 0;
  for (const g of gcs) {
    freed += g.beforeGC.heapStatistics.usedHeapSize - g.afterGC.heapStatistics.usedHeapSize;
  }
  return { gcs: gcs.length, bytesPerStep: Math.max(0, used1 - used0 + freed) / steps };
}

const pct = (xs: number[], q: number): number => {
  const v = xs.slice().sort((a, b) => a - b);
  return v[Math.min(v.length - 1, Math.max(0, Math.ceil(q * v.length) - 1))]!;
};

/** The bench's rows (name, figure, target) and its JSON figures. */
export function replayBench(quick: boolean): {
  rows: [string, string, string][];
  json: Record<string, number>;
} {
  // An hour of driving (a quarter of it in a quick run, scaled to the hour).
  const hourSteps = 3_600_000;
  const steps = quick ? hourSteps / 4 : hourSteps;
  const scale = hourSteps / steps;
  const rec = new DriveRecording();
  const kf = new Keyframes();
  let k = 0;
  const t0 = performance.now();
  driveRecorded(steps, 11, rec, (s) => kf.offer(++k, s));
  const driveMs = performance.now() - t0;
  const packedMB = (rec.byteLength * scale) / 1e6;
  const recordShare = rec.eventCount / steps;
  // The earlier format: one object per change, all four values and the time.
  const sc = rec.scenario();
  const objects = heapOf(() => sc.controls.map((e: ControlEvent) => ({ ...e })));
  const objectsMB = (objects.bytes * scale) / 1e6;
  const keyframes = heapOf(() => {
    const k2 = new Keyframes();
    const st = createState(compileConfig(presetParams(DEFAULT_PRESET)));
    for (let i = 0; i <= steps; i += 1000) k2.offer(i, st);
    return k2;
  });
  const keyframesMB = (keyframes.bytes * scale) / 1e6;

  // Scrubbing a 10-minute drive with the telemetry and three shadows following.
  const tenMin = quick ? 300_000 : 600_000;
  const cfg = compileConfig(presetParams(DEFAULT_PRESET));
  const state = createState(cfg);
  const controls = neutralControls();
  const drive = new DriveRecording();
  const telemetry = new TelemetryRecorder({ dtS: DT });
  const fleet = new ShadowFleet();
  const host = {
    state,
    controls,
    recording: drive,
    takeStep(dtS: number) {
      step(state, controls, cfg, dtS);
      telemetry.record(state);
      fleet.step(controls, dtS, drive.stepCount);
    },
    emitSeek(j: number) {
      telemetry.clear();
      fleet.seek(j);
    },
    afterJump() {},
    seeked() {},
  };
  const replay = new Replay(host);
  // The drive, recorded; then the host's car starts at its beginning, as a loaded file does.
  const live = driveRecorded(tenMin, 12, drive);
  const start = { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 };
  Object.assign(state, createState(cfg, start));
  for (const id of [DEFAULT_PRESET, 'hatchback', 'rally-gravel']) {
    fleet.add(
      { label: id, source: `preset:${id}`, presetId: id, params: presetParams(id) },
      drive,
      0,
    );
  }
  drive.setPosition(0);
  replay.restart();
  replay.enter();
  const tLoad = performance.now();
  replay.seek(tenMin);
  const firstToEndMs = performance.now() - tLoad;
  if (state.xM !== live.xM || state.yM !== live.yM) throw new Error('replay: not the drive');
  const rand = rng(5);
  const times: number[] = [];
  const seeks = quick ? 60 : 200;
  let resimulated = 0;
  for (let i = 0; i < seeks; i++) {
    const n = Math.floor(rand() * (tenMin + 1));
    const t = performance.now();
    resimulated += n - replay.seek(n);
    times.push(performance.now() - t);
  }
  const usPerStep = (1000 * firstToEndMs) / tenMin;
  // Playing, over keyframes that exist: the replay's frames at 4 ×, 50 ms apart, from the
  // start to the end and again until a million steps are played; counted pass by pass (the
  // jump back to the start between passes is not).
  replay.speed = 4;
  const played = Math.max(1_000_000, tenMin);
  let nowMs = 0;
  let playGcs = 0;
  let playBytes = 0;
  const playPass = (): void => {
    replay.frame((nowMs += 50));
    while (!replay.atEnd) replay.frame((nowMs += 50));
  };
  replay.seek(0);
  replay.resync();
  playPass(); // warm-up
  for (let left = played; left > 0;) {
    replay.seek(0);
    replay.resync();
    gc();
    const a = allocationOf(tenMin, playPass);
    playGcs += a.gcs;
    playBytes += a.bytesPerStep * tenMin;
    left -= tenMin;
  }
  const passes = Math.ceil(played / tenMin);
  const playBytesPerStep = playBytes / (passes * tenMin);
  const p50 = pct(times, 0.5);
  const p95 = pct(times, 0.95);
  const max = pct(times, 1);
  const rows: [string, string, string][] = [
    [
      'recording: an hour of keyboard driving',
      `${packedMB.toFixed(2)} MB packed (${(recordShare * 100).toFixed(0)} % of steps change; ${(driveMs / 1000).toFixed(1)} s to drive ${quick ? '15 min, scaled' : 'it'})`,
      '< 10 MB',
    ],
    [
      '  the same as one object per change',
      `${objectsMB.toFixed(1)} MB of heap`,
      '(earlier format)',
    ],
    ['  keyframes, one state a second', `${keyframesMB.toFixed(1)} MB (heap and buffers)`, ''],
    [
      'replay: first jump to the end, 10 min loaded',
      `${firstToEndMs.toFixed(0)} ms (simulates it once, + 3 shadows)`,
      '',
    ],
    [
      `replay: ${seeks} random seeks in ${tenMin / 60_000} min`,
      `p50 ${p50.toFixed(1)} ms, p95 ${p95.toFixed(1)} ms, max ${max.toFixed(1)} ms (+ telemetry, 3 shadows)`,
      '< 100 ms',
    ],
    [
      'replay: allocation while playing',
      `${playGcs} GCs, ${playBytesPerStep.toFixed(2)} B per step (${(passes * tenMin) / 1000} k steps at 4 ×, + telemetry, 3 shadows)`,
      '0 GCs, 0 B per step',
    ],
    [
      '  re-simulated per seek',
      `${(resimulated / seeks).toFixed(0)} steps on average, ${usPerStep.toFixed(2)} µs per step (driver, 3 shadows, telemetry)`,
      '',
    ],
  ];
  return {
    rows,
    json: {
      recordingHourPackedMB: +packedMB.toFixed(3),
      recordingHourObjectsMB: +objectsMB.toFixed(2),
      recordingHourKeyframesMB: +keyframesMB.toFixed(2),
      recordingStepShareWithChange: +recordShare.toFixed(3),
      replayFirstJumpToEndMs: +firstToEndMs.toFixed(1),
      replaySeekP50Ms: +p50.toFixed(2),
      replaySeekP95Ms: +p95.toFixed(2),
      replaySeekMaxMs: +max.toFixed(2),
      replayPlayGcs: playGcs,
      replayPlayHeapBytesPerStep: +playBytesPerStep.toFixed(4),
      replayResimulatedStepsPerSeek: Math.round(resimulated / seeks),
      replayUsPerResimulatedStep: +usPerStep.toFixed(3),
    },
  };
}

// `tsx bench/replay-bench.ts` on its own prints its figures too.
if (process.argv[1]?.endsWith('replay-bench.ts')) {
  const { rows, json } = replayBench(process.argv.includes('--quick'));
  for (const [a, b, c] of rows) console.log(`${a.padEnd(46)}  ${b}  ${c}`);
  console.log(JSON.stringify(json));
}
