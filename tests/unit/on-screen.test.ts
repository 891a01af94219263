/**
 * OnScreen (src/telemetry/on-screen.ts) follows an IntersectionObserver's entries: elements
 * leave and come back, several in one callback (a scroll that brings three charts into sight
 * at once), and each one that comes back is on screen again.
 */
import { describe, expect, it } from 'vitest';
import { OnScreen } from '../../src/telemetry/on-screen';

type Entry = { target: Element; isIntersecting: boolean };

/** A window whose IntersectionObserver the test drives by hand. */
function fakeWindow() {
  let callback: ((entries: Entry[]) => void) | null = null;
  const watched: Element[] = [];
  class IO {
    constructor(cb: (entries: Entry[]) => void) {
      callback = cb;
    }
    observe(el: Element) {
      watched.push(el);
    }
    disconnect() {}
  }
  return {
    win: { IntersectionObserver: IO } as unknown as Window,
    deliver: (entries: Entry[]) => callback!(entries),
    watched,
  };
}

const el = (name: string) => ({ name }) as unknown as Element;

describe('OnScreen', () => {
  it('counts every element of one callback, and calls onShow once for those that came back', () => {
    const w = fakeWindow();
    let shows = 0;
    const on = new OnScreen(w.win, () => shows++);
    const [a, b, c, d] = [el('a'), el('b'), el('c'), el('d')];
    for (const x of [a, b, c, d]) on.watch(x);
    expect(w.watched).toEqual([a, b, c, d]);
    // First report: a is in sight, the rest below the fold.
    w.deliver([
      { target: a, isIntersecting: true },
      { target: b, isIntersecting: false },
      { target: c, isIntersecting: false },
      { target: d, isIntersecting: false },
    ]);
    expect([a, b, c, d].map((x) => on.has(x))).toEqual([true, false, false, false]);
    expect(shows).toBe(0);
    // A scroll: a leaves, b, c and d come into sight in one callback.
    w.deliver([
      { target: a, isIntersecting: false },
      { target: b, isIntersecting: true },
      { target: c, isIntersecting: true },
      { target: d, isIntersecting: true },
    ]);
    expect([a, b, c, d].map((x) => on.has(x))).toEqual([false, true, true, true]);
    expect(shows).toBe(1);
  });

  it('without an IntersectionObserver every element counts as on screen', () => {
    const on = new OnScreen(null, () => {});
    const a = el('a');
    on.watch(a);
    expect(on.has(a)).toBe(true);
  });
});
