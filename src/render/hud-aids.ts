/**
 * The HUD's drivetrain chips, above the speed box: "ABS", "TCS", "ESC" for each aid that is
 * switched on (dim while it waits, lit amber while it acts), and "LSD" or "LOCKED DIFF" for a
 * differential that is not open. They change from frame to frame, so they are drawn every
 * frame (a few rounded rectangles and words); their widths are measured once per font.
 *
 * They sit in rows above the speed box, beside the tachometer, the last row on the box, no
 * row wider than the room left of the scale bar; each chip's rectangle goes into the HUD's chip map by
 * name ('abs', 'tcs', 'esc', 'differential'), so the layout checks cover them.
 */
import { AID_CHIPS, differentialLabel } from './aid-activity';
import type { Rect } from './rect';

/** What the drivetrain chips show (the HUD info's `aids`). */
export interface HudAidsInfo {
  /** The `aids` switches (the parameters' group object). */
  readonly on: Readonly<Record<string, unknown>>;
  /** Each aid's shown activity, AID_CHIPS order (AidActivity.level), 0…1: > 0 lights it. */
  readonly level: ArrayLike<number>;
  /** `drivetrain.differential`. */
  readonly differential: string;
}

/** The chip names in the layout, besides the aids' keys. */
export const DIFFERENTIAL_CHIP = 'differential';

const FONT = 'system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';
const F10B = `bold 10px ${FONT}`;
const F12B = `bold 12px ${FONT}`;
const AMBER = '#ffb020';

interface Slot {
  readonly name: string;
  /** The aid's index in AID_CHIPS, −1 for the differential. */
  readonly aid: number;
  readonly rect: Rect;
  text: string;
  shown: boolean;
}

/** Lays out and draws the drivetrain chips. */
export class HudAids {
  private readonly slots: Slot[] = [
    ...AID_CHIPS.map((c, i) => ({
      name: c.key,
      aid: i,
      rect: { x: 0, y: 0, width: 0, height: 0 },
      text: c.label,
      shown: false,
    })),
    {
      name: DIFFERENTIAL_CHIP,
      aid: -1,
      rect: { x: 0, y: 0, width: 0, height: 0 },
      text: '',
      shown: false,
    },
  ];
  private readonly widths = new Map<string, number>();
  /** Whether each shown aid chip was lit in the last draw, by slot. */
  private readonly lit: boolean[] = [];
  private widthFont = '';
  /** What the last layout was made for. */
  private laidOn: Readonly<Record<string, unknown>> | null = null;
  private laidDiff = '';
  private laidX = Number.NaN;
  private laidBottom = Number.NaN;
  private laidLimit = Number.NaN;
  private laidCompact = false;

  /**
   * Draws the chips in rows upwards from `bottom`, starting at `x`, each row at most `limit`
   * wide, and puts each shown chip's rectangle in `chipRects` (and takes the others out).
   */
  draw(
    ctx: CanvasRenderingContext2D,
    info: HudAidsInfo,
    x: number,
    bottom: number,
    limit: number,
    compact: boolean,
    chipRects: Map<string, Rect>,
  ): void {
    const font = compact ? F10B : F12B;
    const h = compact ? 16 : 20;
    const pad = compact ? 4 : 6;
    ctx.font = font;
    if (
      info.on !== this.laidOn ||
      info.differential !== this.laidDiff ||
      x !== this.laidX ||
      bottom !== this.laidBottom ||
      limit !== this.laidLimit ||
      compact !== this.laidCompact
    ) {
      this.layout(ctx, info, x, bottom, limit, compact, font, h, pad);
    }
    ctx.textBaseline = 'middle';
    ctx.textAlign = 'left';
    for (const s of this.slots) {
      if (!s.shown) {
        chipRects.delete(s.name);
        continue;
      }
      chipRects.set(s.name, s.rect);
      const r = s.rect;
      const lit = s.aid >= 0 && (info.level[s.aid] ?? 0) > 0;
      this.lit[s.aid + 1] = lit;
      ctx.beginPath();
      ctx.roundRect(r.x, r.y, r.width, r.height, 6);
      if (s.aid < 0) {
        ctx.fillStyle = 'rgba(40,70,120,0.9)';
        ctx.fill();
        ctx.fillStyle = '#ffffff';
      } else if (lit) {
        ctx.fillStyle = AMBER;
        ctx.fill();
        ctx.fillStyle = '#1a1200';
      } else {
        ctx.fillStyle = 'rgba(12,14,18,0.78)';
        ctx.fill();
        ctx.strokeStyle = AMBER;
        ctx.lineWidth = 1;
        ctx.stroke();
        ctx.fillStyle = '#ffd37a';
      }
      ctx.fillText(s.text, r.x + pad, r.y + r.height / 2 + 0.5);
    }
  }

  /**
   * The chips as last drawn, in order: name, text and whether lit (an aid acting; the
   * differential's chip is never lit). For tests and the page's hook; allocates.
   */
  states(): { name: string; text: string; lit: boolean }[] {
    return this.slots
      .filter((s) => s.shown)
      .map((s) => ({ name: s.name, text: s.text, lit: this.lit[s.aid + 1] === true }));
  }

  /** Whether each chip shows, its text and its place. */
  private layout(
    ctx: CanvasRenderingContext2D,
    info: HudAidsInfo,
    x0: number,
    bottom: number,
    limit: number,
    compact: boolean,
    font: string,
    h: number,
    pad: number,
  ): void {
    this.laidOn = info.on;
    this.laidDiff = info.differential;
    this.laidX = x0;
    this.laidBottom = bottom;
    this.laidLimit = limit;
    this.laidCompact = compact;
    if (font !== this.widthFont) {
      this.widths.clear();
      this.widthFont = font;
    }
    const gap = compact ? 4 : 5;
    const diff = differentialLabel(info.differential);
    // First the rows (left to right, wrapping at the limit), then the block's place: its
    // last row sits on `bottom`, so the chips read in order from the top left.
    let x = 0;
    let row = 0;
    for (const s of this.slots) {
      if (s.aid >= 0) s.shown = info.on[AID_CHIPS[s.aid]!.key] === true;
      else {
        s.shown = diff !== null;
        s.text = diff ? (compact ? diff.short : diff.long) : '';
      }
      if (!s.shown) continue;
      let tw = this.widths.get(s.text);
      if (tw === undefined) {
        tw = Math.ceil(ctx.measureText(s.text).width) + 2 * pad;
        this.widths.set(s.text, tw);
      }
      if (x > 0 && x + tw > limit) {
        x = 0;
        row++;
      }
      const r = s.rect;
      r.x = x0 + x;
      r.y = row;
      r.width = tw;
      r.height = h;
      x += tw + gap;
    }
    const top = bottom - h - row * (h + gap);
    for (const s of this.slots) if (s.shown) s.rect.y = top + s.rect.y * (h + gap);
  }
}
