// The gimbal-lock scene's objects: the shared aeroplane (src/scenes/shared/aeroplane.ts) in a
// three-ring gimbal on a stand, and beside it the quaternion twin: the same aeroplane alone in the
// outline of its arcball, with the axis the locked rig loses. Only shapes live here; positions come
// from layout.ts and orientations from src/math, set by the scene.
import * as THREE from 'three';
import * as V from '../../math/vec3';
import { litScene } from '../shared/lights';
import { buildAeroplane } from '../shared/aeroplane';
import { buildArrow, buildPolyline, type Arrow } from '../shared/shapes';
import { setPosition } from '../shared/three-adapter';
import { BALL_RADIUS, CAMERA, RIG_CENTRE, TWIN_CENTRE } from './layout';
import { rotateVector } from '../../math/action';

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
  ball: 0x8a94a6,
  lostAxis: 0xc77700,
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
  /** The twin's aeroplane (turned by q) and the lost axis through it (placed by the scene). */
  twin: THREE.Group;
  lostAxis: Arrow;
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

/** The outline of the twin's ball as the camera sees it: a circle at right angles to the view. */
function ballOutline(): THREE.Line {
  const n = 96;
  const { orientation } = CAMERA;
  const right = rotateVector(orientation, V.X_AXIS);
  const up = rotateVector(orientation, V.Y_AXIS);
  const points = Array.from({ length: n + 1 }, (_, i) => {
    const t = (2 * Math.PI * i) / n;
    return V.add(V.scale(right, BALL_RADIUS * Math.cos(t)), V.scale(up, BALL_RADIUS * Math.sin(t)));
  });
  const outline = buildPolyline(COLORS.ball, n + 1, 0.8);
  outline.set(points);
  return outline.line;
}

/** Builds the whole scene: lights, the rig (stand, three rings with their axles, the aeroplane) and the twin. */
export function buildGimbal(): GimbalModel {
  const scene = litScene({ x: 3, y: 6, z: 4 }, 1.6);
  const rig = new THREE.Group();
  setPosition(rig, RIG_CENTRE);
  scene.add(rig);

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
  rig.add(topPin);
  const base = new THREE.CylinderGeometry(0.7, 0.8, 0.12, 32);
  rig.add(stand, mesh(base, metal, 0, -RING_RADIUS.yaw - 0.72, 0));
  const yawLine = rod('y', RING_RADIUS.yaw + 0.5, 0.012, yawAxle);
  rig.add(yawLine);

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
  rig.add(yawGroup, pitchGroup, rollGroup);

  // The twin: the same aeroplane, free in its ball; the lost axis is set in world coordinates.
  const twinBall = new THREE.Group();
  setPosition(twinBall, TWIN_CENTRE);
  const twin = buildAeroplane();
  twinBall.add(twin, ballOutline());
  const lostAxis = buildArrow(COLORS.lostAxis, 0.03);
  scene.add(twinBall, lostAxis.group);

  return {
    scene,
    yawGroup,
    pitchGroup,
    rollGroup,
    yawRing,
    pitchRing,
    rollAxle,
    yawAxle,
    twin,
    lostAxis,
  };
}
