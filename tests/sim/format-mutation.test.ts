/**
 * The telemetry writer (src/sim/format.ts; issue 26, mutation testing): CSV and JSON text of
 * a few samples written out by hand, the JSON read back to the same numbers (lossless), and
 * the chunking (every character emitted once, in order, in chunks of about chunkChars, no
 * empty chunk).
 */
import { describe, expect, it } from 'vitest';
import { CHANNELS } from '../../packages/car-physics-engine/src/physics/channels';
import { describedChannels } from '../../packages/car-physics-engine/src/physics/channel-text';
import { TELEMETRY_FORMATS, TelemetryWriter } from '../../src/sim/format';

/** Writes `rows` and returns the chunks emitted. */
function written(
  format: 'csv' | 'json',
  rows: number[][],
  meta?: Record<string, unknown>,
  chunkChars?: number,
): string[] {
  const chunks: string[] = [];
  const w = new TelemetryWriter(format, (c) => chunks.push(c), meta, chunkChars);
  for (const r of rows) w.write(Float64Array.from(r));
  w.end();
  return chunks;
}

describe('TelemetryWriter', () => {
  it('has the two formats', () => {
    expect(TELEMETRY_FORMATS).toEqual(['csv', 'json']);
  });

  it('CSV: the channel names, then one row per sample, commas between numbers', () => {
    const header = CHANNELS.map((c) => c.name).join(',');
    expect(header.startsWith('t,x,y,heading,vLong,')).toBe(true);
    const text = written('csv', [
      [0, 1.5, -2],
      [0.001, 0.1 + 0.2, 1e-300],
    ]).join('');
    expect(text).toBe(`${header}\n0,1.5,-2\n0.001,0.30000000000000004,1e-300\n`);
  });

  it('CSV with no sample is the header alone', () => {
    expect(written('csv', []).join('')).toBe(`${CHANNELS.map((c) => c.name).join(',')}\n`);
  });

  it('JSON: the meta fields, the described channels, then the rows as lists', () => {
    const rows = [
      [0, 1.5, -2],
      [0.001, 0.1 + 0.2, 1e-300],
      [0.002, -7, 123456.789],
    ];
    const text = written('json', rows, { preset: 'hatchback', dt: 0.001 }).join('');
    const parsed = JSON.parse(text) as Record<string, unknown>;
    expect(Object.keys(parsed)).toEqual(['preset', 'dt', 'channels', 'rows']);
    expect(parsed.preset).toBe('hatchback');
    expect(parsed.dt).toBe(0.001);
    expect(parsed.channels).toEqual(describedChannels());
    expect(parsed.rows).toEqual(rows);
    // The layout: the head as JSON.stringify(…, null, 1) writes it, rows two spaces in.
    expect(text.startsWith('{\n "preset": "hatchback",\n "dt": 0.001,\n "channels": [\n')).toBe(
      true,
    );
    expect(
      text.endsWith(
        '\n "rows": [\n  [0,1.5,-2],\n  [0.001,0.30000000000000004,1e-300],\n  [0.002,-7,123456.789]\n ]\n}\n',
      ),
    ).toBe(true);
  });

  it('JSON with no sample has an empty list of rows, and no meta when none is given', () => {
    const text = written('json', []).join('');
    const parsed = JSON.parse(text) as Record<string, unknown>;
    expect(Object.keys(parsed)).toEqual(['channels', 'rows']);
    expect(parsed.rows).toEqual([]);
    expect(text.endsWith('}\n ],\n "rows": [\n\n ]\n}\n')).toBe(true);
  });

  it('emits one chunk at the end when everything fits', () => {
    expect(written('csv', [[1], [2]])).toHaveLength(1);
    expect(written('json', [[1], [2]])).toHaveLength(1);
  });

  it('emits a chunk once about chunkChars are held, never an empty one, losing nothing', () => {
    const rows = Array.from({ length: 40 }, (_, i) => [i, i / 3, -i]);
    const whole = written('csv', rows).join('');
    const chunks = written('csv', rows, {}, 100);
    expect(chunks.join('')).toBe(whole);
    expect(chunks.length).toBeGreaterThan(5);
    for (const c of chunks) expect(c.length).toBeGreaterThan(0);
    // Every chunk but the last is the first of its rows to reach 100 characters: under 100
    // without its last row.
    for (const c of chunks.slice(0, -1)) {
      expect(c.length).toBeGreaterThanOrEqual(100);
      const lines = c.split('\n').filter((l) => l !== '');
      expect(c.length - lines[lines.length - 1]!.length - 1).toBeLessThan(100);
    }
    // One character a chunk: each push is its own chunk (header, each row), nothing empty.
    const tiny = written('csv', [[1], [2]], {}, 1);
    expect(tiny).toEqual([`${CHANNELS.map((c) => c.name).join(',')}\n`, '1\n', '2\n']);
    // A push of exactly chunkChars characters is emitted at once.
    expect(written('csv', [[1], [2]], {}, 2)).toEqual([
      `${CHANNELS.map((c) => c.name).join(',')}\n`,
      '1\n',
      '2\n',
    ]);
    const tinyJson = written('json', [[1], [2]], {}, 1);
    expect(tinyJson.slice(1)).toEqual(['  [1]', ',\n  [2]', '\n ]\n}\n']);
  });
});
