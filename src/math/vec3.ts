// 3-D vectors as plain read-only { x, y, z } values ("Notation": the vector part of a quaternion).
import { assertFinite, ZeroLengthError } from './errors';

/** A 3-D vector or point. */
export interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** A writable vector, for the optional destination of hot paths. */
export type MutableVec3 = { -readonly [K in keyof Vec3]: Vec3[K] };

/** Builds a vector from its components. */
export const vec3 = (x: number, y: number, z: number): Vec3 => ({ x, y, z });

/** The zero vector. */
export const ZERO3: Vec3 = Object.freeze(vec3(0, 0, 0));

/** Unit vectors along the axes. */
export const X_AXIS: Vec3 = Object.freeze(vec3(1, 0, 0));
export const Y_AXIS: Vec3 = Object.freeze(vec3(0, 1, 0));
export const Z_AXIS: Vec3 = Object.freeze(vec3(0, 0, 1));

/**
 * Writes x, y, z into `out` if given, else returns a new vector: the one helper behind every
 * optional vector destination in src/math (internal to src/math).
 */
export function writeVec3(x: number, y: number, z: number, out?: MutableVec3): Vec3 {
  if (out === undefined) return { x, y, z }; // not `!out`, which V8 compiles to a generic test
  out.x = x;
  out.y = y;
  out.z = z;
  return out;
}

/** a + b ("Notation": vectors add componentwise). Plain, not checked (errors.ts). */
export const add = (a: Vec3, b: Vec3, out?: MutableVec3): Vec3 =>
  writeVec3(a.x + b.x, a.y + b.y, a.z + b.z, out);

/** a − b ("Notation"). Plain, not checked (errors.ts). */
export const subtract = (a: Vec3, b: Vec3, out?: MutableVec3): Vec3 =>
  writeVec3(a.x - b.x, a.y - b.y, a.z - b.z, out);

/** s·a ("Notation"). Plain, not checked (errors.ts). */
export const scale = (a: Vec3, s: number, out?: MutableVec3): Vec3 =>
  writeVec3(a.x * s, a.y * s, a.z * s, out);

/** a·b, the dot product ("Vector Multiplication": the scalar part is −v1·v2). Plain, not checked (errors.ts). */
export const dot = (a: Vec3, b: Vec3): number => a.x * b.x + a.y * b.y + a.z * b.z;

/** a × b, the cross product ("Vector Multiplication": the vector part is v1×v2). Plain, not checked (errors.ts). */
export const cross = (a: Vec3, b: Vec3, out?: MutableVec3): Vec3 =>
  writeVec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x, out);

/** |a|, the Euclidean length (Math.hypot: no squares overflow). Plain, not checked (errors.ts). */
export const length = (a: Vec3): number => Math.hypot(a.x, a.y, a.z);

/**
 * a/|a|, the unit vector along a. Throws ZeroLengthError for the zero vector (an axis must
 * have a direction) and NonFiniteError for NaN or ±Infinity components.
 */
export function normalize(a: Vec3, out?: MutableVec3): Vec3 {
  assertFinite('normalize: vector', a.x, a.y, a.z);
  const len = length(a); // hypot: no under- or overflow for tiny or huge components
  if (len === 0) throw new ZeroLengthError('cannot normalize the zero vector: it has no direction');
  // Subnormal components carry few significant bits, and so would their quotients: scale them up
  // first, exactly (by a power of two), so that the direction is as precise as the input.
  if (len < 1e-290) return normalize(scale(a, 2 ** 600), out);
  // Components so large that |a| overflows to Infinity: scale them down, exactly, likewise.
  if (len > 1e300) return normalize(scale(a, 2 ** -600), out);
  return writeVec3(a.x / len, a.y / len, a.z / len, out);
}

/** True when every component of a and b differs by at most `eps`. */
export const vecEquals = (a: Vec3, b: Vec3, eps = 1e-12): boolean =>
  Math.abs(a.x - b.x) <= eps && Math.abs(a.y - b.y) <= eps && Math.abs(a.z - b.z) <= eps;

/** Any unit vector perpendicular to a (a ≠ 0); used where the slides' basis degenerates. */
export function anyPerpendicular(a: Vec3): Vec3 {
  // Cross with the axis a is least aligned with, so the result is never tiny.
  const ax = Math.abs(a.x);
  const ay = Math.abs(a.y);
  const az = Math.abs(a.z);
  const other = ax <= ay && ax <= az ? X_AXIS : ay <= az ? Y_AXIS : Z_AXIS;
  return normalize(cross(a, other));
}
