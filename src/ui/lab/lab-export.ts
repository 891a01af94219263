/**
 * The lab's results as files: CSV (the lab's `labCsv`, one row per test and setup, with the
 * setup's name in a first column) and JSON (the reports as the CLI prints them, each with the
 * setup's name added as `setup`).
 */
import { labCsv } from '../../lab/lab';
import type { LabColumn } from './lab-table';

const csvText = (s: string): string => (/[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s);

/** CSV of every report: `setup`, then labCsv's columns (test, preset, skipped, results, theory). */
export function labExportCsv(columns: readonly LabColumn[]): string {
  const reports = columns.flatMap((c) => c.reports);
  const names = columns.flatMap((c) => c.reports.map(() => c.label));
  const lines = labCsv(reports).trimEnd().split('\n');
  const out = lines.map((line, i) => `${i === 0 ? 'setup' : csvText(names[i - 1] ?? '')},${line}`);
  return `${out.join('\n')}\n`;
}

/**
 * JSON of every report, `{ setup, test, preset, params, results, theory, series, skipped? }`
 * (the CLI's format: the trajectory kept for watching a run is left out).
 */
export function labExportJson(columns: readonly LabColumn[]): string {
  const all = columns.flatMap((c) =>
    c.reports.map((r) => {
      const out: Record<string, unknown> = { setup: c.label, ...r };
      delete out.trajectory;
      return out;
    }),
  );
  return `${JSON.stringify(all, null, 2)}\n`;
}
