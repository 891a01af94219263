/**
 * The packed control records at the edges of their format (src/sim/control-stream.ts; issue
 * 26, mutation testing): record sizes counted from the format (a header byte, gaps 1–7 in
 * it, larger ones as a varint after it; a value on the grid as a one-byte difference, any
 * other as a marker byte and its 8 bytes), a varint of exactly 128, an unchanged value marked
 * as changed, the arrays' capacity and growth, checkpoints past the first 16, and cursors
 * that go back a step, seek between checkpoints, cut there, and read past the end.
 */
import { describe, expect, it } from 'vitest';
import {
  NO_GEAR_REQUEST,
  neutralControls,
} from '../../packages/car-physics-engine/src/physics/state';
import {
  CONTROL_GRID,
  ControlCursor,
  ControlStream,
  quantizeControls,
} from '../../src/sim/control-stream';

/** The controls of step k as [throttle, brake, steer, handbrake, gear]. */
function read(c: ControlCursor, k: number): number[] {
  const out = neutralControls();
  c.controlsAt(k, out);
  return [out.throttle, out.brake, out.steer, out.handbrake, out.gearRequest!];
}

const G = NO_GEAR_REQUEST;

describe('ControlStream: record sizes', () => {
  it('a first value is 9 bytes after its header; a grid step after it one byte', () => {
    const s = new ControlStream();
    s.append(0, 1, 0.5, 0, 0, 0, G);
    // Header + marker + 8 bytes (the previous value, NaN, is off the grid).
    expect(s.byteCount).toBe(10);
    // Seven steps on: the gap fits the header; the difference of 1/65536 one byte.
    s.append(7, 1, 0.5 + 1 / CONTROL_GRID, 0, 0, 0, G);
    expect(s.byteCount).toBe(12);
    // Eight steps on: the gap is a varint of its own (one byte).
    s.append(15, 1, 0.5, 0, 0, 0, G);
    expect(s.byteCount).toBe(15);
    // A gear request: one more byte.
    s.append(16, 0, 0, 0, 0, 0, 3);
    expect(s.byteCount).toBe(17);
    const c = new ControlCursor(s);
    expect(read(c, 7)).toEqual([0.5 + 1 / CONTROL_GRID, 0, 0, 0, G]);
    expect(read(c, 15)).toEqual([0.5, 0, 0, 0, G]);
    expect(read(c, 16)).toEqual([0.5, 0, 0, 0, 3]);
  });

  it('a value off the grid, or on it but beyond ±1, is written whole', () => {
    const s = new ControlStream();
    s.append(0, 1, 0.25, 0, 0, 0, G);
    s.append(1, 1, 0.1, 0, 0, 0, G);
    // 0.1 is not a multiple of 1/65536: 1 + 1 + 8.
    expect(s.byteCount).toBe(20);
    const t = new ControlStream();
    t.append(0, 1, 1.5, 0, 0, 0, G);
    t.append(1, 1, 1.5 + 1 / CONTROL_GRID, 0, 0, 0, G);
    expect(t.byteCount).toBe(20);
    t.append(2, 1, -1.5, 0, 0, 0, G);
    expect(t.byteCount).toBe(30);
    t.append(3, 1, 1, 0, 0, 0, G);
    expect(t.byteCount).toBe(40);
    const c = new ControlCursor(t);
    expect(read(c, 1)[0]).toBe(1.5 + 1 / CONTROL_GRID);
    expect(read(c, 3)[0]).toBe(1);
  });

  it('a difference is used only when both values are on the grid within ±1', () => {
    const s = new ControlStream();
    // 1 (raw, the first), then −1.5 (below −1), 1 (after a value below −1), 1.5 (above 1),
    // 1 (after a value above 1): every one written whole, 10 bytes a record.
    const xs = [1, -1.5, 1, 1.5, 1];
    xs.forEach((x, k) => {
      s.append(k, 1, x, 0, 0, 0, G);
      expect(s.byteCount).toBe(10 * (k + 1));
    });
    const c = new ControlCursor(s);
    xs.forEach((x, k) => expect(read(c, k)[0]).toBe(x));
  });

  it('reads back a gap of exactly 128 steps and a difference whose code is 128', () => {
    const s = new ControlStream();
    s.append(0, 4, 0, 0, 0, 0, G);
    // Gap 128: the varint 128 is two bytes (0x80, 0x01).
    s.append(128, 4, 0, 0, 32 / CONTROL_GRID, 0, G);
    s.append(129, 4, 0, 0, 0, 0, G);
    const c = new ControlCursor(s);
    expect(read(c, 127)[2]).toBe(0);
    expect(read(c, 128)[2]).toBe(32 / CONTROL_GRID);
    expect(read(c, 129)[2]).toBe(0);
    const r = new ControlCursor(s);
    const steps: number[] = [];
    while (r.readNext()) steps.push(r.prevStep);
    expect(steps).toEqual([0, 128, 129]);
  });

  it('a value marked as changed but equal reads back as it was', () => {
    const s = new ControlStream();
    s.append(0, 15, 0.5, 0.25, -0.5, 0, G);
    s.append(1, 15, 0.5, 0.25, -0.5, 0, G);
    s.append(2, 1, 0.75, 0.25, -0.5, 0, G);
    const c = new ControlCursor(s);
    expect(read(c, 1)).toEqual([0.5, 0.25, -0.5, 0, G]);
    expect(read(c, 2)).toEqual([0.75, 0.25, -0.5, 0, G]);
  });

  it('counts the capacity of its arrays: 1 kB of records and 16 checkpoints to start', () => {
    const s = new ControlStream();
    // Bytes 1024, three checkpoint arrays of 16 doubles and one of 64.
    expect(s.byteLength).toBe(1024 + 3 * 16 * 8 + 64 * 8);
  });
});

