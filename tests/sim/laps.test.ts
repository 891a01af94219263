/**
 * The lap timer against closed forms: a car at constant speed on the centre line laps in
 * (lap length / speed) to within a step and its sectors in a third of that; the splits sum to
 * the lap time; crossings are interpolated within a step; a backwards lap, a lap that cuts the
 * infield and a lap interrupted by a reset do not count. The circuit's own geometry is checked
 * against its defining numbers first.
 */
import { describe, expect, it } from 'vitest';
import {
  CIRCUIT_LENGTH_M,
  FINISH_LINE,
  TIMING_LINES,
  TRACK,
  centrePoint,
  centrePointAt,
  trackPosition,
  trackPositionOut,
} from '../../src/sim/circuit';
import { LAP_FINISHED, LAP_STARTED, LapTimer } from '../../src/sim/laps';

/** The car at (xM, yM) at time tS. */
const at = (xM: number, yM: number, tS: number) => ({ xM, yM, tS });

const L = 4 * 120 + 2 * Math.PI * 70;
const p = centrePoint();

/** Feeds `timer` a car on the centre line at arc length s(t) from t0 to t1 in steps of dt. */
function drive(timer: LapTimer, s: (tS: number) => number, t0: number, t1: number, dt: number) {
  let events = 0;
  const n = Math.round((t1 - t0) / dt);
  for (let k = 0; k <= n; k++) {
    const t = t0 + k * dt;
    centrePointAt(s(t), p);
    events |= timer.update(at(p.xM, p.yM, t));
  }
  return events;
}

describe('circuit geometry', () => {
  it('is the oval of the README: 4·120 m of straights and two 70 m half circles', () => {
    expect(TRACK).toEqual({ halfStraightM: 120, bendRadiusM: 70, widthM: 14 });
    expect(CIRCUIT_LENGTH_M).toBeCloseTo(L, 9);
  });

  it('walks the centre line anticlockwise from the finish line at the origin', () => {
    const at = (s: number) => {
      centrePointAt(s, p);
      return [p.xM, p.yM, p.tx, p.ty].map((v) => Math.round(v * 1e9) / 1e9 + 0);
    };
    expect(at(0)).toEqual([0, 0, 1, 0]);
    expect(at(120 + 35 * Math.PI)).toEqual([190, 70, 0, 1]); // east bend, half way: north
    expect(at(120 + 70 * Math.PI + 120)).toEqual([0, 140, -1, 0]);
    expect(at(3 * 120 + 70 * Math.PI + 35 * Math.PI)).toEqual([-190, 70, 0, -1]);
    expect(at(L - 10)).toEqual([-10, 0, 1, 0]);
  });

  it('projects points back to their arc length and offset (left of the lap positive)', () => {
    const out = trackPositionOut();
    for (let s = 0; s < L; s += 7.3) {
      centrePointAt(s, p);
      // 3 m to the left of the lap direction.
      trackPosition(p.xM - 3 * p.ty, p.yM + 3 * p.tx, out);
      expect(out.sM).toBeCloseTo(s, 6);
      expect(out.offsetM).toBeCloseTo(3, 9);
    }
  });

  it('has sector lines a third of a lap apart, the finish at the origin', () => {
    expect(TIMING_LINES[FINISH_LINE]!.sM).toBe(0);
    expect(TIMING_LINES[0]!.sM).toBeCloseTo(L / 3, 9);
    expect(TIMING_LINES[1]!.sM).toBeCloseTo((2 * L) / 3, 9);
    // Sector 1's line is in the east bend, radial: its direction is the bend's tangent.
    const l = TIMING_LINES[0]!;
    expect(Math.hypot(l.xM - 120, l.yM - 70)).toBeCloseTo(70, 9);
    expect((l.xM - 120) * l.tx + (l.yM - 70) * l.ty).toBeCloseTo(0, 9);
  });
});

