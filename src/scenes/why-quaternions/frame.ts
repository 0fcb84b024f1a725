// How the why-quaternions frame is laid out before its scene loads (SceneFrameSpec, measured by the browser suite).
import type { SceneFrameSpec } from '../../host/scene-types';

/** The why-quaternions scene's frame: its kind, its layout and the heights the page holds for it. */
export const frame: SceneFrameSpec = {
  kind: 'dom',
  layout: 'beside',
  reserve: { wide: { controls: 456, picture: 499 }, narrow: { controls: 456, picture: 366 } },
};
