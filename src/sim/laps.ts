/**
 * The lap timer: fed the car's position and the time after every physics step, it times laps
 * and sectors on the circuit's timing lines (./circuit.ts). Pure and DOM-free; an update
 * allocates nothing (a finished lap adds one row to the table).
 *
 * A line is crossed when the segment from the previous position to the current one meets the
 * line's segment; the crossing's time is interpolated within the step (the car moves in a
 * straight line at constant speed over one step). Crossing in the lap's direction counts;
 * crossing backwards spoils the lap in progress. A lap runs from one forward crossing of the
 * finish line to the next and is valid only when it crossed sector 1's line and then sector
 * 2's, forwards, in that order, and never backwards over any line: driving backwards or
 * cutting across the infield (which misses a sector line) gives an invalid lap, kept in the
 * table with the reason. The first crossing of the finish starts the first lap (the drive
 * from the start position to the line is not a lap). Dropping (`drop`) forgets the lap in
 * progress: a lap must be timed without a gap from its crossing (reset, seek, a new
 * recording).
 */
import { FINISH_LINE, TIMING_LINES, type TimingLine } from './circuit';

/** A finished lap. */
export interface LapRecord {
  /** 1, 2, 3… in the order driven. */
  readonly number: number;
  /** Lap time, s. */
  readonly timeS: number;
  /** Sector times, s (NaN for a sector whose end was not crossed in order). */
  readonly sectorsS: readonly [number, number, number];
  /** Whether the lap counts. */
  readonly valid: boolean;
  /** Why it does not count ('' for a valid lap), e.g. "missed the sector 1 line". */
  readonly reason: string;
}

/** Flag of `LapTimer.update`'s result: a lap started (the finish line crossed forwards). */
export const LAP_STARTED = 1;
/** Flag of `LapTimer.update`'s result: a lap was finished and added to the table. */
export const LAP_FINISHED = 2;
/** Flag of `LapTimer.update`'s result: a sector line was crossed in order. */
export const SECTOR_CROSSED = 4;

/** A position at a time: m, m, s (the car after a physics step). */
export interface TimedPoint {
  xM: number;
  yM: number;
  tS: number;
}

/** A fresh TimedPoint (NaN: none yet). */
export function timedPoint(): TimedPoint {
  return { xM: Number.NaN, yM: Number.NaN, tS: Number.NaN };
}

/**
 * Where the segment from `a` to `b` crosses `line`: the fraction of the segment, in (0, 1],
 * with the sign of the crossing's direction (+ with the lap, − against it) in `dir`; or NaN
 * when it does not cross. The half-open rule (from behind the line to on or past it
 * forwards, from on or past it to behind backwards) makes a car at rest on a line cross it
 * once. Allocates nothing (the points are objects, so no number is boxed for the call).
 */
export function crossingFraction(
  line: TimingLine,
  a: Readonly<TimedPoint>,
  b: Readonly<TimedPoint>,
  dir: { sign: number },
): number {
  // Signed distances along the lap's direction from the line.
  const d0 = (a.xM - line.xM) * line.tx + (a.yM - line.yM) * line.ty;
  const d1 = (b.xM - line.xM) * line.tx + (b.yM - line.yM) * line.ty;
  let sign: number;
  if (d0 < 0 && d1 >= 0) sign = 1;
  else if (d0 >= 0 && d1 < 0) sign = -1;
  else return Number.NaN;
  // d0 and d1 are on either side of 0 here (one < 0, the other ≥ 0), so d0 − d1 ≠ 0 (a guard
  // `d0 === d1 ? 0 : …` was removed as dead code).
  const u = d0 / (d0 - d1);
  // Where along the line (its left normal is (−ty, tx)) the crossing is.
  const qx = a.xM + u * (b.xM - a.xM) - line.xM;
  const qy = a.yM + u * (b.yM - a.yM) - line.yM;
  const along = -qx * line.ty + qy * line.tx;
  if (Math.abs(along) > line.halfLengthM) return Number.NaN;
  dir.sign = sign;
  return u;
}

const NOWHERE: Readonly<TimedPoint> = Object.freeze(timedPoint());

/** The lap timer (see the file comment). */
export class LapTimer {
  /** The finished laps, oldest first. */
  readonly laps: LapRecord[] = [];
  /** Index in `laps` of the fastest valid lap, or −1. */
  bestIndex = -1;
  /** Start time of the lap in progress, s, or NaN when none runs. */
  lapStartS = Number.NaN;
  /** Lap-time splits of the lap in progress at the end of sectors 1 and 2, s (NaN until crossed). */
  readonly splitsS = new Float64Array(2);
  /** The timing line the lap in progress must cross next (index in TIMING_LINES). */
  nextLine = 0;
  /** Why the lap in progress does not count ('' while it does). */
  invalidReason = '';
  /** Time of the last crossing's lap event (start or finish), s. */
  lastEventS = Number.NaN;
  /** The car's previous position and time. */
  private readonly prev = timedPoint();
  // Stryker disable next-line ObjectLiteral: crossingFraction writes dir.sign before crossed() reads it (crossed is called only after a crossing, whose sign was just set).
  private readonly dir = { sign: 0 };

  /** Whether a lap is being timed. */
  get running(): boolean {
    return !Number.isNaN(this.lapStartS);
  }

