import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { PRESETS, presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  type CarParams,
  type ParamPatch,
  type ParamSpec,
  defaultParams,
  listParams,
} from '../../packages/car-physics-engine/src/physics/schema';
import {
  applyPatch,
  checkParamRelations,
  parseParamPatch,
} from '../../packages/car-physics-engine/src/physics/validate';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';
import {
  type DecodedSetup,
  type Setup,
  MAX_ENTRIES,
  MAX_ENTRY_CHARS,
  MAX_FRAGMENT_CHARS,
  MAX_JSON_CHARS,
  MAX_REPORTED,
  STORAGE_KEY,
  changeCount,
  decodeFragment,
  decodeSetupJson,
  decodeSetupObject,
  decodeStorage,
  diffParams,
  encodeFragment,
  encodeSetupJson,
  encodeStorage,
  ignoredNotes,
  initialSetup,
  loadStoredSetup,
  paramsOf,
  readNumberText,
  saveStoredSetup,
  setupOf,
} from '../../src/setup/setup-codec';

/* ------------------------------------------------------------------------------------------ */
/* Helpers                                                                                     */
/* ------------------------------------------------------------------------------------------ */

/** A parameter set is valid when the validator accepts every value and every relation. */
function expectValid(p: CarParams): void {
  expect(() => parseParamPatch(p)).not.toThrow();
  expect(() => checkParamRelations(p)).not.toThrow();
}

/** Every ignored message, one per line, for `toContain`/`toMatch` checks. */
const messages = (d: DecodedSetup): string => d.ignored.map((p) => p.message).join('\n');

/** The hatchback with the listed values changed by hand (the independent expectation). */
function hatchbackWith(edit: (p: CarParams) => void): CarParams {
  const p = presetParams('hatchback');
  edit(p);
  return p;
}

