/**
 * The circuit's geometry, pure and DOM-free: an oval of two straights along x joined by half
 * circles (the world drawing in src/render/world.ts and the lap timer in ./laps.ts share it).
 *
 * The centre line runs through the origin on the south straight (y = 0); the bends are centred
 * at (±halfStraightM, bendRadiusM). A lap runs anticlockwise, as the car starts: east along the
 * south straight from the start/finish line at x = 0, north round the east bend, west along the
 * north straight (y = 2·bendRadiusM) and south round the west bend. The arc length `s` along
 * the centre line counts from the finish line in that direction, 0 ≤ s < CIRCUIT_LENGTH_M.
 *
 * Three timing lines cross the track: the finish line (s = 0) and two sector lines at a third
 * and two thirds of the lap, so that the three sectors are of equal length (306.6 m each).
 */

/** Circuit: two straights along x joined by half circles. */
export const TRACK = {
  /** Half length of the straights, m. */
  halfStraightM: 120,
  /** Radius of the bends (centre line), m. */
  bendRadiusM: 70,
  /** Width of the asphalt, m. */
  widthM: 14,
} as const;

const H = TRACK.halfStraightM;
const R = TRACK.bendRadiusM;
const HALF_PI = Math.PI / 2;
/** Arc lengths where the pieces of the centre line begin, m. */
const S_EAST_BEND = H;
const S_NORTH = H + Math.PI * R;
const S_WEST_BEND = 3 * H + Math.PI * R;
const S_SOUTH_WEST = 3 * H + 2 * Math.PI * R;

/** Length of the centre line, one lap, m (4·h + 2π·r = 919.82 m). */
export const CIRCUIT_LENGTH_M = 4 * H + 2 * Math.PI * R;

/** A point of the centre line and the lap's direction there (unit tangent and left normal). */
export interface CentrePoint {
  /** Position, m. */
  xM: number;
  yM: number;
  /** Unit tangent in the lap's direction. */
  tx: number;
  ty: number;
}

/** A fresh CentrePoint (for `centrePointAt` to write into). */
export function centrePoint(): CentrePoint {
  return { xM: 0, yM: 0, tx: 1, ty: 0 };
}

/**
 * Writes the centre line's point at arc length `sM` (any real; taken modulo the lap) and the
 * lap's direction there into `out`; returns `out`. Allocates nothing.
 */
export function centrePointAt(sM: number, out: CentrePoint): CentrePoint {
  let s = sM % CIRCUIT_LENGTH_M;
  if (s < 0) s += CIRCUIT_LENGTH_M;
  if (s < S_EAST_BEND) {
    out.xM = s;
    out.yM = 0;
    out.tx = 1;
    out.ty = 0;
  } else if (s < S_NORTH) {
    const phi = -HALF_PI + (s - S_EAST_BEND) / R;
    out.xM = H + R * Math.cos(phi);
    out.yM = R + R * Math.sin(phi);
    out.tx = -Math.sin(phi);
    out.ty = Math.cos(phi);
  } else if (s < S_WEST_BEND) {
    out.xM = H - (s - S_NORTH);
    out.yM = 2 * R;
    out.tx = -1;
    out.ty = 0;
  } else if (s < S_SOUTH_WEST) {
    const phi = HALF_PI + (s - S_WEST_BEND) / R;
    out.xM = -H + R * Math.cos(phi);
    out.yM = R + R * Math.sin(phi);
    out.tx = -Math.sin(phi);
    out.ty = Math.cos(phi);
  } else {
    out.xM = -H + (s - S_SOUTH_WEST);
    out.yM = 0;
    out.tx = 1;
    out.ty = 0;
  }
  return out;
}

/** Where a point is relative to the centre line. */
export interface TrackPosition {
  /** Arc length of the nearest centre-line point, m, in [0, CIRCUIT_LENGTH_M). */
  sM: number;
  /** Signed distance from the centre line, m: positive to the left of the lap (the infield). */
  offsetM: number;
}

/** A fresh TrackPosition (for `trackPosition` to write into). */
export function trackPositionOut(): TrackPosition {
  return { sM: 0, offsetM: 0 };
}

