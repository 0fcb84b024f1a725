// The belt trick, computed ("Uniqueness": q and −q). A ribbon runs from a fixed frame to the
// object; the cross-section a fraction s along it is turned by the orientation the shared path had
// a fraction s of the way: 1 at the fixed end, q(t) at the object. Untangling a 720° turn moves
// the ribbon through the loops L_u of src/math/quaternion-path.ts, the object held still. Pure.
import { rotateVector } from '../../math/action';
import type { Quat } from '../../math/quaternion';
import { samplePath, untangleLoop } from '../../math/quaternion-path';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { AXES, MAX_DEGREES, endSign, pathSpec, type PathState } from '../shared/path-state';

/** Cross-sections along the ribbon (the ribbon is drawn through them). */
export const RIBBON_SECTIONS = 96;

/** The ribbon's length (from the fixed frame at x = −L/2 to the object at x = +L/2) and width. */
export const RIBBON_LENGTH = 3.4;
export const RIBBON_WIDTH = 0.62;

/** The belt-trick scene's state: the shared path, and how far the untangling has gone (0 to 1). */
export interface BeltState extends PathState {
  readonly untangle: number;
}

/**
 * The direction the untangling swings the turn axis through: perpendicular to the axis and to the
 * ribbon's width (z), so the swing shows in the ribbon (y for a turn about the ribbon's length, x).
 */
export function swingDirection(axis: Vec3): Vec3 {
  const a = V.normalize(axis);
  const c = V.cross(V.Z_AXIS, a);
  return V.length(c) > 0.1 ? V.normalize(c) : V.Y_AXIS;
}

/** True when the path is the turn the scene can untangle: 720° about one axis. */
export const isFullDoubleTurn = (s: PathState): boolean =>
  s.mode === 'turn' && Math.abs(s.degrees - MAX_DEGREES) < 1e-9;

/**
 * The ribbon's frames, from the fixed end (s = 0) to the object (s = 1): the path's history, or,
 * while a 720° turn is being untangled, the loop L_u. Both begin at 1 and end at the path's q(t).
 */
export function ribbonFrames(s: BeltState, sections = RIBBON_SECTIONS): Quat[] {
  if (isFullDoubleTurn(s) && s.untangle > 0) {
    const axis = AXES[s.axis];
    const swing = swingDirection(axis);
    return Array.from({ length: sections + 1 }, (_, i) =>
      untangleLoop(axis, swing, s.untangle, i / sections),
    );
  }
  return samplePath(pathSpec(s), sections);
}

/** The two edges of the ribbon, through each frame's turned width direction (0, 0, ±W/2). */
export function ribbonEdges(frames: readonly Quat[]): { left: Vec3[]; right: Vec3[] } {
  const half = V.vec3(0, 0, RIBBON_WIDTH / 2);
  const left: Vec3[] = [];
  const right: Vec3[] = [];
  frames.forEach((q, i) => {
    const centre = V.vec3(-RIBBON_LENGTH / 2 + (RIBBON_LENGTH * i) / (frames.length - 1), 0, 0);
    const w = rotateVector(q, half);
    left.push(V.add(centre, w));
    right.push(V.subtract(centre, w));
  });
  return { left, right };
}

/** How far the ribbon is from flat: the largest turn of any cross-section, in degrees. */
export function largestTwistDegrees(frames: readonly Quat[]): number {
  let most = 0;
  for (const q of frames) most = Math.max(most, 2 * Math.acos(Math.min(1, Math.abs(q.w))));
  return (most * 180) / Math.PI;
}

/** Whether the untangling can run now, and why not in words. */
export interface Untangling {
  readonly possible: boolean;
  readonly why: string;
}

/** What the untangle control can do for this path. */
export function untangling(s: BeltState): Untangling {
  const sign = endSign(s);
  if (isFullDoubleTurn(s)) {
    return {
      possible: true,
      why:
        s.untangle >= 1
          ? 'Untangled: the ribbon is flat, and the object never moved. Two turns of 360° are no turn at all, as a path: q went 1 → −1 → 1.'
          : 'q(t) = +1: the path has come home in S³. Move "Untangle": the ribbon swings round the object, which stays put, and flattens.',
    };
  }
  if (sign === '−1') {
    return {
      possible: false,
      why: 'q(t) = −1. The object is back where it started, but the path ends at −1: every ribbon joining the fixed frame (1) to this object ends at −1 too, and a flat ribbon is 1 all along. So nothing that keeps the object still can flatten it. Turn on to 720°.',
    };
  }
  if (sign === '+1' && s.mode === 'turn') {
    return { possible: false, why: 'No turn yet: the ribbon is flat. Turn the object.' };
  }
  if (sign === '+1') {
    return {
      possible: false,
      why: 'q(t) = +1: this ribbon could be flattened, since its path ends at +1. The scene’s untangling follows a turn of 720°: choose that path to watch it.',
    };
  }
  return {
    possible: false,
    why: 'The object is not back where it started. Turn to 360° (q = −1) or 720° (q = +1) and try to untangle.',
  };
}