const RFC3986_FRAGMENT = /^[A-Za-z0-9\-._~!$&'()*+,;=:@/?%]*$/;

/* ------------------------------------------------------------------------------------------ */
/* Random valid setups from the schema's ranges                                               */
/* ------------------------------------------------------------------------------------------ */

const noNegZero = (x: number): number => (x === 0 ? 0 : x);

function arbNumber(min: number, max: number): fc.Arbitrary<number> {
  const lo = Math.ceil(min);
  const hi = Math.floor(max);
  const ints = lo <= hi ? [fc.integer({ min: lo, max: hi })] : [];
  return fc.oneof(
    fc.double({ min, max, noNaN: true, noDefaultInfinity: true }).map(noNegZero),
    ...ints,
  );
}

function arbValue(spec: ParamSpec): fc.Arbitrary<unknown> {
  switch (spec.kind) {
    case 'number':
      return arbNumber(spec.min, spec.max);
    case 'boolean':
      return fc.boolean();
    case 'choice':
      return fc.constantFrom(...spec.options);
    case 'list':
      return fc.array(arbNumber(spec.min, spec.max), {
        minLength: spec.minLength,
        maxLength: spec.maxLength,
      });
    case 'curve':
      return fc
        .uniqueArray(arbNumber(spec.xMin, spec.xMax), {
          minLength: spec.minPoints,
          maxLength: spec.maxPoints,
          comparator: 'SameValueZero',
        })
        .chain((xs) => {
          const sorted = [...xs].sort((a, b) => a - b);
          return fc
            .array(arbNumber(spec.yMin, spec.yMax), {
              minLength: sorted.length,
              maxLength: sorted.length,
            })
            .map((ys) => sorted.map((x, i) => [x, ys[i]!]));
        });
  }
}

const PRESET_IDS = PRESETS.map((p) => p.id);

/** A random valid setup: any preset, any subset of parameters with any values in range. */
const arbSetup: fc.Arbitrary<{ setup: Setup; params: CarParams }> = fc
  .tuple(
    fc.constantFrom(...PRESET_IDS),
    fc.record(
      Object.fromEntries(
        listParams().map(({ group, key, spec }) => [`${group}.${key}`, arbValue(spec)]),
      ),
      { requiredKeys: [] },
    ),
  )
  .map(([presetId, flat]) => {
    const patch: Record<string, Record<string, unknown>> = {};
    for (const [name, v] of Object.entries(flat)) {
      const [g, k] = name.split('.') as [string, string];
      (patch[g] ??= {})[k] = v;
    }
    return { presetId, patch: patch as ParamPatch };
  })
  .filter(({ presetId, patch }) => {
    try {
      applyPatch(presetParams(presetId), patch);
      return true;
    } catch {
      return false;
    }
  })
  .map(({ presetId, patch }) => {
    const params = applyPatch(presetParams(presetId), patch);
    return { setup: setupOf(presetId, params), params };
  });

/* ------------------------------------------------------------------------------------------ */
/* Setups and changes                                                                          */
/* ------------------------------------------------------------------------------------------ */

describe('setups', () => {
  test('a preset with nothing changed has no changes', () => {
    for (const id of PRESET_IDS) {
      expect(setupOf(id, presetParams(id))).toEqual({ presetId: id, changes: {} });
    }
  });

  test('only values that differ from the preset are changes', () => {
    const p = presetParams('corvette');
    p.chassis.massKg = 1500; // the preset's own value
    p.tyres.frictionCoefficient = 0.7;
    p.gearbox.ratios = [3, 2, 1];
    p.model.drag = false;
    expect(diffParams(presetParams('corvette'), p)).toEqual({
      tyres: { frictionCoefficient: 0.7 },
      gearbox: { ratios: [3, 2, 1] },
      model: { drag: false },
    });
    const s = setupOf('corvette', p);
    expect(changeCount(s)).toBe(3);
    expect(paramsOf(s)).toEqual(p);
  });

  test('changes are copies: editing the params later does not change the setup', () => {
    const p = presetParams('corvette');
    p.gearbox.ratios = [3, 2, 1];
    const s = setupOf('corvette', p);
    p.gearbox.ratios[0] = 9;
    expect(s.changes.gearbox?.ratios).toEqual([3, 2, 1]);
  });
});

/* ------------------------------------------------------------------------------------------ */
/* Round trips                                                                                 */
/* ------------------------------------------------------------------------------------------ */

const SAMPLE: Setup = {
  presetId: 'hatchback',
  changes: {
    model: { drag: false },
    chassis: { massKg: 1000 },
    gearbox: { ratios: [3.2, 2, 1.4] },
    engine: {
      torqueCurve: [
        [1000, 110],
        [3500, 153],
        [6500, 110],
      ],
    },
  },
};

const SAMPLE_PARAMS = hatchbackWith((p) => {
  p.model.drag = false;
  p.chassis.massKg = 1000;
  p.gearbox.ratios = [3.2, 2, 1.4];
  p.engine.torqueCurve = [
    [1000, 110],
    [3500, 153],
    [6500, 110],
  ];
});

describe('link fragment', () => {
  test('the default setup is just the version and the preset', () => {
    expect(encodeFragment({ presetId: 'corvette', changes: {} })).toBe('v=1&preset=corvette');
  });

  test('a setup is written compactly, in schema order', () => {
    expect(encodeFragment(SAMPLE)).toBe(
      'v=1&preset=hatchback&chassis.massKg=1000&engine.torqueCurve=1000:110,3500:153,6500:110' +
        '&gearbox.ratios=3.2,2,1.4&model.drag=0',
    );
  });

  test('a hand-written link reads back to the expected parameters', () => {
    const d = decodeFragment(
      '#preset=hatchback&model.drag=false&chassis.massKg=1e3&gearbox.ratios=3.2,2.0,1.4' +
        '&engine.torqueCurve=1000:110,3500:153,6500:110',
    );
    expect(d.ignored).toEqual([]);
    expect(d.params).toEqual(SAMPLE_PARAMS);
    expect(d.setup.presetId).toBe('hatchback');
  });

  test('setup → fragment → setup', () => {
    const d = decodeFragment(encodeFragment(SAMPLE));
    expect(d.ignored).toEqual([]);
    expect(d.params).toEqual(SAMPLE_PARAMS);
    expect(d.setup).toEqual(setupOf('hatchback', SAMPLE_PARAMS));
  });

  test('an empty fragment is the default preset with nothing ignored', () => {
    for (const f of ['', '#']) {
      const d = decodeFragment(f);
      expect(d.setup).toEqual({ presetId: 'corvette', changes: {} });
      expect(d.params).toEqual(defaultParams());
      expect(d.ignored).toEqual([]);
    }
  });

  test('percent-encoded names and values are read', () => {
    const d = decodeFragment('preset=%72ally-gravel&model.lateral=%64ynamic');
    expect(d.ignored).toEqual([]);
    expect(d.setup.presetId).toBe('rally-gravel');
    expect(d.params.model.lateral).toBe('dynamic');
  });
});

describe('JSON file in the scenario format', () => {
  test('a setup is written as { preset, params } and nothing else', () => {
    expect(JSON.parse(encodeSetupJson(SAMPLE))).toEqual({
      preset: 'hatchback',
      params: {
        chassis: { massKg: 1000 },
        engine: {
          torqueCurve: [
            [1000, 110],
            [3500, 153],
            [6500, 110],
          ],
        },
        gearbox: { ratios: [3.2, 2, 1.4] },
        model: { drag: false },
      },
    });
  });

  test('setup → JSON → setup', () => {
    const d = decodeSetupJson(encodeSetupJson(SAMPLE));
    expect(d.ignored).toEqual([]);
    expect(d.params).toEqual(SAMPLE_PARAMS);
  });

  test('an exported file is a scenario the CLI reads to the same parameters', () => {
    const scenario = parseScenario(JSON.parse(encodeSetupJson(SAMPLE)));
    expect(scenario.presetId).toBe('hatchback');
    expect(scenario.params).toEqual(SAMPLE_PARAMS);
  });

  test("a scenario file's params are imported; its other fields are ignored with a note", () => {
    const d = decodeSetupJson(
      JSON.stringify({
        preset: 'corvette',
        params: { chassis: { massKg: 1400 }, model: { lateral: 'dynamic' } },
        initial: { speed: 20 },
        controls: [],
        duration: 10,
      }),
      'launch.json',
    );
    expect(d.params.chassis.massKg).toBe(1400);
    expect(d.params.model.lateral).toBe('dynamic');
    expect(d.ignored.map((p) => p.path)).toEqual(['initial', 'controls', 'duration']);
    expect(messages(d)).toContain('part of a scenario, not of a setup');
  });
});

describe('local storage', () => {
  test('setup → stored string → setup', () => {
    const d = decodeStorage(encodeStorage(SAMPLE));
    expect(d.ignored).toEqual([]);
    expect(d.params).toEqual(SAMPLE_PARAMS);
  });

  test('save and load through a store', () => {
    const map = new Map<string, string>();
    const store = {
      getItem: (k: string) => map.get(k) ?? null,
      setItem: (k: string, v: string) => void map.set(k, v),
    };
    expect(loadStoredSetup(store)).toBeNull();
    expect(saveStoredSetup(store, SAMPLE)).toBe(true);
    expect(map.has(STORAGE_KEY)).toBe(true);
    expect(loadStoredSetup(store)?.params).toEqual(SAMPLE_PARAMS);
  });

  test('a store that throws (privacy mode, quota) does not break the page', () => {
    const store = {
      getItem: (): string | null => {
        throw new Error('SecurityError');
      },
      setItem: (): void => {
        throw new Error('QuotaExceededError');
      },
    };
    expect(loadStoredSetup(store)).toBeNull();
    expect(saveStoredSetup(store, SAMPLE)).toBe(false);
    expect(loadStoredSetup(null)).toBeNull();
    expect(saveStoredSetup(undefined, SAMPLE)).toBe(false);
  });

  test('a corrupted stored value is read as far as it goes', () => {
    const d = decodeStorage('v=1&preset=hatchback&chassis.massKg=-5&aero.dragCoefficient=0.3');
    expect(d.params).toEqual(hatchbackWith((p) => (p.aero.dragCoefficient = 0.3)));
    expect(messages(d)).toContain('params.chassis.massKg: -5 is not allowed');
  });
});

describe('the starting setup', () => {
  const stored = encodeStorage({
    presetId: 'rally-gravel',
    changes: { chassis: { massKg: 1300 } },
  });

  test('a link wins over storage', () => {
    const s = initialSetup('#v=1&preset=hatchback', stored);
    expect(s.from).toBe('link');
    expect(s.setup.presetId).toBe('hatchback');
  });

  test('without a link, the stored setup', () => {
    for (const f of ['', '#']) {
      const s = initialSetup(f, stored);
      expect(s.from).toBe('storage');
      expect(s.params.chassis.massKg).toBe(1300);
    }
  });

  test('with neither, the default preset', () => {
    const s = initialSetup('', null);
    expect(s.from).toBe('default');
    expect(s.params).toEqual(defaultParams());
  });

  test('ignored parts become lines for the user', () => {
    const d = decodeFragment('chassis.massKg=1');
    expect(ignoredNotes(d.ignored, 'link')).toEqual([
      'From the link, ignored: params.chassis.massKg: 1 is not allowed; expected a number from 500 to 10000 kg',
    ]);
  });
});

/* ------------------------------------------------------------------------------------------ */
/* Properties over random valid setups                                                         */
/* ------------------------------------------------------------------------------------------ */

describe('properties', () => {
  test('setup ⇄ URL fragment round-trips exactly', () => {
    fc.assert(
      fc.property(arbSetup, ({ setup, params }) => {
        const d = decodeFragment(`#${encodeFragment(setup)}`);
        expect(d.ignored).toEqual([]);
        expect(d.params).toEqual(params);
        expect(d.setup).toEqual(setup);
      }),
      { numRuns: 300 },
    );
  });

  test('setup ⇄ JSON round-trips exactly', () => {
    fc.assert(
      fc.property(arbSetup, ({ setup, params }) => {
        const d = decodeSetupJson(encodeSetupJson(setup));
        expect(d.ignored).toEqual([]);
        expect(d.params).toEqual(params);
        expect(d.setup).toEqual(setup);
      }),
      { numRuns: 300 },
    );
  });

  test('URL fragment → JSON → URL fragment gives the same text', () => {
    fc.assert(
      fc.property(arbSetup, ({ setup }) => {
        const frag = encodeFragment(setup);
        const viaJson = decodeSetupJson(encodeSetupJson(decodeFragment(frag).setup)).setup;
        expect(encodeFragment(viaJson)).toBe(frag);
      }),
      { numRuns: 200 },
    );
  });

  test('fragments are URL-safe and fit under the size cap', () => {
    fc.assert(
      fc.property(arbSetup, ({ setup }) => {
        const frag = encodeFragment(setup);
        expect(frag).toMatch(RFC3986_FRAGMENT);
        expect(frag).not.toContain('#');
        expect(frag.length).toBeLessThanOrEqual(MAX_FRAGMENT_CHARS);
        for (const entry of frag.split('&')) {
          expect(entry.length).toBeLessThanOrEqual(MAX_ENTRY_CHARS);
        }
      }),
      { numRuns: 300 },
    );
  });

  test('a full setup (every parameter changed, longest lists) still fits', () => {
    const p = presetParams('corvette');
    const ugly = 1234.5678901234567;
    p.engine.torqueCurve = Array.from({ length: 64 }, (_, i) => [
      i * 300 + 0.123456789012345,
      ugly,
    ]);
    p.gearbox.ratios = Array.from({ length: 10 }, () => 9.876543210987654);
    for (const { group, key, spec } of listParams()) {
      if (spec.kind === 'number' && group !== 'engine' && group !== 'gearbox') {
        (p[group] as Record<string, unknown>)[key] = spec.min + (spec.max - spec.min) / 3;
      }
    }
    const frag = encodeFragment(setupOf('corvette', p));
    expect(frag.length).toBeLessThan(MAX_FRAGMENT_CHARS / 2);
    expect(decodeFragment(frag).params).toEqual(p);
  });

  test('any text as a link: never throws, and the result is always a valid setup', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', maxLength: 300 }), (s) => {
        const d = decodeFragment(s);
        expectValid(d.params);
      }),
      { numRuns: 500 },
    );
  });

  test('a damaged link: never throws, valid result, and every damaged entry is reported', () => {
    const edit = fc.record({
      at: fc.nat(),
      cut: fc.nat({ max: 4 }),
      insert: fc.string({ unit: 'binary-ascii', maxLength: 4 }),
    });
    fc.assert(
      fc.property(arbSetup, fc.array(edit, { minLength: 1, maxLength: 4 }), ({ setup }, edits) => {
        let s = encodeFragment(setup);
        for (const e of edits) {
          const i = e.at % (s.length + 1);
          s = s.slice(0, i) + e.insert + s.slice(i + e.cut);
        }
        const d = decodeFragment(s);
        expectValid(d.params);
        // Whatever was accepted is what the damaged text says, entry by entry.
        for (const [name, raw] of s.split('&').map((e) => e.split('=') as [string, string])) {
          // A name is group.key exactly: 'tyres.loadSensitivity.' (a dot inserted) is another,
          // unknown, name, reported under itself (seed 1871508080 found the test reading it as
          // tyres.loadSensitivity).
          const parts = name.split('.');
          if (parts.length !== 2) continue;
          const [g, k] = parts as [string, string];
          const spec = listParams().find((x) => x.group === g && x.key === k)?.spec;
          if (spec?.kind !== 'number' || raw === undefined || !/^\d+(\.\d+)?$/.test(raw)) continue;
          const v = Number(raw);
          const accepted = (d.params[g as keyof CarParams] as Record<string, unknown>)[k] === v;
          const reported = d.ignored.some((p) => p.path === `params.${g}.${k}`);
          expect(accepted || reported).toBe(true);
        }
      }),
      { numRuns: 300 },
    );
  });

  test('any JSON value as a setup file: never throws, valid result', () => {
    fc.assert(
      fc.property(fc.jsonValue(), (v) => {
        expectValid(decodeSetupJson(JSON.stringify(v)).params);
      }),
      { numRuns: 300 },
    );
  });

  test('any value as a setup object: never throws, valid result', () => {
    fc.assert(
      fc.property(fc.anything({ withNullPrototype: true, withMap: true, withSet: true }), (v) => {
        expectValid(decodeSetupObject(v).params);
        expectValid(decodeSetupObject({ preset: 'corvette', params: v }).params);
      }),
      { numRuns: 300 },
    );
  });

  test('a file mixing good and bad entries: every good one applies, every bad one is named', () => {
    const names = listParams().map(({ group, key }) => [group, key] as const);
    const entry = fc.tuple(
      fc.oneof(
        fc.constantFrom(...names),
        fc.tuple(fc.constantFrom('chassis', 'nope', '__proto__'), fc.constantFrom('massKg', 'x')),
      ),
      fc.oneof(fc.jsonValue(), fc.double(), fc.constantFrom(true, 'rwd', 1500, 0.5, [3, 2, 1])),
    );
    fc.assert(
      fc.property(
        fc.uniqueArray(entry, { selector: ([n]) => n.join('.'), maxLength: 12 }),
        (entries) => {
          const params: Record<string, Record<string, unknown>> = {};
          for (const [[g, k], v] of entries) {
            if (!Object.prototype.hasOwnProperty.call(params, g)) {
              Object.defineProperty(params, g, { value: {}, enumerable: true });
            }
            Object.defineProperty(params[g], k, { value: v, enumerable: true });
          }
          const d = decodeSetupObject({ preset: 'corvette', params });
          expectValid(d.params);
          expect(d.ignored.length).toBeLessThanOrEqual(entries.length);
          for (const [[g, k], v] of entries) {
            const group = (d.params as Record<string, Record<string, unknown>>)[g];
            const got =
              group && Object.prototype.hasOwnProperty.call(group, k) ? group[k] : undefined;
            const accepted = JSON.stringify(got) === JSON.stringify(v) && got !== undefined;
            const named = d.ignored.some(
              (p) => p.path === `params.${g}` || p.path.startsWith(`params.${g}.${k}`),
            );
            expect(accepted || named).toBe(true);
          }
        },
      ),
      { numRuns: 300 },
    );
  });
});

