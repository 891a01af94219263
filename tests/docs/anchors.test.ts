/**
 * Code comments and the docs cite the docs by path and anchor (`docs/model.md#determinism`):
 * every cited page and every cited anchor exists, and every relative link of the README and the
 * docs leads to a file that exists (issue 25: the README is a front door, the details in docs/).
 * An anchor is a heading's GitHub slug: lower case, punctuation dropped, spaces as hyphens.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, normalize, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(import.meta.dirname, '../..');
const tracked = execFileSync('git', ['ls-files'], { cwd: ROOT, encoding: 'utf8' })
  .trim()
  .split('\n')
  .filter((f) => /\.(ts|mts|mjs|js|md|json|html)$/.test(f) && existsSync(join(ROOT, f)));

/** GitHub's anchor for a heading's text. */
function slug(heading: string): string {
  return heading
    .trim()
    .toLowerCase()
    .replace(/[^\p{L}\p{N}\s_-]/gu, '')
    .replace(/\s/g, '-');
}

const anchorsCache = new Map<string, Set<string>>();
function anchorsOf(file: string): Set<string> {
  let a = anchorsCache.get(file);
  if (!a) {
    const text = readFileSync(join(ROOT, file), 'utf8').replace(/```[\s\S]*?```/g, '');
    a = new Set([...text.matchAll(/^#{1,6} (.+)$/gm)].map((m) => slug(m[1]!)));
    anchorsCache.set(file, a);
  }
  return a;
}

describe('the docs’ paths and anchors', () => {
  it('exist wherever a file cites docs/… .md#…', () => {
    const broken: string[] = [];
    let cited = 0;
    for (const f of tracked) {
      if (f === 'CHANGELOG.md') continue; // history: it may name pages as they were
      const text = readFileSync(join(ROOT, f), 'utf8');
      for (const m of text.matchAll(/(?<![\w./-])docs\/([\w-]+\.md)(?:#([\w-]+))?/g)) {
        cited++;
        const page = `docs/${m[1]}`;
        if (!existsSync(join(ROOT, page))) broken.push(`${f}: ${m[0]} (no such page)`);
        else if (m[2] && !anchorsOf(page).has(m[2])) broken.push(`${f}: ${m[0]} (no such heading)`);
      }
    }
    expect(broken).toEqual([]);
    expect(cited).toBeGreaterThan(50);
  });

  it('every relative link of the README and the docs leads to a file, and to its heading', () => {
    const broken: string[] = [];
    for (const f of tracked.filter((t) => t === 'README.md' || /^docs\/[\w-]+\.md$/.test(t))) {
      const text = readFileSync(join(ROOT, f), 'utf8');
      for (const m of text.matchAll(/\]\(([^)\s]+)\)/g)) {
        const target = m[1]!;
        if (/^[a-z]+:/.test(target)) continue;
        const [path, anchor] = target.split('#') as [string, string | undefined];
        const file = path === '' ? f : normalize(join(dirname(f), path));
        if (!existsSync(join(ROOT, file))) broken.push(`${f}: ${target} (no such file)`);
        else if (anchor && file.endsWith('.md') && !anchorsOf(file).has(anchor))
          broken.push(`${f}: ${target} (no such heading)`);
      }
    }
    expect(broken).toEqual([]);
  });

  it('code cites the docs, not sections of the README that moved there', () => {
    const old: string[] = [];
    for (const f of tracked.filter((t) => !t.endsWith('.md') && !t.startsWith('reports/'))) {
      const text = readFileSync(join(ROOT, f), 'utf8');
      for (const m of text.matchAll(/README[,:]? ["“]?[A-Z][\w -]+/g)) old.push(`${f}: ${m[0]}`);
    }
    expect(old).toEqual([]);
  });

  it('the README stays a front door', () => {
    expect(
      readFileSync(join(ROOT, 'README.md'), 'utf8').trimEnd().split('\n').length,
    ).toBeLessThanOrEqual(200);
  });
});
