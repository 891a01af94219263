// @vitest-environment happy-dom
import 'vitest-canvas-mock';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { type LabReport, runTest } from '../../src/lab/lab';
import {
  type LabJobMessage,
  type LabJobRequest,
  WARM_TESTS,
  parseLabJobRequest,
  runLabJob,
  warmLab,
} from '../../src/lab/lab-job';
import { presetParams } from '../../packages/car-physics-engine/src/physics/presets';
import { labExportCsv, labExportJson } from '../../src/ui/lab/lab-export';
import { LabPanel } from '../../src/ui/lab/lab-panel';
import { availablePlots, plotPoints } from '../../src/ui/lab/lab-plots';
import { LabRunner, type LabWorkerLike } from '../../src/ui/lab/lab-runner';
import type { WatchRun } from '../../src/ui/lab/lab-watch';
import {
  changeChoiceId,
  labNumberParams,
  labSetupChoices,
  resolveLabSetup,
} from '../../src/ui/lab/lab-setups';
import { type LabColumn, buildResultTables, formatDifference } from '../../src/ui/lab/lab-table';
import { SetupStore } from '../../src/setup/setup-store';

const corvette = { presetId: 'corvette', params: presetParams('corvette'), dtS: 0.001 };
const basic = { presetId: 'lecture-basic', params: presetParams('lecture-basic'), dtS: 0.001 };

function collect(data: unknown): LabJobMessage[] {
  const out: LabJobMessage[] = [];
  runLabJob(data, (m) => out.push(m));
  return out;
}

/** A worker that runs the job in this thread, answering on the next microtask. */
class FakeWorker implements LabWorkerLike {
  onmessage: ((e: MessageEvent<LabJobMessage>) => void) | null = null;
  onerror: ((e: ErrorEvent) => void) | null = null;
  terminated = false;
  posted: LabJobRequest[] = [];
  constructor(private readonly auto = true) {}
  postMessage(m: LabJobRequest): void {
    this.posted.push(m);
    if (!this.auto) return;
    queueMicrotask(() => runLabJob(m, (msg) => this.emit(msg)));
  }
  emit(m: LabJobMessage): void {
    this.onmessage?.({ data: m } as MessageEvent<LabJobMessage>);
  }
  terminate(): void {
    this.terminated = true;
  }
}

/** A report with the given results and theory (no run). */
function report(
  test: LabReport['test'],
  results: LabReport['results'],
  theory: LabReport['theory'],
  skipped?: string,
): LabReport {
  return {
    test,
    preset: 'corvette',
    params: corvette.params,
    results,
    theory,
    series: {},
    ...(skipped === undefined ? {} : { skipped }),
  };
}

afterEach(() => {
  document.body.replaceChildren();
});

