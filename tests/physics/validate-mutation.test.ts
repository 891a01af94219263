/**
 * packages/car-physics-engine/src/physics/validate.ts against the schema's ranges and the
 * message format its header promises (issue 26, mutation testing; see
 * docs/tests.md#mutation-testing): every error names the field (a dotted path), the value and
 * the allowed range, as `<path>: <value> is not allowed; expected <expected>`. The ranges are
 * the schema's (chassis.massKg 500…10000 kg, gearbox.ratios 1…10 numbers of 0.1…10,
 * engine.torqueCurve 2…64 points of 0…20000 rpm and 0…5000 N·m, drivetrain.layout rwd, fwd or
 * awd), written out here by hand; the boundaries are tried at the bound and one step past it.
 */
import { describe, expect, it, vi } from 'vitest';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import {
  type CarParams,
  PARAM_GROUPS,
  SCHEMA,
  type ParamSpec,
} from '../../packages/car-physics-engine/src/physics/schema';
import {
  ValidationError,
  applyPatch,
  checkNumber,
  checkParamRelations,
  checkValue,
  fail,
  isPlainObject,
  parseParamPatch,
  show,
  specOf,
} from '../../packages/car-physics-engine/src/physics/validate';

/** The ValidationError `f` throws (or fails the test when it throws none or another). */
function caught(f: () => unknown): ValidationError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(ValidationError);
    return e as ValidationError;
  }
  throw new Error('expected a ValidationError');
}

const listSpec = (): ParamSpec => SCHEMA.gearbox.ratios;
const curveSpec = (): ParamSpec => SCHEMA.engine.torqueCurve;

describe('ValidationError and fail', () => {
  it('carries the path, the message and its name', () => {
    const e = new ValidationError('a.b', 'a.b: bad');
    expect(e).toBeInstanceOf(Error);
    expect(e.path).toBe('a.b');
    expect(e.message).toBe('a.b: bad');
    expect(e.name).toBe('ValidationError');
  });

  it('fail writes "<path>: <value> is not allowed; expected <expected>"', () => {
    const e = caught(() => fail('chassis.massKg', 12, 'something else'));
    expect(e.path).toBe('chassis.massKg');
    expect(e.message).toBe('chassis.massKg: 12 is not allowed; expected something else');
  });
});

describe('show', () => {
  it('numbers as String gives them, NaN as NaN, undefined by name', () => {
    expect(show(1.5)).toBe('1.5');
    expect(show(-0.25)).toBe('-0.25');
    expect(show(Infinity)).toBe('Infinity');
    expect(show(NaN)).toBe('NaN');
    expect(show(undefined)).toBe('undefined');
  });

  it('everything else as JSON', () => {
    expect(show('rwd')).toBe('"rwd"');
    expect(show(null)).toBe('null');
    expect(show(true)).toBe('true');
    expect(show([1, 2])).toBe('[1,2]');
    expect(show({ a: 1 })).toBe('{"a":1}');
  });

  it('what JSON has no text for (a function, a symbol) as String gives it', () => {
    const f = function named() {};
    expect(show(f)).toBe(String(f));
    expect(show(Symbol('s'))).toBe('Symbol(s)');
  });

  it('what JSON cannot write says what it is', () => {
    const list: unknown[] = [];
    list.push(list);
    expect(show(list)).toBe('a list');
    const obj: Record<string, unknown> = {};
    obj.self = obj;
    expect(show(obj)).toBe('an object');
    expect(show(10n)).toBe('bigint');
  });

  it('cuts a text longer than 60 characters to 57 and "..."', () => {
    // A string of n letters shows as n + 2 characters (its quotes).
    const s58 = 'a'.repeat(58);
    expect(show(s58)).toBe(`"${s58}"`); // 60: kept
    const s59 = 'a'.repeat(59);
    const shown = show(s59); // 61: cut
    expect(shown).toBe(`"${'a'.repeat(56)}...`);
    expect(shown.length).toBe(60);
  });
});

