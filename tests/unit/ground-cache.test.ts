// @vitest-environment happy-dom
import 'vitest-canvas-mock';
/**
 * The ground's cache (src/render/ground-cache.ts): what it copies into the view is the
 * ground at the camera's transform, to the pixel; its drawing holds every skid-mark segment
 * stored, whether laid before its last full drawing or added one by one after it; it draws
 * the ground anew only when it must (the view leaves the drawn area, a fade step, a zoom).
 */
import { describe, expect, it } from 'vitest';
import { Camera } from '../../src/render/camera';
import { GroundCache, type GroundCanvas, snapCamera } from '../../src/render/ground-cache';
import { SkidMarks } from '../../src/render/skid-marks';
import { World } from '../../src/render/world';

const SKID = /^rgba\(18,18,18/;

/** A canvas whose context records the skid strokes (segments as "x0,y0,x1,y1") and transforms. */
function recordingCanvas() {
  const rec = {
    transforms: [] as number[][],
    segments: [] as string[],
    blits: [] as number[][],
  };
  let path: number[][] = [];
  const ctx = {
    strokeStyle: '',
    fillStyle: '',
    lineWidth: 1,
    lineCap: 'butt',
    lineJoin: 'miter',
    globalAlpha: 1,
    canvas: null as unknown,
    setTransform: (...m: number[]) => rec.transforms.push(m),
    fillRect() {},
    setLineDash() {},
    beginPath: () => {
      path = [];
    },
    moveTo: (x: number, y: number) => path.push([x, y, 0]),
    lineTo: (x: number, y: number) => path.push([x, y, 1]),
    arc() {},
    fill() {},
    stroke() {
      if (!SKID.test(String(ctx.strokeStyle))) return;
      for (let i = 1; i < path.length; i++)
        if (path[i]![2] === 1)
          rec.segments.push(
            path
              .slice(i - 1, i + 1)
              .map((p) => `${p[0]},${p[1]}`)
              .join(','),
          );
    },
    drawImage: (_src: unknown, ...a: number[]) => rec.blits.push(a),
  };
  const canvas = { width: 0, height: 0, getContext: () => ctx };
  ctx.canvas = canvas;
  return { canvas: canvas as GroundCanvas, ctx, rec };
}

/** The segments the marks store now, as "x0,y0,x1,y1". */
function stored(skids: SkidMarks): Set<string> {
  const out = new Set<string>();
  const { ctx, rec } = recordingCanvas();
  skids.draw(ctx as unknown as CanvasRenderingContext2D, 0, 0.2);
  for (const s of rec.segments) out.add(s);
  return out;
}

describe('ground cache', () => {
  const W = 400;
  const H = 300;

  it('copies the ground at the camera transform, to the pixel, as the camera moves', () => {
    const cache = recordingCanvas();
    const view = recordingCanvas();
    const g = new GroundCache(cache.canvas, new World());
    const cam = new Camera();
    const skids = new SkidMarks();
    for (let i = 0; i < 120; i++) {
      // 0.37 m a frame east and 0.11 m north: across pixel boundaries at 16 px/m.
      cam.update(0.37 * i, 0.11 * i, 0, W, H, 1);
      snapCamera(cam);
      expect(Number.isInteger(cam.world.e) && Number.isInteger(cam.world.f)).toBe(true);
      expect(
        g.draw(view.ctx as unknown as CanvasRenderingContext2D, cam, W, H, skids, 0, 0.2),
      ).toBe(true);
      // The cache's transform is that of its last full drawing; the copy's source corner
      // (sx, sy) maps the world origin to the same view pixel as the camera does.
      const t = cache.rec.transforms[cache.rec.transforms.length - 1]!;
      const [sx, sy, sw, sh, dx, dy, dw, dh] = view.rec.blits[view.rec.blits.length - 1]!;
      expect([sw, sh, dx, dy, dw, dh]).toEqual([W, H, 0, 0, W, H]);
      expect(t[4]! - sx!).toBe(cam.world.e);
      expect(t[5]! - sy!).toBe(cam.world.f);
      expect(
        sx! >= 0 && sy! >= 0 && sx! + W <= cache.canvas.width && sy! + H <= cache.canvas.height,
      ).toBe(true);
    }
    // 44 m east at 16 px/m is 710 px: a few full drawings (the margin is 140 px), not 120.
    expect(g.redraws).toBeGreaterThan(1);
    expect(g.redraws).toBeLessThan(12);
  });

  it('holds every stored skid mark, laid before its last full drawing or added after it', () => {
    const cache = recordingCanvas();
    const view = recordingCanvas();
    const g = new GroundCache(cache.canvas, new World());
    const cam = new Camera();
    cam.update(0, 0, 0, W, H, 1);
    snapCamera(cam);
    // A small ring (it wraps) and marks laid round a circle for 10 s at 60 frames a second.
    const skids = new SkidMarks({ capacity: 300 });
    let drawn = new Set<string>();
    let redraws = g.redraws;
    let lastFull = -1;
    for (let f = 0; f < 600; f++) {
      const t = f / 60;
      for (let w = 0; w < f % 3; w++) {
        const a = 0.05 * f + w;
        skids.add(
          5 * Math.cos(a),
          5 * Math.sin(a),
          5 * Math.cos(a + 0.03),
          5 * Math.sin(a + 0.03),
          t,
          w,
        );
      }
      const before = cache.rec.segments.length;
      g.draw(view.ctx as unknown as CanvasRenderingContext2D, cam, W, H, skids, t, 0.2);
      const now = cache.rec.segments.slice(before);
      if (g.redraws !== redraws) {
        redraws = g.redraws;
        lastFull = t;
        drawn = new Set(now);
        // A full drawing holds exactly the stored marks.
        expect(drawn).toEqual(stored(skids));
      } else for (const s of now) drawn.add(s);
      for (const s of stored(skids)) expect(drawn.has(s)).toBe(true);
    }
    // Drawn anew at each fade step (25 s / 8 levels) and not in between: 10 s hold 3 or 4.
    expect(g.redraws).toBeGreaterThanOrEqual(3);
    expect(g.redraws).toBeLessThanOrEqual(5);
    expect(lastFull).toBeGreaterThan(0);
  });

  it('draws anew after a zoom, a resize, a new tyre width or cleared marks, else not', () => {
    const cache = recordingCanvas();
    const view = recordingCanvas();
    const g = new GroundCache(cache.canvas, new World());
    const cam = new Camera();
    const skids = new SkidMarks();
    const frame = (w = W, h = H, tyre = 0.2) => {
      cam.update(1, 2, 0, w, h, 1);
      snapCamera(cam);
      g.draw(view.ctx as unknown as CanvasRenderingContext2D, cam, w, h, skids, 0, tyre);
    };
    frame();
    frame();
    expect(g.redraws).toBe(1);
    cam.zoomBy(1.5);
    frame();
    expect(g.redraws).toBe(2);
    frame(W + 10);
    expect(g.redraws).toBe(3);
    frame(W + 10, H, 0.25);
    expect(g.redraws).toBe(4);
    skids.clear();
    frame(W + 10, H, 0.25);
    expect(g.redraws).toBe(5);
    frame(W + 10, H, 0.25);
    expect(g.redraws).toBe(5);
  });
});
