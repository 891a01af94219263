import { describe, expect, it } from 'vitest';
import { FrameBusyProbe } from '../../src/render/frame-busy';

/** Resolves after the tasks queued so far (a timer's task runs after a posted message's). */
const nextTasks = (): Promise<void> => new Promise((r) => setTimeout(r, 5));

describe('FrameBusyProbe (the main thread busy with a frame, up to the next task)', () => {
  it('measures from the frame start to the task after it, on the clock given', async () => {
    let clock = 1000;
    const probe = new FrameBusyProbe(() => clock, globalThis.MessageChannel, 2);
    try {
      expect(probe.take()).toBeNaN();
      probe.mark(1000);
      clock = 1012.5; // what the browser's rendering took after the callback returned
      expect(probe.take()).toBeNaN(); // not before the next task
      await nextTasks();
      expect(probe.take()).toBe(12.5);
      // Each reading is taken once; the ring keeps them.
      expect(probe.take()).toBeNaN();
      probe.mark(1020);
      clock = 1024;
      await nextTasks();
      expect(probe.count).toBe(2);
      expect([probe.ago(0), probe.ago(1), probe.ago(2)]).toEqual([4, 12.5, Number.NaN]);
    } finally {
      probe.dispose();
    }
  });

  it('reads NaN without MessageChannel, and nothing after dispose', async () => {
    const none = new FrameBusyProbe(() => 0, null);
    none.mark(0);
    await nextTasks();
    expect(none.take()).toBeNaN();
    none.dispose();
    let clock = 0;
    const probe = new FrameBusyProbe(() => clock);
    probe.dispose();
    probe.mark(0);
    clock = 5;
    await nextTasks();
    expect(probe.take()).toBeNaN();
  });
});
