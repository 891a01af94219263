/**
 * A lap's pose trace: the car's x, y, heading and speed every `sampleDtS` (10 ms) of lap time,
 * interpolated between the physics steps, in a preallocated Float64Array that grows by
 * doubling (so recording a step allocates nothing but on the rare growth). Pure and DOM-free.
 * The best lap's trace becomes the ghost (./ghost-file.ts, ./ghost-player.ts); the track map
 * draws the current and the last lap's traces coloured by speed.
 */
import type { TimedPoint } from './laps';

/** Sample interval of lap traces and ghosts, s of lap time. */
export const TRACE_DT_S = 0.01;

/** Values per sample: x, y, heading, speed. */
const STRIDE = 4;

/** The longest lap a trace holds, s (60 000 samples, 1.9 MB); beyond it it stops recording. */
export const MAX_TRACE_S = 600;

/** A pose at a time (the car after a physics step): s, m, m, rad, m/s. */
export interface TimedPose extends TimedPoint {
  headingRad: number;
  speedMps: number;
}

/** A fresh TimedPose (NaN: none yet). */
export function timedPose(): TimedPose {
  return { tS: Number.NaN, xM: Number.NaN, yM: Number.NaN, headingRad: 0, speedMps: 0 };
}

/** Wraps an angle difference into (−π, π], rad. */
export function wrapAngle(a: number): number {
  const t = 2 * Math.PI;
  let r = a % t;
  if (r > Math.PI) r -= t;
  else if (r <= -Math.PI) r += t;
  return r;
}

/** The samples of one lap. */
export class PoseTrace {
  private data: Float64Array;
  /** Samples held. */
  length = 0;
  /** Lap start time on the clock `add` is fed, s (NaN: not recording). */
  private startS = Number.NaN;
  /** Set when the lap ran past MAX_TRACE_S and samples were left out. */
  truncated = false;

  constructor(initialSamples = 8192) {
    this.data = new Float64Array(Math.max(16, initialSamples) * STRIDE);
  }

  /** Whether it is recording a lap. */
  get recording(): boolean {
    return !Number.isNaN(this.startS);
  }

  /** Forgets the samples and starts a lap at clock time `startS`, s. */
  begin(startS: number): void {
    this.length = 0;
    this.truncated = false;
    this.startS = startS;
  }

  /** Stops recording (the samples stay). */
  end(): void {
    this.startS = Number.NaN;
  }

  /** Forgets the samples and stops recording. */
  clear(): void {
    this.length = 0;
    this.truncated = false;
    this.startS = Number.NaN;
  }

  /**
   * A physics step took the car from `a` to `b`: writes every sample whose lap time falls in
   * (a.tS, b.tS] (and the lap's first one, at its start), each interpolated linearly (the
   * heading the short way round). `untilS` stops the samples at that clock time (the lap's
   * end), default b.tS. Allocates nothing unless the trace grows.
   */
  add(a: Readonly<TimedPose>, b: Readonly<TimedPose>, untilS = b.tS): void {
    const t0S = a.tS;
    const t1S = b.tS;
    if (!this.recording || !(t1S > t0S)) return;
    const dh = wrapAngle(b.headingRad - a.headingRad);
    const span = t1S - t0S;
    const limit = Math.min(untilS, t1S);
    for (;;) {
      const tS = this.startS + this.length * TRACE_DT_S;
      if (tS > limit) return;
      if (this.length * TRACE_DT_S > MAX_TRACE_S) {
        this.truncated = true;
        return;
      }
      const u = Math.max(0, (tS - t0S) / span);
      const i = this.reserve();
      const d = this.data;
      d[i] = a.xM + u * (b.xM - a.xM);
      d[i + 1] = a.yM + u * (b.yM - a.yM);
      d[i + 2] = a.headingRad + u * dh;
      d[i + 3] = a.speedMps + u * (b.speedMps - a.speedMps);
    }
  }

  /** Makes room for one more sample and counts it; returns its offset in `data`. */
  private reserve(): number {
    const i = this.length * STRIDE;
    if (i + STRIDE > this.data.length) {
      const next = new Float64Array(this.data.length * 2);
      next.set(this.data);
      this.data = next;
    }
    this.length++;
    return i;
  }

  /** Appends one sample: m, m, rad, m/s. */
  push(xM: number, yM: number, headingRad: number, speedMps: number): void {
    const i = this.reserve();
    this.data[i] = xM;
    this.data[i + 1] = yM;
    this.data[i + 2] = headingRad;
    this.data[i + 3] = speedMps;
  }

  /** Sample k's x, m. */
  x(k: number): number {
    return this.data[k * STRIDE]!;
  }
  /** Sample k's y, m. */
  y(k: number): number {
    return this.data[k * STRIDE + 1]!;
  }
  /** Sample k's heading, rad. */
  heading(k: number): number {
    return this.data[k * STRIDE + 2]!;
  }
  /** Sample k's speed, m/s. */
  speed(k: number): number {
    return this.data[k * STRIDE + 3]!;
  }

  /** Copies the samples of `other` into this trace (not recording afterwards). */
  copyFrom(other: PoseTrace): void {
    if (this.data.length < other.length * STRIDE) {
      this.data = new Float64Array(other.data.length);
    }
    this.data.set(other.data.subarray(0, other.length * STRIDE));
    this.length = other.length;
    this.truncated = other.truncated;
    this.startS = Number.NaN;
  }
}
