// @vitest-environment happy-dom
import 'vitest-canvas-mock';
import { describe, expect, it } from 'vitest';
import { runTest } from '../../src/lab/lab';
import { CONE_BASE_M, labCones } from '../../src/lab/lab-scenery';
import { laneChangeTrack } from '../../src/lab/lane-change';
import { runOne } from '../../src/lab/lab-job';
import type { LabTrajectory } from '../../src/lab/run-hooks';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import { Camera } from '../../src/render/camera';
import type { ViewLayer } from '../../src/render/view-layer';
import {
  LabWatch,
  type WatchHost,
  clampWatchSpeed,
  trajectoryDurationS,
  trajectoryPoseAt,
  watchRunOf,
} from '../../src/ui/lab/lab-watch';

const corvette = { presetId: 'corvette', params: presetParams('corvette'), dtS: 0.001 };

/** A page with a renderer's layers and camera and a frame clock the test drives. */
function fakeHost() {
  const layers: ViewLayer[] = [];
  const frames: ((i: { nowMs: number }) => void)[] = [];
  const host: WatchHost = {
    renderer: {
      camera: new Camera(),
      addLayer(l) {
        layers.push(l);
        return () => layers.splice(layers.indexOf(l), 1);
      },
    },
    onFrame(fn) {
      frames.push(fn);
      return () => frames.splice(frames.indexOf(fn), 1);
    },
  };
  const frame = (nowMs: number) => [...frames].forEach((f) => f({ nowMs }));
  return { host, layers, frames, frame };
}

/** A straight run east at 10 m/s, turning to face north over its 2 s. */
const line: LabTrajectory = {
  dtS: 0.02,
  xM: Array.from({ length: 101 }, (_, i) => 0.2 * i),
  yM: Array.from({ length: 101 }, () => 0),
  headingRad: Array.from({ length: 101 }, (_, i) => (i / 100) * (Math.PI / 2)),
  steerRad: Array.from({ length: 101 }, () => 0),
};

describe('playing a trajectory', () => {
  it('interpolates between samples, clamps to the run, turns the short way round', () => {
    const p = { xM: 0, yM: 0, headingRad: 0 };
    trajectoryPoseAt(line, 0.5, p);
    expect(p.xM).toBeCloseTo(5, 12);
    trajectoryPoseAt(line, 0.51, p);
    expect(p.xM).toBeCloseTo(5.1, 12);
    expect(p.headingRad).toBeCloseTo((0.51 / 2) * (Math.PI / 2), 12);
    trajectoryPoseAt(line, 99, p);
    expect(p.xM).toBeCloseTo(20, 12);
    trajectoryPoseAt(line, -1, p);
    expect(p.xM).toBe(0);
    expect(trajectoryDurationS(line)).toBeCloseTo(2, 12);
    // Across ±π: halfway between 179° and −179° is 180°, not 0°.
    const wrap: LabTrajectory = { ...line, headingRad: [3.12, -3.12], xM: [0, 1], yM: [0, 0] };
    trajectoryPoseAt(wrap, 0.01, p);
    expect(Math.abs(p.headingRad)).toBeCloseTo(Math.PI, 2);
    expect([clampWatchSpeed(0.1), clampWatchSpeed(9), clampWatchSpeed(NaN)]).toEqual([0.25, 4, 1]);
  });

  it('flies the run at the chosen speed with the camera on it; Stop gives the camera back', () => {
    const { host, layers, frames, frame } = fakeHost();
    const view = document.createElement('section');
    const w = new LabWatch(host, view);
    const bar = view.querySelector<HTMLElement>('.lab-watch-bar')!;
    expect(bar.hidden).toBe(true);
    w.watch(
      {
        label: 'test · car',
        trajectory: line,
        cones: new Float64Array(4),
        lengthM: 4.5,
        widthM: 1.9,
      },
      2,
    );
    expect(w.watching).toBe(true);
    expect(bar.hidden).toBe(false);
    expect(bar.textContent).toContain('test · car');
    expect(layers).toHaveLength(2);
    expect(frames).toHaveLength(1);
    expect(host.renderer.camera.follow).toBe(w.carPose);
    // 0.25 s of clock (in frames under 0.1 s) at 2× is 0.5 s of the run: 5 m along.
    for (const t of [1000, 1100, 1200, 1250]) frame(t);
    expect(w.timeS).toBeCloseTo(0.5, 12);
    expect(w.carPose.xM).toBeCloseTo(5, 9);
    // The camera follows that pose when it updates.
    host.renderer.camera.update(-100, -100, 0, 800, 600, 1);
    expect(host.renderer.camera.xM).toBeCloseTo(5, 9);
    // A long frame counts at most 0.1 s; the run ends at its last sample and stays there.
    frame(5000);
    expect(w.timeS).toBeCloseTo(0.7, 12);
    for (let t = 5100; t < 8000; t += 100) frame(t);
    expect(w.timeS).toBe(2);
    expect(w.carPose.xM).toBeCloseTo(20, 9);
    // The speed picker on the bar.
    const pick = bar.querySelector<HTMLSelectElement>('select')!;
    pick.value = '0.25';
    pick.dispatchEvent(new Event('change'));
    expect(w.playbackSpeed).toBe(0.25);
    bar.querySelector<HTMLButtonElement>('button:not(.lab-watch-stop)')!.click();
    expect(w.timeS).toBe(0);
    bar.querySelector<HTMLButtonElement>('.lab-watch-stop')!.click();
    expect(w.watching).toBe(false);
    expect(bar.hidden).toBe(true);
    expect(layers).toHaveLength(0);
    expect(frames).toHaveLength(0);
    expect(host.renderer.camera.follow).toBeNull();
    host.renderer.camera.update(-100, -50, 0, 800, 600, 1);
    expect(host.renderer.camera.xM).toBe(-100);
  });
});

