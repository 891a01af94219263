/**
 * Cones a feature puts on the ground for a while (the lab's lane-change gates and skid pad
 * while a run is watched), drawn as the world's own are (./world.ts drawCones). Scenery only.
 */
import type { ViewLayer } from './view-layer';
import { type ViewBounds, drawCones } from './world';

/** Draws a set of cones. */
export class ConeLayer implements ViewLayer {
  /** Cone positions, m, x and y interleaved; the owner replaces the array. */
  cones: Float64Array = new Float64Array(0);
  /** Drawn at all. */
  visible = true;

  drawWorld(ctx: CanvasRenderingContext2D, v: Readonly<ViewBounds>, pxPerM: number): void {
    if (this.visible) drawCones(ctx, this.cones, v, pxPerM);
  }
}
