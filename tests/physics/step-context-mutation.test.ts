/**
 * packages/car-physics-engine/src/physics/step-context.ts (issue 26, mutation testing; see
 * docs/tests.md#mutation-testing): a fresh working record is a step at rest that nothing has
 * written yet (the tests that drive one stage write only what that stage reads): no time but
 * the default 1 ms step, no controls and no gear request, the wheel straight (cos δ = 1,
 * sin δ = 0), the dynamic model with every option off, every number 0 but the neutral factors
 * (denominators 1, the blend's share 1, the clutch's trim 1 and slip sign +1), every per-wheel
 * array four zeros (the pairs' two, the relaxation's six), and no array shared between fields
 * or between two records.
 */
import { describe, expect, it } from 'vitest';
import { createStepContext } from '../../packages/car-physics-engine/src/physics/step-context';

const ONES = ['cosD', 'denomF', 'denomR', 'share'];
const TRUE = ['dynamic'];
const FALSE = [
  'blend',
  'mfTyre',
  'relax',
  'aids',
  'axleDiff',
  'centreDiff',
  'spinning',
  'centreHeld',
  'clutchOn',
];
const PAIRS = ['pairOn', 'pairDen'];

describe('createStepContext', () => {
  it('a record at rest: defaults, zeros and neutral factors', () => {
    const x = createStepContext() as unknown as Record<string, unknown>;
    expect(x.dt).toBe(0.001);
    expect(x.gearRequest).toBe(-1000);
    for (const k of ONES) expect(x[k], k).toBe(1);
    for (const k of TRUE) expect(x[k], k).toBe(true);
    for (const k of FALSE) expect(x[k], k).toBe(false);
    let arrays = 0;
    let numbers = 0;
    for (const [k, v] of Object.entries(x)) {
      if (v instanceof Float64Array) {
        arrays++;
        const n = k === 'latRelax' ? 6 : PAIRS.includes(k) ? 2 : 4;
        expect([...v], k).toEqual(new Array(n).fill(0));
      } else if (typeof v === 'number') {
        numbers++;
        if (k !== 'dt' && k !== 'gearRequest' && !ONES.includes(k)) expect(v, k).toBe(0);
      }
    }
    // Every per-wheel array of the record (state.ts and the stages name them).
    expect(arrays).toBe(36);
    expect(numbers).toBe(37);
    expect(x.latRelax).toBeInstanceOf(Float64Array);
  });

  it("the engine's evaluations and the clutch's hand-over are records of their own", () => {
    const x = createStepContext();
    expect(typeof x.engine).toBe('object');
    expect(x.engine).not.toBe(x.clutch.engine);
    const c = x.clutch as unknown as Record<string, unknown>;
    expect(c.trim).toBe(1);
    expect(c.sigma).toBe(1);
    for (const k of [
      'ratio',
      'engine0',
      'gearbox0',
      'torque0',
      'slope',
      'driveSum',
      'capMax',
      'engineOut',
    ])
      expect(c[k], k).toBe(0);
    expect(c.tried).toBe(false);
    expect(c.locked).toBe(false);
    expect([...x.clutch.spin0]).toEqual([0, 0, 0, 0]);
    expect(x.clutch.spin0).toBeInstanceOf(Float64Array);
  });

  it('no array is shared, within a record or between two', () => {
    const a = createStepContext() as unknown as Record<string, unknown>;
    const b = createStepContext() as unknown as Record<string, unknown>;
    const seen = new Set<unknown>();
    for (const [k, v] of Object.entries(a)) {
      if (!(v instanceof Float64Array)) continue;
      expect(seen.has(v), k).toBe(false);
      seen.add(v);
      expect(b[k], k).not.toBe(v);
    }
    expect(seen.has((a.clutch as { spin0: Float64Array }).spin0)).toBe(false);
    expect(a.clutch).not.toBe(b.clutch);
  });
});
