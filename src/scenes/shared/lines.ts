// The three.js pieces the sphere scenes share: a faint see-through sphere, and lines
// with room for a path of points that is rewritten as the reader drags. Shapes only; the points come
// from src/math.
import * as THREE from 'three';
import type { Vec3 } from '../../math/vec3';

/** A see-through sphere that paths are drawn on, drawn after the opaque parts ("Great Circle Rotation", "Spherical Interpolation"). */
export function faintSphere(
  radius: number,
  color: number,
  opacity: number,
  segments: readonly [number, number] = [40, 24],
): THREE.Mesh {
  return new THREE.Mesh(
    new THREE.SphereGeometry(radius, segments[0], segments[1]),
    new THREE.MeshLambertMaterial({ color, transparent: true, opacity, depthWrite: false }),
  );
}

/** A line with room for `capacity` points, never culled (its points move) ("Great Circle Rotation", "Spherical Interpolation"). */
export function pathLine(
  color: number,
  capacity: number,
  opacity = 1,
  depthWrite = true,
): THREE.Line {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * capacity), 3));
  const material = new THREE.LineBasicMaterial({
    color,
    transparent: opacity < 1,
    opacity,
    depthWrite,
  });
  const l = new THREE.Line(geometry, material);
  l.frustumCulled = false; // the bounding sphere would have to follow every change
  return l;
}

/** The positions array of a line made by `pathLine` (x, y, z triples). */
export const linePositions = (l: THREE.Line): Float32Array =>
  (l.geometry.getAttribute('position') as THREE.BufferAttribute).array as Float32Array;

/** Writes points into a line and draws that many, as many as fit ("Great Circle Rotation", "Spherical Interpolation"). */
export function setLinePoints(l: THREE.Line, points: readonly Vec3[]): void {
  const arr = linePositions(l);
  const n = Math.min(points.length, arr.length / 3);
  for (let i = 0; i < n; i++) {
    arr[3 * i] = points[i]!.x;
    arr[3 * i + 1] = points[i]!.y;
    arr[3 * i + 2] = points[i]!.z;
  }
  setDrawnCount(l, n);
}

/** Marks a line's positions as changed and draws its first `count` points. */
export function setDrawnCount(l: THREE.Line, count: number): void {
  l.geometry.getAttribute('position').needsUpdate = true;
  l.geometry.setDrawRange(0, count);
}
