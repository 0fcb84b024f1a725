// Interpolating rotations: slerp and nlerp, the n-step poses, and the naive lerps (of Euler angles,
// of matrices) the app compares them to. exp, log, pow, sqrt, nthRoot and nStep live in
// exponential.ts and are re-exported here.
// Slides "Spherical Interpolation", "Exponential Solution", "Interpolation Hack", "Keyframe Interpolation".
import { assertFinite, NonFiniteError, ZeroLengthError } from './errors';
import { cosSinOfProduct } from './exponential';
import type { EulerAngles } from './euler';
import type { Mat3 } from './mat3';
import * as Q from './quaternion';
import { writeQuat, type MutableQuat, type Quat } from './quaternion';
import { binaryExponent, ldexp, sumOfProducts } from './scaling';

export { exp, log, nStep, nthRoot, pow, sqrt } from './exponential';

/**
 * Which arc to take between q0 and q1. 'shortest' flips q1 to −q1 when q0·q1 < 0 (same rotation,
 * shorter arc); 'as-given' keeps the sign, so the app can show the long way round ("Uniqueness").
 */
export type SlerpPath = 'shortest' | 'as-given';

/** Below this |q0 + q1|, q1 is taken as exactly −q0 and the arc's plane is chosen (see slerp). */
const ANTIPODAL_EPS = 1e-8;

/** How far N(q) may be from 1 for slerp to take q as unit, as given (isUnit's default). */
const UNIT_EPS = 1e-12;

const UNIT_EPS_SQUARED = UNIT_EPS * UNIT_EPS;

/** |N(q) − 1| ≤ UNIT_EPS; false for NaN or ±Infinity (slerp's one test of its inputs). */
const nearUnit = (q: Quat): boolean => {
  const e = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1;
  return e * e <= UNIT_EPS_SQUARED; // |e| ≤ UNIT_EPS, in fewer bytecodes than Math.abs (see slerp)
};

/** slerp's fast path takes unit q0, q1 and |t| ≤ 4 (t² ≤ 16: false for NaN and ±Infinity too). */
const onFastPath = (q0: Quat, q1: Quat, t: number): boolean =>
  nearUnit(q0) && nearUnit(q1) && t * t <= 16;

/**
 * Spherical linear interpolation ("Spherical Interpolation": quaternions rotate on great circles):
 * q0 sin((1−t)Ω)/sin Ω + q1 sin(tΩ)/sin Ω for unit q0, q1 at 4-D angle Ω, so the object turns at
 * constant angular speed. Inputs that are not unit (|N(q) − 1| > 1e-12) are NORMALIZED first, so
 * the result is always a unit quaternion (ZeroLengthError for a zero input); t may be any finite
 * number (outside [0, 1] it extrapolates round the circle). Exact at the ends for unit inputs:
 * t = 0 returns q0's components, t = 1 returns q1's (or −q1's, when 'shortest' flipped it). Ω = acos(q0·q1) while cos Ω < 0.9; nearer, from
 * |q0 − q1| = 2 sin(Ω/2), which keeps every digit when q0 ≈ q1. With 'as-given' and q0·q1 < 0 the long
 * arc is taken; for q1 = −q0 (to 1e-8) it continues about q0's own axis (x if q0 = ±1): a full
 * extra 360° turn. Allocation-free with `out`, which may alias q0 or q1. Throws NonFiniteError
 * for NaN or ±Infinity in q0, q1 or t.
 */
export function slerp(q0: Quat, q1: Quat, t: number, path?: SlerpPath, out?: MutableQuat): Quat {
  // Kept small so that V8 inlines it into a hot caller, and calls with `out` allocate nothing: a
  // double passed to a call that is not inlined is boxed (16 bytes). V8 inlines slerp only while its
  // bytecode and what it inlines, times 1.2, fit a caller's budget of 920 bytes (today 335 + 416).
  // So the rare cases are calls that take no double of slerp's (slerpNear reads t from a slot).
  // `path` undefined is 'shortest'.
  // One test for all that the fast path needs: unit (hence finite) inputs and |t| ≤ 4 (beyond, the
  // two weights' separate roundings of (1−t)Ω and tΩ pull the result off the unit sphere); NaN fails
  // every comparison. Anything else goes to slerpCarefully.
  if (!onFastPath(q0, q1, t)) return slerpCarefully(q0, q1, t, path, out);
  const d = Q.dot(q0, q1);
  if (d < 0 && path === 'as-given') return slerpLongArc(q0, q1, t, out);
  const sign = d < 0 ? -1 : 1; // −q1 is the same rotation as q1, on the short arc
  if (t === 0) return scaleInto(q0, 1, out);
  if (t === 1) return scaleInto(q1, sign, out);
  const cos = sign * d; // cos Ω, in [0, 1]
  if (cos >= 0.9) {
    // Near q0 = q1, 1 − cos Ω has lost its digits; |q0 − q1| = 2 sin(Ω/2) has not.
    tSlot[0] = t;
    return slerpNear(q0, q1, sign, out);
  }
  const w = Math.acos(cos); // Ω; acos is well-conditioned here (|acos′| < 2.3)
  const k = 1 / Math.sqrt(1 - cos * cos); // 1/sin Ω
  // The lecture's formula: q0 sin((1−t)Ω)/sin Ω + q1 sin(tΩ)/sin Ω (q1 → sign·q1).
  return combine(q0, Math.sin((1 - t) * w) * k, q1, sign * Math.sin(t * w) * k, out);
}

