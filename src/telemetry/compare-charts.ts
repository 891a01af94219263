/**
 * The comparison charts of the shadow cars (docs/page.md#recording-a-drive), in uPlot like the rest
 * of the telemetry: one chosen channel of the driver's car and of every shadow over the last
 * seconds (a `<select aria-label="Compare channel">` over CHANNELS), a delta chart of how far
 * ahead (+) or behind (−) each shadow is along the driver's path, m (solid), and in time, s
 * (dashed, right axis), and a line per shadow ("hatchback: −3.2 m, −0.41 s at 6.0 s").
 *
 * The samples are the compare recorder's (./compare-recorder, taken on the physics step); the
 * charts and the lines are redrawn a few times a second from the frame loop (`frame`), and
 * only when a sample came in, the delta chart in the frame after the channel chart (so that
 * no frame draws both). A redraw copies the window into preallocated columns; their
 * views are made again only when the window's length changes (its first seconds).
 */
import uPlot from './uplot';
import 'uplot/dist/uPlot.min.css';
import { channelIndex, CHANNELS } from 'car-physics-engine';
import { fmt, hairlineCss } from './chart-options';
import { type CompareRecorder, DELTA_M_COLUMN, DELTA_S_COLUMN } from './compare-recorder';
import { OnScreen } from './on-screen';
import { DEG_PER_RAD } from './reference';
import { KMH_PER_MPS } from './chart-series';

/** What the charts read: the samples, and the shadows' names and colours. */
export interface CompareSource {
  readonly compare: CompareRecorder;
  readonly shadows: readonly { readonly label: string }[];
  colour(index: number): string;
  /** Subscribes to additions and removals; returns the unsubscribe function. */
  onChange(fn: () => void): () => void;
}

/** Options of the comparison charts. */
export interface CompareChartsOptions {
  /** Channel shown first (a CHANNELS name). Default 'speed'. */
  channel?: string;
  /** Most redraws per second, Hz. Default 4. Range [1, 30]. */
  redrawHz?: number;
  /** Plot height of each chart, CSS px. Default 140. */
  heightPx?: number;
  /** Width when the container has no layout width (a test DOM), CSS px. Default 300. */
  fallbackWidthPx?: number;
  /** Clock, ms. Default performance.now. */
  now?: () => number;
}

/** The driver's line in the channel chart. */
const DRIVER_COLOUR = '#e8ecf2';

/** A channel's display unit and factor (m/s → km/h, rad → °, rad/s → °/s). */
function display(name: string): { unit: string; factor: number } {
  const unit = CHANNELS[channelIndex(name)]?.unit ?? '';
  if (unit === 'm/s') return { unit: 'km/h', factor: KMH_PER_MPS };
  if (unit === 'rad') return { unit: '°', factor: DEG_PER_RAD };
  if (unit === 'rad/s') return { unit: '°/s', factor: DEG_PER_RAD };
  return { unit, factor: 1 };
}

/** The mounted charts. */
export interface CompareCharts {
  /** Called every frame; redraws at most `redrawHz` times a second when there is news. */
  frame(nowMs: number): void;
  /** Redraws now. */
  redraw(): void;
  /** The channel shown (a CHANNELS name). */
  readonly channel: string;
  /** Redraws so far. */
  readonly redrawCount: number;
  /** The lines under the charts, one per shadow. */
  lines(): string[];
  destroy(): void;
}

