/**
 * The ghost file case by case (src/sim/ghost-file.ts; issue 26, mutation testing): a small
 * file written by hand (a lap of 0.05 s: six samples), every refusal with its whole message
 * (the field, the value as shown, and what is allowed) at and just past each bound, the
 * value's description (strings cut at 40 characters, arrays, null, objects, numbers), the
 * writer's rounding and sample count, ghostFromTrace's repeat of the last pose, and the
 * store's failures (no storage, a storage that throws).
 */
import { describe, expect, it, vi } from 'vitest';
import {
  GHOST_FORMAT,
  GHOST_STORAGE_KEY,
  GHOST_VERSION,
  type Ghost,
  ghostFromTrace,
  ghostToJson,
  ghostToObject,
  loadGhost,
  parseGhost,
  parseGhostJson,
  sampleCount,
  saveGhost,
} from '../../src/sim/ghost-file';
import { PoseTrace } from '../../src/sim/pose-trace';

/** A valid file: 0.05 s of lap, so 6 samples at 10 ms. */
const file = (): Record<string, unknown> => ({
  format: 'car-sandbox-ghost',
  version: 1,
  preset: 'corvette',
  lapTimeS: 0.05,
  sectorsS: [0.01, null, 0.05],
  sampleDtS: 0.01,
  x: [0, 1, 2, 3, 4, 5],
  y: [-1, -2, -3, -4, -5, -6],
  heading: [0, 0.1, 0.2, 0.3, 0.4, 0.5],
});
const errorOf = (edit: Partial<Record<string, unknown>>): string | undefined => {
  const r = parseGhost({ ...file(), ...edit });
  if (r.error !== undefined) expect(r.ghost).toBeUndefined();
  return r.error;
};
const LAP = 'it must be a time in (0, 600] s';
const COORD = 'it must be a number in [−100000, 100000]';

describe('ghost file: loaded afresh', () => {
  // Its constants and rounding helpers are made when the module loads, and Stryker 9.6.1's
  // vitest runner switches a mutant on only after the test files' imports (stryker-js #6144):
  // these checks load it again inside the test.
  it('has its format and key, and writes rounded numbers', async () => {
    vi.resetModules();
    const m = await import('../../src/sim/ghost-file');
    expect([m.GHOST_FORMAT, m.GHOST_VERSION, m.GHOST_STORAGE_KEY]).toEqual([
      'car-sandbox-ghost',
      1,
      'car-sandbox:best-lap-ghost',
    ]);
    const g = m.parseGhost(file()).ghost!;
    const o = m.ghostToObject({ ...g, lapTimeS: 0.0500004, xM: g.xM.map((v) => v + 0.0004) });
    expect(o.lapTimeS).toBe(0.05);
    expect(o.x).toEqual([0, 1, 2, 3, 4, 5]);
    expect(o.format).toBe('car-sandbox-ghost');
    expect(m.parseGhost({ ...file(), x: [0, 0, 0, 0, 0, 100001] }).error).toBe(
      `"x[5]" is 100001; ${COORD}`,
    );
  });
});

describe('ghost file: constants and sample count', () => {
  it('has its format, version and key', () => {
    expect([GHOST_FORMAT, GHOST_VERSION, GHOST_STORAGE_KEY]).toEqual([
      'car-sandbox-ghost',
      1,
      'car-sandbox:best-lap-ghost',
    ]);
  });

  it('counts floor(lap / dt) + 1 samples, forgiving a lap a hair under a sample time', () => {
    expect(sampleCount(0.05, 0.01)).toBe(6);
    expect(sampleCount(0.055, 0.01)).toBe(6);
    expect(sampleCount(0.0599, 0.01)).toBe(6);
    expect(sampleCount(0.06, 0.01)).toBe(7);
    // 0.07 / 0.01 is 7.000000000000001 and 0.29 / 0.01 is 28.999999999999996.
    expect(sampleCount(0.29, 0.01)).toBe(30);
    expect(sampleCount(600, 0.01)).toBe(60001);
    expect(sampleCount(0, 0.01)).toBe(1);
  });
});