/** Where slerp leaves t for slerpNear (a double passed to a call that is not inlined is boxed). */
const tSlot = new Float64Array(1);

/**
 * slerp for q0 near sign·q1 (cos Ω ≥ 0.9), t in tSlot: Ω and sin Ω from the chord
 * m = |q0 − sign·q1| = 2 sin(Ω/2), taken from differences so no digit is lost:
 * Ω = 2 asin(m/2), 1/sin Ω = 1/(2 sin(Ω/2) cos(Ω/2)).
 */
function slerpNear(q0: Quat, q1: Quat, sign: number, out?: MutableQuat): Quat {
  const t = tSlot[0];
  const dw = q0.w - sign * q1.w;
  const dx = q0.x - sign * q1.x;
  const dy = q0.y - sign * q1.y;
  const dz = q0.z - sign * q1.z;
  const m2 = dw * dw + dx * dx + dy * dy + dz * dz;
  const m = m2 > 1e-290 ? Math.sqrt(m2) : Math.hypot(dw, dx, dy, dz); // tiny chords: no underflow
  if (m === 0) return scaleInto(q0, 1, out); // q0 = q1: every t gives q0
  if (m < 1e-150) return slerpTinyArc(q0, q1, sign, t, m, out);
  const w = 2 * Math.asin(0.5 * m); // Ω
  const k = 1 / (m * Math.sqrt(1 - 0.25 * m * m)); // 1/sin Ω = 1/(2 sin(Ω/2) cos(Ω/2))
  return combine(q0, Math.sin((1 - t) * w) * k, q1, sign * Math.sin(t * w) * k, out); // as in slerp
}

/**
 * slerp for Ω < 1e-150, where 1/sin Ω may overflow: sin x = x to the last digit for |x| < 1e-8,
 * so the weights sin((1−t)Ω)/sin Ω and sin(tΩ)/sin Ω are 1 − t and t, unless t is huge.
 */
function slerpTinyArc(
  q0: Quat,
  q1: Quat,
  sign: number,
  t: number,
  m: number,
  out?: MutableQuat,
): Quat {
  const omega = 2 * Math.asin(0.5 * m);
  const weight = (s: number): number =>
    Math.abs(s * omega) < 1e-8 ? s : Math.sin(s * omega) / omega;
  return combine(q0, weight(1 - t), q1, sign * weight(t), out);
}

/**
 * slerp's cold path: names an input that is not finite, normalizes inputs that are not unit, and
 * for |t| > 4 evaluates the arc as u0 cos tΩ + e sin tΩ (unit to rounding, for any finite t).
 */
function slerpCarefully(
  q0: Quat,
  q1: Quat,
  t: number,
  path: SlerpPath | undefined,
  out?: MutableQuat,
): Quat {
  Q.assertFiniteQuat('slerp: q0', q0);
  Q.assertFiniteQuat('slerp: q1', q1);
  assertFinite('slerp: t', t);
  const u0 = unitOrThrow('slerp: q0', q0);
  const u1 = unitOrThrow('slerp: q1', q1);
  if (Math.abs(t) <= 4) return slerp(u0, u1, t, path, out);
  const d = Q.dot(u0, u1);
  if (d < 0 && path === 'as-given') return slerpLongArc(u0, u1, t, out);
  // The short arc: q(t) = u0 cos tΩ + e sin tΩ, e the unit direction of u1' − (u0·u1')u0, as
  // slerpLongArc writes it, with u1' = ±u1 on the short side. (For a tiny Ω, e has lost digits
  // to cancellation, about 1e-16/Ω: extrapolating far along a tiny arc is that ill-conditioned.)
  return slerpLongArc(u0, d < 0 ? Q.scale(u1, -1) : u1, t, out);
}

