/**
 * The JSDoc above every parameter of the schema (schema-body.ts, schema-powertrain.ts,
 * schema-control.ts), read with the TypeScript parser: what TypeDoc shows game developers.
 * Shared by tests/docs/schema-jsdoc.test.ts and tests/physics/schema-mutation.test.ts.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import ts from 'typescript';

const DIR = join(import.meta.dirname, '../../packages/car-physics-engine/src/physics');
/** The schema files whose `*_GROUPS` objects hold the parameters. */
export const SCHEMA_FILES = ['schema-body.ts', 'schema-powertrain.ts', 'schema-control.ts'];

/** One documented entry: its file, group, key and JSDoc text (whitespace collapsed). */
export interface Documented {
  file: string;
  group: string;
  key: string;
  doc: string;
}

export const squash = (s: string): string => s.replace(/\s+/g, ' ').trim();

/** The object literal under `as const`, `satisfies` and parentheses. */
function objectOf(e: ts.Expression | undefined): ts.ObjectLiteralExpression | undefined {
  let n = e;
  while (
    n &&
    (ts.isAsExpression(n) || ts.isSatisfiesExpression(n) || ts.isParenthesizedExpression(n))
  )
    n = n.expression;
  return n && ts.isObjectLiteralExpression(n) ? n : undefined;
}

function jsDocOf(node: ts.Node): string {
  return squash(
    ts
      .getJSDocCommentsAndTags(node)
      .filter(ts.isJSDoc)
      .map((d) => ts.getTextOfJSDocComment(d.comment) ?? '')
      .join(' '),
  );
}

/** Every entry of every `*_GROUPS` object in the schema files, in the files' order. */
export function documentedEntries(): Documented[] {
  const out: Documented[] = [];
  for (const file of SCHEMA_FILES) {
    const src = ts.createSourceFile(
      file,
      readFileSync(join(DIR, file), 'utf8'),
      ts.ScriptTarget.Latest,
      true,
    );
    for (const stmt of src.statements) {
      if (!ts.isVariableStatement(stmt)) continue;
      for (const decl of stmt.declarationList.declarations) {
        const groups = objectOf(decl.initializer);
        if (!groups || !ts.isIdentifier(decl.name) || !decl.name.text.endsWith('_GROUPS')) continue;
        for (const g of groups.properties) {
          if (!ts.isPropertyAssignment(g) || !ts.isIdentifier(g.name)) continue;
          const entries = objectOf(g.initializer);
          if (!entries) continue;
          for (const e of entries.properties) {
            if (!ts.isPropertyAssignment(e) || !ts.isIdentifier(e.name)) continue;
            out.push({ file, group: g.name.text, key: e.name.text, doc: jsDocOf(e) });
          }
        }
      }
    }
  }
  return out;
}
