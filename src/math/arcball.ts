// The arcball: screen points lifted onto a unit ball, and the quaternion of a drag between two of them.
// Slides "Arcball Controller", "2D to 3D", "Computing a Quaternion", "Arcball Version".
import { assertFinite, ZeroLengthError } from './errors';
import { rotationBetween } from './great-circle';
import * as Q from './quaternion';
import { binaryExponent, ldexp } from './scaling';
import type { MutableQuat, Quat } from './quaternion';
import * as V from './vec3';
import type { Vec3 } from './vec3';

/** Throws ZeroLengthError unless the canvas has a positive, finite size. */
function assertSize(width: number, height: number): void {
  if (!(width > 0 && height > 0 && Number.isFinite(width) && Number.isFinite(height))) {
    throw new ZeroLengthError(
      `the arcball needs a canvas of positive size, got ${width} × ${height}`,
    );
  }
}

/** Lifts a point (x′, y′) of the unit disc onto the ball; outside the circle it goes to the rim, z = 0. */
function lift(x: number, y: number): Vec3 {
  const r2 = x * x + y * y;
  if (r2 <= 1) return V.vec3(x, y, Math.sqrt(1 - r2));
  // Far outside, r² overflows: the rim point is the direction of (x′, y′)·2^−k (exact).
  if (!(r2 < 1e300)) return rim(x, y);
  const r = Math.sqrt(r2);
  return V.vec3(x / r, y / r, 0);
}

/** The rim point (x, y)/|(x, y)|, z = 0, for finite (x, y) ≠ 0 of any size. */
function rim(x: number, y: number): Vec3 {
  const k = binaryExponent(x, y);
  const sx = ldexp(x, -k);
  const sy = ldexp(y, -k);
  const r = Math.hypot(sx, sy);
  return V.vec3(sx / r, sy / r, 0);
}

/** A quotient n/d (d > 0, both finite) as [mantissa, exponent], n/d = m·2^e, so it cannot overflow. */
function quotient(n: number, d: number): [number, number] {
  if (n === 0) return [0, 0]; // 0·2^0: no exponent from the divisor
  const en = binaryExponent(n);
  const ed = binaryExponent(d);
  return [ldexp(n, -en) / ldexp(d, -ed), en - ed];
}

/**
 * lift(a·2^ea − 1, 1 − b·2^eb) for the ball's scaled coordinates given as mantissa and exponent:
 * the cold path of the arcball maps, where x′ or y′ overflows (a point far off a tiny canvas, or a
 * canvas so small that 0.5·width is rounded). Beyond 2^1000 the ∓1 is below the last digit.
 */
function liftScaled(a: number, ea: number, b: number, eb: number): Vec3 {
  if (ea < 1000 && eb < 1000) return lift(ldexp(a, ea) - 1, 1 - ldexp(b, eb));
  const e = Math.max(ea, eb);
  return rim(ldexp(a, ea - e) - ldexp(1, -e), ldexp(1, -e) - ldexp(b, eb - e));
}

/**
 * The screen point (px, py), in pixels from the top-left of a width × height canvas, on the unit
 * ball ("2D to 3D", corrected per ERRATA #7): x′ = px/(0.5w) − 1, y′ = 1 − py/(0.5h) (screen y grows
 * down), z = √(1 − x′² − y′²). Outside the unit circle the point is pushed onto the rim (z = 0).
 * Like the slide, x and y are scaled separately, so on a non-square canvas the ball is an ellipse;
 * see screenToBallInCircle for a round ball. Throws NonFiniteError / ZeroLengthError on bad input.
 */
export function screenToBall(px: number, py: number, width: number, height: number): Vec3 {
  assertFinite('screenToBall: the pointer position', px, py);
  assertSize(width, height);
  const x = px / (0.5 * width);
  const y = py / (0.5 * height);
  // Fast path: a canvas not absurdly small (0.5·size is exact) and quotients that did not overflow.
  if (width > 1e-300 && height > 1e-300 && x - x + (y - y) === 0) return lift(x - 1, 1 - y);
  // px/(0.5w) = 2px/w, as mantissa and exponent: exact halving is not available for subnormal w.
  const [a, ea] = quotient(px, width);
  const [b, eb] = quotient(py, height);
  return liftScaled(a, ea + 1, b, eb + 1);
}

/**
 * The screen point (px, py) on a round ball of `radius` pixels centred at (cx, cy), screen y down
 * ("2D to 3D", for a ball drawn as a circle on a canvas of any shape). Outside → the rim.
 */
export function screenToBallInCircle(
  px: number,
  py: number,
  cx: number,
  cy: number,
  radius: number,
): Vec3 {
  assertFinite('screenToBallInCircle: the pointer position', px, py, cx, cy);
  assertSize(radius, radius);
  const x = (px - cx) / radius;
  const y = (cy - py) / radius;
  if (x - x + (y - y) === 0) return lift(x, y);
  // px − cx or the quotient overflowed: halve the differences (exact for such large numbers).
  const [a, ea] = quotient(0.5 * px - 0.5 * cx, radius);
  const [b, eb] = quotient(0.5 * cy - 0.5 * py, radius);
  return rim(ldexp(a, ea + 1 - Math.max(ea, eb)), ldexp(b, eb + 1 - Math.max(ea, eb)));
}