describe('parseGhost: a valid file', () => {
  it('gives the ghost with its fields, a null sector as NaN', () => {
    const r = parseGhost(file());
    expect(r.error).toBeUndefined();
    const g = r.ghost!;
    expect(g.presetId).toBe('corvette');
    expect(g.lapTimeS).toBe(0.05);
    expect(g.sampleDtS).toBe(0.01);
    expect(g.sectorsS).toEqual([0.01, Number.NaN, 0.05]);
    expect(Array.from(g.xM)).toEqual([0, 1, 2, 3, 4, 5]);
    expect(Array.from(g.yM)).toEqual([-1, -2, -3, -4, -5, -6]);
    expect(Array.from(g.headingRad)).toEqual([0, 0.1, 0.2, 0.3, 0.4, 0.5]);
    expect(g.xM).toBeInstanceOf(Float64Array);
  });

  it('takes the bounds themselves: a lap of 600 s, a sector equal to the lap, ±100000 m', () => {
    expect(errorOf({ sectorsS: [0.05, 0.05, 0.05] })).toBeUndefined();
    expect(errorOf({ x: [100000, -100000, 0, 0, 0, 0] })).toBeUndefined();
    const n = 60001;
    const zeros = new Array<number>(n).fill(0);
    expect(
      errorOf({ lapTimeS: 600, sectorsS: [null, 600, null], x: zeros, y: zeros, heading: zeros }),
    ).toBeUndefined();
  });
});

