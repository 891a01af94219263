/**
 * The camera: which part of the world the canvas shows. World x east, y north (docs/model.md,
 * coordinates); the canvas's y grows downwards, so the world-to-canvas transform flips y.
 *
 * With k = pixels per metre × devicePixelRatio and φ the screen rotation,
 *   canvas = R(φ)·diag(k, −k)·(world − camera) + centre,
 * so a world direction θ (counter-clockwise from east) appears at θ − φ counter-clockwise from
 * the screen's right. North-up uses φ = 0; rotating uses φ = heading − π/2, which puts the
 * car's heading straight up.
 */

/** How the camera turns: fixed north-up, or rotating so that the car always points up. */
export type CameraMode = 'northUp' | 'rotating';

/** Zoom limits, CSS pixels per metre. */
export const MIN_PX_PER_M = 2;
/** Zoom limit, CSS pixels per metre. */
export const MAX_PX_PER_M = 150;
/** Default zoom, CSS pixels per metre. */
export const DEFAULT_PX_PER_M = 16;

/** A pose the camera can follow instead of the driver's car (a lab run being watched). */
export interface CameraFollow {
  /** Position, m. */
  xM: number;
  yM: number;
  /** Heading, rad, counter-clockwise from east (used in rotating mode). */
  headingRad: number;
}

/** A 2-D affine transform in the canvas's (a, b, c, d, e, f) order. */
export interface Affine {
  a: number;
  b: number;
  c: number;
  d: number;
  e: number;
  f: number;
}

/** The camera state and the transform it makes. Allocates nothing per frame. */
export class Camera {
  mode: CameraMode = 'northUp';
  /** Zoom, CSS pixels per metre. */
  pxPerM = DEFAULT_PX_PER_M;
  /** The world point at the focus, m. */
  xM = 0;
  yM = 0;
  /** Screen rotation φ, rad (0 in north-up). */
  rotationRad = 0;
  /**
   * Where the focus sits on the screen, as a fraction of the height below the centre
   * (rotating mode shows more road ahead).
   */
  focusDropRotating = 0.25;
  /**
   * When set, `update` follows this pose instead of the car it is given (its owner moves it
   * each frame; set back to null to follow the car again).
   */
  follow: CameraFollow | null = null;
  /** The world-to-canvas (device pixel) transform of the last `update`. */
  readonly world: Affine = { a: 1, b: 0, c: 0, d: -1, e: 0, f: 0 };

  /** Toggles north-up / rotating. */
  toggleMode(): void {
    this.mode = this.mode === 'northUp' ? 'rotating' : 'northUp';
  }

  /** Multiplies the zoom by `factor`, kept in [MIN_PX_PER_M, MAX_PX_PER_M]. */
  zoomBy(factor: number): void {
    const z = this.pxPerM * factor;
    this.pxPerM = z < MIN_PX_PER_M ? MIN_PX_PER_M : z > MAX_PX_PER_M ? MAX_PX_PER_M : z;
  }

  /**
   * Follows a car at (xM, yM) heading `headingRad` (or `follow`, when set) and rebuilds the
   * transform for a canvas of `widthPx` × `heightPx` device pixels at `dpr` device pixels per
   * CSS pixel.
   */
  update(
    xM: number,
    yM: number,
    headingRad: number,
    widthPx: number,
    heightPx: number,
    dpr: number,
  ): void {
    const f = this.follow;
    if (f) {
      xM = f.xM;
      yM = f.yM;
      headingRad = f.headingRad;
    }
    this.xM = xM;
    this.yM = yM;
    const rotating = this.mode === 'rotating';
    this.rotationRad = rotating ? headingRad - Math.PI / 2 : 0;
    const k = this.pxPerM * dpr;
    const co = Math.cos(this.rotationRad);
    const si = Math.sin(this.rotationRad);
    const m = this.world;
    m.a = k * co;
    m.b = k * si;
    m.c = k * si;
    m.d = -k * co;
    const cx = widthPx / 2;
    const cy = heightPx / 2 + (rotating ? this.focusDropRotating * heightPx : 0);
    m.e = cx - (m.a * xM + m.c * yM);
    m.f = cy - (m.b * xM + m.d * yM);
  }

  /** Device pixels per metre of the last update. */
  get scale(): number {
    return Math.hypot(this.world.a, this.world.b);
  }

  /** Canvas (device pixel) position of a world point, written to `out`. */
  toScreen(xM: number, yM: number, out: { x: number; y: number }): void {
    const m = this.world;
    out.x = m.a * xM + m.c * yM + m.e;
    out.y = m.b * xM + m.d * yM + m.f;
  }

  /** World position of a canvas (device pixel) point, written to `out`. */
  toWorld(xPx: number, yPx: number, out: { x: number; y: number }): void {
    const m = this.world;
    const det = m.a * m.d - m.b * m.c;
    const x = xPx - m.e;
    const y = yPx - m.f;
    out.x = (m.d * x - m.c * y) / det;
    out.y = (-m.b * x + m.a * y) / det;
  }
}
