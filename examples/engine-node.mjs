// A game's first drive with car-physics-engine (npm install the tarball `npm run pack:engine`
// prints): the Corvette through a scenario file, 10 s at 1 ms, and where it ends up.
// node engine-node.mjs [SCENARIO.json]  → {"x":…,"y":…,"heading":…}, the same bits as
// `npm run sim -- SCENARIO.json` gives in its last row.
import { readFileSync } from 'node:fs';
import { CHANNELS, parseScenario, runScenario } from 'car-physics-engine';

const path = process.argv[2] ?? new URL('./launch.json', import.meta.url);
const scenario = parseScenario(JSON.parse(readFileSync(path, 'utf8')));
let last = new Float64Array(CHANNELS.length);
runScenario(scenario, 1, (row) => last.set(row));
const at = (name) => last[CHANNELS.findIndex((c) => c.name === name)];
console.log(JSON.stringify({ x: at('x'), y: at('y'), heading: at('heading') }));
