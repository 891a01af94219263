/**
 * The lap timer's rules case by case (src/sim/laps.ts; issue 26, mutation testing):
 * crossingFraction on lines of its own (the fraction and the point along the line by hand,
 * the half-open rule, the line's ends), and LapTimer on moves built from the timing lines'
 * own geometry (a crossing is a move from half a metre behind a line to half a metre past
 * it; a move that must cross nothing is checked to return no event): the reasons a lap does
 * not count, which one is kept, the lap numbers, a tie for the best lap, clear and drop.
 */
import { describe, expect, it } from 'vitest';
import {
  CIRCUIT_LENGTH_M,
  FINISH_LINE,
  TIMING_LINES,
  type TimingLine,
  centrePoint,
  centrePointAt,
} from '../../src/sim/circuit';
import {
  LAP_FINISHED,
  LAP_STARTED,
  LapTimer,
  SECTOR_CROSSED,
  crossingFraction,
  timedPoint,
} from '../../src/sim/laps';

const pt = (xM: number, yM: number, tS = 0) => ({ xM, yM, tS });

/** A line through (cx, cy) across direction (tx, ty) (unit), reaching `half` to each side. */
const lineAt = (cx: number, cy: number, tx: number, ty: number, half: number): TimingLine => ({
  name: 'test',
  sM: 0,
  xM: cx,
  yM: cy,
  tx,
  ty,
  halfLengthM: half,
});

describe('crossingFraction', () => {
  // A tilted line through (10, 20): t = (0.6, 0.8), its left normal n = (−0.8, 0.6).
  const tilted = lineAt(10, 20, 0.6, 0.8, 5);
  /** The point c + a·t + b·n. */
  const p = (a: number, b: number) => pt(10 + 0.6 * a - 0.8 * b, 20 + 0.8 * a + 0.6 * b);
  const dir = { sign: 0 };

  it('gives the fraction of the move where it meets the line, and its direction', () => {
    // From 2 m behind to 3 m past, 1 m to the left: 2/5 of the way, forwards.
    expect(crossingFraction(tilted, p(-2, 1), p(3, 1), dir)).toBeCloseTo(0.4, 12);
    expect(dir.sign).toBe(1);
    // The way back: 3/5 of the way, backwards.
    expect(crossingFraction(tilted, p(3, 1), p(-2, 1), dir)).toBeCloseTo(0.6, 12);
    expect(dir.sign).toBe(-1);
    // A move that stays on one side crosses nothing, and leaves the direction alone.
    expect(crossingFraction(tilted, p(1, 0), p(4, 0), dir)).toBeNaN();
    expect(crossingFraction(tilted, p(-4, 0), p(-1, 0), dir)).toBeNaN();
    expect(dir.sign).toBe(-1);
  });

  it('counts a crossing only within the line’s reach, measured along the line', () => {
    // Across 4 m to the left, drifting right: met 2 m to the left (inside 5 m).
    expect(crossingFraction(tilted, p(-2, 4), p(3, -1), dir)).toBeCloseTo(0.4, 12);
    // Met 4 m to the left of the middle while drifting left: inside.
    expect(crossingFraction(tilted, p(-2, 2), p(3, 7), dir)).toBeCloseTo(0.4, 12);
    // 6 m to the left or to the right: beyond the line's end.
    expect(crossingFraction(tilted, p(-2, 6), p(3, 6), dir)).toBeNaN();
    expect(crossingFraction(tilted, p(-2, -6), p(3, -6), dir)).toBeNaN();
    // Exactly at the end (an axis-aligned line, exact arithmetic): still counted.
    const plain = lineAt(0, 0, 1, 0, 5);
    expect(crossingFraction(plain, pt(-2, 5), pt(3, 5), dir)).toBe(0.4);
    expect(crossingFraction(plain, pt(-2, -5), pt(3, -5), dir)).toBe(0.4);
    expect(crossingFraction(plain, pt(-2, 5.000001), pt(3, 5.000001), dir)).toBeNaN();
  });

  it('is half-open: onto the line forwards counts, off it forwards does not', () => {
    const plain = lineAt(0, 0, 1, 0, 5);
    expect(crossingFraction(plain, pt(-1, 0), pt(0, 0), dir)).toBe(1);
    expect(dir.sign).toBe(1);
    expect(crossingFraction(plain, pt(0, 0), pt(1, 0), dir)).toBeNaN();
    // Backwards: from on the line to behind it counts (at its start), onto it does not.
    expect(crossingFraction(plain, pt(0, 0), pt(-1, 0), dir)).toBe(0);
    expect(dir.sign).toBe(-1);
    expect(crossingFraction(plain, pt(2, 0), pt(0, 0), dir)).toBeNaN();
  });

  it('a fresh point is nowhere', () => {
    expect(timedPoint()).toEqual({ xM: Number.NaN, yM: Number.NaN, tS: Number.NaN });
  });
});

