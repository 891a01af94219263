/**
 * The circuit's geometry case by case (src/sim/circuit.ts; issue 26, mutation testing): the
 * track's numbers and the lap length 4·120 + 2π·70, centrePointAt on each of the five pieces
 * (and at each piece's first point, and for s below 0 and past a lap) against points worked
 * out by hand on the oval, trackPosition on each piece (the offset's sign: + to the infield),
 * at the straights' ends, in the infield and at the wrap to s = 0, the timing lines and the
 * bounding box.
 */
import { beforeEach, describe, expect, it, vi } from 'vitest';
import type * as Circuit from '../../src/sim/circuit';

// The module is loaded afresh for each test: its constants (the pieces' arc lengths, the lap
// length, the timing lines, the bounds) are computed when it loads, and Stryker 9.6.1's vitest
// runner switches a mutant on only after the test files' imports (stryker-js #6144), so a
// module loaded once would keep the unmutated constants.
let C: typeof Circuit;
beforeEach(async () => {
  vi.resetModules();
  C = await import('../../src/sim/circuit');
});

const H = 120;
const R = 70;
const L = 4 * H + 2 * Math.PI * R;
const at = (s: number) => C.centrePointAt(s, C.centrePoint());
const close = (got: object, want: Record<string, number>, digits = 10) => {
  for (const [k, v] of Object.entries(want)) {
    expect((got as Record<string, number>)[k], k).toBeCloseTo(v, digits);
  }
};
const pos = (x: number, y: number) => C.trackPosition(x, y, C.trackPositionOut());

describe('the track', () => {
  it('has its numbers, and a lap of 4·h + 2π·r', () => {
    expect(C.TRACK).toEqual({ halfStraightM: 120, bendRadiusM: 70, widthM: 14 });
    expect(C.CIRCUIT_LENGTH_M).toBe(L);
    expect(C.CIRCUIT_LENGTH_M).toBeCloseTo(919.823, 3);
  });

  it('fresh outputs', () => {
    expect(C.centrePoint()).toEqual({ xM: 0, yM: 0, tx: 1, ty: 0 });
    expect(C.trackPositionOut()).toEqual({ sM: 0, offsetM: 0 });
  });

  it('its bounding box is the asphalt’s outer edge', () => {
    expect(C.CIRCUIT_BOUNDS).toEqual({ xMin: -197, xMax: 197, yMin: -7, yMax: 147 });
    expect(Object.isFrozen(C.CIRCUIT_BOUNDS)).toBe(true);
  });
});

describe('centrePointAt', () => {
  const bendE = H;
  const north = H + Math.PI * R;
  const bendW = 3 * H + Math.PI * R;
  const southW = 3 * H + 2 * Math.PI * R;

  it('the south straight, east from the finish line', () => {
    expect(at(0)).toEqual({ xM: 0, yM: 0, tx: 1, ty: 0 });
    expect(at(37.5)).toEqual({ xM: 37.5, yM: 0, tx: 1, ty: 0 });
    const out = C.centrePoint();
    expect(C.centrePointAt(5, out)).toBe(out);
  });

  it('the east bend: its start, a quarter round (east), its end', () => {
    close(at(bendE), { xM: H, yM: 0, tx: 1, ty: 0 });
    close(at(bendE + (Math.PI * R) / 2), { xM: H + R, yM: R, tx: 0, ty: 1 });
    // 60° round: phi = −30°.
    const phi = -Math.PI / 6;
    close(at(bendE + (Math.PI / 3) * R), {
      xM: H + R * Math.cos(phi),
      yM: R + R * Math.sin(phi),
      tx: 0.5,
      ty: Math.sqrt(3) / 2,
    });
    close(at(north - 1e-9), { xM: H, yM: 2 * R, tx: -1, ty: 0 }, 6);
  });

  it('the north straight, westwards', () => {
    expect(at(north)).toEqual({ xM: H, yM: 2 * R, tx: -1, ty: 0 });
    close(at(north + 100), { xM: H - 100, yM: 2 * R, tx: -1, ty: 0 });
  });

  it('the west bend: its start, a quarter round (west), its end', () => {
    close(at(bendW), { xM: -H, yM: 2 * R, tx: -1, ty: 0 });
    close(at(bendW + (Math.PI * R) / 2), { xM: -H - R, yM: R, tx: 0, ty: -1 });
    close(at(southW - 1e-9), { xM: -H, yM: 0, tx: 1, ty: 0 }, 6);
  });

  it('the south straight’s west half, back to the finish line', () => {
    close(at(southW), { xM: -H, yM: 0, tx: 1, ty: 0 });
    close(at(southW + 20), { xM: -100, yM: 0, tx: 1, ty: 0 });
    close(at(L - 1), { xM: -1, yM: 0, tx: 1, ty: 0 });
  });

  it('each join belongs to the piece it starts, to the bit', () => {
    // The bends' first points as the bend's formula gives them (cos(∓π/2) is not 0 in doubles).
    const bend = (cx: number, phi: number) => ({
      xM: cx + R * Math.cos(phi),
      yM: R + R * Math.sin(phi),
      tx: -Math.sin(phi),
      ty: Math.cos(phi),
    });
    expect(at(bendE)).toEqual(bend(H, -Math.PI / 2));
    expect(at(bendW)).toEqual(bend(-H, Math.PI / 2));
    // The straights' first points are the straight's, exactly.
    expect(at(north)).toEqual({ xM: H, yM: 2 * R, tx: -1, ty: 0 });
    expect(at(southW)).toEqual({ xM: -H, yM: 0, tx: 1, ty: 0 });
    expect(at(0)).toEqual({ xM: 0, yM: 0, tx: 1, ty: 0 });
    // s = −0 is on the straight as it is (x = s), not taken round the lap.
    expect(Object.is(at(-0).xM, -0)).toBe(true);
  });

  it('below −h the point is on the west bend, not on the straight’s line', () => {
    // s = −130 is L − 130: 10 m round the west bend back from its end (phi = 3π/2 − 10/70).
    const phi = 1.5 * Math.PI - 10 / R;
    close(at(-130), { xM: -H + R * Math.cos(phi), yM: R + R * Math.sin(phi) });
    close(at(-H - 0.5), { yM: R - R * Math.cos(0.5 / R) });
  });

  it('takes s modulo the lap, below 0 as well', () => {
    close(at(L + 10), { xM: 10, yM: 0, tx: 1, ty: 0 });
    close(at(-10), { xM: -10, yM: 0, tx: 1, ty: 0 });
    close(at(-L - 10), { xM: -10, yM: 0, tx: 1, ty: 0 });
    close(at(3 * L + north + 5), { xM: H - 5, yM: 2 * R, tx: -1, ty: 0 });
  });
});

