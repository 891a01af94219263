/**
 * parseScenario's checks, field by field (issue 26, mutation testing): every field's error
 * names the field from the top of the file (or from the file's name), the value and the
 * allowed range, as the module comment promises; every accepted field lands where the
 * Scenario says. The expected messages are written out by hand from validate.ts's format,
 * `<path>: <value> is not allowed; expected <what>`.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { createCar } from '../../packages/car-physics-engine/src/engine/car';
import { PRESETS, presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import { DEFAULT_INITIAL } from '../../packages/car-physics-engine/src/physics/state';
import { ValidationError } from '../../packages/car-physics-engine/src/physics/validate';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';

/** The ValidationError `f` throws, as [path, message]. */
function rejection(f: () => unknown): [string, string] {
  try {
    f();
  } catch (e) {
    if (!(e instanceof ValidationError)) throw e;
    return [e.path, e.message];
  }
  throw new Error('expected a ValidationError, got none');
}

const bad = (path: string, value: string, expected: string): [string, string] => [
  path,
  `${path}: ${value} is not allowed; expected ${expected}`,
];

describe('parseScenario: the whole file', () => {
  it('takes an empty object for the defaults, with no snapshot key at all', () => {
    const sc = parseScenario({});
    expect(sc.presetId).toBe('corvette');
    expect(sc.params).toEqual(presetParams('corvette'));
    expect(sc.initial).toEqual({ speedMps: 0, gear: 1, xM: 0, yM: 0, headingRad: 0 });
    expect(sc.initial).not.toBe(DEFAULT_INITIAL);
    expect(sc.controls).toEqual([]);
    expect(sc.holdSpeed).toBe(false);
    expect(sc.durationS).toBe(10);
    expect(sc.dtS).toBe(0.001);
    expect('initialSnapshot' in sc).toBe(false);
    expect(Object.keys(sc).sort()).toEqual(
      ['controls', 'dtS', 'durationS', 'holdSpeed', 'initial', 'params', 'presetId'].sort(),
    );
  });

  it('rejects what is not an object, named "scenario" or by the file name', () => {
    expect(rejection(() => parseScenario(5))).toEqual(bad('scenario', '5', 'a JSON object'));
    expect(rejection(() => parseScenario([1]))).toEqual(bad('scenario', '[1]', 'a JSON object'));
    expect(rejection(() => parseScenario(null, 'drive.json'))).toEqual(
      bad('drive.json', 'null', 'a JSON object'),
    );
  });

  it('rejects an unknown top-level field, naming it and the allowed ones', () => {
    const allowed = 'preset, params, initial, controls, test, duration, dt';
    expect(rejection(() => parseScenario({ speed: 3 }))).toEqual([
      'speed',
      `speed: unknown field; expected one of ${allowed}`,
    ]);
    expect(rejection(() => parseScenario({ duration: 1, speed: 3 }, 'f'))).toEqual([
      'f.speed',
      `f.speed: unknown field; expected one of ${allowed}`,
    ]);
  });

  it('prefixes every path with the name when one is given', () => {
    expect(rejection(() => parseScenario({ duration: -1 }, 'f'))[0]).toBe('f.duration');
    expect(rejection(() => parseScenario({ dt: 1 }, 'f'))[0]).toBe('f.dt');
    expect(rejection(() => parseScenario({ preset: 'x' }, 'f'))[0]).toBe('f.preset');
    expect(rejection(() => parseScenario({ initial: { x: 2e6 } }, 'f'))[0]).toBe('f.initial.x');
    expect(rejection(() => parseScenario({ controls: [{ t: -1 }] }, 'f'))[0]).toBe(
      'f.controls[0].t',
    );
    expect(rejection(() => parseScenario({ test: { holdSpeed: 1 } }, 'f'))[0]).toBe(
      'f.test.holdSpeed',
    );
    expect(rejection(() => parseScenario({ params: { chassis: { massKg: -1 } } }, 'f'))[0]).toBe(
      'f.params.chassis.massKg',
    );
  });
});

