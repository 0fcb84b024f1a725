// How the arcball frame is laid out before its scene loads (SceneFrameSpec, measured by the browser suite).
import type { SceneFrameSpec } from '../../host/scene-types';

/** The arcball scene's frame: its kind, its layout and the heights the page holds for it. */
export const frame: SceneFrameSpec = {
  kind: 'webgl',
  layout: 'below',
  reserve: { wide: { controls: 269 }, narrow: { controls: 557 } },
};
