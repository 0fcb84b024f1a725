// Where the gimbal-lock scene puts its two objects in the one picture ("Euler Angles"): the Euler rig
// on the left, its quaternion twin on the right, both seen by one camera placed by src/math. Pure:
// no DOM, no three.js.
import { degToRad } from '../../math/angles';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import {
  cameraAxes,
  pixelsPerUnit,
  placeCamera,
  projectToPicture,
  type OrbitPose,
} from '../shared/orbit-camera';

/** The camera: front-right and above, so the nose, the top and both wings show on both objects. */
export const POSE: OrbitPose = {
  yaw: degToRad(144.6),
  elevation: degToRad(36),
  distance: 14,
  target: V.vec3(0, -0.15, 0),
  fov: degToRad(28),
};

/** The camera's placement and its right, up and back directions (world coordinates). */
export const CAMERA = placeCamera(POSE);
const AXES = cameraAxes(CAMERA);

/** How far each object's centre sits from the target, along the camera's right (world units). */
const RIG_OFFSET = -2.45;
const TWIN_OFFSET = 2.75;

/** The rig's centre (left in the picture) and the twin's (right), in world coordinates. */
export const RIG_CENTRE: Vec3 = V.add(V.vec3(0, 0, 0), V.scale(AXES.right, RIG_OFFSET));
export const TWIN_CENTRE: Vec3 = V.add(V.vec3(0, 0.15, 0), V.scale(AXES.right, TWIN_OFFSET));

/** The radius of the twin's arcball, in world units (it holds the aeroplane, 1.4 across its centre). */
export const BALL_RADIUS = 1.75;

/** Where the labels go: above the top of each object (world points). */
export const RIG_LABEL_AT: Vec3 = V.add(RIG_CENTRE, V.vec3(0, 2.75, 0));
export const TWIN_LABEL_AT: Vec3 = V.add(TWIN_CENTRE, V.vec3(0, BALL_RADIUS + 0.65, 0));

/** The twin's ball on a width × height picture: its centre and radius in CSS pixels. */
export function twinBall(width: number, height: number): { cx: number; cy: number; r: number } {
  const c = projectToPicture(POSE, TWIN_CENTRE, width, height);
  const depth = Math.max(1e-6, c.depth);
  const r = pixelsPerUnit(POSE, width, height) * (POSE.distance / depth) * BALL_RADIUS;
  return { cx: c.x, cy: c.y, r: Math.max(8, r) };
}

/** True when a press at picture x (CSS pixels) is on the twin's side (right of the midline). */
export function onTwinSide(x: number, width: number, height: number): boolean {
  const rig = projectToPicture(POSE, RIG_CENTRE, width, height);
  const twin = projectToPicture(POSE, TWIN_CENTRE, width, height);
  return x > (rig.x + twin.x) / 2;
}
