/**
 * What each feature beyond the lecture costs the step while it is switched off.
 *
 * Each such feature reaches the step through one flag of the working record (x.mfTyre,
 * x.relax, x.aids, x.axleDiff, x.centreDiff, x.spinning and x.clutchOn; step-context.ts). For
 * each feature this copies the engine package's physics (packages/car-physics-engine/src/physics) into a
 * temporary folder (as src/physics, the layout bench/physics-tree.ts also reads) and writes `false` in place of
 * every read of its flags (and drops the lines that set them), so that the compiler removes
 * the feature's code: the step as if the feature had never been written. The default car,
 * with every feature off, then runs on this tree's step and on the stripped one in alternating
 * rounds (bench/physics-tree.ts). The ratio full / stripped is the feature's cost while off
 * (1.00: nothing; the target is ≤ 1.02). Code of a feature outside its flags' branches is in
 * both trees and is not counted here.
 *
 * `detMathCost` times the step against a copy whose det-math.ts (the deterministic atan, atan2,
 * sin, cos and hypot) is the engine's own `Math`: what determinism costs the step.
 */
import { cpSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import {
  compareTrees,
  controlTable,
  loadPhysicsTree,
  PHYSICS_DIR,
  type TreeControls,
} from './physics-tree';

/** Each feature and the working record's flags that gate its code. */
export const FEATURE_FLAGS: readonly { feature: string; flags: readonly string[] }[] = [
  { feature: 'Magic Formula tyre', flags: ['mfTyre'] },
  { feature: 'relaxation length', flags: ['relax'] },
  { feature: "driver's aids", flags: ['aids'] },
  { feature: 'axle differentials', flags: ['axleDiff'] },
  { feature: 'centre differential', flags: ['centreDiff', 'centreHeld'] },
  { feature: 'engine inertia and clutch', flags: ['spinning', 'clutchOn'] },
];

/**
 * `source` with every read of `x.<flag>` replaced by `false` and every statement that sets
 * it removed. Throws if the flag does not occur (a renamed flag must not pass silently).
 */
export function stripFlag(source: string, flag: string): string {
  const set = new RegExp(`^\\s*x\\.${flag} = [^;]*;\\s*$`, 'gm');
  const read = new RegExp(`\\bx\\.${flag}\\b(?!\\s*=[^=])`, 'g');
  return source.replace(set, '').replace(read, 'false');
}

/** One row: the feature, ns per step of the full and the stripped step, full / stripped. */
export interface FeatureCostRow {
  feature: string;
  nsFull: number;
  nsStripped: number;
  ratio: number;
}

/**
 * Times the default car's step (every feature off) against the step with each feature's code
 * taken out, on `script`.
 */
export async function featureCosts(
  script: (i: number, c: TreeControls) => void,
  dtS: number,
  stepsPerRound: number,
  rounds: number,
  presetId = 'corvette',
): Promise<FeatureCostRow[]> {
  const repo = resolve(import.meta.dirname, '..');
  const full = await loadPhysicsTree(repo);
  const controls = controlTable(script, 20_000);
  const rows: FeatureCostRow[] = [];
  for (const { feature, flags } of FEATURE_FLAGS) {
    const dir = mkdtempSync(join(tmpdir(), 'bench-feature-'));
    try {
      const physics = join(dir, 'src', 'physics');
      cpSync(join(repo, ...PHYSICS_DIR), physics, { recursive: true });
      // The tree's package.json makes its .ts files ES modules, as in the repo.
      cpSync(join(repo, 'package.json'), join(dir, 'package.json'));
      const seen = new Set<string>();
      for (const file of readdirSync(physics)) {
        if (!file.endsWith('.ts')) continue;
        const path = join(physics, file);
        let text = readFileSync(path, 'utf8');
        for (const flag of flags) {
          const next = stripFlag(text, flag);
          if (next !== text) seen.add(flag);
          text = next;
        }
        writeFileSync(path, text);
      }
      for (const flag of flags) {
        if (!seen.has(flag))
          throw new Error(`feature cost: no x.${flag} in packages/car-physics-engine/src/physics`);
      }
      const stripped = await loadPhysicsTree(dir);
      const t = compareTrees(
        full,
        stripped,
        presetId,
        undefined,
        controls,
        dtS,
        stepsPerRound,
        rounds,
      );
      rows.push({ feature, nsFull: t.nsA, nsStripped: t.nsB, ratio: t.ratio });
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }
  return rows;
}

/** det-math.ts's interface backed by the engine's `Math` (for `detMathCost` only). */
const MATH_DET = `
const IO = new Float64Array(2);
export const DET_IO = IO;
export function sinIO() { IO[0] = Math.sin(IO[0]); }
export function cosIO() { IO[0] = Math.cos(IO[0]); }
export function sinCosIO() { const x = IO[0]; IO[0] = Math.sin(x); IO[1] = Math.cos(x); }
export function atanIO() { IO[0] = Math.atan(IO[0]); }
export function atan2IO() { IO[0] = Math.atan2(IO[0], IO[1]); }
export const sin = Math.sin;
export const cos = Math.cos;
export const atan = Math.atan;
export const atan2 = Math.atan2;
export const hypot = Math.hypot;
`;

/** One row of `detMathCost`: the car, ns per step with det-math and with `Math`, their ratio. */
export interface DetMathRow {
  car: string;
  nsDet: number;
  nsMath: number;
  ratio: number;
}

/**
 * The step with det-math.ts against the same step on the engine's `Math`, on `script`, for the
 * default car and for the Magic Formula tyre with a relaxation length (the most trig per step).
 */
export async function detMathCost(
  script: (i: number, c: TreeControls) => void,
  dtS: number,
  stepsPerRound: number,
  rounds: number,
): Promise<DetMathRow[]> {
  const repo = resolve(import.meta.dirname, '..');
  const dir = mkdtempSync(join(tmpdir(), 'bench-det-math-'));
  try {
    cpSync(join(repo, ...PHYSICS_DIR), join(dir, 'src', 'physics'), { recursive: true });
    cpSync(join(repo, 'package.json'), join(dir, 'package.json'));
    writeFileSync(join(dir, 'src', 'physics', 'det-math.ts'), MATH_DET);
    const det = await loadPhysicsTree(repo);
    const math = await loadPhysicsTree(dir);
    const controls = controlTable(script, 20_000);
    const cars: { car: string; patch?: (p: Record<string, Record<string, unknown>>) => void }[] = [
      { car: 'default car' },
      {
        car: 'Magic Formula tyre, relaxation 0.3 m',
        patch: (p) => {
          p.model!.tyre = 'magicFormula';
          p.tyres!.relaxationLengthM = 0.3;
        },
      },
    ];
    return cars.map(({ car, patch }) => {
      const t = compareTrees(det, math, 'corvette', patch, controls, dtS, stepsPerRound, rounds);
      return { car, nsDet: t.nsA, nsMath: t.nsB, ratio: t.ratio };
    });
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}
