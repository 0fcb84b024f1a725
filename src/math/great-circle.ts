// The rotation that carries one unit vector onto another along their great circle.
// Slide "Great Circle Rotation": n = u × v, w = v × n, rotate about n.
import { assertFinite } from './errors';
import { cosSinOfProduct } from './exponential';
import * as Q from './quaternion';
import type { MutableQuat, Quat } from './quaternion';
import * as V from './vec3';
import type { Vec3 } from './vec3';

/** The slide's orthonormal basis for the plane of u and v: n is the axis, w lies in the plane. */
export interface GreatCircleBasis {
  /** n = u × v / |u × v|, the axis of the great circle's plane. */
  readonly n: Vec3;
  /** w = v × n, the unit vector in the plane perpendicular to v (towards u's side of v: w·u ≥ 0). */
  readonly w: Vec3;
  /** True when u ∥ v (equal or opposite): every great circle through v fits, and n is one of them. */
  readonly degenerate: boolean;
}

/** Below this |u × v| (for unit u, v) the cross product's direction is rounding noise. */
const PARALLEL_EPS = 1e-14;

/**
 * The slide's basis n = u × v, w = v × n, normalized ("Great Circle Rotation"). When u ∥ v the
 * plane is not determined: n is then V.anyPerpendicular(v) and degenerate is true.
 * Throws ZeroLengthError for a zero u or v.
 */
export function greatCircleBasis(u: Vec3, v: Vec3): GreatCircleBasis {
  const a = V.normalize(u);
  const b = V.normalize(v);
  const raw = V.cross(a, b);
  // Remove rounding's component along v, so (v, w, n) is orthonormal to the last digit.
  const c = V.subtract(raw, V.scale(b, V.dot(raw, b)));
  const len = V.length(c);
  const degenerate = !(len > PARALLEL_EPS);
  const n = degenerate ? V.anyPerpendicular(b) : V.scale(c, 1 / len);
  return { n, w: V.cross(b, n), degenerate };
}

/** (w, x, y, z) scaled to unit length, into out (or a new quaternion). */
const unit = (w: number, x: number, y: number, z: number, out?: MutableQuat): Quat =>
  Q.normalize(Q.quat(w, x, y, z), out);

/**
 * The unit quaternion turning u onto v about n = u × v by the angle between them ("Great Circle
 * Rotation"); u, v need not be unit. It is (1 + u·v, u × v) normalized, the half-way quaternion.
 * u = v gives the identity. u = −v gives a half turn about V.anyPerpendicular(u) (every axis
 * perpendicular to u works). Near −v it is built as (half turn u → −u) then (−u → v), so u still
 * lands on v to rounding. Throws ZeroLengthError for a zero vector, never returns NaN.
 */
export function rotationBetween(u: Vec3, v: Vec3, out?: MutableQuat): Quat {
  const a = V.normalize(u);
  const b = V.normalize(v);
  const d = V.dot(a, b);
  const cx = a.y * b.z - a.z * b.y;
  const cy = a.z * b.x - a.x * b.z;
  const cz = a.x * b.y - a.y * b.x;
  if (d > -0.5) return unit(1 + d, cx, cy, cz, out);

  // Near-opposite: 1 + d would lose its digits. First a half turn (0, n) about an axis n ⊥ u,
  // which takes u to −u exactly, then the well-conditioned short turn from −u to v, about −n.
  let nx = cx;
  let ny = cy;
  let nz = cz;
  const along = nx * a.x + ny * a.y + nz * a.z; // remove rounding's component along u
  nx -= along * a.x;
  ny -= along * a.y;
  nz -= along * a.z;
  const len = Math.sqrt(nx * nx + ny * ny + nz * nz);
  let n: Vec3;
  if (len > PARALLEL_EPS) n = V.vec3(nx / len, ny / len, nz / len);
  else n = V.anyPerpendicular(a);
  const halfTurn = Q.quat(0, n.x, n.y, n.z);
  const back = unit(1 - d, -cx, -cy, -cz); // rotationBetween(−u, v) by the half-way formula
  return Q.multiply(back, halfTurn, out);
}

/**
 * The point a fraction t of the way along the great-circle arc from u to v (unit u, v), as the
 * scene draws it ("Great Circle Rotation": u turning onto v). t = 0 gives u, t = 1 gives v.
 * For u = −v the arc goes through the same half turn as rotationBetween. Throws ZeroLengthError
 * for a zero vector, NonFiniteError for a NaN t.
 */
export function greatCirclePoint(u: Vec3, v: Vec3, t: number): Vec3 {
  assertFinite('greatCirclePoint: t', t);
  const a = V.normalize(u);
  const b = V.normalize(v);
  if (t === 0) return a;
  if (t === 1) return b;
  // Angle φ between u and v, and the unit direction p in the plane, perpendicular to u, towards v.
  const q = rotationBetween(a, b);
  const phi = 2 * Math.atan2(Math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z), q.w);
  const axis = Math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  if (axis === 0) return a; // u = v: the arc is a single point
  const n = V.vec3(q.x / axis, q.y / axis, q.z / axis);
  const p = V.cross(n, a);
  const { c, s } = cosSinOfProduct(t, phi); // cos tφ, sin tφ, for any finite t
  return V.vec3(a.x * c + p.x * s, a.y * c + p.y * s, a.z * c + p.z * s);
}
