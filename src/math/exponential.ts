// The quaternion exponential and its relatives: exp, log, pow, square and n-th roots, and the
// lecture's n-step root. Slides "Exponential Solution" and "Interpolation Hack". Re-exported by
// interpolation.ts, where the app imports them from.
import { assertFinite, NonFiniteError, ZeroLengthError } from './errors';
import * as Q from './quaternion';
import { writeQuat, type MutableQuat, type Quat } from './quaternion';
import { binaryExponent } from './scaling';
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
  r >= 1e-290 && r <= 1e290
    ? V.writeVec3(q.x / r, q.y / r, q.z / r, axisScratch)
    : V.normalize(q, axisScratch); // q's x, y, z are its vector part; V.normalize scales exactly

/** ln|q| for finite q ≠ 0, from q·2^−k (exact) so that no square under- or overflows. */
function logLength(q: Quat): number {
  const k = binaryExponent(q.w, q.x, q.y, q.z);
  return Math.log(Q.length(Q.scaledBy(q, -k))) + k * Math.LN2;
}

/** |v| of q's vector part, from an exactly scaled copy: finite and accurate for any finite q. */
function vectorLength(q: Quat): number {
  const k = binaryExponent(q.x, q.y, q.z);
  const s = Q.scaledBy(q, -k);
  return Math.hypot(s.x, s.y, s.z) * 2 ** k; // k ≤ 1023 here, so 2^k is a double
}

/** Where cosSinOfProduct leaves cos and sin (read at once). */
const angleScratch = { c: 0, s: 0 };

/**
 * cos(tφ) and sin(tφ) for any finite t and φ in [0, 2π] (in a scratch: read it at once; internal to
 * src/math, "Exponential Solution"). Where tφ overflows it takes α = (t/8)φ and doubles the angle
 * three times. (For |tφ| ≫ 1 the angle is only as good as φ's last digit times t: the result is a
 * point on the unit circle, not an accurate one; the problem itself is that ill-conditioned.)
 */
export function cosSinOfProduct(t: number, phi: number): { c: number; s: number } {
  const a = t * phi;
  if (Number.isFinite(a)) {
    angleScratch.c = Math.cos(a);
    angleScratch.s = Math.sin(a);
    return angleScratch;
  }
  const b = (t / 8) * phi;
  let c = Math.cos(b);
  let s = Math.sin(b);
  for (let i = 0; i < 3; i++) [c, s] = [c * c - s * s, 2 * s * c];
  angleScratch.c = c;
  angleScratch.s = s;
  return angleScratch;
}

/**
 * m·(c, s·a) for m = e^L and a unit axis a, into out: where e^L alone overflows but the product
 * may not (L just above ln 1.8e308), as (h·c)·h with h = e^(L/2). Throws NonFiniteError naming
 * `what` when a component is beyond the double range.
 */
function polarInto(
  what: string,
  L: number,
  c: number,
  s: number,
  a: Vec3,
  out?: MutableQuat,
): Quat {
  const m = Math.exp(L);
  let w: number, x: number, y: number, z: number; // prettier-ignore
  if (Number.isFinite(m)) {
    const ms = m * s;
    [w, x, y, z] = [m * c, ms * a.x, ms * a.y, ms * a.z];
  } else {
    const h = Math.exp(L / 2);
    [w, x, y, z] = [h * c * h, h * (s * a.x) * h, h * (s * a.y) * h, h * (s * a.z) * h];
  }
  const r = Q.quat(w, x, y, z);
  if (!Q.isFiniteQuat(r)) throw new NonFiniteError(`${what} overflows the double range`);
  return writeQuat(w, x, y, z, out);
}

/**
 * The quaternion exponential ("Exponential Solution"): exp(w, v) = e^w (cos|v|, v/|v| sin|v|), so
 * exp(0, θv) = (cos θ, v sin θ) for unit v. Throws NonFiniteError for NaN or ±Infinity in q, or
 * when the result is beyond the double range (w above about 709.8).
 */
export function exp(q: Quat, out?: MutableQuat): Quat {
  Q.assertFiniteQuat('exp: q', q);
  const r2 = q.x * q.x + q.y * q.y + q.z * q.z;
  // Fast path: |w| < 230 keeps e^w·sin|v|/|v| a normal number, and |v|² does not overflow. (A |v|²
  // that underflows is harmless: then sin|v|/|v| = 1, and the vector part is e^w v to rounding.)
  if (!(q.w > -230 && q.w < 230 && r2 < 1e290)) return expCarefully(q, out);
  const r = Math.sqrt(r2);
  const e = Math.exp(q.w);
  const k = r === 0 ? 0 : (e * Math.sin(r)) / r;
  return writeQuat(e * Math.cos(r), k * q.x, k * q.y, k * q.z, out);
}