/** A stream of `n` records, one a step, throttle i/65536 at record i (on the grid). */
function long(n: number): ControlStream {
  const s = new ControlStream();
  for (let i = 0; i < n; i++) s.append(i * 2, 1, (i % 60000) / CONTROL_GRID, 0, 0, 0, G);
  return s;
}

describe('ControlStream: growth, checkpoints and cuts', () => {
  it('doubles its bytes before a record could overrun them, and reads back past 1 kB', () => {
    const s = long(1200);
    // Record 0: 10 bytes; the others 2 each.
    expect(s.byteCount).toBe(10 + 2 * 1199);
    expect(s.bytes.length).toBe(4096);
    const c = new ControlCursor(s);
    for (const i of [0, 1, 500, 1100, 1199]) expect(read(c, 2 * i)[0]).toBe(i / CONTROL_GRID);
    // It grows only once the next record might not fit (64 bytes of room kept).
    const t = new ControlStream();
    t.append(0, 1, 0, 0, 0, 0, G);
    let k = 0;
    while (t.byteCount + 2 + 64 <= 1024) t.append((k += 2), 1, k / CONTROL_GRID, 0, 0, 0, G);
    expect(t.bytes.length).toBe(1024);
    t.append((k += 2), 1, k / CONTROL_GRID, 0, 0, 0, G);
    expect(t.bytes.length).toBe(1024);
    t.append((k += 2), 1, k / CONTROL_GRID, 0, 0, 0, G);
    expect(t.bytes.length).toBe(2048);
  });

  it('keeps a checkpoint every 256 records, past the first 16', () => {
    const s = long(17 * 256 + 3);
    expect(s.cpStep.length).toBe(32);
    expect(s.cpStep[16]).toBe(16 * 256 * 2);
    expect(s.cpPrevStep[16]).toBe(16 * 256 * 2 - 2);
    expect(s.byteLength).toBe(s.bytes.length + 3 * 32 * 8 + 128 * 8);
    const c = new ControlCursor(s);
    for (const i of [4096, 4097, 4351, 4000, 17 * 256 + 2]) {
      expect(read(c, 2 * i)[0]).toBe((i % 60000) / CONTROL_GRID);
    }
  });

  it('a cursor seeks between checkpoints and steps back a single step', () => {
    const s = long(1000);
    const c = new ControlCursor(s);
    // Forward, then one step back (a record at step 600 changed the throttle).
    expect(read(c, 600)[0]).toBe(300 / CONTROL_GRID);
    expect(read(c, 599)[0]).toBe(299 / CONTROL_GRID);
    // Across checkpoints both ways.
    expect(read(c, 1998)[0]).toBe(999 / CONTROL_GRID);
    expect(read(c, 1025)[0]).toBe(512 / CONTROL_GRID);
    expect(read(c, 513)[0]).toBe(256 / CONTROL_GRID);
    expect(read(c, 511)[0]).toBe(255 / CONTROL_GRID);
    expect(read(c, 1)[0]).toBe(0);
    // Past the last record: its values, no gear.
    expect(read(c, 5000)).toEqual([999 / CONTROL_GRID, 0, 0, 0, G]);
  });

  it('a cut between checkpoints keeps exactly the records before it', () => {
    const s = long(1000);
    s.truncateBefore(2 * 700 + 1);
    expect(s.recordCount).toBe(701);
    expect(s.lastStep).toBe(1400);
    expect(s.values[0]).toBe(700 / CONTROL_GRID);
    const c = new ControlCursor(s);
    expect(read(c, 1399)[0]).toBe(699 / CONTROL_GRID);
    expect(read(c, 1600)[0]).toBe(700 / CONTROL_GRID);
    // Records go on from there.
    s.append(1402, 1, 0.5, 0, 0, 0, G);
    const r = new ControlCursor(s);
    let n = 0;
    while (r.readNext()) n++;
    expect(n).toBe(702);
    expect(r.readNext()).toBe(false);
    expect(read(new ControlCursor(s), 1402)[0]).toBe(0.5);
    // A cut past the last record changes nothing.
    s.truncateBefore(5000);
    expect(s.recordCount).toBe(702);
  });
});

describe('quantizeControls', () => {
  it('rounds the four controls to the 1/65536 grid in place', () => {
    const c = neutralControls();
    c.throttle = 0.1;
    c.brake = 1 / 3;
    c.steer = -0.7;
    c.handbrake = 0.99999999;
    c.gearRequest = 2;
    quantizeControls(c);
    expect(c.throttle).toBe(Math.round(0.1 * 65536) / 65536);
    expect(c.brake).toBe(21845 / 65536);
    expect(c.steer).toBe(-45875 / 65536);
    expect(c.handbrake).toBe(1);
    expect(c.gearRequest).toBe(2);
  });
});
