/**
 * The G–G diagram: the car's longitudinal acceleration against its lateral acceleration, in g,
 * the last few seconds as a fading trail and the latest sample as a dot, inside the circle the
 * tyres can hold, μ·g (how much of the grip the driver uses). A plain square canvas.
 *
 * Data: the recorder's `accelLong` and `accelLat` channels (the body-frame acceleration of the
 * CG, docs/cli.md, channels), read in place from its ring. Axes: lateral g
 * across, rightward to the right (so a left turn, accelLat > 0, plots to the left, as it looks
 * from the driver's seat), longitudinal g up (accelerating up, braking down); both to the
 * telemetry's acceleration range (μ + 0.3 g rounded up to a half g, at least 1 g).
 *
 * The circle: with the lecture's tyre, tyres.frictionCoefficient (every wheel grips up to
 * μ·W, so the car up to μ·g); with the Magic Formula tyre, its peak factor μ(F_z) at the
 * static loads (the curve's peak is D = μ(F_z)·F_z, docs/model.md#the-magic-formula-tyre),
 * weighted by the
 * axles' static loads, so that load sensitivity shows as a smaller circle.
 *
 * Drawing is throttled (`redrawHz`, 15 by default, once per new data) and allocates nothing:
 * the trail is drawn as TRAIL_BANDS paths, older ones fainter; labels are built on a
 * parameter change.
 */
import { type CarParams, channelIndex } from 'car-physics-engine';
import { GRAVITY_MPS2, loadSensitiveMu } from 'car-physics-engine/model';
import { MAX_PIXEL_RATIO } from '../render/canvas-fit';
import { TIME_CHANNEL, type TelemetryRecorder } from './recorder';
import { chartReference } from './reference';
import { OnScreen } from './on-screen';

const LONG = channelIndex('accelLong');
const LAT = channelIndex('accelLat');
/** The trail is drawn in this many bands of age, the oldest faintest. */
const TRAIL_BANDS = 6;

/** Options of the diagram. */
export interface GgOptions {
  /** The setup (the circle and the range). */
  params: Readonly<CarParams>;
  /** Seconds of trail, s. Default 3. Range [0.5, 30]. */
  trailS?: number;
  /** Most redraws a second, Hz. Default 15. Range [5, 30]. */
  redrawHz?: number;
  /** Side of the square when the container has no width yet, CSS px. Default 220. */
  fallbackSizePx?: number;
  /** Largest side, CSS px. Default 260. */
  maxSizePx?: number;
}

/**
 * The grip circle's radius for a setup, g: μ (lecture tyre), or the Magic Formula tyre's peak
 * factor at the static wheel loads, weighted by the axle loads.
 */
export function gripCircleG(p: Readonly<CarParams>): number {
  const t = p.tyres;
  if (p.model.tyre !== 'magicFormula') return t.frictionCoefficient;
  const { massKg, cgToFrontAxleM: b, cgToRearAxleM: c } = p.chassis;
  const w = massKg * GRAVITY_MPS2;
  const front = (c / (b + c)) * w;
  const rear = (b / (b + c)) * w;
  const mu = (load: number): number =>
    loadSensitiveMu(t.frictionCoefficient, t.loadSensitivity, t.nominalLoadN, load);
  return (front * mu(front / 2) + rear * mu(rear / 2)) / w;
}

/** The G–G diagram of a recorder's samples. */
export class GgDiagram {
  /** The figure (caption and canvas), in the charts' grid. */
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D | null;
  private readonly trailS: number;
  private readonly minIntervalMs: number;
  private readonly fallbackPx: number;
  private readonly maxPx: number;
  private readonly resizeObserver: ResizeObserver | null;
  private circleGValue = 1;
  private rangeGValue = 1;
  private tickLabels: string[] = [];
  private ticks: number[] = [];
  private sizeCss = 0;
  private dpr = 1;
  private lastDrawMs = -Infinity;
  private drawnVersion = -1;
  private dirty = true;
  private trailCount = 0;
  private redrawCountValue = 0;
  private readonly onScreen = new OnScreen(globalThis.window ?? null, () => (this.dirty = true));
  /** The latest sample drawn: lateral and longitudinal acceleration, g (NaN before one). */
  readonly latest = { latG: NaN, longG: NaN };