/* ------------------------------------------------------------------------------------------ */
/* Bad input, case by case                                                                     */
/* ------------------------------------------------------------------------------------------ */

describe('bad input: wrong types', () => {
  test('in a link', () => {
    const d = decodeFragment(
      'preset=hatchback&chassis.massKg=heavy&model.drag=yes&model.lateral=sideways' +
        '&gearbox.ratios=3,x,1&engine.torqueCurve=1000-300,2000:300&aero.dragCoefficient=0x10' +
        '&tyres.frictionCoefficient=0.8',
    );
    expect(d.params).toEqual(hatchbackWith((p) => (p.tyres.frictionCoefficient = 0.8)));
    const m = messages(d);
    expect(m).toContain(
      'params.chassis.massKg: "heavy" is not allowed; expected a number from 500 to 10000 kg',
    );
    expect(m).toContain('params.model.drag: "yes" is not allowed; expected true or false');
    expect(m).toContain(
      'params.model.lateral: "sideways" is not allowed; expected one of "blend", "dynamic", "kinematic"',
    );
    expect(m).toContain(
      'params.gearbox.ratios[1]: "x" is not allowed; expected a number from 0.1 to 10',
    );
    expect(m).toContain('params.engine.torqueCurve[0]: "1000-300" is not allowed');
    expect(m).toContain('params.aero.dragCoefficient: "0x10" is not allowed');
    expect(d.ignored).toHaveLength(6);
  });

  test('in a file', () => {
    const d = decodeSetupJson(
      JSON.stringify({
        preset: 42,
        params: {
          chassis: { massKg: '1400', cgHeightM: true, trackWidthM: 1.6 },
          model: { drag: 1, lateral: ['dynamic'] },
          gearbox: { ratios: '3,2,1' },
          engine: { torqueCurve: [[1000, 100], [2000]] },
          tyres: 'grippy',
        },
      }),
    );
    expect(d.setup.presetId).toBe('corvette');
    expect(d.params).toEqual({
      ...defaultParams(),
      chassis: { ...defaultParams().chassis, trackWidthM: 1.6 },
    });
    const m = messages(d);
    expect(m).toContain('preset: 42 is not allowed; expected one of "corvette"');
    expect(m).toContain(
      'params.chassis.massKg: "1400" is not allowed; expected a number from 500 to 10000 kg',
    );
    expect(m).toContain('params.chassis.cgHeightM: true is not allowed');
    expect(m).toContain('params.model.drag: 1 is not allowed; expected true or false');
    expect(m).toContain('params.model.lateral: ["dynamic"] is not allowed');
    expect(m).toContain(
      'params.gearbox.ratios: "3,2,1" is not allowed; expected a list of 1 to 10 numbers',
    );
    expect(m).toContain(
      'params.engine.torqueCurve[1]: [2000] is not allowed; expected a pair [rpm, N·m]',
    );
    expect(m).toContain(
      'params.tyres: "grippy" is not allowed; expected an object of tyres parameters',
    );
  });

  test('not text, not an object', () => {
    for (const v of [undefined, null, 42, {}, [], true]) {
      const d = decodeFragment(v);
      expect(d.params).toEqual(defaultParams());
      expectValid(d.params);
    }
    for (const v of [null, 'x', 1, [], [1, 2]]) {
      const d = decodeSetupObject(v);
      expect(d.params).toEqual(defaultParams());
      expect(messages(d)).toContain('expected an object with "preset" and "params"');
    }
    expect(messages(decodeSetupObject({ params: [1] }))).toContain(
      'params: [1] is not allowed; expected an object of parameter groups',
    );
  });
});

