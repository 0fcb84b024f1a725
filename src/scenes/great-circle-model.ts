// The great-circle scene's objects: a see-through unit sphere, the arrows u, v, n, w, the great
// circle and the arc u → v, the path u would take as one single turn, the moving point, and a small
// aeroplane whose nose is u. Shapes only; every direction and point is set from src/math.
import {
  BufferAttribute,
  BufferGeometry,
  ConeGeometry,
  CylinderGeometry,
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
import { buildAeroplane } from './aeroplane';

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
  readonly scene: Scene;
  /** Arrows of length 1 along +Y at rest; turned to their direction by the scene. */
  readonly arrows: Record<ArrowName, Group>;
  readonly handles: { readonly u: Mesh; readonly v: Mesh };
  readonly point: Mesh;
  readonly circle: Line;
  readonly arc: Line;
  readonly single: Line;
  readonly plane: Group;
}

/** A unit arrow along +Y: a shaft and a cone head. */
function arrow(color: number, radius = 0.018): Group {
  const g = new Group();
  const material = new MeshLambertMaterial({ color });
  const shaftGeometry = new CylinderGeometry(radius, radius, 0.9, 10);
  shaftGeometry.translate(0, 0.45, 0);
  const headGeometry = new ConeGeometry(radius * 3, 0.1, 14);
  headGeometry.translate(0, 0.95, 0);
  g.add(new Mesh(shaftGeometry, material), new Mesh(headGeometry, material));
  return g;
}

function line(color: number, capacity: number, opacity = 1): Line {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(new Float32Array(3 * capacity), 3));
  const l = new Line(geometry, new LineBasicMaterial({ color, transparent: opacity < 1, opacity }));
  l.frustumCulled = false;
  return l;
}

/** Builds the scene with room for lines of `capacity` points. */
export function buildCircleScene(capacity: number): CircleModel {
  const scene = new Scene();
  scene.add(new HemisphereLight(0xffffff, 0x8090a0, 2.2));
  const sun = new DirectionalLight(0xffffff, 1.4);
  sun.position.set(3, 5, 4);
  scene.add(sun);
  const sphere = new Mesh(
    new SphereGeometry(1, 48, 32),
    new MeshLambertMaterial({
      color: 0xb8c4d8,
      transparent: true,
      opacity: 0.18,
      depthWrite: false,
    }),
  );
  sphere.renderOrder = 1; // after the opaque parts, so they show through it
  const arrows = {
    u: arrow(CIRCLE_COLORS.u),
    v: arrow(CIRCLE_COLORS.v),
    n: arrow(CIRCLE_COLORS.n, 0.012),
    w: arrow(CIRCLE_COLORS.w, 0.012),
  };
  const handle = (color: number) =>
    new Mesh(new SphereGeometry(0.06, 16, 12), new MeshBasicMaterial({ color }));
  const handles = { u: handle(CIRCLE_COLORS.u), v: handle(CIRCLE_COLORS.v) };
  const point = new Mesh(
    new SphereGeometry(0.045, 14, 10),
    new MeshBasicMaterial({ color: CIRCLE_COLORS.arc }),
  );
  const circle = line(CIRCLE_COLORS.circle, capacity, 0.7);
  const arc = line(CIRCLE_COLORS.arc, capacity);
  const single = line(CIRCLE_COLORS.single, capacity);
  const plane = new Group();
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

/** Writes points into a line and draws that many. */
export function setLine(l: Line, points: readonly Vec3[]): void {
  const attr = l.geometry.getAttribute('position') as BufferAttribute;
  const arr = attr.array as Float32Array;
  const n = Math.min(points.length, arr.length / 3);
  for (let i = 0; i < n; i++) {
    arr[3 * i] = points[i]!.x;
    arr[3 * i + 1] = points[i]!.y;
    arr[3 * i + 2] = points[i]!.z;
  }
  attr.needsUpdate = true;
  l.geometry.setDrawRange(0, n);
}