describe('trackPosition', () => {
  it('on the south straight: s = x east of the line, the offset is y (+ into the infield)', () => {
    expect(pos(30, 2)).toEqual({ sM: 30, offsetM: 2 });
    expect(pos(0, -3)).toEqual({ sM: 0, offsetM: -3 });
    expect(pos(H, 1)).toEqual({ sM: H, offsetM: 1 });
    close(pos(-30, 2), { sM: L - 30, offsetM: 2 });
    close(pos(-H, -1), { sM: L - H, offsetM: -1 });
    // At x = −h exactly the straight's formula, to the bit (the bend's rounds a bit below).
    expect(pos(-H, 3)).toEqual({ sM: 3 * H + 2 * Math.PI * R, offsetM: 3 });
  });

  it('on the north straight: s from its east end, the offset + to the south (infield)', () => {
    close(pos(100, 2 * R + 3), { sM: H + Math.PI * R + 20, offsetM: -3 });
    close(pos(-50, 2 * R - 4), { sM: H + Math.PI * R + 170, offsetM: 4 });
    // Exactly on the straights' dividing line y = R, in the infield: the north straight.
    close(pos(0, R), { sM: H + Math.PI * R + H, offsetM: R });
    close(pos(0, R - 1e-9), { sM: 0, offsetM: R }, 6);
  });

  it('on the east bend: the angle round its centre; the offset + inside the circle', () => {
    close(pos(H + R + 2, R), { sM: H + (Math.PI * R) / 2, offsetM: -2 });
    const phi = Math.PI / 4;
    close(pos(H + 60 * Math.cos(phi), R + 60 * Math.sin(phi)), {
      sM: H + (Math.PI / 2 + phi) * R,
      offsetM: 10,
    });
    close(pos(H + 1e-9, -5), { sM: H, offsetM: -5 }, 6);
  });

  it('on the west bend, both halves: north of the centre (phi < π) and south (phi wrapped)', () => {
    const bendW = 3 * H + Math.PI * R;
    close(pos(-H - R - 3, R), { sM: bendW + (Math.PI / 2) * R, offsetM: -3 });
    const phi = (5 * Math.PI) / 4;
    close(pos(-H + 65 * Math.cos(phi), R + 65 * Math.sin(phi)), {
      sM: bendW + (phi - Math.PI / 2) * R,
      offsetM: 5,
    });
    close(pos(-H - 50, R + 50), { sM: bendW + (Math.PI / 4) * R, offsetM: R - 50 * Math.SQRT2 });
  });

  it('is centrePointAt’s inverse along the centre line', () => {
    for (let s = 0; s < L; s += 7.3) {
      const p = at(s);
      const q = pos(p.xM, p.yM);
      expect(q.sM).toBeCloseTo(s, 8);
      expect(q.offsetM).toBeCloseTo(0, 8);
    }
  });

  it('wraps an s that rounds to the lap length to 0', () => {
    // 3h + 2πr + (h − 1e-14) rounds to 4h + 2πr exactly.
    const q = pos(-1e-14, 0);
    expect(q.sM).toBe(0);
    expect(q.sM).toBeLessThan(L);
  });
});

describe('the timing lines', () => {
  it('at a third, two thirds and the finish, across the track with a margin', () => {
    expect(C.TIMING_LINES.map((l) => l.name)).toEqual(['sector 1', 'sector 2', 'finish']);
    expect(C.TIMING_LINES[C.FINISH_LINE]!.name).toBe('finish');
    expect(C.LINE_MARGIN_M).toBe(8);
    const [s1, s2, fin] = C.TIMING_LINES;
    expect(s1!.sM).toBeCloseTo(L / 3, 12);
    expect(s2!.sM).toBeCloseTo((2 * L) / 3, 12);
    expect(fin).toEqual({
      name: 'finish',
      sM: 0,
      xM: 0,
      yM: 0,
      tx: 1,
      ty: 0,
      halfLengthM: 15,
    });
    // L/3 = 306.6 m: 120 m of straight and 186.6 m of the east bend (phi = 186.6/70 − π/2).
    const phi = (L / 3 - H) / R - Math.PI / 2;
    close(s1!, {
      xM: H + R * Math.cos(phi),
      yM: R + R * Math.sin(phi),
      tx: -Math.sin(phi),
      ty: Math.cos(phi),
      halfLengthM: 15,
    });
    for (const l of C.TIMING_LINES) expect(Object.isFrozen(l)).toBe(true);
    expect(Object.isFrozen(C.TIMING_LINES)).toBe(true);
  });
});
