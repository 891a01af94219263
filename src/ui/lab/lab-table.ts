/**
 * The lab's results as tables, one per test: a row per result (in plain words, with its unit),
 * and for each setup side by side what was measured, what theory predicts from the setup, and
 * the difference (measured − theory, and in per cent of the theory). A setup that could not
 * fly the test says why in an "outcome" row. Pure DOM building from LabReports.
 */
import { type LabReport, type LabValue, type TestName, findLabTest } from '../../lab/lab';

/** The reports of one setup, with its label. */
export interface LabColumn {
  readonly label: string;
  readonly reports: readonly LabReport[];
}

/** How a result is shown: words, unit, digits. */
interface ResultFormat {
  readonly label: string;
  readonly unit: string;
  readonly digits: number;
}

/** The results and theory values the lab produces, in plain words. */
const FORMATS: Readonly<Record<string, ResultFormat>> = {
  zeroTo100KmhS: { label: '0–100 km/h', unit: 's', digits: 2 },
  zeroTo60MphS: { label: '0–60 mph', unit: 's', digits: 2 },
  quarterMileS: { label: 'quarter mile (402 m)', unit: 's', digits: 2 },
  quarterMileTrapKmh: { label: 'speed at the quarter mile', unit: 'km/h', digits: 1 },
  stopFrom100M: { label: 'stopping distance from 100 km/h', unit: 'm', digits: 1 },
  meanDecelG: { label: 'mean deceleration', unit: 'g', digits: 3 },
  frictionLimitG: { label: 'grip limit μ·g', unit: 'g', digits: 3 },
  brakeCapacityG: { label: 'what the brakes can do', unit: 'g', digits: 3 },
  topSpeedKmh: { label: 'top speed', unit: 'km/h', digits: 1 },
  topSpeedGear: { label: 'gear at top speed', unit: '', digits: 0 },
  settled: { label: 'speed settled', unit: '', digits: 0 },
  roadLoadA_N: { label: 'road load A (constant part)', unit: 'N', digits: 2 },
  roadLoadB_NsPerM: { label: 'road load B (× speed)', unit: 'N·s/m', digits: 3 },
  roadLoadC_Ns2PerM2: { label: 'road load C (× speed²)', unit: 'N·s²/m²', digits: 4 },
  equivalentMassKg: { label: 'mass with the wheels’ inertia', unit: 'kg', digits: 0 },
  coastTimeS: { label: 'time to coast from 120 to 15 km/h', unit: 's', digits: 1 },
  maxLateralG: { label: 'highest lateral acceleration', unit: 'g', digits: 3 },
  understeerGradientDegPerG: { label: 'understeer gradient', unit: '°/g', digits: 3 },
  steerAtLimitDeg: { label: 'road-wheel steer at the limit', unit: '°', digits: 2 },
  steerGradientDegPerG: { label: 'steer gradient', unit: '°/g', digits: 3 },
  ackermannDeg: { label: 'geometric (Ackermann) steer', unit: '°', digits: 2 },
  endedBecause: { label: 'the run ended because', unit: '', digits: 0 },
  yawRateGainPerS: { label: 'yaw-rate gain (yaw rate ÷ steer)', unit: '1/s', digits: 3 },
  responseTimeS: { label: 'response time (to 90 %)', unit: 's', digits: 3 },
  overshootPct: { label: 'yaw-rate overshoot', unit: '%', digits: 2 },
  steerDeg: { label: 'road-wheel steer', unit: '°', digits: 3 },
  steadyLateralMps2: { label: 'steady lateral acceleration', unit: 'm/s²', digits: 2 },
  maxEntrySpeedKmh: { label: 'fastest clean entry speed', unit: 'km/h', digits: 0 },
  amplitudes: { label: 'runs at each steer amplitude', unit: '', digits: 0 },
  pass: { label: 'passes FMVSS 126', unit: '', digits: 0 },
  steerADeg: { label: 'steer A for 0.3 g', unit: '°', digits: 3 },
};

/** The words, unit and digits for a result name (the name itself when unknown). */
export function resultFormat(name: string): ResultFormat {
  return FORMATS[name] ?? { label: name, unit: '', digits: 3 };
}

/** A value as the table shows it ('—' for none). */
export function formatValue(name: string, v: LabValue | undefined): string {
  if (v === undefined || v === null) return '—';
  const f = resultFormat(name);
  if (typeof v === 'number') {
    if (!Number.isFinite(v)) return '—';
    return f.unit ? `${v.toFixed(f.digits)} ${f.unit}` : v.toFixed(f.digits);
  }
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (typeof v === 'string') return v;
  if (Array.isArray(v)) return `${v.length} (in the JSON export)`;
  return 'in the JSON export';
}

