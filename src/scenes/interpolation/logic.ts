// The interpolation scene's logic ("Spherical Interpolation", "Exponential Solution", "Interpolation
// Hack"): between two orientations, the lecture's n equal steps r = (cos θ/n, v sin θ/n), slerp on
// the same great circle, and the alternatives (nlerp, a lerp of matrices, a lerp of Euler angles);
// the sign of q₁ picks the short or the long arc. Pure: no DOM, no three.js.
import { fromAxisRotationAngle, toAxisAngle } from '../../math/action';
import { ZeroLengthError } from '../../math/errors';
import { eulerToQuat, quatToEuler } from '../../math/euler';
import type { EulerAngles, EulerFrame, EulerOrder } from '../../math/euler';
import { lerpEuler, lerpMatrix, nlerp, nStep, slerp } from '../../math/interpolation';
import * as M from '../../math/mat3';
import type { Mat3 } from '../../math/mat3';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import { toRotationMatrix } from '../../math/rotation-matrix';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { sampleTimes, type PosePath } from '../shared/sphere-trace';
import { speedSeries, type SpeedSeries } from '../shared/speed-plot';
import { degToRad } from '../../widgets/numbers';

/** The ways to get from q₀ to q₁ that the scene compares. */
export type Method = 'slerp' | 'nlerp' | 'matrix' | 'euler';
/** Short arc (q₁ with q₀·q₁ ≥ 0) or long arc (−q₁). */
export type Arc = 'short' | 'long';

/** The two orientations, as unit quaternions. */
export interface Keys {
  readonly start: Quat;
  readonly end: Quat;
}

/** The Euler lerp's convention (an order is always explicit): yaw Y, then pitch X, then roll Z, about the turning axes. */
export const EULER_ORDER: EulerOrder = 'YXZ';
export const EULER_FRAME: EulerFrame = 'intrinsic';

/** Largest number of steps the slider offers. */
export const MAX_STEPS = 24;

/**
 * How far the camera must stand so a ball of `radius` about the target fits the picture, with
 * `margin` to spare: the ball's half-angle asin(radius / d) must fit the smaller half-field of view
 * (vertical fovY / 2, or the horizontal one on a tall picture).
 */
export function framingDistance(
  radius: number,
  fovY: number,
  aspect: number,
  margin = 1.08,
): number {
  const halfY = fovY / 2;
  const halfX = Math.atan(Math.tan(halfY) * (aspect > 0 ? aspect : 1));
  return (radius * margin) / Math.sin(Math.min(halfY, halfX));
}

/** q₁ with the sign that takes the chosen arc: q₀·q₁ ≥ 0 for the short one, < 0 for the long one. */
export function signedEnd(keys: Keys, arc: Arc): Quat {
  const d = Q.dot(keys.start, keys.end);
  const flip = arc === 'short' ? d < 0 : d >= 0;
  return flip ? Q.scale(keys.end, -1) : keys.end;
}

/** The whole turn q = q₁ q₀⁻¹ along the chosen arc, and the lecture's step r with rⁿ = q. */
export interface Steps {
  /** q = (cos θ, v sin θ), from q₀ to the signed q₁. */
  readonly total: Quat;
  /** θ of the whole turn (half its rotation angle), in [0, π]. */
  readonly halfAngle: number;
  /** The axis v (x if there is no turn). */
  readonly axis: Vec3;
  /** r = (cos θ/n, v sin θ/n). */
  readonly r: Quat;
  /** How far each step turns: 2θ/n. */
  readonly stepRotation: number;
}

/** The whole turn and the step r for n steps ("Interpolation Hack"). RangeError unless n ≥ 1 is whole. */
export function steps(keys: Keys, arc: Arc, n: number): Steps {
  const total = Q.multiply(signedEnd(keys, arc), Q.conjugate(keys.start));
  const { axis, halfAngle } = toAxisAngle(total);
  return { total, halfAngle, axis, r: nStep(total, n), stepRotation: (2 * halfAngle) / n };
}

/** The ghost copies: r q₀, r² q₀, …, rⁿ q₀ (the last is q₁ up to rounding), applying r once more each time. */
export function ghostPoses(keys: Keys, arc: Arc, n: number): Quat[] {
  const { r } = steps(keys, arc, n);
  const poses: Quat[] = [];
  let q = keys.start;
  for (let k = 1; k <= n; k++) {
    q = Q.normalize(Q.multiply(r, q));
    poses.push(q);
  }
  return poses;
}

/** The Euler angles of the two keyframes in EULER_ORDER (what the Euler lerp interpolates). */
export function eulerEnds(keys: Keys): { start: EulerAngles; end: EulerAngles } {
  return {
    start: quatToEuler(keys.start, EULER_ORDER, EULER_FRAME).angles,
    end: quatToEuler(keys.end, EULER_ORDER, EULER_FRAME).angles,
  };
}

/** Where a method has the object at time t: a linear map (a rotation, except for the matrix lerp). */
export interface Pose {
  /** The 3×3 matrix the object is drawn with. */
  readonly m: Mat3;
  /** The quaternion, for the methods that have one. */
  readonly q?: Quat;
  /** det M (1 for a rotation; the matrix lerp shrinks the object where it is below 1). */
  readonly determinant: number;
  /** max |MᵀM − I| (0 for a rotation; above 0 the object is sheared or scaled). */
  readonly orthogonality: number;
  /** True where the method is undefined (nlerp exactly half way between q and −q); the start pose is shown. */
  readonly undefinedHere?: boolean;
}

