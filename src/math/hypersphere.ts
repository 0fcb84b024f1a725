// The unit quaternions as points of the 3-sphere S³, drawn in 3-D two ways, and slides "Uniqueness"
// (q and −q are one rotation) and "Spherical Interpolation" (slerp runs on great circles of S³):
// - the stereographic projection from a pole ±1 of S³ into 3-space, which keeps angles, and sends
//   every circle of S³ to a circle or (through the pole) a line;
// - the rotation ball: a rotation as the point θn̂ of the ball of radius π, where the two ends of a
//   diameter on its surface, πn̂ and −πn̂, are one rotation (turning by π about n̂ or about −n̂).
import { toAxisAngle } from './action';
import { IllConditionedError, assertFinite } from './errors';
import * as Q from './quaternion';
import type { MutableQuat, Quat } from './quaternion';
import * as V from './vec3';
import type { MutableVec3, Vec3 } from './vec3';

/** Which point of S³ the projection is taken from: −1 (the default) or +1. */
export type Pole = 1 | -1;

/** How close to the pole a point may be before the projection calls it ill-conditioned (|p| beyond about 1.4e8). */
const NEAR_POLE = 1e-16;

/**
 * The stereographic projection of the unit quaternion q/|q| = (w, v) from the pole (pole, 0, 0, 0)
 * to 3-space: p = v / (1 − pole·w). Unit quaternions far from the pole land near the origin; the
 * pole's own antipode lands on it. Near the pole 1 − pole·w is taken as |v|²/(1 + pole·w) (equal
 * on S³), which keeps its digits, so far points are as precise as near ones. Throws
 * IllConditionedError at (or within 1 − pole·w < 1e-16 of) the pole, which goes to infinity,
 * ZeroLengthError for q = 0 and NonFiniteError for NaN or ±Infinity.
 */
export function stereographic(q: Quat, pole: Pole = -1, out?: MutableVec3): Vec3 {
  const u = Q.normalize(q);
  if (poleGap(u, pole) < NEAR_POLE) {
    throw new IllConditionedError(
      `stereographic: q = ${Q.describe(q)} is at the pole ${pole}, which projects to infinity`,
    );
  }
  return stereographicUnchecked(u, pole, out ?? { x: 0, y: 0, z: 0 });
}

/**
 * The projection of stereographic WITHOUT its checks: q must already be unit and away from the
 * pole (a point at the pole gives ±Infinity or NaN). For drawing loops over many points.
 */
export function stereographicUnchecked(q: Quat, pole: Pole, out: MutableVec3): Vec3 {
  const s = 1 / poleGap(q, pole);
  return V.writeVec3(q.x * s, q.y * s, q.z * s, out);
}

/**
 * 1 − pole·w for a unit quaternion q = (w, v): 0 at the pole, 2 at its antipode. On the pole's side
 * (pole·w > 0) the subtraction would cancel, leaving an error of 1e-16 in a gap that may be as
 * small, so it is computed as (1 − w²)/(1 + pole·w) = |v|²/(1 + pole·w), which keeps every digit.
 */
function poleGap(q: Quat, pole: Pole): number {
  const pw = pole * q.w;
  return pw > 0 ? (q.x * q.x + q.y * q.y + q.z * q.z) / (1 + pw) : 1 - pw;
}

/**
 * The unit quaternion whose projection from `pole` is p: with r = |p|,
 * w = pole (r² − 1)/(r² + 1) and v = 2p/(r² + 1) (the inverse of stereographic). Far points
 * (|p| > 1) are computed from 1/r, so even |p| near 1e308 gives a point near the pole, not NaN.
 * Throws NonFiniteError for NaN or ±Infinity.
 */
export function fromStereographic(p: Vec3, pole: Pole = -1, out?: MutableQuat): Quat {
  assertFinite('fromStereographic: p', p.x, p.y, p.z);
  const r = V.length(p);
  if (r <= 1) {
    const d = 1 + r * r;
    return Q.writeQuat((pole * (r * r - 1)) / d, (2 * p.x) / d, (2 * p.y) / d, (2 * p.z) / d, out);
  }
  const s = 1 / r; // r² + 1 = r²(1 + s²): divide through by r² first
  const d = 1 + s * s;
  const k = (2 * s) / d; // v = 2p/(r² + 1) = 2 (p/r) s / (1 + s²)
  return Q.writeQuat((pole * (1 - s * s)) / d, p.x * s * k, p.y * s * k, p.z * s * k, out);
}

/**
 * The rotation vector θn̂ of q's rotation ("Uniqueness"): the turn θ in [0, π] about the unit axis
 * n̂, read from whichever of ±q has w ≥ 0, so q and −q give the same vector. A turn by more than π
 * about n̂ is the turn by 2π − θ about −n̂, so every rotation lands in the ball of radius π, and a
 * half turn (w = 0) has two points, ±πn̂, of which this returns the one whose first non-zero
 * component is positive (again the same for q and −q). Throws ZeroLengthError for q = 0,
 * NonFiniteError for NaN or ±Infinity.
 */
export function toRotationVector(q: Quat): Vec3 {
  // −q turns alike; with w ≥ 0 the half angle atan2(|v|, w) is at most π/2, the turn at most π.
  const { axis, rotationAngle } = toAxisAngle(q.w < 0 ? Q.scale(q, -1) : q);
  if (rotationAngle < Math.PI) return V.scale(axis, rotationAngle);
  const first = axis.x !== 0 ? axis.x : axis.y !== 0 ? axis.y : axis.z;
  return V.scale(axis, first < 0 ? -Math.PI : Math.PI);
}

/**
 * The unit quaternion turning by |r| about r/|r|: (cos(|r|/2), r̂ sin(|r|/2)), and 1 for r = 0. The
 * inverse of toRotationVector up to sign. Any finite r works, even one whose length |r| is beyond
 * the double range. Throws NonFiniteError for NaN or ±Infinity.
 */
export function fromRotationVector(r: Vec3, out?: MutableQuat): Quat {
  assertFinite('fromRotationVector: r', r.x, r.y, r.z);
  const angle = V.length(r);
  if (angle === 0) return Q.writeQuat(1, 0, 0, 0, out);
  if (angle === Infinity) {
    // |r| overflows (components near 1.8e308), but its half |r/2| does not (r/2 is exact).
    const half = V.length(V.scale(r, 0.5));
    const n = V.normalize(r);
    const sin = Math.sin(half);
    return Q.writeQuat(Math.cos(half), n.x * sin, n.y * sin, n.z * sin, out);
  }
  const s = Math.sin(angle / 2) / angle;
  return Q.writeQuat(Math.cos(angle / 2), r.x * s, r.y * s, r.z * s, out);
}