describe('the worker’s job protocol (pure)', () => {
  it('refuses requests that are not runs, with a sentence', () => {
    expect(parseLabJobRequest(null)).toMatch(/other than a run/);
    expect(parseLabJobRequest({ kind: 'run', jobId: 1, tests: [], setups: [] })).toBe(
      'choose at least one test',
    );
    expect(parseLabJobRequest({ kind: 'run', jobId: 1, tests: ['drift'], setups: [] })).toBe(
      'unknown test "drift"',
    );
    const five = Array.from({ length: 5 }, () => ({ label: 'x', setup: corvette }));
    expect(parseLabJobRequest({ kind: 'run', jobId: 1, tests: ['braking'], setups: five })).toBe(
      'choose at most 4 setups',
    );
    expect(collect({ kind: 'run', jobId: 7, tests: ['braking'], setups: [] })).toEqual([
      { kind: 'error', jobId: 7, message: 'choose at least one setup' },
    ]);
  });

  it('posts progress before and a report after each run, setup by setup, then done', () => {
    const msgs = collect({
      kind: 'run',
      jobId: 3,
      tests: ['braking', 'skidpad'],
      setups: [
        { label: 'Corvette', setup: corvette },
        { label: 'Basic', setup: basic },
      ],
    });
    // Each run's start (fraction 0; the skidpad also says how far it has got within).
    const starts = msgs.filter((m) => m.kind !== 'progress' || m.fraction === 0);
    expect(starts.map((m) => m.kind)).toEqual([
      ...['progress', 'report', 'progress', 'report'],
      ...['progress', 'report', 'progress', 'report'],
      'done',
    ]);
    expect(msgs.every((m) => m.jobId === 3)).toBe(true);
    const progress = starts.filter((m) => m.kind === 'progress');
    expect(progress.map((m) => [m.done, m.total, m.test, m.setupIndex])).toEqual([
      [0, 4, 'braking', 0],
      [1, 4, 'skidpad', 0],
      [2, 4, 'braking', 1],
      [3, 4, 'skidpad', 1],
    ]);
    const reports = msgs.flatMap((m) => (m.kind === 'report' ? [m.report] : []));
    expect(reports[0]!.results.stopFrom100M).toBeGreaterThan(30);
    expect(reports[0]!.theory.stopFrom100M).toBeGreaterThan(30);
    // The lecture's kinematic turning cannot fly the skidpad: skipped, with why.
    expect(reports[3]!.skipped).toMatch(/kinematic/);
    expect(reports[3]!.results).toEqual({});
    expect(msgs.at(-1)).toEqual({ kind: 'done', jobId: 3, total: 4 });
  });

  it('long runs report progress within the run, and every report carries its path', () => {
    const tests = [
      'topSpeed',
      'laneChange',
      'sineWithDwell',
      'acceleration',
      'coastDown',
      'skidpad',
    ] as const;
    const msgs = collect({
      kind: 'run',
      jobId: 5,
      tests,
      setups: [{ label: 'Corvette', setup: corvette }],
    });
    tests.forEach((test, i) => {
      // The messages of run i: from its first progress to its report.
      const start = msgs.findIndex((m) => m.kind === 'progress' && m.done === i);
      const end = msgs.findIndex((m, k) => k > start && m.kind === 'report');
      const within = msgs.slice(start, end) as Extract<LabJobMessage, { kind: 'progress' }>[];
      expect(within.every((m) => m.kind === 'progress' && m.test === test)).toBe(true);
      const f = within.map((m) => m.fraction);
      expect(f[0]).toBe(0);
      // The bar moves on during the run: several steps, rising, none beyond the run.
      expect(f.length, test).toBeGreaterThanOrEqual(8);
      for (let k = 1; k < f.length; k++) expect(f[k]!).toBeGreaterThan(f[k - 1]!);
      expect(f.at(-1)!).toBeLessThanOrEqual(1);
      expect(f.at(-1)!, test).toBeGreaterThan(0.5);
    });
    const reports = msgs.flatMap((m) => (m.kind === 'report' ? [m.report] : []));
    // The hooks change nothing: the same results as the CLI's run without them.
    for (const r of reports) {
      const plain = runTest(r.test, corvette);
      expect(r.results).toEqual(plain.results);
      expect(plain.trajectory).toBeUndefined();
    }
    // The paths: 50 samples a second, of the run the results describe.
    const top = reports[0]!.trajectory!;
    expect(top.dtS).toBe(0.02);
    const topRunS = reports[0]!.series.speed!.tS!.at(-1)!;
    expect(top.xM.length).toBeGreaterThanOrEqual(Math.floor(topRunS / 0.02) - 1);
    expect(top.xM.length).toBeLessThanOrEqual(Math.ceil(topRunS / 0.02) + 1);
    // Full throttle straight ahead: along x, ever further.
    expect(Math.max(...top.yM.map(Math.abs))).toBeLessThan(1e-6);
    expect(top.xM.at(-1)!).toBeGreaterThan(1000);
    const lane = reports[1]!.trajectory!;
    // The clean run at the speed found goes through the 61 m of cones and ends in lane 3,
    // whose centre the series gives.
    const lanes = reports[1]!.series.lanes!;
    expect(lane.xM.at(-1)!).toBeGreaterThan(61);
    const y3 = (lanes.leftM![2]! + lanes.rightM![2]!) / 2;
    expect(Math.abs(lane.yM.at(-1)! - y3)).toBeLessThan(lanes.leftM![2]! - lanes.rightM![2]!);
    expect(Math.max(...lane.yM)).toBeGreaterThan(lanes.rightM![1]!);
    // The sine with dwell's largest left run: it turns left first (y grows).
    const swd = reports[2]!.trajectory!;
    expect(swd.yM[Math.round(0.9 / 0.02)]!).toBeGreaterThan(0);
    const swdRunS = reports[2]!.series.largestLeft!.tS!.at(-1)!;
    expect(Math.abs(swd.xM.length - swdRunS / 0.02)).toBeLessThanOrEqual(1);
  });

  it('a run that fails comes back skipped with the error, and the job goes on', () => {
    const broken = { ...corvette, params: { ...corvette.params, chassis: null } };
    const msgs = collect({
      kind: 'run',
      jobId: 1,
      tests: ['braking'],
      setups: [
        { label: 'Broken', setup: broken },
        { label: 'Corvette', setup: corvette },
      ],
    });
    const reports = msgs.flatMap((m) => (m.kind === 'report' ? [m.report] : []));
    expect(reports[0]!.skipped).toMatch(/^the run failed: /);
    expect(reports[1]!.skipped).toBeUndefined();
  });
});

