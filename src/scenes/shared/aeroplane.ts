// The simple aeroplane most 3D scenes share: a clear nose (red cone, along −Z), top (dark blue
// cockpit and fin, along +Y) and wings (red left tip at −X, green right tip at +X). Solid, see-through
// or as an outline ghost. Only shapes live here; orientations are set from src/math by each scene.
import * as THREE from 'three';
import { vec3, type Vec3 } from '../../math/vec3';

/** The tip of the nose, in the aeroplane's own frame (the nose points along −Z). */
export const NOSE_TIP: Vec3 = Object.freeze(vec3(0, 0, -1.37));
/** The tip of the right (green) wing, in the aeroplane's own frame. */
export const RIGHT_WINGTIP: Vec3 = Object.freeze(vec3(1.29, 0, -0.1));
/** The radius of a sphere that holds the whole aeroplane, centred on its origin. */
export const AEROPLANE_RADIUS = 1.4;

/** Part colours: body, nose, top (cockpit and fin), wing, left tip, right tip. */
export const AEROPLANE_COLORS = {
  body: 0xeeeeee,
  nose: 0xc62828,
  top: 0x1e3a8a,
  wing: 0x55606e,
  left: 0xd32f2f,
  right: 0x2e7d32,
} as const;
type Part = keyof typeof AEROPLANE_COLORS;

/** The shapes: geometry, which colour, where. */
function parts(): { geometry: THREE.BufferGeometry; part: Part; at: [number, number, number] }[] {
  const fuselage = new THREE.CylinderGeometry(0.14, 0.11, 1.9, 16);
  fuselage.rotateX(Math.PI / 2);
  const cone = new THREE.ConeGeometry(0.14, 0.42, 16);
  cone.rotateX(-Math.PI / 2); // tip toward −Z
  return [
    { geometry: fuselage, part: 'body', at: [0, 0, 0] },
    { geometry: cone, part: 'nose', at: [0, 0, -1.16] },
    { geometry: new THREE.SphereGeometry(0.12, 12, 8), part: 'top', at: [0, 0.11, -0.45] }, // cockpit
    { geometry: new THREE.BoxGeometry(2.4, 0.06, 0.52), part: 'wing', at: [0, 0, -0.1] },
    { geometry: new THREE.BoxGeometry(0.18, 0.08, 0.54), part: 'left', at: [-1.2, 0, -0.1] },
    { geometry: new THREE.BoxGeometry(0.18, 0.08, 0.54), part: 'right', at: [1.2, 0, -0.1] },
    { geometry: new THREE.BoxGeometry(0.8, 0.04, 0.24), part: 'wing', at: [0, 0, 0.82] }, // tailplane
    { geometry: new THREE.BoxGeometry(0.05, 0.46, 0.3), part: 'top', at: [0, 0.25, 0.8] }, // fin: marks the top
  ];
}

/** How to draw the aeroplane: opacity < 1 makes a see-through ghost (it writes no depth then). */
export interface AeroplaneStyle {
  readonly opacity?: number;
}

/** The aeroplane as solid (or see-through) meshes: nose along −Z, top along +Y, right wing along +X. */
export function buildAeroplane(style: AeroplaneStyle = {}): THREE.Group {
  const opacity = style.opacity ?? 1;
  const transparent = opacity < 1;
  const materials = new Map<Part, THREE.MeshLambertMaterial>();
  const material = (part: Part) => {
    let m = materials.get(part);
    if (!m) {
      m = new THREE.MeshLambertMaterial({
        color: AEROPLANE_COLORS[part],
        transparent,
        opacity,
        depthWrite: !transparent,
      });
      materials.set(part, m);
    }
    return m;
  };
  const plane = new THREE.Group();
  for (const { geometry, part, at } of parts()) {
    const mesh = new THREE.Mesh(geometry, material(part));
    mesh.position.set(...at);
    plane.add(mesh);
  }
  return plane;
}

/** The aeroplane as an outline ghost: the edges of every part, in one colour (nose and tips kept). */
export function buildAeroplaneOutline(color: number): THREE.Group {
  const edge = new THREE.LineBasicMaterial({ color });
  const tips = new Map<Part, THREE.LineBasicMaterial>();
  const plane = new THREE.Group();
  for (const { geometry, part, at } of parts()) {
    const edges = new THREE.EdgesGeometry(geometry, 20);
    geometry.dispose(); // only its edges are kept
    let m = edge;
    if (part === 'nose' || part === 'left' || part === 'right') {
      m = tips.get(part) ?? new THREE.LineBasicMaterial({ color: AEROPLANE_COLORS[part] });
      tips.set(part, m);
    }
    const lines = new THREE.LineSegments(edges, m);
    lines.position.set(...at);
    plane.add(lines);
  }
  return plane;
}
