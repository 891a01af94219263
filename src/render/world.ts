/**
 * The ground the car drives on: a grass field with a metre grid (so that motion shows at any
 * zoom), an oval circuit with kerbs, a start/finish line at the origin and two sector lines
 * (the timing lines of src/sim/circuit.ts), a slalom and a skid pad of cones. It is scenery only: the physics has no collisions, the car drives through cones.
 *
 * Everything is in world metres and drawn under the camera's world transform; the paths are
 * built once.
 */
import { FINISH_LINE, TIMING_LINES, TRACK } from '../sim/circuit';
import type { Camera } from './camera';

/** Circuit: two straights along x joined by half circles (the geometry is src/sim/circuit.ts). */
export { TRACK };

/** Cone positions, m (x, y interleaved): a slalom inside the oval and a skid pad south of it. */
export const CONES: Float64Array = (() => {
  const pts: number[] = [];
  // Slalom on the infield's centre line: 12 m apart, offset alternately.
  for (let i = 0; i <= 12; i++) pts.push(-72 + 12 * i, TRACK.bendRadiusM + (i % 2 ? 2 : -2));
  // Skid pad: a ring of radius 20 m around (0, −55), every 15°.
  for (let i = 0; i < 24; i++) {
    const a = (i * Math.PI) / 12;
    pts.push(20 * Math.cos(a), -55 + 20 * Math.sin(a));
  }
  return Float64Array.from(pts);
})();

const COLORS = {
  grass: '#34432f',
  gridMinor: 'rgba(255,255,255,0.06)',
  gridMajor: 'rgba(255,255,255,0.13)',
  gridHundred: 'rgba(255,255,255,0.22)',
  asphalt: '#4a4e55',
  edge: '#e8e8e8',
  kerbA: '#c8302c',
  kerbB: '#f2f2f2',
  cone: '#ff7a1a',
  coneBase: '#2a2a2a',
  startA: '#f5f5f5',
  startB: '#1b1b1b',
  sector: '#ffd23f',
} as const;

const KERB_DASH = [2, 2];
const NO_DASH: number[] = [];

/** The part of the world the canvas shows: an axis-aligned box round it, m. */
export interface ViewBounds {
  xMin: number;
  xMax: number;
  yMin: number;
  yMax: number;
}

/** Appends the stadium at distance `rho` from the bend centres (the centre line at r). */
function stadium(p: Path2D, rho: number): void {
  const { halfStraightM: h, bendRadiusM: r } = TRACK;
  p.moveTo(-h, r - rho);
  p.lineTo(h, r - rho);
  p.arc(h, r, rho, -Math.PI / 2, Math.PI / 2, false);
  p.lineTo(-h, r + rho);
  p.arc(-h, r, rho, Math.PI / 2, (3 * Math.PI) / 2, false);
  p.closePath();
}

/** Appends the two bends at distance `rho` from their centres. */
function bends(p: Path2D, rho: number): void {
  const { halfStraightM: h, bendRadiusM: r } = TRACK;
  p.moveTo(h, r - rho);
  p.arc(h, r, rho, -Math.PI / 2, Math.PI / 2, false);
  p.moveTo(-h, r + rho);
  p.arc(-h, r, rho, Math.PI / 2, (3 * Math.PI) / 2, false);
}

/**
 * The ground: builds its paths once, draws every frame. Drawing is raster work on the main
 * thread (a software canvas), so every pass counts: one wide stroke for the asphalt, thin
 * strokes for the lines and kerbs, the grid only inside the view.
 */
export class World {
  private readonly asphalt = new Path2D();
  private readonly edges = new Path2D();
  private readonly kerbs = new Path2D();
  private readonly startWhite = new Path2D();
  private readonly startBlack = new Path2D();
  private readonly sectorLines = new Path2D();

  constructor() {
    const { bendRadiusM: r, widthM: w } = TRACK;
    stadium(this.asphalt, r);
    stadium(this.edges, r + w / 2 - 0.25);
    stadium(this.edges, r - w / 2 + 0.25);
    bends(this.kerbs, r + w / 2 + 0.4);
    bends(this.kerbs, r - w / 2 - 0.4);
    // Start line: a chequer of 1 m squares two deep across the track at x = 0.
    for (let i = 0; i < Math.round(w); i++) {
      for (let j = 0; j < 2; j++) {
        ((i + j) % 2 ? this.startWhite : this.startBlack).rect(-1 + j, -w / 2 + i, 1, 1);
      }
    }
    // Sector lines: a 0.6 m band across the asphalt at each timing line but the finish.
    for (let k = 0; k < TIMING_LINES.length; k++) {
      if (k === FINISH_LINE) continue;
      const l = TIMING_LINES[k]!;
      const nx = -l.ty * (w / 2);
      const ny = l.tx * (w / 2);
      const ax = l.tx * 0.3;
      const ay = l.ty * 0.3;
      this.sectorLines.moveTo(l.xM - nx - ax, l.yM - ny - ay);
      this.sectorLines.lineTo(l.xM + nx - ax, l.yM + ny - ay);
      this.sectorLines.lineTo(l.xM + nx + ax, l.yM + ny + ay);
      this.sectorLines.lineTo(l.xM - nx + ax, l.yM - ny + ay);
      this.sectorLines.closePath();
    }
  }

