/**
 * The heads-up display, drawn on the canvas in CSS pixels: a tachometer with the redline and
 * the gear (R, N, 1…n), the speed in km/h or mph, the pedals, the model switches that are on,
 * the view settings, the drivetrain chips (the aids switched on, lit while they act, and a
 * differential that is not open: ./hud-aids), a scale bar in metres, and a pause banner.
 *
 * The parts that change rarely (the tachometer dial, the switch chips) are drawn once into
 * offscreen canvases and redrawn only when what they show changes; each frame draws only the
 * needle, the numbers and the bars.
 *
 * Where each part goes is worked out once per size and mode (`layout`, CSS px from the
 * canvas's top left, by name; the chips by their switch): on a narrow view (a phone) the
 * tachometer and the speed shrink and the chips take short labels; with the touch controls
 * on screen the tachometer, the speed and the scale bar move up above the buttons and the
 * chips leave the top right corner to the Help button. Nothing the HUD draws overlaps
 * another of its parts or a touch button.
 */
import type { ModelParams } from 'car-physics-engine/schema';
import { HudAids } from './hud-aids';
import type { HudInfo, SpeedUnit } from './hud-types';
import type { Rect } from './rect';
import { type Chip, chipList } from './hud-chips';
import { gearLabel } from './labels';

export { gearLabel } from './labels';
export type { HudInfo, SpeedUnit } from './hud-types';
export type { Rect } from './rect';

/** m/s → km/h. */
export const MPS_TO_KMH = 3.6;
/** m/s → mph (1 mile = 1609.344 m). */
export const MPS_TO_MPH = 3600 / 1609.344;

/** Views narrower than this (CSS px) get the compact HUD. */
export const COMPACT_WIDTH_PX = 600;
/**
 * Room the touch buttons take at the bottom of the view, CSS px (see style.css: 72 px
 * buttons 12 px from the edges, and on the right a 44 px handbrake 8 px above them).
 */
export const TOUCH_BOTTOM_LEFT_PX = 96;
export const TOUCH_BOTTOM_RIGHT_PX = 148;
/** Room of the touch Help button in the top right corner, CSS px. */
export const TOUCH_TOP_RIGHT_PX = 60;

/** Speed in the chosen unit. */
export function speedIn(units: SpeedUnit, mps: number): number {
  return mps * (units === 'kmh' ? MPS_TO_KMH : MPS_TO_MPH);
}

/** A length near `targetM` from the series 1, 2, 5 × 10ⁿ, m (for the scale bar). */
export function niceLengthM(targetM: number): number {
  const e = Math.pow(10, Math.floor(Math.log10(targetM)));
  const f = targetM / e;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * e;
}

// Strings of small integers, made once each (no string building per frame).
const INT_STR: string[] = [];
function intStr(n: number): string {
  if (n < 0 || n >= 2000) return String(n);
  return (INT_STR[n] ??= String(n));
}

const FONT = 'system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';
// Font strings made once (a template literal per frame would be a new string per frame).
const F10 = `10px ${FONT}`;
const F10B = `bold 10px ${FONT}`;
const F12 = `12px ${FONT}`;
const F12B = `bold 12px ${FONT}`;
const F13 = `13px ${FONT}`;
const F22B = `bold 22px ${FONT}`;
const F30B = `bold 30px ${FONT}`;
const F44B = `bold 44px ${FONT}`;
const PEDAL_COLORS = ['#3ccf6e', '#ff4a3d', '#ffb020'] as const;
const TACH_R = 74;
const SWEEP_START = (3 * Math.PI) / 4;
const SWEEP = (3 * Math.PI) / 2;

/** Creates an offscreen canvas of a size in device pixels. */
export type CanvasFactory = (w: number, h: number) => HTMLCanvasElement | OffscreenCanvas;

type Ctx2D = CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;

function ctxOf(c: HTMLCanvasElement | OffscreenCanvas): Ctx2D {
  const ctx = c.getContext('2d') as Ctx2D | null;
  if (!ctx) throw new Error('2-D canvas context unavailable');
  return ctx;
}

const rect = (): Rect => ({ x: 0, y: 0, width: 0, height: 0 });
const setRect = (r: Rect, x: number, y: number, w: number, h: number): void => {
  r.x = x;
  r.y = y;
  r.width = w;
  r.height = h;
};

