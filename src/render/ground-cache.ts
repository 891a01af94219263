/**
 * The ground under the car (grass, grid, circuit, cones: ./world.ts; and the skid marks:
 * ./skid-marks.ts) drawn once into an offscreen canvas a margin larger than the view, and
 * copied into the view each frame. On a software canvas (no GPU) the ground's paths were
 * about four fifths of the view's raster time: at 4× CPU throttling about 4 ms of every
 * frame (docs/tests.md#benchmarks), where the copy takes a fraction of a millisecond.
 *
 * The copy is exact only when the view moves by whole device pixels: in north-up mode the
 * renderer rounds the camera's offset to a pixel (`snapCamera`; the car moves by less than
 * half a pixel against the ground, which no one can see), and in rotating mode, where the
 * ground turns every frame, the renderer draws it directly instead. The ground is drawn anew
 * when the view leaves the drawn area, the zoom, size or tyre width changes, the skid marks
 * are cleared, or the marks reach their next fade level (every `fadeStepS`, ~3 s); in
 * between, only the skid-mark segments laid since the last frame are added to it.
 *
 * The offscreen canvas grows but never shrinks: each new size of a canvas costs a new backing
 * store, and the first drawing into it took 30–60 ms at 4× CPU throttling in Chromium's
 * software mode (a temporary trace of `npm run bench:browser`'s drive), at every step of
 * the quality ladder (./render-scale.ts), which changes the view's size. A smaller ground is
 * drawn into its top-left part, clipped to it.
 */
import type { Affine, Camera } from './camera';
import type { CanvasFactory } from './hud';
import type { SkidMarks } from './skid-marks';
import { type ViewBounds, World } from './world';

/** The margin round the view, as a share of its larger side (at least MIN_MARGIN_PX). */
const MARGIN_SHARE = 0.35;
/** The smallest margin, device px. */
const MIN_MARGIN_PX = 128;

/** Rounds a north-up camera's offset to whole device pixels (see the file comment). */
export function snapCamera(cam: Camera): void {
  if (cam.rotationRad !== 0) return;
  cam.world.e = Math.round(cam.world.e);
  cam.world.f = Math.round(cam.world.f);
}

/** The cached ground. */
export class GroundCache {
  private ctx: CanvasRenderingContext2D | null = null;
  private readonly transform: Affine = { a: 1, b: 0, c: 0, d: -1, e: 0, f: 0 };
  /** What `World.draw` reads of the camera, for the cache's own transform. */
  private readonly cam = {
    scale: 1,
    world: this.transform,
  };
  private readonly bounds: ViewBounds = { xMin: 0, xMax: 0, yMin: 0, yMax: 0 };
  /** The zoom of the drawing, device px per m (0: nothing drawn yet). */
  private k = 0;
  private viewW = 0;
  private viewH = 0;
  /** The part of the canvas the ground is drawn in, device px (the canvas may be larger). */
  private usedW = 0;
  private usedH = 0;
  private widthM = 0;
  private generation = -1;
  private epoch = -1;
  private added = 0;
  /** Full redraws of the ground so far (for tests and the benchmark). */
  redraws = 0;

  /** @param canvas the offscreen canvas to draw into (sized by the cache). */
  constructor(
    private readonly canvas: ReturnType<CanvasFactory>,
    private readonly world: World,
  ) {}

  /**
   * Draws the ground into `view` (a canvas of `W` × `H` device px) for the camera's current
   * transform, which must be north-up and snapped (`snapCamera`). Returns false, drawing
   * nothing, when it cannot (the canvas has no 2-D context): the caller draws directly.
   */
  draw(
    view: CanvasRenderingContext2D,
    cam: Camera,
    W: number,
    H: number,
    skids: SkidMarks,
    timeS: number,
    widthM: number,
  ): boolean {
    const m = cam.world;
    const k = cam.scale;
    const epoch = skids.count > 0 ? Math.floor(timeS / skids.fadeStepS) : -1;
    const c = this.transform;
    let sx = c.e - m.e;
    let sy = c.f - m.f;
    if (
      k !== this.k ||
      W !== this.viewW ||
      H !== this.viewH ||
      widthM !== this.widthM ||
      skids.generation !== this.generation ||
      epoch !== this.epoch ||
      sx < 0 ||
      sy < 0 ||
      sx + W > this.usedW ||
      sy + H > this.usedH
    ) {
      if (!this.redraw(m, k, W, H, skids, timeS, widthM, epoch)) return false;
      sx = c.e - m.e;
      sy = c.f - m.f;
    } else if (skids.added !== this.added) {
      const ctx = this.ctx!;
      ctx.setTransform(c.a, c.b, c.c, c.d, c.e, c.f);
      skids.drawNewest(ctx, this.added, timeS, widthM);
      this.added = skids.added;
    }
    view.setTransform(1, 0, 0, 1, 0, 0);
    view.drawImage(this.canvas as CanvasImageSource, sx, sy, W, H, 0, 0, W, H);
    return true;
  }

  private redraw(
    m: Readonly<Affine>,
    k: number,
    W: number,
    H: number,
    skids: SkidMarks,
    timeS: number,
    widthM: number,
    epoch: number,
  ): boolean {
    const margin = Math.max(MIN_MARGIN_PX, Math.round(MARGIN_SHARE * Math.max(W, H)));
    const cw = W + 2 * margin;
    const ch = H + 2 * margin;
    // Grown, never shrunk (see the file comment); setting a size resets the context's state.
    if (this.canvas.width < cw || this.canvas.height < ch) {
      this.canvas.width = Math.max(cw, this.canvas.width);
      this.canvas.height = Math.max(ch, this.canvas.height);
    }
    this.ctx ??= this.canvas.getContext('2d', { alpha: false }) as CanvasRenderingContext2D | null;
    const ctx = this.ctx;
    if (!ctx) return false;
    this.usedW = cw;
    this.usedH = ch;
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.beginPath();
    ctx.rect(0, 0, cw, ch);
    ctx.clip();
    const c = this.transform;
    c.a = m.a;
    c.b = m.b;
    c.c = m.c;
    c.d = m.d;
    c.e = m.e + margin;
    c.f = m.f + margin;
    this.cam.scale = k;
    // The world box of the cache (north-up: x = (px − e)/k, y = (f − py)/k).
    const b = this.bounds;
    b.xMin = -c.e / k;
    b.xMax = (cw - c.e) / k;
    b.yMin = (c.f - ch) / k;
    b.yMax = c.f / k;
    this.world.draw(ctx, this.cam, b);
    ctx.setTransform(c.a, c.b, c.c, c.d, c.e, c.f);
    skids.draw(ctx, timeS, widthM);
    ctx.restore();
    this.k = k;
    this.viewW = W;
    this.viewH = H;
    this.widthM = widthM;
    this.generation = skids.generation;
    this.epoch = epoch;
    this.added = skids.added;
    this.redraws++;
    return true;
  }
}