describe('the runner (the page’s side of the worker)', () => {
  it('hands on its job’s messages only, and cancel terminates the worker', async () => {
    const workers: FakeWorker[] = [];
    const runner = new LabRunner(() => {
      const w = new FakeWorker(false);
      workers.push(w);
      return w;
    });
    const seen: LabJobMessage[] = [];
    const id = runner.run(['braking'], [{ label: 'C', setup: corvette }], {
      onMessage: (m) => seen.push(m),
      onFailure: () => undefined,
    });
    expect(runner.running).toBe(true);
    const w = workers[0]!;
    w.emit({ kind: 'done', jobId: id + 100, total: 1 });
    expect(seen).toEqual([]);
    w.emit({
      kind: 'progress',
      jobId: id,
      done: 0,
      total: 1,
      test: 'braking',
      setupIndex: 0,
      fraction: 0,
    });
    expect(seen).toHaveLength(1);
    runner.cancel();
    expect(w.terminated).toBe(true);
    expect(runner.running).toBe(false);
    // A new job gets a new worker.
    runner.run(['braking'], [{ label: 'C', setup: corvette }], {
      onMessage: () => undefined,
      onFailure: () => undefined,
    });
    expect(workers).toHaveLength(2);
  });

  it('warms a worker before its first job (made once, reused by the job), quietly', () => {
    const workers: FakeWorker[] = [];
    const runner = new LabRunner(() => {
      const w = new FakeWorker(false);
      workers.push(w);
      return w;
    });
    runner.warm(corvette);
    runner.warm(corvette);
    expect(workers).toHaveLength(1);
    expect(workers[0]!.posted).toEqual([{ kind: 'warm', setup: corvette }]);
    expect(runner.running).toBe(false);
    runner.run(['braking'], [{ label: 'C', setup: corvette }], {
      onMessage: () => undefined,
      onFailure: () => undefined,
    });
    expect(workers).toHaveLength(1);
    expect(workers[0]!.posted.map((m) => m.kind)).toEqual(['warm', 'run']);
    // The worker's side: a warm-up flies its tests and says nothing; a bad one is ignored.
    const said: LabJobMessage[] = [];
    runLabJob({ kind: 'warm', setup: corvette }, (m) => said.push(m));
    expect(said).toEqual([]);
    expect(warmLab({ kind: 'warm', setup: corvette })).toBe(WARM_TESTS.length);
    expect(warmLab({ kind: 'warm', setup: { presetId: 'x', params: {}, dtS: 1 } })).toBe(0);
    expect(warmLab({ kind: 'warm' })).toBe(0);
  });

  it('says when the worker fails', () => {
    const w = new FakeWorker(false);
    const failures: string[] = [];
    const runner = new LabRunner(() => w);
    runner.run(['braking'], [{ label: 'C', setup: corvette }], {
      onMessage: () => undefined,
      onFailure: (why) => failures.push(why),
    });
    w.onerror?.({ message: 'boom' } as ErrorEvent);
    expect(failures).toEqual(["The lab's worker failed: boom"]);
    expect(runner.running).toBe(false);
  });
});

