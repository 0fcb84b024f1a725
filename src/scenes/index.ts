// The scene catalog: scene id (the frame's data-scene, and ?embed=<id>) → the lazy import of its file.
// Each import is its own chunk, so three.js and a scene load only when its frame comes near.
// The catalog's keys are the scene ids: a section naming any other id is a type error.
import type { SceneCatalog } from '../host/scene-types';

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