/** measured − theory with the unit, and in per cent of theory; '' when either is missing. */
export function formatDifference(
  name: string,
  measured: LabValue | undefined,
  theory: number | null | undefined,
): string {
  if (typeof measured !== 'number' || typeof theory !== 'number') return '';
  if (!Number.isFinite(measured) || !Number.isFinite(theory)) return '';
  const f = resultFormat(name);
  const d = measured - theory;
  const sign = d > 0 ? '+' : d < 0 ? '−' : '±';
  const abs = `${sign}${Math.abs(d).toFixed(f.digits)}${f.unit ? ` ${f.unit}` : ''}`;
  if (Math.abs(theory) < 1e-9) return abs;
  const pct = (100 * d) / Math.abs(theory);
  return `${abs} (${pct > 0 ? '+' : pct < 0 ? '−' : '±'}${Math.abs(pct).toFixed(1)} %)`;
}

/** The tests the columns hold, in the lab's order of first appearance. */
function testsOf(columns: readonly LabColumn[]): TestName[] {
  const out: TestName[] = [];
  for (const c of columns) for (const r of c.reports) if (!out.includes(r.test)) out.push(r.test);
  return out;
}

/** The row names of a test: its results, then theory values without a result, first seen first. */
export function rowNames(reports: readonly (LabReport | undefined)[]): string[] {
  const out: string[] = [];
  for (const r of reports)
    if (r) for (const k of Object.keys(r.results)) if (!out.includes(k)) out.push(k);
  for (const r of reports)
    if (r) for (const k of Object.keys(r.theory)) if (!out.includes(k)) out.push(k);
  return out;
}

function cell(doc: Document, tag: 'td' | 'th', text: string, cls = ''): HTMLTableCellElement {
  const c = doc.createElement(tag);
  c.textContent = text;
  if (cls) c.className = cls;
  return c;
}

/** One test's table. */
export function buildTestTable(
  doc: Document,
  test: TestName,
  columns: readonly LabColumn[],
): HTMLTableElement {
  const table = doc.createElement('table');
  table.className = 'lab-table';
  table.dataset.test = test;
  const caption = doc.createElement('caption');
  const name = doc.createElement('strong');
  name.textContent = test;
  caption.append(name, ` — ${findLabTest(test)?.description ?? ''}`);
  table.append(caption);

  const head = doc.createElement('thead');
  const top = doc.createElement('tr');
  top.append(cell(doc, 'td', '', 'lab-corner'));
  const sub = doc.createElement('tr');
  const resultHead = cell(doc, 'th', 'result');
  resultHead.scope = 'col';
  sub.append(resultHead);
  for (const c of columns) {
    const th = cell(doc, 'th', c.label, 'lab-setup');
    th.colSpan = 3;
    th.scope = 'colgroup';
    top.append(th);
    for (const t of ['measured', 'theory', 'difference']) {
      const h = cell(doc, 'th', t, `lab-${t}`);
      h.scope = 'col';
      sub.append(h);
    }
  }
  head.append(top, sub);
  table.append(head);

  const body = doc.createElement('tbody');
  const reports = columns.map((c) => c.reports.find((r) => r.test === test));
  if (reports.some((r) => !r || r.skipped !== undefined)) {
    const tr = doc.createElement('tr');
    tr.className = 'lab-outcome';
    const th = cell(doc, 'th', 'outcome');
    th.scope = 'row';
    tr.append(th);
    for (const r of reports) {
      const text = !r ? 'not run' : r.skipped !== undefined ? `Skipped: ${r.skipped}` : 'ran';
      const td = cell(doc, 'td', text, r?.skipped !== undefined ? 'lab-skipped' : '');
      td.colSpan = 3;
      tr.append(td);
    }
    body.append(tr);
  }
  for (const key of rowNames(reports)) {
    const tr = doc.createElement('tr');
    tr.dataset.result = key;
    const f = resultFormat(key);
    const th = cell(doc, 'th', f.label);
    th.scope = 'row';
    th.title = key;
    tr.append(th);
    for (const r of reports) {
      const measured = r?.results[key];
      const theory = r?.theory[key];
      tr.append(
        cell(doc, 'td', r && !r.skipped ? formatValue(key, measured) : '—', 'lab-measured'),
        cell(doc, 'td', r && !r.skipped ? formatValue(key, theory) : '—', 'lab-theory'),
        cell(doc, 'td', formatDifference(key, measured, theory), 'lab-difference'),
      );
    }
    body.append(tr);
  }
  table.append(body);
  return table;
}

/** Every test's table, in the lab's order. */
export function buildResultTables(
  doc: Document,
  columns: readonly LabColumn[],
): HTMLTableElement[] {
  return testsOf(columns).map((t) => buildTestTable(doc, t, columns));
}
