// The interpolation scene's objects: the aeroplane in the middle (drawn with any 3×3 matrix, so the
// matrix lerp can shear it), a faint sphere with the nose's paths (slerp's great circle, and the
// chosen method's), dots where the method is at t = k/n, and the ghost copies r^k q₀ as small outline
// aeroplanes on a larger sphere, each where its nose points. Shapes only; every pose comes from src/math.
import { Group, Line, Mesh, MeshBasicMaterial, Scene, SphereGeometry } from 'three';
import { buildAeroplane, buildAeroplaneOutline } from '../shared/aeroplane';
import { MAX_STEPS } from './logic';
import { faintSphere, pathLine } from '../shared/lines';
import { litScene } from '../shared/lights';

/** Radius of the sphere the nose paths are drawn on. */
export const TRACE_RADIUS = 1.55;
/** Radius of the sphere the ghost copies sit on. */
export const GHOST_RADIUS = 2.45;
/** How big a ghost copy is, against the aeroplane in the middle. */
export const GHOST_SCALE = 0.3;
/** Points in a traced path. */
export const TRACE_SAMPLES = 120;
export const COLORS = {
  slerp: 0x1d4ed8,
  method: 0xb45309,
  start: 0x6b7280,
  end: 0x2e7d32,
} as const;

/** The built scene. */
export interface InterpolationModel {
  readonly scene: Scene;
  readonly plane: Group;
  /** A see-through aeroplane at slerp's pose, shown beside another method so the two can race. */
  readonly slerpPlane: Group;
  readonly slerpTrace: Line;
  readonly methodTrace: Line;
  readonly dots: Mesh[];
  readonly current: Mesh;
  /** Blue ghosts for steps 1 … n − 1, then the green end ghost for step n; the grey start ghost. */
  readonly ghosts: Group[];
  readonly endGhost: Group;
  readonly startGhost: Group;
}

function ghost(color: number): Group {
  const g = buildAeroplaneOutline(color);
  g.scale.setScalar(GHOST_SCALE);
  return g;
}

/** Builds the scene. */
export function buildInterpolationScene(): InterpolationModel {
  const scene = litScene({ x: -3, y: 6, z: 4 }, 1.5);
  const plane = buildAeroplane();
  const slerpPlane = buildAeroplane({ opacity: 0.3 });
  const sphere = faintSphere(TRACE_RADIUS, 0x9aa8c0, 0.12);
  const slerpTrace = pathLine(COLORS.slerp, TRACE_SAMPLES + 1, 0.9);
  const methodTrace = pathLine(COLORS.method, TRACE_SAMPLES + 1);
  const dotGeometry = new SphereGeometry(0.055, 10, 6);
  const dotMaterial = new MeshBasicMaterial({ color: COLORS.method });
  const dots = Array.from({ length: MAX_STEPS + 1 }, () => new Mesh(dotGeometry, dotMaterial));
  const current = new Mesh(
    new SphereGeometry(0.08, 12, 8),
    new MeshBasicMaterial({ color: 0x111827 }),
  );
  const ghosts = Array.from({ length: MAX_STEPS }, () => ghost(COLORS.slerp));
  const endGhost = ghost(COLORS.end);
  const startGhost = ghost(COLORS.start);
  scene.add(
    plane,
    slerpPlane,
    sphere,
    slerpTrace,
    methodTrace,
    current,
    endGhost,
    startGhost,
    ...dots,
    ...ghosts,
  );
  return {
    scene,
    plane,
    slerpPlane,
    slerpTrace,
    methodTrace,
    dots,
    current,
    ghosts,
    endGhost,
    startGhost,
  };
}
