// A path of unit quaternions q(s), s from 0 to 1, as the double-cover scenes draw it (belt trick,
// rotation ball, S³): one model, three pictures. Slides "Uniqueness" (q and −q) and "Spherical
// Interpolation". A path is continuous in S³: after a 360° turn it has reached −1, not 1, though
// the object is back where it started; after 720° it is at 1 again.
import { fromAxisRotationAngle } from './action';
import { assertFinite, ZeroLengthError } from './errors';
import { slerp } from './interpolation';
import * as Q from './quaternion';
import type { Quat } from './quaternion';
import * as V from './vec3';
import type { Vec3 } from './vec3';

/** How the reader sets the path. */
export type PathSpec =
  /** A turn about `axis` from 0 to `degrees` (0 to 720): q(s) turns by s·degrees. */
  | { readonly kind: 'turn'; readonly axis: Vec3; readonly degrees: number }
  /** Slerp from `from` to `to`, the short way or the long way round, as far as `t` (0 to 1). */
  | {
      readonly kind: 'slerp';
      readonly from: Quat;
      readonly to: Quat;
      readonly way: 'short' | 'long';
      readonly t: number;
    }
  /** The orientations an arcball drag went through, in order (at least one). */
  | { readonly kind: 'drag'; readonly samples: readonly Quat[] };

/**
 * The point a fraction s ∈ [0, 1] along the path. The long way of a slerp ends at −to: the
 * same rotation as `to`, reached the other way round S³. Throws ZeroLengthError for a zero axis
 * or an empty drag, NonFiniteError for NaN or ±Infinity.
 */
export function pathAt(spec: PathSpec, s: number): Quat {
  assertFinite('pathAt: s', s);
  const f = Math.min(1, Math.max(0, s));
  switch (spec.kind) {
    case 'turn':
      assertFinite('pathAt: degrees', spec.degrees);
      // × (π/180) last, not × π first: a huge finite `degrees` gives a finite angle, not Infinity.
      return fromAxisRotationAngle(spec.axis, f * spec.degrees * (Math.PI / 180));
    case 'slerp': {
      const from = Q.normalize(spec.from);
      const to = Q.normalize(spec.to);
      // The short way ends at whichever of ±to is nearer; the long way at the other one.
      const near = Q.dot(from, to) >= 0 ? to : Q.scale(to, -1);
      const end = spec.way === 'short' ? near : Q.scale(near, -1);
      return slerp(from, end, f * Math.min(1, Math.max(0, spec.t)), 'as-given');
    }
    case 'drag': {
      const n = spec.samples.length;
      if (n === 0) throw new ZeroLengthError('pathAt: a drag path needs at least one sample');
      if (n === 1) return Q.normalize(spec.samples[0]!);
      const x = f * (n - 1);
      const i = Math.min(n - 2, Math.floor(x));
      return slerp(spec.samples[i]!, spec.samples[i + 1]!, x - i, 'as-given');
    }
  }
}

/** n + 1 points along the path, from s = 0 to s = 1 (n ≥ 1). */
export function samplePath(spec: PathSpec, n: number): Quat[] {
  const count = Math.max(1, Math.floor(n));
  return Array.from({ length: count + 1 }, (_, i) => pathAt(spec, i / count));
}

/**
 * The loops that shrink a 720° turn about n̂ to no turn at all, with both ends held at 1 (the belt
 * trick): L_u(s) = q_n(360° s) · q_m(360° s), where m turns from n̂ (u = 0) through `perpendicular`
 * to −n̂ (u = 1). At u = 0 it is the 720° turn, q_n(720° s); at u = 1 the two factors cancel and
 * it is 1 all along. Every loop of the family starts and ends at 1, since q_n(360°) = q_m(360°) = −1.
 * With `turns` = 1 the same recipe starts from the 360° turn, q_n(180° s) · q_m(180° s): it too ends
 * flat, but its far end q_n(180°) q_m(180°) = n̂m̂ leaves −1 on the way (the object has to turn, up
 * to 180°), because no family holds it: a 360° turn ends at −1, and every path near it does too.
 * u and s are held to [0, 1]. `perpendicular` must be perpendicular to `axis`; throws
 * ZeroLengthError for a zero axis, NonFiniteError for NaN or ±Infinity.
 */
export function untangleLoop(
  axis: Vec3,
  perpendicular: Vec3,
  u: number,
  s: number,
  turns: 1 | 2 = 2,
): Quat {
  assertFinite('untangleLoop: u, s', u, s);
  const n = V.normalize(axis);
  const p = V.normalize(perpendicular);
  const a = Math.PI * Math.min(1, Math.max(0, u));
  const m = V.add(V.scale(n, Math.cos(a)), V.scale(p, Math.sin(a)));
  // Each factor turns by 180° × turns × s: held, as u is (and the angle cannot overflow).
  const turn = turns * Math.PI * Math.min(1, Math.max(0, s));
  return Q.multiply(fromAxisRotationAngle(n, turn), fromAxisRotationAngle(m, turn));
}
