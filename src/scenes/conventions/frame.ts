// How the conventions frame is laid out before its scene loads (SceneFrameSpec, measured by the browser suite).
import type { SceneFrameSpec } from '../../host/scene-types';

/** The conventions scene's frame: its kind, its layout and the heights the page holds for it. */
export const frame: SceneFrameSpec = {
  kind: 'webgl',
  layout: 'beside',
  reserve: { wide: { controls: 584 }, narrow: { controls: 584 } },
};
