// The action of a quaternion on a point, p ↦ q p q⁻¹, and the pieces of the lecture's proof.
// Slides "Action of a Quaternion" to "Uniqueness". The lecture's θ is the HALF angle: the unit
// quaternion q = (cos θ, v sin θ) turns points by 2θ about v. Names say which angle is meant.
import { NonFiniteError, ZeroLengthError, assertFinite } from './errors';
import * as Q from './quaternion';
import { binaryExponent, ldexp } from './scaling';
import type { MutableQuat, Quat } from './quaternion';
import * as V from './vec3';
import type { MutableVec3, Vec3 } from './vec3';

/**
 * q = (cos θ, v̂ sin θ) for the lecture's HALF angle θ: it turns by 2θ about the axis v
 * ("Action of a Quaternion", "Lemma 1"). The axis need not be unit (it is normalized);
 * throws ZeroLengthError for a zero axis and NonFiniteError for NaN or ±Infinity.
 */
export function fromAxisHalfAngle(axis: Vec3, halfAngle: number, out?: MutableQuat): Quat {
  assertFinite('fromAxisHalfAngle: halfAngle', halfAngle);
  const v = V.normalize(axis);
  const s = Math.sin(halfAngle);
  const w = Math.cos(halfAngle);
  return Q.writeQuat(w, v.x * s, v.y * s, v.z * s, out);
}

/**
 * The unit quaternion that turns by `rotationAngle` (the full angle, 2θ) about `axis`:
 * (cos(angle/2), v̂ sin(angle/2)) ("Theorem"). Same errors as fromAxisHalfAngle.
 */
export function fromAxisRotationAngle(axis: Vec3, rotationAngle: number, out?: MutableQuat): Quat {
  assertFinite('fromAxisRotationAngle: rotationAngle', rotationAngle);
  return fromAxisHalfAngle(axis, rotationAngle / 2, out);
}

/**
 * The action q p q⁻¹ on a homogeneous point p = (w, u), literally the sandwich of two Hamilton
 * products ("Action of a Quaternion"). Any non-zero q works ("Lemma 2"); the scalar part of p is
 * kept ("Lemma 3", "Lemma 5"). Throws ZeroLengthError for q = 0.
 */
export function act(q: Quat, p: Quat): Quat {
  Q.assertFiniteQuat('act: q', q);
  Q.assertFiniteQuat('act: p', p);
  // q p q⁻¹ is unchanged by q → 2^−j q and linear in p, so both are scaled (exactly) to components
  // near 1 and the result scaled back: no intermediate product over- or underflows. For the
  // lecture's inputs j and k are 0 or −1, and scaling by a power of two changes no digit.
  const j = binaryExponent(q.w, q.x, q.y, q.z);
  const k = binaryExponent(p.w, p.x, p.y, p.z);
  const s = Q.scaledBy(q, -j);
  const r = Q.scaledBy(Q.multiply(Q.multiply(s, Q.scaledBy(p, -k)), Q.inverse(s)), k);
  if (!Q.isFiniteQuat(r))
    throw new NonFiniteError(`act: q p q⁻¹ for p = ${Q.describe(p)} overflows the double range`);
  return r;
}

/**
 * The point p rotated by q: the vector part of q (0, p) q⁻¹ ("Action of a Quaternion",
 * "Lemma 4": the result is again a vector). Any non-zero q; see rotateVector for the fast form.
 */
export function rotatePoint(q: Quat, p: Vec3): Vec3 {
  return Q.vectorPart(act(q, Q.fromVector(p)));
}

/**
 * q v q⁻¹ for a UNIT quaternion q by the fast formula (as in three.js's applyQuaternion):
 * t = 2 q.xyz × v, then v + w t + q.xyz × t, 15 multiplications instead of the sandwich's 32
 * ("Action of a Quaternion"). q is assumed to have unit length (for another q the result is
 * this formula's value, not q v q⁻¹); `out` may be v itself. Throws NonFiniteError, before
 * writing `out`, when q or v holds NaN or ±Infinity or the result is beyond the double range.
 */