describe('checkNumber', () => {
  it('takes a number at either bound and inside', () => {
    expect(checkNumber('p', 500, 500, 10000, 'kg')).toBe(500);
    expect(checkNumber('p', 10000, 500, 10000, 'kg')).toBe(10000);
    expect(checkNumber('p', 1234.5, 500, 10000, 'kg')).toBe(1234.5);
  });

  it('refuses a number just past either bound, with the range and its unit', () => {
    const below = caught(() => checkNumber('chassis.massKg', 499.99, 500, 10000, 'kg'));
    expect(below.path).toBe('chassis.massKg');
    expect(below.message).toBe(
      'chassis.massKg: 499.99 is not allowed; expected a number from 500 to 10000 kg',
    );
    const above = caught(() => checkNumber('chassis.massKg', 10000.01, 500, 10000, 'kg'));
    expect(above.message).toBe(
      'chassis.massKg: 10000.01 is not allowed; expected a number from 500 to 10000 kg',
    );
  });

  it('a pure number (no unit) has no unit after its range', () => {
    const e = caught(() => checkNumber('scale', 3, 0, 2, ''));
    expect(e.message).toBe('scale: 3 is not allowed; expected a number from 0 to 2');
  });

  it('refuses what is not a finite number', () => {
    for (const [v, text] of [
      ['7', '"7"'],
      [NaN, 'NaN'],
      [Infinity, 'Infinity'],
      [-Infinity, '-Infinity'],
      [null, 'null'],
      [undefined, 'undefined'],
    ] as const) {
      const e = caught(() => checkNumber('x', v, -1e9, 1e9, 'm'));
      expect(e.message).toBe(
        `x: ${text} is not allowed; expected a number from -1000000000 to 1000000000 m`,
      );
    }
  });
});

