/**
 * The engine package's types as a TypeScript game sees them: a project that installs the packed
 * tarball and uses its API compiles with `skipLibCheck: false` under moduleResolution bundler,
 * node16 and nodenext (the declarations' own imports must resolve under each).
 */
import { execFileSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { ROOT, packEngine, projectWith } from './helpers';

let project = '';

const GAME = `import { createCar, CHANNELS, lerpPose, createPose, poseOf, type Controls } from 'car-physics-engine';
import { listParams } from 'car-physics-engine/schema';
const car = createCar({ preset: 'corvette', params: { tyres: { frictionCoefficient: 1.1 } } });
const c: Controls = { throttle: 1, brake: 0, steer: 0.1, handbrake: 0 };
const prev = poseOf(car.state, createPose());
car.step(0.001, c);
car.setWheelGrip(0, 0.5);
car.applyImpulse(100, 0, car.state.xM, car.state.yM);
const pose = lerpPose(prev, car.state, 0.5, createPose());
const row = new Float64Array(CHANNELS.length);
car.sample(row);
const snap: Float64Array = car.snapshot();
car.restore(snap);
const locked: number = car.events.wheelLocked;
const n: number = listParams().length;
export const out = [pose.xM, row[0], locked, n];
`;

beforeAll(() => {
  // Packed once for every package test file (./helpers.ts): pack:engine empties the dist folder.
  project = projectWith(packEngine(), 'a-ts-game');
  writeFileSync(join(project, 'game.ts'), GAME);
}, 180_000);

describe('the package’s types', () => {
  it.each([
    ['bundler', 'ESNext'],
    ['node16', 'Node16'],
    ['nodenext', 'NodeNext'],
  ])(
    'compile under moduleResolution %s with skipLibCheck false',
    (resolution, module) => {
      const config = {
        compilerOptions: {
          target: 'ES2022',
          module,
          moduleResolution: resolution,
          strict: true,
          skipLibCheck: false,
          noEmit: true,
          lib: ['ES2023'],
          types: [],
        },
        files: ['game.ts'],
      };
      writeFileSync(join(project, `tsconfig.${resolution}.json`), JSON.stringify(config));
      let output = '';
      try {
        execFileSync(join(ROOT, 'node_modules/.bin/tsc'), ['-p', `tsconfig.${resolution}.json`], {
          cwd: project,
          encoding: 'utf8',
        });
      } catch (e) {
        output = String((e as { stdout?: string }).stdout ?? e);
      }
      expect(output).toBe('');
    },
    60_000,
  );
});
