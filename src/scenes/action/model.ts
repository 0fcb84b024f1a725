// The action scene's objects: the axis v, a faint sphere through p, p and p′, the part of p along v,
// w and w′ across it, the basis arrows ŵ and n̂, the (ŵ, n̂) plane as a disc, p's full circle and the
// arc of the turn. Only shapes live here; every position comes from action-logic.ts (src/math).
import * as THREE from 'three';
import { litScene } from '../shared/lights';
import { rotationBetween } from '../../math/great-circle';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { setOrientation, setPosition } from '../shared/three-adapter';
import type { ActionPart, ActionPicture } from './logic';
import { buildArrow, buildDot, buildPolyline } from '../shared/shapes';

/** The colour a highlighted part takes. */
export const HIGHLIGHT = 0xff8a00;
/** Part colours (the labels' CSS uses the same). */
export const ACTION_COLORS = {
  axis: 0x1f4fd1,
  p: 0x222831,
  image: 0xc2185b,
  along: 0x2e7d32,
  w: 0x6a1b9a,
  n: 0x00838f,
  arc: 0xc2185b,
} as const;

type Tinted = {
  material: THREE.MeshLambertMaterial | THREE.LineBasicMaterial | THREE.MeshBasicMaterial;
  color: number;
};

/** The built scene: `place` moves everything to a picture; `parts` lists what each highlight colours. */
export interface ActionModel {
  readonly scene: THREE.Scene;
  readonly parts: ReadonlyMap<ActionPart, readonly Tinted[]>;
  place(pic: ActionPicture, arc: readonly Vec3[], circle: readonly Vec3[]): void;
}

/** Builds the scene's objects. */
export function buildActionModel(): ActionModel {
  const scene = litScene({ x: 2, y: 5, z: 4 }, 1.4);

  const sphere = new THREE.Mesh(
    new THREE.SphereGeometry(1, 40, 24),
    new THREE.MeshLambertMaterial({
      color: 0x9aa8c0,
      transparent: true,
      opacity: 0.12,
      depthWrite: false,
    }),
  );
  const axis = buildArrow(ACTION_COLORS.axis, 0.026);
  const axisBack = buildArrow(ACTION_COLORS.axis, 0.012);
  const p = buildDot(ACTION_COLORS.p, 0.07);
  const image = buildDot(ACTION_COLORS.image, 0.07);
  const along = buildArrow(ACTION_COLORS.along, 0.026);
  const w = buildArrow(ACTION_COLORS.w, 0.02);
  const wImage = buildArrow(ACTION_COLORS.image, 0.02);
  const wHat = buildArrow(ACTION_COLORS.w, 0.014);
  const nHat = buildArrow(ACTION_COLORS.n, 0.014);
  const discMaterial = new THREE.MeshBasicMaterial({
    color: ACTION_COLORS.n,
    transparent: true,
    opacity: 0.1,
    side: THREE.DoubleSide,
    depthWrite: false,
  });
  const disc = new THREE.Mesh(new THREE.CircleGeometry(1, 64), discMaterial);
  const circle = buildPolyline(0x8a94a6, 130, 0.7);
  const arc = buildPolyline(ACTION_COLORS.arc, 130);
  const arcTube = new THREE.Group(); // the arc drawn a second time, 1 px out, so it reads as a thicker line
  const arc2 = buildPolyline(ACTION_COLORS.arc, 130);
  arcTube.add(arc2.line);
  scene.add(
    sphere,
    axis.group,
    axisBack.group,
    p.mesh,
    image.mesh,
    along.group,
    w.group,
    wImage.group,
  );
  scene.add(wHat.group, nHat.group, disc, circle.line, arc.line, arcTube);

  const tint = (material: Tinted['material']): Tinted => ({
    material,
    color: material.color.getHex(),
  });
  const parts = new Map<ActionPart, Tinted[]>([
    ['axis', [tint(axis.material), tint(axisBack.material)]],
    ['sandwich', [tint(p.material), tint(image.material)]],
    ['points', [tint(p.material), tint(image.material)]],
    ['along', [tint(along.material)]],
    ['perpendicular', [tint(w.material)]],
    ['basis', [tint(wHat.material), tint(nHat.material), tint(discMaterial)]],
    ['turn', [tint(arc.material), tint(arc2.material), tint(wImage.material)]],
  ]);

  return {
    scene,
    parts,
    place(pic, arcPoints, circlePoints) {
      const len = V.length(pic.p);
      sphere.scale.setScalar(len);
      axis.set(V.ZERO3, V.scale(pic.axis, 1.6));
      axisBack.set(V.ZERO3, V.scale(pic.axis, -1.3));
      setPosition(p.mesh, pic.p);
      setPosition(image.mesh, pic.image);
      along.set(V.ZERO3, pic.along);
      w.set(pic.along, pic.p);
      wImage.set(pic.along, pic.image);
      wHat.set(pic.along, V.add(pic.along, V.scale(pic.basis.w, 0.5)));
      nHat.set(pic.along, V.add(pic.along, V.scale(pic.basis.n, 0.5)));
      const r = Math.max(V.length(pic.perpendicular), 0.35);
      setPosition(disc, pic.along);
      setOrientation(disc, rotationBetween(V.Z_AXIS, pic.axis));
      disc.scale.setScalar(r * 1.15);
      circle.set(circlePoints);
      arc.set(arcPoints);
      arc2.set(arcPoints.map((a) => V.add(a, V.scale(pic.axis, 0.006))));
    },
  };
}