export function rotateVector(q: Quat, v: Vec3, out?: MutableVec3): Vec3 {
  // Into a scratch first, so `out` (which may be v) only ever gets a finite result.
  const r = rotateVectorUnchecked(q, v, rotateScratch);
  // Each component on its own (c − c is 0 exactly when c is finite), not their sum, which overflows.
  if (!(r.x - r.x + (r.y - r.y) + (r.z - r.z) === 0))
    return rotateCarefully(q, v, out ?? { x: 0, y: 0, z: 0 });
  return V.writeVec3(r.x, r.y, r.z, out);
}

/** rotateVector's scratch: where the result waits for its check (not shared with any other function). */
const rotateScratch: MutableVec3 = { x: 0, y: 0, z: 0 };

/**
 * q v q⁻¹ as in rotateVector, WITHOUT its finite check ("Action of a Quaternion"): the one
 * implementation of the fast formula, which rotateVector checks. NaN or ±Infinity in q or v comes
 * out as NaN or ±Infinity, as with three.js's applyQuaternion: for hot loops over values known to
 * be finite; anywhere else use rotateVector. `out` is required (nothing is allocated) and may be v.
 */
export function rotateVectorUnchecked(q: Quat, v: Vec3, out: MutableVec3): Vec3 {
  const { w: qw, x: qx, y: qy, z: qz } = q;
  const { x: vx, y: vy, z: vz } = v;
  // t = 2 * cross(q.xyz, v)
  const tx = 2 * (qy * vz - qz * vy);
  const ty = 2 * (qz * vx - qx * vz);
  const tz = 2 * (qx * vy - qy * vx);
  // v + q.w * t + cross(q.xyz, t)
  out.x = vx + qw * tx + qy * tz - qz * ty;
  out.y = vy + qw * ty + qz * tx - qx * tz;
  out.z = vz + qw * tz + qx * ty - qy * tx;
  return out;
}

/**
 * rotateVector's cold path: names an input that is not finite; else t = 2 q.xyz × v overflowed,
 * so it rotates v·2^−k (exact; the formula is linear in v) and scales back, and throws only if
 * the result itself is beyond the double range.
 */
function rotateCarefully(q: Quat, v: Vec3, out: MutableVec3): Vec3 {
  Q.assertFiniteQuat('rotateVector: q', q);
  assertFinite('rotateVector: v', v.x, v.y, v.z);
  const k = binaryExponent(v.x, v.y, v.z);
  const r = rotateVectorUnchecked(
    q,
    V.vec3(ldexp(v.x, -k), ldexp(v.y, -k), ldexp(v.z, -k)),
    V.vec3(0, 0, 0),
  );
  const x = ldexp(r.x, k);
  const y = ldexp(r.y, k);
  const z = ldexp(r.z, k);
  if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)))
    throw new NonFiniteError(
      `rotateVector: q = ${Q.describe(q)} applied to v = (${v.x}, ${v.y}, ${v.z}) overflows the double range`,
    );
  return V.writeVec3(x, y, z, out);
}

/** Axis and angles of a rotation quaternion (see toAxisAngle). */
export interface AxisAngle {
  /** The unit axis v̂. */
  readonly axis: Vec3;
  /** The lecture's θ, in [0, π]: q/|q| = (cos θ, v̂ sin θ). */
  readonly halfAngle: number;
  /** The turn 2θ, in [0, 2π]. */
  readonly rotationAngle: number;
}

/**
 * Axis v̂ and angle θ with q/|q| = (cos θ, v̂ sin θ) ("Lemma 1"), θ = atan2(|v|, w) in [0, π]
 * (as accurate as arccos(w) is not near w = ±1). Where sin θ = 0, q = ±1 (ERRATA #3), the slide's
 * v = (x, y, z)/sin θ is undefined: any axis will do, and this returns the x-axis with θ = 0
 * (q = 1) or θ = π (q = −1; rotationAngle 2π, again no turn). Throws ZeroLengthError for q = 0.
 */
