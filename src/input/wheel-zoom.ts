/**
 * The mouse wheel (or a touchpad's two-finger scroll) over the view zooms it: one notch
 * (100 px of deltaY, or 3 lines) by e^0.15 ≈ 1.16.
 */

/** What the wheel zooms (the renderer's camera). */
export interface Zoomable {
  /** Multiplies the zoom by `factor`. */
  zoomBy(factor: number): void;
}

/** Zooms `target` on wheel events over `el`; returns the function that detaches it. */
export function attachWheelZoom(el: HTMLElement, target: Zoomable): () => void {
  const onWheel = (e: WheelEvent): void => {
    e.preventDefault();
    const dy = e.deltaMode === 1 ? e.deltaY * 33 : e.deltaY;
    target.zoomBy(Math.exp(-dy * 0.0015));
  };
  el.addEventListener('wheel', onWheel, { passive: false });
  return () => el.removeEventListener('wheel', onWheel);
}