  /**
   * Draws the ground. The context must carry the camera's world transform; `view` bounds
   * what the canvas shows.
   */
  draw(
    ctx: CanvasRenderingContext2D,
    cam: Pick<Camera, 'scale' | 'world'>,
    view: Readonly<ViewBounds>,
  ): void {
    const k = cam.scale;
    const m = cam.world;
    // Grass: the whole canvas in device pixels (no anti-aliased edges to raster).
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = COLORS.grass;
    ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
    ctx.setTransform(m.a, m.b, m.c, m.d, m.e, m.f);

    const w = TRACK.widthM;
    ctx.lineJoin = 'round';
    ctx.lineCap = 'butt';
    ctx.strokeStyle = COLORS.asphalt;
    ctx.lineWidth = w;
    ctx.stroke(this.asphalt);
    ctx.lineWidth = 0.8;
    ctx.strokeStyle = COLORS.kerbB;
    ctx.stroke(this.kerbs);
    ctx.strokeStyle = COLORS.kerbA;
    ctx.setLineDash(KERB_DASH);
    ctx.stroke(this.kerbs);
    ctx.setLineDash(NO_DASH);
    ctx.strokeStyle = COLORS.edge;
    ctx.lineWidth = 0.2;
    ctx.stroke(this.edges);
    ctx.fillStyle = COLORS.sector;
    ctx.fill(this.sectorLines);
    if (view.xMin < 1 && view.xMax > -1 && view.yMin < w && view.yMax > -w) {
      ctx.fillStyle = COLORS.startA;
      ctx.fill(this.startWhite);
      ctx.fillStyle = COLORS.startB;
      ctx.fill(this.startBlack);
    }

    // Grid lines, each spacing only when at least 8 device pixels apart.
    ctx.lineWidth = 1 / k;
    if (k >= 8) this.gridLines(ctx, view, 1, COLORS.gridMinor);
    if (k * 10 >= 8) this.gridLines(ctx, view, 10, COLORS.gridMajor);
    this.gridLines(ctx, view, 100, COLORS.gridHundred);
    drawCones(ctx, CONES, view, k);
  }

  private gridLines(
    ctx: CanvasRenderingContext2D,
    v: Readonly<ViewBounds>,
    spacing: number,
    color: string,
  ): void {
    const x0 = Math.ceil(v.xMin / spacing) * spacing;
    const y0 = Math.ceil(v.yMin / spacing) * spacing;
    ctx.beginPath();
    for (let x = x0; x <= v.xMax; x += spacing) {
      ctx.moveTo(x, v.yMin);
      ctx.lineTo(x, v.yMax);
    }
    for (let y = y0; y <= v.yMax; y += spacing) {
      ctx.moveTo(v.xMin, y);
      ctx.lineTo(v.xMax, y);
    }
    ctx.strokeStyle = color;
    ctx.stroke();
  }
}

/**
 * Draws cones at `cones` (m, x and y interleaved) that lie in `v`: a dark base and an orange
 * top, the base alone below ~1.5 px (`pxPerM` device pixels per metre), one path per pass.
 * Allocates nothing. The world's own cones and the lab's (./cone-layer.ts) are drawn by it.
 */
export function drawCones(
  ctx: CanvasRenderingContext2D,
  cones: Float64Array,
  v: Readonly<ViewBounds>,
  pxPerM: number,
): void {
  const n = cones.length / 2;
  if (n === 0) return;
  const detailed = pxPerM * 0.3 >= 1.5;
  for (let pass = 0; pass < (detailed ? 2 : 1); pass++) {
    const r = pass === 0 ? 0.22 : 0.16;
    ctx.fillStyle = pass === 0 ? COLORS.coneBase : COLORS.cone;
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      const x = cones[2 * i]!;
      const y = cones[2 * i + 1]!;
      if (x < v.xMin - 1 || x > v.xMax + 1 || y < v.yMin - 1 || y > v.yMax + 1) continue;
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.fill();
  }
}
