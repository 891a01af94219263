/**
 * The "Laps" part of the Compare section (docs/page.md#laps-and-the-best-lap-ghost): the current
 * lap's time and the live delta to the ghost, the sector times of the current and the best
 * lap, the track map with its speed legend, the table of laps (the best highlighted, invalid
 * ones with the reason) and Export / Import / Clear of the best lap. It redraws on the lap
 * session's ticks (a few a second), never per frame.
 *
 * A file that is not a ghost is refused in a role="alert" line naming what was wrong, and
 * nothing changes.
 */
import { TrackMap, type MapCar, SPEED_COLOURS, SPEED_SCALE_MAX_MPS } from '../../render/track-map';
import { fitCanvas } from '../../render/canvas-fit';
import { ghostToJson, parseGhostJson } from '../../sim/ghost-file';
import type { LapRecord } from '../../sim/laps';
import type { PoseTrace } from '../../sim/pose-trace';
import { downloadText } from '../../telemetry/download';
import { GHOST_COLOUR, type LapSession } from './lap-session';
import './lap-panel.css';
import { OnScreen } from '../../telemetry/on-screen';
import { el, setText } from '../dom-el';

/** Colour of the driver's dot on the map. */
export const DRIVER_COLOUR = '#ffffff';
/** Largest width of the track map, CSS px (narrower when the panel is). */
export const MAP_WIDTH_PX = 260;

/** The mounted panel. */
export interface LapPanel {
  /** The <details> element. */
  readonly root: HTMLDetailsElement;
  /** The track map (add other cars with `map.addCars`). */
  readonly map: TrackMap;
  /** Redraws now (the session's ticks do it a few times a second). */
  refresh(): void;
  /** Removes the panel and its listeners. */
  dispose(): void;
}

/** A time for the tables: "36.512", "1:02.345" past a minute, "—" when there is none. */
export function formatLapS(s: number): string {
  if (!Number.isFinite(s)) return '—';
  if (s < 60) return s.toFixed(3);
  const m = Math.floor(s / 60);
  return `${m}:${(s - 60 * m).toFixed(3).padStart(6, '0')}`;
}

/** The live delta: "−0.42 s" (ahead), "+0.42 s" (behind), "—" when there is none. */
export function formatDeltaS(s: number): string {
  if (!Number.isFinite(s)) return '—';
  const r = Math.round(s * 100) / 100;
  if (r === 0) return '0.00 s';
  return `${r < 0 ? '−' : '+'}${Math.abs(r).toFixed(2)} s`;
}