describe('the setups picker', () => {
  it('offers the current setup, every preset and the lecture chapters', () => {
    const store = new SetupStore({ presetId: 'corvette' });
    const choices = labSetupChoices(store);
    const ids = choices.map((c) => c.id);
    expect(ids.slice(0, 2)).toEqual(['none', 'current']);
    expect(ids).toEqual(expect.arrayContaining(['preset:hatchback', 'chapter:basic']));
    expect(choices[1]!.text).toBe('The current setup (Corvette C5)');
    store.apply({ kind: 'params', patch: { chassis: { massKg: 1600 } } }, 'panel', 'mass');
    expect(labSetupChoices(store)[1]!.text).toBe('The current setup (Corvette C5, 1 change)');
  });

  it('resolves a choice to a setup to run', () => {
    const store = new SetupStore({ presetId: 'corvette' });
    store.apply({ kind: 'params', patch: { chassis: { massKg: 1600 } } }, 'panel', 'mass');
    const cur = resolveLabSetup('current', store, 0.002);
    expect(cur).toMatchObject({
      label: 'Current setup',
      setup: { presetId: 'corvette', dtS: 0.002 },
    });
    if (!cur || typeof cur === 'string') throw new Error('no setup');
    expect(cur.setup.params.chassis.massKg).toBe(1600);
    expect(cur.setup.params).not.toBe(store.params);
    const ch = resolveLabSetup('chapter:basic', store, 0.001);
    if (!ch || typeof ch === 'string') throw new Error('no setup');
    expect(ch.label).toBe('Chapter 1: Basic linear dynamics');
    expect(ch.setup.params.model.lateral).toBe('kinematic');
    expect(ch.setup.params.chassis.massKg).toBe(1600);
    expect(resolveLabSetup('preset:hatchback', store, 0.001)).toMatchObject({
      label: 'Light front-wheel-drive hatchback',
    });
    expect(resolveLabSetup('none', store, 0.001)).toBeNull();
    expect(resolveLabSetup('preset:nope', store, 0.001)).toBe('there is no preset "nope"');
  });
});

describe('the current setup with one change', () => {
  it('lists the number parameters and makes a setup of one of them', () => {
    const names = labNumberParams().map((p) => p.name);
    expect(names).toContain('chassis.massKg');
    expect(names).not.toContain('model.tyre');
    const store = new SetupStore({ presetId: 'corvette' });
    const id = changeChoiceId('chassis.massKg', 1800);
    const s = resolveLabSetup(id, store, 0.001);
    if (!s || typeof s === 'string') throw new Error(String(s));
    expect(s.label).toBe('Current, chassis mass 1800 kg');
    expect(s.setup.params.chassis.massKg).toBe(1800);
    expect(store.params.chassis.massKg).toBe(1500);
    expect(labSetupChoices(store, [id]).at(-1)).toEqual({
      id,
      text: 'Current, chassis mass 1800 kg',
      group: 'The current setup with one change',
    });
    expect(resolveLabSetup(changeChoiceId('chassis.massKg', -5), store, 0.001)).toMatch(
      /^Current, chassis mass -5 kg is refused: /,
    );
    expect(resolveLabSetup(changeChoiceId('model.nope', 1), store, 0.001)).toBe(
      'there is no number parameter "model.nope"',
    );
  });
});