describe('parseScenario: preset and params', () => {
  it('takes each preset by its id, with its parameters', () => {
    for (const p of PRESETS) {
      const sc = parseScenario({ preset: p.id });
      expect(sc.presetId).toBe(p.id);
      expect(sc.params).toEqual(presetParams(p.id));
    }
  });

  it('rejects an unknown preset or one that is no string, listing the quoted ids', () => {
    const ids = '"corvette", "lecture-basic", "hatchback", "rally-gravel"';
    expect(PRESETS.map((p) => p.id)).toEqual([
      'corvette',
      'lecture-basic',
      'hatchback',
      'rally-gravel',
    ]);
    expect(rejection(() => parseScenario({ preset: 'nope' }))).toEqual(
      bad('preset', '"nope"', `one of ${ids}`),
    );
    expect(rejection(() => parseScenario({ preset: 3 }))).toEqual(
      bad('preset', '3', `one of ${ids}`),
    );
  });

  it('applies the params patch on the preset, and names its errors from params', () => {
    const sc = parseScenario({ preset: 'hatchback', params: { chassis: { massKg: 1234 } } });
    expect(sc.params.chassis.massKg).toBe(1234);
    expect({ ...sc.params, chassis: { ...sc.params.chassis, massKg: 0 } }).toEqual({
      ...presetParams('hatchback'),
      chassis: { ...presetParams('hatchback').chassis, massKg: 0 },
    });
    expect(rejection(() => parseScenario({ params: { chassis: { massKg: -1 } } }))).toEqual(
      bad('params.chassis.massKg', '-1', 'a number from 500 to 10000 kg'),
    );
    // A relation between two fields, checked on the patched whole, is named from params too.
    const up = presetParams('corvette').gearbox.upshiftRpm;
    expect(rejection(() => parseScenario({ params: { gearbox: { downshiftRpm: up } } }))).toEqual(
      bad('params.gearbox.downshiftRpm', String(up), `below gearbox.upshiftRpm (${up} rpm)`),
    );
  });
});

describe('parseScenario: initial', () => {
  it('takes every field of the start, the rest from the defaults', () => {
    expect(parseScenario({ initial: { speed: -150 } }).initial).toEqual({
      ...DEFAULT_INITIAL,
      speedMps: -150,
    });
    expect(parseScenario({ initial: { gear: -1 } }).initial).toEqual({
      ...DEFAULT_INITIAL,
      gear: -1,
    });
    expect(parseScenario({ initial: { x: -1e6 } }).initial).toEqual({
      ...DEFAULT_INITIAL,
      xM: -1e6,
    });
    expect(parseScenario({ initial: { y: 1e6 } }).initial).toEqual({ ...DEFAULT_INITIAL, yM: 1e6 });
    expect(parseScenario({ initial: { heading: -1000 } }).initial).toEqual({
      ...DEFAULT_INITIAL,
      headingRad: -1000,
    });
    expect(
      parseScenario({ initial: { speed: 20, gear: 4, x: 1, y: 2, heading: 0.5 } }).initial,
    ).toEqual({ speedMps: 20, gear: 4, xM: 1, yM: 2, headingRad: 0.5 });
  });

  it('rejects a start that is no object, or has an unknown field', () => {
    expect(rejection(() => parseScenario({ initial: 3 }))).toEqual(
      bad('initial', '3', 'an object with speed, gear, x, y, heading'),
    );
    expect(rejection(() => parseScenario({ initial: { z: 1 } }))).toEqual([
      'initial.z',
      'initial.z: unknown field; expected one of speed, gear, x, y, heading, snapshot',
    ]);
  });

  it('rejects each field out of its range, with its unit', () => {
    expect(rejection(() => parseScenario({ initial: { speed: 151 } }))).toEqual(
      bad('initial.speed', '151', 'a number from -150 to 150 m/s'),
    );
    expect(rejection(() => parseScenario({ initial: { x: 1000001 } }))).toEqual(
      bad('initial.x', '1000001', 'a number from -1000000 to 1000000 m'),
    );
    expect(rejection(() => parseScenario({ initial: { y: -1000001 } }))).toEqual(
      bad('initial.y', '-1000001', 'a number from -1000000 to 1000000 m'),
    );
    expect(rejection(() => parseScenario({ initial: { heading: 1001 } }))).toEqual(
      bad('initial.heading', '1001', 'a number from -1000 to 1000 rad'),
    );
  });

  it('takes a gear from -1 to the gearbox’s top gear, whole, and nothing else', () => {
    // The corvette has six forward gears.
    expect(presetParams('corvette').gearbox.ratios).toHaveLength(6);
    const gear = 'a whole number from -1 (reverse) to 6';
    expect(parseScenario({ initial: { gear: 6 } }).initial.gear).toBe(6);
    expect(parseScenario({ initial: { gear: 0 } }).initial.gear).toBe(0);
    for (const [v, shown] of [
      [7, '7'],
      [-2, '-2'],
      [1.5, '1.5'],
      ['2', '"2"'],
    ] as const) {
      expect(rejection(() => parseScenario({ initial: { gear: v } }))).toEqual(
        bad('initial.gear', shown, gear),
      );
    }
    // The top gear is the patched gearbox's, not the preset's.
    const three = { params: { gearbox: { ratios: [3, 2, 1] } } };
    expect(rejection(() => parseScenario({ ...three, initial: { gear: 4 } }))).toEqual(
      bad('initial.gear', '4', 'a whole number from -1 (reverse) to 3'),
    );
    expect(parseScenario({ ...three, initial: { gear: 3 } }).initial.gear).toBe(3);
  });
});