/** Draws the HUD; caches its static parts. */
export class Hud {
  /**
   * Where each part is, CSS px from the canvas's top left (as last drawn): 'tach', 'speed',
   * 'scale', 'chips' (the block), 'hint' (the help hint, desktop only), 'paused' (while
   * paused). A part not shown has width and height 0.
   */
  readonly parts: Readonly<Record<'tach' | 'speed' | 'scale' | 'chips' | 'hint' | 'paused', Rect>> =
    {
      tach: rect(),
      speed: rect(),
      scale: rect(),
      chips: rect(),
      hint: rect(),
      paused: rect(),
    };
  /**
   * Each chip's rectangle by its switch's name ('drive', 'tyre', 'sound', …, and the
   * drivetrain chips above the speed: 'abs', 'tcs', 'esc', 'differential'), CSS px.
   */
  readonly chipRects = new Map<string, Rect>();
  private readonly aidChips = new HudAids();
  private dial: HTMLCanvasElement | OffscreenCanvas | null = null;
  private dialRedline = Number.NaN;
  private dialDpr = 0;
  private scaleLenM = Number.NaN;
  private scaleLabel = '';
  private chips: HTMLCanvasElement | OffscreenCanvas | null = null;
  private chipsModel: Readonly<ModelParams> | null = null;
  private chipsFlags = -1;
  private chipsGamepad = '';
  private chipsDpr = 0;
  private chipsMaxW = 0;
  private chipsW = 0;
  private chipsH = 0;
  private hintW = 0;
  /** Size and mode the layout was made for. */
  private layoutW = -1;
  private layoutH = -1;
  private layoutTouch = false;
  /** Tachometer and speed box scale (1 on a desktop, smaller on a phone). */
  private k = 1;

  constructor(private readonly createCanvas: CanvasFactory) {}

  /** The drivetrain chips as last drawn: name, text, lit (an aid acting). Allocates. */
  aidChipStates(): { name: string; text: string; lit: boolean }[] {
    return this.aidChips.states();
  }

  /**
   * Room kept free at the top of the view for a bar laid over it (the replay's transport),
   * CSS px: the chips and the PAUSED banner start below it.
   */
  topInsetCss = 0;
  /** Top of the chips as last built, CSS px. */
  private chipsY = CHIPS_Y;

  /** Bottom of the switch chips as last drawn, CSS px from the top (0 before the first draw). */
  get chipsBottomCss(): number {
    return this.chips ? this.chipsY + this.chipsH : 0;
  }

  /** Draws onto `ctx`, whose transform must be the CSS-pixel one (scale dpr). */
  draw(
    ctx: CanvasRenderingContext2D,
    info: HudInfo,
    wCss: number,
    hCss: number,
    dpr: number,
  ): void {
    const compact = wCss < COMPACT_WIDTH_PX;
    // The chips wrap to the view's width, less the margins (and the Help button's corner).
    const chipsMaxW = wCss - 24 - (info.touch ? TOUCH_TOP_RIGHT_PX : 0);
    this.drawChips(ctx, info, dpr, chipsMaxW, compact);
    if (this.layoutW !== wCss || this.layoutH !== hCss || this.layoutTouch !== info.touch) {
      this.layout(ctx, wCss, hCss, info.touch, compact);
    }
    this.drawTach(ctx, info, dpr);
    this.drawSpeed(ctx, info);
    if (info.aids) {
      // Above the speed box, clear of the scale bar on the right.
      const sp = this.parts.speed;
      const limit = Math.min(compact ? sp.width + 12 : 200, this.parts.scale.x - 8 - sp.x);
      this.aidChips.draw(ctx, info.aids, sp.x, sp.y - 6, limit, compact, this.chipRects);
    }
    this.drawScale(ctx, info);
    const pz = this.parts.paused;
    if (info.paused) this.drawPaused(ctx, wCss, info.touch);
    else pz.width = pz.height = 0;
    const hint = this.parts.hint;
    if (hint.width > 0) {
      ctx.font = F12;
      ctx.textAlign = 'right';
      ctx.textBaseline = 'bottom';
      ctx.fillStyle = 'rgba(255,255,255,0.7)';
      ctx.fillText('H or ? for help', hint.x + hint.width, hint.y + hint.height);
    }
  }

