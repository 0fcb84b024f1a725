// How the complex-plane frame is laid out before its scene loads (SceneFrameSpec, measured by the browser suite).
import type { SceneFrameSpec } from '../../host/scene-types';

/** The complex-plane scene's frame: its kind, its layout and the heights the page holds for it. */
export const frame: SceneFrameSpec = {
  kind: 'dom',
  layout: 'beside',
  reserve: { wide: { controls: 570, picture: 560 }, narrow: { controls: 570, picture: 390 } },
};