/** q if N(q) is within UNIT_EPS of 1, else q/|q|; ZeroLengthError, naming `what`, for q = 0. */
function unitOrThrow(what: string, q: Quat): Quat {
  if (Math.abs(Q.squaredNorm(q) - 1) <= UNIT_EPS) return q;
  if (q.w === 0 && q.x === 0 && q.y === 0 && q.z === 0)
    throw new ZeroLengthError(`${what} is the zero quaternion, which is no rotation`);
  return Q.normalize(q);
}

/** s·q into out (or a new quaternion), s = ±1: slerp's exact ends, signed zeros included. */
function scaleInto(q: Quat, s: number, out?: MutableQuat): Quat {
  return writeQuat(s * q.w, s * q.x, s * q.y, s * q.z, out);
}

/** ka·a + kb·b into out (or a new quaternion). */
function combine(a: Quat, ka: number, b: Quat, kb: number, out?: MutableQuat): Quat {
  return writeQuat(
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
 * (Correct for any Ω; slerpCarefully also uses it for the short arc at huge t.)
 */
function slerpLongArc(q0: Quat, q1: Quat, t: number, out?: MutableQuat): Quat {
  const { w: aw, x: ax, y: ay, z: az } = q0;
  const { w: bw, x: bx, y: by, z: bz } = q1;
  if (t === 0) return writeQuat(aw, ax, ay, az, out);
  if (t === 1) return writeQuat(bw, bx, by, bz, out);
  const p = Math.hypot(aw + bw, ax + bx, ay + by, az + bz); // 2 cos(Ω/2), small near q1 = −q0
  if (p < ANTIPODAL_EPS) return slerpAntipodal(aw, ax, ay, az, t, out);
  // (2t)·atan2 as t·(2 atan2), the same number (×2 is exact), so that a huge t cannot overflow.
  const { c, s: sinAngle } = cosSinOfProduct(
    t,
    2 * Math.atan2(Math.hypot(aw - bw, ax - bx, ay - by, az - bz), p),
  );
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
  const e2 = ew * ew + ex * ex + ey * ey + ez * ez;
  // |e| = sin Ω; for a tiny Ω its square is subnormal or 0, and hypot keeps its digits.
  let inv = 1 / (e2 > 1e-290 ? Math.sqrt(e2) : Math.hypot(ew, ex, ey, ez));
  d = aw * ew + ax * ex + ay * ey + az * ez;
  if (Math.abs(d) * inv > 1e-14) {
    // Ω at the level of q0's rounding: two passes left a share of e along q0; a third removes it.
    ew -= d * aw;
    ex -= d * ax;
    ey -= d * ay;
    ez -= d * az;
    inv = 1 / Math.hypot(ew, ex, ey, ez);
    d = aw * ew + ax * ex + ay * ey + az * ez;
  }
  // q1 = q0 to rounding: what is left of e is noise along q0 (or nothing), not a direction.
  if (!(e2 > 0) || !(Math.abs(d) * inv <= 1e-8)) return writeQuat(aw, ax, ay, az, out);
  const s = sinAngle * inv;
  return writeQuat(aw * c + ew * s, ax * c + ex * s, ay * c + ey * s, az * c + ez * s, out);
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
  const { c, s } = cosSinOfProduct(t, Math.PI);
  return writeQuat(w * c + pw * s, x * c + px * s, y * c + py * s, z * c + pz * s, out);
}

/**
 * Normalized linear interpolation: (1−t)q0 + t q1, normalized. Cheaper than slerp, same path, but
 * uneven speed (the scene's speed plot shows it). Same `path` rule and exact ends as slerp; any
 * finite quaternions and t (not normalized first: for non-unit inputs it is the direction of the
 * chord's point, and the ends are q0/|q0| and q1/|q1|; always a unit quaternion). Throws NonFiniteError for NaN or ±Infinity, ZeroLengthError where the chord
 * passes through 0 ('as-given', q1 = −q0, t = ½).
 */
export function nlerp(
  q0: Quat,
  q1: Quat,
  t: number,
  path: SlerpPath = 'shortest',
  out?: MutableQuat,
): Quat {
  Q.assertFiniteQuat('nlerp: q0', q0);
  Q.assertFiniteQuat('nlerp: q1', q1);
  assertFinite('nlerp: t', t);
  // The sign of q0·q1 from scaled copies: the dot product itself may overflow.
  const s = path === 'shortest' && Q.dot(unitScaled(q0), unitScaled(q1)) < 0 ? -1 : 1;
  if (t === 0 || t === 1) {
    // The ends as given for unit inputs (exact), normalized as everywhere else for the others.
    const e = unitOrThrow('nlerp: the end', t === 0 ? q0 : q1);
    return t === 0 ? scaleInto(e, 1, out) : scaleInto(e, s, out);
  }
  const u = 1 - t;
  const v = s * t;
  let c = Q.quat(
    u * q0.w + v * q1.w,
    u * q0.x + v * q1.x,
    u * q0.y + v * q1.y,
    u * q0.z + v * q1.z,
  );
  if (!Q.isFiniteQuat(c)) c = combineScaled(u, q0, v, q1); // only the direction is wanted
  if (c.w === 0 && c.x === 0 && c.y === 0 && c.z === 0)
    throw new ZeroLengthError(
      `nlerp: (1 − t)q0 + t q1 is 0 for q0 = ${Q.describe(q0)}, q1 = ${Q.describe(q1)}, t = ${t}`,
    );
  return Q.normalize(c, out);
}

/** q·2^−k with components near 1 (exact): for signs and directions of huge or tiny q. */
const unitScaled = (q: Quat): Quat => Q.scaledBy(q, -binaryExponent(q.w, q.x, q.y, q.z));

/**
 * A positive multiple of u·a + v·b whose largest term is near 1, for finite u, v, a, b where the
 * sum itself overflows: each term as (mantissas)·2^(its exponent − the largest), exactly scaled.
 */
function combineScaled(u: number, a: Quat, v: number, b: Quat): Quat {
  const eu = binaryExponent(u);
  const ea = binaryExponent(a.w, a.x, a.y, a.z);
  const ev = binaryExponent(v);
  const eb = binaryExponent(b.w, b.x, b.y, b.z);
  const e = Math.max(eu + ea, ev + eb);
  const ku = ldexp(ldexp(u, -eu), eu + ea - e);
  const kv = ldexp(ldexp(v, -ev), ev + eb - e);
  const sa = Q.scaledBy(a, -ea);
  const sb = Q.scaledBy(b, -eb);
  return Q.quat(
    ku * sa.w + kv * sb.w,
    ku * sa.x + kv * sb.x,
    ku * sa.y + kv * sb.y,
    ku * sa.z + kv * sb.z,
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
 * Component-by-component lerp of Euler angles, (1−t)a + t b ("Keyframe Interpolation": the
 * intermediate (n, n, 0)). Exact at t = 0 and t = 1. Its path wanders; slerp's does not.
 * Throws NonFiniteError for NaN or ±Infinity, or a result beyond the double range.
 */
export function lerpEuler(a: EulerAngles, b: EulerAngles, t: number): EulerAngles {
  assertFinite('lerpEuler: the angles and t', a.x, a.y, a.z, b.x, b.y, b.z, t);
  const u = 1 - t;
  const what = `lerpEuler at t = ${t}`;
  return {
    x: lerp1(what, u, a.x, t, b.x),
    y: lerp1(what, u, a.y, t, b.y),
    z: lerp1(what, u, a.z, t, b.z),
  };
}

/**
 * u·a + t·b; where that overflows, sumOfProducts (only the products overflowed) or NonFiniteError
 * naming `what` (the result itself is beyond the double range).
 */
function lerp1(what: string, u: number, a: number, t: number, b: number): number {
  const r = u * a + t * b;
  if (r - r === 0) return r;
  const s = sumOfProducts(u, a, t, b);
  if (s - s === 0) return s;
  throw new NonFiniteError(`${what}: (1 − t)·${a} + t·${b} overflows the double range`);
}

/**
 * Entry-by-entry lerp of two 3×3 matrices, (1−t)A + tB. Not a rotation in between: the object
 * shears and shrinks (the interpolation scene shows why slerp is used instead). Exact at t = 0, 1.
 * Throws NonFiniteError for NaN or ±Infinity, or a result beyond the double range.
 */
export function lerpMatrix(a: Mat3, b: Mat3, t: number): Mat3 {
  assertFinite('lerpMatrix: the entries and t', ...a, ...b, t);
  const u = 1 - t;
  const at = (i: number): number => lerp1(`lerpMatrix at t = ${t}`, u, a[i]!, t, b[i]!);
  return [at(0), at(1), at(2), at(3), at(4), at(5), at(6), at(7), at(8)];
}
