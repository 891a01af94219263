/**
 * TeX to HTML for the equation inspector, with KaTeX (https://katex.org), loaded with the panel
 * the first time the inspector opens (./inspector.ts imports ./inspector-panel dynamically; the
 * driving page never loads KaTeX, its stylesheet or its fonts before that).
 *
 * KaTeX takes about a millisecond for one of the inspector's longer lines, and a moment has some
 * ninety formulas and three hundred symbols. The symbols and the formulas of parameters repeat
 * from moment to moment: the HTML is kept per TeX string (the most recent `capacity`), so only
 * what changed is typeset again. A TeX error is shown in place (throwOnError false), never thrown.
 */
import katex from 'katex';
import 'katex/dist/katex.min.css';

/** Options of a typesetter. */
export interface TypesetOptions {
  /** TeX strings whose HTML is kept, most recent first. Default 800. Range [1, 10 000]. */
  capacity?: number;
}

/** Cached KaTeX rendering. */
export class Typesetter {
  private readonly cache = new Map<string, string>();
  private readonly capacity: number;
  private renders = 0;

  constructor(options: TypesetOptions = {}) {
    this.capacity = Math.min(10_000, Math.max(1, Math.floor(options.capacity ?? 800)));
  }

  /**
   * The HTML of `tex` (KaTeX's HTML and MathML), typeset as a display formula (`display` true,
   * centred on its own line) or inline (a symbol in a sentence).
   */
  html(tex: string, display: boolean): string {
    const key = display ? `D${tex}` : `I${tex}`;
    const hit = this.cache.get(key);
    if (hit !== undefined) {
      // Most recent last: a Map iterates in insertion order, so the oldest goes first.
      this.cache.delete(key);
      this.cache.set(key, hit);
      return hit;
    }
    this.renders++;
    const out = katex.renderToString(tex, {
      displayMode: display,
      throwOnError: false,
      output: 'htmlAndMathml',
    });
    this.cache.set(key, out);
    if (this.cache.size > this.capacity) {
      const oldest = this.cache.keys().next().value;
      if (oldest !== undefined) this.cache.delete(oldest);
    }
    return out;
  }

  /** How many strings KaTeX typeset so far (the others came from the cache). */
  get renderCount(): number {
    return this.renders;
  }
}
