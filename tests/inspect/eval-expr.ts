/**
 * The tests' own evaluator of the inspector's formula language (src/inspect/expr.ts describes
 * it), written apart from the inspector's so that a mistake in one is not repeated in the other:
 * the formula is checked for its tokens and turned into a JavaScript expression over Math.
 */
const FUNCS: Record<string, string> = {
  sqrt: 'Math.sqrt',
  abs: 'Math.abs',
  min: 'Math.min',
  max: 'Math.max',
  sign: 'Math.sign',
  atan: 'Math.atan',
  atan2: 'Math.atan2',
  sin: 'Math.sin',
  cos: 'Math.cos',
};

export function evaluate(expr: string, values: Record<string, number>): number {
  const out = expr
    .replace(/\s+/g, ' ')
    .replace(/[A-Za-z_][A-Za-z0-9_]*|\d+(?:\.\d*)?(?:e[+-]?\d+)?|[^\s]/g, (tok) => {
      if (/^[A-Za-z_]/.test(tok)) {
        if (FUNCS[tok]) return FUNCS[tok]!;
        if (!(tok in values)) throw new Error(`formula ${expr}: symbol ${tok} has no term`);
        return `(${values[tok]!})`;
      }
      if (/^\d/.test(tok)) return tok;
      if ('+-*/(),'.includes(tok)) return tok;
      throw new Error(`formula ${expr}: token "${tok}" is not in the language`);
    });
  return Function(`"use strict"; return (${out});`)() as number;
}
