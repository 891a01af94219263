/**
 * The track map: the whole circuit small, north up, on its own canvas (backing store at the
 * CSS box × devicePixelRatio, ./canvas-fit.ts), with the driver's path of the current and the
 * last lap coloured by speed, the timing lines, and every car as a dot. Cars come from sources
 * registered with `addCars` (the driver, the ghost, and any others such as shadow cars). It is
 * redrawn a few times a second by its owner, not every frame; a redraw allocates nothing
 * beyond what the car sources return.
 */
import { CIRCUIT_BOUNDS, FINISH_LINE, TIMING_LINES, TRACK } from '../sim/circuit';
import type { PoseTrace } from '../sim/pose-trace';
import type { Resizable } from './canvas-fit';

/** A car on the map. */
export interface MapCar {
  /** Position, m. */
  readonly xM: number;
  readonly yM: number;
  /** CSS colour of its dot. */
  readonly colour: string;
}

/** The speed the colour scale tops out at, m/s (180 km/h). */
export const SPEED_SCALE_MAX_MPS = 50;

/** The speed scale's colours, slow to fast (equal bins from 0 to SPEED_SCALE_MAX_MPS). */
export const SPEED_COLOURS: readonly string[] = [
  '#3b4cc0',
  '#4f83e8',
  '#5fb7e6',
  '#6fd6a8',
  '#b5e26a',
  '#f0d44c',
  '#f39a3c',
  '#e0452f',
];

/** The bin of SPEED_COLOURS for a speed, m/s. */
export function speedBin(speedMps: number): number {
  const n = SPEED_COLOURS.length;
  const b = Math.floor((Math.abs(speedMps) / SPEED_SCALE_MAX_MPS) * n);
  return b >= n ? n - 1 : b < 0 || Number.isNaN(b) ? 0 : b;
}

/**
 * The path takes a trace sample (10 ms each) as a point once it is this far from the last
 * point, CSS px: the map is a few hundred pixels wide, so a lap of a few thousand samples
 * draws as a few hundred segments, however long it took.
 */
export const MIN_SEGMENT_PX = 2;
/** Margin round the circuit, m. */
const MARGIN_M = 6;

