// The cardan-orders scene's objects: world axes (x red, y green, z blue), ghost A (the aeroplane,
// see-through) and ghost B (the aeroplane's orange outline). Shapes only; src/math turns them.
import * as THREE from 'three';
import { litScene } from '../shared/lights';
import { buildAeroplane, buildAeroplaneOutline } from '../shared/aeroplane';

/** Ghost B's outline colour. */
export const OUTLINE_COLOR = 0xe07b00;
/** The axis colours: x, y, z. */
export const AXIS_COLORS = { x: 0xd32f2f, y: 0x2e7d32, z: 0x1f5fd6 } as const;
const AXIS_LENGTH = 2.1;

/** The built scene and the two ghosts the scene file turns. */
export interface CardanModel {
  scene: THREE.Scene;
  ghostA: THREE.Group;
  ghostB: THREE.Group;
}

/** One world axis from the origin, with a cone at its positive end. */
function axis(name: 'x' | 'y' | 'z'): THREE.Group {
  const g = new THREE.Group();
  const end = { x: [AXIS_LENGTH, 0, 0], y: [0, AXIS_LENGTH, 0], z: [0, 0, AXIS_LENGTH] }[name];
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, ...end], 3));
  const color = AXIS_COLORS[name];
  g.add(new THREE.Line(geometry, new THREE.LineBasicMaterial({ color })));
  const cone = new THREE.ConeGeometry(0.05, 0.16, 12); // along +Y
  if (name === 'x') cone.rotateZ(-Math.PI / 2);
  if (name === 'z') cone.rotateX(Math.PI / 2);
  const tip = new THREE.Mesh(cone, new THREE.MeshBasicMaterial({ color }));
  tip.position.set(end[0]!, end[1]!, end[2]!);
  g.add(tip);
  return g;
}

/** Builds the scene: lights, axes and the two ghosts. */
export function buildCardan(): CardanModel {
  const scene = litScene({ x: 3, y: 6, z: 4 }, 1.5);
  scene.add(axis('x'), axis('y'), axis('z'));
  const ghostA = buildAeroplane({ opacity: 0.6 });
  const ghostB = buildAeroplaneOutline(OUTLINE_COLOR);
  scene.add(ghostA, ghostB);
  return { scene, ghostA, ghostB };
}
