// The ONE adapter from the project's math to three.js. Orientations and positions are computed by
// src/math and only copied here; three.js math never computes anything that is shown.
// Beware the storage order: three.js keeps (x, y, z, w), the lecture and src/math write (w, x, y, z).
import { Quaternion, Vector3, type Camera, type Object3D } from 'three';
import type { Quat } from '../../math/quaternion';
import type { Vec3 } from '../../math/vec3';
import { placeCamera, type OrbitPose } from './orbit-camera';

/** The quaternion q = (w, x, y, z) as a THREE.Quaternion (written into `out` if given). */
export function toThreeQuaternion(q: Quat, out: Quaternion = new Quaternion()): Quaternion {
  return out.set(q.x, q.y, q.z, q.w);
}

/** The vector v as a THREE.Vector3 (written into `out` if given). */
export function toThreeVector(v: Vec3, out: Vector3 = new Vector3()): Vector3 {
  return out.set(v.x, v.y, v.z);
}

/** Sets an object's orientation to the unit quaternion q (computed by src/math). */
export function setOrientation(object: Object3D, q: Quat): void {
  toThreeQuaternion(q, object.quaternion);
}

/** Sets an object's position to p (computed by src/math). */
export function setPosition(object: Object3D, p: Vec3): void {
  toThreeVector(p, object.position);
}

/**
 * Draws an object with the 3×3 row-major matrix m (computed by src/math) as its linear part and p as
 * its position; m need not be a rotation (the interpolation scene's matrix lerp shears and shrinks).
 */
export function setLinearMap(
  object: Object3D,
  m: readonly number[],
  p: Vec3 = { x: 0, y: 0, z: 0 },
): void {
  object.matrixAutoUpdate = false;
  object.matrix.set(
    m[0]!,
    m[1]!,
    m[2]!,
    p.x,
    m[3]!,
    m[4]!,
    m[5]!,
    p.y,
    m[6]!,
    m[7]!,
    m[8]!,
    p.z,
    0,
    0,
    0,
    1,
  );
  object.matrixWorldNeedsUpdate = true;
}

/** Places a three.js camera at the pose computed by src/math (orientation and position only). */
export function applyPose(camera: Camera, pose: OrbitPose): void {
  const p = placeCamera(pose);
  setOrientation(camera, p.orientation);
  setPosition(camera, p.position);
}
