/**
 * The engine as a game developer gets it: `npm run pack:engine` builds and packs
 * packages/car-physics-engine, the tarball installs into an empty project with no network, and a
 * Node script with no DOM drives a car from it by the package's name, its schema subpath too.
 * The package's car gives the same rows as the sandbox's own physics.
 */
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { createCar } from '../../packages/car-physics-engine/src/engine/car';
import { CHANNEL_COUNT } from '../../packages/car-physics-engine/src/physics/channels';
import { ROOT as root, packEngine, projectWith, simEnd } from './helpers';

let tarball = '';
let project = '';

beforeAll(() => {
  tarball = packEngine();
  project = projectWith(tarball, 'a-game');
}, 180_000);

describe('the car-physics-engine package', () => {
  it('packs with an exports map, side-effect free, types bundled', () => {
    expect(tarball).toMatch(/car-physics-engine-\d+\.\d+\.\d+\.tgz$/);
    const pkg = JSON.parse(
      readFileSync(join(project, 'node_modules/car-physics-engine/package.json'), 'utf8'),
    );
    expect(pkg.sideEffects).toBe(false);
    expect(Object.keys(pkg.exports)).toEqual(['.', './schema', './model', './package.json']);
    for (const entry of ['.', './schema', './model']) {
      const e = pkg.exports[entry];
      expect(
        readFileSync(join(project, 'node_modules/car-physics-engine', e.types), 'utf8'),
      ).toMatch(/export/);
      expect(
        readFileSync(join(project, 'node_modules/car-physics-engine', e.import), 'utf8'),
      ).toMatch(/export/);
    }
  });

  it('examples/engine-node.mjs (≤ 20 lines) ends the scenario where npm run sim does, bit for bit', () => {
    const example = readFileSync(join(root, 'examples/engine-node.mjs'), 'utf8');
    expect(example.trimEnd().split('\n').length).toBeLessThanOrEqual(20);
    writeFileSync(join(project, 'engine-node.mjs'), example);
    const scenario = join(root, 'examples/launch.json');
    const got = JSON.parse(
      execFileSync(process.execPath, ['engine-node.mjs', scenario], {
        cwd: project,
        encoding: 'utf8',
      }),
    );
    expect(got).toEqual(simEnd(scenario));
    expect(Math.abs(got.x)).toBeGreaterThan(10);
  });

  it('drives a car in Node by its name, the same rows as the sandbox', () => {
    const script = `
      import { createCar, CHANNELS } from 'car-physics-engine';
      import { listParams } from 'car-physics-engine/schema';
      if (typeof globalThis.document !== 'undefined') throw new Error('a DOM');
      const car = createCar({ preset: 'hatchback', params: { model: { tyre: 'magicFormula' } } });
      const other = createCar();
      const row = new Float64Array(CHANNELS.length);
      for (let i = 0; i < 3000; i++) {
        car.step(0.001, { throttle: 1, brake: 0, steer: i > 1500 ? 0.4 : 0, handbrake: 0 });
        other.step(0.001, { throttle: 0.5, brake: 0, steer: -1, handbrake: 1 });
      }
      car.sample(row);
      console.log(JSON.stringify({ row: Array.from(row), params: listParams().length }));`;
    writeFileSync(join(project, 'drive.mjs'), script);
    const out = JSON.parse(
      execFileSync(process.execPath, ['drive.mjs'], { cwd: project, encoding: 'utf8' }),
    );
    const mine = createCar({ preset: 'hatchback', params: { model: { tyre: 'magicFormula' } } });
    for (let i = 0; i < 3000; i++)
      mine.step(0.001, { throttle: 1, brake: 0, steer: i > 1500 ? 0.4 : 0, handbrake: 0 });
    const row = new Float64Array(CHANNEL_COUNT);
    mine.sample(row);
    expect(out.row).toEqual(Array.from(row));
    expect(out.params).toBeGreaterThan(50);
  });
});
