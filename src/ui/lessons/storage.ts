// Where self-test answers are kept: this browser's localStorage, and nowhere else. Storage can be
// off (private windows, sandboxed iframes) or hold something unreadable; both are said, not hidden.

import { localStore } from '../local-storage';

/** A self-test's saved answers: the choice picked or the text typed, by item id. */
export interface SavedAnswers {
  readonly choices: Readonly<Record<string, number>>;
  readonly numbers: Readonly<Record<string, string>>;
  /** True once the reader has checked the answers, so the explanations show again on return. */
  readonly scored: boolean;
}

/** What loading found: the answers, or why there are none. */
export type Loaded =
  | { readonly ok: true; readonly answers: SavedAnswers | null }
  | { readonly ok: false; readonly message: string };

/** No answers yet. */
export const NO_ANSWERS: SavedAnswers = { choices: {}, numbers: {}, scored: false };
const UNAVAILABLE =
  'This browser does not let the page keep your answers, so they last until you leave it.';

/** The storage key of a part's self-test. */
export const storageKey = (part: string): string => `quaternions:self-test:${part}`;

const storage = localStore;

/** Reads the saved answers of a part (null when none are saved). */
export function loadAnswers(part: string): Loaded {
  const store = storage();
  let text: string | null;
  try {
    if (!store) return { ok: false, message: UNAVAILABLE };
    text = store.getItem(storageKey(part));
  } catch {
    return { ok: false, message: UNAVAILABLE };
  }
  if (text === null) return { ok: true, answers: null };
  try {
    const data = JSON.parse(text) as Partial<SavedAnswers>;
    const answers: SavedAnswers = {
      choices: typeof data.choices === 'object' && data.choices ? data.choices : {},
      numbers: typeof data.numbers === 'object' && data.numbers ? data.numbers : {},
      scored: data.scored === true,
    };
    return { ok: true, answers };
  } catch {
    return {
      ok: false,
      message: 'Your saved answers could not be read, so the test starts empty.',
    };
  }
}

/** Saves a part's answers; returns a message when they cannot be kept. */
export function saveAnswers(part: string, answers: SavedAnswers | null): string | null {
  try {
    const store = storage();
    if (!store) return UNAVAILABLE;
    if (answers === null) store.removeItem(storageKey(part));
    else store.setItem(storageKey(part), JSON.stringify(answers));
    return null;
  } catch {
    return UNAVAILABLE;
  }
}
