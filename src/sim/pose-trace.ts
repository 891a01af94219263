/**
 * A lap's pose trace: the car's x, y, heading and speed every `sampleDtS` (10 ms) of lap time,
 * interpolated between the physics steps, in a preallocated Float64Array that grows by
 * doubling (so recording a step allocates nothing but on the rare growth). Pure and DOM-free.
 * The best lap's trace becomes the ghost (./ghost-file.ts, ./ghost-player.ts); the track map
 * draws the current and the last lap's traces coloured by speed.
 */

/** Sample interval of lap traces and ghosts, s of lap time. */
export const TRACE_DT_S = 0.01;

/** Values per sample: x, y, heading, speed. */
const STRIDE = 4;

/** The longest lap a trace holds, s (60 000 samples, 1.9 MB); beyond it it stops recording. */
export const MAX_TRACE_S = 600;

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
   * A physics step took the car from pose 0 at clock time t0S to pose 1 at t1S: writes every
   * sample whose lap time falls in (t0S, t1S] (and the lap's first one, at its start), each
   * interpolated linearly (the heading the short way round). `untilS` stops the samples at
   * that clock time (the lap's end), default t1S.
   */
  add(
    t0S: number,
    x0: number,
    y0: number,
    h0: number,
    v0: number,
    t1S: number,
    x1: number,
    y1: number,
    h1: number,
    v1: number,
    untilS = t1S,
  ): void {
    if (!this.recording || !(t1S > t0S)) return;
    const dh = wrapAngle(h1 - h0);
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
      this.push(x0 + u * (x1 - x0), y0 + u * (y1 - y0), h0 + u * dh, v0 + u * (v1 - v0));
    }
  }

  /** Appends one sample. */
  push(xM: number, yM: number, headingRad: number, speedMps: number): void {
    const i = this.length * STRIDE;
    if (i + STRIDE > this.data.length) {
      const next = new Float64Array(this.data.length * 2);
      next.set(this.data);
      this.data = next;
    }
    this.data[i] = xM;
    this.data[i + 1] = yM;
    this.data[i + 2] = headingRad;
    this.data[i + 3] = speedMps;
    this.length++;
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