describe('parseGhost: every refusal names the field, the value and what is allowed', () => {
  it('the file itself', () => {
    const of = (v: unknown) => parseGhost(v).error;
    expect(of([1, 2])).toBe('the file is an array of 2; a ghost file is a JSON object');
    expect(of(null)).toBe('the file is null; a ghost file is a JSON object');
    expect(of('ghost')).toBe('the file is "ghost"; a ghost file is a JSON object');
    expect(of(3)).toBe('the file is 3; a ghost file is a JSON object');
    expect(of(undefined)).toBe('the file is undefined; a ghost file is a JSON object');
    expect(of(true)).toBe('the file is true; a ghost file is a JSON object');
  });

  it('format, version, preset', () => {
    expect(errorOf({ format: 'car-sandbox-drive' })).toBe(
      '"format" is "car-sandbox-drive"; a ghost file has "car-sandbox-ghost"',
    );
    expect(errorOf({ format: undefined })).toBe(
      '"format" is undefined; a ghost file has "car-sandbox-ghost"',
    );
    expect(errorOf({ version: 2 })).toBe('"version" is 2; this page reads version 1');
    expect(errorOf({ version: '1' })).toBe('"version" is "1"; this page reads version 1');
    expect(errorOf({ preset: 'tank' })).toBe('"preset" is "tank"; it must be the id of a preset');
    expect(errorOf({ preset: 7 })).toBe('"preset" is 7; it must be the id of a preset');
    expect(errorOf({ preset: {} })).toBe('"preset" is an object; it must be the id of a preset');
  });

  it('a long string value is cut at 40 characters', () => {
    const long = 'abcdefghij'.repeat(5);
    expect(errorOf({ preset: long })).toBe(
      `"preset" is "${long.slice(0, 40)}…"; it must be the id of a preset`,
    );
    const forty = 'abcdefghij'.repeat(4);
    expect(errorOf({ preset: forty })).toBe(
      `"preset" is "${forty}"; it must be the id of a preset`,
    );
  });

  it('lapTimeS: not a number, not finite, 0, negative, past 600 s', () => {
    expect(errorOf({ lapTimeS: 'fast' })).toBe(`"lapTimeS" is "fast"; ${LAP}`);
    expect(errorOf({ lapTimeS: Number.NaN })).toBe(`"lapTimeS" is NaN; ${LAP}`);
    expect(errorOf({ lapTimeS: Number.POSITIVE_INFINITY })).toBe(`"lapTimeS" is Infinity; ${LAP}`);
    expect(errorOf({ lapTimeS: 0 })).toBe(`"lapTimeS" is 0; ${LAP}`);
    expect(errorOf({ lapTimeS: -3 })).toBe(`"lapTimeS" is -3; ${LAP}`);
    expect(errorOf({ lapTimeS: 600.001 })).toBe(`"lapTimeS" is 600.001; ${LAP}`);
    expect(errorOf({ lapTimeS: null })).toBe(`"lapTimeS" is null; ${LAP}`);
  });

  it('sampleDtS', () => {
    expect(errorOf({ sampleDtS: 0.02 })).toBe('"sampleDtS" is 0.02; it must be 0.01');
    expect(errorOf({ sampleDtS: [0.01] })).toBe('"sampleDtS" is an array of 1; it must be 0.01');
  });

  it('sectorsS and each sector', () => {
    const SEC = 'it must be an array of 3 times (or null)';
    expect(errorOf({ sectorsS: [1, 2] })).toBe(`"sectorsS" is an array of 2; ${SEC}`);
    expect(errorOf({ sectorsS: [1, 2, 3, 4] })).toBe(`"sectorsS" is an array of 4; ${SEC}`);
    expect(errorOf({ sectorsS: 'abc' })).toBe(`"sectorsS" is "abc"; ${SEC}`);
    const one = (k: number, v: unknown) => {
      const s: unknown[] = [0.01, 0.02, 0.03];
      s[k] = v;
      return errorOf({ sectorsS: s });
    };
    const msg = (k: number, v: string) =>
      `"sectorsS[${k}]" is ${v}; it must be null or a time in (0, 0.05] s`;
    expect(one(0, 0)).toBe(msg(0, '0'));
    expect(one(1, -0.01)).toBe(msg(1, '-0.01'));
    expect(one(2, 0.050001)).toBe(msg(2, '0.050001'));
    expect(one(1, '0.02')).toBe(msg(1, '"0.02"'));
    expect(one(2, Number.NaN)).toBe(msg(2, 'NaN'));
    expect(one(0, Number.POSITIVE_INFINITY)).toBe(msg(0, 'Infinity'));
    expect(one(2, undefined)).toBe(msg(2, 'undefined'));
  });

  it('x, y and heading: not an array, the wrong count, a bad sample', () => {
    expect(errorOf({ x: 'left' })).toBe('"x" is "left"; it must be an array of numbers');
    expect(errorOf({ y: undefined })).toBe('"y" is undefined; it must be an array of numbers');
    expect(errorOf({ heading: { 0: 1 } })).toBe(
      '"heading" is an object; it must be an array of numbers',
    );
    expect(errorOf({ x: [0, 1, 2, 3, 4] })).toBe(
      '"x" has 5 samples; the lap time and sample interval need 6',
    );
    expect(errorOf({ y: [0, 1, 2, 3, 4, 5, 6] })).toBe(
      '"y" has 7 samples; the lap time and sample interval need 6',
    );
    expect(errorOf({ x: [0, 1, 2, 3, 4, 100000.5] })).toBe(`"x[5]" is 100000.5; ${COORD}`);
    expect(errorOf({ y: [-100001, 1, 2, 3, 4, 5] })).toBe(`"y[0]" is -100001; ${COORD}`);
    expect(errorOf({ heading: [0, 0, null, 0, 0, 0] })).toBe(`"heading[2]" is null; ${COORD}`);
    expect(errorOf({ x: [0, 0, 0, Number.NaN, 0, 0] })).toBe(`"x[3]" is NaN; ${COORD}`);
    expect(errorOf({ x: [0, 0, 0, 0, Number.NEGATIVE_INFINITY, 0] })).toBe(
      `"x[4]" is -Infinity; ${COORD}`,
    );
    expect(errorOf({ heading: [0, [1], 0, 0, 0, 0] })).toBe(
      `"heading[1]" is an array of 1; ${COORD}`,
    );
  });

  it('names the first wrong field in the file’s order', () => {
    expect(errorOf({ version: 0, preset: 'tank' })).toMatch(/^"version"/);
    expect(errorOf({ preset: 'tank', lapTimeS: 0 })).toMatch(/^"preset"/);
    expect(errorOf({ lapTimeS: 0, sampleDtS: 1 })).toMatch(/^"lapTimeS"/);
    expect(errorOf({ sampleDtS: 1, sectorsS: [] })).toMatch(/^"sampleDtS"/);
    expect(errorOf({ sectorsS: [], x: [] })).toMatch(/^"sectorsS"/);
    expect(errorOf({ x: [], y: [] })).toMatch(/^"x"/);
    expect(errorOf({ y: [], heading: [] })).toMatch(/^"y"/);
    expect(errorOf({ x: [0, 'a', 'b', 0, 0, 0] })).toMatch(/^"x\[1\]"/);
  });

  it('text that is not JSON, with the parser’s reason', () => {
    let reason = '';
    try {
      JSON.parse('{"format":');
    } catch (e) {
      reason = (e as Error).message;
    }
    expect(parseGhostJson('{"format":').error).toBe(`the file is not JSON (${reason})`);
    expect(parseGhostJson(JSON.stringify(file())).ghost?.lapTimeS).toBe(0.05);
  });
});

