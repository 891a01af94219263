/**
 * The headless simulator: `npm run sim -- scenario.json [--format csv|json] [--out FILE] [--every N]`,
 * the test-track lab: `npm run sim -- --test NAME|all [SETUP.json] [--format json|csv]`, and a
 * lesson's demonstration: `npm run sim -- --lesson ID [SETUP.json]`.
 *
 * Runs a scenario file on the same physics as the page and writes telemetry, or flies the
 * lab's standard manoeuvres (src/lab/) on a setup and writes their results beside theory. Bad
 * input exits with code 2 and one line naming the field, the value and the allowed range;
 * nothing is written then (the output file is written to a temporary name and renamed at the
 * end).
 */
import { closeSync, openSync, readFileSync, renameSync, rmSync, writeSync } from 'node:fs';
import { LAB_TESTS, LabError, type LabReport, labCsv, runAll, runTest } from '../lab/lab';
import { LESSONS } from '../lessons/catalogue';
import { runLesson } from '../lessons/run';
import {
  DEFAULT_DT_S,
  DEFAULT_PRESET,
  listParams,
  parseScenario,
  PRESETS,
  runScenario,
  type Scenario,
  ValidationError,
} from 'car-physics-engine';
import {
  describedChannels,
  type ParamSpec,
  paramDescription,
  presetNotes,
  presetParams,
} from 'car-physics-engine/schema';
import { type TelemetryFormat, TELEMETRY_FORMATS, TelemetryWriter } from '../sim/format';

const USAGE = `usage: npm run sim -- SCENARIO.json [--format csv|json] [--out FILE] [--every N]
       npm run sim -- --test NAME|all [SETUP.json] [--format json|csv] [--out FILE]
       npm run sim -- --lesson ID|all [SETUP.json] [--out FILE]
       npm run sim -- --list-params | --list-channels | --list-presets | --list-tests | --list-lessons

Runs a scenario file on the car model and writes its telemetry (CSV to stdout by default).
  --format csv|json   output format (default: csv, or json when --out ends in .json;
                      json for --test)
  --out FILE          write to FILE instead of stdout
  --every N           keep every N-th step (default 1; the first and last are always kept)
  --test NAME|all     fly a test-track manoeuvre (or all of them) on the scenario's preset,
                      params and dt (the default car at 1 ms without a file); writes results,
                      theory and series
  --lesson ID|all     play a lesson's demonstration on the scenario's preset and params (the
                      default car without a file): its prediction, its measurement and
                      whether they agree within its tolerance, as JSON
  --list-params       print every parameter: group.key, unit, default, range, description
  --list-channels     print every telemetry channel with its unit
  --list-presets      print the presets
  --list-tests        print the test-track manoeuvres
  --list-lessons      print the lessons
  --help              print this text`;

/** A problem with the command line or the scenario: exit code 2, no stack trace. */
class UsageError extends Error {}

interface Options {
  scenarioPath?: string;
  format?: TelemetryFormat;
  out?: string;
  every?: number;
  test?: string;
  lesson?: string;
  list?: 'params' | 'channels' | 'presets' | 'tests' | 'lessons';
  help: boolean;
}

function parseArgs(argv: string[]): Options {
  const o: Options = { help: false };
  const value = (i: number, flag: string): string => {
    const v = argv[i + 1];
    if (v === undefined || v.startsWith('--')) throw new UsageError(`${flag} needs a value`);
    return v;
  };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i]!;
    switch (a) {
      case '--format': {
        const v = value(i++, a);
        if (!(TELEMETRY_FORMATS as readonly string[]).includes(v)) {
          throw new UsageError(`--format: "${v}" is not allowed; expected csv or json`);
        }
        o.format = v as TelemetryFormat;
        break;
      }
      case '--out':
        o.out = value(i++, a);
        break;
      case '--every': {
        const v = value(i++, a);
        const n = Number(v);
        if (!/^\d+$/.test(v) || !Number.isSafeInteger(n) || n < 1) {
          throw new UsageError(`--every: "${v}" is not allowed; expected a whole number from 1 up`);
        }
        o.every = n;
        break;
      }
      case '--test':
        o.test = value(i++, a);
        break;
      case '--list-tests':
        o.list = 'tests';
        break;
      case '--lesson':
        o.lesson = value(i++, a);
        break;
      case '--list-lessons':
        o.list = 'lessons';
        break;
      case '--list-params':
        o.list = 'params';
        break;
      case '--list-channels':
        o.list = 'channels';
        break;
      case '--list-presets':
        o.list = 'presets';
        break;
      case '--help':
      case '-h':
        o.help = true;
        break;
      default:
        if (a.startsWith('-')) throw new UsageError(`unknown option ${a}`);
        if (o.scenarioPath !== undefined) throw new UsageError(`one scenario file only (got ${a})`);
        o.scenarioPath = a;
    }
  }
  return o;
}

