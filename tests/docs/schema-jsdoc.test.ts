/**
 * The schema's API comments say what the schema says. Every parameter is described twice: in
 * words for the panel and the CLI (schema-text.ts, PARAM_DESCRIPTIONS, the one the sandbox
 * shows), and in the JSDoc above its entry in schema-body.ts, schema-powertrain.ts and
 * schema-control.ts (what TypeDoc puts in the API reference, with its range and default). This
 * test reads those comments with the TypeScript parser and checks them against the schema's
 * numbers and the descriptions, so that neither copy can drift from the other.
 */
import { describe, expect, it } from 'vitest';
import { PARAM_DESCRIPTIONS, SCHEMA } from 'car-physics-engine/schema';
import { documentedEntries, squash } from './schema-docs';

const entries = documentedEntries();
const specs = SCHEMA as unknown as Record<string, Record<string, Record<string, unknown>>>;
const texts = PARAM_DESCRIPTIONS as unknown as Record<string, Record<string, string>>;

/** A number as the comments write it: 10000, 0.0001, 1e-9, with a minus sign or an en dash. */
const NUM = String.raw`[−-]?\d[\d.]*(?:e[−-]?\d+)?`;
const toNumber = (s: string): number => Number(s.replace('−', '-'));

describe('the schema files’ JSDoc', () => {
  it('covers every parameter of the schema, once', () => {
    const found = entries.map((e) => `${e.group}.${e.key}`).sort();
    const expected = Object.entries(specs)
      .flatMap(([g, keys]) => Object.keys(keys).map((k) => `${g}.${k}`))
      .sort();
    expect(found).toEqual(expected);
  });

  it.each(entries)('$group $key ($file): starts with its description', ({ group, key, doc }) => {
    expect(doc).not.toBe('');
    expect(doc.startsWith(squash(texts[group]![key]!))).toBe(true);
  });

  it.each(entries)('$group $key ($file): gives its range and default', ({ group, key, doc }) => {
    const spec = specs[group]![key]!;
    const after = doc.slice(squash(texts[group]![key]!).length);
    if (spec.kind === 'number') {
      const range = new RegExp(String.raw`[Rr]ange (${NUM})…(${NUM})`).exec(after);
      const dflt = new RegExp(String.raw`default (${NUM})`).exec(after);
      const step = new RegExp(String.raw`UI step (${NUM})`).exec(after);
      expect(range, `${group}.${key}: no "range a…b" in "${after}"`).not.toBeNull();
      expect(dflt, `${group}.${key}: no "default x" in "${after}"`).not.toBeNull();
      expect(step, `${group}.${key}: no "UI step x" in "${after}"`).not.toBeNull();
      expect([toNumber(range![1]!), toNumber(range![2]!)]).toEqual([spec.min, spec.max]);
      expect(toNumber(dflt![1]!)).toBe(spec.default);
      expect(toNumber(step![1]!)).toBe(spec.step);
    } else if (spec.kind === 'boolean') {
      expect(after).toContain(`On/off (default ${spec.default ? 'on' : 'off'})`);
    } else if (spec.kind === 'choice') {
      const options = (spec.options as string[]).map((o) => `"${o}"`).join(', ');
      expect(after).toContain(`One of ${options} (default "${String(spec.default)}")`);
    } else {
      // A list or a curve: its comment says how many entries it may have.
      expect(after.length).toBeGreaterThan(0);
    }
  });
});
