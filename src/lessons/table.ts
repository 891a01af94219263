/**
 * A drive's telemetry as a table of channel rows (the CLI's channels, physics/channels.ts), and
 * the few readings a lesson takes from it: a channel where another crosses a value, the mean
 * or extreme of a channel over a time window.
 */
import { channelIndex, CHANNELS } from 'car-physics-engine';

export class TelemetryTable {
  private readonly rows: Float64Array[] = [];

  /** Appends a copy of one row (CHANNELS order). */
  push(row: Float64Array): void {
    this.rows.push(row.slice());
  }

  get length(): number {
    return this.rows.length;
  }

  /** Channel `name` of row `i`. */
  value(i: number, name: string): number {
    return this.rows[i]![column(name)]!;
  }

  /** The first row from which channel `name` has passed `value` (upwards or downwards), or −1. */
  crossing(name: string, value: number, direction: 'up' | 'down'): number {
    const c = column(name);
    for (let i = 1; i < this.rows.length; i++) {
      const a = this.rows[i - 1]![c]!;
      const b = this.rows[i]![c]!;
      if (direction === 'up' ? a < value && b >= value : a > value && b <= value) return i;
    }
    return -1;
  }

  /** The row nearest time `tS`. */
  at(tS: number): number {
    const c = column('t');
    let best = 0;
    for (let i = 1; i < this.rows.length; i++) {
      if (Math.abs(this.rows[i]![c]! - tS) < Math.abs(this.rows[best]![c]! - tS)) best = i;
    }
    return best;
  }

  /** Mean of `f(row)` over the rows with t in [t0, t1]. */
  mean(t0: number, t1: number, f: (i: number) => number): number {
    const c = column('t');
    let sum = 0;
    let n = 0;
    for (let i = 0; i < this.rows.length; i++) {
      const t = this.rows[i]![c]!;
      if (t >= t0 && t <= t1) {
        sum += f(i);
        n++;
      }
    }
    return n > 0 ? sum / n : Number.NaN;
  }

  /** Largest `f(row)` over the rows with t in [t0, t1] (−Infinity for none). */
  max(t0: number, t1: number, f: (i: number) => number): number {
    const c = column('t');
    let m = Number.NEGATIVE_INFINITY;
    for (let i = 0; i < this.rows.length; i++) {
      const t = this.rows[i]![c]!;
      if (t >= t0 && t <= t1) m = Math.max(m, f(i));
    }
    return m;
  }
}

function column(name: string): number {
  const c = channelIndex(name);
  if (c < 0) throw new Error(`lesson: no channel "${name}" (see ${CHANNELS.length} channels)`);
  return c;
}