/** Builds the comparison charts into `host`. */
export function mountCompareCharts(
  host: HTMLElement,
  source: CompareSource,
  options: CompareChartsOptions = {},
): CompareCharts {
  const doc = host.ownerDocument;
  const now = options.now ?? (() => performance.now());
  const intervalMs = 1000 / Math.min(30, Math.max(1, options.redrawHz ?? 4));
  const heightPx = options.heightPx ?? 140;
  const fallbackW = options.fallbackWidthPx ?? 300;
  const rec = source.compare;
  const cap = rec.capacity;

  const head = doc.createElement('div');
  head.className = 'compare-head';
  const select = doc.createElement('select');
  select.setAttribute('aria-label', 'Compare channel');
  for (const c of CHANNELS) {
    if (c.name === 't') continue;
    select.append(option(doc, `${c.name}${c.unit ? ` (${display(c.name).unit})` : ''}`, c.name));
  }
  select.value = channelIndex(options.channel ?? '') > 0 ? options.channel! : 'speed';
  head.append(select);
  const channelHost = doc.createElement('div');
  channelHost.className = 'compare-channel';
  const deltaHost = doc.createElement('div');
  deltaHost.className = 'compare-delta';
  const linesEl = doc.createElement('div');
  linesEl.className = 'compare-lines';
  host.append(head, channelHost, deltaHost, linesEl);

  // Columns: time, the driver's and 3 shadows' channel, 3 × (delta m, delta s).
  const time = new Float64Array(cap);
  const chan = [0, 1, 2, 3].map(() => new Float64Array(cap));
  const dm = [0, 1, 2].map(() => new Float64Array(cap));
  const ds = [0, 1, 2].map(() => new Float64Array(cap));
  let viewLen = -1;
  let viewCars = -1;
  let chanData: uPlot.AlignedData = [new Float64Array(0)];
  let deltaData: uPlot.AlignedData = [new Float64Array(0)];
  let chanPlot: uPlot | null = null;
  let deltaPlot: uPlot | null = null;
  let lastVersion = -1;
  let lastDraw = -Infinity;
  let redraws = 0;
  const lineEls: HTMLParagraphElement[] = [];
  const texts: string[] = [];

  const widthOf = (): number => {
    const w = host.clientWidth;
    return w > 0 ? Math.floor(w) : fallbackW;
  };
  const axis = (scale: string, label: string, side = 3): uPlot.Axis => ({
    scale,
    side,
    label,
    stroke: '#c9d1dc',
    grid: { show: side === 3, stroke: 'rgba(128,128,128,0.22)', width: 1 },
    ticks: { stroke: 'rgba(128,128,128,0.4)', width: 1, size: 4 },
    font: '11px system-ui, sans-serif',
    labelFont: '11px system-ui, sans-serif',
    labelSize: 14,
    size: 44,
  });
  const xAxis = (): uPlot.Axis => ({
    ...axis('x', '', 2),
    grid: { show: true, stroke: 'rgba(128,128,128,0.22)', width: 1 },
    labelSize: 0,
    size: 26,
    values: (_u, splits) => splits.map((v) => `${+v.toFixed(1)} s`),
  });

  const build = (): void => {
    chanPlot?.destroy();
    deltaPlot?.destroy();
    chanPlot = deltaPlot = null;
    viewLen = -1;
    const n = Math.min(source.shadows.length, 3);
    viewCars = n;
    const name = select.value;
    const d = display(name);
    const width = widthOf();
    const chanSeries: uPlot.Series[] = [
      { label: 't', value: (_u, v) => fmt(v, 2, ' s') },
      {
        label: 'you',
        stroke: DRIVER_COLOUR,
        width: 1.5,
        points: { show: false },
        value: (_u, v) => fmt(v, 2, ` ${d.unit}`),
      },
    ];
    for (let k = 0; k < n; k++) {
      chanSeries.push({
        label: source.shadows[k]!.label,
        stroke: source.colour(k),
        width: hairlineCss(),
        points: { show: false },
        value: (_u, v) => fmt(v, 2, ` ${d.unit}`),
      });
    }
    chanPlot = new uPlot(
      {
        width,
        height: heightPx,
        series: chanSeries,
        scales: { x: { time: false } },
        axes: [xAxis(), axis('y', `${name}${d.unit ? ` (${d.unit})` : ''}`)],
        legend: { show: true, live: false },
        cursor: { drag: { x: false, y: false, setScale: false }, points: { size: 4 } },
      },
      [new Float64Array(0), ...chanSeries.slice(1).map(() => new Float64Array(0))],
      channelHost,
    );
    if (n > 0) {
      const deltaSeries: uPlot.Series[] = [{ label: 't', value: (_u, v) => fmt(v, 2, ' s') }];
      for (let k = 0; k < n; k++) {
        const label = source.shadows[k]!.label;
        deltaSeries.push(
          {
            label: `${label} m`,
            scale: 'm',
            stroke: source.colour(k),
            width: hairlineCss(),
            points: { show: false },
            value: (_u, v) => fmt(v, 2, ' m'),
          },
          {
            label: `${label} s`,
            scale: 's',
            stroke: source.colour(k),
            width: hairlineCss(),
            dash: [5, 4],
            points: { show: false },
            value: (_u, v) => fmt(v, 3, ' s'),
          },
        );
      }
      deltaPlot = new uPlot(
        {
          width,
          height: heightPx,
          series: deltaSeries,
          scales: { x: { time: false } },
          axes: [xAxis(), axis('m', 'ahead (m)'), axis('s', 'ahead (s)', 1)],
          legend: { show: true, live: false },
          cursor: { drag: { x: false, y: false, setScale: false }, points: { size: 4 } },
        },
        [new Float64Array(0), ...deltaSeries.slice(1).map(() => new Float64Array(0))],
        deltaHost,
      );
    }
    lineEls.length = 0;
    const ps: HTMLParagraphElement[] = [];
    for (let k = 0; k < n; k++) {
      const p = doc.createElement('p');
      p.setAttribute('role', 'status');
      // Updated a few times a second: not read out each time.
      p.setAttribute('aria-live', 'off');
      p.style.color = source.colour(k);
      ps.push(p);
      lineEls.push(p);
    }
    linesEl.replaceChildren(...ps);
    texts.length = n;
    lastVersion = -1;
    redraw();
  };

  /** Makes the data views for `len` rows (only when the length changes). */
  const views = (len: number): void => {
    if (len === viewLen) return;
    viewLen = len;
    const n = viewCars;
    chanData = [time.subarray(0, len), ...chan.slice(0, n + 1).map((c) => c.subarray(0, len))];
    const dd: Float64Array[] = [time.subarray(0, len)];
    for (let k = 0; k < n; k++) dd.push(dm[k]!.subarray(0, len), ds[k]!.subarray(0, len));
    deltaData = dd;
  };

  /** The delta chart waits for the next frame (the two charts' draws in different frames). */
  let deltaDue = false;
  const redraw = (both = true): void => {
    const n = viewCars;
    const len = rec.rowsFor(n);
    const c = channelIndex(select.value);
    const { factor } = display(select.value);
    const rings = rec.rings;
    if (len > 0) {
      const r0 = rings[0]!;
      r0.copyColumn(0, r0.length - len, len, time);
      for (let k = 0; k <= n; k++) {
        const r = rings[k]!;
        r.copyColumn(c, r.length - len, len, chan[k]!, 0, factor);
      }
      for (let k = 0; k < n; k++) {
        const r = rings[k + 1]!;
        r.copyColumn(DELTA_M_COLUMN, r.length - len, len, dm[k]!);
        r.copyColumn(DELTA_S_COLUMN, r.length - len, len, ds[k]!);
      }
    }
    views(len);
    // A chart out of sight is not drawn (./on-screen.ts); it is drawn when it comes back.
    if (onScreen.has(channelHost)) chanPlot?.setData(chanData);
    deltaDue = !both && onScreen.has(deltaHost);
    if (both && onScreen.has(deltaHost)) deltaPlot?.setData(deltaData);
    for (let k = 0; k < n; k++) {
      const d = rec.deltas[k]!;
      const label = source.shadows[k]!.label;
      const t = len > 0 ? time[len - 1]! : 0;
      const text = Number.isNaN(d.deltaM)
        ? `${label}: —`
        : `${label}: ${signed(d.deltaM, 1)} m, ${signed(d.deltaS, 2)} s at ${t.toFixed(1)} s`;
      if (text !== texts[k]) {
        texts[k] = text;
        lineEls[k]!.textContent = text;
      }
    }
    lastVersion = rec.version;
    redraws++;
  };

  const resize = (): void => {
    const w = widthOf();
    chanPlot?.setSize({ width: w, height: heightPx });
    deltaPlot?.setSize({ width: w, height: heightPx });
  };
  const view = doc.defaultView;
  const onScreen = new OnScreen(view, () => redraw());
  onScreen.watch(channelHost);
  onScreen.watch(deltaHost);
  const observer =
    view && 'ResizeObserver' in view ? new view.ResizeObserver(() => resize()) : null;
  observer?.observe(host);

  select.addEventListener('change', build);
  const off = source.onChange(build);
  build();

  return {
    frame(nowMs: number) {
      if (deltaDue) {
        deltaDue = false;
        deltaPlot?.setData(deltaData);
        return;
      }
      if (rec.version === lastVersion || nowMs - lastDraw < intervalMs) return;
      lastDraw = nowMs;
      redraw(false);
    },
    redraw() {
      lastDraw = now();
      redraw();
    },
    get channel() {
      return select.value;
    },
    get redrawCount() {
      return redraws;
    },
    lines() {
      return texts.slice(0, viewCars);
    },
    destroy() {
      off();
      observer?.disconnect();
      onScreen.disconnect();
      chanPlot?.destroy();
      deltaPlot?.destroy();
      host.replaceChildren();
    },
  };
}

/** `v` with its sign (+3.2, −0.4), or '—'. */
function signed(v: number, digits: number): string {
  if (!Number.isFinite(v)) return '—';
  const s = Math.abs(v).toFixed(digits);
  return v < 0 && Number(s) !== 0 ? `−${s}` : `+${s}`;
}

/** An <option> saying `text` for `value` (no Option constructor: test DOMs lack it). */
function option(doc: Document, text: string, value: string): HTMLOptionElement {
  const o = doc.createElement('option');
  o.textContent = text;
  o.value = value;
  return o;
}
