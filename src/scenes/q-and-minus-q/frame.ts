// How the q-and-minus-q frame is laid out before its scene loads (SceneFrameSpec, measured by the browser suite).
import type { SceneFrameSpec } from '../../host/scene-types';

/** The q-and-minus-q scene's frame: its kind, its layout and the heights the page holds for it. */
export const frame: SceneFrameSpec = {
  kind: 'webgl',
  layout: 'beside',
  reserve: { wide: { controls: 471 }, narrow: { controls: 471 } },
};
