// The great-circle scene's objects: a see-through unit sphere, the arrows u, v, n, w, the great
// circle and the arc u → v, the path u would take as one single turn, the moving point, and a small
// aeroplane whose nose is u. Shapes only; every direction and point is set from src/math.
import * as THREE from 'three';
import { buildAeroplane } from '../shared/aeroplane';
import { faintSphere, pathLine } from '../shared/lines';
import { litScene } from '../shared/lights';

/** Writes points into a line and draws that many ("Great Circle Rotation"). */
export { setLinePoints as setLine } from '../shared/lines';

export const CIRCLE_COLORS = {
  u: 0x1f5fd6,
  v: 0xe07b00,
  n: 0x7b2cbf,
  w: 0x138a72,
  circle: 0x7b2cbf,
  arc: 0xd62828,
  single: 0x6b7280,
} as const;
export type ArrowName = 'u' | 'v' | 'n' | 'w';

/** The built scene and the parts the scene file moves. */
export interface CircleModel {
  readonly scene: THREE.Scene;
  /** Arrows of length 1 along +Y at rest; turned to their direction by the scene. */
  readonly arrows: Record<ArrowName, THREE.Group>;
  readonly handles: { readonly u: THREE.Mesh; readonly v: THREE.Mesh };
  readonly point: THREE.Mesh;
  readonly circle: THREE.Line;
  readonly arc: THREE.Line;
  readonly single: THREE.Line;
  readonly plane: THREE.Group;
}

/** A unit arrow along +Y: a shaft and a cone head. */
function arrow(color: number, radius = 0.018): THREE.Group {
  const g = new THREE.Group();
  const material = new THREE.MeshLambertMaterial({ color });
  const shaftGeometry = new THREE.CylinderGeometry(radius, radius, 0.9, 10);
  shaftGeometry.translate(0, 0.45, 0);
  const headGeometry = new THREE.ConeGeometry(radius * 3, 0.1, 14);
  headGeometry.translate(0, 0.95, 0);
  g.add(new THREE.Mesh(shaftGeometry, material), new THREE.Mesh(headGeometry, material));
  return g;
}

/** Builds the scene with room for lines of `capacity` points. */
export function buildCircleScene(capacity: number): CircleModel {
  const scene = litScene({ x: 3, y: 5, z: 4 }, 1.4);
  const sphere = faintSphere(1, 0xb8c4d8, 0.18, [48, 32]);
  sphere.renderOrder = 1; // after the opaque parts, so they show through it
  const arrows = {
    u: arrow(CIRCLE_COLORS.u),
    v: arrow(CIRCLE_COLORS.v),
    n: arrow(CIRCLE_COLORS.n, 0.012),
    w: arrow(CIRCLE_COLORS.w, 0.012),
  };
  const handle = (color: number) =>
    new THREE.Mesh(new THREE.SphereGeometry(0.06, 16, 12), new THREE.MeshBasicMaterial({ color }));
  const handles = { u: handle(CIRCLE_COLORS.u), v: handle(CIRCLE_COLORS.v) };
  const point = new THREE.Mesh(
    new THREE.SphereGeometry(0.045, 14, 10),
    new THREE.MeshBasicMaterial({ color: CIRCLE_COLORS.arc }),
  );
  const circle = pathLine(CIRCLE_COLORS.circle, capacity, 0.7);
  const arc = pathLine(CIRCLE_COLORS.arc, capacity);
  const single = pathLine(CIRCLE_COLORS.single, capacity);
  const plane = new THREE.Group();
  const aeroplane = buildAeroplane();
  aeroplane.scale.setScalar(0.36); // the nose reaches half-way out along u
  plane.add(aeroplane);
  scene.add(
    sphere,
    arrows.u,
    arrows.v,
    arrows.n,
    arrows.w,
    handles.u,
    handles.v,
    point,
    circle,
    arc,
    single,
    plane,
  );
  return { scene, arrows, handles, point, circle, arc, single, plane };
}