  constructor(
    container: HTMLElement,
    readonly recorder: TelemetryRecorder,
    opts: GgOptions,
  ) {
    const d = container.ownerDocument;
    this.trailS = Math.min(30, Math.max(0.5, opts.trailS ?? 3));
    this.minIntervalMs = (1000 / Math.min(30, Math.max(5, opts.redrawHz ?? 15))) * 0.9;
    this.fallbackPx = opts.fallbackSizePx ?? 220;
    this.maxPx = opts.maxSizePx ?? 260;
    const figure = d.createElement('figure');
    // Not a `.tm-chart` (those are the uPlot charts, with their toggles); styled alike here.
    figure.className = 'tm-gg';
    figure.style.margin = '0';
    figure.dataset.gg = '';
    const cap = d.createElement('figcaption');
    cap.textContent = 'G–G diagram: longitudinal against lateral acceleration (g)';
    this.canvas = d.createElement('canvas');
    this.canvas.className = 'tm-gg-canvas';
    this.canvas.style.display = 'block';
    this.canvas.setAttribute('role', 'img');
    figure.append(cap, this.canvas);
    this.element = figure;
    // In the charts' grid when there is one (after the charts), else at the container's end.
    (container.querySelector('.tm-charts') ?? container).appendChild(figure);
    this.ctx = this.canvas.getContext('2d');
    this.setParams(opts.params);
    const RO = d.defaultView?.ResizeObserver;
    this.resizeObserver = RO ? new RO(() => this.resize()) : null;
    this.resizeObserver?.observe(figure);
    this.onScreen.watch(figure);
    this.resize();
  }

  /** The grip circle's radius, g. */
  get circleG(): number {
    return this.circleGValue;
  }
  /** Half the side of the plotted square, g. */
  get rangeG(): number {
    return this.rangeGValue;
  }
  /** Samples in the trail last drawn. */
  get trailLength(): number {
    return this.trailCount;
  }
  /** Redraws so far. */
  get redrawCount(): number {
    return this.redrawCountValue;
  }

  /** Follows a new setup: the circle, the range, the labels; redraws. */
  setParams(p: Readonly<CarParams>): void {
    this.circleGValue = gripCircleG(p);
    this.rangeGValue = chartReference(p as CarParams).accelRangeG;
    const ticks: number[] = [];
    for (let g = 0.5; g <= this.rangeGValue + 1e-9; g += 0.5) ticks.push(g);
    this.ticks = ticks;
    this.tickLabels = ticks.map((g) => g.toFixed(1));
    this.canvas.setAttribute(
      'aria-label',
      `G–G diagram: the last ${this.trailS} s of acceleration inside the grip circle of ${this.circleGValue.toFixed(2)} g`,
    );
    this.dirty = true;
    this.redraw();
  }

  /**
   * Call once per animation frame: redraws if at least 1/(redrawHz × rate) s has passed and
   * there are new samples (or the setup or the size changed). `rate` in (0, 1] is the share
   * of the redraw rate the page affords now (default 1). Returns true if it drew.
   */
  frame(nowMs: number, rate = 1): boolean {
    if (nowMs - this.lastDrawMs < this.minIntervalMs / (rate > 0 && rate <= 1 ? rate : 1))
      return false;
    // Scrolled out of sight: drawn again when it comes back (./on-screen.ts).
    if (!this.onScreen.has(this.element)) return false;
    if (!this.dirty && this.recorder.version === this.drawnVersion) return false;
    this.lastDrawMs = nowMs;
    this.redraw();
    return true;
  }

