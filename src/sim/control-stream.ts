/**
 * The controls of a drive, step by step, stored compactly: one record per step on which a
 * control changed or a gear was requested, packed into a byte array that grows by doubling.
 * An hour at 1 kHz with the steering changing on most steps fits in a few megabytes (the
 * replay benchmark, bench/replay-bench.ts, measures it), where one object per change took
 * about 150 bytes.
 *
 * A record: a header byte (bits 0–3: which of throttle, brake, steer, handbrake changed;
 * bit 4: a gear request; bits 5–7: the steps since the previous record, 1–7, or 0 when a
 * varint of them follows), then each changed value, then the gear (+1, one byte). A value on
 * the 1/65536 grid whose previous value is on it too is the difference in grid units, zigzag
 * varint-coded and shifted left by one (1 byte for most steps of a steering ramp); any other
 * double is the byte 1 followed by its 8 bytes, so every value reads back bit for bit.
 *
 * Reading: a `ControlCursor` walks the records step by step without allocating, and seeks by
 * binary search over checkpoints kept every 256 records (the values and the byte offset there),
 * decoding at most 255 records from one.
 */
import { type Controls, NO_GEAR_REQUEST } from 'car-physics-engine';

/** Grid of the controls the page records, 1/65536 (steer: 9 µrad at 0.6 rad full lock). */
export const CONTROL_GRID = 65536;

/** Rounds a control value (−1…1) to the 1/65536 grid (exactly representable). */
export function quantizeControl(x: number): number {
  return Math.round(x * CONTROL_GRID) / CONTROL_GRID;
}

/**
 * Rounds the four continuous controls of `c` to the grid in place (the page does it before
 * every step, so its recordings pack into about a byte per changed control). quantizeControl
 * written out: a double passed to or returned from a call V8 does not inline is boxed on the
 * heap (16 B each), and this runs every step.
 */
export function quantizeControls(c: Controls): void {
  c.throttle = Math.round(c.throttle * CONTROL_GRID) / CONTROL_GRID;
  c.brake = Math.round(c.brake * CONTROL_GRID) / CONTROL_GRID;
  c.steer = Math.round(c.steer * CONTROL_GRID) / CONTROL_GRID;
  c.handbrake = Math.round(c.handbrake * CONTROL_GRID) / CONTROL_GRID;
}

/** Records between two checkpoints. */
const CHECK_EVERY = 256;
/** Channel order in records and value arrays. */
export const THROTTLE = 0;
export const BRAKE = 1;
export const STEER = 2;
export const HANDBRAKE = 3;

/** The records of one drive (append-only, truncatable). */
export class ControlStream {
  /** The packed records (bytes 0 … byteCount − 1 are valid). */
  bytes = new Uint8Array(1024);
  /** Valid bytes. */
  byteCount = 0;
  /** Records written. */
  recordCount = 0;
  /** Step of the last record (−1 before the first). */
  lastStep = -1;
  /** The values after the last record (NaN before the first). */
  readonly values = new Float64Array(4).fill(Number.NaN);
  /**
   * The values of the next record (`appendNext`, `changedMask`): written here rather than
   * passed as arguments, which V8 boxes (16 B each) at a call it does not inline.
   */
  readonly next = new Float64Array(4);
  /** Checkpoints: step of record r·256, the step before it, its byte offset, the values before it. */
  cpStep = new Float64Array(16);
  cpPrevStep = new Float64Array(16);
  cpOffset = new Float64Array(16);
  cpValues = new Float64Array(64);
  private readonly raw = new Float64Array(1);
  private readonly rawBytes = new Uint8Array(this.raw.buffer);

  /** Bytes held by the stream's arrays (their capacity, not just what is used). */
  get byteLength(): number {
    return (
      this.bytes.byteLength +
      this.cpStep.byteLength +
      this.cpPrevStep.byteLength +
      this.cpOffset.byteLength +
      this.cpValues.byteLength
    );
  }

  /** Forgets every record. */
  clear(): void {
    this.byteCount = 0;
    this.recordCount = 0;
    this.lastStep = -1;
    this.values.fill(Number.NaN);
  }

  /**
   * Appends the record of step `k` (> the last record's step): `mask` says which of the four
   * values (throttle, brake, steer, handbrake) change to `v0…v3`; `gear` is the gear requested
   * by that step, or NO_GEAR_REQUEST. Allocates only when the arrays grow.
   */
  append(
    k: number,
    mask: number,
    v0: number,
    v1: number,
    v2: number,
    v3: number,
    gear: number,
  ): void {
    const n = this.next;
    n[THROTTLE] = v0;
    n[BRAKE] = v1;
    n[STEER] = v2;
    n[HANDBRAKE] = v3;
    this.appendNext(k, mask, gear);
  }

  /**
   * Which of the four values in `next` differ from those after the last record (bits:
   * throttle, brake, steer, handbrake; all before the first record, whose values are NaN).
   */
  changedMask(): number {
    const n = this.next;
    const v = this.values;
    return (
      (n[THROTTLE]! !== v[THROTTLE]! ? 1 : 0) |
      (n[BRAKE]! !== v[BRAKE]! ? 2 : 0) |
      (n[STEER]! !== v[STEER]! ? 4 : 0) |
      (n[HANDBRAKE]! !== v[HANDBRAKE]! ? 8 : 0)
    );
  }

