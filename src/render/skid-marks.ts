/**
 * Skid marks: a segment is laid behind every tyre that slides (grip demand over 1: the tyre
 * wants more than μ·W) or spins or locks (|slip ratio| over a threshold). Segments live in a
 * fixed ring buffer, so memory is bounded: when it is full the oldest mark is overwritten, and
 * marks fade out over `lifeS` seconds of simulated time and are then dropped.
 *
 * Segments are appended in time order, so their age falls along the ring: the draw walks it
 * oldest first, once per wheel, joining each wheel's consecutive segments into polylines, and
 * strokes one path per wheel and fade level: a few dozen strokes for thousands of segments.
 */
import type { CarState } from 'car-physics-engine';
import { type CarConfig, WHEEL_COUNT } from 'car-physics-engine/model';

/** Floats per segment: x0, y0, x1, y1 (m), birth time (s), wheel index. */
const STRIDE = 6;
/** Fade levels (strokes per draw). */
const LEVELS = 8;
const LEVEL_STYLE: readonly string[] = Array.from(
  { length: LEVELS + 1 },
  (_, i) => `rgba(18,18,18,${((0.55 * i) / LEVELS).toFixed(3)})`,
);

/** Options of the skid marks. */
export interface SkidOptions {
  /** Ring capacity, segments. Default 6000. */
  capacity: number;
  /** Fade-out time, s of simulated time. Default 25. */
  lifeS: number;
  /** Grip demand above which a tyre marks (1 = at the friction limit). Default 1.02. */
  demandThreshold: number;
  /** |slip ratio| above which a tyre marks (wheelspin, lock-up). Default 0.25. */
  slipThreshold: number;
  /** Shortest segment, m (shorter moves are merged into the next one). Default 0.15. */
  minSegmentM: number;
  /** Longer moves are a jump (reset), not a mark, m. Default 4. */
  maxSegmentM: number;
}

/** Default skid-mark options. */
export const DEFAULT_SKID_OPTIONS: Readonly<SkidOptions> = {
  capacity: 6000,
  lifeS: 25,
  demandThreshold: 1.02,
  slipThreshold: 0.25,
  minSegmentM: 0.15,
  maxSegmentM: 4,
};

/** World position of wheel `k` of a car at (x, y) heading `h`, written to `out`. */
export function wheelWorld(
  cfg: CarConfig,
  k: number,
  x: number,
  y: number,
  h: number,
  out: { x: number; y: number },
): void {
  const co = Math.cos(h);
  const si = Math.sin(h);
  const bx = cfg.wheelXM[k]!;
  const by = cfg.wheelYM[k]!;
  out.x = x + bx * co - by * si;
  out.y = y + bx * si + by * co;
}

/** Whether wheel `k` slides or spins enough to leave a mark. */
export function isMarking(s: CarState, k: number, o: Readonly<SkidOptions>): boolean {
  return s.gripDemand[k]! > o.demandThreshold || Math.abs(s.slipRatio[k]!) > o.slipThreshold;
}

const scratch = { x: 0, y: 0 };

/** The skid-mark ring buffer. */
export class SkidMarks {
  readonly options: Readonly<SkidOptions>;
  private readonly data: Float64Array;
  /** Index of the oldest segment. */
  private tail = 0;
  private countValue = 0;
  private addedValue = 0;
  private generationValue = 0;
  private readonly lastX = new Float64Array(WHEEL_COUNT);
  private readonly lastY = new Float64Array(WHEEL_COUNT);
  private readonly lastOn = new Uint8Array(WHEEL_COUNT);

  constructor(options: Partial<SkidOptions> = {}) {
    this.options = { ...DEFAULT_SKID_OPTIONS, ...options };
    this.data = new Float64Array(this.options.capacity * STRIDE);
  }

  /** Segments stored now (at most `options.capacity`). */
  get count(): number {
    return this.countValue;
  }

  /** Segments added since the marks were made (a running count; `clear` keeps it). */
  get added(): number {
    return this.addedValue;
  }

  /** How long the marks keep one fade level, s of simulated time. */
  get fadeStepS(): number {
    return this.options.lifeS / LEVELS;
  }

  /** Counts the `clear`s: a drawing of the marks made before one is out of date. */
  get generation(): number {
    return this.generationValue;
  }

  /** The fade level of a segment born at `birthS`, at `timeS` (1 faintest … LEVELS). */
  private level(timeS: number, birthS: number): number {
    const lv = Math.ceil((1 - (timeS - birthS) / this.options.lifeS) * LEVELS);
    return lv < 1 ? 1 : lv > LEVELS ? LEVELS : lv;
  }

  /** Removes every mark. */
  clear(): void {
    this.tail = 0;
    this.countValue = 0;
    this.lastOn.fill(0);
    this.generationValue++;
  }

  /** Forgets where the tyres were (after a reset: no mark joins the old and new place). */
  breakTrails(): void {
    this.lastOn.fill(0);
  }

