// Interpolating rotations: slerp and nlerp, the quaternion exponential and its relatives, the
// lecture's n-step root, and the naive lerps (of Euler angles, of matrices) the app compares them to.
// Slides "Spherical Interpolation", "Exponential Solution", "Interpolation Hack", "Keyframe Interpolation".
import { assertFinite, NonFiniteError, ZeroLengthError } from './errors';
import type { EulerAngles } from './euler';
import type { Mat3 } from './mat3';
import * as Q from './quaternion';
import type { MutableQuat, Quat } from './quaternion';

/**
 * Which arc to take between q0 and q1. 'shortest' flips q1 to −q1 when q0·q1 < 0 (same rotation,
 * shorter arc); 'as-given' keeps the sign, so the app can show the long way round ("Uniqueness").
 */
export type SlerpPath = 'shortest' | 'as-given';

/** Writes the components into `out` if given, else returns a new quaternion. */
function write(w: number, x: number, y: number, z: number, out?: MutableQuat): Quat {
  if (!out) return { w, x, y, z };
  out.w = w;
  out.x = x;
  out.y = y;
  out.z = z;
  return out;
}

/** Below this |q0 + q1|, q1 is taken as exactly −q0 and the arc's plane is chosen (see slerp). */
const ANTIPODAL_EPS = 1e-8;

/**
 * Spherical linear interpolation ("Spherical Interpolation": quaternions rotate on great circles):
 * q0 sin((1−t)Ω)/sin Ω + q1 sin(tΩ)/sin Ω for unit q0, q1 at 4-D angle Ω, so the object turns at
 * constant angular speed. Exact at the ends: t = 0 returns q0's components, t = 1 returns q1's
 * (or −q1's, when 'shortest' flipped it). Ω = acos(q0·q1) while cos Ω < 0.9; nearer, from
 * |q0 − q1| = 2 sin(Ω/2), which keeps every digit when q0 ≈ q1. With 'as-given' and q0·q1 < 0 the long
 * arc is taken; for q1 = −q0 (to 1e-8) it continues about q0's own axis (x if q0 = ±1): a full
 * extra 360° turn. Allocation-free with `out`, which may alias q0 or q1. Throws NonFiniteError
 * for NaN or ±Infinity in q0, q1 or t.
 */
export function slerp(q0: Quat, q1: Quat, t: number, path?: SlerpPath, out?: MutableQuat): Quat {
  // Kept small, with small helpers, so V8 inlines it and calls with `out` allocate nothing.
  // `path` undefined means 'shortest'.
  const d = Q.dot(q0, q1);
  if (!(d - d + (t - t) === 0)) throwNonFinite(q0, q1, t); // NaN or ±Infinity anywhere
  if (d < 0 && path === 'as-given') return slerpLongArc(q0, q1, t, out);
  const sign = d < 0 ? -1 : 1; // −q1 is the same rotation as q1, on the short arc
  if (t === 0) return scaleInto(q0, 1, out);
  if (t === 1) return scaleInto(q1, sign, out);
  const cos = sign * d; // cos Ω, in [0, 1]
  let omega: number;
  let invSin: number;
  if (cos < 0.9) {
    omega = Math.acos(cos); // well-conditioned here: |acos′| < 2.3
    invSin = 1 / Math.sqrt(1 - cos * cos);
  } else {
    // Near q0 = q1, 1 − cos Ω has lost its digits; |q0 − q1| = 2 sin(Ω/2) has not.
    const m = chord(q0, q1, sign);
    if (m === 0) return scaleInto(q0, 1, out); // q0 = q1: every t gives q0
    omega = 2 * Math.asin(0.5 * m);
    invSin = 1 / (m * Math.sqrt(1 - 0.25 * m * m)); // 1/sin Ω = 1/(2 sin(Ω/2) cos(Ω/2))
  }
  return combine(
    q0,
    Math.sin((1 - t) * omega) * invSin,
    q1,
    sign * Math.sin(t * omega) * invSin,
    out,
  );
}

/** |a − s·b|, the chord between a and s·b (s = ±1), from differences so no digit is lost. */
function chord(a: Quat, b: Quat, s: number): number {
  const dw = a.w - s * b.w;
  const dx = a.x - s * b.x;
  const dy = a.y - s * b.y;
  const dz = a.z - s * b.z;
  return Math.sqrt(dw * dw + dx * dx + dy * dy + dz * dz);
}