describe('bad input: out of range', () => {
  test('each value is refused with its range, the rest applies', () => {
    const d = decodeFragment(
      'preset=hatchback&chassis.massKg=99999&steering.maxAngleRad=0.5&tyres.frictionCoefficient=-1' +
        '&gearbox.ratios=3,2,1,1,1,1,1,1,1,1,1&engine.torqueCurve=1000:100,900:200&aero.rollingResistance=1e400',
    );
    expect(d.params).toEqual(hatchbackWith((p) => (p.steering.maxAngleRad = 0.5)));
    const m = messages(d);
    expect(m).toContain(
      'params.chassis.massKg: 99999 is not allowed; expected a number from 500 to 10000 kg',
    );
    expect(m).toContain(
      'params.tyres.frictionCoefficient: -1 is not allowed; expected a number from 0.05 to 2.5',
    );
    expect(m).toContain(
      'params.gearbox.ratios: [3,2,1,1,1,1,1,1,1,1,1] is not allowed; expected a list of 1 to 10 numbers',
    );
    expect(m).toContain(
      "params.engine.torqueCurve[1][0]: 900 is not allowed; expected an rpm above the previous point's 1000 (increasing)",
    );
    expect(m).toContain('params.aero.rollingResistance: Infinity is not allowed');
    expect(d.ignored).toHaveLength(5);
  });

  test('a value that breaks a rule between parameters is left out, naming the rule', () => {
    // Idle must stay below the redline; the idle given is the one named and left out.
    const a = decodeFragment('engine.idleRpm=2000&engine.redlineRpm=1500');
    expect(a.params.engine.redlineRpm).toBe(1500);
    expect(a.params.engine.idleRpm).toBe(1000);
    expect(messages(a)).toContain(
      'params.engine.idleRpm: 2000 is not allowed; expected below engine.redlineRpm (1500 rpm)',
    );
    // A redline at the preset's idle: the redline (the only change) is left out.
    const b = decodeFragment(
      'engine.redlineRpm=1000&chassis.massKg=1400&engine.brakingTorqueNm=20',
    );
    expect(b.params.engine.redlineRpm).toBe(6000);
    expect(b.params.chassis.massKg).toBe(1400);
    expect(b.params.engine.brakingTorqueNm).toBe(20);
    expect(b.ignored).toHaveLength(1);
    expect(b.ignored[0]!.path).toBe('params.engine.redlineRpm');
    expect(b.ignored[0]!.message).toContain('expected below engine.redlineRpm (1000 rpm)');
    // Downshift above the preset's upshift.
    const c = decodeSetupObject({ params: { gearbox: { downshiftRpm: 6000 } } });
    expect(c.params.gearbox.downshiftRpm).toBe(2500);
    expect(messages(c)).toContain(
      'params.gearbox.downshiftRpm: 6000 is not allowed; expected below gearbox.upshiftRpm',
    );
  });

  test('an unknown preset falls back to the default and says so', () => {
    const d = decodeFragment('preset=formula-1&chassis.massKg=1200');
    expect(d.setup.presetId).toBe('corvette');
    expect(d.params.chassis.massKg).toBe(1200);
    expect(messages(d)).toContain(
      'preset: "formula-1" is not allowed; expected one of "corvette", "lecture-basic", "hatchback", "rally-gravel"',
    );
  });
});