/** exp's cold path: |v| from a scaled copy, e^w·(cos|v|, sin|v| v̂) without intermediate overflow. */
function expCarefully(q: Quat, out?: MutableQuat): Quat {
  const r = vectorLength(q);
  const a = r === 0 ? V.X_AXIS : axisOf(q, r);
  return polarInto(`exp(q) for q = ${Q.describe(q)}`, q.w, Math.cos(r), Math.sin(r), a, out);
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
  if (!(n > 1e-290 && n < 1e290)) return logCarefully(q, out);
  const r = Math.hypot(q.x, q.y, q.z); // hypot: a tiny |v| does not underflow to a wrong length
  const ln = Math.log(n);
  if (r === 0) return q.w > 0 ? writeQuat(ln, 0, 0, 0, out) : writeQuat(ln, Math.PI, 0, 0, out);
  const phi = Math.atan2(r, q.w);
  const a = axisOf(q, r);
  return writeQuat(ln, phi * a.x, phi * a.y, phi * a.z, out);
}

/**
 * log's cold path, for |q| outside 1e±290 (where hypot overflows, or rounds a subnormal length):
 * ln|q| and the angle from q·2^−k (exact), the axis from q's own vector part, however small.
 */
function logCarefully(q: Quat, out?: MutableQuat): Quat {
  const ln = logLength(q);
  if (q.x === 0 && q.y === 0 && q.z === 0)
    return q.w > 0 ? writeQuat(ln, 0, 0, 0, out) : writeQuat(ln, Math.PI, 0, 0, out);
  const s = Q.scaledBy(q, -binaryExponent(q.w, q.x, q.y, q.z));
  const phi = Math.atan2(Math.hypot(s.x, s.y, s.z), s.w);
  const a = V.normalize(q, axisScratch); // q's x, y, z: its vector part
  return writeQuat(ln, phi * a.x, phi * a.y, phi * a.z, out);
}

/**
 * q^t = exp(t log q), principal branch ("Exponential Solution"): for q = |q|(cos θ, v sin θ),
 * q^t = |q|^t (cos tθ, v sin tθ). A negative real q uses the x axis, as log does.
 * Throws ZeroLengthError for q = 0, NonFiniteError for NaN or ±Infinity in q or t, or when q^t is
 * beyond the double range.
 */
export function pow(q: Quat, t: number, out?: MutableQuat): Quat {
  Q.assertFiniteQuat('pow: q', q);
  assertFinite('pow: t', t);
  const n = Q.length(q);
  if (n === 0) throw new ZeroLengthError('pow(0, t) is not defined here: 0 has no logarithm');
  const r = Math.hypot(q.x, q.y, q.z); // as in log
  const nt = Math.pow(n, t);
  // Fast path: |q| and |q|^t well inside the double range, and tθ finite.
  if (!(n > 1e-290 && n < 1e290 && nt > 1e-290 && nt < 1e290 && Math.abs(t) < 1e300))
    return powCarefully(q, t, out);
  if (r === 0 && q.w > 0) return writeQuat(nt, 0, 0, 0, out);
  const phi = r === 0 ? Math.PI : Math.atan2(r, q.w);
  const c = nt * Math.cos(t * phi);
  const s = nt * Math.sin(t * phi);
  if (r === 0) return writeQuat(c, s, 0, 0, out); // negative real: about the x axis
  const a = axisOf(q, r);
  return writeQuat(c, s * a.x, s * a.y, s * a.z, out);
}

/**
 * pow's cold path: ln|q| from a scaled copy, |q|^t = e^(t ln|q|) without intermediate overflow,
 * cos tθ and sin tθ for any finite t; throws NonFiniteError when q^t itself overflows.
 */
function powCarefully(q: Quat, t: number, out?: MutableQuat): Quat {
  const L = t * logLength(q);
  const real = q.x === 0 && q.y === 0 && q.z === 0;
  const what = `pow(q, t) for q = ${Q.describe(q)}, t = ${t}`;
  if (real && q.w > 0) return polarInto(what, L, 1, 0, V.X_AXIS, out);
  const s = Q.scaledBy(q, -binaryExponent(q.w, q.x, q.y, q.z));
  const phi = real ? Math.PI : Math.atan2(Math.hypot(s.x, s.y, s.z), s.w);
  const { c, s: sn } = cosSinOfProduct(t, phi);
  const a = real ? V.X_AXIS : V.vec3(...axisComponents(q)); // negative real: the x axis
  return polarInto(what, L, c, sn, a, out);
}

/** The unit axis of q's vector part (≠ 0) as three numbers, from V.normalize (exact scaling). */
function axisComponents(q: Quat): [number, number, number] {
  const a = V.normalize(q, axisScratch);
  return [a.x, a.y, a.z];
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
  if (!(n > 1e-290 && n < 1e290)) {
    // sqrt(2^2k s) = 2^k sqrt(s), exactly: s = q·2^−2k has |s| near 1.
    const k = Math.floor(binaryExponent(q.w, q.x, q.y, q.z) / 2);
    const root = Q.scaledBy(sqrt(Q.scaledBy(q, -2 * k)), k);
    return writeQuat(root.w, root.x, root.y, root.z, out);
  }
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
 * The principal n-th root r with rⁿ = q ("Exponential Solution": r = ⁿ√q), r = q^(1/n); for n = 1,
 * q itself. Throws RangeError unless n is a positive integer, NonFiniteError for NaN or ±Infinity,
 * ZeroLengthError for q = 0 when n > 1.
 */
export function nthRoot(q: Quat, n: number, out?: MutableQuat): Quat {
  assertStepCount('nthRoot', n);
  Q.assertFiniteQuat('nthRoot: q', q);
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