/** slerp's check, out of line: throws NonFiniteError naming the input that is not finite. */
function throwNonFinite(q0: Quat, q1: Quat, t: number): never {
  Q.assertFiniteQuat('slerp: q0', q0);
  Q.assertFiniteQuat('slerp: q1', q1);
  assertFinite('slerp: t', t);
  throw new NonFiniteError('slerp: q0·q1 overflowed'); // finite inputs whose dot product is ±Infinity
}

/** s·q into out (or a new quaternion), s = ±1: slerp's exact ends, signed zeros included. */
function scaleInto(q: Quat, s: number, out?: MutableQuat): Quat {
  return write(s * q.w, s * q.x, s * q.y, s * q.z, out);
}

/** ka·a + kb·b into out (or a new quaternion). */
function combine(a: Quat, ka: number, b: Quat, kb: number, out?: MutableQuat): Quat {
  return write(
    ka * a.w + kb * b.w,
    ka * a.x + kb * b.x,
    ka * a.y + kb * b.y,
    ka * a.z + kb * b.z,
    out,
  );
}

/**
 * slerp the long way (as given, q0·q1 < 0, so Ω > 90°): q0 cos tΩ + e sin tΩ, with e the unit
 * direction of q1 − (q0·q1)q0 made exactly perpendicular to q0, and Ω = 2 atan2(|q0 − q1|, |q0 + q1|).
 * Dividing by a small sin Ω, as the short-arc formula does, would cost digits near Ω = 180°.
 */
function slerpLongArc(q0: Quat, q1: Quat, t: number, out?: MutableQuat): Quat {
  const { w: aw, x: ax, y: ay, z: az } = q0;
  const { w: bw, x: bx, y: by, z: bz } = q1;
  if (t === 0) return write(aw, ax, ay, az, out);
  if (t === 1) return write(bw, bx, by, bz, out);
  const p = Math.hypot(aw + bw, ax + bx, ay + by, az + bz); // 2 cos(Ω/2), small near q1 = −q0
  if (p < ANTIPODAL_EPS) return slerpAntipodal(aw, ax, ay, az, t, out);
  const angle = 2 * t * Math.atan2(Math.hypot(aw - bw, ax - bx, ay - by, az - bz), p);
  let d = aw * bw + ax * bx + ay * by + az * bz;
  let ew = bw - d * aw;
  let ex = bx - d * ax;
  let ey = by - d * ay;
  let ez = bz - d * az;
  d = aw * ew + ax * ex + ay * ey + az * ez; // a second pass removes what rounding left along q0
  ew -= d * aw;
  ex -= d * ax;
  ey -= d * ay;
  ez -= d * az;
  const inv = 1 / Math.sqrt(ew * ew + ex * ex + ey * ey + ez * ez);
  const c = Math.cos(angle);
  const s = Math.sin(angle) * inv;
  return write(aw * c + ew * s, ax * c + ex * s, ay * c + ey * s, az * c + ez * s, out);
}

/** slerp from q0 to −q0: q0·exp(πt n), n = q0's axis (x if none). A full turn as t runs 0 → 1. */
function slerpAntipodal(
  w: number,
  x: number,
  y: number,
  z: number,
  t: number,
  out?: MutableQuat,
): Quat {
  const r = Math.sqrt(x * x + y * y + z * z);
  // p = q0·(0, n) with n = v/|v| is (−|v|, w n): 4-D perpendicular to q0, on the circle through ±1.
  // For q0 = (w, 0) there is no axis; n = x gives p = (0, w, 0, 0).
  const pw = r > 0 ? -r : 0;
  const px = r > 0 ? (w * x) / r : w;
  const py = r > 0 ? (w * y) / r : 0;
  const pz = r > 0 ? (w * z) / r : 0;
  const c = Math.cos(Math.PI * t);
  const s = Math.sin(Math.PI * t);
  return write(w * c + pw * s, x * c + px * s, y * c + py * s, z * c + pz * s, out);
}

/**
 * Normalized linear interpolation: (1−t)q0 + t q1, normalized. Cheaper than slerp, same path, but
 * uneven speed (the scene's speed plot shows it). Same `path` rule and exact ends as slerp.
 * Throws ZeroLengthError where the chord passes through 0 ('as-given', q1 = −q0, t = ½).
 */
