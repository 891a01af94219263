/**
 * The track map's lap path: drawn through samples at least MIN_SEGMENT_PX apart on the map
 * (so a long lap costs a bounded number of segments), joined into one polyline per speed
 * colour, from the first sample to the last.
 */
import { describe, expect, it } from 'vitest';
import { PoseTrace } from '../../src/sim/pose-trace';
import { MIN_SEGMENT_PX, SPEED_COLOURS, TrackMap, speedBin } from '../../src/render/track-map';
import { recordingCanvas, strokedSegments } from './render-helpers';

/** The map drawn into a recording canvas: its lap-path strokes and their operations. */
function drawMap(trace: PoseTrace) {
  const { canvas, rec } = recordingCanvas();
  const map = new TrackMap(canvas, () => [trace]);
  map.resize(260, TrackMap.heightFor(260), 1);
  const strokes = rec.strokes.filter((st) => SPEED_COLOURS.includes(st.style));
  const path = strokes.flatMap((st) => st.path.map((o) => ({ ...o, style: st.style })));
  return { rec, strokes, path };
}

/** A trace of `n` samples round a circle of radius `r` m, speed from `speed(k)`. */
function circleTrace(n: number, r: number, speed: (k: number) => number): PoseTrace {
  const t = new PoseTrace();
  t.begin(0);
  for (let k = 0; k < n; k++) {
    const a = (2 * Math.PI * k) / n;
    t.push(r * Math.cos(a), 55 + r * Math.sin(a), a + Math.PI / 2, speed(k));
  }
  return t;
}

describe('track map path', () => {
  it('a long lap is drawn as segments at least MIN_SEGMENT_PX long, first sample to last', () => {
    const { path } = drawMap(circleTrace(20000, 30, () => 20));
    // One speed: one polyline.
    expect(path.filter((o) => o.op === 'moveTo')).toHaveLength(1);
    const lines = path.filter((o) => o.op === 'lineTo');
    // The circle's length on the map bounds the segments (all but the last one ≥ the minimum).
    let lengthPx = 0;
    for (let i = 1; i < path.length; i++)
      lengthPx += Math.hypot(path[i]!.x - path[i - 1]!.x, path[i]!.y - path[i - 1]!.y);
    expect(lines.length).toBeLessThanOrEqual(Math.ceil(lengthPx / MIN_SEGMENT_PX) + 1);
    expect(lines.length).toBeGreaterThan(10);
    for (let i = 1; i < path.length - 1; i++) {
      const d = Math.hypot(path[i]!.x - path[i - 1]!.x, path[i]!.y - path[i - 1]!.y);
      expect(d).toBeGreaterThanOrEqual(MIN_SEGMENT_PX - 1e-9);
    }
    // The path closes on the circle: its ends are the first and the last sample.
    const first = path[0]!;
    const last = path[path.length - 1]!;
    const r = Math.hypot(last.x - first.x, last.y - first.y);
    expect(r).toBeLessThan(MIN_SEGMENT_PX);
  });

  it('each part of the lap takes the colour of its speed, and every sample pair is drawn once', () => {
    // Speed ramps 0 → 48 m/s: every colour bin appears.
    const n = 4000;
    const { rec, strokes, path } = drawMap(circleTrace(n, 30, (k) => (48 * k) / n));
    const colours = new Set(path.map((o) => o.style));
    expect(colours.size).toBe(SPEED_COLOURS.length);
    // A ramp crosses each bin once: one polyline per colour.
    expect(path.filter((o) => o.op === 'moveTo')).toHaveLength(SPEED_COLOURS.length);
    // The slowest colour starts the lap, the fastest ends it.
    expect(path.find((o) => o.op === 'moveTo')!.style).toBe(SPEED_COLOURS[speedBin(0)]);
    expect(path[path.length - 1]!.style).toBe(SPEED_COLOURS[speedBin(48)]);
    // No piece of the path twice, and no gap: each colour starts where the one before ended.
    const segments = strokedSegments(rec, (style) => SPEED_COLOURS.includes(style));
    expect(new Set(segments).size).toBe(segments.length);
    for (let b = 1; b < strokes.length; b++) {
      const end = strokes[b - 1]!.path[strokes[b - 1]!.path.length - 1]!;
      const start = strokes[b]!.path[0]!;
      expect([start.op, start.x, start.y]).toEqual(['moveTo', end.x, end.y]);
    }
  });
});
