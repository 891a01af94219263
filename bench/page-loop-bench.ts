/**
 * The page's steps in Node (`npm run bench`, after the replay's figures): garbage collections
 * and bytes allocated per step while driving and while replaying.
 *
 *  - The App on a happy-dom page (src/app.ts, the page's own class): keys held (throttle and
 *    steering left: the car circles), its loop driven as `runFrame` drives it minus the
 *    drawing (the input sampled once a frame, then the loop's steps through the App's step,
 *    the one the page's frames hand the loop), 50 ms frames on a fake clock; the telemetry
 *    recorder and one shadow car follow every step through `onStep`, as the page's telemetry
 *    and shadow cars do. Then the replay of that drive on the same App at 4 × (the replay's
 *    `frame`, as the App's replay frames call it). Drawing is left out: it runs once a frame,
 *    not once a step, and needs a real canvas.
 *  - The step chain alone, as the App takes a live step: a FixedStepLoop, a step function
 *    that records the controls (full throttle, held) and takes the physics step of the
 *    recording's length, the telemetry recorder and a second car stepped by a listener with
 *    the same length; no input, view, HUD or keyframes. Once with the length as the App took
 *    it before (the recording's `nextStepS`, a computed double) and once as it takes it now
 *    (StepLengths in src/sim/replay.ts, kept boxed): the difference is what boxing it cost.
 *
 * The App's parts on the way no longer pass a double to a call or read the state's numbers by
 * computed name: the input's shaping (DriverInput.stepControlsFor, InputShaper.updateFor,
 * rampAt reading its arguments from a Float64Array), quantizeControls, the recording's append
 * (ControlStream.appendNext, the values in its `next` slots), the HUD's aid chips and the
 * keyframes (Keyframes.offer reads the state's fields by name and keeps 64 snapshots to an
 * array). What is left while driving, about 0.02 B a step, is code that runs too seldom to be
 * compiled (a gear shift's, once a minute a block of keyframes), plus one box of the speed
 * (16 B a step) in a run where V8 does not inline DriverInput.stepControls into the App's step:
 * the App passes it `s.vLongMps`, a double, where `stepControlsFor(s, …)` would pass the state.
 *
 * Allocation is counted over a round of steps with V8's GC profiler: the heap's growth plus
 * what each collection in the round freed, so a round with collections still says how much it
 * allocated. Rounds of 1 M steps (500 k with --quick) after a warm-up round (until the JIT has
 * compiled the step, interpreted code boxes its numbers), the quietest of three kept. The
 * page's figures move between runs by whole boxes (16 B): what V8 inlines into the step
 * depends on when it compiles it.
 */
import { Window } from 'happy-dom';
import type { StepListener } from '../src/app-types';
import type { InputAction } from '../src/input/bindings';
import { compileConfig } from '../packages/car-physics-engine/src/physics/config';
import { createState } from '../packages/car-physics-engine/src/physics/create-state';
import { DEFAULT_PRESET, presetParams } from '../packages/car-physics-engine/src/physics/presets';
import { neutralControls } from '../packages/car-physics-engine/src/physics/state';
import { step } from '../packages/car-physics-engine/src/physics/step';
import { DriveRecording } from '../src/sim/drive-recording';
import { FixedStepLoop } from '../packages/car-physics-engine/src/sim/loop';
import { StepLengths } from '../src/sim/replay';
import { ShadowFleet } from '../src/sim/shadow-fleet';
import { TelemetryRecorder } from '../src/telemetry/recorder';
import { allocationOf } from './replay-bench';

/** The quietest of `rounds` rounds after one to warm up (fewest collections, then bytes). */
function quietest(
  rounds: number,
  steps: number,
  run: () => void,
): { gcs: number; bytesPerStep: number } {
  run();
  let best = { gcs: Infinity, bytesPerStep: Infinity };
  for (let r = 0; r < rounds; r++) {
    const a = allocationOf(steps, run);
    if (a.gcs < best.gcs || (a.gcs === best.gcs && a.bytesPerStep < best.bytesPerStep)) best = a;
  }
  return best;
}