  /** Places the tachometer, the speed, the scale bar and the help hint for this size and mode. */
  private layout(
    ctx: CanvasRenderingContext2D,
    wCss: number,
    hCss: number,
    touch: boolean,
    compact: boolean,
  ): void {
    this.layoutW = wCss;
    this.layoutH = hCss;
    this.layoutTouch = touch;
    const k = compact ? 0.62 : 1;
    this.k = k;
    const size = 2 * (TACH_R + 8) * k;
    const left = touch ? TOUCH_BOTTOM_LEFT_PX : 0;
    const right = touch ? TOUCH_BOTTOM_RIGHT_PX : 0;
    const y0 = hCss - size - (touch ? left + 4 : 14);
    const x0 = compact ? 10 : 14;
    setRect(this.parts.tach, x0, y0, size, size);
    // The speed box sits beside the tachometer, its bottom level with the dial's.
    const sw = 150 * k;
    const sh = 74 * k;
    setRect(this.parts.speed, x0 + size + 6 * k, y0 + size - sh - (compact ? 0 : 4), sw, sh);
    // The scale bar bottom right (above the touch buttons); its width follows the zoom, so its
    // rectangle is the widest it can be (a 160 px bar and its label).
    const sy = hCss - 18 - right;
    setRect(this.parts.scale, wCss - 16 - 160, sy - 20, 160, 22);
    ctx.font = F12;
    this.hintW ||= Math.ceil(ctx.measureText('H or ? for help').width);
    if (touch) setRect(this.parts.hint, 0, 0, 0, 0);
    else setRect(this.parts.hint, wCss - 16 - this.hintW, hCss - 44 - 14, this.hintW, 14);
  }

  private buildDial(redline: number, dpr: number): void {
    const size = 2 * (TACH_R + 8);
    const c = this.createCanvas(Math.ceil(size * dpr), Math.ceil(size * dpr));
    const g = ctxOf(c);
    g.scale(dpr, dpr);
    const cx = size / 2;
    const cy = size / 2;
    const maxRpm = Math.ceil((redline + 500) / 1000) * 1000;
    g.fillStyle = 'rgba(12,14,18,0.72)';
    g.beginPath();
    g.arc(cx, cy, TACH_R + 6, 0, 2 * Math.PI);
    g.fill();
    // Red zone from the redline to the end of the scale.
    const a0 = SWEEP_START + (SWEEP * redline) / maxRpm;
    g.strokeStyle = '#e0302a';
    g.lineWidth = 7;
    g.beginPath();
    g.arc(cx, cy, TACH_R - 6, a0, SWEEP_START + SWEEP);
    g.stroke();
    g.strokeStyle = 'rgba(255,255,255,0.85)';
    g.fillStyle = 'rgba(255,255,255,0.9)';
    g.font = F12B;
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    for (let rpm = 0; rpm <= maxRpm; rpm += 500) {
      const a = SWEEP_START + (SWEEP * rpm) / maxRpm;
      const major = rpm % 1000 === 0;
      const r0 = major ? TACH_R - 14 : TACH_R - 9;
      g.lineWidth = major ? 2 : 1;
      g.beginPath();
      g.moveTo(cx + r0 * Math.cos(a), cy + r0 * Math.sin(a));
      g.lineTo(cx + (TACH_R - 2) * Math.cos(a), cy + (TACH_R - 2) * Math.sin(a));
      g.stroke();
      if (major) {
        const rl = TACH_R - 24;
        g.fillText(String(rpm / 1000), cx + rl * Math.cos(a), cy + rl * Math.sin(a));
      }
    }
    g.font = F10;
    g.fillStyle = 'rgba(255,255,255,0.6)';
    g.fillText('×1000 rpm', cx, cy + 40);
    this.dial = c;
  }

