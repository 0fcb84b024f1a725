// What the belt-trick scene draws: the fixed frame at the left, the object at the right, and the
// ribbon between them, orange on one face and blue on the other, so that every twist shows. The
// ribbon's edges come from logic.ts (src/math); three.js only draws them.
import * as THREE from 'three';
import type { Quat } from '../../math/quaternion';
import type { Vec3 } from '../../math/vec3';
import { litScene } from '../shared/lights';
import { setOrientation } from '../shared/three-adapter';
import { RIBBON_LENGTH, RIBBON_SECTIONS, RIBBON_WIDTH } from './logic';

/** The colours: the ribbon's two faces, the object's and the frame's. */
export const COLORS = { front: 0xe8772e, back: 0x2f6fd6, object: 0x4b5563, frame: 0x9ca3af };

/** The scene's three.js pieces, and how each draw updates them. */
export interface BeltModel {
  readonly scene: THREE.Scene;
  /** Writes the ribbon's edges (RIBBON_SECTIONS + 1 points each) and the object's orientation. */
  update(left: readonly Vec3[], right: readonly Vec3[], object: Quat): void;
}

/** Builds the fixed frame, the object and the ribbon. */
export function buildBelt(): BeltModel {
  const scene = litScene({ x: 2, y: 6, z: 5 }, 1.6);
  const count = RIBBON_SECTIONS + 1;
  const geometry = new THREE.BufferGeometry();
  const positions = new Float32Array(2 * count * 3);
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  const index: number[] = [];
  for (let i = 0; i < RIBBON_SECTIONS; i++) {
    const l = 2 * i;
    index.push(l, l + 1, l + 2, l + 1, l + 3, l + 2);
  }
  geometry.setIndex(index);
  const face = (color: number, side: THREE.Side) =>
    new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ color, side }));
  const front = face(COLORS.front, THREE.FrontSide);
  const back = face(COLORS.back, THREE.BackSide);
  front.frustumCulled = back.frustumCulled = false;

  // The fixed frame: a post the ribbon's left end is clamped to.
  const frame = new THREE.Mesh(
    new THREE.BoxGeometry(0.18, 1.4, RIBBON_WIDTH * 1.6),
    new THREE.MeshLambertMaterial({ color: COLORS.frame }),
  );
  frame.position.set(-RIBBON_LENGTH / 2 - 0.09, 0, 0);
  // The object: a block the right end is clamped to, with a mark on one side to see it turn.
  const object = new THREE.Group();
  const block = new THREE.Mesh(
    new THREE.BoxGeometry(0.5, 0.9, RIBBON_WIDTH * 1.5),
    new THREE.MeshLambertMaterial({ color: COLORS.object }),
  );
  block.position.x = 0.25;
  const mark = new THREE.Mesh(
    new THREE.BoxGeometry(0.52, 0.22, 0.22),
    new THREE.MeshLambertMaterial({ color: COLORS.front }),
  );
  mark.position.set(0.25, 0.36, 0);
  object.add(block, mark);
  object.position.x = RIBBON_LENGTH / 2;
  scene.add(front, back, frame, object);

  return {
    scene,
    update(left, right, q) {
      for (let i = 0; i < count; i++) {
        const l = left[i]!;
        const r = right[i]!;
        positions.set([l.x, l.y, l.z, r.x, r.y, r.z], 6 * i);
      }
      geometry.getAttribute('position').needsUpdate = true;
      geometry.computeVertexNormals();
      setOrientation(object, q);
    },
  };
}
