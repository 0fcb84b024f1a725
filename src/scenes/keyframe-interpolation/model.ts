// The keyframe-interpolation scene's objects: two aeroplanes side by side, each in a faint sphere on
// which the nose (red) and right wingtip (green) paths are traced: the whole path faint, the part
// travelled so far bright, a dot at the current point. Shapes only; positions come from src/math.
import { Group, Line, Mesh, MeshBasicMaterial, Scene, SphereGeometry } from 'three';
import type { Vec3 } from '../../math/vec3';
import { setOrientation, setPosition } from '../shared/three-adapter';
import { NOSE_TIP, RIGHT_WINGTIP, buildAeroplane } from '../shared/aeroplane';
import {
  faintSphere,
  linePositions,
  pathLine,
  setDrawnCount,
  setLinePoints,
} from '../shared/lines';
import { litScene } from '../shared/lights';
import { tracePoint, travelled, type PosePath } from '../shared/sphere-trace';

/** Radius of the sphere the paths are traced on (the aeroplane fits inside, radius 1.4). */
export const TRACE_RADIUS = 1.55;
export const TRACE_COLORS = { nose: 0xc62828, wing: 0x2e7d32 } as const;

/** One traced path: the whole of it, the part travelled, and the current point. */
export interface TraceLines {
  readonly full: Line;
  readonly done: Line;
  readonly dot: Mesh;
  /** The travelled line's positions (x, y, z triples); its draw range says how many are used. */
  readonly donePositions: Float32Array;
}

/** One side of the picture: an aeroplane, its sphere and two traces. */
export interface Half {
  readonly root: Group;
  readonly plane: Group;
  readonly nose: TraceLines;
  readonly wing: TraceLines;
}

/** The built scene. */
export interface KeyframeModel {
  readonly scene: Scene;
  readonly euler: Half;
  readonly slerp: Half;
}

function traceLines(color: number, capacity: number): TraceLines {
  const full = pathLine(color, capacity, 0.35, false);
  const done = pathLine(color, capacity + 1);
  const dot = new Mesh(new SphereGeometry(0.06, 12, 8), new MeshBasicMaterial({ color }));
  return { full, done, dot, donePositions: linePositions(done) };
}

function half(capacity: number): Half {
  const root = new Group();
  const sphere = faintSphere(TRACE_RADIUS, 0x9aa8c0, 0.14);
  const plane = buildAeroplane();
  const nose = traceLines(TRACE_COLORS.nose, capacity);
  const wing = traceLines(TRACE_COLORS.wing, capacity);
  root.add(plane, sphere, nose.full, nose.done, nose.dot, wing.full, wing.done, wing.dot);
  return { root, plane, nose, wing };
}

/** Builds the scene with room for traces of `capacity` points. */
export function buildKeyframeScene(capacity: number): KeyframeModel {
  const scene = litScene({ x: -3, y: 6, z: -4 }, 1.5);
  const euler = half(capacity);
  const slerp = half(capacity);
  scene.add(euler.root, slerp.root);
  return { scene, euler, slerp };
}

/** One traced path at time t: the whole path (when `fresh`), the travelled part and the dot. */
function placeTrace(
  lines: TraceLines,
  points: readonly Vec3[],
  current: Vec3,
  t: number,
  fresh: boolean,
): void {
  if (fresh) setLinePoints(lines.full, points);
  setDrawnCount(lines.done, travelled(points, current, t, lines.donePositions));
  setPosition(lines.dot, current);
}

/** One half at time t: the aeroplane's orientation and its two traces (points from src/math). */
export function placeHalf(
  h: Half,
  path: PosePath,
  traces: { readonly nose: readonly Vec3[]; readonly wing: readonly Vec3[] },
  t: number,
  fresh: boolean,
): void {
  setOrientation(h.plane, path(t));
  placeTrace(h.nose, traces.nose, tracePoint(path, NOSE_TIP, TRACE_RADIUS, t), t, fresh);
  placeTrace(h.wing, traces.wing, tracePoint(path, RIGHT_WINGTIP, TRACE_RADIUS, t), t, fresh);
}