describe('bad input: huge strings', () => {
  test('a link over the cap is ignored whole, saying how long it was', () => {
    const huge = `preset=hatchback&chassis.massKg=${'1'.repeat(MAX_FRAGMENT_CHARS)}`;
    const d = decodeFragment(huge);
    expect(d.params).toEqual(defaultParams());
    expect(d.ignored).toHaveLength(1);
    expect(d.ignored[0]!.message).toContain(`at most ${MAX_FRAGMENT_CHARS} are read`);
  });

  test('one huge entry is ignored, the others apply', () => {
    const d = decodeFragment(
      `chassis.massKg=${'9'.repeat(MAX_ENTRY_CHARS + 10)}&tyres.frictionCoefficient=0.6`,
    );
    expect(d.params.tyres.frictionCoefficient).toBe(0.6);
    expect(d.params.chassis.massKg).toBe(1500);
    expect(messages(d)).toContain(
      `chassis.massKg: the entry is ${MAX_ENTRY_CHARS + 25} characters long`,
    );
  });

  test('a huge string value in a file is refused with the value cut short', () => {
    const d = decodeSetupJson(
      JSON.stringify({ params: { chassis: { massKg: 'x'.repeat(100_000), cgHeightM: 0.45 } } }),
    );
    expect(d.params.chassis.cgHeightM).toBe(0.45);
    expect(d.ignored).toHaveLength(1);
    expect(d.ignored[0]!.message.length).toBeLessThan(200);
    expect(d.ignored[0]!.message).toContain('expected a number from 500 to 10000 kg');
  });

  test('a huge key is named briefly', () => {
    const key = 'k'.repeat(50_000);
    const d = decodeSetupJson(JSON.stringify({ params: { chassis: { [key]: 1 } } }));
    expect(d.ignored).toHaveLength(1);
    expect(d.ignored[0]!.message.length).toBeLessThan(300);
    expect(d.ignored[0]!.message).toContain('unknown parameter');
  });

  test('a file over the cap is not parsed at all', () => {
    const d = decodeSetupJson(`{"params":{}, "pad": "${' '.repeat(MAX_JSON_CHARS)}"}`);
    expect(d.params).toEqual(defaultParams());
    expect(messages(d)).toContain(`at most ${MAX_JSON_CHARS} are read`);
  });

  test('a huge list is refused by its length', () => {
    const d = decodeSetupObject({ params: { gearbox: { ratios: new Array(1_000_000).fill(1) } } });
    expect(d.params.gearbox.ratios).toEqual([2.66, 1.78, 1.3, 1.0, 0.74, 0.5]);
    expect(messages(d)).toContain('expected a list of 1 to 10 numbers');
  });

  test('too many entries: only the first are read, and the report is capped', () => {
    const d = decodeFragment(
      Array.from({ length: MAX_ENTRIES + 100 }, (_, i) => `x${i}=1`).join('&'),
    );
    expect(d.params).toEqual(defaultParams());
    expect(d.ignored).toHaveLength(MAX_REPORTED + 1);
    expect(d.ignored[0]!.message).toContain(`only the first ${MAX_ENTRIES} are read`);
    expect(d.ignored[MAX_REPORTED]!.message).toBe(
      `… and ${MAX_ENTRIES + 1 - MAX_REPORTED} more ignored parts`,
    );
  });

  test.each([5000, 120_000])('JSON nested %i deep does not break the page', (depth) => {
    const deep = `{"params":{"chassis":{"massKg":${'['.repeat(depth)}${']'.repeat(depth)},"cgHeightM":0.4}}}`;
    expect(deep.length).toBeLessThan(MAX_JSON_CHARS);
    const d = decodeSetupJson(deep);
    expect(d.params).toEqual({
      ...defaultParams(),
      chassis: { ...defaultParams().chassis, cgHeightM: 0.4 },
    });
    expect(d.ignored).toHaveLength(1);
    expect(d.ignored[0]!.path).toBe('params.chassis.massKg');
  });
});