describe('the results table and the exports', () => {
  const columns: LabColumn[] = [
    {
      label: 'Corvette C5',
      reports: [
        report(
          'braking',
          { stopFrom100M: 42.28, meanDecelG: 0.93 },
          { stopFrom100M: 39.35, meanDecelG: 1, frictionLimitG: 1 },
        ),
        report('skidpad', { maxLateralG: 0.97 }, { maxLateralG: 1 }),
      ],
    },
    {
      label: 'Lecture, "basic"',
      reports: [
        report('braking', { stopFrom100M: 40 }, { stopFrom100M: 40 }),
        report('skidpad', {}, {}, 'skidpad: cannot fly this setup: kinematic turning'),
      ],
    },
  ];

  it('one table per test, a row per result: measured, theory, difference per setup', () => {
    const [braking, skidpad] = buildResultTables(document, columns);
    expect(braking!.dataset.test).toBe('braking');
    const heads = [...braking!.querySelectorAll('thead th')].map((th) => th.textContent);
    expect(heads).toEqual([
      'Corvette C5',
      'Lecture, "basic"',
      'result',
      ...['measured', 'theory', 'difference', 'measured', 'theory', 'difference'],
    ]);
    const row = [...braking!.querySelectorAll('tr[data-result="stopFrom100M"] td')].map(
      (td) => td.textContent,
    );
    expect(row).toEqual([
      '42.3 m',
      '39.4 m',
      '+2.9 m (+7.4 %)',
      '40.0 m',
      '40.0 m',
      '±0.0 m (±0.0 %)',
    ]);
    expect(braking!.querySelector('tr[data-result="stopFrom100M"] th')!.textContent).toBe(
      'stopping distance from 100 km/h',
    );
    // A theory value with no measured one still gets its row.
    const limit = [...braking!.querySelectorAll('tr[data-result="frictionLimitG"] td')];
    expect(limit.map((td) => td.textContent)).toEqual(['—', '1.000 g', '', '—', '—', '']);
    // No outcome row when every setup ran.
    expect(braking!.querySelector('.lab-outcome')).toBeNull();
    // A skipped setup says why.
    const skip = skidpad!.querySelector('.lab-outcome .lab-skipped')!;
    expect(skip.textContent).toBe('Skipped: skidpad: cannot fly this setup: kinematic turning');
    expect(formatDifference('meanDecelG', 0.93, 1)).toBe('−0.070 g (−7.0 %)');
  });

  it('exports CSV (a row per test and setup, the setup named) and JSON (the reports)', () => {
    const csv = labExportCsv(columns).trimEnd().split('\n');
    expect(csv[0]).toBe(
      'setup,test,preset,skipped,stopFrom100M,meanDecelG,maxLateralG,theory.stopFrom100M,theory.meanDecelG,theory.frictionLimitG,theory.maxLateralG',
    );
    expect(csv).toHaveLength(5);
    expect(csv[1]).toBe('Corvette C5,braking,corvette,,42.28,0.93,,39.35,1,1,');
    expect(csv[4]).toBe(
      '"Lecture, ""basic""",skidpad,corvette,skidpad: cannot fly this setup: kinematic turning,,,,,,,',
    );
    const json = JSON.parse(labExportJson(columns)) as (LabReport & { setup: string })[];
    expect(json).toHaveLength(4);
    expect(json[0]).toMatchObject({
      setup: 'Corvette C5',
      test: 'braking',
      results: { stopFrom100M: 42.28 },
    });
    expect(json[3]!.skipped).toMatch(/kinematic/);
  });

  it('plots the series a setup has, x rising in the run’s order; skipped setups have none', () => {
    const withSeries: LabColumn = {
      label: 'A',
      reports: [
        {
          ...report('skidpad', {}, {}),
          series: { steer: { lateralG: [0.2, 0.1, 0.3], steerDeg: [2, 1, 3] } },
        },
      ],
    };
    const plots = availablePlots([withSeries, columns[1]!]);
    expect(plots.map((p) => p.id)).toEqual(['skidpad-steer']);
    // 0.1 after 0.2 is dropped (the curve goes on from the highest x so far).
    expect(plotPoints(plots[0]!, withSeries)).toEqual([
      [0.2, 0.3],
      [2, 3],
    ]);
    // A curve whose x falls over the run (a coast-down's speed) is read backwards.
    const coast: LabColumn = {
      label: 'B',
      reports: [
        {
          ...report('coastDown', {}, {}),
          series: { roadLoad: { speedKmh: [120, 60, 15], forceN: [900, 300, 100] } },
        },
      ],
    };
    const load = availablePlots([coast])[0]!;
    expect(load.id).toBe('coast-load');
    expect(plotPoints(load, coast)).toEqual([
      [15, 60, 120],
      [100, 300, 900],
    ]);
    expect(plotPoints(plots[0]!, columns[1]!)).toBeNull();
  });
});

