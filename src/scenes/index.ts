// The scene catalog: scene id (the frame's data-scene, and ?embed=<id>) → the lazy import of its file.
// Each import is its own chunk, so three.js and a scene load only when its frame comes near.
import type { SceneCatalog } from '../host/scene-types';

/** Every scene that exists so far; a frame whose id is missing keeps the page's placeholder. */
export const sceneCatalog: SceneCatalog = {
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
  'quaternion-matrix': () => import('./quaternion-matrix/mount'),
  interpolation: () => import('./interpolation/mount'),
  'why-quaternions': () => import('./why-quaternions/mount'),
};
