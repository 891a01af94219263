// @vitest-environment happy-dom
/**
 * The equation inspector's page side (src/ui/inspector/inspector/inspector.ts, inspector-panel.ts,
 * inspector-view.ts) on a recorded drive, with a session and charts that count their listeners:
 *  - closed, it costs the driving page nothing: the panel's module (KaTeX) is not loaded, and it
 *    has no frame listener and no cursor listener; only the loop's events and the actions;
 *  - X (the 'inspect' action) pauses the car and opens it; the moment is the car's last step, its
 *    numbers the car's; the charts' cursor moves it (computed in the next frame, once however
 *    many moves came in between); Esc closes it and every listener it took goes;
 *  - the view: stages under their chapters, a switched-off stage says so, every formula typeset,
 *    a number with a chart is a button that highlights its series; the next moment of the same
 *    shape keeps the DOM.
 */
import { describe, expect, it } from 'vitest';
import {
  CHANNELS,
  channelIndex,
  writeSample,
} from '../../packages/car-physics-engine/src/physics/channels';
import type { InputAction } from '../../src/input/bindings';
import type { InspectMoment } from '../../src/inspect/types';
import {
  type InspectorCharts,
  type InspectorSession,
  mountInspector,
} from '../../src/ui/inspector/inspector';
import { chapterHeading, plainNumber, withUnit } from '../../src/ui/inspector/inspector-view';
import { recordedDrive } from '../inspect/drive-fixture';

type Listener<T> = (e: T) => void;

/** A list of listeners with subscribe/unsubscribe, and a count of those subscribed now. */
function listeners<T>() {
  const list: Listener<T>[] = [];
  return {
    list,
    on(fn: Listener<T>) {
      list.push(fn);
      return () => {
        const i = list.indexOf(fn);
        if (i >= 0) list.splice(i, 1);
      };
    },
    emit(e: T) {
      for (const fn of list.slice()) fn(e);
    },
  };
}

function fixture() {
  const d = recordedDrive(2400);
  const frames = listeners<{ nowMs: number }>();
  const loops = listeners<'pause' | 'resume' | 'step'>();
  const recordings = listeners<void>();
  const actions = listeners<InputAction>();
  let paused = false;
  const session: InspectorSession = {
    get cfg() {
      return d.cfg;
    },
    state: d.state,
    recording: d.recording,
    replay: d.replay,
    get paused() {
      return paused;
    },
    pause() {
      if (paused) return;
      paused = true;
      loops.emit('pause');
    },
    onLoop: (fn) => loops.on(fn),
    onFrame: (fn) => frames.on(fn),
    onRecordingStart: (fn) => recordings.on(() => fn()),
    onInputAction: (fn) => actions.on(fn),
  };
  const cursor = listeners<number>();
  const highlighted: (string | null)[] = [];
  let cursorTimeS = Number.NaN;
  const charts: InspectorCharts = {
    onCursorTime: (fn) => cursor.on(fn),
    get cursorTimeS() {
      return cursorTimeS;
    },
    highlightChannel(ch) {
      highlighted.push(ch);
      return ch === null ? null : 'weight';
    },
    plotsChannel: (ch) => /^(load|slipRatio|forceLong)/.test(ch),
  };
  const view = document.createElement('section');
  document.body.append(view);
  const toolLive = document.createElement('div');
  const toolReplay = document.createElement('div');
  let loads = 0;
  const inspector = mountInspector({
    view,
    toolbar: {
      addTools(live, replay) {
        toolLive.append(live);
        toolReplay.append(replay);
      },
    },
    session,
    charts: () => charts,
    loadPanel: () => {
      loads++;
      return import('../../src/ui/inspector/inspector-panel');
    },
  });
  const moveCursor = (t: number) => {
    cursorTimeS = t;
    cursor.emit(t);
  };
  return {
    d,
    inspector,
    view,
    frames,
    loops,
    actions,
    cursor,
    highlighted,
    moveCursor,
    loads: () => loads,
    unpause() {
      paused = false;
      loops.emit('resume');
    },
  };
}