describe('a lab run to watch', () => {
  it('the lane change: its path from the worker and the cones along the lanes’ edges', () => {
    const report = runOne('laneChange', corvette);
    const run = watchRunOf(report, 'Corvette')!;
    expect(run.label).toBe('laneChange · Corvette');
    expect(run.widthM).toBe(corvette.params.chassis.widthM);
    expect(run.lengthM).toBeGreaterThan(4);
    // Each cone sits just outside an edge of a lane, within its length, its base on the edge.
    const lanes = laneChangeTrack(corvette.params.chassis.widthM);
    const c = run.cones;
    expect(c.length).toBeGreaterThan(20);
    for (let i = 0; i < c.length; i += 2) {
      const x = c[i]!;
      const y = c[i + 1]!;
      const lane = lanes.find((l) => x >= l.x0 - 1e-9 && x <= l.x1 + 1e-9)!;
      expect(lane).toBeDefined();
      const gap = Math.min(Math.abs(y - lane.left), Math.abs(y - lane.right));
      expect(gap).toBeCloseTo(CONE_BASE_M, 12);
      expect(y > lane.left || y < lane.right).toBe(true);
    }
    // The watched path is the clean run: it keeps every corner of the car out of the cones'
    // centres' lines, and it is the one the series plots (the same x, y every 10 ms).
    const path = report.series.path!;
    const tr = report.trajectory!;
    const p = { xM: 0, yM: 0, headingRad: 0 };
    trajectoryPoseAt(tr, 0.2, p);
    // series.path is every 10 steps of 1 ms: sample 20 is t = 0.2 s (its first is t = 0.01 s).
    expect(p.xM).toBeCloseTo(path.xM![19]!, 3);
    expect(p.yM).toBeCloseTo(path.yM![19]!, 3);
  });

  it('the skid pad: cones round its 40 m circle; straight-line tests have none; no path, no run', () => {
    const sk = labCones({ test: 'skidpad', params: corvette.params });
    expect(sk.length).toBe(2 * 2 * 36);
    for (let i = 0; i < sk.length; i += 2) {
      const r = Math.hypot(sk[i]!, sk[i + 1]! - 40);
      expect(Math.min(Math.abs(r - 38), Math.abs(r - 42))).toBeLessThan(1e-9);
    }
    expect(labCones({ test: 'braking', params: corvette.params }).length).toBe(0);
    // The CLI's report has no trajectory: nothing to watch.
    expect(watchRunOf(runTest('braking', corvette), 'C')).toBeNull();
    const braking = watchRunOf(runOne('braking', corvette), 'C')!;
    // Braking from 100 km/h flies straight east from the origin and stops about 42 m on.
    expect(braking.trajectory.yM.every((y) => Math.abs(y) < 1e-9)).toBe(true);
    expect(braking.trajectory.xM.at(-1)!).toBeCloseTo(
      runTest('braking', corvette).results.stopFrom100M as number,
      0,
    );
  });
});
