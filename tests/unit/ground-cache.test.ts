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
import { GroundCache, snapCamera } from '../../src/render/ground-cache';
import { SkidMarks } from '../../src/render/skid-marks';
import { World } from '../../src/render/world';
import { recordingCanvas, strokedSegments } from './render-helpers';

/** The skid marks' strokes (their fade levels are shades of one dark grey). */
const isSkid = (style: string): boolean => style.startsWith('rgba(18,18,18');

const W = 400;
const H = 300;

/** A cache drawing into a recording canvas, a recording view, a camera and skid marks. */
function setup(capacity?: number) {
  const cache = recordingCanvas();
  const view = recordingCanvas();
  const g = new GroundCache(cache.canvas, new World());
  const cam = new Camera();
  const skids = new SkidMarks(capacity === undefined ? {} : { capacity });
  /** One frame with the camera at (x, y), m. Returns what `GroundCache.draw` returned. */
  const frame = (x: number, y: number, timeS = 0, w = W, h = H, tyreM = 0.2): boolean => {
    cam.update(x, y, 0, w, h, 1);
    snapCamera(cam);
    return g.draw(view.ctx, cam, w, h, skids, timeS, tyreM);
  };
  return { cache, view, g, cam, skids, frame };
}

describe('ground cache', () => {
  it('copies the ground at the camera transform, to the pixel, as the camera moves', () => {
    const { cache, view, g, cam, frame } = setup();
    for (let i = 0; i < 120; i++) {
      // 0.37 m a frame east and 0.11 m north: across pixel boundaries at 16 px/m.
      expect(frame(0.37 * i, 0.11 * i)).toBe(true);
      expect(Number.isInteger(cam.world.e) && Number.isInteger(cam.world.f)).toBe(true);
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
    // A small ring (it wraps) and marks laid round a circle for 10 s at 60 frames a second.
    const capacity = 300;
    const { cache, g, skids, frame } = setup(capacity);
    /** Every segment laid, as "x0,y0,x1,y1"; the ring keeps the newest `capacity` of them. */
    const laid: string[] = [];
    const stored = (): Set<string> => new Set(laid.slice(-capacity));
    let drawn = new Set<string>();
    let redraws = g.redraws;
    let lastFull = -1;
    let seen = 0;
    for (let f = 0; f < 600; f++) {
      const t = f / 60;
      for (let w = 0; w < f % 3; w++) {
        const a = 0.05 * f + w;
        const s = [
          5 * Math.cos(a),
          5 * Math.sin(a),
          5 * Math.cos(a + 0.03),
          5 * Math.sin(a + 0.03),
        ];
        skids.add(s[0]!, s[1]!, s[2]!, s[3]!, t, w);
        laid.push(s.join(','));
      }
      frame(0, 0, t);
      const all = strokedSegments(cache.rec, isSkid);
      const now = all.slice(seen);
      seen = all.length;
      if (g.redraws !== redraws) {
        redraws = g.redraws;
        lastFull = t;
        drawn = new Set(now);
        // A full drawing holds exactly the stored marks.
        expect(drawn).toEqual(stored());
      } else for (const s of now) drawn.add(s);
      for (const s of stored()) expect(drawn.has(s)).toBe(true);
    }
    // Drawn anew at each fade step (25 s / 8 levels) and not in between: 10 s hold 3 or 4.
    expect(g.redraws).toBeGreaterThanOrEqual(3);
    expect(g.redraws).toBeLessThanOrEqual(5);
    expect(lastFull).toBeGreaterThan(0);
  });

  it('keeps its canvas when the view shrinks (the quality ladder) and draws in its top-left part, clipped', () => {
    const { cache, view, frame } = setup();
    frame(1, 2);
    const [w0, h0, sets0] = [cache.canvas.width, cache.canvas.height, cache.rec.sizeSets];
    expect(w0).toBeGreaterThan(W);
    expect(cache.rec.clips[cache.rec.clips.length - 1]).toEqual([0, 0, w0, h0]);
    // Half the view: the same canvas (no new backing store), a smaller clipped area.
    frame(1, 2, 0, W / 2, H / 2);
    expect([cache.canvas.width, cache.canvas.height, cache.rec.sizeSets]).toEqual([w0, h0, sets0]);
    const [, , cw, ch] = cache.rec.clips[cache.rec.clips.length - 1]!;
    expect(cw! < w0 && ch! < h0 && cw! > W / 2 && ch! > H / 2).toBe(true);
    // The copy comes from inside the drawn part: moving until it no longer fits draws anew.
    for (let i = 0; i < 60; i++) {
      frame(1 + 0.5 * i, 2, 0, W / 2, H / 2);
      const [sx, sy] = view.rec.blits[view.rec.blits.length - 1]!;
      const [, , uw, uh] = cache.rec.clips[cache.rec.clips.length - 1]!;
      expect(sx! >= 0 && sy! >= 0 && sx! + W / 2 <= uw! && sy! + H / 2 <= uh!).toBe(true);
    }
    // A larger view than ever: the canvas grows.
    frame(1, 2, 0, 2 * W, 2 * H);
    expect(cache.canvas.width).toBeGreaterThan(w0);
    expect(cache.canvas.height).toBeGreaterThan(h0);
  });

  it('draws anew after a zoom, a resize, a new tyre width or cleared marks, else not', () => {
    const { g, cam, skids, frame } = setup();
    frame(1, 2);
    frame(1, 2);
    expect(g.redraws).toBe(1);
    cam.zoomBy(1.5);
    frame(1, 2);
    expect(g.redraws).toBe(2);
    frame(1, 2, 0, W + 10);
    expect(g.redraws).toBe(3);
    frame(1, 2, 0, W + 10, H, 0.25);
    expect(g.redraws).toBe(4);
    skids.clear();
    frame(1, 2, 0, W + 10, H, 0.25);
    expect(g.redraws).toBe(5);
    frame(1, 2, 0, W + 10, H, 0.25);
    expect(g.redraws).toBe(5);
  });
});
