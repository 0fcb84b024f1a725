// The gimbal-lock scene's objects: the shared aeroplane (src/scenes/shared/aeroplane.ts) in a
// three-ring gimbal on a stand. Only shapes live here; orientations are set from src/math by the scene.
import * as THREE from 'three';
import { litScene } from '../shared/lights';
import { buildAeroplane } from '../shared/aeroplane';

/** Ring radii, outer to inner. */
export const RING_RADIUS = { yaw: 2.05, pitch: 1.78, roll: 1.52 } as const;
const TUBE = 0.055;

/** Colours: each ring its own, and one highlight for the two rings that share a plane at lock. */
export const COLORS = {
  yaw: 0x2f6fd6,
  pitch: 0x2e9e5b,
  roll: 0xd9822b,
  locked: 0xffc400,
  lockedEmissive: 0x6b4a00,
} as const;

/** The built scene and the parts the scene file turns and recolours. */
export interface GimbalModel {
  scene: THREE.Scene;
  yawGroup: THREE.Group;
  pitchGroup: THREE.Group;
  rollGroup: THREE.Group;
  yawRing: THREE.MeshLambertMaterial;
  pitchRing: THREE.MeshLambertMaterial;
  rollAxle: THREE.MeshLambertMaterial;
  yawAxle: THREE.MeshLambertMaterial;
}

const mesh = (
  geometry: THREE.BufferGeometry,
  material: THREE.MeshLambertMaterial,
  x = 0,
  y = 0,
  z = 0,
): THREE.Mesh => {
  const m = new THREE.Mesh(geometry, material);
  m.position.set(x, y, z);
  return m;
};

/** A thin rod from −half to +half along X, Y or Z. */
function rod(
  axis: 'x' | 'y' | 'z',
  half: number,
  radius: number,
  material: THREE.MeshLambertMaterial,
): THREE.Mesh {
  const g = new THREE.CylinderGeometry(radius, radius, 2 * half, 10); // along Y
  if (axis === 'x') g.rotateZ(Math.PI / 2);
  if (axis === 'z') g.rotateX(Math.PI / 2);
  return mesh(g, material);
}

/** Two short pivot pins on the ±axis, from radius `from` to radius `to`. */
function pins(
  axis: 'x' | 'y' | 'z',
  from: number,
  to: number,
  material: THREE.MeshLambertMaterial,
): THREE.Mesh[] {
  const mid = (from + to) / 2;
  return [1, -1].map((sign) => {
    const pin = rod(axis, (to - from) / 2 + TUBE, 0.035, material);
    pin.position[axis] = sign * mid;
    return pin;
  });
}

/** A ring of radius r whose plane has the given rest normal (the torus is built normal to Z). */
function ring(r: number, normal: 'x' | 'y' | 'z', material: THREE.MeshLambertMaterial): THREE.Mesh {
  const g = new THREE.TorusGeometry(r, TUBE, 12, 96);
  if (normal === 'y') g.rotateX(Math.PI / 2);
  if (normal === 'x') g.rotateY(Math.PI / 2);
  return mesh(g, material);
}

/** Builds the whole scene: lights, stand, three rings with their axles, and the aeroplane. */
export function buildGimbal(): GimbalModel {
  const scene = litScene({ x: 3, y: 6, z: 4 }, 1.6);

  const metal = new THREE.MeshLambertMaterial({ color: 0x6b7280 });
  const yawRing = new THREE.MeshLambertMaterial({ color: COLORS.yaw });
  const pitchRing = new THREE.MeshLambertMaterial({ color: COLORS.pitch });
  const rollRing = new THREE.MeshLambertMaterial({ color: COLORS.roll });
  const yawAxle = new THREE.MeshLambertMaterial({ color: COLORS.yaw });
  const rollAxle = new THREE.MeshLambertMaterial({ color: COLORS.roll });

  // The stand and the vertical yaw axle (fixed: yaw turns about it).
  const stand = rod('y', 0.35, 0.05, metal);
  stand.position.y = -RING_RADIUS.yaw - 0.35;
  const topPin = rod('y', 0.2, 0.04, metal);
  topPin.position.y = RING_RADIUS.yaw + 0.15;
  scene.add(topPin);
  const base = new THREE.CylinderGeometry(0.7, 0.8, 0.12, 32);
  scene.add(stand, mesh(base, metal, 0, -RING_RADIUS.yaw - 0.72, 0));
  const yawLine = rod('y', RING_RADIUS.yaw + 0.5, 0.012, yawAxle);
  scene.add(yawLine);

  // Outer ring: turns about Y; its plane holds Y and the pitch pivots on X.
  const yawGroup = new THREE.Group();
  yawGroup.add(ring(RING_RADIUS.yaw, 'z', yawRing));
  // Middle ring: turns about X; its plane holds X and the roll pivots on Z.
  const pitchGroup = new THREE.Group();
  pitchGroup.add(ring(RING_RADIUS.pitch, 'y', pitchRing));
  pitchGroup.add(...pins('x', RING_RADIUS.pitch, RING_RADIUS.yaw, metal));
  pitchGroup.add(rod('z', RING_RADIUS.pitch + 0.5, 0.012, rollAxle)); // the roll axle line
  // Inner ring: turns about Z (the nose line) and carries the aeroplane.
  const rollGroup = new THREE.Group();
  rollGroup.add(ring(RING_RADIUS.roll, 'x', rollRing));
  rollGroup.add(...pins('z', RING_RADIUS.roll, RING_RADIUS.pitch, metal));
  rollGroup.add(buildAeroplane());
  scene.add(yawGroup, pitchGroup, rollGroup);

  return { scene, yawGroup, pitchGroup, rollGroup, yawRing, pitchRing, rollAxle, yawAxle };
}