describe('bad input: unknown keys', () => {
  test('in a link', () => {
    const d = decodeFragment('chassis.wings=2&turbo.boost=1&colour=red&aero.dragCoefficient=0.3');
    expect(d.params.aero.dragCoefficient).toBe(0.3);
    const m = messages(d);
    expect(m).toContain(
      'params.chassis.wings: unknown parameter; chassis has massKg, yawInertiaKgM2',
    );
    expect(m).toContain('params.turbo: unknown parameter group; expected one of chassis, aero');
    expect(m).toContain('colour: unknown entry; expected v, preset or group.key');
    expect(d.ignored).toHaveLength(3);
  });

  test('in a file', () => {
    const d = decodeSetupObject({
      preset: 'rally-gravel',
      colour: 'blue',
      params: { chassis: { wings: 2, massKg: 1300 }, turbo: { boost: 1 } },
    });
    expect(d.params).toEqual({
      ...presetParams('rally-gravel'),
      chassis: { ...presetParams('rally-gravel').chassis, massKg: 1300 },
    });
    expect(d.ignored.map((p) => p.path)).toEqual([
      'colour',
      'params.chassis.wings',
      'params.turbo',
    ]);
  });

  test('a parameter given twice in a link: the first is used, the second reported', () => {
    const d = decodeFragment(
      'chassis.massKg=1200&chassis.massKg=1300&preset=hatchback&preset=corvette',
    );
    expect(d.params.chassis.massKg).toBe(1200);
    expect(d.setup.presetId).toBe('hatchback');
    expect(messages(d)).toContain(
      'params.chassis.massKg: given more than once; the first value is used',
    );
    expect(messages(d)).toContain('preset: given more than once');
  });

  test('an unknown link version is read as version 1, with a note', () => {
    const d = decodeFragment('v=7&chassis.massKg=1200');
    expect(d.params.chassis.massKg).toBe(1200);
    expect(messages(d)).toContain('v: "7" is not a known version');
  });
});

