// Small shared pieces for the derivations of rotations (action, matrices, interpolation, arcball):
// reading quaternions and vectors out of Inputs, unit-length normalizers, vector tuples, and the
// vector-form product. The chain builder and quaternion tuples are in ./helpers.
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import type { Assumption, InputSpec, Inputs } from './types';

/** A vector as the value tuple [x, y, z]. */
export const vt = (a: V.Vec3): number[] => [a.x, a.y, a.z];

/** The pair (s, a) written as a quaternion tuple [s, a.x, a.y, a.z] (the slides' "(w, v)" notation). */
export const pair = (s: number, a: V.Vec3): number[] => [s, a.x, a.y, a.z];

/** The pair (s, a) as a quaternion. */
export const pq = (s: number, a: V.Vec3): Q.Quat => Q.quat(s, a.x, a.y, a.z);

/** Reads the quaternion named `name` (inputs nameW, nameX, nameY, nameZ; e.g. qw, qx, qy, qz). */
export const quatIn = (v: Inputs, name: string): Q.Quat =>
  Q.quat(v[`${name}w`] ?? 0, v[`${name}x`] ?? 0, v[`${name}y`] ?? 0, v[`${name}z`] ?? 0);

/** Reads the vector named `name` (inputs nameX, nameY, nameZ; e.g. ux, uy, uz). */
export const vecIn = (v: Inputs, name: string): V.Vec3 =>
  V.vec3(v[`${name}x`] ?? 0, v[`${name}y`] ?? 0, v[`${name}z`] ?? 0);

/** Input specs for a quaternion: nameW … nameZ, each in [min, max]. */
export function quatInputs(name: string, tex: string, min = -1, max = 1): InputSpec[] {
  return (['w', 'x', 'y', 'z'] as const).map((c) => ({
    name: `${name}${c}`,
    tex: `${tex}_${c}`,
    min,
    max,
  }));
}

/** Input specs for a vector: nameX … nameZ, each in [min, max]. */
export function vecInputs(name: string, tex: string, min = -1, max = 1): InputSpec[] {
  return (['x', 'y', 'z'] as const).map((c) => ({
    name: `${name}${c}`,
    tex: `${tex}_${c}`,
    min,
    max,
  }));
}

/** Inputs with the quaternion `name` scaled to unit length (the slides' "unit quaternion"); 0 becomes 1. */
export function withUnitQuat(v: Inputs, name: string): Record<string, number> {
  const q = quatIn(v, name);
  const n = Q.length(q);
  const u = n > 0 && Number.isFinite(n) ? Q.scale(q, 1 / n) : Q.IDENTITY;
  return { ...v, [`${name}w`]: u.w, [`${name}x`]: u.x, [`${name}y`]: u.y, [`${name}z`]: u.z };
}

/** Inputs with the vector `name` scaled to unit length; the zero vector becomes the x axis. */
export function withUnitVec(v: Inputs, name: string): Record<string, number> {
  const a = vecIn(v, name);
  const n = V.length(a);
  const u = n > 0 && Number.isFinite(n) ? V.scale(a, 1 / n) : V.X_AXIS;
  return { ...v, [`${name}x`]: u.x, [`${name}y`]: u.y, [`${name}z`]: u.z };
}

/** Inputs with vector `name` made a unit vector perpendicular to the unit vector `to` (Gram–Schmidt). */
export function withUnitPerpendicular(v: Inputs, name: string, to: string): Record<string, number> {
  const axis = vecIn(v, to);
  const a = vecIn(v, name);
  const w = V.subtract(a, V.scale(axis, V.dot(a, axis)));
  const n = V.length(w);
  const u = n > 1e-9 ? V.scale(w, 1 / n) : V.anyPerpendicular(axis);
  return { ...v, [`${name}x`]: u.x, [`${name}y`]: u.y, [`${name}z`]: u.z };
}

/** Inputs for a quaternion: an edge value such as q = 1 as { qw: 1, qx: 0, … }. */
export const quatEdge = (
  name: string,
  w: number,
  x: number,
  y: number,
  z: number,
): Record<string, number> => ({
  [`${name}w`]: w,
  [`${name}x`]: x,
  [`${name}y`]: y,
  [`${name}z`]: z,
});

/** Inputs for a vector: an edge value such as u = (1, 0, 0). */
export const vecEdge = (name: string, x: number, y: number, z: number): Record<string, number> => ({
  [`${name}x`]: x,
  [`${name}y`]: y,
  [`${name}z`]: z,
});

/** The slides' product in vector form ("More Multiplication"): (w1w2 − v1·v2, v1×v2 + w1v2 + w2v1). */
export function pairProduct(w1: number, v1: V.Vec3, w2: number, v2: V.Vec3): Q.Quat {
  const s = w1 * w2 - V.dot(v1, v2);
  const a = V.add(V.add(V.cross(v1, v2), V.scale(v2, w1)), V.scale(v1, w2));
  return pq(s, a);
}

/** Sum of vectors. */
export const vsum = (...as: V.Vec3[]): V.Vec3 => as.reduce((a, b) => V.add(a, b), V.ZERO3);

/** Rodrigues' rotation of a about the unit axis n by `rotationAngle` (the reference the theorem is checked against). */
export function rodrigues(a: V.Vec3, n: V.Vec3, rotationAngle: number): V.Vec3 {
  const c = Math.cos(rotationAngle);
  const s = Math.sin(rotationAngle);
  return vsum(V.scale(a, c), V.scale(V.cross(n, a), s), V.scale(n, V.dot(n, a) * (1 - c)));
}

/** An assumption, from its TeX and its test. */
export const assume = (tex: string, holds: (v: Inputs) => boolean): Assumption => ({ tex, holds });