describe('parseScenario: initial.snapshot', () => {
  let car: ReturnType<typeof createCar>;
  let snap: number[];
  beforeAll(() => {
    car = createCar({ initial: { speedMps: 17.5, gear: 3 } });
    for (let i = 0; i < 50; i++) {
      car.step(0.001, { throttle: 1, brake: 0, steer: 0.2, handbrake: 0 });
    }
    snap = Array.from(car.snapshot());
  });

  it('keeps a copy of the snapshot and holds its forward speed for the rig', () => {
    const sc = parseScenario({ initial: { snapshot: snap } });
    expect(sc.initialSnapshot).toEqual(snap);
    expect(sc.initialSnapshot).not.toBe(snap);
    expect(sc.initial.speedMps).toBe(car.state.vLongMps);
    expect(sc.initial.speedMps).not.toBe(17.5);
  });

  it('rejects a snapshot beside other start fields, naming them', () => {
    expect(rejection(() => parseScenario({ initial: { gear: 2, snapshot: snap, x: 1 } }))).toEqual([
      'initial.snapshot',
      'initial.snapshot: a snapshot is the whole start; leave out gear, x',
    ]);
  });

  it('rejects a snapshot that is no list, or not one of this car', () => {
    expect(rejection(() => parseScenario({ initial: { snapshot: 'abc' } }))).toEqual(
      bad('initial.snapshot', '"abc"', 'a list of numbers (car.snapshot())'),
    );
    expect(rejection(() => parseScenario({ initial: { snapshot: [1, 2] } }))[0]).toBe(
      'initial.snapshot',
    );
  });
});

describe('parseScenario: duration and dt', () => {
  it('takes them within their ranges', () => {
    expect(parseScenario({ duration: 0 }).durationS).toBe(0);
    expect(parseScenario({ duration: 3600 }).durationS).toBe(3600);
    expect(parseScenario({ dt: 0.002 }).dtS).toBe(0.002);
    expect(parseScenario({ dt: 0.0001 }).dtS).toBe(0.0001);
  });

  it('rejects them outside, in seconds', () => {
    expect(rejection(() => parseScenario({ duration: 3601 }))).toEqual(
      bad('duration', '3601', 'a number from 0 to 3600 s'),
    );
    expect(rejection(() => parseScenario({ dt: 0.05 }))).toEqual(
      bad('dt', '0.05', `a number from 0.0001 to ${1 / 30} s`),
    );
  });
});

