/**
 * Creates an element with properties: `el(doc, 'button', { type: 'button', textContent: 'Go' })`.
 * `label` sets the accessible name (aria-label) and, if there is none, the tooltip.
 */
export function el<K extends keyof HTMLElementTagNameMap>(
  doc: Document,
  tag: K,
  props: Partial<HTMLElementTagNameMap[K]> & { label?: string } = {},
): HTMLElementTagNameMap[K] {
  const e = doc.createElement(tag);
  const { label, ...rest } = props;
  Object.assign(e, rest);
  if (label !== undefined) {
    e.setAttribute('aria-label', label);
    if (!e.title) e.title = label;
  }
  return e;
}
