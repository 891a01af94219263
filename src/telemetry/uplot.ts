/**
 * uPlot, its canvases drawn at most MAX_PIXEL_RATIO device pixels per CSS pixel, like the
 * driving view (../render/canvas-fit.ts): on a 3× phone a chart's canvas at 3× is 2.25
 * times the pixels of 2×, and each update's copy of it to the compositor was most of the
 * phone's dropped frames at 4× CPU throttling (`npm run bench:browser`). Every file takes
 * uPlot from here, never from 'uplot' (eslint's no-restricted-imports), so that the cap is
 * in place when uPlot's module is evaluated. When a uPlot release takes `pxRatio` as an
 * option, pass it instead and delete this file and ./uplot-ratio-cap.ts.
 */
import { restorePixelRatio } from './uplot-ratio-cap';
// eslint-disable-next-line @typescript-eslint/no-restricted-imports -- the one place uPlot is loaded
import uPlot from 'uplot';

restorePixelRatio();

export default uPlot;