describe('parseScenario: controls', () => {
  it('keeps each change’s given fields and only those, in order', () => {
    const sc = parseScenario({
      controls: [
        { t: 0, throttle: 1 },
        { t: 0.5, brake: 0.25, steer: -1 },
        { t: 0.5, handbrake: 1, gear: -1 },
        { t: 2, steer: 1, gear: 0 },
      ],
    });
    expect(sc.controls).toStrictEqual([
      { t: 0, throttle: 1 },
      { t: 0.5, brake: 0.25, steer: -1 },
      { t: 0.5, handbrake: 1, gear: -1 },
      { t: 2, steer: 1, gear: 0 },
    ]);
  });

  it('rejects a list that is no list, or a change that is no object', () => {
    expect(rejection(() => parseScenario({ controls: {} }))).toEqual(
      bad('controls', '{}', 'a list of control changes'),
    );
    expect(rejection(() => parseScenario({ controls: [{ t: 0 }, 3] }))).toEqual(
      bad('controls[1]', '3', 'an object with t, throttle, brake, steer, handbrake, gear'),
    );
  });

  it('rejects an unknown field of a change', () => {
    expect(rejection(() => parseScenario({ controls: [{ t: 0, clutch: 1 }] }))).toEqual([
      'controls[0].clutch',
      'controls[0].clutch: unknown field; expected one of t, throttle, brake, steer, handbrake, gear',
    ]);
  });

  it('rejects a time that is missing, out of range or before the previous change', () => {
    expect(rejection(() => parseScenario({ controls: [{ throttle: 1 }] }))).toEqual(
      bad('controls[0].t', 'undefined', 'a number from 0 to 3600 s'),
    );
    expect(rejection(() => parseScenario({ controls: [{ t: 2 }, { t: 1.5 }] }))).toEqual(
      bad('controls[1].t', '1.5', 'a time at or after the previous change (2 s)'),
    );
  });

  it('rejects each input outside its range (pedals 0…1, steering −1…1, no unit)', () => {
    const cases: [string, number, string][] = [
      ['throttle', 1.5, 'a number from 0 to 1'],
      ['brake', -0.5, 'a number from 0 to 1'],
      ['steer', -1.5, 'a number from -1 to 1'],
      ['handbrake', 2, 'a number from 0 to 1'],
    ];
    for (const [k, v, what] of cases) {
      expect(rejection(() => parseScenario({ controls: [{ t: 0 }, { t: 1, [k]: v }] }))).toEqual(
        bad(`controls[1].${k}`, String(v), what),
      );
    }
    expect(rejection(() => parseScenario({ controls: [{ t: 1, gear: 9 }] }))).toEqual(
      bad('controls[0].gear', '9', 'a whole number from -1 (reverse) to 6'),
    );
  });
});

describe('parseScenario: test', () => {
  it('takes holdSpeed true or false, false when left out', () => {
    expect(parseScenario({ test: { holdSpeed: true } }).holdSpeed).toBe(true);
    expect(parseScenario({ test: { holdSpeed: false } }).holdSpeed).toBe(false);
    expect(parseScenario({ test: {} }).holdSpeed).toBe(false);
  });

  it('rejects a test that is no object, an unknown field, or a holdSpeed that is no boolean', () => {
    expect(rejection(() => parseScenario({ test: true }))).toEqual(
      bad('test', 'true', 'an object with holdSpeed'),
    );
    expect(rejection(() => parseScenario({ test: { rig: 1 } }))).toEqual([
      'test.rig',
      'test.rig: unknown field; expected one of holdSpeed',
    ]);
    expect(rejection(() => parseScenario({ test: { holdSpeed: 'yes' } }))).toEqual(
      bad('test.holdSpeed', '"yes"', 'true or false'),
    );
  });
});