  /**
   * `append` with the values in `next` (throttle, brake, steer, handbrake): what the page's
   * recording calls every step. Allocates only when the arrays grow.
   */
  appendNext(k: number, mask: number, gear: number): void {
    if (!(k > this.lastStep))
      throw new RangeError(`ControlStream: step ${k} is not after ${this.lastStep}`);
    const hasGear = gear !== NO_GEAR_REQUEST;
    if (mask === 0 && !hasGear) return;
    if (this.recordCount % CHECK_EVERY === 0) this.checkpoint(k);
    this.reserve(64);
    const gap = k - this.lastStep;
    const gapCode = gap <= 7 ? gap : 0;
    this.bytes[this.byteCount++] = mask | (hasGear ? 16 : 0) | (gapCode << 5);
    if (gapCode === 0) this.varint(gap);
    if (mask & 1) this.value(THROTTLE);
    if (mask & 2) this.value(BRAKE);
    if (mask & 4) this.value(STEER);
    if (mask & 8) this.value(HANDBRAKE);
    if (hasGear) this.bytes[this.byteCount++] = gear + 1;
    this.lastStep = k;
    this.recordCount++;
  }

  /**
   * Keeps only the records of steps before `k` (a drive taken over at step k goes another
   * way from there).
   */
  truncateBefore(k: number): void {
    if (this.lastStep < k) return;
    const c = new ControlCursor(this);
    c.seek(k);
    // The cursor stands at the first record at or after k: cut there.
    this.byteCount = c.offset;
    this.recordCount = c.recordIndex;
    this.lastStep = c.prevStep;
    for (let i = 0; i < 4; i++) this.values[i] = c.values[i]!;
  }

  private checkpoint(k: number): void {
    const i = this.recordCount / CHECK_EVERY;
    if (i >= this.cpStep.length) {
      const grow = (a: Float64Array, n: number) => {
        const b = new Float64Array(n);
        b.set(a);
        return b;
      };
      const n = this.cpStep.length * 2;
      this.cpStep = grow(this.cpStep, n);
      this.cpPrevStep = grow(this.cpPrevStep, n);
      this.cpOffset = grow(this.cpOffset, n);
      this.cpValues = grow(this.cpValues, 4 * n);
    }
    this.cpStep[i] = k;
    this.cpPrevStep[i] = this.lastStep;
    this.cpOffset[i] = this.byteCount;
    for (let j = 0; j < 4; j++) this.cpValues[4 * i + j] = this.values[j]!;
  }

  private reserve(n: number): void {
    if (this.byteCount + n <= this.bytes.length) return;
    const b = new Uint8Array(this.bytes.length * 2);
    b.set(this.bytes.subarray(0, this.byteCount));
    this.bytes = b;
  }

  private varint(n: number): void {
    let v = n;
    while (v >= 128) {
      this.bytes[this.byteCount++] = (v & 127) | 128;
      v = Math.floor(v / 128);
    }
    this.bytes[this.byteCount++] = v;
  }

  /** Writes value `ch` of `next` (its difference from the last, or its 8 bytes). */
  private value(ch: number): void {
    const x = this.next[ch]!;
    const prev = this.values[ch]!;
    // Both on the grid (x·65536 a whole number in −65536…65536), written out: no call.
    const qx = x * CONTROL_GRID;
    const qp = prev * CONTROL_GRID;
    if (
      qx === Math.round(qx) &&
      qx >= -CONTROL_GRID &&
      qx <= CONTROL_GRID &&
      qp === Math.round(qp) &&
      qp >= -CONTROL_GRID &&
      qp <= CONTROL_GRID
    ) {
      const d = qx - qp;
      const zz = d >= 0 ? 2 * d : -2 * d - 1;
      this.varint(2 * zz);
    } else {
      this.bytes[this.byteCount++] = 1;
      this.raw[0] = x;
      for (let i = 0; i < 8; i++) this.bytes[this.byteCount++] = this.rawBytes[i]!;
    }
    this.values[ch] = x;
  }
}

/**
 * Reads a ControlStream step by step: `controlsAt(k, out)` writes the controls of step k
 * (the values in force and the gear that step requests). Consecutive steps are read in
 * constant time; any other step by a binary search of the checkpoints and at most 255
 * records. Allocates nothing after construction.
 */
export class ControlCursor {
  /** The values in force after the records read so far (NaN before the first). */
  readonly values = new Float64Array(4).fill(Number.NaN);
  /** Byte offset of the next record. */
  offset = 0;
  /** Index of the next record. */
  recordIndex = 0;
  /** Step of the last record read (−1 before the first). */
  prevStep = -1;
  /** Which values the last record read changed (bits: throttle, brake, steer, handbrake). */
  lastMask = 0;
  /** The gear the last record read requests, or NO_GEAR_REQUEST. */
  lastGear = NO_GEAR_REQUEST;
  /** Step of the next record (Infinity after the last). */
  private nextStep = Number.POSITIVE_INFINITY;
  /** Step index the cursor is at: the records of steps before it are read. */
  private at = 0;
  /** Gear requested by the last record read, and its step. */
  private gear = NO_GEAR_REQUEST;
  private gearStep = -1;
  private readonly raw = new Float64Array(1);
  private readonly rawBytes = new Uint8Array(this.raw.buffer);

