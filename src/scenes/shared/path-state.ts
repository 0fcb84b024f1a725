// The quaternion path the double-cover scenes share (belt-trick, rotation-ball, hypersphere): one
// state, set in three ways (a turn about an axis, a slerp, an arcball drag), and the PathSpec of
// src/math/quaternion-path.ts it stands for. Pure: no DOM, no three.js.
import { composeDrag, screenToBall, shoemakeQuat } from '../../math/arcball';
import { fromAxisRotationAngle } from '../../math/action';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import { pathAt, samplePath, type PathSpec } from '../../math/quaternion-path';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';

/** How the reader sets the path. */
export type PathMode = 'turn' | 'slerp' | 'drag';

/** The axes a turn can be about. */
export type AxisName = 'x' | 'y' | 'z' | 'diagonal';

/** The shared path state of a double-cover scene. */
export interface PathState {
  readonly mode: PathMode;
  /** Turn: the axis, and how far it has turned so far (0° to 720°). */
  readonly axis: AxisName;
  readonly degrees: number;
  /** Slerp: from `from` to `to`, the short or long way, as far as t (0 to 1). */
  readonly from: Quat;
  readonly to: Quat;
  readonly way: 'short' | 'long';
  readonly t: number;
  /** Drag: the orientations the drags went through, from the path's start. */
  readonly drag: readonly Quat[];
  /** True while Play runs the turn or the slerp. */
  readonly playing: boolean;
}

/** The unit axis of each name. */
export const AXES: Readonly<Record<AxisName, Vec3>> = {
  x: V.X_AXIS,
  y: V.Y_AXIS,
  z: V.Z_AXIS,
  diagonal: V.normalize(V.vec3(1, 1, 1)),
};

/** The slerp's default end: a turn of 150° about (0, 1, 1), far enough that the long way shows. */
export const SLERP_TO: Quat = fromAxisRotationAngle(V.vec3(0, 1, 1), (150 * Math.PI) / 180);

/** Where every double-cover scene starts: no turn yet, about x. */
export const PATH_START: PathState = {
  mode: 'turn',
  axis: 'x',
  degrees: 0,
  from: Q.IDENTITY,
  to: SLERP_TO,
  way: 'short',
  t: 0,
  drag: [Q.IDENTITY],
  playing: false,
};

/** The largest turn: two full turns, where the belt untangles. */
export const MAX_DEGREES = 720;

/** The PathSpec the state stands for. */
export function pathSpec(s: PathState): PathSpec {
  switch (s.mode) {
    case 'turn':
      return { kind: 'turn', axis: AXES[s.axis], degrees: s.degrees };
    case 'slerp':
      return { kind: 'slerp', from: s.from, to: s.to, way: s.way, t: s.t };
    case 'drag':
      return { kind: 'drag', samples: s.drag };
  }
}

/** The path's current end, q(t): where the object is now. */
export const pathEnd = (s: PathState): Quat => pathAt(pathSpec(s), 1);

/** At most this many drag samples are kept; past it every other one goes (the path keeps its shape). */
const MAX_SAMPLES = 720;

/** The drag samples with `q` appended, thinned to at most MAX_SAMPLES. */
export function extendDrag(samples: readonly Quat[], q: Quat): Quat[] {
  const next = [...samples, q];
  if (next.length <= MAX_SAMPLES) return next;
  return next.filter((_, i) => i % 2 === 0 || i === next.length - 1);
}

/** The drag samples a new drag starts from: the path so far, so the drag continues it from 1. */
export function dragStartSamples(s: PathState): Quat[] {
  if (s.mode === 'drag') return [...s.drag];
  return samplePath(pathSpec(s), 90);
}

/** A drag on the picture, Shoemake's arcball ("Arcball Version"): q = q_v q_u⁻¹ composed onto the start. */
export interface PathDrag {
  /** The press point on the ball. */
  readonly u: Vec3;
  /** The orientation when the drag began (the path's end then). */
  readonly start: Quat;
}

/** Begins an arcball drag at canvas point (px, py) of a width × height picture. */
export function beginPathDrag(
  s: PathState,
  px: number,
  py: number,
  width: number,
  height: number,
): PathDrag {
  return { u: screenToBall(px, py, width, height), start: pathEnd(s) };
}

/** The orientation a drag has reached at canvas point (px, py). */
export function dragOrientation(
  d: PathDrag,
  px: number,
  py: number,
  width: number,
  height: number,
): Quat {
  return composeDrag(shoemakeQuat(d.u, screenToBall(px, py, width, height)), d.start);
}

/** The path's sign at its end: '+1' or '−1' when it is back at no turn (within 1e-6), else undefined. */
export function endSign(s: PathState): '+1' | '−1' | undefined {
  const q = pathEnd(s);
  if (Math.abs(q.x) + Math.abs(q.y) + Math.abs(q.z) > 1e-6) return undefined;
  return q.w > 0 ? '+1' : '−1';
}

/** How far the object has turned along the path so far, in degrees (twice its length on S³). */
export function turnedDegrees(s: PathState): number {
  if (s.mode === 'turn') return s.degrees;
  const points = samplePath(pathSpec(s), s.mode === 'drag' ? Math.max(1, s.drag.length - 1) : 180);
  let sum = 0;
  for (let i = 1; i < points.length; i++) {
    const d = Math.min(1, Math.abs(Q.dot(points[i - 1]!, points[i]!)));
    sum += 2 * Math.acos(d);
  }
  return (sum * 180) / Math.PI;
}
