// Every scene's frame declaration (its folder's frame.ts), loaded with the page: the page lays each
// frame out from it before the scene's own code arrives (render-page.ts, scene-slot.ts).
import type { SceneFrameSpec } from '../host/scene-types';
import type { SceneId } from './index';
import { frame as gimbalLock } from './gimbal-lock/frame';
import { frame as cardanOrders } from './cardan-orders/frame';
import { frame as keyframeInterpolation } from './keyframe-interpolation/frame';
import { frame as greatCircle } from './great-circle/frame';
import { frame as quaternionCalculator } from './quaternion-calculator/frame';
import { frame as complexPlane } from './complex-plane/frame';
import { frame as threeVsFour } from './three-vs-four/frame';
import { frame as arcball } from './arcball/frame';
import { frame as action } from './action/frame';
import { frame as qAndMinusQ } from './q-and-minus-q/frame';
import { frame as beltTrick } from './belt-trick/frame';
import { frame as rotationBall } from './rotation-ball/frame';
import { frame as quaternionMatrix } from './quaternion-matrix/frame';
import { frame as conventions } from './conventions/frame';
import { frame as interpolation } from './interpolation/frame';
import { frame as hypersphere } from './hypersphere/frame';
import { frame as whyQuaternions } from './why-quaternions/frame';

/** Each scene's kind, layout and reserved heights, by id. */
export const sceneFrames: Readonly<Record<SceneId, SceneFrameSpec>> = {
  'gimbal-lock': gimbalLock,
  'cardan-orders': cardanOrders,
  'keyframe-interpolation': keyframeInterpolation,
  'great-circle': greatCircle,
  'quaternion-calculator': quaternionCalculator,
  'complex-plane': complexPlane,
  'three-vs-four': threeVsFour,
  arcball,
  action,
  'q-and-minus-q': qAndMinusQ,
  'belt-trick': beltTrick,
  'rotation-ball': rotationBall,
  'quaternion-matrix': quaternionMatrix,
  conventions,
  interpolation,
  hypersphere,
  'why-quaternions': whyQuaternions,
};