describe('bad input: __proto__, constructor, prototype', () => {
  test('in a link: reported, and nothing is polluted', () => {
    const d = decodeFragment(
      '__proto__.polluted=1&chassis.__proto__=1&constructor.prototype=1&chassis.constructor=1' +
        '&prototype.x=1&chassis.massKg=1200&preset=__proto__',
    );
    expect(d.params.chassis.massKg).toBe(1200);
    expect(d.setup.presetId).toBe('corvette');
    const m = messages(d);
    expect(m).toContain('params.__proto__: not a parameter group');
    expect(m).toContain('params.chassis.__proto__: not a parameter');
    expect(m).toContain('params.constructor: not a parameter group');
    expect(m).toContain('params.chassis.constructor: not a parameter');
    expect(m).toContain('params.prototype: not a parameter group');
    expect(m).toContain('preset: "__proto__" is not allowed');
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(Object.getPrototypeOf(d.params)).toBe(Object.prototype);
    expect(Object.getPrototypeOf(d.params.chassis)).toBe(Object.prototype);
  });

  test('in a file (JSON.parse makes __proto__ an own key): reported, nothing polluted', () => {
    const text =
      '{"__proto__":{"polluted":1},"preset":"hatchback","params":{"__proto__":{"massKg":600},' +
      '"chassis":{"__proto__":{"polluted":2},"constructor":{"prototype":{"polluted":3}},"massKg":1000}}}';
    const d = decodeSetupJson(text);
    expect(d.params).toEqual(hatchbackWith((p) => (p.chassis.massKg = 1000)));
    expect(d.ignored.map((p) => p.path)).toEqual([
      '__proto__',
      'params.__proto__',
      'params.chassis.__proto__',
      'params.chassis.constructor',
    ]);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(Object.getPrototypeOf(d.params.chassis)).toBe(Object.prototype);
    expect(Object.keys(d.setup.changes)).toEqual(['chassis']);
    expect(Object.keys(d.setup.changes.chassis ?? {})).toEqual(['massKg']);
  });
});