/**
 * A happy-dom page the App can be built on: its window, and the globals the App's modules
 * reach for (Path2D, which happy-dom lacks, and a 2-D context that draws nothing).
 */
function headlessPage(): Window {
  const win = new Window({ url: 'http://localhost/', width: 1280, height: 720 });
  const g = globalThis as Record<string, unknown>;
  g.Path2D ??= class {
    moveTo(): void {}
    lineTo(): void {}
    arc(): void {}
    rect(): void {}
    closePath(): void {}
  };
  const nothing = (): undefined => undefined;
  const ctx = new Proxy({}, { get: () => nothing, set: () => true });
  win.HTMLCanvasElement.prototype.getContext = (() => ctx) as never;
  return win;
}

type Allocation = { gcs: number; bytesPerStep: number };

/** The App driven, then replayed (see the file's comment), with allocation counted in each. */
async function measurePage(
  win: Window,
  steps: number,
): Promise<{ driving: Allocation; replaying: Allocation; drivenSteps: number; speedMps: number }> {
  const { App } = await import('../src/app');
  const doc = win.document;
  const canvas = doc.createElement('canvas');
  const help = doc.createElement('div');
  doc.body.append(canvas, help);
  // The App reads the clock only for its frame statistics, which the bench does not run.
  const app = new App({ canvas, help } as never, { window: win as never, now: () => 0 });
  const dtS = app.loop.options.dtS;
  const telemetry = new TelemetryRecorder({ dtS });
  const fleet = new ShadowFleet(app.replay.keyframes.everySteps);
  app.onStep((state) => telemetry.record(state as typeof app.state));
  app.onStep((_s, _cfg, dt, controls) => fleet.step(controls, dt, app.recording.stepCount));
  app.onSeek((j) => {
    telemetry.clear();
    fleet.seek(j, app.recording);
  });
  app.onRecordingStart((from) => fleet.restart(from));
  fleet.add(
    {
      label: 'hatchback',
      source: 'preset:hatchback',
      presetId: 'hatchback',
      params: presetParams('hatchback'),
    },
    app.recording,
    0,
  );
  for (const code of ['ArrowUp', 'ArrowLeft']) {
    win.dispatchEvent(new win.KeyboardEvent('keydown', { code, key: code }));
  }

  // The page's frame, minus the drawing: the input once a frame, then the loop's steps through
  // the App's own step function (what runFrame hands the loop).
  const stepFn = (app as unknown as { stepFn: (dtS: number) => void }).stepFn;
  const onAction = (app as unknown as { onAction: (a: InputAction) => void }).onAction;
  let nowMs = 1000;
  app.loop.frame(nowMs, stepFn);
  const drive = (): void => {
    const end = app.loop.totalSteps + steps;
    while (app.loop.totalSteps < end) {
      app.input.sample(onAction);
      app.loop.frame((nowMs += 50), stepFn);
    }
  };
  const driving = quietest(3, steps, drive);
  const drivenSteps = app.recording.lengthSteps;
  const speedMps = app.state.vLongMps;

  // The replay of the drive at 4 × (the replay's frames, as the App's replay frames call
  // them); at the end of the drive it jumps back to the start.
  app.enterReplay();
  app.replay.speed = 4;
  const replay = (): void => {
    let left = steps;
    while (left > 0) {
      if (app.replay.atEnd) app.replay.seek(0);
      app.replay.resync();
      app.replay.frame((nowMs += 50));
      while (left > 0 && !app.replay.atEnd) left -= app.replay.frame((nowMs += 50));
    }
  };
  const replaying = quietest(3, steps, replay);
  app.dispose();
  return { driving, replaying, drivenSteps, speedMps };
}

/**
 * The step chain of a live step without the App (see the file's comment): the step length
 * from the recording's `nextStepS` (`kept` false) or from StepLengths.
 */
