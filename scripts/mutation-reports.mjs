// Mutation scores per file and per folder, and the committed incremental files, from Stryker's
// per-file runs (issue 26, docs/tests.md#mutation-testing). Each file is measured alone, with an
// incremental file of its own (reports/mutation/<name>.json, reports/mutation-sim-lab/<name>.json);
// this script reads them all and, for each source file, keeps the result whose recorded source
// is the file as it is now (a result of an older version is left out and named). It prints
// the score of each file and folder, (killed + timed out) / (killed + timed out + survived +
// no coverage), with the ignored mutants (marked equivalent in the source) counted apart, and
// with --write merges the current results into the incremental files the two npm scripts
// use (stryker.config.json's and stryker.sim-lab.config.json's incrementalFile), so that
// `npm run test:mutation` reruns only what changed since.
// Usage: node scripts/mutation-reports.mjs [--write] [--markdown] [--from]   (--from: which report
// each file's result is read from)
import { existsSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');

const SETS = [
  {
    name: 'physics',
    dir: 'reports/mutation',
    config: 'stryker.config.json',
    folders: ['packages/car-physics-engine/src/physics'],
  },
  {
    name: 'sim/lab',
    dir: 'reports/mutation-sim-lab',
    config: 'stryker.sim-lab.config.json',
    folders: ['packages/car-physics-engine/src/sim', 'src/sim', 'src/lab'],
  },
];

const read = (p) => JSON.parse(readFileSync(join(root, p), 'utf8'));

/** Every report of a set, newest first: its per-file incremental files and the committed one. */
function reportsOf(set) {
  const names = readdirSync(join(root, set.dir)).filter(
    (n) => n.endsWith('.json') && n !== 'mutation.json',
  );
  const paths = names.map((n) => join(set.dir, n));
  const committed = read(set.config).incrementalFile;
  if (existsSync(join(root, committed))) paths.push(committed);
  // Newest first: a file's latest run is its record.
  return paths
    .map((p) => ({ path: p, mtime: statSync(join(root, p)).mtimeMs }))
    .sort((a, b) => b.mtime - a.mtime)
    .map(({ path }) => ({ path, report: read(path) }));
}

/**
 * Whether a run mutated this file itself (its config's mutate list names it, or a glob of its
 * folder): a run seeded from another's incremental file carries that file's older results too.
 */
function mutatedIn(report, file) {
  const list = report.config?.mutate ?? [];
  const dir = file.slice(0, file.lastIndexOf('/'));
  return list.some((m) => m === file || m === `${dir}/*.ts` || m === `${dir}/**/*.ts`);
}

/** A test's key across runs: its file and its full name (ids are per run). */
const testKey = (file, name) => `${file}\u0000${name}`;

function merge(set) {
  const reports = reportsOf(set);
  const files = {};
  const stale = [];
  const chosenFrom = new Map();
  for (const { path, report } of reports) {
    for (const [file, entry] of Object.entries(report.files ?? {})) {
      if (!set.folders.some((f) => file.startsWith(`${f}/`))) continue;
      const abs = join(root, file);
      if (!existsSync(abs)) continue;
      const current = readFileSync(abs, 'utf8');
      if (entry.source !== current) {
        stale.push(`${file} in ${path}`);
        continue;
      }
      // The newest run that mutated this file at its current source wins, else the newest
      // report that holds it.
      const own = mutatedIn(report, file);
      if (!files[file] || (own && !files[file].own)) {
        files[file] = { entry, report, own };
        chosenFrom.set(file, path);
      }
    }
  }
  // Tests: one id per (file, name) over all chosen reports; a test file's entry from the
  // first report that has it.
  const ids = new Map();
  const testFiles = {};
  const idOf = (report, id) => {
    const t = report.__tests.get(id);
    if (!t) return undefined;
    const key = testKey(t.file, t.name);
    if (!ids.has(key)) {
      const nid = String(ids.size);
      ids.set(key, nid);
      testFiles[t.file] ??= { source: t.source, tests: [] };
      testFiles[t.file].tests.push({
        id: nid,
        name: t.name,
        ...(t.location ? { location: t.location } : {}),
      });
    }
    return ids.get(key);
  };
  for (const { report } of reports) {
    report.__tests = new Map();
    for (const [file, tf] of Object.entries(report.testFiles ?? {})) {
      for (const t of tf.tests) {
        report.__tests.set(t.id, { file, name: t.name, location: t.location, source: tf.source });
      }
    }
  }
  const outFiles = {};
  let mid = 0;
  for (const [file, { entry, report }] of Object.entries(files).sort()) {
    outFiles[file] = {
      ...entry,
      mutants: entry.mutants.map((m) => {
        const out = { ...m, id: String(mid++) };
        for (const k of ['coveredBy', 'killedBy']) {
          if (m[k]) out[k] = m[k].map((id) => idOf(report, id)).filter((x) => x !== undefined);
        }
        return out;
      }),
    };
  }
  const base =
    reports.find((r) => r.path === read(set.config).incrementalFile)?.report ?? reports[0]?.report;
  const merged = { ...(base ?? { schemaVersion: '1.0', thresholds: { high: 80, low: 60 } }) };
  delete merged.__tests;
  merged.files = outFiles;
  merged.testFiles = testFiles;
  return { merged, stale, chosenFrom };
}

/** Counts of one file's mutants by status. */
function counts(entry) {
  const c = { Killed: 0, Timeout: 0, Survived: 0, NoCoverage: 0, Ignored: 0, other: 0 };
  for (const m of entry.mutants) {
    if (m.status in c) c[m.status]++;
    else c.other++;
  }
  return c;
}

const score = (c) => {
  const valid = c.Killed + c.Timeout + c.Survived + c.NoCoverage;
  return valid === 0 ? NaN : (100 * (c.Killed + c.Timeout)) / valid;
};

function sum(list) {
  const t = { Killed: 0, Timeout: 0, Survived: 0, NoCoverage: 0, Ignored: 0, other: 0 };
  for (const c of list) for (const k of Object.keys(t)) t[k] += c[k];
  return t;
}

/** A folder's .ts files, less those its config leaves out (`!path` in its mutate list). */
function tsFiles(dir, set) {
  const out = new Set(
    (read(set.config).mutate ?? []).filter((m) => m.startsWith('!')).map((m) => m.slice(1)),
  );
  return readdirSync(join(root, dir))
    .filter((n) => n.endsWith('.ts'))
    .map((n) => `${dir}/${n}`)
    .filter((f) => !out.has(f));
}

function main() {
  const write = process.argv.includes('--write');
  const md = process.argv.includes('--markdown');
  for (const set of SETS) {
    const { merged, stale, chosenFrom } = merge(set);
    console.log(`\n## ${set.name}\n`);
    const row = (name, c) =>
      md
        ? `| ${name} | ${score(c).toFixed(2)} % | ${c.Killed} | ${c.Timeout} | ${c.Survived} | ${c.NoCoverage} | ${c.Ignored} |`
        : `${name.padEnd(60)} ${score(c).toFixed(2).padStart(6)} %  K ${c.Killed} T ${c.Timeout} S ${c.Survived} N ${c.NoCoverage} I ${c.Ignored}`;
    if (md)
      console.log(
        '| file | score | K | T | S | N | I |\n| --- | --- | --- | --- | --- | --- | --- |',
      );
    for (const folder of set.folders) {
      const per = [];
      for (const file of tsFiles(folder, set).sort()) {
        const e = merged.files[file];
        if (!e) continue;
        const c = counts(e);
        per.push(c);
        const from = process.argv.includes('--from') ? `  (${chosenFrom.get(file)})` : '';
        console.log(row(file.slice(folder.length + 1), c) + from);
      }
      const missing = tsFiles(folder, set).filter((f) => !merged.files[f]);
      console.log(row(`**${folder}** (${per.length} files)`, sum(per)));
      if (missing.length > 0) {
        console.log(
          `  not measured at their current source: ${missing.map((f) => f.slice(folder.length + 1)).join(', ')}`,
        );
      }
    }
    if (stale.length > 0) console.log(`  results of older sources, left out: ${stale.length}`);
    if (write) {
      const out = read(set.config).incrementalFile;
      writeFileSync(join(root, out), JSON.stringify(merged));
      console.log(
        `  written: ${out} (${Object.keys(merged.files).length} files, from ${new Set(chosenFrom.values()).size} reports)`,
      );
    }
  }
}

main();