describe('checkValue', () => {
  it('a number against its spec', () => {
    expect(checkValue('chassis.massKg', SCHEMA.chassis.massKg, 1600)).toBe(1600);
    expect(caught(() => checkValue('chassis.massKg', SCHEMA.chassis.massKg, 400)).message).toBe(
      'chassis.massKg: 400 is not allowed; expected a number from 500 to 10000 kg',
    );
  });

  it('a switch: true or false only', () => {
    expect(checkValue('aids.abs', SCHEMA.aids.abs, true)).toBe(true);
    expect(checkValue('aids.abs', SCHEMA.aids.abs, false)).toBe(false);
    const e = caught(() => checkValue('aids.abs', SCHEMA.aids.abs, 1));
    expect(e.path).toBe('aids.abs');
    expect(e.message).toBe('aids.abs: 1 is not allowed; expected true or false');
  });

  it('a choice: one of its options, quoted', () => {
    expect(checkValue('drivetrain.layout', SCHEMA.drivetrain.layout, 'awd')).toBe('awd');
    for (const bad of ['4wd', 3]) {
      const e = caught(() => checkValue('drivetrain.layout', SCHEMA.drivetrain.layout, bad));
      expect(e.message).toBe(
        `drivetrain.layout: ${JSON.stringify(bad)} is not allowed; expected one of "rwd", "fwd", "awd"`,
      );
    }
  });

  it('a list: 1 to 10 numbers of 0.1 to 10, a fresh copy', () => {
    const what = 'a list of 1 to 10 numbers, each from 0.1 to 10';
    const one = [3];
    const got = checkValue('gearbox.ratios', listSpec(), one) as number[];
    expect(got).toEqual([3]);
    expect(got).not.toBe(one);
    const ten = Array.from({ length: 10 }, (_, i) => 0.1 + i);
    expect(checkValue('gearbox.ratios', listSpec(), ten)).toEqual(ten);
    expect(caught(() => checkValue('gearbox.ratios', listSpec(), [])).message).toBe(
      `gearbox.ratios: [] is not allowed; expected ${what}`,
    );
    const eleven = Array.from({ length: 11 }, () => 1);
    expect(caught(() => checkValue('gearbox.ratios', listSpec(), eleven)).message).toBe(
      `gearbox.ratios: ${JSON.stringify(eleven)} is not allowed; expected ${what}`,
    );
    expect(caught(() => checkValue('gearbox.ratios', listSpec(), 2)).message).toBe(
      `gearbox.ratios: 2 is not allowed; expected ${what}`,
    );
    const e = caught(() => checkValue('gearbox.ratios', listSpec(), [2, 1, 0.05]));
    expect(e.path).toBe('gearbox.ratios[2]');
    expect(e.message).toBe(
      'gearbox.ratios[2]: 0.05 is not allowed; expected a number from 0.1 to 10',
    );
  });

  it('a curve: 2 to 64 increasing [rpm, N·m] points in range, a fresh copy', () => {
    const what = 'a list of 2 to 64 [rpm, N·m] points';
    const pts: [number, number][] = [
      [1000, 300],
      [6000, 250],
    ];
    const got = checkValue('engine.torqueCurve', curveSpec(), pts) as [number, number][];
    expect(got).toEqual(pts);
    expect(got).not.toBe(pts);
    expect(got[0]).not.toBe(pts[0]);
    const max = Array.from({ length: 64 }, (_, i) => [i * 100, 200]);
    expect(checkValue('engine.torqueCurve', curveSpec(), max)).toEqual(max);
    expect(caught(() => checkValue('engine.torqueCurve', curveSpec(), [[1000, 300]])).message).toBe(
      `engine.torqueCurve: [[1000,300]] is not allowed; expected ${what}`,
    );
    const over = Array.from({ length: 65 }, (_, i) => [i, 1]);
    const eo = caught(() => checkValue('engine.torqueCurve', curveSpec(), over));
    expect(eo.path).toBe('engine.torqueCurve');
    expect(eo.message).toBe(`engine.torqueCurve: ${show(over)} is not allowed; expected ${what}`);
    expect(caught(() => checkValue('engine.torqueCurve', curveSpec(), 'flat')).message).toBe(
      `engine.torqueCurve: "flat" is not allowed; expected ${what}`,
    );
  });

  it("a curve's points: pairs, each number in its range, x increasing", () => {
    const c = curveSpec();
    const pair = caught(() => checkValue('e.c', c, [[1000, 300], [2000]]));
    expect(pair.path).toBe('e.c[1]');
    expect(pair.message).toBe('e.c[1]: [2000] is not allowed; expected a pair [rpm, N·m]');
    const triple = caught(() =>
      checkValue('e.c', c, [
        [1000, 300, 1],
        [2000, 1],
      ]),
    );
    expect(triple.path).toBe('e.c[0]');
    expect(triple.message).toBe('e.c[0]: [1000,300,1] is not allowed; expected a pair [rpm, N·m]');
    const notList = caught(() => checkValue('e.c', c, [{ 0: 1, 1: 2, length: 2 }, [2, 2]]));
    expect(notList.path).toBe('e.c[0]');
    const x = caught(() =>
      checkValue('e.c', c, [
        [1000, 300],
        [20001, 300],
      ]),
    );
    expect(x.path).toBe('e.c[1][0]');
    expect(x.message).toBe(
      'e.c[1][0]: 20001 is not allowed; expected a number from 0 to 20000 rpm',
    );
    const y = caught(() =>
      checkValue('e.c', c, [
        [1000, 5000.5],
        [2000, 1],
      ]),
    );
    expect(y.path).toBe('e.c[0][1]');
    expect(y.message).toBe(
      'e.c[0][1]: 5000.5 is not allowed; expected a number from 0 to 5000 N·m',
    );
    // The range's own ends are allowed.
    expect(
      checkValue('e.c', c, [
        [0, 0],
        [20000, 5000],
      ]),
    ).toEqual([
      [0, 0],
      [20000, 5000],
    ]);
    const same = caught(() =>
      checkValue('e.c', c, [
        [1000, 300],
        [3000, 300],
        [3000, 200],
      ]),
    );
    expect(same.path).toBe('e.c[2][0]');
    expect(same.message).toBe(
      "e.c[2][0]: 3000 is not allowed; expected an rpm above the previous point's 3000 (increasing)",
    );
    const back = caught(() =>
      checkValue('e.c', c, [
        [1000, 300],
        [999, 300],
      ]),
    );
    expect(back.message).toBe(
      "e.c[1][0]: 999 is not allowed; expected an rpm above the previous point's 1000 (increasing)",
    );
  });
});