function describeSpec(spec: ParamSpec): { default: string; range: string } {
  switch (spec.kind) {
    case 'number':
      return { default: String(spec.default), range: `${spec.min} to ${spec.max}` };
    case 'boolean':
      return { default: String(spec.default), range: 'true | false' };
    case 'choice':
      return {
        default: `"${spec.default}"`,
        range: spec.options.map((x) => `"${x}"`).join(' | '),
      };
    case 'list':
      return {
        default: JSON.stringify(spec.default),
        range: `${spec.minLength}–${spec.maxLength} values, each ${spec.min} to ${spec.max}`,
      };
    case 'curve':
      return {
        default: `${spec.default.length} points`,
        range: `${spec.minPoints}–${spec.maxPoints} [${spec.xUnit}, ${spec.yUnit}] points, ${spec.xUnit} ${spec.xMin} to ${spec.xMax} increasing, ${spec.yUnit} ${spec.yMin} to ${spec.yMax}`,
      };
  }
}

function table(rows: string[][]): string {
  const widths = rows[0]!.map((_, c) => Math.max(...rows.map((r) => r[c]!.length)));
  return rows
    .map((r) =>
      r
        .map((cell, c) => (c === r.length - 1 ? cell : cell.padEnd(widths[c]!)))
        .join('  ')
        .trimEnd(),
    )
    .join('\n');
}

function listText(what: 'params' | 'channels' | 'presets' | 'tests' | 'lessons'): string {
  if (what === 'lessons') {
    return table([
      ['lesson', 'chapter', 'title'],
      ...LESSONS.map((l) => [l.id, l.chapter, l.title]),
    ]);
  }
  if (what === 'tests') {
    return table([['test', 'description'], ...LAB_TESTS.map((t) => [t.name, t.description])]);
  }
  if (what === 'params') {
    const rows = [['parameter', 'unit', 'default', 'range', 'description']];
    for (const { group, key, spec } of listParams()) {
      const d = describeSpec(spec);
      rows.push([
        `${group}.${key}`,
        spec.unit || '-',
        d.default,
        d.range,
        paramDescription(group, key),
      ]);
    }
    return table(rows);
  }
  if (what === 'channels') {
    return table([
      ['channel', 'unit', 'description'],
      ...describedChannels().map((c) => [c.name, c.unit || '-', c.description]),
    ]);
  }
  return PRESETS.map((p) => {
    const notes = presetNotes(p.id);
    return `${p.id}\n  ${p.name}: ${notes.description}\n  source: ${notes.source}`;
  }).join('\n');
}

function readScenario(path: string): unknown {
  let text: string;
  try {
    text = readFileSync(path, 'utf8');
  } catch (e) {
    const code = (e as NodeJS.ErrnoException).code;
    throw new UsageError(
      code === 'ENOENT' ? `${path}: no such file` : `${path}: cannot read (${code ?? String(e)})`,
    );
  }
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new UsageError(`${path}: not valid JSON (${(e as Error).message.replace(/\s+/g, ' ')})`);
  }
}

/** Writes all of `text` to a file descriptor (stdout may be a pipe that takes part at a time). */
function writeAll(fd: number, text: string): void {
  const buf = Buffer.from(text, 'utf8');
  let off = 0;
  while (off < buf.length) {
    try {
      off += writeSync(fd, buf, off);
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code !== 'EAGAIN') throw e;
    }
  }
}

function main(argv: string[]): number {
  const o = parseArgs(argv);
  if (o.help) {
    writeAll(1, `${USAGE}\n`);
    return 0;
  }
  if (o.list) {
    writeAll(1, `${listText(o.list)}\n`);
    return 0;
  }
  if (o.test !== undefined && o.lesson !== undefined)
    throw new UsageError('--test and --lesson cannot be given together');
  if (o.test !== undefined) return labMain(o);
  if (o.lesson !== undefined) return lessonMain(o);
  if (o.scenarioPath === undefined) throw new UsageError('no scenario file given');
  const scenario = loadScenario(o.scenarioPath);
  const format: TelemetryFormat = o.format ?? (o.out?.endsWith('.json') ? 'json' : 'csv');
  const every = o.every ?? 1;
  writeOutput(o.out, (fd) => {
    const writer = new TelemetryWriter(format, (chunk) => writeAll(fd, chunk), {
      preset: scenario.presetId,
      dt: scenario.dtS,
      duration: scenario.durationS,
      every,
    });
    runScenario(scenario, every, (sample) => writer.write(sample));
    writer.end();
  });
  return 0;
}