/** Builds the panel into `host` (the page's `#compare` section). */
export function mountLapPanel(host: HTMLElement, session: LapSession): LapPanel {
  const doc = host.ownerDocument;
  const win = doc.defaultView!;
  const root = el(doc, 'details', { className: 'laps', open: true });
  root.style.setProperty('--laps-ghost', GHOST_COLOUR);
  root.style.setProperty('--laps-you', DRIVER_COLOUR);
  const summary = el(doc, 'summary', { textContent: 'Laps' });

  const now = el(doc, 'div', { className: 'laps-now' });
  const lapLabel = el(doc, 'span', { className: 'laps-label', textContent: 'Lap' });
  const lapTime = el(doc, 'output', { className: 'laps-time' });
  lapTime.setAttribute('aria-label', 'Current lap time');
  const deltaLabel = el(doc, 'span', { className: 'laps-label', textContent: 'Δ best' });
  const delta = el(doc, 'output', { className: 'laps-delta' });
  delta.setAttribute('aria-label', 'Delta to the best lap');
  now.append(lapLabel, lapTime, deltaLabel, delta);
  const state = el(doc, 'p', { className: 'laps-state' });

  const sectors = el(doc, 'table', { className: 'laps-sectors' });
  sectors.createCaption().textContent = 'Sector times, s';
  const sh = sectors.createTHead().insertRow();
  // The corner cell is a td: it heads nothing.
  sh.append(el(doc, 'td'));
  for (const h of ['S1', 'S2', 'S3']) sh.append(el(doc, 'th', { textContent: h, scope: 'col' }));
  const sb = sectors.createTBody();
  const sectorRow = (name: string): HTMLTableCellElement[] => {
    const r = sb.insertRow();
    r.append(el(doc, 'th', { textContent: name, scope: 'row' }));
    return [r.insertCell(), r.insertCell(), r.insertCell()];
  };
  const curCells = sectorRow('Current');
  const bestCells = sectorRow('Best');

  const mapBox = el(doc, 'figure', { className: 'laps-map' });
  const canvas = el(doc, 'canvas');
  // As wide as the panel allows up to MAP_WIDTH_PX, the circuit's aspect ratio.
  canvas.style.width = '100%';
  canvas.style.maxWidth = `${MAP_WIDTH_PX}px`;
  canvas.style.aspectRatio = `${MAP_WIDTH_PX} / ${TrackMap.heightFor(MAP_WIDTH_PX)}`;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute(
    'aria-label',
    'Track map: the circuit with every car as a dot and your path of this and the last lap coloured by speed',
  );
  const legend = el(doc, 'figcaption', { className: 'laps-legend' });
  const bar = el(doc, 'span', { className: 'laps-scale' });
  bar.style.background = `linear-gradient(to right, ${SPEED_COLOURS.join(', ')})`;
  const kmh = Math.round(SPEED_SCALE_MAX_MPS * 3.6);
  legend.append(
    el(doc, 'span', { textContent: 'Speed 0' }),
    bar,
    el(doc, 'span', { textContent: `${kmh} km/h` }),
    el(doc, 'span', { className: 'laps-dot laps-dot-you', textContent: 'you' }),
    el(doc, 'span', { className: 'laps-dot laps-dot-ghost', textContent: 'best lap' }),
  );
  mapBox.append(canvas, legend);

  const tableBox = el(doc, 'div', { className: 'laps-table-box' });
  const table = el(doc, 'table', { className: 'laps-table' });
  tableBox.append(table);
  table.createCaption().textContent = 'Laps (times in s)';
  const th = table.createTHead().insertRow();
  for (const h of ['Lap', 'Time', 'S1', 'S2', 'S3', 'Valid']) {
    th.append(el(doc, 'th', { textContent: h, scope: 'col' }));
  }
  const tbody = table.createTBody();
  const empty = el(doc, 'p', { className: 'laps-empty', textContent: 'No laps yet.' });

  const buttons = el(doc, 'div', { className: 'laps-buttons' });
  const exportBtn = el(doc, 'button', { type: 'button', textContent: 'Export best lap' });
  const importBtn = el(doc, 'button', { type: 'button', textContent: 'Import best lap' });
  const clearBtn = el(doc, 'button', { type: 'button', textContent: 'Clear best lap' });
  const file = el(doc, 'input', { type: 'file', accept: '.json,application/json', hidden: true });
  file.setAttribute('aria-label', 'Best lap file to import');
  buttons.append(exportBtn, importBtn, clearBtn, file);
  const ghostLine = el(doc, 'p', { className: 'laps-ghost' });
  ghostLine.setAttribute('role', 'status');
  const alert = el(doc, 'p', { className: 'laps-alert' });
  alert.setAttribute('role', 'alert');

  root.append(summary, now, state, sectors, mapBox, tableBox, empty, buttons, ghostLine, alert);
  host.append(root);

  // The paths to draw (reused: the map asks a few times a second).
  const paths: PoseTrace[] = [];
  const map = new TrackMap(canvas, () => {
    paths.length = 0;
    if (session.last.length > 0) paths.push(session.last);
    paths.push(session.current);
    return paths;
  });
  const car = session.driver;
  const you: readonly MapCar[] = [
    {
      get xM() {
        return car.xM;
      },
      get yM() {
        return car.yM;
      },
      colour: DRIVER_COLOUR,
    },
  ];
  const removeDriver = map.addCars(() => you);
  const ghost: readonly MapCar[] = [session.ghostCar];
  const none: readonly MapCar[] = [];
  const removeGhost = map.addCars(() => (session.ghostShown ? ghost : none));
  const stopFit = fitCanvas(win, canvas, map);

  let rowsShown = -1;
  let bestShown = -2;
  const renderRows = (): void => {
    const laps = session.timer.laps;
    const best = session.timer.bestIndex;
    if (laps.length === rowsShown && best === bestShown) return;
    rowsShown = laps.length;
    bestShown = best;
    tbody.replaceChildren();
    // Newest first.
    for (let i = laps.length - 1; i >= 0; i--) tbody.append(lapRow(laps[i]!, i === best));
    tableBox.hidden = laps.length === 0;
    empty.hidden = laps.length > 0;
  };
  const lapRow = (lap: LapRecord, best: boolean): HTMLTableRowElement => {
    const r = el(doc, 'tr');
    if (best) r.className = 'laps-best';
    if (!lap.valid) r.classList.add('laps-invalid');
    const num = el(doc, 'th', { textContent: best ? `${lap.number} ★` : String(lap.number) });
    num.scope = 'row';
    if (best) num.title = 'best lap';
    r.append(num);
    for (const v of [lap.timeS, ...lap.sectorsS]) r.insertCell().textContent = formatLapS(v);
    const valid = r.insertCell();
    valid.textContent = lap.valid ? 'yes' : 'invalid';
    if (!lap.valid) valid.title = lap.reason;
    return r;
  };

  // The live part (lap time, delta, sectors, map) is redrawn only while the panel is open and
  // on screen: it ticks several times a second, and each change costs the page a layout and
  // a paint. Opening it or scrolling to it draws it at once.
  const onScreen = new OnScreen(win, () => refresh());
  onScreen.watch(root);
  root.addEventListener('toggle', () => refresh());
  let disabledShown: boolean | null = null;
  const refresh = (): void => {
    renderRows();
    const g = session.ghost;
    setText(
      ghostLine,
      session.note !== ''
        ? session.note
        : g
          ? `Best lap to race: ${formatLapS(g.lapTimeS)} s on ${g.presetId}.`
          : 'No best lap yet: finish a valid lap, or import one.',
    );
    if (disabledShown !== (g === null)) {
      disabledShown = g === null;
      exportBtn.disabled = disabledShown;
      clearBtn.disabled = disabledShown;
    }
    if (!root.open || !onScreen.has(root)) return;
    const t = session.timer;
    const running = t.running;
    const lapS = session.currentLapS;
    setText(lapTime, running ? formatLapS(lapS) : '—');
    setText(lapLabel, running ? `Lap ${t.laps.length + 1}` : 'Lap');
    const d = session.deltaS;
    setText(delta, formatDeltaS(d));
    delta.classList.toggle('laps-ahead', d < 0);
    delta.classList.toggle('laps-behind', d > 0);
    setText(
      state,
      !running
        ? 'A lap starts when you cross the chequered start/finish line driving east (from the start position, it is just behind you).'
        : t.invalidReason !== ''
          ? `This lap will not count: ${t.invalidReason}.`
          : t.nextLine === 0
            ? 'Sector 1'
            : t.nextLine === 1
              ? 'Sector 2'
              : 'Sector 3',
    );
    state.classList.toggle('laps-warn', running && t.invalidReason !== '');
    // The current lap's finished sectors (green when faster than the best lap's, red when
    // slower), and the one in progress running (in italics).
    // The best lap: the ghost you race (the delta's reference), else this session's best.
    const best = session.ghost?.sectorsS ?? t.best?.sectorsS;
    const splits = t.splitsS;
    for (let k = 0; k < 3; k++) {
      const from = k === 0 ? 0 : splits[k - 1]!;
      const to = k < 2 ? splits[k]! : Number.NaN;
      const inProgress = running && k === t.nextLine;
      const v = !running ? Number.NaN : inProgress ? lapS - from : to - from;
      const ref = best?.[k] ?? Number.NaN;
      const cell = curCells[k]!;
      setText(cell, formatLapS(v));
      cell.classList.toggle('laps-running', inProgress);
      cell.classList.toggle('laps-faster', !inProgress && v < ref);
      cell.classList.toggle('laps-slower', !inProgress && v > ref);
    }
    for (let k = 0; k < 3; k++) setText(bestCells[k]!, formatLapS(best?.[k] ?? Number.NaN));
    map.draw();
  };

  exportBtn.addEventListener('click', () => {
    const g = session.ghost;
    if (!g) return;
    const name = `best-lap-${g.presetId}-${g.lapTimeS.toFixed(3)}s.json`;
    downloadText(doc, name, ghostToJson(g), 'application/json');
  });
  importBtn.addEventListener('click', () => file.click());
  file.addEventListener('change', () => {
    const f = file.files?.[0];
    file.value = '';
    if (!f) return;
    void f.text().then(
      (text) => {
        const r = parseGhostJson(text);
        if (r.error !== undefined) {
          alert.textContent = `${f.name} was not imported: ${r.error}.`;
          return;
        }
        alert.textContent = '';
        session.setGhost(r.ghost);
        refresh();
      },
      (e: unknown) => {
        alert.textContent = `${f.name} could not be read: ${e instanceof Error ? e.message : String(e)}.`;
      },
    );
  });
  clearBtn.addEventListener('click', () => {
    alert.textContent = '';
    session.setGhost(null);
    refresh();
  });

  const stopTicks = session.onTick(refresh);
  refresh();
  return {
    root,
    map,
    refresh,
    dispose() {
      stopTicks();
      onScreen.disconnect();
      stopFit();
      removeDriver();
      removeGhost();
      root.remove();
    },
  };
}
