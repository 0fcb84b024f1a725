// How the quaternion-calculator frame is laid out before its scene loads (SceneFrameSpec, measured by the browser suite).
import type { SceneFrameSpec } from '../../host/scene-types';

/** The quaternion-calculator scene's frame: its kind, its layout and the heights the page holds for it. */
export const frame: SceneFrameSpec = {
  kind: 'dom',
  layout: 'below',
  reserve: { wide: { controls: 836, picture: 311 }, narrow: { controls: 1774, picture: 896 } },
};
