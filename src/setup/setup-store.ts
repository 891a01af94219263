/**
 * The setup store: the one owner of the page's setup, the preset and the parameters.
 *
 *     panel, keys (T), links, imports, the hook ──patch + cause──► SetupStore
 *     SetupStore ──change──► App (recompiles the car), telemetry (markers, tyre curves),
 *                            panel (shows it), persistence (address + local storage)
 *
 * Nobody else keeps a setup of their own: a view reads `store.params` and redraws when told.
 * A patch is validated against the whole set before anything changes; a refused patch
 * throws the validator's `ValidationError` and changes nothing. Subscribers run in the order
 * they subscribed, each once per accepted change; what one of them has to say about the
 * change (the App: "the car was in 6th gear, which no longer exists") is added to the
 * change's `replies`, which the subscribers after it (the panel) can show. A change that
 * leaves every parameter and the preset as they were is still announced (a reset to the
 * preset the user is on says so), but with `changed` empty.
 */
import { type CarParams, listParams, type ParamPatch } from 'car-physics-engine';
import { applyPatch, cloneParams, parseParamPatch, presetParams } from 'car-physics-engine/schema';
import { sameValue, valueAt } from './param-values';
import { type DecodedSetup, type IgnoredPart, type Setup, setupOf } from './setup-core';

/** Who asked for a change. */
export type SetupCause = 'start' | 'panel' | 'keys' | 'link' | 'import' | 'hook' | 'recording';

/** What a change asks for. */
export type SetupPatch =
  /** Some parameters to new values (checked against the whole set). */
  | { readonly kind: 'params'; readonly patch: ParamPatch }
  /** A preset, every parameter reset to it. */
  | { readonly kind: 'preset'; readonly presetId: string }
  /**
   * A whole setup (a link, an imported file), as a decoder produced it; `ignored` lists what
   * the decoder left out, for the subscribers to show.
   */
  | { readonly kind: 'setup'; readonly setup: Setup; readonly ignored?: readonly IgnoredPart[] };

/** A line a subscriber has to say about a change. */
export interface SetupReply {
  readonly text: string;
  /** 'note': the change applied, adapted; 'error': a subscriber could not apply it. */
  readonly kind: 'note' | 'error';
}

/** An accepted change, as every subscriber sees it. */
export interface SetupChange {
  readonly cause: SetupCause;
  /** One line saying what changed, for the user. */
  readonly note: string;
  readonly presetId: string;
  /** The new parameters (the store's own object: read, do not mutate). */
  readonly params: Readonly<CarParams>;
  /** The parameters before the change. */
  readonly previous: Readonly<CarParams>;
  /** The dotted names (`chassis.massKg`) of the parameters whose value changed, schema order. */
  readonly changed: readonly string[];
  /** Whether the preset changed. */
  readonly presetChanged: boolean;
  /** Parts of the input that a decoder left out (links, imports), one line each. */
  readonly ignored: readonly IgnoredPart[];
  /** What the subscribers so far had to say (filled in as they run). */
  readonly replies: SetupReply[];
}

/** A subscriber: returns a note when it had to adapt the change (or nothing). */
export type SetupListener = (change: SetupChange) => string | null | undefined | void;

/** The setup of the page. Create one per page (later: one per car). */
export class SetupStore {
  private presetIdValue: string;
  private paramsValue: CarParams;
  private presetValues: CarParams;
  private versionValue = 0;
  private readonly listeners: SetupListener[] = [];

  /** Starts from a decoded setup (the link's, the stored one) or, by default, a preset. */
  constructor(start: DecodedSetup | { readonly presetId: string }) {
    if ('setup' in start) {
      this.presetIdValue = start.setup.presetId;
      this.paramsValue = cloneParams(start.params);
    } else {
      this.presetIdValue = start.presetId;
      this.paramsValue = presetParams(start.presetId);
    }
    this.presetValues = presetParams(this.presetIdValue);
  }

  /** Id of the preset the setup is based on. */
  get presetId(): string {
    return this.presetIdValue;
  }

  /** The current parameters (the store's own object: read, do not mutate). */
  get params(): Readonly<CarParams> {
    return this.paramsValue;
  }

  /** The preset's own parameters (what "reset to the preset" goes back to). */
  get presetParams(): Readonly<CarParams> {
    return this.presetValues;
  }

  /** The setup: the preset and the changes from it. */
  get setup(): Setup {
    return setupOf(this.presetIdValue, this.paramsValue);
  }

  /** Bumped on every accepted change. */
  get version(): number {
    return this.versionValue;
  }

  /**
   * Applies `patch` for `cause`, described by `note`, and tells every subscriber. Throws the
   * validator's ValidationError (and changes nothing) when the result would not be a valid
   * parameter set; an unknown preset throws too. Returns the change as the subscribers saw it.
   */
  apply(patch: SetupPatch, cause: SetupCause, note: string): SetupChange {
    let presetId = this.presetIdValue;
    let next: CarParams;
    let ignored: readonly IgnoredPart[] = [];
    switch (patch.kind) {
      case 'params':
        next = applyPatch(this.paramsValue, parseParamPatch(patch.patch, 'params'), 'params');
        break;
      case 'preset':
        next = presetParams(patch.presetId);
        presetId = patch.presetId;
        break;
      case 'setup':
        next = applyPatch(
          presetParams(patch.setup.presetId),
          parseParamPatch(patch.setup.changes, 'params'),
          'params',
        );
        presetId = patch.setup.presetId;
        ignored = patch.ignored ?? [];
        break;
    }
    const previous = this.paramsValue;
    const presetChanged = presetId !== this.presetIdValue;
    this.paramsValue = next;
    if (presetChanged) {
      this.presetIdValue = presetId;
      this.presetValues = presetParams(presetId);
    }
    this.versionValue++;
    const change: SetupChange = {
      cause,
      note,
      presetId,
      params: next,
      previous,
      changed: changedNames(previous, next),
      presetChanged,
      ignored,
      replies: [],
    };
    for (const fn of this.listeners.slice()) {
      try {
        const reply = fn(change);
        if (typeof reply === 'string' && reply !== '')
          change.replies.push({ text: reply, kind: 'note' });
      } catch (e) {
        const why = e instanceof Error ? e.message : String(e);
        change.replies.push({ text: `The app could not apply the change: ${why}`, kind: 'error' });
      }
    }
    return change;
  }

  /** Subscribes to every accepted change (after those subscribed before); returns the unsubscribe function. */
  subscribe(fn: SetupListener): () => void {
    this.listeners.push(fn);
    return () => {
      const i = this.listeners.indexOf(fn);
      if (i >= 0) this.listeners.splice(i, 1);
    };
  }
}

/** The dotted names of the parameters that differ between `a` and `b`, in schema order. */
export function changedNames(a: Readonly<CarParams>, b: Readonly<CarParams>): string[] {
  const out: string[] = [];
  for (const { group, key } of listParams()) {
    if (!sameValue(valueAt(a, group, key), valueAt(b, group, key))) out.push(`${group}.${key}`);
  }
  return out;
}