function measureChain(steps: number, kept: boolean): Allocation {
  const dtS = 0.001;
  const cfg = compileConfig(presetParams(DEFAULT_PRESET));
  const state = createState(cfg);
  // Whole values: the recording's own calls pass the four controls on as doubles, which V8
  // boxes where it does not inline them (a small integer it never boxes); this row is about
  // the step length.
  const controls = neutralControls();
  controls.throttle = 1;
  const recording = new DriveRecording();
  recording.start(DEFAULT_PRESET, {}, { speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 }, dtS);
  const lengths = new StepLengths(recording);
  const telemetry = new TelemetryRecorder({ dtS });
  // A second car that takes the same steps, as a shadow car does (its keyframes left out).
  const otherCfg = compileConfig(presetParams('hatchback'));
  const other = createState(otherCfg);
  const listeners: StepListener[] = [
    (s) => telemetry.record(s as typeof state),
    (_s, _cfg, dt, c) => step(other, c, otherCfg, dt),
  ];
  // As App.takeStep: the physics step, then every listener with the same length.
  const takeStep = (dt: number): void => {
    step(state, controls, cfg, dt);
    for (let i = 0; i < listeners.length; i++) listeners[i]!(state, cfg, dt, controls);
  };
  const stepFn = kept
    ? (): void => {
        const dt = lengths.at(recording.stepCount);
        recording.record(controls);
        takeStep(dt);
      }
    : (): void => {
        const dt = recording.nextStepS;
        recording.record(controls);
        takeStep(dt);
      };
  const loop = new FixedStepLoop({ dtS });
  let nowMs = 1000;
  loop.frame(nowMs, stepFn);
  return quietest(3, steps, () => {
    const end = loop.totalSteps + steps;
    while (loop.totalSteps < end) loop.frame((nowMs += 50), stepFn);
  });
}

/** The bench's rows (name, figure, target) and its JSON figures. */
export async function pageLoopBench(quick: boolean): Promise<{
  rows: [string, string, string][];
  json: Record<string, number>;
}> {
  const steps = quick ? 500_000 : 1_000_000;
  // The page first: the chains' step functions would make the loop's call of its step
  // polymorphic, which changes what V8 inlines into the App's.
  const page = await measurePage(headlessPage(), steps);
  const keptLengths = measureChain(steps, true);
  const computed = measureChain(steps, false);
  const figure = (a: Allocation): string => `${a.gcs} GCs, ${a.bytesPerStep.toFixed(2)} B per step`;
  const k = `${steps / 1000} k steps`;
  const rows: [string, string, string][] = [
    [
      'page: driving (App, keys held), allocation',
      `${figure(page.driving)} (${k}, + telemetry, 1 shadow; ${page.speedMps.toFixed(1)} m/s)`,
      '0 GCs, 0 B per step',
    ],
    [
      'page: replaying at 4 ×, allocation',
      `${figure(page.replaying)} (${k} of a ${(page.drivenSteps / 1000).toFixed(0)} k-step drive)`,
      '0 GCs, 0 B per step',
    ],
    [
      'step chain (loop, record, step, listeners)',
      `${figure(keptLengths)} (${k}; the step length kept boxed: StepLengths)`,
      '0 GCs, 0 B per step',
    ],
    [
      '  the same, length computed per step',
      `${figure(computed)} (the recording's nextStepS, boxed into step())`,
      '(earlier shape)',
    ],
  ];
  return {
    rows,
    json: {
      pageDriveGcs: page.driving.gcs,
      pageDriveBytesPerStep: +page.driving.bytesPerStep.toFixed(3),
      pageReplayGcs: page.replaying.gcs,
      pageReplayBytesPerStep: +page.replaying.bytesPerStep.toFixed(3),
      stepChainGcs: keptLengths.gcs,
      stepChainBytesPerStep: +keptLengths.bytesPerStep.toFixed(3),
      stepChainComputedLengthGcs: computed.gcs,
      stepChainComputedLengthBytesPerStep: +computed.bytesPerStep.toFixed(3),
    },
  };
}

// `tsx bench/page-loop-bench.ts` on its own prints its figures too.
if (process.argv[1]?.endsWith('page-loop-bench.ts')) {
  const { rows, json } = await pageLoopBench(process.argv.includes('--quick'));
  for (const [a, b, c] of rows) console.log(`${a.padEnd(44)}  ${b}  ${c}`);
  console.log(JSON.stringify(json));
}