/**
 * Writes the nearest centre-line point's arc length and the signed offset from it of the point
 * (xM, yM), m, into `out`; returns `out`. Allocates nothing. Points in the middle of the
 * infield go to the nearer straight.
 */
export function trackPosition(xM: number, yM: number, out: TrackPosition): TrackPosition {
  if (xM > H || xM < -H) {
    // Stryker disable next-line EqualityOperator: this branch has xM > H or xM < −H, never xM = H, so `>=` is the same test; `<=` is killed.
    const cx = xM > H ? H : -H;
    const dx = xM - cx;
    const dy = yM - R;
    const rho = Math.hypot(dx, dy);
    let phi = Math.atan2(dy, dx);
    // Stryker disable next-line EqualityOperator: this branch has xM > H or xM < −H, never xM = H, so `>=` is the same test; `<=` is killed.
    if (xM > H) {
      // East bend: phi from −π/2 (south) to π/2 (north).
      out.sM = S_EAST_BEND + (phi + HALF_PI) * R;
    } else {
      // West bend: phi from π/2 (north) through π to 3π/2 (south).
      // Stryker disable next-line EqualityOperator: west of the bend's centre dx < 0, so atan2 is never 0 (±π at dy = ±0) and `<= 0` is the same test; `>= 0` is killed.
      if (phi < 0) phi += 2 * Math.PI;
      out.sM = S_WEST_BEND + (phi - HALF_PI) * R;
    }
    out.offsetM = R - rho;
  } else if (yM < R) {
    // Stryker disable next-line EqualityOperator: at xM = 0 (or −0) the other branch gives S_SOUTH_WEST + H, which is CIRCUIT_LENGTH_M to the bit, and the wrap below makes it 0; `<` is killed.
    out.sM = xM >= 0 ? xM : S_SOUTH_WEST + (xM + H);
    out.offsetM = yM;
  } else {
    out.sM = S_NORTH + (H - xM);
    out.offsetM = 2 * R - yM;
  }
  if (out.sM >= CIRCUIT_LENGTH_M) out.sM -= CIRCUIT_LENGTH_M;
  return out;
}

/** One timing line across the track. */
export interface TimingLine {
  /** 'finish', 'sector 1', 'sector 2' (the line that ends that sector). */
  readonly name: string;
  /** Arc length of the line's middle on the centre line, m. */
  readonly sM: number;
  /** The line's middle, m. */
  readonly xM: number;
  readonly yM: number;
  /** Unit vector of the lap's direction across the line. */
  readonly tx: number;
  readonly ty: number;
  /**
   * How far the line reaches to each side of the centre line, m: the asphalt's half width and
   * a margin, so that a car a little off the track still crosses it.
   */
  readonly halfLengthM: number;
}

/** How far a timing line reaches beyond the asphalt's edge, m. */
export const LINE_MARGIN_M = 8;

function line(name: string, sM: number): TimingLine {
  const p = centrePointAt(sM, centrePoint());
  return Object.freeze({
    name,
    sM,
    xM: p.xM,
    yM: p.yM,
    tx: p.tx,
    ty: p.ty,
    halfLengthM: TRACK.widthM / 2 + LINE_MARGIN_M,
  });
}

/**
 * The timing lines in the order a lap crosses them after its start: sector 1's end, sector 2's
 * end, then the finish (which ends sector 3 and the lap). Index 2 is the finish line.
 */
export const TIMING_LINES: readonly TimingLine[] = Object.freeze([
  line('sector 1', CIRCUIT_LENGTH_M / 3),
  line('sector 2', (2 * CIRCUIT_LENGTH_M) / 3),
  line('finish', 0),
]);

/** Index of the finish line in TIMING_LINES. */
export const FINISH_LINE = 2;

/** The circuit's bounding box (the asphalt's outer edge), m. */
export const CIRCUIT_BOUNDS = Object.freeze({
  xMin: -H - R - TRACK.widthM / 2,
  xMax: H + R + TRACK.widthM / 2,
  yMin: -TRACK.widthM / 2,
  yMax: 2 * R + TRACK.widthM / 2,
});
