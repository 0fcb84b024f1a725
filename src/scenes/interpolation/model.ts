// The interpolation scene's objects: the aeroplane in the middle (drawn with any 3×3 matrix, so the
// matrix lerp can shear it), a faint sphere with the nose's paths (slerp's great circle, and the
// chosen method's), dots where the method is at t = k/n, and the ghost copies r^k q₀ as small outline
// aeroplanes on a larger sphere, each where its nose points. `drawPicture` sets them; every pose
// comes from src/math (logic.ts).
import { Group, Line, Mesh, MeshBasicMaterial, Scene, SphereGeometry } from 'three';
import { rotateVector } from '../../math/action';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import {
  AEROPLANE_RADIUS,
  NOSE_TIP,
  buildAeroplane,
  buildAeroplaneOutline,
} from '../shared/aeroplane';
import {
  MAX_STEPS,
  ghostPoses,
  poseAt,
  traceAt,
  tracePointAt,
  type Arc,
  type Keys,
  type Method,
} from './logic';
import { faintSphere, pathLine, setLinePoints } from '../shared/lines';
import { litScene } from '../shared/lights';
import { setLinearMap, setOrientation, setPosition } from '../shared/three-adapter';

/** Radius of the sphere the nose paths are drawn on. */
export const TRACE_RADIUS = 1.55;
/** Radius of the sphere the ghost copies sit on. */
export const GHOST_RADIUS = 2.45;
/** How big a ghost copy is, against the aeroplane in the middle. */
export const GHOST_SCALE = 0.3;
/** Points in a traced path. */
export const TRACE_SAMPLES = 120;
/** A ball that holds every ghost copy, whatever n and the way round: the camera frames it. */
export const GHOST_BOUND = GHOST_RADIUS + GHOST_SCALE * AEROPLANE_RADIUS;
const NOSE = V.normalize(NOSE_TIP);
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

/** What the picture shows: the two keyframes, the way round, n steps, the method and the time t. */
export interface PictureState {
  readonly keys: Keys;
  readonly arc: Arc;
  readonly n: number;
  readonly method: Method;
  readonly t: number;
}

/**
 * Returns `draw(s)`, which sets every object of `model` for `s`: the aeroplane (and slerp's racing
 * copy) at t, the paths, the dots at t = k/n and the ghost copies. Paths and ghosts are recomputed
 * only when the keyframes, the way round, n or the method change.
 */
export function pictureDrawer(model: InterpolationModel): (s: PictureState) => void {
  let drawn: Omit<PictureState, 't'> | undefined;
  let ghosts: Quat[] = [];
  let dots: V.Vec3[] = [];
  const place = (g: Group, q: Quat) => {
    g.visible = true;
    setOrientation(g, q);
    setPosition(g, V.scale(rotateVector(q, NOSE), GHOST_RADIUS));
  };
  return (s) => {
    setLinearMap(model.plane, poseAt(s.method, s.keys, s.arc, s.t).m);
    model.slerpPlane.visible = s.method !== 'slerp';
    if (model.slerpPlane.visible)
      setOrientation(model.slerpPlane, poseAt('slerp', s.keys, s.arc, s.t).q!);
    if (
      drawn?.keys !== s.keys ||
      drawn.arc !== s.arc ||
      drawn.n !== s.n ||
      drawn.method !== s.method
    ) {
      setLinePoints(
        model.slerpTrace,
        traceAt('slerp', s.keys, s.arc, NOSE, TRACE_RADIUS, TRACE_SAMPLES),
      );
      setLinePoints(
        model.methodTrace,
        traceAt(s.method, s.keys, s.arc, NOSE, TRACE_RADIUS, TRACE_SAMPLES),
      );
      model.methodTrace.visible = s.method !== 'slerp';
      ghosts = ghostPoses(s.keys, s.arc, s.n);
      dots = traceAt(s.method, s.keys, s.arc, NOSE, TRACE_RADIUS, s.n);
      drawn = { keys: s.keys, arc: s.arc, n: s.n, method: s.method };
    }
    model.ghosts.forEach((g, k) => {
      if (k < s.n - 1) place(g, ghosts[k]!);
      else g.visible = false;
    });
    place(model.endGhost, ghosts[s.n - 1]!);
    place(model.startGhost, s.keys.start);
    model.dots.forEach((d, k) => {
      d.visible = k < dots.length;
      if (d.visible) setPosition(d, dots[k]!);
    });
    setPosition(model.current, tracePointAt(s.method, s.keys, s.arc, NOSE, TRACE_RADIUS, s.t));
  };
}
