// The scene catalog: scene id (the frame's data-scene, and ?embed=<id>) → the lazy import of its file.
// Each import is its own chunk, so three.js and a scene load only when its frame comes near.
import type { SceneCatalog } from '../render/scene-types';

/** Every scene that exists so far; a frame whose id is missing keeps the page's placeholder. */
export const sceneCatalog: SceneCatalog = {
  'gimbal-lock': () => import('./gimbal-lock'),
  'cardan-orders': () => import('./cardan-orders'),
  'keyframe-interpolation': () => import('./keyframe-interpolation'),
  'great-circle': () => import('./great-circle'),
  'quaternion-calculator': () => import('./quaternion-calculator'),
  'complex-plane': () => import('./complex-plane'),
  'three-vs-four': () => import('./three-vs-four'),
  arcball: () => import('./arcball'),
  action: () => import('./action'),
  'q-and-minus-q': () => import('./q-and-minus-q'),
  'quaternion-matrix': () => import('./quaternion-matrix'),
  interpolation: () => import('./interpolation'),
  'why-quaternions': () => import('./why-quaternions'),
};