/** Drives `timer` by explicit moves, keeping the clock (0.25 s a move: exact doubles). */
class Driver {
  t = 0;
  /** Arc length of the last point on the centre line, m. */
  s = -2;
  private readonly q = centrePoint();
  constructor(readonly timer: LapTimer) {
    centrePointAt(this.s, this.q);
    timer.drop(pt(this.q.xM, this.q.yM, this.t));
  }

  /** One move to (x, y); returns its events. */
  to(x: number, y: number): number {
    this.t += 0.25;
    return this.timer.update(pt(x, y, this.t));
  }

  /** Along the centre line in steps of 0.5 m to arc length `sTo`; returns the events. */
  run(sTo: number): number {
    let e = 0;
    for (let s = this.s + 0.5; s <= sTo; s += 0.5) {
      centrePointAt(s, this.q);
      e |= this.to(this.q.xM, this.q.yM);
    }
    this.s = sTo;
    centrePointAt(sTo, this.q);
    return e | this.to(this.q.xM, this.q.yM);
  }

  /** Over line k along the centre line, from 2 m before it to 2 m past it. */
  cross(k: number): number {
    const sM = TIMING_LINES[k]!.sM;
    let s = sM === 0 ? Math.ceil(this.s / CIRCUIT_LENGTH_M) * CIRCUIT_LENGTH_M : sM;
    if (s < this.s + 2) s += CIRCUIT_LENGTH_M;
    expect(this.run(s - 2)).toBe(0);
    return this.run(s + 2);
  }

  /** Line k's point `along` m across it and `side` m to its right. */
  at(k: number, along: number, side: number): number {
    const l = TIMING_LINES[k]!;
    return this.to(l.xM + along * l.tx + side * l.ty, l.yM + along * l.ty - side * l.tx);
  }

  /** From 2 m past line k round its end (20 m to the right) to 2 m before it. */
  round(k: number): void {
    expect(this.at(k, 2, 20)).toBe(0);
    expect(this.at(k, -2, 20)).toBe(0);
    expect(this.at(k, -2, 0)).toBe(0);
  }

  /** From 2 m before line k past its end (20 m to the right) to 2 m past it. */
  skip(k: number): void {
    expect(this.at(k, -2, 20)).toBe(0);
    expect(this.at(k, 2, 20)).toBe(0);
    expect(this.at(k, 2, 0)).toBe(0);
    this.s =
      TIMING_LINES[k]!.sM +
      2 +
      (k === FINISH_LINE ? Math.ceil(this.s / CIRCUIT_LENGTH_M) * CIRCUIT_LENGTH_M : 0);
  }
}

const finish = TIMING_LINES[FINISH_LINE]!;