  /** Draws now. */
  redraw(): void {
    this.drawnVersion = this.recorder.version;
    this.dirty = false;
    this.redrawCountValue++;
    const ctx = this.ctx;
    const size = this.sizeCss;
    if (!ctx || size <= 0) return;
    const dpr = this.dpr;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, size, size);
    const pad = 22;
    const half = (size - 2 * pad) / 2;
    const cx = size / 2;
    const cy = size / 2;
    const k = half / this.rangeGValue;
    // Grid: the axes and a ring every 0.5 g, labelled along the axes.
    ctx.lineWidth = 1;
    ctx.strokeStyle = 'rgba(128,128,128,0.35)';
    ctx.beginPath();
    ctx.moveTo(cx - half, cy);
    ctx.lineTo(cx + half, cy);
    ctx.moveTo(cx, cy - half);
    ctx.lineTo(cx, cy + half);
    for (let i = 0; i < this.ticks.length; i++) {
      const r = this.ticks[i]! * k;
      ctx.moveTo(cx + r, cy);
      ctx.arc(cx, cy, r, 0, 2 * Math.PI);
    }
    ctx.stroke();
    ctx.fillStyle = 'rgba(128,128,128,0.9)';
    ctx.font = '10px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    // Labelled rings, but not the outermost (the axis's end carries "right" there).
    for (let i = 0; i < this.ticks.length; i++) {
      if (this.ticks[i]! > this.rangeGValue - 0.25) break;
      ctx.fillText(this.tickLabels[i]!, cx + this.ticks[i]! * k, cy + 2);
    }
    ctx.textBaseline = 'alphabetic';
    ctx.fillText('accelerating', cx, pad - 8);
    ctx.textBaseline = 'top';
    ctx.fillText('braking', cx, size - pad + 8);
    ctx.save();
    ctx.translate(pad - 8, cy);
    ctx.rotate(-Math.PI / 2);
    ctx.textBaseline = 'middle';
    ctx.fillText('left', 0, 0);
    ctx.restore();
    ctx.save();
    ctx.translate(size - pad + 8, cy);
    ctx.rotate(Math.PI / 2);
    ctx.textBaseline = 'middle';
    ctx.fillText('right', 0, 0);
    ctx.restore();
    // The grip circle.
    ctx.strokeStyle = '#d9822b';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(cx, cy, this.circleGValue * k, 0, 2 * Math.PI);
    ctx.stroke();
    this.drawTrail(ctx, cx, cy, k / GRAVITY_MPS2);
  }

  /** Removes the diagram. */
  destroy(): void {
    this.resizeObserver?.disconnect();
    this.onScreen.disconnect();
    this.element.remove();
  }

  /** Re-reads the size of the figure (square, at most maxSizePx) and redraws. */
  resize(): void {
    const w = this.element.clientWidth || this.fallbackPx;
    const size = Math.max(120, Math.min(this.maxPx, Math.floor(w)));
    const dpr = Math.min(
      MAX_PIXEL_RATIO,
      this.element.ownerDocument.defaultView?.devicePixelRatio || 1,
    );
    if (size === this.sizeCss && dpr === this.dpr) return;
    this.sizeCss = size;
    this.dpr = dpr;
    this.canvas.style.width = `${size}px`;
    this.canvas.style.height = `${size}px`;
    this.canvas.width = Math.round(size * dpr);
    this.canvas.height = Math.round(size * dpr);
    this.dirty = true;
    this.redraw();
  }

  /** The trail, newest last, in bands of age; `k` px per m/s². */
  private drawTrail(ctx: CanvasRenderingContext2D, cx: number, cy: number, k: number): void {
    const ring = this.recorder.ring;
    const n = ring.length;
    this.trailCount = 0;
    if (n === 0) {
      this.latest.latG = NaN;
      this.latest.longG = NaN;
      return;
    }
    const time = ring.columns[TIME_CHANNEL]!;
    const lon = ring.columns[LONG]!;
    const lat = ring.columns[LAT]!;
    const tEnd = time[ring.slot(n - 1)]!;
    const tStart = tEnd - this.trailS;
    let first = n - 1;
    while (first > 0 && time[ring.slot(first - 1)]! >= tStart) first--;
    this.trailCount = n - first;
    // One device pixel: a hairline, far cheaper to raster than a wider stroke (chart-options).
    ctx.lineWidth = 1 / this.dpr;
    ctx.lineJoin = 'round';
    ctx.strokeStyle = '#2f7fd8';
    const bandS = this.trailS / TRAIL_BANDS;
    let i = first;
    for (let b = 0; b < TRAIL_BANDS && i < n; b++) {
      const until = tStart + (b + 1) * bandS;
      ctx.globalAlpha = (b + 1) / TRAIL_BANDS;
      ctx.beginPath();
      let p = ring.slot(i);
      ctx.moveTo(cx - lat[p]! * k, cy - lon[p]! * k);
      while (i + 1 < n) {
        p = ring.slot(i + 1);
        ctx.lineTo(cx - lat[p]! * k, cy - lon[p]! * k);
        i++;
        if (time[p]! > until) break;
      }
      ctx.stroke();
      if (i + 1 >= n) break;
    }
    ctx.globalAlpha = 1;
    const last = ring.slot(n - 1);
    this.latest.latG = lat[last]! / GRAVITY_MPS2;
    this.latest.longG = lon[last]! / GRAVITY_MPS2;
    ctx.fillStyle = '#2f7fd8';
    ctx.beginPath();
    ctx.arc(cx - lat[last]! * k, cy - lon[last]! * k, 4, 0, 2 * Math.PI);
    ctx.fill();
  }
}
