// The rotation-ball scene's objects: the translucent ball and its outline, faint axes through it,
// the traced path (or the loop being shrunk) broken at its jumps, faint earlier loops of the family,
// the jumps' paired markers joined by dashed half circles, and the current rotation as a dot. Shapes
// only: every point comes from logic.ts (src/math), in radians, and is scaled into the ball here.
import * as THREE from 'three';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { litScene } from '../shared/lights';
import { faintSphere, pathLine, setLinePoints } from '../shared/lines';
import { buildDot } from '../shared/shapes';
import { setPosition } from '../shared/three-adapter';
import { BALL_RADIUS, toScene, type BallTrace } from './logic';

/** Colours (the labels' CSS in rotation-ball.css uses the same). */
export const BALL_COLORS = {
  ball: 0xb8c4d8,
  rim: 0x6b7a96,
  axis: 0x8a94a6,
  path: 0xc2185b,
  ghost: 0xc2185b,
  jump: 0xd35400,
  now: 0x222831,
} as const;

/** At most this many jumps are marked (a long drag can cross more; the readout counts them all). */
export const MAX_MARKED = 8;
/** Points in each jump's dashed half circle. */
export const ARC_POINTS = 48;

/** Line segments with room for `capacity` pieces of two points each, set from polylines. */
export interface Segments {
  readonly lines: THREE.LineSegments;
  /** Draws each polyline (radians, scaled into the ball), or every other piece of it when dashed. */
  set(polylines: readonly (readonly Vec3[])[], dashed?: boolean): void;
}

/** Builds line segments of `color` and `opacity` with room for `capacity` pieces. */
function segments(color: number, capacity: number, opacity = 1): Segments {
  const array = new Float32Array(capacity * 6);
  const geometry = new THREE.BufferGeometry();
  const attribute = new THREE.BufferAttribute(array, 3);
  geometry.setAttribute('position', attribute);
  const material = new THREE.LineBasicMaterial({
    color,
    transparent: opacity < 1,
    opacity,
    depthWrite: opacity >= 1,
  });
  const lines = new THREE.LineSegments(geometry, material);
  lines.frustumCulled = false; // its points move
  let n = 0;
  const put = (p: Vec3) => {
    const s = toScene(p);
    array[3 * n] = s.x;
    array[3 * n + 1] = s.y;
    array[3 * n + 2] = s.z;
    n++;
  };
  return {
    lines,
    set(polylines, dashed = false) {
      n = 0;
      for (const line of polylines) {
        for (let i = 1; i < line.length && n + 2 <= 2 * capacity; i++) {
          if (dashed && i % 2 === 0) continue;
          put(line[i - 1]!);
          put(line[i]!);
        }
      }
      attribute.needsUpdate = true;
      geometry.setDrawRange(0, n);
    },
  };
}

/** The built scene and what the scene file sets on each draw. */
export interface BallModel {
  readonly scene: THREE.Scene;
  /** The ball's outline as the camera sees it (scene units). */
  setRim(points: readonly Vec3[]): void;
  /** The loop drawn strongly, its faint ghosts, and its jumps with their dashed arcs (radians). */
  setTrace(
    trace: BallTrace,
    ghosts: readonly BallTrace[],
    arcs: readonly (readonly Vec3[])[],
  ): void;
  /** The current rotation (radians). */
  setNow(r: Vec3): void;
}

/**
 * Builds the scene with room for traces of up to `capacity` samples, `ghostCount` faint loops, and
 * the strong loop drawn at each of `offsets` (scene units) to thicken it.
 */
export function buildBallModel(
  capacity: number,
  ghostCount: number,
  offsets: readonly Vec3[],
): BallModel {
  const scene = litScene({ x: 3, y: 5, z: 4 }, 1.3);
  const ball = faintSphere(BALL_RADIUS, BALL_COLORS.ball, 0.16, [48, 32]);
  ball.renderOrder = 1; // after the opaque parts, so they show through it
  const rim = pathLine(BALL_COLORS.rim, 129, 0.8);
  const axes = segments(BALL_COLORS.axis, 3, 0.7);
  const reach = 1.15 * Math.PI;
  axes.set([V.X_AXIS, V.Y_AXIS, V.Z_AXIS].map((a) => [V.scale(a, -reach), V.scale(a, reach)]));
  // The strong loop drawn once at each offset across the line of sight, so it reads as a thick
  // line (WebGL lines are 1 px wide).
  const path = offsets.map((offset) => {
    const copy = segments(BALL_COLORS.path, capacity + 2 * MAX_MARKED);
    setPosition(copy.lines, offset);
    return copy;
  });
  const ghosts = Array.from({ length: ghostCount }, () =>
    segments(BALL_COLORS.ghost, capacity + 2 * MAX_MARKED, 0.28),
  );
  const arcs = segments(BALL_COLORS.jump, MAX_MARKED * ARC_POINTS);
  const marks = Array.from({ length: 2 * MAX_MARKED }, () => buildDot(BALL_COLORS.jump, 0.045));
  const now = buildDot(BALL_COLORS.now, 0.06);
  const centre = buildDot(BALL_COLORS.axis, 0.025);
  scene.add(rim, axes.lines, arcs.lines, now.mesh, centre.mesh);
  for (const p of path) scene.add(p.lines);
  for (const g of ghosts) scene.add(g.lines);
  for (const m of marks) scene.add(m.mesh);
  scene.add(ball);

  return {
    scene,
    setRim: (points) => setLinePoints(rim, points),
    setTrace(trace, faint, arcPoints) {
      for (const p of path) p.set(trace.pieces);
      ghosts.forEach((g, i) => g.set(faint[i]?.pieces ?? []));
      arcs.set(arcPoints.slice(0, MAX_MARKED), true);
      marks.forEach((m, i) => {
        const jump = trace.jumps[i >> 1];
        m.mesh.visible = jump !== undefined && i >> 1 < MAX_MARKED;
        if (jump) setPosition(m.mesh, toScene(i % 2 === 0 ? jump.exit : jump.entry));
      });
    },
    setNow: (r) => setPosition(now.mesh, toScene(r)),
  };
}
