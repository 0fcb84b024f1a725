// The great-circle scene's logic, with no drawing ("Great Circle Rotation"): u and v on the unit
// sphere, the slide's basis n = u × v, w = v × n, the turn of u onto v about n, and the slide's last
// question: a roll about v, which every rotation taking u to v leaves free.
import { fromAxisRotationAngle, rotateVector, toAxisAngle } from '../../math/action';
import {
  greatCircleBasis,
  greatCirclePoint,
  rotationBetween,
  type GreatCircleBasis,
} from '../../math/great-circle';
import { slerp } from '../../math/interpolation';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import type { OrbitPose } from '../shared/orbit-camera';
import { degToRad, radToDeg } from '../../widgets/numbers';

/** The scene's state: the two directions, the roll about v (radians) and how far u has turned (0 to 1). */
export interface CircleState {
  readonly u: Vec3;
  readonly v: Vec3;
  readonly roll: number;
  readonly t: number;
}

/** Everything drawn and read out, computed from the state by src/math. */
export interface CircleFigure {
  readonly basis: GreatCircleBasis;
  /** The angle between u and v, radians in [0, π]. */
  readonly phi: number;
  /** The great-circle turn u → v about n. */
  readonly qArc: Quat;
  /** The roll about v, and the whole rotation q = q_roll · q_arc. */
  readonly qRoll: Quat;
  readonly q: Quat;
  /** The orientation at time t: u moves along the great circle while the roll is made about it. */
  readonly qAt: Quat;
  /** Where u is at time t (on the great circle). */
  readonly uAt: Vec3;
  /** |q u q⁻¹ − v|: how far the whole rotation lands from v (rounding only, whatever the roll). */
  readonly landingError: number;
  /** The whole rotation as one turn: its axis and angle. */
  readonly single: { readonly axis: Vec3; readonly rotationAngle: number };
}

/** The figure at the state's t. */
export function figure(s: CircleState): CircleFigure {
  const basis = greatCircleBasis(s.u, s.v);
  // v = −u: any axis ⊥ u turns u onto v; take the basis's n, so that q_arc = (0, n) is the turn
  // "about n" that the message and the picture show (rotationBetween picks an axis of its own).
  const antipodal = basis.degenerate && V.dot(s.u, s.v) < 0;
  const qArc = antipodal ? Q.fromVector(basis.n) : rotationBetween(s.u, s.v);
  const qRoll = fromAxisRotationAngle(s.v, s.roll);
  const q = Q.multiply(qRoll, qArc);
  // Roll about u first (u stays put), then carry along the arc: q_arc q_roll(u) = q_roll(v) q_arc at t = 1.
  const qAt = Q.multiply(slerp(Q.IDENTITY, qArc, s.t), fromAxisRotationAngle(s.u, s.roll * s.t));
  const landed = rotateVector(q, s.u);
  const aa = toAxisAngle(q);
  return {
    basis,
    phi: Math.atan2(V.length(V.cross(s.u, s.v)), V.dot(s.u, s.v)),
    qArc,
    qRoll,
    q,
    qAt,
    uAt: rotateVector(qAt, s.u),
    landingError: V.length(V.subtract(landed, s.v)),
    single: { axis: aa.axis, rotationAngle: aa.rotationAngle },
  };
}

/** Points of the whole great circle through u and v: cos s · v + sin s · w, s from 0 to 2π. */
export function circlePoints(b: GreatCircleBasis, v: Vec3, samples: number): Vec3[] {
  return Array.from({ length: samples + 1 }, (_, i) => {
    const s = (2 * Math.PI * i) / samples;
    return V.add(V.scale(v, Math.cos(s)), V.scale(b.w, Math.sin(s)));
  });
}

/** Points of the arc from u to v (src/math greatCirclePoint). */
export const arcPoints = (u: Vec3, v: Vec3, samples: number): Vec3[] =>
  Array.from({ length: samples + 1 }, (_, i) => greatCirclePoint(u, v, i / samples));

/** Where u goes if the whole rotation q is made as one steady turn: off the great circle when rolling. */
export const singleTurnPath = (q: Quat, u: Vec3, samples: number): Vec3[] =>
  Array.from({ length: samples + 1 }, (_, i) => rotateVector(slerp(Q.IDENTITY, q, i / samples), u));

/**
 * A handle p on the sphere moved by a drag of (dx, dy) CSS pixels: turned about the screen's up
 * axis by dx / scale and about its right axis by dy / scale (scale = pixels per unit), so a point
 * on the near side follows the cursor. Stays a unit vector.
 */
export function dragOnSphere(
  p: Vec3,
  dx: number,
  dy: number,
  axes: { right: Vec3; up: Vec3 },
  scale: number,
): Vec3 {
  const turn = Q.multiply(
    fromAxisRotationAngle(axes.right, dy / scale),
    fromAxisRotationAngle(axes.up, dx / scale),
  );
  return V.normalize(rotateVector(turn, p));
}

/** Which handle a press at (x, y) grabs: the nearer on screen within `reach` pixels, else none. */
export function pickHandle(
  at: { x: number; y: number },
  handles: { u: { x: number; y: number }; v: { x: number; y: number } },
  reach: number,
): 'u' | 'v' | undefined {
  const du = Math.hypot(at.x - handles.u.x, at.y - handles.u.y);
  const dv = Math.hypot(at.x - handles.v.x, at.y - handles.v.y);
  if (Math.min(du, dv) > reach) return undefined;
  return dv <= du ? 'v' : 'u';
}

const deg = (r: number) => Math.round(radToDeg(r));

/** The live message: the great-circle turn, and once the reader rolls, why two vectors are not enough. */
export function circleMessage(s: CircleState, f: CircleFigure): string {
  if (f.basis.degenerate) {
    return V.dot(s.u, s.v) > 0
      ? 'u = v: nothing to turn, and u × v = 0, so no circle is picked out.'
      : 'v = −u: u × v = 0, so every great circle through u and v fits; the scene picks one axis n ⊥ u. Any other would do as well.';
  }
  if (Math.abs(Math.sin(s.roll / 2)) < 1e-9) {
    return `u turns ${deg(f.phi)}° onto v about n = u × v, along the great circle. What if we want to roll at the same time? Try the roll slider.`;
  }
  return (
    `Rolled ${deg(s.roll)}° about v, and u still lands on v. The roll about v is free: many rotations take u to v, so ` +
    `two vectors cannot say how much to roll. This one is a single turn of ${deg(f.single.rotationAngle)}° about an axis ` +
    'that is no longer n, and u would travel off the great circle (grey). To name a rotation we need its axis and angle ' +
    'together: four numbers, a quaternion.'
  );
}

/** Where the scene starts: u and v apart, on the side facing the viewer, u halfway turned. */
export const START: CircleState = {
  u: V.normalize(V.vec3(0.85, 0.35, 0.4)),
  v: V.normalize(V.vec3(-0.2, 0.75, 0.65)),
  roll: 0,
  t: 0.5,
};

/** The view: front right, above; the reader turns it by dragging off the handles (or Alt+arrows). */
export const START_VIEW: OrbitPose = {
  yaw: degToRad(30),
  elevation: degToRad(22),
  distance: 4.6,
  target: V.ZERO3,
  fov: degToRad(32),
};