/** The map (see the file comment). */
export class TrackMap implements Resizable {
  private readonly ctx: CanvasRenderingContext2D | null;
  private readonly sources: (() => readonly MapCar[])[] = [];
  private cssW = 1;
  private cssH = 1;
  private dpr = 1;
  /** Map transform: CSS px per metre and the offset of the world origin, px. */
  private k = 1;
  private ox = 0;
  private oy = 0;
  /** The sample indices of the path being drawn (grown when a longer one comes). */
  private points = new Int32Array(1024);
  /** Redraws so far. */
  draws = 0;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    /** The paths to draw, oldest first (the last lap, then the current one). */
    private readonly paths: () => readonly PoseTrace[],
  ) {
    this.ctx = canvas.getContext('2d');
  }

  /** The height a map `widthCss` wide needs for the circuit, CSS px. */
  static heightFor(widthCss: number): number {
    const b = CIRCUIT_BOUNDS;
    return Math.round(
      (widthCss * (b.yMax - b.yMin + 2 * MARGIN_M)) / (b.xMax - b.xMin + 2 * MARGIN_M),
    );
  }

  /** Adds a source of cars to show; returns the function that removes it. */
  addCars(source: () => readonly MapCar[]): () => void {
    this.sources.push(source);
    return () => {
      const i = this.sources.indexOf(source);
      if (i >= 0) this.sources.splice(i, 1);
    };
  }

  resize(cssW: number, cssH: number, dpr: number, devW?: number, devH?: number): void {
    this.cssW = Math.max(1, cssW);
    this.cssH = Math.max(1, cssH);
    this.dpr = dpr > 0 ? dpr : 1;
    const w = Math.max(1, Math.round(devW ?? this.cssW * this.dpr));
    const h = Math.max(1, Math.round(devH ?? this.cssH * this.dpr));
    if (this.canvas.width !== w) this.canvas.width = w;
    if (this.canvas.height !== h) this.canvas.height = h;
    const b = CIRCUIT_BOUNDS;
    const bw = b.xMax - b.xMin + 2 * MARGIN_M;
    const bh = b.yMax - b.yMin + 2 * MARGIN_M;
    this.k = Math.min(this.cssW / bw, this.cssH / bh);
    // Centred in the canvas.
    this.ox = this.cssW / 2 - ((b.xMin + b.xMax) / 2) * this.k;
    this.oy = this.cssH / 2 + ((b.yMin + b.yMax) / 2) * this.k;
    this.draw();
  }

  /** Map x of world x, CSS px. */
  private mx(xM: number): number {
    return this.ox + xM * this.k;
  }
  /** Map y of world y, CSS px (north up). */
  private my(yM: number): number {
    return this.oy - yM * this.k;
  }

  /** Redraws the whole map. */
  draw(): void {
    const ctx = this.ctx;
    if (!ctx) return;
    this.draws++;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.clearRect(0, 0, this.cssW, this.cssH);
    this.drawCircuit(ctx);
    const paths = this.paths();
    for (let i = 0; i < paths.length; i++) {
      // Older laps fainter.
      ctx.globalAlpha = i === paths.length - 1 ? 1 : 0.45;
      this.drawPath(ctx, paths[i]!);
    }
    ctx.globalAlpha = 1;
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = 'rgba(0, 0, 0, 0.8)';
    for (let s = 0; s < this.sources.length; s++) {
      const cars = this.sources[s]!();
      for (let i = 0; i < cars.length; i++) {
        const c = cars[i]!;
        if (!Number.isFinite(c.xM) || !Number.isFinite(c.yM)) continue;
        ctx.beginPath();
        ctx.arc(this.mx(c.xM), this.my(c.yM), 4, 0, 2 * Math.PI);
        ctx.fillStyle = c.colour;
        ctx.fill();
        ctx.stroke();
      }
    }
  }

  private drawCircuit(ctx: CanvasRenderingContext2D): void {
    const { halfStraightM: h, bendRadiusM: r, widthM: w } = TRACK;
    const k = this.k;
    ctx.beginPath();
    ctx.moveTo(this.mx(-h), this.my(0));
    ctx.lineTo(this.mx(h), this.my(0));
    // North up flips y: the anticlockwise bends of the world are clockwise on the map.
    ctx.arc(this.mx(h), this.my(r), r * k, Math.PI / 2, -Math.PI / 2, true);
    ctx.lineTo(this.mx(-h), this.my(2 * r));
    ctx.arc(this.mx(-h), this.my(r), r * k, -Math.PI / 2, Math.PI / 2, true);
    ctx.closePath();
    ctx.lineJoin = 'round';
    ctx.strokeStyle = '#353a42';
    ctx.lineWidth = Math.max(3, w * k);
    ctx.stroke();
    ctx.lineWidth = 2;
    for (let i = 0; i < TIMING_LINES.length; i++) {
      const l = TIMING_LINES[i]!;
      const nx = -l.ty * (w / 2);
      const ny = l.tx * (w / 2);
      ctx.strokeStyle = i === FINISH_LINE ? '#f5f5f5' : '#ffd23f';
      ctx.beginPath();
      ctx.moveTo(this.mx(l.xM - nx), this.my(l.yM - ny));
      ctx.lineTo(this.mx(l.xM + nx), this.my(l.yM + ny));
      ctx.stroke();
    }
  }

  /**
   * Picks the samples of `t` the path goes through: the first, then each one at least
   * MIN_SEGMENT_PX from the last picked, and the last. Returns their number (in `points`).
   */
  private pickPoints(t: PoseTrace): number {
    const n = t.length;
    if (this.points.length < n) this.points = new Int32Array(Math.max(n, 2 * this.points.length));
    const pts = this.points;
    const min2 = (MIN_SEGMENT_PX / this.k) ** 2;
    let m = 0;
    pts[m++] = 0;
    let lx = t.x(0);
    let ly = t.y(0);
    for (let k = 1; k < n; k++) {
      const x = t.x(k);
      const y = t.y(k);
      if (k < n - 1 && (x - lx) * (x - lx) + (y - ly) * (y - ly) < min2) continue;
      pts[m++] = k;
      lx = x;
      ly = y;
    }
    return m;
  }

  /** The path of one lap, one stroke per speed bin, joined where a bin runs on. */
  private drawPath(ctx: CanvasRenderingContext2D, t: PoseTrace): void {
    if (t.length < 2) return;
    const m = this.pickPoints(t);
    const pts = this.points;
    ctx.lineWidth = 3;
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    for (let b = 0; b < SPEED_COLOURS.length; b++) {
      ctx.beginPath();
      let any = false;
      let joined = false;
      for (let i = 0; i + 1 < m; i++) {
        const k = pts[i]!;
        const j = pts[i + 1]!;
        if (speedBin(0.5 * (t.speed(k) + t.speed(j))) !== b) {
          joined = false;
          continue;
        }
        if (!joined) ctx.moveTo(this.mx(t.x(k)), this.my(t.y(k)));
        ctx.lineTo(this.mx(t.x(j)), this.my(t.y(j)));
        any = joined = true;
      }
      if (!any) continue;
      ctx.strokeStyle = SPEED_COLOURS[b]!;
      ctx.stroke();
    }
  }
}