const resultOf = (m: InspectMoment, key: string): number => {
  for (const s of m.stages)
    for (const f of s.formulas) if (f.result.key === key) return f.result.value;
  throw new Error(`no result ${key}`);
};

describe('the equation inspector in the page', () => {
  it('closed: nothing loaded, no frame or cursor listener; the live button only while paused', async () => {
    const f = fixture();
    expect(f.loads()).toBe(0);
    expect(f.frames.list).toHaveLength(0);
    expect(f.cursor.list).toHaveLength(0);
    expect(f.loops.list).toHaveLength(1);
    expect(f.inspector.host.hidden).toBe(true);
    expect(f.inspector.inspect()).toBeNull();
    expect(f.inspector.liveButton.hidden).toBe(true);
    expect(f.inspector.replayButton.hidden).toBe(false);
    f.loops.emit('pause');
    // Not paused in the fixture's session yet: the button follows the session's state.
    expect(f.inspector.liveButton.hidden).toBe(true);

    // X opens it: the car pauses, the panel loads once.
    f.actions.emit('inspect');
    expect(f.inspector.isOpen).toBe(true);
    await f.inspector.open();
    expect(f.loads()).toBe(1);
    expect(f.inspector.liveButton.hidden).toBe(false);
    expect(f.inspector.liveButton.getAttribute('aria-expanded')).toBe('true');
    expect(f.frames.list).toHaveLength(1);
    expect(f.cursor.list).toHaveLength(1);
    expect(f.inspector.host.hidden).toBe(false);

    // Esc closes it, and every listener it took goes with it.
    f.actions.emit('closeHelp');
    expect(f.inspector.isOpen).toBe(false);
    expect(f.inspector.inspect()).toBeNull();
    expect(f.frames.list).toHaveLength(0);
    expect(f.cursor.list).toHaveLength(0);
    expect(f.inspector.host.hidden).toBe(true);
    f.actions.emit('inspect');
    await f.inspector.open();
    expect(f.loads()).toBe(1);
    f.inspector.dispose();
    expect(f.loops.list).toHaveLength(0);
    expect(f.actions.list).toHaveLength(0);
  });

  it('shows the car’s last step, follows the cursor once per frame, and says when the car runs', async () => {
    const f = fixture();
    await f.inspector.open();
    const m = f.inspector.inspect()!;
    const row = new Float64Array(CHANNELS.length);
    writeSample(f.d.state, row, 0);
    expect(m.timeS).toBe(f.d.state.timeS);
    expect(resultOf(m, 'loadFL')).toBe(row[channelIndex('loadFL')]);
    // A plain copy: changing it changes nothing shown.
    expect(f.inspector.inspect()).not.toBe(m);
    expect(f.inspector.inspect()).toEqual(m);
    const panel = f.inspector.panelOrNull!;
    expect(panel.probe.computed).toBe(1);

    // Three cursor moves before a frame: one moment, at the last.
    f.moveCursor(0.5);
    f.moveCursor(0.9);
    f.moveCursor(1.2);
    expect(f.inspector.inspect()!.timeS).toBe(m.timeS);
    f.frames.emit({ nowMs: 16 });
    expect(f.inspector.inspect()!.timeS).toBeCloseTo(1.2, 9);
    expect(panel.probe.computed).toBe(2);
    expect(panel.probe.step).toBe(1200);
    f.frames.emit({ nowMs: 32 });
    expect(panel.probe.computed).toBe(2);
    const when = f.view.querySelector('.insp-when')!.textContent!;
    expect(when).toContain('Step 1200');
    expect(when).toContain('cursor');
    // Off the charts: the car's step again.
    f.moveCursor(Number.NaN);
    f.frames.emit({ nowMs: 48 });
    expect(f.inspector.inspect()!.timeS).toBe(m.timeS);

    // Running: the moment stays, the panel says so.
    f.unpause();
    f.moveCursor(0.3);
    f.frames.emit({ nowMs: 64 });
    expect(f.inspector.inspect()!.timeS).toBe(m.timeS);
    expect(f.view.querySelector('.insp-when')!.textContent).toContain('running');
  });

  it('the view: chapters, a switched-off stage, typeset formulas, buttons that highlight', async () => {
    const f = fixture();
    await f.inspector.open();
    const m = f.inspector.inspect()!;
    const host = f.inspector.host;
    const stages = host.querySelectorAll('.insp-stage');
    expect(stages).toHaveLength(m.stages.length);
    const headings = Array.from(host.querySelectorAll('.insp-chapter h3')).map(
      (h) => h.textContent,
    );
    expect(headings[0]).toBe('2 · Weight transfer');
    // Consecutive stages of one chapter share its heading.
    expect(headings.length).toBeLessThan(m.stages.length);
    const off = m.stages.find((s) => !s.active)!;
    const offEl = host.querySelector(`.insp-stage[data-stage="${off.id}"]`)!;
    expect(offEl.querySelector('.insp-badge')!.textContent).toBe('switched off');
    expect(offEl.querySelector('.insp-stage-note')!.textContent).toBe(off.note);
    const formulas = m.stages.reduce((n, s) => n + s.formulas.length, 0);
    expect(host.querySelectorAll('.insp-tex')).toHaveLength(formulas);
    // Typeset by KaTeX (happy-dom has no layout: every box counts as in sight, or the first 8).
    expect(host.querySelectorAll('.insp-tex .katex').length).toBeGreaterThanOrEqual(8);
    expect(host.querySelectorAll('.katex-error')).toHaveLength(0);

    // loadFL has a chart: its buttons highlight it, a second press clears.
    const buttons = host.querySelectorAll<HTMLButtonElement>('button.insp-term[data-key="loadFL"]');
    expect(buttons.length).toBeGreaterThan(1);
    expect(buttons[0]!.textContent).toContain('load, FL');
    expect(buttons[0]!.textContent).toContain(withUnit(resultOf(m, 'loadFL'), 'N'));
    buttons[0]!.click();
    expect(f.highlighted).toEqual(['loadFL']);
    for (const b of buttons) expect(b.getAttribute('aria-pressed')).toBe('true');
    buttons[1]!.click();
    expect(f.highlighted).toEqual(['loadFL', null]);
    expect(buttons[0]!.getAttribute('aria-pressed')).toBe('false');
    // A parameter has no chart: plain text, its key in the title.
    const mass = host.querySelector<HTMLElement>('span.insp-term[title="chassis.massKg"]')!;
    expect(mass.textContent).toContain('1500 kg');

    // The next moment of the same shape keeps the DOM and changes the numbers.
    const first = host.querySelector('.insp-stage');
    f.moveCursor(2.39);
    f.frames.emit({ nowMs: 16 });
    expect(host.querySelector('.insp-stage')).toBe(first);
    const m2 = f.inspector.inspect()!;
    expect(buttons[0]!.textContent).toContain(withUnit(resultOf(m2, 'loadFL'), 'N'));
    // Closing clears the highlight it made.
    buttons[0]!.click();
    f.inspector.close();
    expect(f.highlighted.at(-1)).toBeNull();
  });

  it('numbers as the formulas write them, chapter headings', () => {
    expect(plainNumber(1478.91165)).toBe('1479');
    expect(plainNumber(0.29590943)).toBe('0.2959');
    expect(plainNumber(-0.0162)).toBe('−0.0162');
    expect(plainNumber(0)).toBe('0');
    expect(plainNumber(1.25e-5)).toBe('1.25×10⁻⁵');
    expect(plainNumber(2.5e7)).toBe('2.5×10⁷');
    expect(withUnit(9.81, 'm/s²')).toBe('9.81 m/s²');
    expect(withUnit(0.5, '')).toBe('0.5');
    expect(chapterHeading({ chapter: 'aids', chapterNumber: 9 })).toBe('9 · Driver’s aids');
    expect(chapterHeading({ chapter: 'basic', chapterNumber: 1 })).toBe(
      '1 · Basic linear dynamics',
    );
  });
});
