// The quaternion exponential and its relatives: exp, log, pow, square and n-th roots, and the
// lecture's n-step root. Slides "Exponential Solution" and "Interpolation Hack". Re-exported by
// interpolation.ts, where the app imports them from.
import { assertFinite, ZeroLengthError } from './errors';
import * as Q from './quaternion';
import { writeQuat, type MutableQuat, type Quat } from './quaternion';
import * as V from './vec3';
import type { MutableVec3, Vec3 } from './vec3';

/** axisOf's result: a module-level scratch vector, so that the hot paths allocate nothing. */
const axisScratch: MutableVec3 = { x: 0, y: 0, z: 0 };

/**
 * The unit axis v/|v| of q's vector part, given r = |v| > 0 (in a scratch vector: read it at once).
 * A subnormal v carries few significant bits, and so would v/r: V.normalize scales it up exactly
 * first. So φ·axis never overflows as (φ/r)·v would, and the axis has length 1 however tiny v is.
 */
const axisOf = (q: Quat, r: number): Vec3 =>
  r >= 1e-290 ? V.writeVec3(q.x / r, q.y / r, q.z / r, axisScratch) : V.normalize(q, axisScratch); // q's x, y, z are its vector part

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
  return writeQuat(e * Math.cos(r), k * q.x, k * q.y, k * q.z, out);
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
  const r = Math.hypot(q.x, q.y, q.z); // hypot: a tiny |v| does not underflow to a wrong length
  const ln = Math.log(n);
  if (r === 0) return q.w > 0 ? writeQuat(ln, 0, 0, 0, out) : writeQuat(ln, Math.PI, 0, 0, out);
  const phi = Math.atan2(r, q.w);
  const a = axisOf(q, r);
  return writeQuat(ln, phi * a.x, phi * a.y, phi * a.z, out);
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
  const r = Math.hypot(q.x, q.y, q.z); // as in log
  const nt = Math.pow(n, t);
  if (r === 0 && q.w > 0) return writeQuat(nt, 0, 0, 0, out);
  const phi = r === 0 ? Math.PI : Math.atan2(r, q.w);
  const c = nt * Math.cos(t * phi);
  const s = nt * Math.sin(t * phi);
  if (r === 0) return writeQuat(c, s, 0, 0, out); // negative real: about the x axis
  const a = axisOf(q, r);
  return writeQuat(c, s * a.x, s * a.y, s * a.z, out);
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
  if (n === 0) return writeQuat(0, 0, 0, 0, out);
  const r = Math.hypot(q.x, q.y, q.z); // as in log
  // w + |q|, without cancellation when w ≈ −|q|: (w + n)(n − w) = n² − w² = r² (r·(r/…): no underflow).
  const s = q.w >= 0 ? q.w + n : r * (r / (n - q.w));
  const len = Math.hypot(s, r);
  const root = Math.sqrt(n);
  if (len === 0) return writeQuat(0, root, 0, 0, out); // q = −n: no preferred axis
  if (r === 0) return writeQuat(root, 0, 0, 0, out); // positive real
  // The unit direction (s, v)/len, then √|q|: root/len overflows when len is subnormal.
  const a = axisOf(q, r);
  const k = root * (r / len);
  return writeQuat(root * (s / len), k * a.x, k * a.y, k * a.z, out);
}

/** Throws RangeError unless n is a positive integer (a number of steps, or a root's index). */
export function assertStepCount(what: string, n: number): void {
  if (!Number.isInteger(n) || n < 1)
    throw new RangeError(`${what}: n must be a positive integer, got ${n}`);
}

/**
 * The principal n-th root r with rⁿ = q ("Exponential Solution": r = ⁿ√q), r = q^(1/n).
 * Throws RangeError unless n is a positive integer, ZeroLengthError for q = 0.
 */
export function nthRoot(q: Quat, n: number, out?: MutableQuat): Quat {
  assertStepCount('nthRoot', n);
  return n === 1 ? writeQuat(q.w, q.x, q.y, q.z, out) : pow(q, 1 / n, out);
}

/**
 * The lecture's step ("Interpolation Hack"): for q = (cos θ, v sin θ), r = (cos θ/n, v sin θ/n), so
 * applying r n times applies q. q is normalized first; θ = atan2(|v|, w) is in [0, π]. For q = −1
 * (θ = π, any axis) the x axis is used. Throws RangeError unless n is a positive integer.
 */
export function nStep(q: Quat, n: number, out?: MutableQuat): Quat {
  assertStepCount('nStep', n);
  const u = Q.normalize(q);
  const sinTheta = Math.hypot(u.x, u.y, u.z); // as in log
  const theta = Math.atan2(sinTheta, u.w);
  const c = Math.cos(theta / n);
  const s = Math.sin(theta / n);
  if (sinTheta === 0) return u.w > 0 ? writeQuat(1, 0, 0, 0, out) : writeQuat(c, s, 0, 0, out);
  const a = axisOf(u, sinTheta);
  return writeQuat(c, s * a.x, s * a.y, s * a.z, out);
}
