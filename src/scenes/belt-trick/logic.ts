// The belt trick, computed ("Uniqueness": q and −q). A ribbon runs from a fixed frame to the
// object; the cross-section a fraction s along it is turned by the orientation the shared path had
// a fraction s of the way: 1 at the fixed end, q(t) at the object. Untangling a 720° turn moves
// the ribbon through the loops L_u of src/math/quaternion-path.ts, the object held still; the same
// recipe on a 360° turn flattens the ribbon only by turning the object on the way. Pure.
import { rotateVector } from '../../math/action';
import type { Quat } from '../../math/quaternion';
import { rotationAngleBetween } from '../../math/interpolation';
import { samplePath, untangleLoop } from '../../math/quaternion-path';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import {
  AXES,
  MAX_DEGREES,
  endSign,
  pathEnd,
  pathSpec,
  type PathState,
} from '../shared/path-state';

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

/** The turns the untangling starts from: 2 for the 720° turn, 1 for the 360° one, else none. */
export function untangleTurns(s: PathState): 1 | 2 | undefined {
  if (s.mode !== 'turn') return undefined;
  if (Math.abs(s.degrees - MAX_DEGREES) < 1e-9) return 2;
  if (Math.abs(s.degrees - MAX_DEGREES / 2) < 1e-9) return 1;
  return undefined;
}

/**
 * The ribbon's frames, from the fixed end (s = 0) to the object (s = 1): the path's history, or,
 * while a 360° or 720° turn is being untangled, the loop L_u. The first frame is always 1; the last
 * is the path's q(t), except while a 360° turn is untangled: then the object has to turn.
 */
export function ribbonFrames(s: BeltState, sections = RIBBON_SECTIONS): Quat[] {
  const turns = untangleTurns(s);
  if (turns && s.untangle > 0) {
    const axis = AXES[s.axis];
    const swing = swingDirection(axis);
    return Array.from({ length: sections + 1 }, (_, i) =>
      untangleLoop(axis, swing, s.untangle, i / sections, turns),
    );
  }
  return samplePath(pathSpec(s), sections);
}

/** The object's orientation: the ribbon's far end (the path's q(t), unless it had to turn). */
export const objectQuat = (s: BeltState): Quat => ribbonFrames(s, 1)[1]!;

/** How far the object is turned from where the path left it, in degrees (0 while it is held). */
export function objectTurnDegrees(s: BeltState): number {
  return (rotationAngleBetween(objectQuat(s), pathEnd(s)) * 180) / Math.PI;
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

/** What Untangle does for this path: nothing, flatten with the object held, or only by turning it. */
export type UntangleKind = 'held' | 'object-turns' | 'none';

/** Whether the untangling can run now, how, and what to say about it. */
export interface Untangling {
  readonly kind: UntangleKind;
  readonly why: string;
}

/** What the untangle control can do for this path, and the words for where it has got to. */
export function untangling(s: BeltState): Untangling {
  const turns = untangleTurns(s);
  if (turns === 2) {
    return {
      kind: 'held',
      why:
        s.untangle >= 1
          ? 'Untangled: the ribbon is flat, and the object never moved. Two turns of 360° are no turn at all, as a path: q went 1 → −1 → 1.'
          : 'q(t) = +1: the path has come home. Move "Untangle": the ribbon swings round while the object stays put, and it comes flat.',
    };
  }
  if (turns === 1) {
    const turned = objectTurnDegrees(s);
    return {
      kind: 'object-turns',
      why:
        s.untangle <= 0
          ? 'q(t) = −1: the object is back where it started, but the path ends at −1. Try "Untangle" and watch the object.'
          : s.untangle >= 1
            ? 'Flat, but only because the object went round a second time on the way: its q ran from −1 on to +1. So 360° + 360° = 720°, the turn that does untangle. Held still, a 360° twist stays.'
            : `The ribbon comes flat only because the object turns: it is ${turned.toFixed(0)}° away from where it was, on its way round a second time. Held still, a 360° twist stays.`,
    };
  }
  const sign = endSign(s);
  if (sign === '+1' && s.mode === 'turn') {
    return { kind: 'none', why: 'No turn yet: the ribbon is flat. Turn the object.' };
  }
  if (sign === '+1') {
    return {
      kind: 'none',
      why: 'q(t) = +1: this ribbon could be flattened, since its path ends at +1. The scene untangles a turn of 720°: choose “A turn about one axis” and press 720° to watch it.',
    };
  }
  return {
    kind: 'none',
    why: 'The object is not back where it started. Press 360° (q = −1) or 720° (q = +1), then try Untangle.',
  };
}
