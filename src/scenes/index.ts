// The scene catalog: scene id (the frame's data-scene, and ?embed=<id>) → the lazy import of its file.
// Each import is its own chunk, so three.js and a scene load only when its frame comes near.
// The catalog's keys are the scene ids: a section naming any other id is a type error.
import type { SceneCatalog, SceneFrameSpec } from '../host/scene-types';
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

/** Every scene, by id; main.ts hands it to the scene host. */
export const sceneCatalog = {
  'gimbal-lock': () => import('./gimbal-lock/mount'),
  'cardan-orders': () => import('./cardan-orders/mount'),
  'keyframe-interpolation': () => import('./keyframe-interpolation/mount'),
  'great-circle': () => import('./great-circle/mount'),
  'quaternion-calculator': () => import('./quaternion-calculator/mount'),
  'complex-plane': () => import('./complex-plane/mount'),
  'three-vs-four': () => import('./three-vs-four/mount'),
  arcball: () => import('./arcball/mount'),
  action: () => import('./action/mount'),
  'q-and-minus-q': () => import('./q-and-minus-q/mount'),
  'belt-trick': () => import('./belt-trick/mount'),
  'rotation-ball': () => import('./rotation-ball/mount'),
  'quaternion-matrix': () => import('./quaternion-matrix/mount'),
  conventions: () => import('./conventions/mount'),
  interpolation: () => import('./interpolation/mount'),
  hypersphere: () => import('./hypersphere/mount'),
  'why-quaternions': () => import('./why-quaternions/mount'),
} as const satisfies SceneCatalog;

/** A scene's id: a key of the catalog. */
export type SceneId = keyof typeof sceneCatalog;

/** Every scene id, in the catalog's order. */
export const sceneIds = Object.keys(sceneCatalog) as SceneId[];

// Each scene's frame declaration (its folder's frame.ts), loaded with the page: the page lays each
// frame out from it before the scene's own code arrives (render-page.ts, scene-slot.ts).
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
