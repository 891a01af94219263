/**
 * Which lessons the learner has done (docs/lessons.md), kept in local storage under one key as
 * a small versioned JSON value: `{ "format": "car-sandbox-lessons", "version": 1, "done":
 * ["basic", …] }`. Storage that cannot be read or written (blocked, private mode, full) falls
 * back to memory without a word to the console: the page goes on, and `storageOk` is false so
 * that the panel can say that progress lasts only until the page closes. A stored value that
 * does not check out is read as nothing done; ids it names that are not lessons are dropped.
 */

/** Local storage's two calls (handed in, so that tests can replace them). */
export interface ProgressStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

/** The storage key of the lessons done. */
export const LESSON_PROGRESS_KEY = 'car-sandbox-lessons';

const FORMAT = 'car-sandbox-lessons';
const VERSION = 1;

/** The lessons done, in memory and (when it works) in local storage. */
export class LessonProgress {
  private readonly done = new Set<string>();
  private ok: boolean;

  /**
   * @param storage local storage, or null where there is none
   * @param known the lesson ids; a stored id not among them is dropped
   * @param key the storage key (default LESSON_PROGRESS_KEY)
   */
  constructor(
    private readonly storage: ProgressStorage | null,
    known: readonly string[],
    private readonly key = LESSON_PROGRESS_KEY,
  ) {
    this.ok = storage !== null;
    let text: string | null = null;
    try {
      text = storage ? storage.getItem(key) : null;
    } catch {
      this.ok = false;
    }
    for (const id of parseDone(text)) if (known.includes(id)) this.done.add(id);
  }

  /** Whether lesson `id` is done. */
  isDone(id: string): boolean {
    return this.done.has(id);
  }

  /** The ids done, in the order they were done. */
  get ids(): readonly string[] {
    return [...this.done];
  }

  /**
   * Marks lesson `id` done and writes the set to storage. Returns whether storage took it (false:
   * it is kept in memory only; `storageOk` says so from then on).
   */
  markDone(id: string): boolean {
    this.done.add(id);
    try {
      if (!this.storage) return false;
      this.storage.setItem(
        this.key,
        JSON.stringify({ format: FORMAT, version: VERSION, done: [...this.done] }),
      );
      this.ok = true;
    } catch {
      this.ok = false;
    }
    return this.ok;
  }

  /** Whether storage worked the last time it was used (false: progress lasts until the page closes). */
  get storageOk(): boolean {
    return this.ok;
  }
}

/** The ids of a stored value; none for a value that is missing or does not check out. */
function parseDone(text: string | null): string[] {
  if (text === null || text.length > 10_000) return [];
  try {
    const v: unknown = JSON.parse(text);
    if (typeof v !== 'object' || v === null) return [];
    const o = v as { format?: unknown; version?: unknown; done?: unknown };
    if (o.format !== FORMAT || o.version !== VERSION || !Array.isArray(o.done)) return [];
    return o.done.filter((x): x is string => typeof x === 'string');
  } catch {
    return [];
  }
}
