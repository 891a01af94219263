/**
 * Draws one frame of the sandbox on a 2-D canvas: ground and skid marks (from a cache in
 * north-up mode, ./ground-cache.ts), car, smoke, debug overlay (world space, metres), then
 * the HUD (screen space, CSS pixels).
 *
 * The canvas's backing store is sized in device pixels (CSS size × devicePixelRatio), so the
 * view is crisp on high-DPI screens; `resize` is called by the owner when the element's size
 * or the pixel ratio changes, never per frame. `setRenderScale` draws at a fraction of that
 * (dynamic resolution, ./render-scale.ts), which the browser scales up to the element.
 */
import type { CarState } from 'car-physics-engine';
import type { CarConfig } from 'car-physics-engine/model';
import { Camera } from './camera';
import { type CarPose, CarView, carDims } from './car-view';
import { type DebugFrameInfo, DebugOverlay } from './debug-overlay';
import { GroundCache, snapCamera } from './ground-cache';
import { type CanvasFactory, Hud, type HudInfo } from './hud';
import { SkidMarks } from './skid-marks';
import { Smoke } from './smoke';
import type { ViewLayer } from './view-layer';
import { type ViewBounds, World } from './world';

/** What one frame draws. */
export interface RenderFrame {
  state: CarState;
  cfg: CarConfig;
  /** The pose to draw, interpolated between the last two steps. */
  pose: CarPose;
  /** Simulated time advanced since the last frame, s (0 while paused). */
  simDtS: number;
  hud: HudInfo;
  debug: boolean;
  debugInfo: DebugFrameInfo;
}

/** The canvas renderer. */
export class Renderer {
  readonly camera = new Camera();
  readonly skids = new SkidMarks();
  readonly smoke = new Smoke();
  readonly car = new CarView();
  private readonly world = new World();
  private readonly ground: GroundCache;
  /**
   * Whether the ground is drawn from its cache (./ground-cache.ts) in north-up mode; off, it
   * is drawn anew every frame, as in rotating mode. The same picture either way.
   */
  groundCache = true;
  /** Times the cached ground was drawn anew. */
  get groundRedraws(): number {
    return this.ground.redraws;
  }
  private readonly hud: Hud;
  private readonly debug = new DebugOverlay();
  private readonly ctx: CanvasRenderingContext2D;
  private cssW = 1;
  private cssH = 1;
  /** Device pixels per CSS pixel drawn: the display's ratio × the render scale. */
  private dpr = 1;
  private baseDpr = 1;
  private scale = 1;
  private devW: number | undefined;
  private devH: number | undefined;
  private readonly view: ViewBounds = { xMin: 0, xMax: 0, yMin: 0, yMax: 0 };
  private readonly corner = { x: 0, y: 0 };
  /** Simulated time of the effects (skid marks and smoke fade with it), s. */
  private effectsTimeS = 0;
  /** Frames drawn. */
  framesDrawn = 0;
  private readonly layers: ViewLayer[] = [];

  constructor(
    private readonly canvas: HTMLCanvasElement,
    createCanvas?: CanvasFactory,
  ) {
    // Desynchronized: the view is redrawn whole every frame, so it can skip the compositor's
    // copy of the canvas into its layer (in software compositing that copy was about a third
    // of the main thread's time at 4× CPU throttling, see bench/browser-bench.ts).
    const ctx = canvas.getContext('2d', { alpha: false, desynchronized: true });
    if (!ctx) throw new Error('This browser has no 2-D canvas.');
    this.ctx = ctx;
    const doc = canvas.ownerDocument;
    const create: CanvasFactory =
      createCanvas ??
      ((w, h) => {
        const c = doc.createElement('canvas');
        c.width = w;
        c.height = h;
        return c;
      });
    this.hud = new Hud(create);
    this.ground = new GroundCache(create(1, 1), this.world);
  }

  /** CSS size of the view, px. */
  get widthCss(): number {
    return this.cssW;
  }
  get heightCss(): number {
    return this.cssH;
  }
  get devicePixelRatio(): number {
    return this.dpr;
  }

  /**
   * Adds a layer that features outside the renderer draw into (./view-layer.ts); returns the
   * function that removes it.
   */
  addLayer(layer: ViewLayer): () => void {
    this.layers.push(layer);
    return () => {
      const i = this.layers.indexOf(layer);
      if (i >= 0) this.layers.splice(i, 1);
    };
  }

  /** Keeps `px` CSS pixels at the top of the view free of the HUD (a bar laid over it). */
  setHudTopInset(px: number): void {
    this.hud.topInsetCss = Number.isFinite(px) && px > 0 ? Math.ceil(px) : 0;
  }

  /** The HUD's parts and chips as last drawn (CSS px from the canvas's top left). */
  get hudLayout(): Pick<Hud, 'parts' | 'chipRects' | 'aidChipStates'> {
    return this.hud;
  }