describe('lap timer', () => {
  it.each([
    [10, 0.001],
    [27.3, 0.001],
    [45, 1 / 60],
  ])('laps in L/v to within a step at %d m/s (dt %f s); the sectors sum to it', (v, dt) => {
    const timer = new LapTimer();
    // Start 5 m behind the finish line; three full laps and a bit.
    const s0 = -5;
    drive(timer, (t) => s0 + v * t, 0, (3 * L + 20) / v, dt);
    expect(timer.laps.length).toBe(3);
    const lapS = L / v;
    for (const lap of timer.laps) {
      expect(lap.valid).toBe(true);
      expect(lap.reason).toBe('');
      expect(Math.abs(lap.timeS - lapS)).toBeLessThanOrEqual(dt);
      for (const sec of lap.sectorsS) expect(Math.abs(sec - lapS / 3)).toBeLessThanOrEqual(dt);
      const sum = lap.sectorsS[0] + lap.sectorsS[1] + lap.sectorsS[2];
      expect(sum).toBeCloseTo(lap.timeS, 9);
    }
    // The first lap started on the first crossing: at 5 m / v.
    expect(timer.lapStartS).toBeCloseTo(5 / v + 3 * lapS, 6);
    expect(timer.best).not.toBeNull();
  });

  it('interpolates the crossing within a long step', () => {
    const timer = new LapTimer();
    // 10 m/s from x = −0.37 in steps of 0.1 s: the line is reached at t = 0.037 s.
    timer.update(at(-0.37, -2, 0));
    expect(timer.update(at(0.63, -2, 0.1))).toBe(LAP_STARTED);
    expect(timer.lapStartS).toBeCloseTo(0.037, 12);
  });

  it('a lap needs a crossing: the start position past the line starts no lap', () => {
    const timer = new LapTimer();
    // From x = 4 (the App's start) to 200 m down the lap: no line crossed but sector 1.
    drive(timer, (t) => 4 + 10 * t, 0, 20, 0.01);
    expect(timer.running).toBe(false);
    expect(timer.laps.length).toBe(0);
  });

  it('a lap driven backwards does not count', () => {
    const timer = new LapTimer();
    // Clockwise round the whole circuit twice.
    drive(timer, (t) => 5 - 20 * t, 0, (2 * L) / 20, 0.001);
    expect(timer.running).toBe(false);
    expect(timer.laps.length).toBe(0);
    expect(timer.best).toBeNull();
  });

  it('turning back over a sector line spoils the lap', () => {
    const timer = new LapTimer();
    const s1 = TIMING_LINES[0]!.sM;
    // Forwards past sector 1's line, back over it, then forwards again to the finish.
    const s = (t: number): number =>
      t < 33 ? -5 + 10 * t : t < 38 ? 325 - 10 * (t - 33) : 275 + 10 * (t - 38);
    expect(325).toBeGreaterThan(s1);
    expect(275).toBeLessThan(s1);
    const ev = drive(timer, s, 0, 38 + (L - 275 + 5) / 10, 0.001);
    expect(ev & LAP_FINISHED).toBe(LAP_FINISHED);
    expect(timer.laps.length).toBe(1);
    expect(timer.laps[0]!.valid).toBe(false);
    expect(timer.laps[0]!.reason).toBe('crossed the sector 1 line backwards');
    expect(timer.best).toBeNull();
  });

  it('cutting across the infield misses a sector line and does not count', () => {
    const timer = new LapTimer();
    const dt = 0.001;
    let t = 0;
    const go = (x0: number, y0: number, x1: number, y1: number) => {
      const n = Math.ceil(Math.hypot(x1 - x0, y1 - y0) / 0.02);
      for (let k = 0; k <= n; k++) {
        timer.update(at(x0 + ((x1 - x0) * k) / n, y0 + ((y1 - y0) * k) / n, t));
        t += dt;
      }
    };
    // Over the finish, along the south straight, north across the infield, then the proper
    // way round the west bend back to the finish.
    go(-5, 0, 100, 0);
    go(100, 0, 100, 140);
    go(100, 140, -120, 140);
    const q = centrePoint();
    for (let s = 3 * 120 + 70 * Math.PI; s <= L + 5; s += 0.02) {
      centrePointAt(s, q);
      timer.update(at(q.xM, q.yM, t));
      t += dt;
    }
    expect(timer.laps.length).toBe(1);
    expect(timer.laps[0]!.valid).toBe(false);
    expect(timer.laps[0]!.reason).toBe('missed the sector 1 line');
    expect(timer.laps[0]!.sectorsS.every(Number.isNaN)).toBe(true);
  });

  it('a lap dropped by a reset is not finished at the next crossing', () => {
    const timer = new LapTimer();
    drive(timer, (t) => -5 + 20 * t, 0, 20, 0.001);
    expect(timer.running).toBe(true);
    // Reset: back to 5 m behind the line.
    centrePointAt(-5, p);
    timer.drop(at(p.xM, p.yM, 0));
    expect(timer.running).toBe(false);
    const ev = drive(timer, (t) => -5 + 20 * t, 0, 1, 0.001);
    expect(ev).toBe(LAP_STARTED);
    expect(timer.laps.length).toBe(0);
    expect(timer.lapStartS).toBeCloseTo(0.25, 9);
  });

  it('the best lap is the fastest valid one', () => {
    const timer = new LapTimer();
    // A slow lap, then a fast one, then a slower one.
    const T1 = L / 20;
    const T2 = L / 25;
    const s = (t: number): number =>
      t < T1 ? 20 * t : t < T1 + T2 ? L + 25 * (t - T1) : 2 * L + 22 * (t - T1 - T2);
    drive(timer, (t) => s(t) - 1, 0, T1 + T2 + L / 22 + 1, 0.001);
    expect(timer.laps.map((l) => l.valid)).toEqual([true, true, true]);
    expect(timer.bestIndex).toBe(1);
    // The second lap runs from s = L + 1 (at 25 m/s) to s = 2·L + 1 (the last metre at 22 m/s).
    expect(Math.abs(timer.best!.timeS - (T2 - 1 / 25 + 1 / 22))).toBeLessThanOrEqual(0.001);
  });

  it('ignores non-finite input by dropping the lap', () => {
    const timer = new LapTimer();
    drive(timer, (t) => -5 + 20 * t, 0, 2, 0.001);
    expect(timer.running).toBe(true);
    expect(timer.update(at(Number.NaN, 0, 3))).toBe(0);
    expect(timer.running).toBe(false);
  });
});
