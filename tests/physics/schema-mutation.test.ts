/**
 * Mutation tests of the parameter schema (issue 26): schema.ts, schema-spec.ts, schema-body.ts,
 * schema-powertrain.ts, schema-control.ts and schema-text.ts, checked against their other
 * copies: the JSDoc above every entry (what TypeDoc shows: its description, range with its unit,
 * default, UI step, a switch's default, a choice's options), the README's table of the model
 * switches, and physical sense (a default inside its range, min < max, a positive step, the
 * torque curve's rpm increasing with the peak Monster's chart gives).
 *
 * The schema is data built when its module loads, which Stryker 9.6.1's vitest runner does not
 * switch a mutant on for under --testFiles (stryker-js issue #6144). So every test imports the
 * modules afresh (vi.resetModules, then import) inside its own body, where the mutant is on.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { documentedEntries, squash } from '../docs/schema-docs';

type Spec = Record<string, unknown> & { kind: string };
type Groups = Record<string, Record<string, Spec>>;

async function fresh(): Promise<{
  schema: typeof import('../../packages/car-physics-engine/src/physics/schema');
  text: typeof import('../../packages/car-physics-engine/src/physics/schema-text');
  spec: typeof import('../../packages/car-physics-engine/src/physics/schema-spec');
}> {
  vi.resetModules();
  const schema = await import('../../packages/car-physics-engine/src/physics/schema');
  const text = await import('../../packages/car-physics-engine/src/physics/schema-text');
  const spec = await import('../../packages/car-physics-engine/src/physics/schema-spec');
  return { schema, text, spec };
}

// --- the JSDoc of every entry, read with the TypeScript parser ------------------------------

/** group → key → its JSDoc, in the files' order. */
function docs(): Map<string, Map<string, string>> {
  const out = new Map<string, Map<string, string>>();
  for (const e of documentedEntries()) {
    if (!out.has(e.group)) out.set(e.group, new Map());
    out.get(e.group)!.set(e.key, e.doc);
  }
  return out;
}
const DOCS = docs();

const NUM = String.raw`[−-]?\d[\d.]*(?:e[−-]?\d+)?`;
const toNumber = (s: string): number => Number(s.replace('−', '-'));

// --- the README's table of model switches -------------------------------------------------

