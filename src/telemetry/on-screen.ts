/**
 * Which of some elements are on screen, from an IntersectionObserver (which also knows about
 * scrolled-away parts of a scrolling column). The telemetry's charts skip redrawing those that
 * are not: on a phone most of them are below the view, and on a desktop the telemetry column
 * shows about half of them at a time. Where there is no IntersectionObserver (a DOM test)
 * every element counts as on screen.
 */
export class OnScreen {
  private readonly off = new Set<Element>();
  private readonly observer: IntersectionObserver | null;

  /**
   * @param win the window whose IntersectionObserver to use
   * @param onShow called when an element comes on screen (to redraw it)
   */
  constructor(win: Window | null, onShow: () => void) {
    const IO = (win as (Window & { IntersectionObserver?: typeof IntersectionObserver }) | null)
      ?.IntersectionObserver;
    this.observer = IO
      ? new IO(
          (entries) => {
            let shown = false;
            for (const e of entries) {
              // Not `shown ||= …`: that would skip the delete of every entry after the first.
              if (e.isIntersecting) {
                if (this.off.delete(e.target)) shown = true;
              } else this.off.add(e.target);
            }
            if (shown) onShow();
          },
          // No margin: a chart just below the fold would be drawn for nothing; one scrolled
          // into sight is drawn as soon as it comes into sight (onShow).
          { rootMargin: '0px' },
        )
      : null;
  }

  /** Starts following `el`. */
  watch(el: Element): void {
    this.observer?.observe(el);
  }

  /** Whether `el` is on screen (or near it). */
  has(el: Element): boolean {
    return !this.off.has(el);
  }

  /** Stops following every element. */
  disconnect(): void {
    this.observer?.disconnect();
  }
}
