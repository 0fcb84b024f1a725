// The page's one door to localStorage: it may be off (private windows, sandboxed iframes), and then
// every caller says so or goes on without it, never throws.

/** This browser's localStorage, or null where the page may not use it. */
export function localStore(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}
