/**
 * The panel's editor of a list parameter (the gear ratios): one number per item, buttons to
 * add an item, remove the last one and reset the list to the preset.
 */
import type GUI from 'lil-gui';
import type { Controller, NumberController } from 'lil-gui';
import { type ListSpec, type ParamGroup, paramDescription } from 'car-physics-engine/schema';
import { sameValue, valueAt } from '../../setup/param-values';
import { type PanelHost, type Row, errorElement, rangeText, withUnit } from './panel-format';

export function buildListEditor(
  host: PanelHost,
  parent: GUI,
  group: ParamGroup,
  key: string,
  spec: ListSpec,
): void {
  const folder = parent.addFolder(withUnit(spec.label, spec.unit));
  folder.domElement.classList.add('cp-list');
  const name = `${group}.${key}`;
  const view: Record<string, number> = {};
  let built = -1;
  const error = errorElement(host.doc);
  const list = (): number[] => valueAt(host.params, group, key) as number[];
  const presetList = (): number[] => valueAt(host.presetParams, group, key) as number[];
  const item = spec.label.replace(/ ratios$/, '').replace(/s$/, '');
  let gearControls: NumberController[] = [];
  let buttons: Controller[] = [];

  const row: Row = {
    group,
    key,
    spec,
    name,
    element: folder.domElement,
    error,
    refresh: () => {
      const values = list();
      if (values.length !== built) rebuild();
      const preset = presetList();
      values.forEach((v, i) => {
        view[`g${i + 1}`] = v;
        const c = gearControls[i]!;
        c.updateDisplay();
        c.domElement.classList.toggle('cp-changed', v !== preset[i]);
      });
      const changed = !sameValue(values, preset);
      folder.domElement.classList.toggle('cp-changed', changed);
      folder.$title.title = host.tooltip(group, key, spec);
      buttons[2]?.disable(!changed);
    },
  };

  const rebuild = (): void => {
    for (const c of [...gearControls, ...buttons]) c.destroy();
    const values = list();
    gearControls = values.map((v, i) => {
      const k = `g${i + 1}`;
      view[k] = v;
      const c = folder
        .add(view, k, spec.min, spec.max, 0.01)
        .name(`${item} ${i + 1}`) as NumberController;
      c.domElement.dataset.index = String(i);
      c.domElement.title = `${item} ${i + 1}: ${paramDescription(group, key)} ${rangeText(spec)}`;
      const set = (x: number | string): boolean => {
        const next: unknown[] = [...list()];
        next[i] = x;
        return host.commit(row, next, `${item} ${i + 1} set to ${String(x)}`);
      };
      c.onChange((x: number) => {
        if (x !== list()[i]) set(x);
      });
      host.attachTypedEntry(c, () => list()[i]!, set);
      return c;
    });
    const actions = {
      add: () => {
        const cur = list();
        const last = cur[cur.length - 1] ?? 1;
        const nextValue = Math.max(spec.min, Math.round(last * 0.8 * 1000) / 1000);
        host.commit(row, [...cur, nextValue], `${item} ${cur.length + 1} added (${nextValue})`);
      },
      remove: () => {
        const cur = list();
        host.commit(row, cur.slice(0, -1), `${item} ${cur.length} removed: ${cur.length - 1} left`);
      },
      reset: () => host.resetRow(row),
    };
    buttons = [
      folder.add(actions, 'add').name(`+ add a ${item}`),
      folder.add(actions, 'remove').name(`− remove the top ${item}`),
      folder.add(actions, 'reset').name(`↺ reset ${spec.label} to the preset`),
    ];
    buttons[0]!.domElement.classList.add('cp-list-add');
    buttons[1]!.domElement.classList.add('cp-list-remove');
    buttons[2]!.domElement.classList.add('cp-list-reset');
    folder.$children.appendChild(error);
    built = values.length;
  };

  host.addRow(row);
}
