/**
 * Tyre smoke on wheelspin and hard slides ("smoke/spinning wheels", the lecture's weight
 * transfer chapter): puffs from a fixed pool, so memory is bounded; when the pool is full the
 * oldest puff is reused. Puffs grow, drift and fade over their life in simulated time.
 */
import type { CarState } from 'car-physics-engine';
import { type CarConfig, WHEEL_COUNT } from 'car-physics-engine/model';
import { wheelWorld } from './skid-marks';

/** Options of the smoke. */
export interface SmokeOptions {
  /** Pool size, puffs. Default 120 (each puff is an alpha-blended disc: raster time). */
  capacity: number;
  /** Life of a puff, s. Default 1.3. */
  lifeS: number;
  /** Puffs per second from one wheel at full spin. Default 30. */
  ratePerS: number;
  /** |slip ratio| where smoke starts. Default 0.3. */
  slipStart: number;
  /** Grip demand where sliding smoke starts. Default 1.25. */
  demandStart: number;
}

/** Default smoke options. */
export const DEFAULT_SMOKE_OPTIONS: Readonly<SmokeOptions> = {
  capacity: 120,
  lifeS: 1.3,
  ratePerS: 30,
  slipStart: 0.3,
  demandStart: 1.25,
};

/** Fade levels of the draw (fills per frame). */
const FADE_LEVELS = 6;

/** Fields per puff: x, y (m), vx, vy (m/s), birth (s), jitter seed in [0, 1). */
const STRIDE = 6;

/** The smoke particle pool. */
export class Smoke {
  readonly options: Readonly<SmokeOptions>;
  private readonly data: Float64Array;
  private readonly alive: Uint8Array;
  private next = 0;
  private aliveCount = 0;
  private readonly owed = new Float64Array(WHEEL_COUNT);
  private seed = 0x2545f491;
  private readonly pos = { x: 0, y: 0 };

  constructor(options: Partial<SmokeOptions> = {}) {
    this.options = { ...DEFAULT_SMOKE_OPTIONS, ...options };
    this.data = new Float64Array(this.options.capacity * STRIDE);
    this.alive = new Uint8Array(this.options.capacity);
  }

  /** Puffs alive now. */
  get count(): number {
    return this.aliveCount;
  }

  clear(): void {
    this.alive.fill(0);
    this.aliveCount = 0;
    this.owed.fill(0);
  }

  /** xorshift32 in [0, 1): jitter without allocation (not the physics: no determinism needed). */
  private rand(): number {
    let x = this.seed;
    x ^= x << 13;
    x ^= x >>> 17;
    x ^= x << 5;
    this.seed = x >>> 0;
    return this.seed / 4294967296;
  }

  /** How strongly wheel `k` smokes, 0…1. */
  intensity(s: CarState, k: number): number {
    const o = this.options;
    const spin = (Math.abs(s.slipRatio[k]!) - o.slipStart) / (1 - o.slipStart);
    const slide = (s.gripDemand[k]! - o.demandStart) / o.demandStart;
    const v = spin > slide ? spin : slide;
    return v <= 0 ? 0 : v >= 1 ? 1 : v;
  }

  /** Emits and ages puffs over `dtS` seconds of simulated time ending at `timeS`. */
  update(s: CarState, cfg: CarConfig, timeS: number, dtS: number): void {
    const o = this.options;
    const cap = o.capacity;
    const d = this.data;
    for (let i = 0; i < cap; i++) {
      if (this.alive[i] && timeS - d[i * STRIDE + 4]! >= o.lifeS) {
        this.alive[i] = 0;
        this.aliveCount--;
      }
    }
    if (dtS <= 0) return;
    const co = Math.cos(s.headingRad);
    const si = Math.sin(s.headingRad);
    // Car velocity in the world; smoke leaves with a fraction of it.
    const vx = s.vLongMps * co - s.vLatMps * si;
    const vy = s.vLongMps * si + s.vLatMps * co;
    for (let k = 0; k < WHEEL_COUNT; k++) {
      const q = this.intensity(s, k);
      if (q <= 0) {
        this.owed[k] = 0;
        continue;
      }
      this.owed[k] = this.owed[k]! + q * o.ratePerS * dtS;
      if (this.owed[k]! < 1) continue;
      wheelWorld(cfg, k, s.xM, s.yM, s.headingRad, this.pos);
      while (this.owed[k]! >= 1) {
        this.owed[k] = this.owed[k]! - 1;
        const i = this.next;
        this.next = (i + 1) % cap;
        if (!this.alive[i]) this.aliveCount++;
        this.alive[i] = 1;
        const b = i * STRIDE;
        const a = this.rand() * 2 * Math.PI;
        const spread = 0.6 + this.rand() * 0.8;
        d[b] = this.pos.x + (this.rand() - 0.5) * 0.3;
        d[b + 1] = this.pos.y + (this.rand() - 0.5) * 0.3;
        d[b + 2] = 0.25 * vx + spread * Math.cos(a);
        d[b + 3] = 0.25 * vy + spread * Math.sin(a);
        d[b + 4] = timeS;
        d[b + 5] = this.rand();
      }
    }
  }

  /**
   * Draws the puffs at `timeS`; the context carries the world transform. Puffs are grouped by
   * age into a few fade levels and each level is filled as one path: far fewer fills, and
   * overlapping puffs of one level do not stack up, which would only cost raster time.
   */
  draw(ctx: CanvasRenderingContext2D, timeS: number): void {
    if (this.aliveCount === 0) return;
    const o = this.options;
    const d = this.data;
    ctx.fillStyle = '#d8d8d8';
    for (let lv = FADE_LEVELS; lv >= 1; lv--) {
      let any = false;
      for (let i = 0; i < o.capacity; i++) {
        if (!this.alive[i]) continue;
        const b = i * STRIDE;
        const age = timeS - d[b + 4]!;
        const u = age / o.lifeS;
        if (u < 0 || u >= 1 || Math.ceil((1 - u) * FADE_LEVELS) !== lv) continue;
        if (!any) {
          ctx.beginPath();
          any = true;
        }
        // Drag slows the drift: distance = v·τ·(1 − e^(−t/τ)), τ = 0.5 s.
        const travel = 0.5 * (1 - Math.exp(-age / 0.5));
        const x = d[b]! + d[b + 2]! * travel;
        const y = d[b + 1]! + d[b + 3]! * travel;
        const r = 0.3 + (1 + d[b + 5]!) * u;
        ctx.moveTo(x + r, y);
        ctx.arc(x, y, r, 0, 2 * Math.PI);
      }
      if (!any) continue;
      const f = lv / FADE_LEVELS;
      ctx.globalAlpha = 0.4 * f * f;
      ctx.fill();
    }
    ctx.globalAlpha = 1;
  }
}