export function toAxisAngle(q: Quat): AxisAngle {
  Q.assertFiniteQuat('toAxisAngle: q', q);
  const s = Math.hypot(q.x, q.y, q.z); // |v| = |q| sin θ
  if (s === 0 && q.w === 0) {
    throw new ZeroLengthError(
      'toAxisAngle: the zero quaternion is not a rotation (it has no axis)',
    );
  }
  // The angle from q·2^−k (exact), so |v| neither overflows nor loses digits as a subnormal.
  const u = Q.scaledBy(q, -binaryExponent(q.w, q.x, q.y, q.z));
  const halfAngle = Math.atan2(Math.hypot(u.x, u.y, u.z), u.w);
  const axis = s === 0 ? V.X_AXIS : V.normalize(Q.vectorPart(q)); // exact for subnormal |v| too
  return { axis, halfAngle, rotationAngle: 2 * halfAngle };
}

/** A point split into its part along an axis and the part perpendicular to it. */
export interface Decomposition {
  /** (p·v̂) v̂, unchanged by the rotation about v̂ ("Interpretation"). */
  readonly along: Vec3;
  /** p − (p·v̂) v̂, the part that turns by 2θ. */
  readonly perpendicular: Vec3;
}

/**
 * The proof's split of p into (p·v̂)v̂ along the axis and the rest, perpendicular to it
 * ("Finding a Basis", "Interpretation"). Throws ZeroLengthError for a zero axis.
 */
export function decompose(p: Vec3, axis: Vec3): Decomposition {
  assertFinite('decompose: p', p.x, p.y, p.z);
  const v = V.normalize(axis);
  const along = V.scale(v, V.dot(p, v));
  const perpendicular = V.subtract(p, along);
  if (Number.isFinite(V.dot(perpendicular, perpendicular) + V.dot(along, along)))
    return { along, perpendicular };
  // |p| near 1.8e308: split p·2^−k (exact; the split is linear) and scale back, or say it overflows.
  const k = binaryExponent(p.x, p.y, p.z);
  const d = decompose(V.scale(p, 2 ** -k), v);
  const big = (a: Vec3): Vec3 => V.vec3(ldexp(a.x, k), ldexp(a.y, k), ldexp(a.z, k));
  const r = { along: big(d.along), perpendicular: big(d.perpendicular) };
  const all = [
    r.along.x,
    r.along.y,
    r.along.z,
    r.perpendicular.x,
    r.perpendicular.y,
    r.perpendicular.z,
  ];
  if (!all.every(Number.isFinite))
    throw new NonFiniteError(
      `decompose: p = (${p.x}, ${p.y}, ${p.z}) splits into parts beyond the double range`,
    );
  return r;
}

/** An orthonormal basis (v, w, n) with n = v × w ("Finding a Basis"). */
export interface Basis {
  readonly v: Vec3;
  readonly w: Vec3;
  readonly n: Vec3;
}

/**
 * The slide's basis for a point u and an axis v: v̂, then w = u − (u·v̂)v̂ made unit (perpendicular
 * to v̂, in the plane of u and v̂), then n = v̂ × w ("Finding a Basis"). When u lies on the axis
 * (or u = 0) that w is zero; the documented fallback is then any unit w perpendicular to v̂.
 * Throws ZeroLengthError for a zero axis.
 */
export function findBasis(u0: Vec3, v: Vec3): Basis {
  const vHat = V.normalize(v);
  assertFinite('findBasis: u', u0.x, u0.y, u0.z);
  // The basis does not change when u is scaled by 2^−k (exact), to components near 1.
  const k = binaryExponent(u0.x, u0.y, u0.z);
  const u = V.vec3(ldexp(u0.x, -k), ldexp(u0.y, -k), ldexp(u0.z, -k));
  const perpendicular = decompose(u, vHat).perpendicular;
  // Below this share of |u| the perpendicular part is rounding noise with no direction.
  const degenerate = V.length(perpendicular) <= 1e-12 * V.length(u);
  const w0 = degenerate ? V.anyPerpendicular(vHat) : V.normalize(perpendicular);
  // Gram–Schmidt a second time: when u is nearly along v (or tiny), the first pass keeps a
  // rounding error that is large relative to the small perpendicular part; now w0 is unit.
  const w = V.normalize(V.subtract(w0, V.scale(vHat, V.dot(w0, vHat))));
  return { v: vHat, w, n: V.cross(vHat, w) };
}
