/**
 * The panel's setup folder: the preset chooser, "reset to preset" with the list of changes,
 * and the setup file's export and import (the scenario format's `preset` and `params`).
 */
import type GUI from 'lil-gui';
import { PRESETS } from 'car-physics-engine';
import { findPreset, presetNotes } from 'car-physics-engine/schema';
import { downloadText } from '../../telemetry/download';
import type { PanelHost } from './panel-format';
import {
  type DecodedSetup,
  MAX_JSON_CHARS,
  type Setup,
  changedPaths,
  decodeSetupJson,
  encodeSetupJson,
} from '../../setup/setup-codec';

/** "preset “Corvette C5” with 2 changes". */
export function describeSetup(setup: Setup): string {
  const name = findPreset(setup.presetId)?.name ?? setup.presetId;
  const n = changedPaths(setup).length;
  return `preset “${name}” with ${n} change${n === 1 ? '' : 's'}`;
}

/** Loads preset `id`, every parameter reset to it; `verb` starts the status line. */
export function loadPreset(host: PanelHost, id: string, verb: string): void {
  const preset = findPreset(id);
  if (!preset) return;
  const n = changedPaths(host.store.setup).length;
  const lost = n === 0 ? '' : ` (${n} change${n === 1 ? '' : 's'} dropped)`;
  host.store.apply(
    { kind: 'preset', presetId: id },
    'panel',
    `${verb} “${preset.name}”: every parameter reset to it${lost}.`,
  );
}

/**
 * Imports a setup file's text. A file that is not a setup at all (not JSON, not an object,
 * no "preset" or "params") changes nothing and says, in one line, what was wrong; otherwise
 * the setup applies and the parts left out are listed.
 */
export function importSetupText(host: PanelHost, text: string, fileName: string): DecodedSetup {
  const decoded = decodeSetupJson(text, fileName);
  if (decoded.unreadable !== undefined) {
    host.setStatus([`Not imported: ${decoded.unreadable}. The setup is unchanged.`], 'error');
    return decoded;
  }
  host.store.apply(
    { kind: 'setup', setup: decoded.setup, ignored: decoded.ignored },
    'import',
    `Imported ${fileName}: ${describeSetup(decoded.setup)}`,
  );
  return decoded;
}

/** Builds the setup folder; `saveFile` saves an exported file (default: a download). */
export function buildSetupFolder(
  host: PanelHost,
  saveFile: ((fileName: string, text: string) => void) | undefined,
  root: HTMLElement,
): GUI {
  const folder = host.gui.addFolder('Setup: presets and sharing');
  folder.domElement.classList.add('cp-setup');
  const view = { preset: host.presetId };
  const options: Record<string, string> = {};
  for (const p of PRESETS) options[p.name] = p.id;
  const chooser = folder.add(view, 'preset', options).name('preset');
  chooser.domElement.classList.add('cp-preset');
  chooser.onChange((id: string) => loadPreset(host, id, 'Preset'));

  const fileInput = host.doc.createElement('input');
  fileInput.type = 'file';
  fileInput.accept = '.json,application/json';
  fileInput.hidden = true;
  fileInput.className = 'cp-file';
  fileInput.addEventListener('change', () => {
    const file = fileInput.files?.[0];
    fileInput.value = '';
    if (!file) return;
    // A UTF-8 character is at most 4 bytes; refuse before reading a huge file at all.
    if (file.size > MAX_JSON_CHARS * 4) {
      host.setStatus(
        [
          `Not imported: ${file.name} is ${file.size} bytes; a setup file is at most ${MAX_JSON_CHARS} characters.`,
        ],
        'error',
      );
      return;
    }
    file.text().then(
      (text) => importSetupText(host, text, file.name),
      () => host.setStatus([`Could not read ${file.name}.`], 'error'),
    );
  });
  root.appendChild(fileInput);

  const actions = {
    reset: () => {
      if (changedPaths(host.store.setup).length === 0) {
        host.setStatus(['Nothing to reset: every parameter has the preset’s value.'], 'info');
      } else loadPreset(host, host.presetId, 'Reset to preset');
    },
    exportFile: () => {
      const name = `car-setup-${host.presetId}.json`;
      const text = encodeSetupJson(host.store.setup);
      try {
        (saveFile ?? ((n: string, t: string) => downloadText(host.doc, n, t, 'application/json')))(
          name,
          text,
        );
        host.setStatus([`Exported ${name}: ${describeSetup(host.store.setup)}.`], 'info');
      } catch (e) {
        host.setStatus(
          [`Could not export: ${e instanceof Error ? e.message : String(e)}`],
          'error',
        );
      }
    },
    importFile: () => fileInput.click(),
  };
  const reset = folder.add(actions, 'reset').name('↺ reset to preset');
  reset.domElement.classList.add('cp-reset-preset');

  const changes = host.doc.createElement('p');
  changes.className = 'cp-changes';
  reset.domElement.after(changes);

  folder
    .add(actions, 'exportFile')
    .name('↓ export setup (JSON file)')
    .domElement.classList.add('cp-export');
  folder
    .add(actions, 'importFile')
    .name('↑ import setup (JSON file)…')
    .domElement.classList.add('cp-import');

  host.addRefresher(() => {
    view.preset = host.presetId;
    chooser.updateDisplay();
    const preset = findPreset(host.presetId);
    const notes = preset ? presetNotes(preset.id) : null;
    chooser.domElement.title = notes ? `${notes.description}\n\nSource: ${notes.source}` : '';
    const paths = changedPaths(host.store.setup);
    const labels = paths.map((p) => host.labelOf(p));
    changes.textContent =
      paths.length === 0
        ? 'No changes from the preset.'
        : `${paths.length} change${paths.length === 1 ? '' : 's'} from the preset: ${labels.join(', ')}.`;
    reset.disable(paths.length === 0);
  });
  return folder;
}