describe('isPlainObject and specOf', () => {
  it('an object, not null, not a list, not a number', () => {
    expect(isPlainObject({})).toBe(true);
    expect(isPlainObject(null)).toBe(false);
    expect(isPlainObject([])).toBe(false);
    expect(isPlainObject(3)).toBe(false);
    expect(isPlainObject('x')).toBe(false);
  });

  it("finds a spec by group and key, none for unknown ones or an object's own names", () => {
    expect(specOf('chassis', 'massKg')).toBe(SCHEMA.chassis.massKg);
    expect(specOf('chassis', 'nope')).toBeUndefined();
    expect(specOf('nope', 'massKg')).toBeUndefined();
    expect(specOf('toString', 'length')).toBeUndefined();
    expect(specOf('chassis', 'toString')).toBeUndefined();
  });
});

describe('parseParamPatch', () => {
  it('returns a clean copy of a good patch', () => {
    const ratios = [3, 2, 1];
    const raw = { chassis: { massKg: 1400 }, gearbox: { ratios, autoShift: false } };
    const got = parseParamPatch(raw);
    expect(got).toEqual(raw);
    expect(got.gearbox!.ratios).not.toBe(ratios);
    expect(got.chassis).not.toBe(raw.chassis);
    expect(parseParamPatch({})).toEqual({});
  });

  it('refuses what is not an object of groups', () => {
    for (const bad of [null, [], 4]) {
      const e = caught(() => parseParamPatch(bad));
      expect(e.path).toBe('params');
      expect(e.message).toBe(
        `params: ${show(bad)} is not allowed; expected an object of parameter groups`,
      );
    }
    expect(caught(() => parseParamPatch(3, 'scenario.params')).message).toBe(
      'scenario.params: 3 is not allowed; expected an object of parameter groups',
    );
  });

  it('names an unknown group and lists the groups', () => {
    const e = caught(() => parseParamPatch({ chassis: {}, suspension: {} }));
    expect(e.path).toBe('params.suspension');
    expect(e.message).toBe(
      `params.suspension: unknown parameter group; expected one of ${PARAM_GROUPS.join(', ')}`,
    );
    expect(e.message).toContain('chassis, aero, tyres, wheels, engine');
    expect(caught(() => parseParamPatch({ toString: {} })).path).toBe('params.toString');
  });

  it('refuses a group that is not an object', () => {
    const e = caught(() => parseParamPatch({ chassis: 5 }));
    expect(e.path).toBe('params.chassis');
    expect(e.message).toBe(
      'params.chassis: 5 is not allowed; expected an object of chassis parameters',
    );
  });

  it("names an unknown key and lists the group's keys", () => {
    const e = caught(() => parseParamPatch({ aids: { abs: true, launch: true } }, 'p'));
    expect(e.path).toBe('p.aids.launch');
    expect(e.message).toBe(
      'p.aids.launch: unknown parameter; aids has abs, tcs, esc, absSlipFactor, tcsSlipFactor, escGainNmPerRadps, escDeadbandRadps',
    );
    expect(caught(() => parseParamPatch({ aids: { constructor: 1 } })).path).toBe(
      'params.aids.constructor',
    );
  });

  it('checks each value at its path', () => {
    const e = caught(() => parseParamPatch({ chassis: { massKg: 1e6 } }));
    expect(e.path).toBe('params.chassis.massKg');
    expect(e.message).toBe(
      'params.chassis.massKg: 1000000 is not allowed; expected a number from 500 to 10000 kg',
    );
  });
});

