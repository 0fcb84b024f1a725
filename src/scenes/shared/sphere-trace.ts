// The paths that body points trace on a sphere while an object turns ("Keyframe Interpolation": the
// nose and a wingtip of each object, traced on a sphere around it). Pure: no drawing.
import { rotateVector } from '../../math/action';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';

/** An orientation along a path, for t from 0 to 1. */
export type PosePath = (t: number) => Quat;

/** The sample times 0, 1/n, …, 1 (exact ends). */
export function sampleTimes(samples: number): number[] {
  const n = Math.max(1, Math.floor(samples));
  return Array.from({ length: n + 1 }, (_, i) => (i === n ? 1 : i / n));
}

/**
 * Where the body direction `body` (any non-zero vector, in the object's own frame) points on a sphere
 * of `radius` at each sample time: radius · q(t) body/|body|, for t = 0, 1/n, …, 1.
 */
export function tracePath(path: PosePath, body: Vec3, radius: number, samples: number): Vec3[] {
  const dir = V.normalize(body);
  return sampleTimes(samples).map((t) => V.scale(rotateVector(path(t), dir), radius));
}

/** The point at time t (same formula as tracePath, one sample). */
export function tracePoint(path: PosePath, body: Vec3, radius: number, t: number): Vec3 {
  return V.scale(rotateVector(path(t), V.normalize(body)), radius);
}

/**
 * The part of a traced path travelled by time t: the samples before t, then the exact point at t.
 * Written into `out` (x, y, z triples); returns how many points were written.
 */
export function travelled(
  points: readonly Vec3[],
  current: Vec3,
  t: number,
  out: Float32Array,
): number {
  const n = points.length - 1;
  const before = Math.min(n, Math.max(0, Math.ceil(t * n - 1e-9))); // samples with index/n < t
  let k = 0;
  for (let i = 0; i < before && k < out.length / 3 - 1; i++, k++) {
    out[3 * k] = points[i]!.x;
    out[3 * k + 1] = points[i]!.y;
    out[3 * k + 2] = points[i]!.z;
  }
  out[3 * k] = current.x;
  out[3 * k + 1] = current.y;
  out[3 * k + 2] = current.z;
  return k + 1;
}
