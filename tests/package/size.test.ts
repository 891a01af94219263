/**
 * What a game bundles (issue 23): a program that imports only `createCar` from the engine's main
 * entry gets the model and its numbers, none of the schema's, channels' or presets' texts, which
 * live in the `/schema` subpath. Bundled here with the installed esbuild (what size-limit uses,
 * .size-limit.json) from the entries' source, minified and tree-shaken as a game's bundler would;
 * the sizes themselves are checked by `npm run size` in CI.
 */
import { build } from 'esbuild';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { PARAM_DESCRIPTIONS } from '../../packages/car-physics-engine/src/physics/schema-text';
import { CHANNEL_DESCRIPTIONS } from '../../packages/car-physics-engine/src/physics/channel-text';
import { PRESET_NOTES } from '../../packages/car-physics-engine/src/physics/preset-text';
import { MODEL_CHAPTERS } from '../../packages/car-physics-engine/src/physics/presets';

const ENGINE = resolve(
  dirname(fileURLToPath(import.meta.url)),
  '../../packages/car-physics-engine',
);
const entry = (name: string) => resolve(ENGINE, 'src/engine', `${name}.ts`);

async function bundle(code: string): Promise<string> {
  const out = await build({
    stdin: { contents: code, resolveDir: ENGINE, loader: 'js' },
    bundle: true,
    minify: true,
    format: 'esm',
    write: false,
    logLevel: 'silent',
  });
  // Minified JSON-like strings keep their characters; compare on the decoded text.
  return out.outputFiles[0]!.text;
}

/** Every text the main entry must leave out: the parameters', channels', presets', chapters'. */
const TEXTS = [
  ...Object.values(PARAM_DESCRIPTIONS).flatMap((g) => Object.values(g) as string[]),
  // A wheel's channel text is built from its axle's words and the wheel's name (`what, FL`).
  ...Object.values(CHANNEL_DESCRIPTIONS).map((t) => t.replace(/, (FL|FR|RL|RR)$/, '')),
  ...Object.values(PRESET_NOTES).flatMap((n) => [n.description, n.source]),
  ...MODEL_CHAPTERS.map((c) => c.adds),
];

/** The distinct texts found whole in a bundle. */
function found(js: string): string[] {
  // esbuild writes non-ASCII as \xXX or \uXXXX escapes and escapes quotes; read them back.
  const decoded = js
    .replace(/\\(?:u([0-9a-fA-F]{4})|x([0-9a-fA-F]{2}))/g, (_, u?: string, x?: string) =>
      String.fromCharCode(parseInt(u ?? x!, 16)),
    )
    .replace(/\\(["'`\\])/g, '$1');
  return [...new Set(TEXTS)].filter((t) => decoded.includes(t));
}

describe('a game that only steps a car', () => {
  let carOnly = '';
  let withSchema = '';
  beforeAll(async () => {
    const drive = `const car = createCar({ preset: 'hatchback' });
      car.step(0.01, { throttle: 1, brake: 0, steer: 0, handbrake: 0 });
      console.log(car.state.xM);`;
    carOnly = await bundle(`import { createCar } from ${JSON.stringify(entry('index'))};
      ${drive}`);
    withSchema = await bundle(`import { createCar } from ${JSON.stringify(entry('index'))};
      import { paramDescription, describedChannels, presetNotes, MODEL_CHAPTERS } from ${JSON.stringify(entry('schema'))};
      ${drive}
      console.log(paramDescription('chassis', 'massKg'), describedChannels(), presetNotes('corvette'), MODEL_CHAPTERS);`);
  }, 60_000);

  it('bundles none of the descriptions', () => {
    expect(new Set(TEXTS).size).toBeGreaterThan(110);
    expect(found(carOnly)).toEqual([]);
    // The model itself is there: the step's friction circle and the presets' numbers.
    expect(carOnly).toContain('frontTorqueShare');
    expect(carOnly).toContain('hatchback');
  });

  it('gets every one of them from car-physics-engine/schema', () => {
    expect(found(withSchema)).toEqual([...new Set(TEXTS)]);
    expect(withSchema.length).toBeGreaterThan(carOnly.length + 10_000);
  });
});
