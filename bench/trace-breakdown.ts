/**
 * Where the page's main thread spends its time, from a Chromium trace (CDP `Tracing`): the
 * renderer main thread's trace events over a window, each event's self time (its duration
 * less its children's), summed by name, per second of the window. Used by
 * `npm run bench:browser -- --trace`. The names are Chromium's: e.g.
 * `CanvasRenderingContext2D::FinalizeFrame` is the view's software raster, `FunctionCall` the
 * page's script, `LocalFrameView::performLayout` layout, `Paint` painting the DOM.
 */
import type { CDPSession } from 'playwright-core';

/** One row of the breakdown. */
export interface BreakdownRow {
  /** The trace event's name. */
  name: string;
  /** Self time per second of the window, ms. */
  msPerS: number;
}

interface TraceEvent {
  name: string;
  ph: string;
  pid: number;
  tid: number;
  ts: number;
  dur?: number;
  args?: { name?: string };
}

const CATEGORIES = [
  'toplevel',
  'devtools.timeline',
  'disabled-by-default-devtools.timeline',
  'blink',
  'cc',
  'v8',
];

/**
 * Traces the page for `ms` milliseconds and returns the main thread's busiest `top` event
 * names by self time, plus a row 'total' (its top-level tasks).
 */
export async function mainThreadBreakdown(
  cdp: CDPSession,
  ms: number,
  top = 12,
): Promise<BreakdownRow[]> {
  const events: TraceEvent[] = [];
  const onData = (e: { value: object[] }): void => {
    for (const v of e.value) events.push(v as TraceEvent);
  };
  cdp.on('Tracing.dataCollected', onData);
  const done = new Promise<void>((resolve) => cdp.once('Tracing.tracingComplete', () => resolve()));
  await cdp.send('Tracing.start', {
    traceConfig: { includedCategories: CATEGORIES },
    transferMode: 'ReportEvents',
  });
  await new Promise((r) => setTimeout(r, ms));
  await cdp.send('Tracing.end');
  await done;
  cdp.off('Tracing.dataCollected', onData);

  const main = events.find((e) => e.ph === 'M' && e.args?.name === 'CrRendererMain');
  if (!main) return [];
  const list = events
    .filter((e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X' && e.dur !== undefined)
    .sort((a, b) => a.ts - b.ts || b.dur! - a.dur!);
  const self = new Map<string, number>();
  const stack: TraceEvent[] = [];
  let topLevel = 0;
  for (const e of list) {
    while (stack.length > 0 && stack[stack.length - 1]!.ts + stack[stack.length - 1]!.dur! <= e.ts)
      stack.pop();
    const parent = stack[stack.length - 1];
    if (parent) self.set(parent.name, (self.get(parent.name) ?? 0) - e.dur!);
    else topLevel += e.dur!;
    self.set(e.name, (self.get(e.name) ?? 0) + e.dur!);
    stack.push(e);
  }
  // Trace times are µs; per second of the window in ms: µs / (ms window) .
  const perS = (us: number): number => us / ms;
  const rows = [...self]
    .sort((a, b) => b[1] - a[1])
    .slice(0, top)
    .map(([name, us]) => ({ name, msPerS: perS(us) }));
  return [{ name: 'total', msPerS: perS(topLevel) }, ...rows];
}
