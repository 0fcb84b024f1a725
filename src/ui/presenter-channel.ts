// Presenter mode and its speaker notes (?present=notes, a second window) keep in step through one
// BroadcastChannel of this origin: the deck says where it is; the notes ask it to move.

/** The channel's name: every window of the explainer on this origin hears it. */
export const PRESENTER_CHANNEL = 'quaternions:presenter';

/** A move the notes window asks the deck for (the keys a clicker sends, pressed there). */
export type PresenterCommand = 'next' | 'previous' | 'first' | 'last';

/** What goes over the channel. */
export type PresenterMessage =
  /** The deck: the section on screen, its place ("#<derivation>-<step>" while stepping) and the bar's "Slide 6/76 · step 3/9". */
  | {
      readonly kind: 'place';
      readonly section: string;
      readonly place: string;
      readonly position?: string;
      /** The next slide's title ("Poll: …" for a poll), or '' at the last slide. */
      readonly next?: string;
    }
  /** The notes: move the deck. */
  | { readonly kind: 'command'; readonly command: PresenterCommand }
  /** The notes, on opening: say where you are. */
  | { readonly kind: 'hello' };

/** The command for a key pressed in the notes window (the deck's own keys), or undefined. */
export function commandForKey(key: string): PresenterCommand | undefined {
  if (key === 'PageDown' || key === 'ArrowRight' || key === 'ArrowDown' || key === ' ')
    return 'next';
  if (key === 'PageUp' || key === 'ArrowLeft' || key === 'ArrowUp') return 'previous';
  if (key === 'Home') return 'first';
  if (key === 'End') return 'last';
  return undefined;
}

/** True for a message of the shape above (the channel carries whatever any window posts). */
export function isPresenterMessage(data: unknown): data is PresenterMessage {
  if (typeof data !== 'object' || data === null) return false;
  const m = data as Record<string, unknown>;
  if (m.kind === 'hello') return true;
  if (m.kind === 'place')
    return (
      typeof m.section === 'string' &&
      typeof m.place === 'string' &&
      (m.position === undefined || typeof m.position === 'string') &&
      (m.next === undefined || typeof m.next === 'string')
    );
  return m.kind === 'command' && ['next', 'previous', 'first', 'last'].includes(String(m.command));
}

/** Opens the channel, or undefined where the browser has none (the deck works alone then). */
export function openPresenterChannel(): BroadcastChannel | undefined {
  return typeof BroadcastChannel === 'function'
    ? new BroadcastChannel(PRESENTER_CHANNEL)
    : undefined;
}
