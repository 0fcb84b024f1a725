// How the three-vs-four frame is laid out before its scene loads (SceneFrameSpec, measured by the browser suite).
import type { SceneFrameSpec } from '../../host/scene-types';

/** The three-vs-four scene's frame: its kind, its layout and the heights the page holds for it. */
export const frame: SceneFrameSpec = {
  kind: 'dom',
  layout: 'below',
  reserve: { wide: { controls: 61, picture: 422 }, narrow: { controls: 61, picture: 564 } },
};
