/**
 * Building the inspector's formulas: a term (a symbol with its number), and a formula from its
 * result, its `expr` and its terms, typeset twice (with the symbols, then with the numbers).
 */
import { evalExpr, parseExpr, symbolsOf, texNumber, toTex } from './expr';
import type { InspectFormula, InspectTerm } from './types';

/** A term: `symbol` as `expr` writes it, `tex` as it is typeset. */
export function term(
  symbol: string,
  tex: string,
  key: string,
  value: number,
  unit: string,
  label: string,
): InspectTerm {
  return { symbol, tex, key, value, unit, label };
}

/** A unit typeset upright ('m/s²' → \mathrm{m/s^{2}}). */
export function unitTex(unit: string): string {
  if (unit === '') return '';
  const u = unit
    .replace(/²/g, '^{2}')
    .replace(/³/g, '^{3}')
    .replace(/·/g, '\\cdot ')
    .replace(/%/g, '\\%');
  return `\\,\\mathrm{${u}}`;
}

/**
 * A formula `result = expr`. Every symbol of `expr` must have a term (a programming error
 * otherwise, thrown at once); terms it does not use are left out.
 */
export function formula(
  result: InspectTerm,
  expr: string,
  terms: readonly InspectTerm[],
  note?: string,
): InspectFormula {
  const tree = parseExpr(expr);
  const used = symbolsOf(tree);
  const bySymbol = new Map(terms.map((t) => [t.symbol, t]));
  for (const s of used) {
    if (!bySymbol.has(s))
      throw new Error(`inspector formula ${result.symbol} = ${expr}: no term "${s}"`);
  }
  const symbolic = toTex(tree, (s) => bySymbol.get(s)!.tex);
  const numeric = toTex(tree, (s) => {
    const v = bySymbol.get(s)!.value;
    const n = texNumber(v);
    return v < 0 ? `\\left(${n}\\right)` : n;
  });
  const value = `${texNumber(result.value)}${unitTex(result.unit)}`;
  const lines = [result.tex, symbolic];
  if (numeric !== symbolic) lines.push(numeric);
  lines.push(value);
  return {
    tex: lines.join(' = '),
    expr,
    result,
    terms: used.map((s) => bySymbol.get(s)!),
    ...(note !== undefined ? { note } : {}),
  };
}

/**
 * A formula whose result the step does not keep (a sum of forces): its value is the formula's
 * own, from its terms; a later formula joins it to a number the step has (a = ΣF/m).
 */
export function derived(
  result: InspectTerm,
  expr: string,
  terms: readonly InspectTerm[],
  note?: string,
): InspectFormula {
  const values = new Map(terms.map((t) => [t.symbol, t.value]));
  const value = evalExpr(parseExpr(expr), (s) => values.get(s) ?? Number.NaN);
  return formula({ ...result, value }, expr, terms, note);
}
