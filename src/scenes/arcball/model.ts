// The arcball scene's objects: per controller a cube with six coloured faces and its own x, y, z axes
// (red, green, blue) reaching to the ball, seen through an orthographic camera measured in CSS pixels,
// so the ball's circle drawn over the picture has exactly the radius the mapping uses.
// Only shapes live here; orientations are set from src/math by the scene.
import * as THREE from 'three';
import { litScene } from '../shared/lights';
import type { ControllerId } from './logic';
import type { Pane } from './layout';

/** Axis colours (x red, y green, z blue), shared with the overlay's constraint circles. */
export const AXIS_COLORS = { x: 0xd62828, y: 0x1f9e4a, z: 0x2f5fd0 } as const;
/** The cube's face colours: +x, −x, +y, −y, +z, −z. */
const FACE_COLORS = [0xf2a0a0, 0xf7d6d6, 0xa6dcb6, 0xd9f0df, 0xa9bff0, 0xdbe4f8];
/** The cube's half edge, as a fraction of the ball radius (its corners stay inside the ball). */
const HALF_EDGE = 0.42;

/** The built scene: camera, and one object group per controller. */
export interface ArcballModel {
  readonly scene: THREE.Scene;
  readonly camera: THREE.OrthographicCamera;
  readonly objects: Readonly<Record<ControllerId, THREE.Group>>;
}

/** One axis: a rod from the centre and a cone tip at the ball's surface. */
function axisArrow(axis: 'x' | 'y' | 'z'): THREE.Group {
  const material = new THREE.MeshLambertMaterial({ color: AXIS_COLORS[axis] });
  const rod = new THREE.Mesh(new THREE.CylinderGeometry(0.025, 0.025, 0.84, 10), material);
  rod.position.y = 0.42;
  const tip = new THREE.Mesh(new THREE.ConeGeometry(0.07, 0.16, 14), material);
  tip.position.y = 0.92;
  const g = new THREE.Group();
  g.add(rod, tip);
  if (axis === 'x') g.rotation.z = -Math.PI / 2; // the rod is built along +y; turn it onto +x
  if (axis === 'z') g.rotation.x = Math.PI / 2; // and onto +z
  return g;
}

/** One controller's object, in ball units (radius 1). */
function buildObject(): THREE.Group {
  const object = new THREE.Group();
  const box = new THREE.BoxGeometry(2 * HALF_EDGE, 2 * HALF_EDGE, 2 * HALF_EDGE);
  const faces = FACE_COLORS.map((color) => new THREE.MeshLambertMaterial({ color }));
  object.add(new THREE.Mesh(box, faces));
  object.add(
    new THREE.LineSegments(
      new THREE.EdgesGeometry(box),
      new THREE.LineBasicMaterial({ color: 0x33415c }),
    ),
  );
  object.add(axisArrow('x'), axisArrow('y'), axisArrow('z'));
  return object;
}

/** Builds the scene: lights fixed to the view, two objects, an orthographic camera. */
export function buildArcball(): ArcballModel {
  const scene = litScene({ x: -0.5, y: 0.8, z: 1 }, 1.9, 1.6);
  const objects = { follow: buildObject(), shoemake: buildObject() };
  scene.add(objects.follow, objects.shoemake);
  const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 1, 4000);
  camera.position.set(0, 0, 2000); // looks down −z: x right, y up, z towards the reader, as on the ball
  return { scene, camera, objects };
}

/** Fits the camera to a width × height picture in CSS pixels, and puts each object on its ball. */
export function placeObjects(
  model: ArcballModel,
  width: number,
  height: number,
  panes: readonly Pane[],
): void {
  const { camera, objects } = model;
  camera.left = -width / 2;
  camera.right = width / 2;
  camera.top = height / 2;
  camera.bottom = -height / 2;
  camera.updateProjectionMatrix();
  for (const object of Object.values(objects)) object.visible = false;
  for (const pane of panes) {
    const object = objects[pane.controller];
    object.visible = true;
    object.position.set(pane.cx - width / 2, height / 2 - pane.cy, 0);
    object.scale.setScalar(pane.r);
  }
}