describe('checkParamRelations and applyPatch', () => {
  const base = (): CarParams => presetParams('corvette');

  it('idle must be below the redline', () => {
    const p = base();
    p.engine.idleRpm = p.engine.redlineRpm;
    const e = caught(() => checkParamRelations(p));
    expect(e.path).toBe('params.engine.idleRpm');
    expect(e.message).toBe(
      `params.engine.idleRpm: ${p.engine.redlineRpm} is not allowed; expected below engine.redlineRpm (${p.engine.redlineRpm} rpm)`,
    );
    p.engine.idleRpm = p.engine.redlineRpm - 1;
    expect(() => checkParamRelations(p)).not.toThrow();
  });

  it('the downshift must be below the upshift', () => {
    const p = base();
    p.gearbox.upshiftRpm = 4000;
    p.gearbox.downshiftRpm = 4000;
    const e = caught(() => checkParamRelations(p, 'q'));
    expect(e.path).toBe('q.gearbox.downshiftRpm');
    expect(e.message).toBe(
      'q.gearbox.downshiftRpm: 4000 is not allowed; expected below gearbox.upshiftRpm (4000 rpm)',
    );
    p.gearbox.downshiftRpm = 3999;
    expect(() => checkParamRelations(p)).not.toThrow();
  });

  it('applies a patch to a copy, deep-copying lists and curves', () => {
    const b = base();
    const before = JSON.stringify(b);
    const ratios = [3, 2, 1];
    const curve: [number, number][] = [
      [1000, 200],
      [7000, 300],
    ];
    const out = applyPatch(b, {
      chassis: { massKg: 900 },
      gearbox: { ratios },
      engine: { torqueCurve: curve },
    });
    expect(JSON.stringify(b)).toBe(before);
    expect(out).not.toBe(b);
    expect(out.chassis.massKg).toBe(900);
    expect(out.chassis.yawInertiaKgM2).toBe(b.chassis.yawInertiaKgM2);
    expect(out.gearbox.ratios).toEqual([3, 2, 1]);
    expect(out.gearbox.ratios).not.toBe(ratios);
    expect(out.engine.torqueCurve).toEqual(curve);
    expect(out.engine.torqueCurve).not.toBe(curve);
    expect(out.engine.torqueCurve[0]).not.toBe(curve[0]);
    ratios[0] = 9;
    curve[0]![1] = 1;
    expect(out.gearbox.ratios[0]).toBe(3);
    expect(out.engine.torqueCurve[0]![1]).toBe(200);
  });

  it('checks the relations of the result at its path', () => {
    const b = base();
    const e = caught(() =>
      applyPatch(b, { engine: { idleRpm: b.engine.redlineRpm + 10 } }, 'scenario.params'),
    );
    expect(e.path).toBe('scenario.params.engine.idleRpm');
    expect(caught(() => applyPatch(b, { engine: { idleRpm: b.engine.redlineRpm } })).path).toBe(
      'params.engine.idleRpm',
    );
  });
});

describe('the module loaded afresh inside a test', () => {
  // Its module-level helpers are made while it loads; under --testFiles Stryker switches a
  // mutant on only after the test files have loaded (stryker-js #6144), so this test loads the
  // module again, with the mutant on.
  it('a unit follows the range after a space, a pure number has none', async () => {
    vi.resetModules();
    const m = await import('../../packages/car-physics-engine/src/physics/validate');
    expect(() => m.checkNumber('p', 0, 1, 2, 'kg')).toThrow(
      'p: 0 is not allowed; expected a number from 1 to 2 kg',
    );
    expect(() => m.checkNumber('p', 0, 1, 2, '')).toThrow(
      /^p: 0 is not allowed; expected a number from 1 to 2$/,
    );
  });
});
