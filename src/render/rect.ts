/** Screen rectangles: what the HUD, the page's layout and the test hook measure in. */

/** A rectangle in CSS px. */
export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}