  private drawTach(ctx: CanvasRenderingContext2D, info: HudInfo, dpr: number): void {
    if (!this.dial || this.dialRedline !== info.redlineRpm || this.dialDpr !== dpr) {
      this.buildDial(info.redlineRpm, dpr);
      this.dialRedline = info.redlineRpm;
      this.dialDpr = dpr;
    }
    const r = this.parts.tach;
    const k = this.k;
    ctx.save();
    ctx.translate(r.x, r.y);
    ctx.scale(k, k);
    const size = 2 * (TACH_R + 8);
    ctx.drawImage(this.dial!, 0, 0, size, size);
    const cx = size / 2;
    const cy = size / 2;
    const maxRpm = Math.ceil((info.redlineRpm + 500) / 1000) * 1000;
    const rpm = info.engineRpm < 0 ? 0 : info.engineRpm > maxRpm ? maxRpm : info.engineRpm;
    const a = SWEEP_START + (SWEEP * rpm) / maxRpm;
    ctx.strokeStyle = info.engineRpm >= info.redlineRpm - 150 ? '#ff4a3d' : '#ffb020';
    ctx.lineWidth = 3;
    ctx.lineCap = 'round';
    ctx.beginPath();
    ctx.moveTo(cx - 10 * Math.cos(a), cy - 10 * Math.sin(a));
    ctx.lineTo(cx + (TACH_R - 10) * Math.cos(a), cy + (TACH_R - 10) * Math.sin(a));
    ctx.stroke();
    ctx.fillStyle = '#222';
    ctx.beginPath();
    ctx.arc(cx, cy, 5, 0, 2 * Math.PI);
    ctx.fill();
    // Gear.
    ctx.font = F30B;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillStyle = info.gear < 0 ? '#ffd24a' : '#ffffff';
    ctx.fillText(gearLabel(info.gear), cx, cy + 14);
    ctx.font = F10B;
    ctx.fillStyle = info.autoShift ? '#7fd3ff' : '#ffb020';
    ctx.fillText(info.autoShift ? 'AUTO' : 'MANUAL', cx, cy + 56);
    ctx.restore();
  }

  private drawSpeed(ctx: CanvasRenderingContext2D, info: HudInfo): void {
    const r = this.parts.speed;
    const k = this.k;
    ctx.save();
    ctx.translate(r.x, r.y);
    ctx.scale(k, k);
    const v = Math.round(speedIn(info.units, info.speedMps));
    ctx.fillStyle = 'rgba(12,14,18,0.72)';
    ctx.fillRect(0, 0, 150, 74);
    ctx.font = F44B;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'alphabetic';
    ctx.fillStyle = '#ffffff';
    ctx.fillText(intStr(v), 10, 46);
    ctx.font = F13;
    ctx.fillStyle = 'rgba(255,255,255,0.7)';
    ctx.fillText(info.units === 'kmh' ? 'km/h' : 'mph', 10, 67);
    // Pedal bars: throttle, brake, handbrake.
    const bx = 110;
    const bh = 60;
    const by = 6;
    for (let i = 0; i < 3; i++) {
      ctx.fillStyle = 'rgba(255,255,255,0.15)';
      ctx.fillRect(bx + i * 12, by, 8, bh);
      const f = i === 0 ? info.throttle : i === 1 ? info.brake : info.handbrake;
      ctx.fillStyle = PEDAL_COLORS[i]!;
      ctx.fillRect(bx + i * 12, by + bh * (1 - f), 8, bh * f);
    }
    ctx.restore();
  }

  private buildChips(info: HudInfo, dpr: number, maxWidthCss: number, compact: boolean): void {
    const list = chipList(info, compact);
    const top = CHIPS_Y + this.topInsetCss;
    const font = compact ? F10 : F12;
    const pad = compact ? 4 : 6;
    const h = compact ? 16 : 20;
    const gap = compact ? 4 : 5;
    // Measure with a scratch context first, then wrap each group of chips into lines that
    // fit the view (a narrow view beside the side columns gets two or three lines).
    const probe = ctxOf(this.createCanvas(1, 1));
    probe.font = font;
    const limit = Math.max(120, maxWidthCss);
    type Placed = Chip & { x: number; y: number; w: number };
    const placed: Placed[] = [];
    let y = 0;
    let w = 0;
    for (const group of [0, 1] as const) {
      let x = 0;
      for (const chip of list) {
        if (chip.group !== group) continue;
        const tw = probe.measureText(chip.text).width + 2 * pad;
        if (x > 0 && x + tw > limit) {
          x = 0;
          y += h + gap;
        }
        placed.push({ ...chip, x, y, w: tw });
        x += tw + gap;
        w = Math.max(w, x);
      }
      y += h + gap;
    }
    w = Math.ceil(w + 4);
    const H = y + 4;
    const c = this.createCanvas(Math.ceil(w * dpr), Math.ceil(H * dpr));
    const g = ctxOf(c);
    g.scale(dpr, dpr);
    g.font = font;
    g.textBaseline = 'middle';
    this.chipRects.clear();
    for (const { name, text, on, group, x, y: cy, w: tw } of placed) {
      const color = group === 0 ? 'rgba(40,110,70,0.85)' : 'rgba(40,70,120,0.85)';
      g.fillStyle = on ? color : 'rgba(12,14,18,0.55)';
      g.beginPath();
      g.roundRect(x, cy, tw, h, 6);
      g.fill();
      g.fillStyle = on ? '#ffffff' : 'rgba(255,255,255,0.45)';
      g.fillText(text, x + pad, cy + h / 2 + 0.5);
      if (!on) {
        g.strokeStyle = 'rgba(255,255,255,0.45)';
        g.lineWidth = 1;
        g.beginPath();
        g.moveTo(x + pad, cy + h / 2);
        g.lineTo(x + tw - pad, cy + h / 2);
        g.stroke();
      }
      this.chipRects.set(name, { x: CHIPS_X + x, y: top + cy, width: tw, height: h });
    }
    this.chips = c;
    this.chipsW = w;
    this.chipsH = H;
    this.chipsY = top;
    setRect(this.parts.chips, CHIPS_X, top, w, H);
  }

