/**
 * Reading a recording file for the replay (docs/page.md#recording-a-drive): the text of a scenario
 * file (what "Save recording" and `npm run sim` write and read) checked with the scenario
 * parser (packages/car-physics-engine/src/sim/scenario.ts) and the setup rules the page applies to links and imports
 * (src/setup/setup-codec.ts), plus what a replay needs: a free drive (no test rig) on the page's
 * step. Every refusal names the field, the value and what is allowed; nothing is applied
 * here. Pure and DOM-free.
 */
import { DEFAULT_PRESET, parseScenario, type Scenario, ValidationError } from 'car-physics-engine';
import { show } from 'car-physics-engine/schema';
import { type SetupFile, decodeSetupObject, setupOf, setupToObject } from '../../setup/setup-codec';

/** A recording read and checked, ready for `app.loadRecording(scenario, file)`. */
export interface CheckedRecording {
  readonly scenario: Scenario;
  /** Its setup as a setup file (the preset and the changes from it). */
  readonly file: SetupFile;
  /** The file's name, for the messages. */
  readonly name: string;
}

/** A recording file read: the recording, or why not (one line naming the problem). */
export type RecordingRead =
  | { readonly ok: true; readonly recording: CheckedRecording }
  | { readonly ok: false; readonly message: string };

/** Largest file read, characters (an hour of steering at 1 kHz written out is far below). */
export const MAX_RECORDING_CHARS = 400_000_000;

/**
 * Reads a recording file's text `text` named `name`, for a page stepping at `pageDtS` (s).
 * Never throws.
 */
export function readRecording(text: string, name: string, pageDtS: number): RecordingRead {
  const no = (message: string): RecordingRead => ({ ok: false, message: `${name}: ${message}` });
  if (text.length > MAX_RECORDING_CHARS)
    return no(`${text.length} characters; at most ${MAX_RECORDING_CHARS} are read`);
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    const why = e instanceof Error ? e.message : 'unreadable';
    return no(`not valid JSON (${why.length > 80 ? `${why.slice(0, 77)}...` : why})`);
  }
  let sc: Scenario;
  try {
    sc = parseScenario(raw);
  } catch (e) {
    if (e instanceof ValidationError) return no(e.message);
    throw e;
  }
  if (sc.holdSpeed) {
    return no('test.holdSpeed: true is not allowed; expected false (a recording is a free drive)');
  }
  if (sc.dtS !== pageDtS) {
    return no(`dt: ${show(sc.dtS)} is not allowed; expected ${pageDtS} (the page's step, s)`);
  }
  // The setup as the page takes setups from links and files: any part it would leave out
  // refuses the file (a recording replays only on exactly its setup).
  const obj = raw as Record<string, unknown>;
  const decoded = decodeSetupObject(
    { preset: obj.preset ?? DEFAULT_PRESET, params: obj.params ?? {} },
    'recording',
  );
  const bad = decoded.ignored[0];
  if (bad) return no(bad.message);
  const file = setupToObject(setupOf(sc.presetId, sc.params));
  return { ok: true, recording: { scenario: sc, file, name } };
}

/** The line announcing a loaded recording: "Loaded drive.json: 12.3 s, preset corvette". */
export function loadedText(r: CheckedRecording): string {
  const n = Object.values(r.file.params).reduce((a, g) => a + Object.keys(g ?? {}).length, 0);
  const changes = n === 0 ? '' : `, ${n} parameter${n === 1 ? '' : 's'} changed`;
  return `Loaded ${r.name}: ${r.scenario.durationS.toFixed(1)} s, preset ${r.scenario.presetId}${changes}`;
}
