/**
 * The headless simulator as a user runs it: a child process, its exit code, stdout, stderr
 * and output file.
 */
import { existsSync, mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { CHANNELS } from '../../packages/car-physics-engine/src/physics/channels';
import { PRESETS } from '../../packages/car-physics-engine/src/physics/presets';
import { listParams } from '../../packages/car-physics-engine/src/physics/schema';
import { sim } from './sim-helpers';

const dir = mkdtempSync(join(tmpdir(), 'sim-test-'));

function scenarioFile(name: string, body: unknown): string {
  const path = join(dir, name);
  writeFileSync(path, typeof body === 'string' ? body : JSON.stringify(body));
  return path;
}

const good = scenarioFile('good.json', {
  preset: 'corvette',
  params: { chassis: { massKg: 1400 }, model: { lateral: 'dynamic' } },
  initial: { speed: 20, gear: 4 },
  controls: [
    { t: 0, throttle: 1, gear: 4 },
    { t: 0.5, throttle: 0.5, steer: 0.2 },
  ],
  duration: 1,
  dt: 0.001,
});

describe('sim CLI', () => {
  it('writes CSV: a header of channel names, then the initial state and one row per step', () => {
    const r = sim(good);
    expect(r.code).toBe(0);
    expect(r.err).toBe('');
    const lines = r.out.trimEnd().split('\n');
    expect(lines[0]).toBe(CHANNELS.map((c) => c.name).join(','));
    expect(lines.length).toBe(1 + 1001);
    const rows = lines.slice(1).map((l) => l.split(',').map(Number));
    expect(rows.every((row) => row.length === CHANNELS.length && row.every(Number.isFinite))).toBe(
      true,
    );
    const t = CHANNELS.findIndex((c) => c.name === 't');
    expect(rows[0]![t]).toBe(0);
    expect(rows.at(-1)![t]).toBe(1);
    const v = CHANNELS.findIndex((c) => c.name === 'vLong');
    expect(rows[0]![v]).toBe(20);
  });

  it('keeps every N-th step with --every, always with the first and the last', () => {
    const r = sim(good, '--every', '300');
    expect(r.code).toBe(0);
    const times = r.out
      .trimEnd()
      .split('\n')
      .slice(1)
      .map((l) => Number(l.split(',')[0]));
    expect(times).toEqual([0, 0.3, 0.6, 0.9, 1]);
  });

  it('writes JSON with the channels and their units, and the same numbers as the CSV', () => {
    const j = sim(good, '--format', 'json', '--every', '100');
    expect(j.code).toBe(0);
    const doc = JSON.parse(j.out) as {
      channels: { name: string; unit: string }[];
      rows: number[][];
      dt: number;
    };
    expect(doc.channels.map((c) => c.name)).toEqual(CHANNELS.map((c) => c.name));
    expect(doc.channels.find((c) => c.name === 'engineRpm')!.unit).toBe('rpm');
    expect(doc.dt).toBe(0.001);
    const csv = sim(good, '--every', '100').out.trimEnd().split('\n').slice(1);
    expect(doc.rows.length).toBe(csv.length);
    expect(doc.rows.map((row) => row.join(','))).toEqual(csv);
  });

  it('gives byte-identical output on every run, and writes --out files whole', () => {
    const a = sim(good);
    const b = sim(good);
    expect(a.out).toBe(b.out);
    const out = join(dir, 'out.csv');
    const r = sim(good, '--out', out);
    expect(r.code).toBe(0);
    expect(r.out).toBe('');
    expect(readFileSync(out, 'utf8')).toBe(a.out);
    expect(readdirSync(dir).filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  it('runs the example scenario in the repository', () => {
    const r = sim('examples/launch.json', '--every', '1000');
    expect(r.code).toBe(0);
    expect(r.out.trimEnd().split('\n').length).toBe(1 + 11);
  });

  const bad: [string, unknown, RegExp][] = [
    ['malformed JSON', '{"duration": 1,', /not valid JSON/],
    [
      'a top-level field that does not exist',
      { speed: 3 },
      /^sim: .*: speed: unknown field; expected one of preset, params/,
    ],
    [
      'an unknown parameter',
      { params: { chassis: { weight: 3 } } },
      /params\.chassis\.weight: unknown parameter; chassis has massKg/,
    ],
    [
      'an unknown group',
      { params: { __proto__: null, turbo: {} } },
      /params\.turbo: unknown parameter group/,
    ],
    [
      'a prototype key',
      JSON.parse('{"params":{"__proto__":{"massKg":1}}}'),
      /params\.__proto__: unknown parameter group/,
    ],
    [
      'a wrong type',
      { params: { model: { drag: 'yes' } } },
      /params\.model\.drag: "yes" is not allowed; expected true or false/,
    ],
    [
      'a value out of range',
      { params: { chassis: { massKg: 50 } } },
      /params\.chassis\.massKg: 50 is not allowed; expected a number from 500 to 10000 kg/,
    ],
    [
      'an unknown choice',
      { params: { drivetrain: { layout: '4wd' } } },
      /params\.drivetrain\.layout: "4wd" is not allowed; expected one of "rwd", "fwd", "awd"/,
    ],
    [
      'a negative duration',
      { duration: -1 },
      /duration: -1 is not allowed; expected a number from 0 to 3600 s/,
    ],
    [
      'a step too large',
      { dt: 0.1 },
      /dt: 0\.1 is not allowed; expected a number from 0\.0001 to 0\.0333/,
    ],
    [
      'controls out of order',
      { controls: [{ t: 2 }, { t: 1 }] },
      /controls\[1\]\.t: 1 is not allowed; expected a time at or after the previous change \(2 s\)/,
    ],
    [
      'a steer out of range',
      { controls: [{ t: 0, steer: 2 }] },
      /controls\[0\]\.steer: 2 is not allowed; expected a number from -1 to 1/,
    ],
    [
      'a gear that does not exist',
      { controls: [{ t: 0, gear: 7 }] },
      /controls\[0\]\.gear: 7 is not allowed; expected a whole number from -1 \(reverse\) to 6/,
    ],
    [
      'a torque curve whose rpm does not increase',
      {
        params: {
          engine: {
            torqueCurve: [
              [1000, 300],
              [900, 310],
            ],
          },
        },
      },
      /params\.engine\.torqueCurve\[1\]\[0\]: 900 is not allowed; expected an rpm above the previous point's 1000/,
    ],
    [
      'idle above the redline',
      { params: { engine: { idleRpm: 3000, redlineRpm: 2500 } } },
      /params\.engine\.idleRpm: 3000 is not allowed; expected below engine\.redlineRpm \(2500 rpm\)/,
    ],
    [
      'an unknown preset',
      { preset: 'beetle' },
      /preset: "beetle" is not allowed; expected one of "corvette"/,
    ],
    [
      'a value nested too deep to print',
      `{"params":{"chassis":{"massKg":${'['.repeat(50000)}${']'.repeat(50000)}}}}`,
      /params\.chassis\.massKg: a list is not allowed; expected a number from 500 to 10000 kg/,
    ],
  ];
  for (const [what, body, message] of bad) {
    it(`refuses ${what}: exit 2, one line naming the field, no stack, no output file`, () => {
      const path = scenarioFile(`bad-${what.replace(/\W+/g, '-')}.json`, body);
      const out = join(dir, `bad-${what.replace(/\W+/g, '-')}.csv`);
      const r = sim(path, '--out', out);
      expect(r.code).toBe(2);
      expect(r.out).toBe('');
      expect(r.err.trimEnd().split('\n')).toHaveLength(1);
      expect(r.err).toMatch(message);
      expect(r.err).not.toMatch(/\n\s+at /);
      expect(existsSync(out)).toBe(false);
    });
  }

  it('refuses a missing file and bad options the same way', () => {
    for (const args of [
      [join(dir, 'nope.json')],
      [good, '--format', 'xml'],
      [good, '--every', '0'],
      [good, '--every', '1.5'],
      [good, '--frobnicate'],
      [],
    ]) {
      const r = sim(...args);
      expect(r.code, args.join(' ')).toBe(2);
      expect(r.err.trimEnd().split('\n')).toHaveLength(1);
      expect(r.out).toBe('');
    }
  });

  it('lists every parameter, channel and preset', () => {
    const params = sim('--list-params');
    expect(params.code).toBe(0);
    for (const { group, key } of listParams()) expect(params.out).toContain(`${group}.${key}`);
    const channels = sim('--list-channels');
    for (const c of CHANNELS) expect(channels.out).toMatch(new RegExp(`^${c.name}\\s`, 'm'));
    const presets = sim('--list-presets');
    for (const p of PRESETS) expect(presets.out).toContain(p.id);
  });
});