  private drawChips(
    ctx: CanvasRenderingContext2D,
    info: HudInfo,
    dpr: number,
    maxWidthCss: number,
    compact: boolean,
  ): void {
    const flags =
      (info.shaping ? 1 : 0) |
      (info.camera === 'rotating' ? 2 : 0) |
      (info.sound ? 4 : 0) |
      (compact ? 8 : 0);
    if (
      !this.chips ||
      this.chipsModel !== info.model ||
      this.chipsFlags !== flags ||
      this.chipsGamepad !== info.gamepad ||
      this.chipsDpr !== dpr ||
      this.chipsMaxW !== maxWidthCss ||
      this.chipsY !== CHIPS_Y + this.topInsetCss
    ) {
      this.buildChips(info, dpr, maxWidthCss, compact);
      this.chipsModel = info.model;
      this.chipsFlags = flags;
      this.chipsGamepad = info.gamepad;
      this.chipsDpr = dpr;
      this.chipsMaxW = maxWidthCss;
    }
    ctx.drawImage(this.chips!, CHIPS_X, this.chipsY, this.chipsW, this.chipsH);
  }

  private drawScale(ctx: CanvasRenderingContext2D, info: HudInfo): void {
    const lenM = niceLengthM(120 / info.pxPerM);
    const lenPx = lenM * info.pxPerM;
    const r = this.parts.scale;
    const x1 = r.x + r.width;
    const x0 = x1 - lenPx;
    const y = r.y + r.height - 2;
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 2;
    ctx.lineCap = 'butt';
    ctx.beginPath();
    ctx.moveTo(x0, y - 6);
    ctx.lineTo(x0, y);
    ctx.lineTo(x1, y);
    ctx.lineTo(x1, y - 6);
    ctx.stroke();
    ctx.font = F12;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    ctx.fillStyle = '#ffffff';
    if (lenM !== this.scaleLenM) {
      this.scaleLenM = lenM;
      this.scaleLabel = `${lenM} m`;
    }
    ctx.fillText(this.scaleLabel, (x0 + x1) / 2, y - 4);
  }

  private drawPaused(ctx: CanvasRenderingContext2D, wCss: number, touch: boolean): void {
    const w = Math.min(260, wCss - 24);
    const x = (wCss - w) / 2;
    const y = Math.max(70 + this.topInsetCss, this.chipsBottomCss + 8);
    setRect(this.parts.paused, x, y, w, 54);
    ctx.fillStyle = 'rgba(12,14,18,0.8)';
    ctx.fillRect(x, y, w, 54);
    ctx.font = F22B;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    ctx.fillStyle = '#ffd24a';
    ctx.fillText('PAUSED', wCss / 2, y + 6);
    ctx.font = F12;
    ctx.fillStyle = 'rgba(255,255,255,0.8)';
    ctx.fillText(touch ? 'tap ? for help' : 'P resume  ·  . step one frame', wCss / 2, y + 34);
  }
}

/** Top left of the chips, CSS px. */
const CHIPS_X = 12;
const CHIPS_Y = 10;
