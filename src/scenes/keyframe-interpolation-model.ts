// The keyframe-interpolation scene's objects: two aeroplanes side by side, each in a faint sphere on
// which the nose (red) and right wingtip (green) paths are traced: the whole path faint, the part
// travelled so far bright, a dot at the current point. Shapes only; positions come from src/math.
import {
  BufferAttribute,
  BufferGeometry,
  DirectionalLight,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  Scene,
  SphereGeometry,
} from 'three';
import type { Vec3 } from '../math/vec3';
import { setOrientation, setPosition } from '../render/three-adapter';
import { NOSE_TIP, RIGHT_WINGTIP, buildAeroplane } from './aeroplane';
import { tracePoint, travelled, type PosePath } from './sphere-trace';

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
  const fullGeometry = new BufferGeometry();
  fullGeometry.setAttribute('position', new BufferAttribute(new Float32Array(3 * capacity), 3));
  const full = new Line(
    fullGeometry,
    new LineBasicMaterial({ color, transparent: true, opacity: 0.35, depthWrite: false }),
  );
  const donePositions = new Float32Array(3 * (capacity + 1));
  const doneGeometry = new BufferGeometry();
  doneGeometry.setAttribute('position', new BufferAttribute(donePositions, 3));
  const done = new Line(doneGeometry, new LineBasicMaterial({ color }));
  const dot = new Mesh(new SphereGeometry(0.06, 12, 8), new MeshBasicMaterial({ color }));
  full.frustumCulled = false; // the bounding sphere would have to follow every change
  done.frustumCulled = false;
  return { full, done, dot, donePositions };
}

function half(capacity: number): Half {
  const root = new Group();
  const sphere = new Mesh(
    new SphereGeometry(TRACE_RADIUS, 40, 24),
    new MeshLambertMaterial({
      color: 0x9aa8c0,
      transparent: true,
      opacity: 0.14,
      depthWrite: false,
    }),
  );
  const plane = buildAeroplane();
  const nose = traceLines(TRACE_COLORS.nose, capacity);
  const wing = traceLines(TRACE_COLORS.wing, capacity);
  root.add(plane, sphere, nose.full, nose.done, nose.dot, wing.full, wing.done, wing.dot);
  return { root, plane, nose, wing };
}

/** Builds the scene with room for traces of `capacity` points. */
export function buildKeyframeScene(capacity: number): KeyframeModel {
  const scene = new Scene();
  scene.add(new HemisphereLight(0xffffff, 0x8090a0, 2.2));
  const sun = new DirectionalLight(0xffffff, 1.5);
  sun.position.set(-3, 6, -4);
  scene.add(sun);
  const euler = half(capacity);
  const slerp = half(capacity);
  scene.add(euler.root, slerp.root);
  return { scene, euler, slerp };
}

/** Writes a whole traced path into its faint line. */
export function setFullTrace(lines: TraceLines, points: readonly Vec3[]): void {
  const attr = lines.full.geometry.getAttribute('position') as BufferAttribute;
  const arr = attr.array as Float32Array;
  const n = Math.min(points.length, arr.length / 3);
  for (let i = 0; i < n; i++) {
    arr[3 * i] = points[i]!.x;
    arr[3 * i + 1] = points[i]!.y;
    arr[3 * i + 2] = points[i]!.z;
  }
  attr.needsUpdate = true;
  lines.full.geometry.setDrawRange(0, n);
}

/** Marks the travelled line's first `count` points as changed and drawn. */
export function setDoneCount(lines: TraceLines, count: number): void {
  const attr = lines.done.geometry.getAttribute('position') as BufferAttribute;
  attr.needsUpdate = true;
  lines.done.geometry.setDrawRange(0, count);
}

/** One traced path at time t: the whole path (when `fresh`), the travelled part and the dot. */
function placeTrace(
  lines: TraceLines,
  points: readonly Vec3[],
  current: Vec3,
  t: number,
  fresh: boolean,
): void {
  if (fresh) setFullTrace(lines, points);
  setDoneCount(lines, travelled(points, current, t, lines.donePositions));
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
