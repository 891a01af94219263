/**
 * The panel's editor of a curve parameter (the torque curve): a chart with idle, redline and
 * the live engine rpm marked, and a table of points to edit, add and remove.
 */
import type GUI from 'lil-gui';
import type { CarParams } from 'car-physics-engine';
import type { CurveSpec, ParamGroup } from 'car-physics-engine/schema';
import { sameValue, valueAt } from '../../setup/param-values';
import { type PanelHost, type Row, errorElement } from './panel-format';
import { MAX_PIXEL_RATIO } from '../../render/canvas-fit';
import { OnScreen } from '../../telemetry/on-screen';
import { setText } from '../dom-el';
import { readNumberText } from '../../setup/setup-codec';

export function buildCurveEditor(
  host: PanelHost,
  parent: GUI,
  group: ParamGroup,
  key: string,
  spec: CurveSpec,
): void {
  const folder = parent.addFolder(`${spec.label} [${spec.xUnit} → ${spec.yUnit}]`);
  folder.domElement.classList.add('cp-curve');
  const name = `${group}.${key}`;
  const curve = (): [number, number][] => valueAt(host.params, group, key) as [number, number][];
  const presetCurve = (): [number, number][] =>
    valueAt(host.presetParams, group, key) as [number, number][];

  const box = host.doc.createElement('div');
  box.className = 'cp-curve-editor';
  const canvas = host.doc.createElement('canvas');
  canvas.className = 'cp-curve-chart';
  canvas.setAttribute('role', 'img');
  const readout = host.doc.createElement('p');
  readout.className = 'cp-curve-readout';
  const table = host.doc.createElement('table');
  table.className = 'cp-curve-table';
  // Plain elements rather than the table API (insertRow, rows), which happy-dom lacks.
  const thead = host.doc.createElement('thead');
  const head = host.doc.createElement('tr');
  for (const h of ['#', spec.xUnit, spec.yUnit, '']) {
    const th = host.doc.createElement('th');
    th.textContent = h;
    head.appendChild(th);
  }
  thead.appendChild(head);
  const body = host.doc.createElement('tbody');
  table.append(thead, body);
  const bodyRows = (): HTMLTableRowElement[] => Array.from(body.children) as HTMLTableRowElement[];
  const cell = (tr: HTMLTableRowElement): HTMLTableCellElement =>
    tr.appendChild(host.doc.createElement('td'));
  const tools = host.doc.createElement('div');
  tools.className = 'cp-curve-tools';
  const addButton = host.doc.createElement('button');
  addButton.type = 'button';
  addButton.className = 'cp-curve-add';
  addButton.textContent = '+ add a point';
  const resetButton = host.doc.createElement('button');
  resetButton.type = 'button';
  resetButton.className = 'cp-curve-reset';
  resetButton.textContent = `↺ reset ${spec.label} to the preset`;
  tools.append(addButton, resetButton);
  const error = errorElement(host.doc);
  box.append(canvas, readout, table, tools, error);
  folder.$children.appendChild(box);

  /** The table row the live rpm was last marked in (−2: to be marked again). */
  let liveRow = -2;
  const row: Row = {
    group,
    key,
    spec,
    name,
    element: folder.domElement,
    error,
    refresh: () => {
      const pts = curve();
      if (body.children.length !== pts.length) buildRows();
      const preset = presetCurve();
      pts.forEach(([x, y], i) => {
        const tr = bodyRows()[i]!;
        const [xi, yi] = tr.querySelectorAll('input');
        if (xi && host.doc.activeElement !== xi) xi.value = String(x);
        if (yi && host.doc.activeElement !== yi) yi.value = String(y);
        const p = preset[i];
        tr.classList.toggle('cp-changed', p === undefined || p[0] !== x || p[1] !== y);
      });
      const changed = !sameValue(pts, preset);
      folder.domElement.classList.toggle('cp-changed', changed);
      resetButton.disabled = !changed;
      folder.$title.title = host.tooltip(group, key, spec);
      canvas.setAttribute(
        'aria-label',
        `${spec.label}: ${pts.map(([x, y]) => `${x} ${spec.xUnit} ${y} ${spec.yUnit}`).join(', ')}`,
      );
      draw();
      liveRow = -2;
      live();
    },
  };

  const setPoint = (i: number, axis: 0 | 1, text: string): void => {
    const v = readNumberText(text.trim());
    const old = curve()[i];
    if (old === undefined || v === old[axis]) return;
    const next: unknown[][] = curve().map((p) => [...p]);
    next[i]![axis] = v;
    const what = axis === 0 ? spec.xUnit : spec.yUnit;
    host.commit(row, next, `${spec.label}: point ${i + 1} ${what} set to ${String(v)}`);
  };

  const buildRows = (): void => {
    body.replaceChildren();
    curve().forEach((_, i) => {
      const tr = body.appendChild(host.doc.createElement('tr'));
      tr.dataset.index = String(i);
      cell(tr).textContent = String(i + 1);
      for (const axis of [0, 1] as const) {
        const input = host.doc.createElement('input');
        input.type = 'text';
        input.inputMode = 'decimal';
        input.className = axis === 0 ? 'cp-curve-x' : 'cp-curve-y';
        input.setAttribute('aria-label', `point ${i + 1} ${axis === 0 ? spec.xUnit : spec.yUnit}`);
        input.addEventListener('change', () => setPoint(i, axis, input.value));
        input.addEventListener('keydown', (e) => {
          if (e.key === 'Enter') setPoint(i, axis, input.value);
        });
        cell(tr).appendChild(input);
      }
      const del = host.doc.createElement('button');
      del.type = 'button';
      del.className = 'cp-curve-remove';
      del.textContent = '✕';
      del.setAttribute('aria-label', `remove point ${i + 1}`);
      del.addEventListener('click', () => {
        const next = curve().filter((_, j) => j !== i);
        host.commit(row, next, `${spec.label}: point ${i + 1} removed`);
      });
      cell(tr).appendChild(del);
    });
  };

  addButton.addEventListener('click', () => {
    const pts = curve();
    const last = pts[pts.length - 1]!;
    const before = pts[pts.length - 2];
    const x = Math.min(spec.xMax, last[0] + 500);
    let next: [number, number][];
    if (x > last[0]) next = [...pts, [x, last[1]]];
    else {
      // The last point is at the end of the range: add one halfway to it instead.
      const a = before ?? [spec.xMin, last[1]];
      next = [...pts.slice(0, -1), [(a[0] + last[0]) / 2, (a[1] + last[1]) / 2], last];
    }
    host.commit(row, next, `${spec.label}: point added (${next.length} points)`);
  });
  resetButton.addEventListener('click', () => host.resetRow(row));

  // The chart and its live readout are drawn only while they can be seen (folders open and
  // the editor scrolled into sight); opening a folder or scrolling to it draws them.
  const onScreen = new OnScreen(host.doc.defaultView, () => {
    draw();
    live();
  });
  onScreen.watch(box);
  const shown = (): boolean =>
    !folder._closed && !parent._closed && !host.gui._closed && onScreen.has(box);
  const draw = (): void => {
    if (shown()) drawCurve(canvas, curve(), host.params, host.liveRpm, (r) => host.torqueAt(r));
  };
  host.gui.onOpenClose(() => {
    draw();
    live();
  });
  const live = (): void => {
    // A closed folder's readout costs no layout; one scrolled out of sight would.
    if (!onScreen.has(box)) return;
    const rpm = host.liveRpm;
    const pts = curve();
    let lo = -1;
    if (rpm === null) setText(readout, 'Drive to see the engine rpm on the curve.');
    else {
      const nm = host.torqueAt(rpm);
      setText(
        readout,
        `Now: ${Math.round(rpm)} ${spec.xUnit}, full-throttle torque ${nm.toFixed(0)} ${spec.yUnit}.`,
      );
      lo = pts.findIndex(
        (p, i) => rpm >= p[0] && (pts[i + 1] === undefined || rpm < pts[i + 1]![0]),
      );
      if (lo < 0 && pts[0] !== undefined && rpm < pts[0][0]) lo = 0;
    }
    if (lo === liveRow) return;
    liveRow = lo;
    for (const [i, tr] of bodyRows().entries()) {
      tr.classList.toggle('cp-live', lo >= 0 && (i === lo || i === lo + 1));
    }
  };
  host.setCurveLive(() => {
    draw();
    live();
  });
  host.addRow(row);
}

