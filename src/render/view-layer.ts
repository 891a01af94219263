/**
 * A layer of the driving view that a feature outside the renderer draws (shadow cars, the lap
 * ghost, a lab run being watched). The renderer calls every added layer each frame: first in
 * world space, after the skid marks and before the driver's car (so the driver's car stays on
 * top), then in screen space, before the HUD (labels, upright whatever the camera's rotation).
 */
import type { Camera } from './camera';
import type { ViewBounds } from './world';

/** One layer; either method may be left out. */
export interface ViewLayer {
  /**
   * Draws in world space: the context's transform is the camera's (metres; x east, y north).
   * `view` is the world box the canvas shows, `pxPerM` the device pixels per metre.
   */
  drawWorld?(ctx: CanvasRenderingContext2D, view: Readonly<ViewBounds>, pxPerM: number): void;
  /**
   * Draws in screen space: the context's transform maps CSS pixels (from the canvas's top left)
   * to device pixels; `camera.toScreen` gives device pixels, divide by `dpr` for CSS pixels.
   */
  drawScreen?(ctx: CanvasRenderingContext2D, camera: Camera, dpr: number): void;
}
