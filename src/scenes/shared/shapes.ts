// Small drawing pieces the rotation scenes share (action, q-and-minus-q, quaternion-matrix): an arrow between two points, a polyline, a dot, and
// HTML labels pinned to 3-D points over the picture. Directions, positions and projections come from
// src/math (rotationBetween, orbit-camera); three.js only draws them.
import * as THREE from 'three';
import { rotationBetween } from '../../math/great-circle';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { setOrientation, setPosition } from './three-adapter';
import { projectToPicture, type OrbitPose } from './orbit-camera';

/** An arrow from one point to another: a shaft and a cone head; its colour can be changed. */
export interface Arrow {
  readonly group: THREE.Group;
  readonly material: THREE.MeshLambertMaterial;
  /** Places the arrow from `from` to `to`; hidden when they (nearly) coincide. */
  set(from: Vec3, to: Vec3): void;
}

/** Builds an arrow of shaft radius `radius` (the head is 2.6× wider and 0.16 long at most). */
export function buildArrow(color: number, radius = 0.022): Arrow {
  const material = new THREE.MeshLambertMaterial({ color });
  const shaftGeometry = new THREE.CylinderGeometry(radius, radius, 1, 10);
  shaftGeometry.translate(0, 0.5, 0); // from y = 0 to y = 1
  const shaft = new THREE.Mesh(shaftGeometry, material);
  const head = new THREE.Mesh(new THREE.ConeGeometry(radius * 2.6, 1, 14), material);
  const group = new THREE.Group();
  group.add(shaft, head);
  return {
    group,
    material,
    set(from, to) {
      const d = V.subtract(to, from);
      const len = V.length(d);
      group.visible = len > 1e-6;
      if (!group.visible) return;
      const headLength = Math.min(0.16, len * 0.4);
      setPosition(group, from);
      setOrientation(group, rotationBetween(V.Y_AXIS, V.scale(d, 1 / len)));
      shaft.scale.set(1, len - headLength, 1);
      head.scale.set(1, headLength, 1);
      head.position.set(0, len - headLength / 2, 0);
    },
  };
}

/** A polyline with room for `capacity` points. */
export interface Polyline {
  readonly line: THREE.Line;
  readonly material: THREE.LineBasicMaterial;
  set(points: readonly Vec3[]): void;
}

/** Builds a polyline of `capacity` points (dashed look is left to the material's opacity). */
export function buildPolyline(color: number, capacity: number, opacity = 1): Polyline {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(capacity * 3), 3));
  const material = new THREE.LineBasicMaterial({ color, transparent: opacity < 1, opacity });
  const line = new THREE.Line(geometry, material);
  line.frustumCulled = false;
  return {
    line,
    material,
    set(points) {
      const attr = geometry.getAttribute('position') as THREE.BufferAttribute;
      const arr = attr.array as Float32Array;
      const n = Math.min(points.length, capacity);
      for (let i = 0; i < n; i++) {
        arr[3 * i] = points[i]!.x;
        arr[3 * i + 1] = points[i]!.y;
        arr[3 * i + 2] = points[i]!.z;
      }
      attr.needsUpdate = true;
      geometry.setDrawRange(0, n);
    },
  };
}

/** A dot (small sphere) of the given radius. */
export function buildDot(
  color: number,
  radius = 0.06,
): { mesh: THREE.Mesh; material: THREE.MeshLambertMaterial } {
  const material = new THREE.MeshLambertMaterial({ color });
  return { mesh: new THREE.Mesh(new THREE.SphereGeometry(radius, 18, 12), material), material };
}

/** HTML labels over the picture, each pinned to a 3-D point (decorative: the readouts say it all). */
export interface Labels {
  readonly element: HTMLElement;
  /** The label element `key` (created on first use) with text `text` and extra class `cls`. */
  label(key: string, text: string, cls?: string): HTMLElement;
  /** Puts label `key` at world point p for the camera pose and the picture's size; hides it if behind. */
  place(
    key: string,
    p: Vec3,
    pose: OrbitPose,
    width: number,
    height: number,
    dx?: number,
    dy?: number,
  ): void;
}

/** Creates the label layer inside `parent` (the viewport). */
export function createLabels(parent: HTMLElement, className: string): Labels {
  const doc = parent.ownerDocument;
  const layer = doc.createElement('div');
  layer.className = `picture-labels ${className}`;
  layer.setAttribute('aria-hidden', 'true');
  parent.append(layer);
  const byKey = new Map<string, HTMLElement>();
  const label = (key: string, text: string, cls = ''): HTMLElement => {
    let el = byKey.get(key);
    if (!el) {
      el = doc.createElement('span');
      el.dataset.label = key;
      layer.append(el);
      byKey.set(key, el);
    }
    if (el.textContent !== text) el.textContent = text;
    const want = `picture-label ${cls}`.trim();
    if (el.className !== want) el.className = want;
    return el;
  };
  return {
    element: layer,
    label,
    place(key, p, pose, width, height, dx = 0, dy = 0) {
      const el = byKey.get(key);
      if (!el) return;
      const s = projectToPicture(pose, p, width, height);
      el.hidden = !(s.depth > 0);
      // Kept whole inside the picture (a label near the edge slides in rather than being cut off).
      const half = el.offsetWidth / 2 + 2;
      const x = Math.min(width - half, Math.max(half, s.x + dx));
      const y = Math.min(height - 10, Math.max(10, s.y + dy));
      el.style.transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px) translate(-50%, -50%)`;
    },
  };
}