/** Chart size, CSS px. */
const CHART_W_PX = 300;
const CHART_H_PX = 130;

/**
 * Draws the torque curve with idle and redline marked, and the live rpm as a vertical line
 * with a dot on the curve. Does nothing where canvas is unavailable.
 */
function drawCurve(
  canvas: HTMLCanvasElement,
  pts: readonly (readonly [number, number])[],
  params: Readonly<CarParams>,
  liveRpm: number | null,
  torqueAt: (rpm: number) => number,
): void {
  const ctx = typeof canvas.getContext === 'function' ? canvas.getContext('2d') : null;
  if (!ctx || pts.length === 0) return;
  const dpr = Math.min(MAX_PIXEL_RATIO, globalThis.devicePixelRatio || 1);
  if (canvas.width !== Math.round(CHART_W_PX * dpr)) {
    canvas.width = Math.round(CHART_W_PX * dpr);
    canvas.height = Math.round(CHART_H_PX * dpr);
    canvas.style.width = `${CHART_W_PX}px`;
    canvas.style.height = `${CHART_H_PX}px`;
  }
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, CHART_W_PX, CHART_H_PX);
  const left = 34;
  const right = 8;
  const top = 8;
  const bottom = 18;
  const xMax = Math.max(params.engine.redlineRpm, pts[pts.length - 1]![0]) * 1.05;
  const yMax = Math.max(1, ...pts.map((p) => p[1])) * 1.15;
  const px = (rpm: number): number => left + (rpm / xMax) * (CHART_W_PX - left - right);
  const py = (nm: number): number =>
    CHART_H_PX - bottom - (nm / yMax) * (CHART_H_PX - top - bottom);

  ctx.font = '10px sans-serif';
  ctx.fillStyle = '#999';
  ctx.strokeStyle = '#444';
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(left, top);
  ctx.lineTo(left, CHART_H_PX - bottom);
  ctx.lineTo(CHART_W_PX - right, CHART_H_PX - bottom);
  ctx.stroke();
  ctx.fillText(`${Math.round(yMax / 1.15)} N·m`, 2, py(yMax / 1.15) + 3);
  ctx.fillText('0', left - 10, CHART_H_PX - bottom + 3);
  ctx.fillText(`${Math.round(xMax / 1.05)} rpm`, px(xMax / 1.05) - 40, CHART_H_PX - 4);

  const vline = (rpm: number, color: string): void => {
    ctx.strokeStyle = color;
    ctx.setLineDash([3, 3]);
    ctx.beginPath();
    ctx.moveTo(px(rpm), top);
    ctx.lineTo(px(rpm), CHART_H_PX - bottom);
    ctx.stroke();
    ctx.setLineDash([]);
  };
  vline(params.engine.idleRpm, '#777');
  vline(params.engine.redlineRpm, '#d33');

  ctx.strokeStyle = '#2cc3ff';
  ctx.lineWidth = 2;
  ctx.beginPath();
  pts.forEach(([x, y], i) => (i === 0 ? ctx.moveTo(px(x), py(y)) : ctx.lineTo(px(x), py(y))));
  ctx.stroke();
  ctx.fillStyle = '#2cc3ff';
  for (const [x, y] of pts) ctx.fillRect(px(x) - 2, py(y) - 2, 4, 4);

  if (liveRpm !== null) {
    const clamped = Math.min(Math.max(liveRpm, 0), xMax);
    const nm = torqueAt(clamped);
    ctx.strokeStyle = '#ffb000';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(px(clamped), top);
    ctx.lineTo(px(clamped), CHART_H_PX - bottom);
    ctx.stroke();
    ctx.fillStyle = '#ffb000';
    ctx.beginPath();
    ctx.arc(px(clamped), py(nm), 4, 0, 2 * Math.PI);
    ctx.fill();
  }
}