  /**
   * Sets the drawing size: `cssW` × `cssH` CSS pixels at `dpr`. The backing store becomes
   * `devW` × `devH` device pixels (default: the CSS size × dpr, rounded), times the render
   * scale.
   */
  resize(cssW: number, cssH: number, dpr: number, devW?: number, devH?: number): void {
    this.cssW = Math.max(1, cssW);
    this.cssH = Math.max(1, cssH);
    this.baseDpr = dpr > 0 ? dpr : 1;
    this.devW = devW;
    this.devH = devH;
    this.fitBackingStore();
  }

  /** The backing store's size at full resolution (render scale 1), device px. */
  get fullResolutionPx(): { width: number; height: number } {
    return {
      width: Math.max(1, Math.round(this.devW ?? this.cssW * this.baseDpr)),
      height: Math.max(1, Math.round(this.devH ?? this.cssH * this.baseDpr)),
    };
  }

  /** The fraction of the full resolution the view is drawn at, (0, 1] (./render-scale.ts). */
  get renderScale(): number {
    return this.scale;
  }

  /** Draws at `scale` × the full resolution from the next frame on, (0, 1]. */
  setRenderScale(scale: number): void {
    const s = Math.min(1, Math.max(0.25, scale));
    if (s === this.scale) return;
    this.scale = s;
    this.fitBackingStore();
  }

  private fitBackingStore(): void {
    const s = this.scale;
    this.dpr = this.baseDpr * s;
    const w = Math.max(1, Math.round(s === 1 && this.devW ? this.devW : this.cssW * this.dpr));
    const h = Math.max(1, Math.round(s === 1 && this.devH ? this.devH : this.cssH * this.dpr));
    if (this.canvas.width !== w) this.canvas.width = w;
    if (this.canvas.height !== h) this.canvas.height = h;
  }

  /** The world box round the canvas's four corners (exact in north-up, a box when rotated). */
  private viewBounds(W: number, H: number): void {
    const v = this.view;
    const p = this.corner;
    v.xMin = v.yMin = Infinity;
    v.xMax = v.yMax = -Infinity;
    for (let i = 0; i < 4; i++) {
      this.camera.toWorld(i & 1 ? W : 0, i & 2 ? H : 0, p);
      if (p.x < v.xMin) v.xMin = p.x;
      if (p.x > v.xMax) v.xMax = p.x;
      if (p.y < v.yMin) v.yMin = p.y;
      if (p.y > v.yMax) v.yMax = p.y;
    }
  }

  /** Draws a frame. */
  draw(f: RenderFrame): void {
    const ctx = this.ctx;
    const W = this.canvas.width;
    const H = this.canvas.height;
    const cam = this.camera;
    const s = f.state;

    if (f.simDtS > 0) {
      this.effectsTimeS += f.simDtS;
      this.skids.update(s, f.cfg, this.effectsTimeS);
      this.car.advanceWheels(s, f.simDtS);
    }
    this.smoke.update(s, f.cfg, this.effectsTimeS, f.simDtS);

    cam.update(f.pose.xM, f.pose.yM, f.pose.headingRad, W, H, this.dpr);
    // North-up, the view moves by whole pixels, so that the ground's cache copies exactly.
    snapCamera(cam);
    const m = cam.world;
    const k = cam.scale;
    this.viewBounds(W, H);
    const tyreM = carDims(f.cfg).tyreWidthM;
    const cached =
      this.groundCache &&
      cam.rotationRad === 0 &&
      this.ground.draw(ctx, cam, W, H, this.skids, this.effectsTimeS, tyreM);
    ctx.setTransform(m.a, m.b, m.c, m.d, m.e, m.f);
    if (!cached) {
      this.world.draw(ctx, cam, this.view);
      this.skids.draw(ctx, this.effectsTimeS, tyreM);
    }
    const layers = this.layers;
    for (let i = 0; i < layers.length; i++) layers[i]!.drawWorld?.(ctx, this.view, k);
    if (layers.length > 0) ctx.setTransform(m.a, m.b, m.c, m.d, m.e, m.f);
    this.car.draw(ctx, s, f.cfg, f.pose);
    this.smoke.draw(ctx, this.effectsTimeS);
    if (f.debug) this.debug.drawWorld(ctx, s, f.cfg, f.pose, 1 / k);

    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    for (let i = 0; i < layers.length; i++) layers[i]!.drawScreen?.(ctx, cam, this.dpr);
    this.hud.draw(ctx, f.hud, this.cssW, this.cssH, this.dpr);
    if (f.debug) {
      this.debug.drawPanel(
        ctx,
        s,
        f.debugInfo,
        this.cssW,
        Math.max(64, this.hud.chipsBottomCss + 6),
      );
    }
    this.framesDrawn++;
  }
}