describe('bad input: malformed encoding', () => {
  test.each([
    ['%', '%: malformed percent-encoding'],
    ['chassis.massKg=%E0%A4%A', 'chassis.massKg: malformed percent-encoding'],
    ['%ZZ=1', '%ZZ: malformed percent-encoding'],
    ['chassis.massKg', 'chassis.massKg: no value'],
    ['=1', ': unknown entry'],
    ['preset', 'preset: no value'],
    ['preset=', 'preset: "" is not allowed'],
    [
      'chassis.massKg=',
      'params.chassis.massKg: "" is not allowed; expected a number from 500 to 10000 kg',
    ],
    [
      'gearbox.ratios=',
      'params.gearbox.ratios: [] is not allowed; expected a list of 1 to 10 numbers',
    ],
    ['gearbox.ratios=1,,2', 'params.gearbox.ratios[1]: "" is not allowed'],
    ['engine.torqueCurve=1:2:3,4:5', 'params.engine.torqueCurve[0]: "1:2:3" is not allowed'],
    ['chassis.massKg=1 400', 'params.chassis.massKg: "1 400" is not allowed'],
    ['chassis.massKg=NaN', 'params.chassis.massKg: "NaN" is not allowed'],
    ['chassis.massKg=Infinity', 'params.chassis.massKg: "Infinity" is not allowed'],
  ])('%s', (frag, expected) => {
    const d = decodeFragment(`${frag}&tyres.frictionCoefficient=0.9`);
    expect(messages(d)).toContain(expected);
    expect(d.params.tyres.frictionCoefficient).toBe(0.9);
    expectValid(d.params);
  });

  test('separators only', () => {
    for (const f of ['&&&', '#&', '&=&']) expectValid(decodeFragment(f).params);
    expect(decodeFragment('&&&').ignored).toEqual([]);
  });

  test.each(['{', 'nul', '{"params": {"chassis": {"massKg": 1400}', "{'preset': 'corvette'}", ''])(
    'malformed JSON %j',
    (text) => {
      const d = decodeSetupJson(text);
      expect(d.params).toEqual(defaultParams());
      expect(d.ignored).toHaveLength(1);
      expect(d.ignored[0]!.message).toContain('not valid JSON');
    },
  );

  test('readNumberText reads decimals only', () => {
    expect(readNumberText('12')).toBe(12);
    expect(readNumberText('-0.5')).toBe(-0.5);
    expect(readNumberText('.5')).toBe(0.5);
    expect(readNumberText('1e3')).toBe(1000);
    for (const s of ['', ' 1', '0x10', 'Infinity', 'NaN', '1,5', '1e', '--1']) {
      expect(readNumberText(s)).toBe(s);
    }
  });
});