  /** The lap in progress still counts (false when none runs). */
  get currentValid(): boolean {
    return this.running && this.invalidReason === '';
  }

  /** The fastest valid lap, or null. */
  get best(): LapRecord | null {
    return this.bestIndex < 0 ? null : this.laps[this.bestIndex]!;
  }

  /** The last finished lap, or null. */
  get last(): LapRecord | null {
    return this.laps.length === 0 ? null : this.laps[this.laps.length - 1]!;
  }

  /**
   * Forgets the lap in progress and restarts from the car at `from` (a reset, a seek, a new
   * recording); the finished laps stay.
   */
  drop(from: Readonly<TimedPoint>): void {
    this.lapStartS = Number.NaN;
    this.invalidReason = '';
    this.nextLine = 0;
    this.splitsS.fill(Number.NaN);
    this.prev.xM = from.xM;
    this.prev.yM = from.yM;
    this.prev.tS = from.tS;
  }

  /** Forgets everything: the lap in progress, the table and the best lap. */
  clear(): void {
    this.laps.length = 0;
    this.bestIndex = -1;
    this.lastEventS = Number.NaN;
    this.drop(NOWHERE);
  }

  /**
   * The car is at `p` (the end of a physics step). Returns what happened (LAP_STARTED |
   * LAP_FINISHED | SECTOR_CROSSED flags, 0 for nothing). A non-finite input drops the lap in
   * progress. Allocates nothing unless a lap finishes.
   */
  update(p: Readonly<TimedPoint>): number {
    if (!Number.isFinite(p.xM) || !Number.isFinite(p.yM) || !Number.isFinite(p.tS)) {
      this.drop(NOWHERE);
      return 0;
    }
    const a = this.prev;
    const t0 = a.tS;
    let events = 0;
    // A NaN previous position (none yet) makes crossingFraction NaN for every line (every
    // comparison of NaN is false), and a NaN previous time fails p.tS > t0, so no check of
    // either is needed (one, `!isNaN(a.xM) && !isNaN(t0) && …`, was removed as dead code).
    if (p.tS > t0) {
      for (let k = 0; k < TIMING_LINES.length; k++) {
        const u = crossingFraction(TIMING_LINES[k]!, a, p, this.dir);
        if (Number.isNaN(u)) continue;
        events |= this.crossed(k, t0 + u * (p.tS - t0));
      }
    }
    a.xM = p.xM;
    a.yM = p.yM;
    a.tS = p.tS;
    return events;
  }

  /** Line k was crossed at time `tc` in the direction `this.dir.sign`; returns the events. */
  private crossed(k: number, tc: number): number {
    // Stryker disable next-line EqualityOperator: the sign is +1 or −1 (crossingFraction), never 0, so `<= 0` is the same test; `>= 0` is killed.
    if (this.dir.sign < 0) {
      if (this.running && this.invalidReason === '') {
        this.invalidReason = `crossed the ${TIMING_LINES[k]!.name} line backwards`;
      }
      return 0;
    }
    if (k === FINISH_LINE) {
      let events = LAP_STARTED;
      if (this.running) {
        this.finishLap(tc);
        events |= LAP_FINISHED;
      }
      this.lapStartS = tc;
      this.lastEventS = tc;
      this.nextLine = 0;
      this.invalidReason = '';
      this.splitsS.fill(Number.NaN);
      return events;
    }
    if (!this.running) return 0;
    if (k === this.nextLine) {
      this.splitsS[k] = tc - this.lapStartS;
      this.nextLine = k + 1;
      return SECTOR_CROSSED;
    }
    if (this.invalidReason === '') {
      this.invalidReason =
        // Stryker disable next-line EqualityOperator: this branch is reached only when k ≠ nextLine (the case k === nextLine returned above), so `<=` is the same test; `>=` is killed.
        k < this.nextLine
          ? `crossed the ${TIMING_LINES[k]!.name} line twice`
          : `missed the ${TIMING_LINES[this.nextLine]!.name} line`;
    }
    return 0;
  }

  /** Ends the lap in progress at time `tS` and adds it to the table. */
  private finishLap(tS: number): void {
    const timeS = tS - this.lapStartS;
    let reason = this.invalidReason;
    if (reason === '' && this.nextLine !== FINISH_LINE) {
      reason = `missed the ${TIMING_LINES[this.nextLine]!.name} line`;
    }
    const a = this.splitsS[0]!;
    const b = this.splitsS[1]!;
    // A sector's time needs both of its ends crossed in order.
    const s1 = a;
    // b − a is NaN whenever a or b is (a check `isNaN(a) || isNaN(b) ? NaN : …` was removed as
    // dead code).
    const s2 = b - a;
    const s3 = Number.isNaN(b) ? Number.NaN : timeS - b;
    const rec: LapRecord = Object.freeze({
      number: this.laps.length + 1,
      timeS,
      sectorsS: Object.freeze([s1, s2, s3]) as readonly [number, number, number],
      valid: reason === '',
      reason,
    });
    this.laps.push(rec);
    const best = this.best;
    if (rec.valid && (best === null || rec.timeS < best.timeS))
      this.bestIndex = this.laps.length - 1;
  }

  /** Lap time of the lap in progress at time `tS`, s (NaN when none runs). */
  lapTimeAt(tS: number): number {
    return tS - this.lapStartS;
  }
}