describe('LapTimer: reasons', () => {
  it('the lines are the circuit’s, in order', () => {
    expect([finish.xM, finish.yM, finish.tx, finish.ty]).toEqual([0, 0, 1, 0]);
    expect(TIMING_LINES.map((l) => l.name)).toEqual(['sector 1', 'sector 2', 'finish']);
  });

  it('a new timer has no lap, no reason and no last lap', () => {
    const timer = new LapTimer();
    expect(timer.invalidReason).toBe('');
    expect(timer.last).toBeNull();
    expect(timer.best).toBeNull();
    expect(timer.laps).toEqual([]);
  });

  it('a lap spoilt by a backwards crossing keeps that reason, not a missed line', () => {
    const timer = new LapTimer();
    const d = new Driver(timer);
    d.cross(FINISH_LINE);
    expect(d.at(FINISH_LINE, -2, 0)).toBe(0);
    expect(d.at(FINISH_LINE, 2, 0)).toBe(LAP_STARTED | LAP_FINISHED);
    expect(timer.laps[0]!.reason).toBe('crossed the finish line backwards');
  });

  it('a line crossed before any lap runs does nothing', () => {
    const timer = new LapTimer();
    const d = new Driver(timer);
    expect(timer.invalidReason).toBe('');
    // Skip the finish line, then over sector 1's and back over it.
    d.skip(FINISH_LINE);
    expect(d.cross(0)).toBe(0);
    expect(timer.nextLine).toBe(0);
    expect(d.at(0, -2, 0)).toBe(0);
    expect(timer.invalidReason).toBe('');
    expect(timer.running).toBe(false);
    expect(timer.currentValid).toBe(false);
  });

  it('a lap that crosses sector 1’s line twice does not count, and says so', () => {
    const timer = new LapTimer();
    const d = new Driver(timer);
    expect(d.cross(FINISH_LINE)).toBe(LAP_STARTED);
    expect(timer.running).toBe(true);
    expect(timer.currentValid).toBe(true);
    expect(d.cross(0)).toBe(SECTOR_CROSSED);
    expect(timer.nextLine).toBe(1);
    // Round the line's end and over it forwards again.
    d.round(0);
    expect(d.at(0, 2, 0)).toBe(0);
    expect(timer.invalidReason).toBe('crossed the sector 1 line twice');
    expect(timer.currentValid).toBe(false);
    // A later fault does not replace the first reason.
    expect(d.at(0, -2, 0)).toBe(0);
    expect(timer.invalidReason).toBe('crossed the sector 1 line twice');
  });

  it('a lap that skips sector 1’s line says it missed it, at the sector 2 line', () => {
    const timer = new LapTimer();
    const d = new Driver(timer);
    d.cross(FINISH_LINE);
    expect(d.run(TIMING_LINES[0]!.sM - 2)).toBe(0);
    d.skip(0);
    expect(timer.invalidReason).toBe('');
    expect(d.cross(1)).toBe(0);
    expect(timer.invalidReason).toBe('missed the sector 1 line');
    expect(timer.splitsS[0]).toBeNaN();
  });

  it('a backwards crossing spoils a valid lap only, the first reason kept', () => {
    const timer = new LapTimer();
    const d = new Driver(timer);
    d.cross(FINISH_LINE);
    d.cross(0);
    expect(d.at(0, -2, 0)).toBe(0);
    expect(timer.invalidReason).toBe('crossed the sector 1 line backwards');
    expect(d.at(0, 2, 0)).toBe(0);
    expect(d.at(0, -2, 0)).toBe(0);
    expect(timer.invalidReason).toBe('crossed the sector 1 line backwards');
  });

  it('a lap that crosses no sector line ends invalid: missed sector 1', () => {
    const timer = new LapTimer();
    const d = new Driver(timer);
    d.cross(FINISH_LINE);
    const start = timer.lapStartS;
    // Round the finish line's end and over it again.
    d.round(FINISH_LINE);
    expect(d.at(FINISH_LINE, 2, 0)).toBe(LAP_STARTED | LAP_FINISHED);
    expect(timer.laps).toHaveLength(1);
    const lap = timer.laps[0]!;
    expect(lap.valid).toBe(false);
    expect(lap.reason).toBe('missed the sector 1 line');
    expect(lap.sectorsS.every(Number.isNaN)).toBe(true);
    expect(lap.number).toBe(1);
    expect(lap.timeS).toBe(timer.lapStartS - start);
    expect(timer.best).toBeNull();
    expect(timer.last).toBe(lap);
    expect(timer.currentValid).toBe(true);
  });

  it('a lap over sector 1 but not sector 2 missed sector 2; its sectors 2 and 3 are unknown', () => {
    const timer = new LapTimer();
    const d = new Driver(timer);
    d.cross(FINISH_LINE);
    expect(d.cross(0)).toBe(SECTOR_CROSSED);
    const split = timer.splitsS[0]!;
    expect(split).toBeGreaterThan(0);
    expect(d.run(TIMING_LINES[1]!.sM - 2)).toBe(0);
    d.skip(1);
    expect(d.cross(FINISH_LINE)).toBe(LAP_STARTED | LAP_FINISHED);
    const lap = timer.laps[0]!;
    expect(lap.reason).toBe('missed the sector 2 line');
    expect(lap.sectorsS[0]).toBe(split);
    expect(lap.sectorsS[1]).toBeNaN();
    expect(lap.sectorsS[2]).toBeNaN();
  });
});

