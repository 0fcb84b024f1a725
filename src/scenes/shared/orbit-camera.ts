// A camera that circles a target, placed by src/math (no three.js lookAt), and the projection of a
// point to the picture's pixels for picking handles. Shared by the scenes with an orbiting camera.
import { fromAxisRotationAngle, rotateVector } from '../../math/action';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { clampLatitude, wrapLongitude } from './sphere-angles';
import { verticalFov } from '../../host/picture-aspect';

/** Where the camera is: turned `yaw` about the vertical, raised by `elevation`, `distance` from `target`. */
export interface OrbitPose {
  readonly yaw: number;
  readonly elevation: number;
  readonly distance: number;
  readonly target: Vec3;
  /** Vertical field of view, radians (as the PerspectiveCamera's fov, which is in degrees). */
  readonly fov: number;
}

/** The camera's orientation and position (the camera looks along its own −Z, up along its +Y). */
export interface CameraPlacement {
  readonly orientation: Quat;
  readonly position: Vec3;
}

/** The pose's orientation q = q_yaw(Y) · q_elev(X, −elevation), and position target + q·(0, 0, d). */
export function placeCamera(pose: OrbitPose): CameraPlacement {
  const elevation = clampLatitude(pose.elevation); // short of straight up, so "up" stays defined
  const orientation = Q.multiply(
    fromAxisRotationAngle(V.Y_AXIS, pose.yaw),
    fromAxisRotationAngle(V.X_AXIS, -elevation),
  );
  const position = V.add(pose.target, rotateVector(orientation, V.vec3(0, 0, pose.distance)));
  return { orientation, position };
}

/** The pose turned by a drag or key step (radians): yaw wraps, elevation stays within ±85°. */
export function orbitBy(pose: OrbitPose, dYaw: number, dElevation: number): OrbitPose {
  return {
    ...pose,
    yaw: wrapLongitude(pose.yaw + dYaw),
    elevation: clampLatitude(pose.elevation + dElevation),
  };
}

/** The camera's right, up and back (towards the viewer) directions in world coordinates. */
export function cameraAxes(placement: CameraPlacement): { right: Vec3; up: Vec3; back: Vec3 } {
  const q = placement.orientation;
  return {
    right: rotateVector(q, V.X_AXIS),
    up: rotateVector(q, V.Y_AXIS),
    back: rotateVector(q, V.Z_AXIS),
  };
}

/**
 * Where world point p appears in a picture of width × height CSS pixels (origin top-left), and its
 * depth in front of the camera (≤ 0: behind it, then x and y are not meaningful).
 */
export function projectToPicture(
  pose: OrbitPose,
  p: Vec3,
  width: number,
  height: number,
): { x: number; y: number; depth: number } {
  const placement = placeCamera(pose);
  const { right, up, back } = cameraAxes(placement);
  const d = V.subtract(p, placement.position);
  const depth = -V.dot(d, back);
  const f = height / 2 / Math.tan(verticalFov(pose.fov, width / height) / 2); // pixels per unit at depth 1
  const sx = depth > 0 ? (V.dot(d, right) / depth) * f : 0;
  const sy = depth > 0 ? (V.dot(d, up) / depth) * f : 0;
  return { x: width / 2 + sx, y: height / 2 - sy, depth };
}

/** How many CSS pixels one world unit at the target spans on screen (for drags that follow the cursor). */
export const pixelsPerUnit = (pose: OrbitPose, width: number, height: number): number =>
  height / 2 / Math.tan(verticalFov(pose.fov, width / height) / 2) / pose.distance;