/**
 * The "follow the cursor" drag quaternion q = sqrt(−qv qu) ("Computing a Quaternion"), for ball
 * points u, v: −qv qu = (u·v, u × v), and its square root turns u onto v by θ, the angle between
 * them, about u × v. So the object moves with the cursor (the slide's sqrt(−qv)·sqrt(qu) split is
 * wrong, ERRATA #8). Equal to rotationBetween(u, v): u = v gives 1, u = −v a half turn about an
 * axis perpendicular to u. Throws ZeroLengthError for a zero vector; never NaN.
 */
export function followCursorQuat(u: Vec3, v: Vec3, out?: MutableQuat): Quat {
  return rotationBetween(u, v, out);
}

/**
 * Shoemake's drag quaternion q = qv qu⁻¹ ("Arcball Version"), with qu = (0, u), qv = (0, v) for
 * unit u, v (normalized first): q = (u·v, u × v). It turns about u × v by 2θ, twice the angle
 * between u and v, and drags compose without depending on the path. u = v gives 1; u = −v gives −1,
 * a full 360° turn, which is the identity rotation. Throws ZeroLengthError for a zero vector.
 */
export function shoemakeQuat(u: Vec3, v: Vec3, out?: MutableQuat): Quat {
  const a = V.normalize(u);
  const b = V.normalize(v);
  // (0, b)(0, a)⁻¹ = (0, b)(0, −a) = (b·a, −b × a) = (a·b, a × b)
  return Q.normalize(Q.multiply(Q.fromVector(b), Q.conjugate(Q.fromVector(a))), out);
}

/**
 * Composes a drag onto the orientation it started from ("Arcball Version": q_total = q_drag q_start),
 * renormalized so that |q| stays 1 over any number of drags. Allocation-free with `out` (may alias).
 * Throws ZeroLengthError / NonFiniteError if either input is zero or not finite.
 */
export function composeDrag(drag: Quat, start: Quat, out?: MutableQuat): Quat {
  const n = Q.squaredNorm(drag) * Q.squaredNorm(start);
  if (n > 1e-200 && n < 1e200) return Q.normalize(Q.multiply(drag, start, out), out);
  // Far from unit: the product's direction from exactly scaled copies (or the named error).
  Q.assertFiniteQuat('composeDrag: drag', drag);
  Q.assertFiniteQuat('composeDrag: start', start);
  const unit = (q: Quat): Quat => Q.scaledBy(q, -binaryExponent(q.w, q.x, q.y, q.z));
  return Q.normalize(Q.multiply(unit(drag), unit(start)), out);
}

/**
 * Shoemake's axis constraint ("Arcball Controller", as in Shoemake's paper): the ball point p
 * projected onto the plane through the centre perpendicular to `axis`, back on the ball. Drags
 * between constrained points turn about `axis` only. As in the paper, a projection on the back half
 * (z < 0) is flipped to the front. A point on the axis has no projection: then a fixed unit vector
 * perpendicular to the axis is returned (V.anyPerpendicular). Throws ZeroLengthError for a zero axis.
 */
export function constrainToAxis(p0: Vec3, axis: Vec3): Vec3 {
  const a = V.normalize(axis);
  assertFinite('constrainToAxis: p0', p0.x, p0.y, p0.z);
  // Only p's direction matters: scale it (exactly) to components near 1.
  const k = binaryExponent(p0.x, p0.y, p0.z);
  const p = V.vec3(ldexp(p0.x, -k), ldexp(p0.y, -k), ldexp(p0.z, -k));
  let along = V.dot(p, a);
  let x = p.x - along * a.x;
  let y = p.y - along * a.y;
  let z = p.z - along * a.z;
  along = x * a.x + y * a.y + z * a.z; // a second pass removes what rounding left along the axis
  x -= along * a.x;
  y -= along * a.y;
  z -= along * a.z;
  const len = Math.sqrt(x * x + y * y + z * z);
  if (!(len > 1e-12 * Math.max(1, V.length(p)))) return V.anyPerpendicular(a);
  const s = z < 0 ? -1 / len : 1 / len;
  return V.vec3(x * s, y * s, z * s);
}

/**
 * The rotation angle (radians, in [0, π]) of a unit quaternion, sign-blind: the turn the object makes
 * (the scene's readouts: θ for followCursorQuat, 2θ for shoemakeQuat).
 */
export function turnAngle(q: Quat): number {
  Q.assertFiniteQuat('turnAngle: q', q);
  const r = Math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  if (r > 1e-150 && r < 1e150) return 2 * Math.atan2(r, Math.abs(q.w));
  const u = Q.scaledBy(q, -binaryExponent(q.w, q.x, q.y, q.z)); // |v| would under- or overflow
  return 2 * Math.atan2(Math.hypot(u.x, u.y, u.z), Math.abs(u.w));
}
