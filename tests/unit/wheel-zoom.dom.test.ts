// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { attachWheelZoom } from '../../src/input/wheel-zoom';

describe('attachWheelZoom (the wheel over the view zooms it)', () => {
  it('one notch down (100 px) zooms out by e^0.15, up zooms in, a line is 33 px; detach stops it', () => {
    const el = document.createElement('canvas');
    const factors: number[] = [];
    const detach = attachWheelZoom(el, { zoomBy: (f) => factors.push(f) });
    const down = new WheelEvent('wheel', { deltaY: 100, cancelable: true });
    el.dispatchEvent(down);
    expect(down.defaultPrevented).toBe(true); // the page does not scroll under the view
    el.dispatchEvent(new WheelEvent('wheel', { deltaY: -100 }));
    el.dispatchEvent(new WheelEvent('wheel', { deltaY: 3, deltaMode: 1 }));
    expect(factors).toHaveLength(3);
    expect(factors[0]).toBeCloseTo(Math.exp(-0.15), 12);
    expect(factors[1]).toBeCloseTo(Math.exp(0.15), 12);
    expect(factors[2]).toBeCloseTo(Math.exp(-99 * 0.0015), 12);
    detach();
    el.dispatchEvent(new WheelEvent('wheel', { deltaY: 100 }));
    expect(factors).toHaveLength(3);
  });
});
