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

/**
 * Sets `node`'s text to `text` only if it differs: writing the same text still replaces the
 * text node, which costs the page a style, layout and paint pass (a live panel updates many
 * times a second).
 */
export function setText(node: Node, text: string): void {
  if (node.textContent !== text) node.textContent = text;
}