  /** Appends a segment of wheel `wheel` born at `timeS`, overwriting the oldest when full. */
  add(x0: number, y0: number, x1: number, y1: number, timeS: number, wheel = 0): void {
    const cap = this.options.capacity;
    let i: number;
    if (this.countValue < cap) {
      i = (this.tail + this.countValue) % cap;
      this.countValue++;
    } else {
      i = this.tail;
      this.tail = (this.tail + 1) % cap;
    }
    const d = this.data;
    const o = i * STRIDE;
    d[o] = x0;
    d[o + 1] = y0;
    d[o + 2] = x1;
    d[o + 3] = y1;
    d[o + 4] = timeS;
    d[o + 5] = wheel;
    this.addedValue++;
  }

  /** Lays marks for the car's current state at time `timeS` (call once per frame). */
  update(s: CarState, cfg: CarConfig, timeS: number): void {
    const o = this.options;
    for (let k = 0; k < WHEEL_COUNT; k++) {
      wheelWorld(cfg, k, s.xM, s.yM, s.headingRad, scratch);
      if (!isMarking(s, k, o)) {
        this.lastOn[k] = 0;
        continue;
      }
      if (!this.lastOn[k]) {
        this.lastOn[k] = 1;
        this.lastX[k] = scratch.x;
        this.lastY[k] = scratch.y;
        continue;
      }
      const dx = scratch.x - this.lastX[k]!;
      const dy = scratch.y - this.lastY[k]!;
      const d2 = dx * dx + dy * dy;
      if (d2 < o.minSegmentM * o.minSegmentM) continue;
      if (d2 <= o.maxSegmentM * o.maxSegmentM) {
        this.add(this.lastX[k]!, this.lastY[k]!, scratch.x, scratch.y, timeS, k);
      }
      this.lastX[k] = scratch.x;
      this.lastY[k] = scratch.y;
    }
    this.expire(timeS);
  }

  /** Drops the segments older than `lifeS` at `timeS`. */
  expire(timeS: number): void {
    const cap = this.options.capacity;
    const life = this.options.lifeS;
    while (this.countValue > 0 && timeS - this.data[this.tail * STRIDE + 4]! >= life) {
      this.tail = (this.tail + 1) % cap;
      this.countValue--;
    }
  }

  /**
   * Draws the marks at `timeS` with a tyre `widthM` wide. The context carries the world
   * transform.
   */
  draw(ctx: CanvasRenderingContext2D, timeS: number, widthM: number): void {
    const n = this.countValue;
    if (n === 0) return;
    const cap = this.options.capacity;
    const d = this.data;
    ctx.lineWidth = widthM;
    ctx.lineCap = 'butt';
    ctx.lineJoin = 'round';
    for (let k = 0; k < WHEEL_COUNT; k++) {
      let level = -1;
      let lastX = Number.NaN;
      let lastY = Number.NaN;
      for (let j = 0; j < n; j++) {
        const o = ((this.tail + j) % cap) * STRIDE;
        if (d[o + 5] !== k) continue;
        const lv = this.level(timeS, d[o + 4]!);
        const x0 = d[o]!;
        const y0 = d[o + 1]!;
        if (lv !== level) {
          if (level >= 0) ctx.stroke();
          ctx.strokeStyle = LEVEL_STYLE[lv]!;
          ctx.beginPath();
          level = lv;
          ctx.moveTo(x0, y0);
        } else if (x0 !== lastX || y0 !== lastY) {
          ctx.moveTo(x0, y0);
        }
        lastX = d[o + 2]!;
        lastY = d[o + 3]!;
        ctx.lineTo(lastX, lastY);
      }
      if (level >= 0) ctx.stroke();
    }
  }

  /**
   * Draws only the segments added after the first `fromAdded` (the `added` count of an
   * earlier draw), each on its own, over a drawing of the older ones (./ground-cache.ts).
   * The segments' ends meet at angles of a few degrees, so the butt ends leave no gap a
   * pixel could show. The context carries the world transform.
   */
  drawNewest(
    ctx: CanvasRenderingContext2D,
    fromAdded: number,
    timeS: number,
    widthM: number,
  ): void {
    const fresh = Math.min(this.countValue, this.addedValue - fromAdded);
    if (fresh <= 0) return;
    const cap = this.options.capacity;
    const d = this.data;
    ctx.lineWidth = widthM;
    ctx.lineCap = 'butt';
    let level = -1;
    for (let j = this.countValue - fresh; j < this.countValue; j++) {
      const o = ((this.tail + j) % cap) * STRIDE;
      const lv = this.level(timeS, d[o + 4]!);
      if (lv !== level) {
        if (level >= 0) ctx.stroke();
        ctx.strokeStyle = LEVEL_STYLE[lv]!;
        ctx.beginPath();
        level = lv;
      }
      ctx.moveTo(d[o]!, d[o + 1]!);
      ctx.lineTo(d[o + 2]!, d[o + 3]!);
    }
    ctx.stroke();
  }
}
