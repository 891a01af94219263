/**
 * A physics tree loaded from a folder, for benchmarks that time two builds of the step in one
 * process (bench/against.ts: another commit's physics; bench/feature-cost.ts: this tree with a
 * feature's code taken out). Every tree is loaded through the same loader as the bench itself
 * (tsx), so both sides are compiled alike, and each gets its own module instances (its own
 * scratch records), so the two never share feedback or state.
 *
 * The drives are the bench's: the controls as a table, so that timing the step does not time
 * the script's arithmetic.
 */
import { pathToFileURL } from 'node:url';
import { existsSync } from 'node:fs';
import { join } from 'node:path';

/** The controls the step reads (every commit's step has these four). */
export interface TreeControls {
  throttle: number;
  brake: number;
  steer: number;
  handbrake: number;
}

/** What a benchmark needs of a physics tree; the types are the tree's own, so kept loose. */
export interface PhysicsTree {
  /** The folder it came from. */
  readonly root: string;
  /** A car of preset `presetId` with `patch` applied to its parameters, stepped by `step`. */
  car(presetId: string, patch?: (params: Record<string, Record<string, unknown>>) => void): TreeCar;
}

/** One car of a tree: its state and a step function bound to its config. */
export interface TreeCar {
  step(controls: TreeControls, dtS: number): void;
  /** The state's x, to check that a run stayed finite. */
  readonly xM: number;
}

/** Where the physics is in this tree: the engine package's folder, under the repository. */
export const PHYSICS_DIR = ['packages', 'car-physics-engine', 'src', 'physics'] as const;

/**
 * Loads the physics of the tree at `root` (step, config, presets, state): in the engine
 * package's folder (PHYSICS_DIR), or in src/physics for a tree from before the package had one.
 */
export async function loadPhysicsTree(root: string): Promise<PhysicsTree> {
  const dir = existsSync(join(root, ...PHYSICS_DIR))
    ? join(root, ...PHYSICS_DIR)
    : join(root, 'src', 'physics');
  const at = (file: string) => pathToFileURL(join(dir, file)).href;
  const stepMod = (await import(at('step.ts'))) as {
    step: (s: unknown, c: TreeControls, cfg: unknown, dt: number) => void;
  };
  const configMod = (await import(at('config.ts'))) as { compileConfig: (p: unknown) => unknown };
  const presetsMod = (await import(at('presets.ts'))) as { presetParams: (id: string) => unknown };
  // createState lives in create-state.ts since the state's data module imports no behaviour;
  // older trees have it in state.ts.
  const stateFile = existsSync(join(dir, 'create-state.ts')) ? 'create-state.ts' : 'state.ts';
  const stateMod = (await import(at(stateFile))) as {
    createState: (cfg: unknown) => { xM: number };
  };
  const step = stepMod.step;
  return {
    root,
    car(presetId, patch) {
      const params = presetsMod.presetParams(presetId) as Record<string, Record<string, unknown>>;
      patch?.(params);
      const cfg = configMod.compileConfig(params);
      const s = stateMod.createState(cfg);
      return {
        step: (c, dt) => step(s, c, cfg, dt),
        get xM() {
          return s.xM;
        },
      };
    },
  };
}

/**
 * The bench's mixed drive at 1 kHz (bench/bench.ts, bench/history.ts): a 20 s cycle of launch,
 * corners, braking and coasting, the controls at step i.
 */
export function mixedDrive(i: number, c: TreeControls): void {
  const t = (i * 0.001) % 20;
  c.throttle = t < 5 ? 1 : t < 9 ? 0.4 : t < 12 ? 0 : t < 16 ? 0.6 : 0;
  c.brake = t >= 9 && t < 12 ? 0.8 : 0;
  c.steer = t < 5 ? 0 : t < 9 ? 0.25 : t < 12 ? 0 : t < 16 ? -0.3 : 0.1;
  c.handbrake = 0;
}

/** A script's controls for one cycle of `period` steps, as a table. */
export function controlTable(
  script: (i: number, c: TreeControls) => void,
  period: number,
): TreeControls[] {
  const out: TreeControls[] = [];
  for (let i = 0; i < period; i++) {
    const c: TreeControls = { throttle: 0, brake: 0, steer: 0, handbrake: 0 };
    script(i, c);
    out.push(c);
  }
  return out;
}

/** A car to time: its label and the car. */
export interface Contender {
  readonly label: string;
  readonly car: TreeCar;
}

/**
 * ns per step of each contender on the same controls, measured in alternating rounds (A, B,
 * A, B, …) and keeping each one's best round: other work on a shared machine only ever slows
 * a round down, and it slows both alike. Each car first runs `warmSteps` untimed steps.
 */
export function alternatingNsPerStep(
  contenders: readonly Contender[],
  controls: readonly TreeControls[],
  dtS: number,
  stepsPerRound: number,
  rounds: number,
  warmSteps = 200_000,
): number[] {
  const period = controls.length;
  const best = contenders.map(() => Infinity);
  const at = contenders.map(() => 0);
  contenders.forEach((k, j) => {
    for (let i = 0; i < warmSteps; i++) k.car.step(controls[i % period]!, dtS);
    at[j] = warmSteps;
  });
  for (let round = 0; round < rounds; round++) {
    contenders.forEach((k, j) => {
      const car = k.car;
      let i = at[j]!;
      const end = i + stepsPerRound;
      const t0 = process.hrtime.bigint();
      for (; i < end; i++) car.step(controls[i % period]!, dtS);
      const ns = Number(process.hrtime.bigint() - t0) / stepsPerRound;
      at[j] = end;
      if (ns < best[j]!) best[j] = ns;
    });
  }
  contenders.forEach((k) => {
    if (!Number.isFinite(k.car.xM)) throw new Error(`${k.label}: non-finite state in the bench`);
  });
  return best;
}

/** ns per step of one car on two trees, and the first's over the second's. */
export interface TreePair {
  nsA: number;
  nsB: number;
  ratio: number;
}

/**
 * The same car (preset `presetId`, `patch` applied) on trees `a` and `b`, on the same controls
 * in alternating rounds (`alternatingNsPerStep`): what every tree-against-tree row of the bench
 * measures.
 */
export function compareTrees(
  a: PhysicsTree,
  b: PhysicsTree,
  presetId: string,
  patch: ((params: Record<string, Record<string, unknown>>) => void) | undefined,
  controls: readonly TreeControls[],
  dtS: number,
  stepsPerRound: number,
  rounds: number,
): TreePair {
  const [nsA, nsB] = alternatingNsPerStep(
    [
      { label: a.root, car: a.car(presetId, patch) },
      { label: b.root, car: b.car(presetId, patch) },
    ],
    controls,
    dtS,
    stepsPerRound,
    rounds,
  );
  return { nsA: nsA!, nsB: nsB!, ratio: nsA! / nsB! };
}
