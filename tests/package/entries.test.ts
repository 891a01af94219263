/**
 * The sandbox imports the engine by name from its source (tsconfig.json `paths`, Vite's and
 * Vitest's aliases from packages/car-physics-engine/source-alias.ts); a game gets the built
 * files the package's exports map names. The three lists must name the same entries, each
 * source file the one the build turns into the export's file.
 */
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import { SOURCE_ENTRIES } from '../../packages/car-physics-engine/source-alias';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const ENGINE = resolve(ROOT, 'packages/car-physics-engine');
const json = (p: string) => JSON.parse(readFileSync(p, 'utf8')) as Record<string, unknown>;

describe('the engine package’s entries', () => {
  const exportsMap = json(resolve(ENGINE, 'package.json')).exports as Record<
    string,
    string | { types: string; import: string }
  >;
  const specs = Object.keys(exportsMap)
    .filter((k) => k !== './package.json')
    .map((k) => (k === '.' ? 'car-physics-engine' : `car-physics-engine/${k.slice(2)}`));

  it('the exports map, the source aliases and tsconfig name the same three', () => {
    expect(specs).toEqual([
      'car-physics-engine',
      'car-physics-engine/schema',
      'car-physics-engine/model',
    ]);
    expect(Object.keys(SOURCE_ENTRIES)).toEqual(specs);
    const tsconfig = ts.readConfigFile(resolve(ROOT, 'tsconfig.json'), ts.sys.readFile).config as {
      compilerOptions: { paths: Record<string, string[]> };
    };
    const paths = tsconfig.compilerOptions.paths;
    expect(Object.keys(paths)).toEqual(specs);
    for (const s of specs) {
      expect(resolve(ROOT, paths[s]![0]!), s).toBe(resolve(ENGINE, SOURCE_ENTRIES[s]!));
    }
  });

  it('each source entry builds into the file its export names', () => {
    for (const s of specs) {
      const key = s === 'car-physics-engine' ? '.' : `./${s.split('/')[1]}`;
      const target = exportsMap[key] as { types: string; import: string };
      const name = SOURCE_ENTRIES[s]!.replace(/^src\/engine\//, '').replace(/\.ts$/, '');
      expect(target.import, s).toBe(`./dist/${name}.js`);
      expect(target.types, s).toBe(`./dist/types/engine/${name}.d.ts`);
    }
  });
});
