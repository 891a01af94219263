/**
 * The sandbox's own way to the engine package: its three entries (`car-physics-engine`, `/schema`,
 * `/model`) resolved to their source files, for Vite and Vitest (tsconfig.json's `paths` does the
 * same for TypeScript and tsx). A game installs the package and gets the built files its
 * package.json's exports name; tests/package/entries.test.ts checks that the three lists agree.
 * Not part of the package (its `files` ship only dist/).
 */
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = dirname(fileURLToPath(import.meta.url));

/** Each entry's specifier and its source file, relative to the package folder. */
export const SOURCE_ENTRIES = JSON.parse(
  readFileSync(resolve(HERE, 'source-entries.json'), 'utf8'),
) as Record<string, string>;

/** Vite's `resolve.alias` for the entries: exact specifiers only, so a deep import fails. */
export function engineAliases(): { find: RegExp; replacement: string }[] {
  return Object.entries(SOURCE_ENTRIES).map(([spec, file]) => ({
    find: new RegExp(`^${spec.replace(/[/.]/g, '\\$&')}$`),
    replacement: resolve(HERE, file),
  }));
}