const fromQuat = (q: Quat): Pose => ({
  m: toRotationMatrix(q),
  q,
  determinant: 1,
  orthogonality: 0,
});

/** The quaternion path of slerp, nlerp or the Euler lerp (the matrix lerp has none). */
export function quatPath(method: Exclude<Method, 'matrix'>, keys: Keys, arc: Arc): PosePath {
  const q1 = signedEnd(keys, arc);
  if (method === 'slerp') return (t) => slerp(keys.start, q1, t, 'as-given');
  if (method === 'nlerp') {
    return (t) => {
      try {
        return nlerp(keys.start, q1, t, 'as-given');
      } catch (e) {
        if (e instanceof ZeroLengthError) return keys.start;
        throw e;
      }
    };
  }
  const ends = eulerEnds(keys);
  return (t) => eulerToQuat(lerpEuler(ends.start, ends.end, t), EULER_ORDER, EULER_FRAME);
}

/** True when nlerp's chord passes through 0 at t: q₁ = −q₀ as signed, and t = ½. */
function nlerpUndefined(keys: Keys, arc: Arc, t: number): boolean {
  const q1 = signedEnd(keys, arc);
  const s = Q.add(Q.scale(keys.start, 1 - t), Q.scale(q1, t));
  return Q.squaredNorm(s) === 0;
}

/** The object's pose under `method` at time t in [0, 1]. */
export function poseAt(method: Method, keys: Keys, arc: Arc, t: number): Pose {
  if (method === 'matrix') {
    // The matrix lerp knows no sign: q₁ and −q₁ have the same matrix, so it has no long way.
    const m = lerpMatrix(toRotationMatrix(keys.start), toRotationMatrix(keys.end), t);
    return { m, determinant: M.determinant(m), orthogonality: M.orthogonalityError(m) };
  }
  const pose = fromQuat(quatPath(method, keys, arc)(t));
  return method === 'nlerp' && nlerpUndefined(keys, arc, t)
    ? { ...pose, undefinedHere: true }
    : pose;
}

/** Where the body direction `body` points, scaled to `radius`, at time t: radius · M(t) b̂ (off the sphere for the matrix lerp). */
export function tracePointAt(
  method: Method,
  keys: Keys,
  arc: Arc,
  body: Vec3,
  radius: number,
  t: number,
): Vec3 {
  return V.scale(M.apply(poseAt(method, keys, arc, t).m, V.normalize(body)), radius);
}

/** The traced points at t = 0, 1/samples, …, 1 (the equally timed dots use samples = n). */
export function traceAt(
  method: Method,
  keys: Keys,
  arc: Arc,
  body: Vec3,
  radius: number,
  samples: number,
): Vec3[] {
  return sampleTimes(samples).map((t) => tracePointAt(method, keys, arc, body, radius, t));
}

/** The turn between each pair of successive poses at t = k/n (radians): all equal for slerp and the n steps. */
export function stepTurns(
  method: Exclude<Method, 'matrix'>,
  keys: Keys,
  arc: Arc,
  n: number,
): number[] {
  const path = quatPath(method, keys, arc);
  const poses = sampleTimes(n).map(path);
  const out: number[] = [];
  for (let k = 1; k < poses.length; k++) {
    const d = Q.multiply(poses[k]!, Q.conjugate(poses[k - 1]!));
    out.push(2 * Math.atan2(Math.hypot(d.x, d.y, d.z), Math.abs(d.w)));
  }
  return out;
}

/** The angular speed of slerp, nlerp and the Euler lerp over t (the matrix lerp is not a rotation). */
export function speeds(
  keys: Keys,
  arc: Arc,
  samples = 120,
): Record<Exclude<Method, 'matrix'>, SpeedSeries> {
  return {
    slerp: speedSeries(quatPath('slerp', keys, arc), samples),
    nlerp: speedSeries(quatPath('nlerp', keys, arc), samples),
    euler: speedSeries(quatPath('euler', keys, arc), samples),
  };
}

/** A keyframe turned by a drag or key step: `angle` radians about the world axis `axis`, applied after q. */
export function turnKey(q: Quat, axis: Vec3, angle: number): Quat {
  return Q.normalize(Q.multiply(fromAxisRotationAngle(axis, angle), q));
}

/** The scene's starting examples. */
export interface Preset {
  readonly label: string;
  readonly keys: Keys;
}
export const PRESETS: readonly Preset[] = [
  {
    label: '120° turn',
    keys: {
      start: Q.IDENTITY,
      end: fromAxisRotationAngle(V.normalize(V.vec3(0, 1, 0.3)), degToRad(120)),
    },
  },
  {
    label: 'Nearly 180°',
    keys: {
      start: fromAxisRotationAngle(V.X_AXIS, degToRad(-20)),
      end: fromAxisRotationAngle(V.normalize(V.vec3(1, 1, 0)), degToRad(170)),
    },
  },
  {
    label: 'Euler detour',
    keys: {
      start: eulerToQuat(
        { x: degToRad(10), y: degToRad(-60), z: degToRad(0) },
        EULER_ORDER,
        EULER_FRAME,
      ),
      end: eulerToQuat(
        { x: degToRad(70), y: degToRad(80), z: degToRad(60) },
        EULER_ORDER,
        EULER_FRAME,
      ),
    },
  },
];