describe('the lab panel (DOM)', () => {
  function mount(makeWorker = () => new FakeWorker()) {
    const container = document.createElement('div');
    document.body.append(container);
    const store = new SetupStore({ presetId: 'corvette' });
    const lab = new LabPanel(container, { source: store, makeWorker });
    return { container, store, lab };
  }

  it('a button opens the dialog; tests and setups are picked there', () => {
    const { container, lab } = mount();
    expect(container.querySelector('.lab-open')!.textContent).toBe('Test-track lab…');
    lab.openButton.click();
    expect(lab.dialog.open).toBe(true);
    expect(lab.chosenTests()).toHaveLength(8);
    const all = lab.dialog.querySelector<HTMLInputElement>('.lab-all input')!;
    all.click();
    expect(lab.chosenTests()).toEqual([]);
    lab.chooseTests(['braking']);
    expect(all.checked).toBe(false);
    expect(all.indeterminate).toBe(true);
    const pickers = [...lab.dialog.querySelectorAll('select[data-slot]')] as HTMLSelectElement[];
    expect(pickers.map((p) => p.value)).toEqual(['current', 'none', 'none', 'none']);
    expect(lab.dialog.querySelector('progress')!.getAttribute('aria-label')).toBe('Lab progress');
    // Escape closes it, even when the page's keys took the key's default first.
    const esc = new KeyboardEvent('keydown', { key: 'Escape', bubbles: true, cancelable: true });
    esc.preventDefault();
    all.dispatchEvent(esc);
    expect(lab.dialog.open).toBe(false);
  });

  it('adds the current setup with one change to the first empty picker', () => {
    const { lab } = mount();
    const param = lab.dialog.querySelector<HTMLSelectElement>('.lab-variant select')!;
    const value = lab.dialog.querySelector<HTMLInputElement>('.lab-variant input')!;
    expect(param.value).toBe('chassis.massKg');
    expect(value.value).toBe('1500');
    value.value = '1700';
    lab.dialog.querySelector<HTMLButtonElement>('.lab-variant-add')!.click();
    const pickers = [...lab.dialog.querySelectorAll('select[data-slot]')] as HTMLSelectElement[];
    expect(pickers.map((p) => p.value)).toEqual([
      'current',
      'change:chassis.massKg=1700',
      'none',
      'none',
    ]);
    expect(lab.dialog.querySelector('[role="status"]')!.textContent).toBe(
      'Added “Current, chassis mass 1700 kg” as setup 2.',
    );
    value.value = '-1';
    lab.dialog.querySelector<HTMLButtonElement>('.lab-variant-add')!.click();
    expect(lab.dialog.querySelector('[role="alert"]')!.textContent).toMatch(
      /^That setup cannot be made: Current, chassis mass -1 kg is refused: /,
    );
  });

  it('says why it cannot run (role="alert")', () => {
    const { lab } = mount();
    lab.chooseTests([]);
    lab.run();
    const alert = lab.dialog.querySelector('[role="alert"]')!;
    expect(alert.textContent).toBe('Tick at least one test.');
    expect((alert as HTMLElement).hidden).toBe(false);
    lab.chooseTests(['braking']);
    lab.chooseSetups(['none']);
    lab.run();
    expect(alert.textContent).toBe('Choose at least one setup.');
  });

  it('runs in the worker: progress, then the tables, a plot and the exports', async () => {
    const { lab } = mount();
    lab.chooseTests(['braking', 'skidpad']);
    lab.chooseSetups(['current', 'chapter:basic']);
    lab.run();
    expect(lab.running).toBe(true);
    const progress = lab.dialog.querySelector('progress')!;
    expect(progress.max).toBe(4);
    await vi.waitFor(() => expect(lab.running).toBe(false));
    expect(progress.value).toBe(4);
    expect(lab.dialog.querySelector('[role="status"]')!.textContent).toBe('Done: 4 runs.');
    expect(lab.columns.map((c) => c.label)).toEqual([
      'Current setup',
      'Chapter 1: Basic linear dynamics',
    ]);
    const tables = [...lab.dialog.querySelectorAll('table.lab-table')] as HTMLTableElement[];
    expect(tables.map((t) => t.dataset.test)).toEqual(['braking', 'skidpad']);
    expect(tables[1]!.querySelector('.lab-skipped')!.textContent).toMatch(/^Skipped: .*kinematic/);
    const region = tables[0]!.parentElement!;
    expect(region.getAttribute('role')).toBe('region');
    expect(region.tabIndex).toBe(0);
    const plotPick = lab.dialog.querySelector<HTMLSelectElement>('.lab-plot-pick select')!;
    expect([...plotPick.options].map((o) => o.value)).toEqual(['skidpad-steer', 'braking-speed']);
    expect(lab.dialog.querySelector('.lab-plot')).not.toBeNull();
    expect((lab.dialog.querySelector('.lab-exports') as HTMLElement).hidden).toBe(false);
  });

  it('while the dialog is closed, reports wait to be tabled until it opens', async () => {
    const w = new FakeWorker(false);
    const { lab } = mount(() => w);
    lab.chooseTests(['braking', 'coastDown']);
    lab.run();
    const jobId = w.posted[0]!.jobId;
    const tables = () => lab.dialog.querySelectorAll('table.lab-table').length;
    w.emit({
      kind: 'report',
      jobId,
      setupIndex: 0,
      report: report('braking', { stopFrom100M: 42 }, {}),
    });
    await new Promise((r) => setTimeout(r, 50));
    expect(tables()).toBe(0);
    lab.open();
    await vi.waitFor(() => expect(tables()).toBe(1));
    // Open, a report is tabled on the next frame.
    w.emit({
      kind: 'report',
      jobId,
      setupIndex: 0,
      report: report('coastDown', { roadLoadA_N: 1 }, {}),
    });
    await vi.waitFor(() => expect(tables()).toBe(2));
    lab.cancel();
  });

  it('moves the bar within a run without re-announcing the run', () => {
    const w = new FakeWorker(false);
    const { lab } = mount(() => w);
    lab.chooseTests(['topSpeed', 'braking']);
    lab.run();
    const jobId = w.posted[0]!.jobId;
    const bar = lab.dialog.querySelector('progress')!;
    const status = lab.dialog.querySelector('[role="status"]')!;
    const at = (done: number, fraction: number, test: 'topSpeed' | 'braking' = 'topSpeed') =>
      w.emit({ kind: 'progress', jobId, done, total: 2, test, setupIndex: 0, fraction });
    at(0, 0);
    expect(status.textContent).toBe('Running topSpeed on Current setup (1 of 2)…');
    at(0, 0.25);
    expect(bar.value).toBeCloseTo(0.25, 12);
    at(0, 0.6);
    expect(bar.value).toBeCloseTo(0.6, 12);
    expect(bar.max).toBe(2);
    expect(status.textContent).toBe('Running topSpeed on Current setup (1 of 2)…');
    at(1, 0, 'braking');
    expect(bar.value).toBe(1);
    expect(status.textContent).toBe('Running braking on Current setup (2 of 2)…');
    lab.cancel();
  });

  it('a Watch button per setup with a path closes the dialog and flies that run', async () => {
    const container = document.createElement('div');
    document.body.append(container);
    const watched: { label: string; speed: number; n: number; cones: number }[] = [];
    const watcher = {
      watching: false,
      watch: (run: WatchRun, speed: number) =>
        watched.push({
          label: run.label,
          speed,
          n: run.trajectory.xM.length,
          cones: run.cones.length,
        }),
      stop: () => undefined,
    };
    const store = new SetupStore({ presetId: 'corvette' });
    const lab = new LabPanel(container, {
      source: store,
      makeWorker: () => new FakeWorker(),
      watcher,
    });
    expect(lab.watcher).toBe(watcher);
    // Opening the dialog warms the worker (a FakeWorker answers a warm-up with nothing).
    lab.open();
    lab.close();
    lab.chooseTests(['braking', 'skidpad']);
    lab.chooseSetups(['current', 'chapter:basic']);
    lab.open();
    lab.run();
    await vi.waitFor(() => expect(lab.running).toBe(false));
    const buttons = [...lab.dialog.querySelectorAll<HTMLButtonElement>('button.lab-watch')];
    // Braking on both setups; the skidpad only on the current one (chapter 1 skipped it).
    expect(buttons.map((b) => [b.dataset.test, b.dataset.setup])).toEqual([
      ['braking', '0'],
      ['braking', '1'],
      ['skidpad', '0'],
    ]);
    expect(buttons[2]!.textContent).toBe('Watch on Current setup');
    const speed = lab.dialog.querySelector<HTMLSelectElement>('.lab-watch-pick select')!;
    expect([...speed.options].map((o) => o.value)).toEqual(['0.25', '0.5', '1', '2', '4']);
    speed.value = '4';
    buttons[2]!.click();
    expect(lab.dialog.open).toBe(false);
    const skid = lab.columns[0]!.reports.find((r) => r.test === 'skidpad')!;
    expect(watched).toEqual([
      {
        label: 'skidpad · Current setup',
        speed: 4,
        n: skid.trajectory!.xM.length,
        cones: 144,
      },
    ]);
    expect(watched[0]!.n).toBeGreaterThan(100);
    // No path (a skipped run): says so, watches nothing.
    lab.watch('skidpad', 1);
    expect(lab.dialog.querySelector('[role="alert"]')!.textContent).toMatch(/no run of skidpad/);
    expect(watched).toHaveLength(1);
    lab.destroy();
    container.remove();
  });

  it('Cancel terminates the worker and keeps the results so far', () => {
    const w = new FakeWorker(false);
    const { lab } = mount(() => w);
    lab.chooseTests(['braking', 'coastDown']);
    lab.run();
    const jobId = w.posted[0]!.jobId;
    w.emit({
      kind: 'progress',
      jobId,
      done: 0,
      total: 2,
      test: 'braking',
      setupIndex: 0,
      fraction: 0,
    });
    expect(lab.dialog.querySelector('[role="status"]')!.textContent).toBe(
      'Running braking on Current setup (1 of 2)…',
    );
    w.emit({
      kind: 'report',
      jobId,
      setupIndex: 0,
      report: report('braking', { stopFrom100M: 42 }, {}),
    });
    lab.dialog.querySelector<HTMLButtonElement>('.lab-cancel')!.click();
    expect(w.terminated).toBe(true);
    expect(lab.running).toBe(false);
    expect(lab.dialog.querySelector('[role="status"]')!.textContent).toBe(
      'Cancelled after 0 of 2 runs.',
    );
    expect(lab.dialog.querySelectorAll('table.lab-table')).toHaveLength(1);
  });

  it('shows a worker failure as an alert', () => {
    const w = new FakeWorker(false);
    const { lab } = mount(() => w);
    lab.chooseTests(['braking']);
    lab.run();
    w.onerror?.({ message: '' } as ErrorEvent);
    expect(lab.dialog.querySelector('[role="alert"]')!.textContent).toBe(
      "The lab's worker failed: it could not be loaded",
    );
    expect(lab.dialog.querySelector<HTMLButtonElement>('.lab-run-button')!.disabled).toBe(false);
  });
});
