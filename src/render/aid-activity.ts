/**
 * What the HUD's aid chips show, from the schema and the channels: one chip per switch of the
 * `aids` group that has an activity channel (`abs` → `absActive`), so an aid added later gets
 * its chip by itself, and one for a differential that is not open.
 *
 * An aid acts in short bursts (ABS releases and reapplies a wheel's brake many times a
 * second), and a frame shows the state of one step out of about sixteen; so the activity is
 * taken as the largest over every step since the last frame, and a chip stays lit for
 * `HOLD_S` of simulated time after the aid last acted, long enough to see. Paused, it stays
 * as it was. Nothing here allocates per step or per frame.
 */
import { type CarState, CHANNELS } from 'car-physics-engine';
import { SCHEMA } from 'car-physics-engine/schema';

/** One aid's chip: the switch (`aids.<key>`), its label and the state field of its activity. */
export interface AidChipSpec {
  /** The switch's key in the `aids` group, also the chip's name in the HUD's layout. */
  readonly key: string;
  /** What the chip says: the aid's abbreviation. */
  readonly label: string;
  /** The channel (and CarState field) of how much it acts, 0…1. */
  readonly channel: string;
}

const ABBREVIATIONS: Readonly<Record<string, string>> = { abs: 'ABS', tcs: 'TCS', esc: 'ESC' };

/** Every aid with a chip, in schema order: the boolean switches with an `<key>Active` channel. */
export const AID_CHIPS: readonly AidChipSpec[] = Object.entries(SCHEMA.aids)
  .filter(([key, spec]) => {
    const s = spec as { kind: string };
    return s.kind === 'boolean' && CHANNELS.some((c) => c.name === `${key}Active`);
  })
  .map(([key]) => ({
    key,
    label: ABBREVIATIONS[key] ?? key.toUpperCase(),
    channel: `${key}Active`,
  }));

/** The differential chip's text, long and short; null for an open differential (no chip). */
export function differentialLabel(kind: string): { long: string; short: string } | null {
  switch (kind) {
    case 'open':
      return null;
    case 'locked':
      return { long: 'LOCKED DIFF', short: 'LOCKED' };
    case 'limitedSlip':
      return { long: 'LSD', short: 'LSD' };
    default:
      return { long: kind.toUpperCase(), short: kind.toUpperCase() };
  }
}

/** How long a chip stays lit after its aid last acted, s of simulated time. */
export const HOLD_S = 0.25;

/** The aids' activity as the chips show it, sampled on every step, shown once per frame. */
export class AidActivity {
  /** Largest activity of each aid (AID_CHIPS order) since the last frame, 0…1. */
  private readonly peak = new Float64Array(AID_CHIPS.length);
  /** Simulated time each chip stays lit for, s (> 0: lit). */
  private readonly lit = new Float64Array(AID_CHIPS.length);
  /** What each chip shows this frame: the activity, held (0 when idle), 0…1. */
  readonly level = new Float64Array(AID_CHIPS.length);
  private readonly fields = AID_CHIPS.map((c) => c.channel);

  /** After every physics step: keeps the largest activity since the last frame. */
  sample(s: Readonly<CarState>): void {
    const st = s as unknown as Readonly<Record<string, number>>;
    for (let i = 0; i < this.fields.length; i++) {
      const f = this.fields[i]!;
      // The state's known activity fields by name: a read by computed name boxes the double
      // it returns (48 B a step for the three), a named read does not. Another aid's field,
      // added later, is still read (by its name, boxed) until it is named here.
      const v =
        f === 'absActive'
          ? s.absActive
          : f === 'tcsActive'
            ? s.tcsActive
            : f === 'escActive'
              ? s.escActive
              : (st[f] ?? 0);
      if (v > this.peak[i]!) this.peak[i] = v;
    }
  }

  /** Once per drawn frame, with the simulated time since the last one, s (0 while paused). */
  frame(simDtS: number): void {
    if (simDtS <= 0) return;
    for (let i = 0; i < this.peak.length; i++) {
      const p = this.peak[i]!;
      if (p > 0) {
        this.lit[i] = HOLD_S;
        this.level[i] = p;
      } else {
        this.lit[i] = Math.max(0, this.lit[i]! - simDtS);
        if (this.lit[i] === 0) this.level[i] = 0;
      }
      this.peak[i] = 0;
    }
  }

  /** Forgets every activity (a reset). */
  clear(): void {
    this.peak.fill(0);
    this.lit.fill(0);
    this.level.fill(0);
  }
}