export function nlerp(
  q0: Quat,
  q1: Quat,
  t: number,
  path: SlerpPath = 'shortest',
  out?: MutableQuat,
): Quat {
  const s = path === 'shortest' && Q.dot(q0, q1) < 0 ? -1 : 1;
  if (t === 0) return write(q0.w, q0.x, q0.y, q0.z, out);
  if (t === 1) return write(s * q1.w, s * q1.x, s * q1.y, s * q1.z, out);
  const u = 1 - t;
  const v = s * t;
  return Q.normalize(
    write(u * q0.w + v * q1.w, u * q0.x + v * q1.x, u * q0.y + v * q1.y, u * q0.z + v * q1.z, out),
    out,
  );
}

/**
 * The rotation angle (radians, in [0, π]) that takes orientation q0 to q1, sign-blind: the turn of
 * q1 q0⁻¹. Used for the angular-speed plots ("Keyframe Interpolation"). Unit q0, q1.
 */
export function rotationAngleBetween(q0: Quat, q1: Quat): number {
  Q.assertFiniteQuat('rotationAngleBetween: q0', q0);
  Q.assertFiniteQuat('rotationAngleBetween: q1', q1);
  const m = Math.hypot(q0.w - q1.w, q0.x - q1.x, q0.y - q1.y, q0.z - q1.z);
  const p = Math.hypot(q0.w + q1.w, q0.x + q1.x, q0.y + q1.y, q0.z + q1.z);
  return 4 * Math.atan2(Math.min(m, p), Math.max(m, p));
}

/**
 * The quaternion exponential ("Exponential Solution"): exp(w, v) = e^w (cos|v|, v/|v| sin|v|), so
 * exp(0, θv) = (cos θ, v sin θ) for unit v. Throws NonFiniteError for NaN input or overflow.
 */
export function exp(q: Quat, out?: MutableQuat): Quat {
  Q.assertFiniteQuat('exp: q', q);
  const r = Math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  const e = Math.exp(q.w);
  const k = r === 0 ? 0 : (e * Math.sin(r)) / r;
  assertFinite('exp(q)', e);
  return write(e * Math.cos(r), k * q.x, k * q.y, k * q.z, out);
}

/**
 * The principal logarithm ("Exponential Solution"): log q = (ln|q|, v/|v| · φ), φ = atan2(|v|, w) in
 * [0, π]; for unit q = (cos θ, v sin θ) it is (0, θv). A negative real q has no preferred axis:
 * the x axis is used, log(−s) = (ln s, π, 0, 0). Throws ZeroLengthError for q = 0.
 */
export function log(q: Quat, out?: MutableQuat): Quat {
  Q.assertFiniteQuat('log: q', q);
  const n = Q.length(q);
  if (n === 0)
    throw new ZeroLengthError('log(0) is undefined: the zero quaternion has no logarithm');
  const r = Math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  const ln = Math.log(n);
  if (r === 0) return q.w > 0 ? write(ln, 0, 0, 0, out) : write(ln, Math.PI, 0, 0, out);
  const k = Math.atan2(r, q.w) / r;
  return write(ln, k * q.x, k * q.y, k * q.z, out);
}

/**
 * q^t = exp(t log q), principal branch ("Exponential Solution"): for q = |q|(cos θ, v sin θ),
 * q^t = |q|^t (cos tθ, v sin tθ). A negative real q uses the x axis, as log does.
 * Throws ZeroLengthError for q = 0, NonFiniteError for NaN input or t.
 */
export function pow(q: Quat, t: number, out?: MutableQuat): Quat {
  Q.assertFiniteQuat('pow: q', q);
  assertFinite('pow: t', t);
  const n = Q.length(q);
  if (n === 0) throw new ZeroLengthError('pow(0, t) is not defined here: 0 has no logarithm');
  const r = Math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  const nt = Math.pow(n, t);
  if (r === 0 && q.w > 0) return write(nt, 0, 0, 0, out);
  const phi = r === 0 ? Math.PI : Math.atan2(r, q.w);
  const c = nt * Math.cos(t * phi);
  const s = nt * Math.sin(t * phi);
  if (r === 0) return write(c, s, 0, 0, out); // negative real: about the x axis
  return write(c, (s * q.x) / r, (s * q.y) / r, (s * q.z) / r, out);
}

/**
 * The principal square root, s² = q ("Computing a Quaternion": sqrt(−qv qu)). Without trigonometry:
 * sqrt(q) = √|q| · (q + |q|)/|q + |q||, the half-way point between q and |q|. For unit q = (cos θ, v sin θ)
 * it is (cos θ/2, v sin θ/2). A negative real q uses the x axis: sqrt(−s) = (0, √s, 0, 0).
 * sqrt(0) = 0. Throws NonFiniteError for NaN or ±Infinity.
 */
