/**
 * atan2's table of special values (C99 Annex F.9.1.4, as fdlibm and every engine's Math.atan2
 * give them): signed zeros, infinities and the axes, with exact results. Shared by
 * det-math.test.ts and det-math-mutation.test.ts.
 */
const P = Math.PI;

/** [y, x, atan2(y, x)], each to be matched with Object.is (the zeros' signs count). */
export const ATAN2_SPECIAL: readonly (readonly [number, number, number])[] = [
  [0, 0, 0],
  [-0, 0, -0],
  [0, -0, P],
  [-0, -0, -P],
  [0, 1, 0],
  [-0, 1, -0],
  [0, -1, P],
  [-0, -1, -P],
  [0, Infinity, 0],
  [-0, -Infinity, -P],
  [1, 0, P / 2],
  [1, -0, P / 2],
  [-1, 0, -P / 2],
  [-1, -0, -P / 2],
  [Infinity, Infinity, P / 4],
  [-Infinity, Infinity, -P / 4],
  [Infinity, -Infinity, (3 * P) / 4],
  [-Infinity, -Infinity, (-3 * P) / 4],
  [1, Infinity, 0],
  [-1, Infinity, -0],
  [1, -Infinity, P],
  [-1, -Infinity, -P],
  [Infinity, 1, P / 2],
  [-Infinity, -1, -P / 2],
  [Infinity, -1, P / 2],
  [Infinity, 0, P / 2],
  [-Infinity, -0, -P / 2],
  [1, 1, P / 4],
];
