/**
 * Caps the window's `devicePixelRatio` at MAX_PIXEL_RATIO while uPlot's module is evaluated
 * (./uplot.ts imports this first, then uPlot, then calls `restorePixelRatio`). uPlot 1.6
 * reads the ratio once, then, and sizes every chart's canvas by it; it has no option for it
 * (its main branch has `pxRatio` for 1.7). Nothing else runs in between: module evaluation
 * is synchronous.
 */
import { MAX_PIXEL_RATIO } from '../render/canvas-fit';

const win: Window | undefined = typeof window === 'undefined' ? undefined : window;
// Window's attributes are own properties of the global object (WebIDL [Global]).
const own = win ? Object.getOwnPropertyDescriptor(win, 'devicePixelRatio') : undefined;
let capped = false;
if (win && win.devicePixelRatio > MAX_PIXEL_RATIO) {
  Object.defineProperty(win, 'devicePixelRatio', {
    configurable: true,
    get: () => MAX_PIXEL_RATIO,
  });
  capped = true;
}

/** Puts the window's own `devicePixelRatio` back (once; later calls do nothing). */
export function restorePixelRatio(): void {
  if (!capped || !win) return;
  capped = false;
  if (own) Object.defineProperty(win, 'devicePixelRatio', own);
  else delete (win as { devicePixelRatio?: number }).devicePixelRatio;
}
