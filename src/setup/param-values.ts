/**
 * Small helpers over parameter values shared by the setup codec, the store and the panel:
 * a value is a number, boolean or string, a list of numbers, or a curve of [x, y] points.
 */
import type { CarParams } from 'car-physics-engine';

/** A deep copy of a parameter value (arrays copied, scalars as they are). */
export function cloneValue<T>(v: T): T {
  return (Array.isArray(v) ? v.map((x: unknown) => cloneValue(x)) : v) as T;
}

/** Whether two parameter values are equal (arrays element by element). */
export function sameValue(a: unknown, b: unknown): boolean {
  if (Array.isArray(a) && Array.isArray(b)) {
    return a.length === b.length && a.every((x: unknown, i) => sameValue(x, b[i]));
  }
  return a === b;
}

/** The value of `group.key` in a parameter set (undefined for an unknown name). */
export const valueAt = (p: Readonly<CarParams>, group: string, key: string): unknown =>
  (p[group as keyof CarParams] as Record<string, unknown> | undefined)?.[key];