  constructor(private readonly stream: ControlStream) {
    this.seek(0);
  }

  /**
   * Writes the controls of step `k` (≥ 0) into `out`: throttle, brake, steer, handbrake (0
   * before the first record) and `gearRequest` (NO_GEAR_REQUEST when step k requests none).
   */
  controlsAt(k: number, out: Controls): void {
    if (k < this.at || k > this.at + CHECK_EVERY) this.seek(k);
    while (this.nextStep <= k) this.readRecord();
    this.at = k + 1;
    const v = this.values;
    out.throttle = v[THROTTLE]! === v[THROTTLE]! ? v[THROTTLE]! : 0;
    out.brake = v[BRAKE]! === v[BRAKE]! ? v[BRAKE]! : 0;
    out.steer = v[STEER]! === v[STEER]! ? v[STEER]! : 0;
    out.handbrake = v[HANDBRAKE]! === v[HANDBRAKE]! ? v[HANDBRAKE]! : 0;
    out.gearRequest = this.gearStep === k ? this.gear : NO_GEAR_REQUEST;
  }

  /**
   * Positions the cursor at step `k`: every record of a step before k is read, the next one
   * is the first at or after k.
   */
  seek(k: number): void {
    const s = this.stream;
    // The last checkpoint whose record's step is at or before k (binary search).
    const n = Math.ceil(s.recordCount / CHECK_EVERY);
    let lo = 0;
    let hi = n - 1;
    let cp = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (s.cpStep[mid]! <= k) {
        cp = mid;
        lo = mid + 1;
      } else hi = mid - 1;
    }
    if (cp < 0) {
      this.offset = 0;
      this.recordIndex = 0;
      this.prevStep = -1;
      this.values.fill(Number.NaN);
    } else {
      this.offset = s.cpOffset[cp]!;
      this.recordIndex = cp * CHECK_EVERY;
      this.prevStep = s.cpPrevStep[cp]!;
      for (let j = 0; j < 4; j++) this.values[j] = s.cpValues[4 * cp + j]!;
    }
    this.gearStep = -1;
    this.gear = NO_GEAR_REQUEST;
    this.peek();
    while (this.nextStep < k) this.readRecord();
    this.at = k;
  }

  /**
   * Reads the next record (its step is then `prevStep`, its changes `lastMask`, `lastGear`
   * and `values`); false after the last. Mixing it with `controlsAt` needs a `seek` between.
   */
  readNext(): boolean {
    if (this.recordIndex >= this.stream.recordCount) return false;
    this.readRecord();
    return true;
  }

  /** Works out the step of the next record (without reading it). */
  private peek(): void {
    const s = this.stream;
    if (this.recordIndex >= s.recordCount) {
      this.nextStep = Number.POSITIVE_INFINITY;
      return;
    }
    const h = s.bytes[this.offset]!;
    let gap = h >> 5;
    if (gap === 0) {
      let p = this.offset + 1;
      let mul = 1;
      gap = 0;
      for (;;) {
        const b = s.bytes[p++]!;
        gap += (b & 127) * mul;
        if (b < 128) break;
        mul *= 128;
      }
    }
    this.nextStep = this.prevStep + gap;
  }

  private readVarint(): number {
    const bytes = this.stream.bytes;
    let v = 0;
    let mul = 1;
    for (;;) {
      const b = bytes[this.offset++]!;
      v += (b & 127) * mul;
      if (b < 128) return v;
      mul *= 128;
    }
  }

  private readValue(ch: number): void {
    const bytes = this.stream.bytes;
    if (bytes[this.offset] === 1) {
      this.offset++;
      for (let i = 0; i < 8; i++) this.rawBytes[i] = bytes[this.offset++]!;
      this.values[ch] = this.raw[0]!;
      return;
    }
    const zz = this.readVarint() / 2;
    const d = zz % 2 === 0 ? zz / 2 : -(zz + 1) / 2;
    this.values[ch] = (this.values[ch]! * CONTROL_GRID + d) / CONTROL_GRID;
  }

  /** Reads the next record (its step is `nextStep`). */
  private readRecord(): void {
    const bytes = this.stream.bytes;
    const h = bytes[this.offset++]!;
    if (h >> 5 === 0) this.readVarint();
    this.lastMask = h & 15;
    this.lastGear = NO_GEAR_REQUEST;
    if (h & 1) this.readValue(THROTTLE);
    if (h & 2) this.readValue(BRAKE);
    if (h & 4) this.readValue(STEER);
    if (h & 8) this.readValue(HANDBRAKE);
    if (h & 16) {
      this.gear = this.lastGear = bytes[this.offset++]! - 1;
      this.gearStep = this.nextStep;
    }
    this.prevStep = this.nextStep;
    this.recordIndex++;
    this.peek();
  }
}