describe('the writer', () => {
  const ghost = (lapTimeS: number, n: number): Ghost => ({
    presetId: 'hatchback',
    lapTimeS,
    sectorsS: [1.23456789, Number.NaN, Number.POSITIVE_INFINITY],
    sampleDtS: 0.01,
    xM: Float64Array.from({ length: n }, (_, k) => k + 0.00049),
    yM: Float64Array.from({ length: n }, (_, k) => -k - 0.0006),
    headingRad: Float64Array.from({ length: n }, (_, k) => k / 3),
  });

  it('rounds x and y to the millimetre, heading and times to 1e-4, unknown sectors to null', () => {
    const o = ghostToObject(ghost(0.03, 4));
    expect(o).toEqual({
      format: 'car-sandbox-ghost',
      version: 1,
      preset: 'hatchback',
      lapTimeS: 0.03,
      sectorsS: [1.2346, null, null],
      sampleDtS: 0.01,
      x: [0, 1, 2, 3],
      y: [-0.001, -1.001, -2.001, -3.001],
      heading: [0, 0.3333, 0.6667, 1],
    });
    expect(ghostToJson(ghost(0.03, 4))).toBe(JSON.stringify(o));
  });

  it('the rounded lap time sets the count: the last sample repeats when the ghost has fewer', () => {
    // 0.03996 s rounds to 0.04: 5 samples from a ghost of 4.
    const o = ghostToObject(ghost(0.03996, 4));
    expect(o.lapTimeS).toBe(0.04);
    expect(o.x).toEqual([0, 1, 2, 3, 3]);
    // And the file parses back.
    expect(parseGhost({ ...o, preset: 'hatchback', sectorsS: [null, null, null] }).error).toBe(
      undefined,
    );
  });

  it('ghostFromTrace repeats the trace’s last pose up to the lap time’s count, or cuts it', () => {
    const t = new PoseTrace(16);
    for (let k = 0; k < 3; k++) t.push(k, 10 + k, 20 + k, 99);
    const g = ghostFromTrace(t, 'rally-gravel', 0.04, [0.01, 0.02, 0.01]);
    expect(Array.from(g.xM)).toEqual([0, 1, 2, 2, 2]);
    expect(Array.from(g.yM)).toEqual([10, 11, 12, 12, 12]);
    expect(Array.from(g.headingRad)).toEqual([20, 21, 22, 22, 22]);
    expect([g.presetId, g.lapTimeS, g.sampleDtS]).toEqual(['rally-gravel', 0.04, 0.01]);
    expect(g.sectorsS).toEqual([0.01, 0.02, 0.01]);
    const cut = ghostFromTrace(t, 'rally-gravel', 0.01, [0.01, 0.02, 0.01]);
    expect(Array.from(cut.xM)).toEqual([0, 1]);
  });
});

describe('the store', () => {
  const g = parseGhost(file()).ghost!;
  const memory = () => {
    const map = new Map<string, string>();
    return {
      map,
      getItem: (k: string) => map.get(k) ?? null,
      setItem: (k: string, v: string) => void map.set(k, v),
      removeItem: (k: string) => void map.delete(k),
    };
  };
  const throwing = {
    getItem: () => {
      throw new Error('denied');
    },
    setItem: () => {
      throw new Error('full');
    },
    removeItem: () => {
      throw new Error('denied');
    },
  };

  it('without storage: nothing to load, nothing saved', () => {
    expect(loadGhost(null)).toBeNull();
    expect(saveGhost(null, g)).toBe(false);
    expect(saveGhost(null, null)).toBe(false);
  });

  it('a storage that throws: nothing loaded, not saved, not removed', () => {
    expect(loadGhost(throwing)).toBeNull();
    expect(saveGhost(throwing, g)).toBe(false);
    expect(saveGhost(throwing, null)).toBe(false);
  });

  it('saves under its key as the file’s text, loads it back, and says why a bad one is ignored', () => {
    const s = memory();
    expect(saveGhost(s, g)).toBe(true);
    expect([...s.map.keys()]).toEqual(['car-sandbox:best-lap-ghost']);
    expect(s.map.get(GHOST_STORAGE_KEY)).toBe(ghostToJson(g));
    expect(loadGhost(s)!.ghost!.lapTimeS).toBe(0.05);
    s.map.set(GHOST_STORAGE_KEY, 'nope');
    expect(loadGhost(s)!.error).toMatch(
      /^The stored best lap was ignored: the file is not JSON \(/,
    );
    s.map.set(GHOST_STORAGE_KEY, '{"format":"x"}');
    expect(loadGhost(s)).toEqual({
      error:
        'The stored best lap was ignored: "format" is "x"; a ghost file has "car-sandbox-ghost".',
    });
  });
});
