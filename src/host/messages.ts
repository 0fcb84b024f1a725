// The words a frame shows when its picture cannot be drawn.

/** No WebGL 2 at all (turned off, blocked, or an old browser). */
export const NO_WEBGL_MESSAGE =
  'This picture needs WebGL, which this browser has turned off or does not offer. ' +
  'The text, the formulas and the numbers around it still work.';

/** The browser took the context away (GPU reset, too many tabs); it may give it back. */
export const CONTEXT_LOST_MESSAGE =
  'The browser took the graphics context away, so this picture is paused. ' +
  'It comes back by itself when the browser returns the context; the text still works.';

/** The scene's file could not be loaded or threw while mounting. */
export const sceneFailedMessage = (reason: string): string =>
  `This scene could not start (${reason}). The text around it still works.`;