/** Reads and checks a scenario file; its problems as UsageErrors naming the file. */
function loadScenario(path: string): Scenario {
  try {
    return parseScenario(readScenario(path));
  } catch (e) {
    if (e instanceof ValidationError) throw new UsageError(`${path}: ${e.message}`);
    throw e;
  }
}

/**
 * Writes through `write(fd)` to stdout, or to `out` by way of a temporary file renamed at the
 * end (removed if anything fails, so that a bad run leaves no file).
 */
function writeOutput(out: string | undefined, write: (fd: number) => void): void {
  const tmp = out === undefined ? undefined : `${out}.${process.pid}.tmp`;
  let fd = 1;
  if (tmp !== undefined) {
    try {
      fd = openSync(tmp, 'w');
    } catch (e) {
      throw new UsageError(`--out: cannot write ${out} (${(e as NodeJS.ErrnoException).code})`);
    }
  }
  try {
    write(fd);
    if (tmp !== undefined) {
      closeSync(fd);
      renameSync(tmp, out!);
    }
  } catch (e) {
    if (tmp !== undefined) rmSync(tmp, { force: true });
    throw e;
  }
}

/** `--test NAME|all [SETUP.json]`: flies the lab's manoeuvres and writes their reports. */
function labMain(o: Options): number {
  const name = o.test!;
  if (o.every !== undefined)
    throw new UsageError('--every applies to scenario runs, not to --test');
  const known = LAB_TESTS.map((t) => t.name as string);
  if (name !== 'all' && !known.includes(name)) {
    throw new UsageError(
      `--test: unknown test "${name}"; expected one of ${known.join(', ')} or all`,
    );
  }
  const scenario = o.scenarioPath === undefined ? undefined : loadScenario(o.scenarioPath);
  const setup = {
    presetId: scenario?.presetId ?? DEFAULT_PRESET,
    params: scenario?.params ?? presetParams(DEFAULT_PRESET),
    dtS: scenario?.dtS ?? DEFAULT_DT_S,
  };
  const format = o.format ?? (o.out?.endsWith('.csv') ? 'csv' : 'json');
  let reports: LabReport[];
  try {
    reports = name === 'all' ? runAll(setup) : [runTest(name, setup)];
  } catch (e) {
    if (e instanceof LabError) throw new UsageError(`--test ${e.message}`);
    throw e;
  }
  const text =
    format === 'csv'
      ? labCsv(reports)
      : `${JSON.stringify(name === 'all' ? reports : reports[0])}\n`;
  writeOutput(o.out, (fd) => writeAll(fd, text));
  return 0;
}

/** `--lesson ID|all`: the demonstration's prediction and measurement, as JSON. */
function lessonMain(o: Options): number {
  const id = o.lesson!;
  const lessons = id === 'all' ? LESSONS : LESSONS.filter((l) => l.id === id);
  if (lessons.length === 0) {
    throw new UsageError(
      `--lesson: unknown lesson "${id}"; expected one of ${LESSONS.map((l) => l.id).join(', ')} or all`,
    );
  }
  if (o.every !== undefined)
    throw new UsageError('--every applies to scenario runs, not to --lesson');
  if (o.format !== undefined && o.format !== 'json')
    throw new UsageError(`--format: a lesson's result is JSON; "${o.format}" is not allowed`);
  const scenario = o.scenarioPath === undefined ? undefined : loadScenario(o.scenarioPath);
  const preset = scenario?.presetId ?? DEFAULT_PRESET;
  const results = lessons.map((lesson) => ({
    preset,
    ...runLesson(
      lesson,
      preset,
      scenario?.params ?? presetParams(DEFAULT_PRESET),
      scenario?.dtS ?? DEFAULT_DT_S,
    ),
  }));
  const text = JSON.stringify(id === 'all' ? results : results[0]);
  writeOutput(o.out, (fd) => writeAll(fd, `${text}\n`));
  return 0;
}

try {
  process.exitCode = main(process.argv.slice(2));
} catch (e) {
  if (e instanceof UsageError || e instanceof ValidationError) {
    process.stderr.write(`sim: ${e.message}\n`);
    process.exitCode = 2;
  } else {
    throw e;
  }
}
