// The hypersphere scene's objects: the grid's lines and circles, the turn's great circle, the two
// ways of a slerp, the path so far, and the points q, −q, q₀, q₁ and the centre. Shapes only: every
// point is a point of S³ projected by logic.ts (src/math); three.js draws them as given.
import * as THREE from 'three';
import type { Vec3 } from '../../math/vec3';
import { litScene } from '../shared/lights';
import { buildDot } from '../shared/shapes';
import { setPosition } from '../shared/three-adapter';
import type { MapPoint, S3Figure } from './logic';

/** The colours of the picture; the labels' CSS (hypersphere.css) uses the same ones. */
export const S3_COLORS = {
  gridLine: 0x7a8699,
  gridCircle: 0xa9b3c4,
  circle: 0x7b2cbf,
  way: 0xe07b00,
  path: 0xc2185b,
  q: 0x1f4fd1,
  minusQ: 0xd62828,
  end: 0x3a3f4a,
} as const;

/** Line pieces with room for `capacity` points: set() draws runs of points, each as a polyline. */
export interface RunsLine {
  readonly line: THREE.LineSegments;
  set(runs: readonly (readonly Vec3[])[]): void;
}

/**
 * Builds a RunsLine of one colour and opacity; `thick` (CSS pixels) also draws its points as
 * squares that size, so a strong path reads thicker than WebGL's one-pixel lines.
 */
export function runsLine(color: number, capacity: number, opacity = 1, thick = 0): RunsLine {
  const geometry = new THREE.BufferGeometry();
  const positions = new Float32Array(6 * capacity);
  const attr = new THREE.BufferAttribute(positions, 3);
  geometry.setAttribute('position', attr);
  const material = new THREE.LineBasicMaterial({ color, transparent: opacity < 1, opacity });
  const line = new THREE.LineSegments(geometry, material);
  line.frustumCulled = false; // its points move
  if (thick > 0) {
    const dots = new THREE.Points(
      geometry,
      new THREE.PointsMaterial({ color, size: thick, sizeAttenuation: false }),
    );
    dots.frustumCulled = false;
    line.add(dots);
  }
  return {
    line,
    set(runs) {
      let n = 0; // vertices written: two per piece
      const put = (p: Vec3) => {
        positions[3 * n] = p.x;
        positions[3 * n + 1] = p.y;
        positions[3 * n + 2] = p.z;
        n++;
      };
      for (const run of runs) {
        for (let i = 1; i < run.length && n + 2 <= 2 * capacity; i++) {
          put(run[i - 1]!);
          put(run[i]!);
        }
      }
      attr.needsUpdate = true;
      geometry.setDrawRange(0, n);
    },
  };
}

/** The built scene and what the scene file moves. */
export interface S3Model {
  readonly scene: THREE.Scene;
  /** Draws the grid of one pole (its lines and its circles). */
  setGrid(lines: readonly Vec3[][], circles: readonly Vec3[][]): void;
  /** Draws a figure: paths, ways and points. */
  setFigure(f: S3Figure): void;
}

const CAPACITY = 2048; // points: the circles have 513, a drag at most 721

/** Builds the scene ("Spherical Interpolation"). */
export function buildS3Model(): S3Model {
  const scene = litScene({ x: 3, y: 6, z: 5 }, 1.4);
  const gridLines = runsLine(S3_COLORS.gridLine, CAPACITY, 0.8);
  const gridCircles = runsLine(S3_COLORS.gridCircle, CAPACITY, 0.9);
  const circle = runsLine(S3_COLORS.circle, CAPACITY, 0.45);
  const other = runsLine(S3_COLORS.way, CAPACITY, 0.55);
  const chosen = runsLine(S3_COLORS.way, CAPACITY, 1, 3);
  const path = runsLine(S3_COLORS.path, CAPACITY, 1, 4);
  const dot = (color: number, radius: number) => {
    const d = buildDot(color, radius);
    scene.add(d.mesh);
    return d.mesh;
  };
  scene.add(gridLines.line, gridCircles.line, circle.line, other.line, chosen.line, path.line);
  const centre = dot(S3_COLORS.end, 0.035);
  const dots = {
    q: dot(S3_COLORS.q, 0.085),
    minusQ: dot(S3_COLORS.minusQ, 0.085),
    q0: dot(S3_COLORS.end, 0.055),
    end: dot(S3_COLORS.end, 0.055),
    otherEnd: dot(S3_COLORS.end, 0.045),
  };
  const place = (mesh: THREE.Mesh, at: MapPoint | undefined) => {
    mesh.visible = at?.onMap === true;
    if (at?.onMap) setPosition(mesh, at.p);
  };
  return {
    scene,
    setGrid(lines, circles) {
      gridLines.set(lines);
      gridCircles.set(circles);
      centre.visible = true;
    },
    setFigure(f) {
      circle.set(f.circle);
      other.set(f.otherWay);
      chosen.set(f.chosenWay);
      path.set(f.path);
      place(dots.q, f.qAt);
      place(dots.minusQ, f.minusQAt);
      place(dots.q0, f.ends?.q0);
      place(dots.end, f.ends?.end);
      place(dots.otherEnd, f.ends?.otherEnd);
    },
  };
}
