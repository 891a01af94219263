/**
 * Shared pieces of the render tests: a HUD snapshot with every field set, a rectangle overlap
 * test and the touch buttons as style.css places them (render.test.ts, hud-aids.test.ts);
 * a canvas whose 2-D context records what is stroked (ground-cache.test.ts,
 * track-map.test.ts).
 */
import { defaultParams } from '../../packages/car-physics-engine/src/physics/schema';
import type { HudInfo } from '../../src/render/hud';

/** A HUD snapshot: 20 m/s in third at 5000 rpm, full throttle, every field set; `over` wins. */
export const hudInfo = (over: Partial<HudInfo> = {}): HudInfo => ({
  speedMps: 20,
  vLongMps: 20,
  units: 'kmh',
  engineRpm: 5000,
  redlineRpm: 6000,
  gear: 3,
  autoShift: true,
  throttle: 1,
  brake: 0,
  handbrake: 0,
  model: defaultParams().model,
  shaping: true,
  camera: 'northUp',
  sound: false,
  gamepad: '',
  paused: false,
  pxPerM: 10,
  touch: false,
  ...over,
});

/** A rectangle in CSS px. */
export type R = { x: number; y: number; width: number; height: number };

/** Whether two rectangles share some area (touching edges do not count). */
export const overlap = (a: R, b: R): boolean =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

/** The touch buttons as style.css places them in a w × h view. */
export const touchButtons = (w: number, h: number): Record<string, R> => ({
  'Steer left': { x: 12, y: h - 84, width: 72, height: 72 },
  'Steer right': { x: 92, y: h - 84, width: 72, height: 72 },
  Brake: { x: w - 164, y: h - 84, width: 72, height: 72 },
  Throttle: { x: w - 84, y: h - 84, width: 72, height: 72 },
  Handbrake: { x: w - 164, y: h - 136, width: 152, height: 44 },
  Help: { x: w - 48, y: 8, width: 40, height: 40 },
});

/** One operation of a recorded path. */
export type PathOp = { op: 'moveTo' | 'lineTo'; x: number; y: number };

/** What a recording context saw: each stroke's style and path, the transforms, the copies. */
export interface Recording {
  strokes: { style: string; path: PathOp[] }[];
  transforms: number[][];
  /** drawImage's arguments after the source. */
  blits: number[][];
  /** The rectangles clipped to (rect then clip), x, y, width, height. */
  clips: number[][];
  /** How many times the canvas's width or height was set (each costs a new backing store). */
  sizeSets: number;
}

/**
 * A canvas whose 2-D context records each stroke of the current path (a stroke of a Path2D
 * records an empty path), every setTransform, drawImage and rectangle clip, and the canvas
 * every size set; every other call does nothing.
 */
export function recordingCanvas() {
  const rec: Recording = { strokes: [], transforms: [], blits: [], clips: [], sizeSets: 0 };
  let path: PathOp[] = [];
  let rect: number[] = [];
  const ctx = {
    strokeStyle: '',
    fillStyle: '',
    lineWidth: 1,
    lineCap: 'butt',
    lineJoin: 'miter',
    globalAlpha: 1,
    canvas: null as unknown,
    setTransform: (...m: number[]) => rec.transforms.push(m),
    fillRect() {},
    clearRect() {},
    setLineDash() {},
    beginPath: () => {
      path = [];
      rect = [];
    },
    rect: (...r: number[]) => {
      rect = r;
    },
    clip: () => rec.clips.push(rect),
    save() {},
    restore() {},
    moveTo: (x: number, y: number) => path.push({ op: 'moveTo', x, y }),
    lineTo: (x: number, y: number) => path.push({ op: 'lineTo', x, y }),
    arc() {},
    closePath() {},
    fill() {},
    stroke: (p?: unknown) =>
      rec.strokes.push({ style: String(ctx.strokeStyle), path: p === undefined ? [...path] : [] }),
    drawImage: (_src: unknown, ...a: number[]) => rec.blits.push(a),
  };
  let width = 0;
  let height = 0;
  const canvas = {
    get width() {
      return width;
    },
    set width(v: number) {
      width = v;
      rec.sizeSets++;
    },
    get height() {
      return height;
    },
    set height(v: number) {
      height = v;
      rec.sizeSets++;
    },
    getContext: () => ctx,
  };
  ctx.canvas = canvas;
  return {
    canvas: canvas as unknown as HTMLCanvasElement,
    ctx: ctx as unknown as CanvasRenderingContext2D,
    rec,
  };
}

/** The segments stroked in styles that `style` accepts, as "x0,y0,x1,y1", in order. */
export function strokedSegments(rec: Recording, style: (s: string) => boolean): string[] {
  const out: string[] = [];
  for (const s of rec.strokes) {
    if (!style(s.style)) continue;
    for (let i = 1; i < s.path.length; i++) {
      const a = s.path[i - 1]!;
      const b = s.path[i]!;
      if (b.op === 'lineTo') out.push(`${a.x},${a.y},${b.x},${b.y}`);
    }
  }
  return out;
}
