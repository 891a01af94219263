/**
 * Cones a feature puts on the ground for a while (the lab's lane-change gates and skid pad
 * while a run is watched), drawn as the world's own cones are (./world.ts): a dark base and an
 * orange top, the base alone when a cone is under a pixel and a half. Scenery only. Drawing
 * allocates nothing.
 */
import type { ViewLayer } from './view-layer';
import type { ViewBounds } from './world';

/** Draws a set of cones. */
export class ConeLayer implements ViewLayer {
  /** Cone positions, m, x and y interleaved; the owner replaces the array. */
  cones: Float64Array = new Float64Array(0);
  /** Drawn at all. */
  visible = true;

  drawWorld(ctx: CanvasRenderingContext2D, v: Readonly<ViewBounds>, pxPerM: number): void {
    const c = this.cones;
    const n = c.length / 2;
    if (!this.visible || n === 0) return;
    const detailed = pxPerM * 0.3 >= 1.5;
    for (let pass = 0; pass < (detailed ? 2 : 1); pass++) {
      const r = pass === 0 ? 0.22 : 0.16;
      ctx.fillStyle = pass === 0 ? '#2a2a2a' : '#ff7a1a';
      ctx.beginPath();
      for (let i = 0; i < n; i++) {
        const x = c[2 * i]!;
        const y = c[2 * i + 1]!;
        if (x < v.xMin - 1 || x > v.xMax + 1 || y < v.yMin - 1 || y > v.yMax + 1) continue;
        ctx.moveTo(x + r, y);
        ctx.arc(x, y, r, 0, 2 * Math.PI);
      }
      ctx.fill();
    }
  }
}
