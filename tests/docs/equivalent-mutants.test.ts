/**
 * The lists of equivalent mutants beside the tests (issue 26) say what the source marks. A
 * mutant no input tells from the code is marked in the source with a `// Stryker disable`
 * comment that gives the reason; scripts/equivalent-mutants.mjs collects those into
 * tests/physics/equivalent-mutants.md and tests/sim-lab-equivalent-mutants.md. This test fails
 * when a list is stale (run the script) or a mark is malformed (an unknown mutator, `all`, no
 * reason, a block never restored), and checks that the script catches each of those.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain ES module of the repo's scripts, without types.
import * as em from '../../scripts/equivalent-mutants.mjs';

interface Mark {
  line: number;
  lines: number;
  code: string;
  mutators: string[];
  reason: string;
}
interface Marks {
  marks: Mark[];
  errors: string[];
}
interface List {
  file: string;
  folders: string[];
}

const marksIn = em.marksIn as (path: string, text: string) => Marks;
const section = em.section as (list: List) => { text: string; errors: string[]; count: number };
const LISTS = em.LISTS as List[];
const ROOT = join(import.meta.dirname, '../..');
const REASON = 'at equality both branches give the same number';

describe('the lists of equivalent mutants', () => {
  for (const list of LISTS) {
    it(`${list.file} holds every mark of ${list.folders.join(', ')}, each well formed`, () => {
      const { text, errors } = section(list);
      expect(errors).toEqual([]);
      expect(readFileSync(join(ROOT, list.file), 'utf8')).toContain(text);
    });
  }
});

describe('scripts/equivalent-mutants.mjs reads the marks', () => {
  it('a next-line mark, alone or ending a line of code, marks the next line', () => {
    const r = marksIn(
      'a.ts',
      [
        'const a = 1;',
        `// Stryker disable next-line EqualityOperator,ConditionalExpression: ${REASON}`,
        'if (x < 0) x = 0;',
        `const b = c // Stryker disable next-line ArithmeticOperator: ${REASON}`,
        '  + d;',
      ].join('\n'),
    );
    expect(r.errors).toEqual([]);
    expect(r.marks.map((m) => [m.line, m.lines, m.code, m.mutators.join('|')])).toEqual([
      [3, 1, 'if (x < 0) x = 0;', 'EqualityOperator|ConditionalExpression'],
      [5, 1, '+ d;', 'ArithmeticOperator'],
    ]);
    expect(r.marks[0]!.reason).toBe(REASON);
  });

  it('a block comment inside a line marks the code after it on that line', () => {
    const r = marksIn(
      'a.ts',
      [
        `else if (/* Stryker disable next-line ConditionalExpression: ${REASON} */ v ===`,
        '  undefined)',
      ].join('\n'),
    );
    expect(r.errors).toEqual([]);
    expect(r.marks.map((m) => [m.line, m.code])).toEqual([[1, 'v === undefined)']]);
  });

  it('a block runs from the line after its disable to its restore', () => {
    const r = marksIn(
      'a.ts',
      [
        `// Stryker disable EqualityOperator: ${REASON}`,
        'if (a < b) a = b;',
        `// Stryker disable next-line ArithmeticOperator: ${REASON}`,
        'c = a + b;',
        'd = c;',
        '// Stryker restore EqualityOperator',
      ].join('\n'),
    );
    expect(r.errors).toEqual([]);
    expect(r.marks.map((m) => [m.line, m.lines, m.mutators.join('|')])).toEqual([
      [2, 4, 'EqualityOperator'],
      [4, 1, 'ArithmeticOperator'],
    ]);
  });

  it('rejects all, an unknown mutator, a short or missing reason, and stray code', () => {
    const bad = (line: string, next = 'x = 1;'): string[] =>
      marksIn('b.ts', [line, next].join('\n')).errors;
    expect(bad(`// Stryker disable next-line all: ${REASON}`)).toEqual([
      'b.ts:1: unknown mutator "all" (name each one; no "all")',
    ]);
    expect(bad(`// Stryker disable next-line Equality: ${REASON}`)[0]).toContain('"Equality"');
    expect(bad('// Stryker disable next-line EqualityOperator: same')[0]).toContain(
      'under 20 characters',
    );
    expect(bad('// Stryker disable next-line EqualityOperator')[0]).toContain('the reason ""');
    expect(bad(`// Stryker disable next-line EqualityOperator: ${REASON}`, '// more')).toEqual([
      'b.ts:1: the line after the comment is not code',
    ]);
    expect(bad('// Stryker ignore this')[0]).toContain('not a "disable next-line"');
  });

  it('rejects a block never restored, and a restore of another set', () => {
    const open = marksIn(
      'c.ts',
      [`// Stryker disable EqualityOperator: ${REASON}`, 'x = 1;'].join('\n'),
    );
    expect(open.errors).toEqual(['c.ts:1: the disable of EqualityOperator is never restored']);
    const other = marksIn(
      'c.ts',
      [
        `// Stryker disable EqualityOperator: ${REASON}`,
        'x = 1;',
        '// Stryker restore ArithmeticOperator',
      ].join('\n'),
    );
    expect(other.errors).toContain('c.ts:3: restores ArithmeticOperator, which no disable opened');
  });
});