/** `model.*` switch → its values as the README lists them ("true · false" for a switch). */
function readmeSwitches(): Map<string, string[]> {
  const readme = readFileSync(join(import.meta.dirname, '../../README.md'), 'utf8');
  const out = new Map<string, string[]>();
  for (const line of readme.split('\n')) {
    const m = /^\| ((?:`\w+`(?:, )?)+)\s*\| ([^|]+)\|/.exec(line);
    if (!m) continue;
    const keys = [...m[1]!.matchAll(/`(\w+)`/g)].map((k) => k[1]!);
    const values = m[2]!
      .trim()
      .split(' · ')
      .map((v) => v.replace(/"/g, '').replace(/`/g, '').trim());
    for (const k of keys) out.set(k, values);
  }
  return out;
}

describe('the schema against its JSDoc', () => {
  it('has every documented group and key, in the documented order, and nothing else', async () => {
    const { schema } = await fresh();
    const groups = schema.SCHEMA as unknown as Groups;
    expect(Object.keys(groups)).toEqual([...DOCS.keys()]);
    for (const [g, m] of DOCS) expect(Object.keys(groups[g]!), g).toEqual([...m.keys()]);
    expect(schema.PARAM_GROUPS).toEqual([...DOCS.keys()]);
    expect(schema.PARAM_GROUPS).toEqual([
      'chassis',
      'aero',
      'tyres',
      'wheels',
      'engine',
      'gearbox',
      'drivetrain',
      'brakes',
      'aids',
      'steering',
      'model',
    ]);
  });

  it('gives each number its documented range, unit, default and UI step, in physical sense', async () => {
    const { schema } = await fresh();
    const groups = schema.SCHEMA as unknown as Groups;
    let n = 0;
    for (const [g, m] of DOCS) {
      for (const [k, doc] of m) {
        const s = groups[g]![k]!;
        if (s.kind !== 'number') continue;
        n++;
        const range = new RegExp(
          String.raw`[Rr]ange (${NUM})…(${NUM})(?: ([^,]+))?, default (${NUM}) \(UI step (${NUM})\)`,
        ).exec(doc);
        expect(range, `${g}.${k}: "${doc}"`).not.toBeNull();
        expect([s.min, s.max, s.default, s.step], `${g}.${k}`).toEqual([
          toNumber(range![1]!),
          toNumber(range![2]!),
          toNumber(range![4]!),
          toNumber(range![5]!),
        ]);
        // The unit follows the range; a dimensionless number says so instead.
        if (range![3] === undefined) {
          expect(s.unit, `${g}.${k}`).toBe('');
          expect(doc, `${g}.${k}`).toContain('Dimensionless, range');
        } else {
          expect(s.unit, `${g}.${k}`).toBe(range![3]);
        }
        expect(s.min as number).toBeLessThan(s.max as number);
        expect(s.default as number).toBeGreaterThanOrEqual(s.min as number);
        expect(s.default as number).toBeLessThanOrEqual(s.max as number);
        expect(s.step as number).toBeGreaterThan(0);
        expect(typeof s.label).toBe('string');
        expect((s.label as string).length, `${g}.${k} label`).toBeGreaterThan(0);
        expect(Object.keys(s).sort()).toEqual(
          ['default', 'kind', 'label', 'max', 'min', 'step', 'unit'].sort(),
        );
      }
    }
    expect(n).toBe(52);
  });

  it("gives each switch and choice its documented default and options, as the README's table", async () => {
    const { schema } = await fresh();
    const groups = schema.SCHEMA as unknown as Groups;
    const readme = readmeSwitches();
    let switches = 0;
    let choices = 0;
    for (const [g, m] of DOCS) {
      for (const [k, doc] of m) {
        const s = groups[g]![k]!;
        if (s.kind === 'boolean') {
          switches++;
          expect(doc, `${g}.${k}`).toContain(
            `On/off (default ${s.default === true ? 'on' : 'off'})`,
          );
          expect(typeof s.default).toBe('boolean');
          expect(Object.keys(s).sort()).toEqual(['default', 'kind', 'label', 'unit']);
          expect(s.unit).toBe('');
          if (g === 'model') expect(readme.get(k), k).toEqual(['true', 'false']);
        } else if (s.kind === 'choice') {
          choices++;
          const options = s.options as string[];
          const one = /One of ((?:"\w+"(?:, )?)+) \(default "(\w+)"\)/.exec(doc);
          expect(one, `${g}.${k}: "${doc}"`).not.toBeNull();
          expect(options, `${g}.${k}`).toEqual([...one![1]!.matchAll(/"(\w+)"/g)].map((o) => o[1]));
          expect(s.default, `${g}.${k}`).toBe(one![2]);
          expect(options).toContain(s.default);
          expect(s.unit).toBe('');
          expect(Object.keys(s).sort()).toEqual(['default', 'kind', 'label', 'options', 'unit']);
          if (g === 'model') expect([...options].sort(), k).toEqual([...readme.get(k)!].sort());
        }
        expect((s.label as string).length, `${g}.${k} label`).toBeGreaterThan(0);
      }
    }
    expect([switches, choices]).toEqual([8, 8]);
    // The defaults a reader of the README and the docs knows: the lecture's full model.
    const model = groups.model!;
    expect(model.drive!.default).toBe('engine');
    expect(model.lateral!.default).toBe('blend');
    expect(model.tyre!.default).toBe('lecture');
    expect(groups.drivetrain!.layout!.default).toBe('rwd');
    expect(groups.gearbox!.autoShift!.default).toBe(true);
    for (const aid of ['abs', 'tcs', 'esc']) expect(groups.aids![aid]!.default).toBe(false);
  });

  it('labels every entry with a short name, unique in its group', async () => {
    const { schema } = await fresh();
    const groups = schema.SCHEMA as unknown as Groups;
    for (const [g, keys] of Object.entries(groups)) {
      const labels = Object.values(keys).map((s) => s.label as string);
      for (const l of labels) {
        expect(l.length, g).toBeGreaterThan(0);
        expect(l.length, g).toBeLessThan(30);
      }
      expect(new Set(labels).size, g).toBe(labels.length);
    }
    // The lecture's symbols, as the docs write them (docs/model.md, the inspector).
    expect(groups.tyres!.frictionCoefficient!.label).toBe('μ');
    expect(groups.aero!.dragCoefficient!.label).toBe('C_drag');
    expect(groups.aero!.rollingResistance!.label).toBe('C_rr');
    expect(groups.tyres!.tractionStiffness!.label).toBe('C_t');
  });

  it('describes the gear ratios and the torque curve as their JSDoc and Monster’s chart', async () => {
    const { schema } = await fresh();
    const groups = schema.SCHEMA as unknown as Groups;
    const ratios = groups.gearbox!.ratios!;
    const rdoc = DOCS.get('gearbox')!.get('ratios')!;
    // "Dimensionless, each 0.1…10, 1…10 gears; default [2.66, 1.78, 1.3, 1.0, 0.74, 0.5]"
    const r = new RegExp(
      String.raw`each (${NUM})…(${NUM}), (\d+)…(\d+) gears; default \[([^\]]+)\]`,
    ).exec(rdoc);
    expect(r, rdoc).not.toBeNull();
    expect(ratios).toEqual({
      kind: 'list',
      label: ratios.label,
      unit: '',
      default: r![5]!.split(', ').map(Number),
      min: toNumber(r![1]!),
      max: toNumber(r![2]!),
      minLength: Number(r![3]),
      maxLength: Number(r![4]),
    });
    expect((ratios.label as string).length).toBeGreaterThan(0);
    expect(rdoc).toContain('Dimensionless');

    const curve = groups.engine!.torqueCurve!;
    const cdoc = DOCS.get('engine')!.get('torqueCurve')!;
    // "Points [rpm, N·m] with strictly increasing rpm in 0…20000 and torque in 0…5000 N·m, 2…64 points"
    const c =
      /Points \[(\w+), ([^\]]+)\] with strictly increasing rpm in (\d+)…(\d+) and torque in (\d+)…(\d+) ([^,]+), (\d+)…(\d+) points/.exec(
        cdoc,
      );
    expect(c, cdoc).not.toBeNull();
    expect({ ...curve, default: undefined, label: undefined }).toEqual({
      kind: 'curve',
      label: undefined,
      unit: c![7],
      xUnit: c![1],
      yUnit: c![2],
      default: undefined,
      xMin: Number(c![3]),
      xMax: Number(c![4]),
      yMin: Number(c![5]),
      yMax: Number(c![6]),
      minPoints: Number(c![8]),
      maxPoints: Number(c![9]),
    });
    expect((curve.label as string).length).toBeGreaterThan(0);
    expect(curve.default).toBe(schema.LS1_TORQUE_CURVE);
    // Monster's LS1 chart: 1000…5900 rpm, strictly increasing, its peak 478 N·m at 4250 rpm,
    // 393 N·m at both ends, every point a pair within the curve's ranges.
    const pts = schema.LS1_TORQUE_CURVE;
    expect(pts.length).toBe(13);
    expect(pts[0]).toEqual([1000, 393]);
    expect(pts[pts.length - 1]).toEqual([5900, 393]);
    let peak = pts[0]!;
    for (let i = 0; i < pts.length; i++) {
      expect(pts[i]!.length).toBe(2);
      if (i > 0) expect(pts[i]![0]).toBeGreaterThan(pts[i - 1]![0]);
      if (pts[i]![1] > peak[1]) peak = pts[i]!;
      expect(pts[i]![1]).toBeGreaterThan(380);
    }
    expect(peak).toEqual([4250, 478]);
    expect(pts.map((p) => p[0])).toEqual([
      1000, 1500, 2000, 2500, 3000, 3500, 4000, 4250, 4500, 5000, 5500, 5750, 5900,
    ]);
  });
});

describe('schema-text: the descriptions', () => {
  it('describes every parameter, non-empty, as the first words of its JSDoc', async () => {
    const { schema, text } = await fresh();
    const texts = text.PARAM_DESCRIPTIONS as unknown as Record<string, Record<string, string>>;
    expect(Object.keys(texts).sort()).toEqual([...schema.PARAM_GROUPS].sort());
    for (const [g, m] of DOCS) {
      expect(Object.keys(texts[g]!).sort()).toEqual([...m.keys()].sort());
      for (const [k, doc] of m) {
        const d = texts[g]![k]!;
        expect(d.length, `${g}.${k}`).toBeGreaterThan(10);
        expect(doc.startsWith(squash(d)), `${g}.${k}: "${d}" vs "${doc}"`).toBe(true);
        expect(text.paramDescription(g, k)).toBe(d);
      }
    }
  });

  it('paramDescription throws for a key or group the schema does not have', async () => {
    const { text } = await fresh();
    expect(() => text.paramDescription('chassis', 'wings')).toThrow(
      'no parameter chassis.wings in the schema',
    );
    expect(() => text.paramDescription('boat', 'massKg')).toThrow(
      'no parameter boat.massKg in the schema',
    );
    // Inherited names are not parameters.
    expect(() => text.paramDescription('chassis', 'toString')).toThrow(
      'no parameter chassis.toString in the schema',
    );
  });
});

describe('schema-spec: the constructors', () => {
  it('num, bool and choice build the specs their interfaces describe', async () => {
    const { spec } = await fresh();
    expect(spec.num('mass', 'kg', 1500, 500, 10000, 10)).toEqual({
      kind: 'number',
      label: 'mass',
      unit: 'kg',
      default: 1500,
      min: 500,
      max: 10000,
      step: 10,
    });
    expect(spec.bool('ABS', true)).toEqual({
      kind: 'boolean',
      label: 'ABS',
      unit: '',
      default: true,
    });
    const opts = ['a', 'b'] as const;
    expect(spec.choice('pick', opts, 'b')).toEqual({
      kind: 'choice',
      label: 'pick',
      unit: '',
      options: ['a', 'b'],
      default: 'b',
    });
  });
});

describe('schema.ts: listing, defaults and copies', () => {
  it('listParams gives every [group, key, spec] in schema order', async () => {
    const { schema } = await fresh();
    const list = schema.listParams();
    const want: string[] = [];
    for (const [g, m] of DOCS) for (const k of m.keys()) want.push(`${g}.${k}`);
    expect(list.map((p) => `${p.group}.${p.key}`)).toEqual(want);
    const groups = schema.SCHEMA as unknown as Groups;
    for (const p of list) expect(p.spec).toBe(groups[p.group]![p.key]);
  });

  it('defaultParams holds every default, with fresh arrays', async () => {
    const { schema } = await fresh();
    const groups = schema.SCHEMA as unknown as Groups;
    const a = schema.defaultParams() as unknown as Record<string, Record<string, unknown>>;
    expect(Object.keys(a)).toEqual(schema.PARAM_GROUPS);
    for (const [g, keys] of Object.entries(groups)) {
      expect(Object.keys(a[g]!)).toEqual(Object.keys(keys));
      for (const [k, s] of Object.entries(keys)) expect(a[g]![k], `${g}.${k}`).toEqual(s.default);
    }
    expect(a.chassis!.massKg).toBe(1500);
    expect(a.gearbox!.ratios).toEqual([2.66, 1.78, 1.3, 1.0, 0.74, 0.5]);
    // Deep copies: neither the list, the curve nor its points are the schema's.
    expect(a.gearbox!.ratios).not.toBe(groups.gearbox!.ratios!.default);
    const curve = a.engine!.torqueCurve as number[][];
    expect(curve).not.toBe(schema.LS1_TORQUE_CURVE);
    expect(curve[0]).not.toBe(schema.LS1_TORQUE_CURVE[0]);
    curve[0]![1] = 0;
    (a.gearbox!.ratios as number[])[0] = 9;
    expect(schema.LS1_TORQUE_CURVE[0]![1]).toBe(393);
    expect(schema.defaultParams().gearbox.ratios[0]).toBe(2.66);
  });

  it('cloneParams copies every value deeply and nothing else', async () => {
    const { schema } = await fresh();
    const p = schema.defaultParams();
    p.chassis.massKg = 1234;
    p.engine.torqueCurve = [
      [1000, 100],
      [2000, 200],
    ];
    const q = schema.cloneParams(p);
    expect(q).toEqual(p);
    expect(q.engine.torqueCurve).not.toBe(p.engine.torqueCurve);
    expect(q.engine.torqueCurve[1]).not.toBe(p.engine.torqueCurve[1]);
    expect(q.gearbox.ratios).not.toBe(p.gearbox.ratios);
    p.engine.torqueCurve[1]![1] = 5;
    expect(q.engine.torqueCurve[1]).toEqual([2000, 200]);
    expect(q.chassis.massKg).toBe(1234);
    // A key outside the schema is not copied.
    (p.chassis as Record<string, unknown>).extra = 1;
    expect((schema.cloneParams(p).chassis as Record<string, unknown>).extra).toBeUndefined();
  });
});
