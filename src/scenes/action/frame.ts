// How the action frame is laid out before its scene loads (SceneFrameSpec, measured by the browser suite).
import type { SceneFrameSpec } from '../../host/scene-types';

/** The action scene's frame: its kind, its layout and the heights the page holds for it. */
export const frame: SceneFrameSpec = {
  kind: 'webgl',
  layout: 'beside',
  reserve: { wide: { controls: 563 }, narrow: { controls: 563 } },
};
