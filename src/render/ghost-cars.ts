/**
 * See-through cars with a label: the shadow cars, the lap ghost and a lab run being watched.
 * Each feature owns one `GhostCarsLayer` and writes its cars' poses into it; the layer draws
 * them as a translucent body with the label beside it (no wheels, no effects: they are
 * references, not cars to look at). Drawing allocates nothing.
 */
import type { Camera } from './camera';
import type { ViewLayer } from './view-layer';
import type { ViewBounds } from './world';

/** One car of a layer. */
export interface GhostCar {
  /** Shown beside the car, e.g. "AWD" or "Best lap". */
  label: string;
  /** CSS colour of the body and label. */
  colour: string;
  /** Centre of gravity, m. */
  xM: number;
  yM: number;
  /** Heading, rad, counter-clockwise from east. */
  headingRad: number;
  /** Body length and width, m. */
  lengthM: number;
  widthM: number;
  /** Drawn at all. */
  visible: boolean;
}

/** A fresh car with the default body (4.4 m × 1.9 m), hidden until placed. */
export function ghostCar(label: string, colour: string): GhostCar {
  return { label, colour, xM: 0, yM: 0, headingRad: 0, lengthM: 4.4, widthM: 1.9, visible: false };
}

/** Opacity of the bodies. */
const BODY_ALPHA = 0.38;

/** Draws a list of see-through labelled cars. */
export class GhostCarsLayer implements ViewLayer {
  /** The cars, in drawing order; the owner edits the list and the poses. */
  readonly cars: GhostCar[] = [];
  private readonly p = { x: 0, y: 0 };

  drawWorld(ctx: CanvasRenderingContext2D, view: Readonly<ViewBounds>): void {
    ctx.save();
    ctx.globalAlpha = BODY_ALPHA;
    for (let i = 0; i < this.cars.length; i++) {
      const c = this.cars[i]!;
      const r = 0.5 * Math.hypot(c.lengthM, c.widthM);
      if (!c.visible || c.xM + r < view.xMin || c.xM - r > view.xMax) continue;
      if (c.yM + r < view.yMin || c.yM - r > view.yMax) continue;
      const cos = Math.cos(c.headingRad);
      const sin = Math.sin(c.headingRad);
      ctx.save();
      ctx.transform(cos, sin, -sin, cos, c.xM, c.yM);
      ctx.fillStyle = c.colour;
      ctx.fillRect(-0.5 * c.lengthM, -0.5 * c.widthM, c.lengthM, c.widthM);
      // The nose: a darker band across the front fifth, so the heading reads at a glance.
      ctx.fillStyle = '#000';
      ctx.fillRect(0.3 * c.lengthM, -0.5 * c.widthM, 0.2 * c.lengthM, c.widthM);
      ctx.restore();
    }
    ctx.restore();
  }

  drawScreen(ctx: CanvasRenderingContext2D, camera: Camera, dpr: number): void {
    ctx.save();
    ctx.font = '600 12px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    ctx.lineWidth = 3;
    ctx.strokeStyle = 'rgba(0, 0, 0, 0.7)';
    for (let i = 0; i < this.cars.length; i++) {
      const c = this.cars[i]!;
      if (!c.visible || c.label === '') continue;
      camera.toScreen(c.xM, c.yM, this.p);
      const x = this.p.x / dpr + 14;
      const y = this.p.y / dpr - 14;
      ctx.fillStyle = c.colour;
      ctx.strokeText(c.label, x, y);
      ctx.fillText(c.label, x, y);
    }
    ctx.restore();
  }
}
