/**
 * Terms from their sources: a parameter of the setup (by its key), a telemetry channel of the
 * step or of the step before (`@prev`), a number of the step's working record (`step.`), or a
 * constant of the model (`const.`).
 */
import { formula, term } from './formula';
import type { MomentContext } from './moment-context';
import type { InspectFormula, InspectTerm } from './types';

/** The value of parameter `key` ('chassis.massKg', 'gearbox.ratios[2]', 'engine.torqueCurve[3][1]'). */
export function paramValue(params: unknown, key: string): number {
  let v: unknown = params;
  for (const part of key.split('.')) {
    const m = /^([A-Za-z0-9_]+)((?:\[\d+\])*)$/.exec(part);
    if (!m) throw new Error(`parameter key ${key}: cannot read "${part}"`);
    v = (v as Record<string, unknown>)[m[1]!];
    for (const idx of m[2]!.matchAll(/\[(\d+)\]/g)) v = (v as unknown[])[Number(idx[1])];
  }
  if (typeof v === 'boolean') return v ? 1 : 0;
  if (typeof v !== 'number') throw new Error(`parameter key ${key} is not a number`);
  return v;
}

/** Term sources bound to one moment. */
export interface Terms {
  /** A parameter. */
  param(symbol: string, tex: string, key: string, unit: string, label: string): InspectTerm;
  /** A channel after the step (`loadFL`) or before it (`accelLong@prev`). */
  chan(symbol: string, tex: string, key: string, unit: string, label: string): InspectTerm;
  /** A number of the step without a channel (`step.<name>`). */
  step(
    symbol: string,
    tex: string,
    name: string,
    value: number,
    unit: string,
    label: string,
  ): InspectTerm;
  /** A constant of the model (`const.<name>`). */
  konst(
    symbol: string,
    tex: string,
    name: string,
    value: number,
    unit: string,
    label: string,
  ): InspectTerm;
  /** A formula's result used as a term of a later one (same symbol, key and value). */
  of(f: InspectFormula): InspectTerm;
  formula: typeof formula;
}

export function termsFor(m: MomentContext): Terms {
  return {
    param: (symbol, tex, key, unit, label) =>
      term(symbol, tex, key, paramValue(m.p, key), unit, label),
    chan: (symbol, tex, key, unit, label) => term(symbol, tex, key, m.channel(key), unit, label),
    step: (symbol, tex, name, value, unit, label) =>
      term(symbol, tex, `step.${name}`, value, unit, label),
    konst: (symbol, tex, name, value, unit, label) =>
      term(symbol, tex, `const.${name}`, value, unit, label),
    of: (f) => f.result,
    formula,
  };
}

/** `t` with another symbol (the same quantity under the name a later formula gives it). */
export function as(t: InspectTerm, symbol: string, tex: string): InspectTerm {
  return { ...t, symbol, tex };
}
