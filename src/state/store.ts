// The one small typed store: get, set, subscribe → unsubscribe. Changes made in one task are
// batched: subscribers hear once, with the latest value, when the scheduled flush runs.

/** A listener: the new state and the state the previous notification carried. */
export type Listener<T> = (state: Readonly<T>, previous: Readonly<T>) => void;

/** A patch: some fields, or a function of the current state that returns some fields. */
export type Patch<T> = Partial<T> | ((state: Readonly<T>) => Partial<T>);

/** Runs `flush` later: the default is the end of the current task (a microtask). */
export type Schedule = (flush: () => void) => void;

/** A typed store of one plain object. */
export interface Store<T extends object> {
  /** The current state (the latest set, even before subscribers heard of it). */
  get(): Readonly<T>;
  /** Merges the patch into the state; fields that keep their value (Object.is) change nothing. */
  set(patch: Patch<T>): void;
  /** Calls `listener` after each batch of changes; returns the function that unsubscribes it. */
  subscribe(listener: Listener<T>): () => void;
  /** Delivers a pending batch now (for tests and for a frame that must not wait). */
  flush(): void;
}

/** True when a and b hold the same value (Object.is) in every field. */
function sameFields<T extends object>(a: T, b: T): boolean {
  if (a === b) return true;
  const keys = Object.keys(a) as (keyof T)[];
  return keys.length === Object.keys(b).length && keys.every((k) => Object.is(a[k], b[k]));
}

const microtask: Schedule = (flush) => queueMicrotask(flush);

/** Creates a store holding `initial`; `schedule` decides when a batch is delivered. */
export function createStore<T extends object>(
  initial: T,
  schedule: Schedule = microtask,
): Store<T> {
  let state: Readonly<T> = { ...initial };
  let notified: Readonly<T> = state;
  let pending = false;
  const listeners = new Set<Listener<T>>();

  function flush(): void {
    if (!pending) return;
    pending = false;
    if (sameFields(state, notified)) {
      state = notified; // a change undone within the batch is no change
      return;
    }
    const previous = notified;
    notified = state;
    for (const listener of [...listeners]) listener(state, previous);
  }

  return {
    get: () => state,
    set(patch) {
      const fields = typeof patch === 'function' ? patch(state) : patch;
      let changed = false;
      for (const key of Object.keys(fields) as (keyof T)[]) {
        if (!Object.is(fields[key], state[key])) changed = true;
      }
      if (!changed) return;
      state = { ...state, ...fields };
      if (pending) return;
      pending = true;
      schedule(flush);
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => {
        listeners.delete(listener);
      };
    },
    flush,
  };
}