describe('LapTimer: times and the table', () => {
  it('numbers the laps; of two equally fast laps the first is the best', () => {
    const timer = new LapTimer();
    timer.update(pt(-0.5, 0, 0));
    // Onto the finish line at t = 1: the lap starts exactly then.
    expect(timer.update(pt(0, 0, 1))).toBe(LAP_STARTED);
    expect(timer.lapStartS).toBe(1);
    const q = centrePoint();
    let t = 1;
    const lap = () => {
      for (let s = 0.5; s < CIRCUIT_LENGTH_M - 0.5; s += 0.5) {
        centrePointAt(s, q);
        timer.update(pt(q.xM, q.yM, (t += 0.25)));
      }
      timer.update(pt(-0.5, 0, (t += 0.25)));
      timer.update(pt(0, 0, (t += 0.25)));
    };
    lap();
    lap();
    expect(timer.laps.map((l) => l.number)).toEqual([1, 2]);
    expect(timer.laps.map((l) => l.valid)).toEqual([true, true]);
    expect(timer.laps[0]!.timeS).toBe(timer.laps[1]!.timeS);
    expect(timer.bestIndex).toBe(0);
    expect(timer.best).toBe(timer.laps[0]);
    expect(timer.last).toBe(timer.laps[1]);
    const [a, b, c] = timer.laps[0]!.sectorsS;
    expect(a).toBeGreaterThan(0);
    expect(b).toBeGreaterThan(0);
    expect(c).toBeGreaterThan(0);
    expect(a + b + c).toBeCloseTo(timer.laps[0]!.timeS, 9);
    expect(timer.lapTimeAt(timer.lapStartS + 3)).toBe(3);
  });

  it('counts no crossing when the clock stands still or goes back', () => {
    const timer = new LapTimer();
    timer.update(pt(-0.5, 0, 5));
    expect(timer.update(pt(0.5, 0, 5))).toBe(0);
    expect(timer.running).toBe(false);
    timer.update(pt(-0.5, 0, 6));
    expect(timer.update(pt(0.5, 0, 4))).toBe(0);
    expect(timer.running).toBe(false);
    timer.update(pt(-0.5, 0, 5));
    expect(timer.update(pt(0.5, 0, 6))).toBe(LAP_STARTED);
    expect(timer.lapStartS).toBe(5.5);
  });

  it('clear forgets the table and the lap in progress; drop only the lap', () => {
    const timer = new LapTimer();
    const d = new Driver(timer);
    d.cross(FINISH_LINE);
    d.round(FINISH_LINE);
    d.at(FINISH_LINE, 2, 0);
    expect(timer.laps).toHaveLength(1);
    d.at(FINISH_LINE, -2, 0);
    expect(timer.invalidReason).toBe('crossed the finish line backwards');
    timer.drop(pt(-0.5, 0, d.t));
    expect(timer.invalidReason).toBe('');
    expect(timer.running).toBe(false);
    expect(timer.laps).toHaveLength(1);
    expect(timer.lastEventS).not.toBeNaN();
    timer.clear();
    expect(timer.laps).toHaveLength(0);
    expect(timer.bestIndex).toBe(-1);
    expect(timer.lastEventS).toBeNaN();
    expect(timer.running).toBe(false);
    // The position is forgotten too: the next point only sets it.
    expect(timer.update(pt(0.5, 0, d.t + 1))).toBe(0);
  });
});