export function sqrt(q: Quat, out?: MutableQuat): Quat {
  Q.assertFiniteQuat('sqrt: q', q);
  const n = Q.length(q);
  if (n === 0) return write(0, 0, 0, 0, out);
  const r2 = q.x * q.x + q.y * q.y + q.z * q.z;
  // w + |q|, without cancellation when w ≈ −|q|: (w + n)(n − w) = n² − w² = r².
  const s = q.w >= 0 ? q.w + n : r2 / (n - q.w);
  const len = Math.sqrt(s * s + r2);
  const root = Math.sqrt(n);
  if (len === 0) return write(0, root, 0, 0, out); // q = −n: no preferred axis
  const k = root / len;
  return write(s * k, q.x * k, q.y * k, q.z * k, out);
}

/** Throws RangeError unless n is a positive integer (a number of steps, or a root's index). */
function assertStepCount(what: string, n: number): void {
  if (!Number.isInteger(n) || n < 1)
    throw new RangeError(`${what}: n must be a positive integer, got ${n}`);
}

/**
 * The principal n-th root r with rⁿ = q ("Exponential Solution": r = ⁿ√q), r = q^(1/n).
 * Throws RangeError unless n is a positive integer, ZeroLengthError for q = 0.
 */
export function nthRoot(q: Quat, n: number, out?: MutableQuat): Quat {
  assertStepCount('nthRoot', n);
  return n === 1 ? write(q.w, q.x, q.y, q.z, out) : pow(q, 1 / n, out);
}

/**
 * The lecture's step ("Interpolation Hack"): for q = (cos θ, v sin θ), r = (cos θ/n, v sin θ/n), so
 * applying r n times applies q. q is normalized first; θ = atan2(|v|, w) is in [0, π]. For q = −1
 * (θ = π, any axis) the x axis is used. Throws RangeError unless n is a positive integer.
 */
export function nStep(q: Quat, n: number, out?: MutableQuat): Quat {
  assertStepCount('nStep', n);
  const u = Q.normalize(q);
  const sinTheta = Math.sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
  const theta = Math.atan2(sinTheta, u.w);
  const c = Math.cos(theta / n);
  const s = Math.sin(theta / n);
  if (sinTheta === 0) return u.w > 0 ? write(1, 0, 0, 0, out) : write(c, s, 0, 0, out);
  const k = s / sinTheta;
  return write(c, u.x * k, u.y * k, u.z * k, out);
}

/**
 * The n + 1 poses of the n-step path from q0 to q1 ("Interpolation Hack", the scene's ghost copies):
 * rᵏ q0 for k = 0 … n, with r = nStep(q1 q0⁻¹, n) on the short arc. The last is q1 (or −q1) to rounding.
 */
export function nStepPoses(q0: Quat, q1: Quat, n: number): Quat[] {
  assertStepCount('nStepPoses', n);
  const a = Q.isUnit(q0) ? q0 : Q.normalize(q0);
  let total = Q.multiply(Q.normalize(q1), Q.conjugate(a));
  if (total.w < 0) total = Q.scale(total, -1);
  const poses: Quat[] = [a];
  for (let k = 1; k <= n; k++) poses.push(Q.multiply(pow(total, k / n), a));
  return poses;
}

/**
 * Component-by-component lerp of Euler angles, (1−t)a + t b ("Keyframe Interpolation": the
 * intermediate (n, n, 0)). Exact at t = 0 and t = 1. Its path wanders; slerp's does not.
 * Throws NonFiniteError for NaN or ±Infinity.
 */
export function lerpEuler(a: EulerAngles, b: EulerAngles, t: number): EulerAngles {
  assertFinite('lerpEuler: the angles and t', a.x, a.y, a.z, b.x, b.y, b.z, t);
  const u = 1 - t;
  return { x: u * a.x + t * b.x, y: u * a.y + t * b.y, z: u * a.z + t * b.z };
}

/**
 * Entry-by-entry lerp of two 3×3 matrices, (1−t)A + tB. Not a rotation in between: the object
 * shears and shrinks (the interpolation scene shows why slerp is used instead). Exact at t = 0, 1.
 * Throws NonFiniteError for NaN or ±Infinity.
 */
export function lerpMatrix(a: Mat3, b: Mat3, t: number): Mat3 {
  assertFinite('lerpMatrix: the entries and t', ...a, ...b, t);
  const u = 1 - t;
  const at = (i: number): number => u * a[i]! + t * b[i]!;
  return [at(0), at(1), at(2), at(3), at(4), at(5), at(6), at(7), at(8)];
}
