/**
 * The model folder's chapter chooser: the lecture's chapters one after another (each turns on
 * the switches of its chapter and every one before it), then the chapters beyond the lecture
 * (the friction circle, the Magic Formula tyre), and buttons to start from chapter 1, go back
 * one or on to the next.
 */
import type { FunctionController } from 'lil-gui';
import type GUI from 'lil-gui';
import type { CarParams } from 'car-physics-engine';
import { MODEL_CHAPTERS, type ModelChapter } from 'car-physics-engine/schema';
import type { PanelHost } from './panel-format';
import { valueAt } from '../../setup/param-values';

/** Every chapter the panel offers, in order: the lecture's, then the ones beyond it. */
export const PANEL_CHAPTERS: readonly ModelChapter[] = MODEL_CHAPTERS;

/** Index of the chapter whose switches `params` has exactly, or −1 (a custom mix). */
export function chapterIndex(params: Readonly<CarParams>): number {
  return PANEL_CHAPTERS.findIndex((ch) =>
    Object.entries(ch.model).every(([k, v]) => valueAt(params, 'model', k) === v),
  );
}

/** Builds the chapter chooser and its buttons at the top of the model folder. */
export function buildChapterControls(host: PanelHost, folder: GUI): void {
  const n = PANEL_CHAPTERS.length;
  const goTo = (i: number): void => {
    const ch = PANEL_CHAPTERS[i];
    if (!ch) return;
    const err = host.propose(
      { model: { ...ch.model } },
      `Chapter ${i + 1} of ${n}: ${ch.title}. ${ch.adds}`,
    );
    if (err) host.setStatus([`Refused: ${err.message}`], 'error');
  };

  const view = { chapter: 'custom' };
  const options: Record<string, string> = {};
  PANEL_CHAPTERS.forEach((ch, i) => (options[`${i + 1} · ${ch.title}`] = ch.id));
  options['— a custom mix of switches —'] = 'custom';
  const chooser = folder.add(view, 'chapter', options).name('lecture chapter');
  chooser.domElement.classList.add('cp-chapter');
  chooser.onChange((id: string) => {
    const i = PANEL_CHAPTERS.findIndex((ch) => ch.id === id);
    if (i >= 0) goTo(i);
    else refresh();
  });

  const actions = {
    first: () => goTo(0),
    previous: () => goTo(Math.max(0, chapterIndex(host.params) - 1)),
    next: () => goTo(chapterIndex(host.params) + 1),
  };
  const first = folder
    .add(actions, 'first')
    .name('« start from chapter 1: basic linear dynamics') as FunctionController;
  const prev = folder.add(actions, 'previous').name('◀ previous chapter') as FunctionController;
  const next = folder.add(actions, 'next') as FunctionController;
  for (const c of [first, prev, next]) c.domElement.classList.add('cp-chapter-button');

  const adds = host.doc.createElement('p');
  adds.className = 'cp-chapter-adds';
  next.domElement.after(adds);

  const refresh = (): void => {
    const i = chapterIndex(host.params);
    const ch = PANEL_CHAPTERS[i];
    view.chapter = ch ? ch.id : 'custom';
    chooser.updateDisplay();
    const after = PANEL_CHAPTERS[i + 1];
    next.name(
      after ? `next chapter ▶ ${i + 2} · ${after.title}` : 'next chapter ▶ (all chapters on)',
    );
    next.disable(after === undefined);
    next.domElement.title = after ? `Adds: ${after.adds}` : 'Every chapter is on.';
    prev.disable(i <= 0);
    first.disable(i === 0);
    adds.textContent = ch
      ? `Chapter ${i + 1} of ${n}: ${ch.adds}`
      : 'A custom mix of switches (no single chapter). “Start from chapter 1” builds the model up again.';
  };
  host.addRefresher(refresh);
}
