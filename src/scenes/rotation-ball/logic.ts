// Scene "rotation-ball" ("Uniqueness"), its pure part: every rotation as the point θn̂ of the ball of
// radius π, the shared quaternion path traced through it with its jumps across the surface (where
// θn̂ goes from πn̂ to −πn̂, one rotation), and the family of loops that shrinks a 720° turn to the
// point 0. No DOM, no three.js: every number comes from src/math.
import { toRotationVector } from '../../math/hypersphere';
import type { Quat } from '../../math/quaternion';
import { samplePath, untangleLoop } from '../../math/quaternion-path';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { formatNumber } from '../../widgets/numbers';
import { cameraAxes, placeCamera, type OrbitPose } from '../shared/orbit-camera';
import { AXES, MAX_DEGREES, PATH_START, pathSpec, type PathState } from '../shared/path-state';

/** The scene's state: the shared path, and how far the 720° loop is shrunk (u from 0 to 1). */
export interface BallState extends PathState {
  readonly u: number;
}

/** Where the scene starts: the shared start, the loop not shrunk. */
export const BALL_START: BallState = { ...PATH_START, u: 0 };

/** The drawn ball's radius in scene units: the ball of radius π, scaled by 1/π. */
export const BALL_RADIUS = 1;

/** A rotation vector (radians) as a point of the drawn ball (scene units). */
export const toScene = (r: Vec3): Vec3 => V.scale(r, BALL_RADIUS / Math.PI);

/** Samples along the path and along each loop of the shrinking family. */
export const PATH_SAMPLES = 360;
export const LOOP_SAMPLES = 240;

/** A point this close to |θn̂| = π is on the surface, where πn̂ and −πn̂ are one rotation. */
const ON_SURFACE = 1e-9;

/**
 * The ball point θn̂ of q ("Uniqueness"); a point on the surface is taken on the side nearer
 * `previous` (both ends of the diameter are the same rotation), so a path that only touches the
 * surface does not jump.
 */
export function ballPoint(q: Quat, previous?: Vec3): Vec3 {
  const r = toRotationVector(q);
  if (!previous || Math.abs(V.length(r) - Math.PI) > ON_SURFACE) return r;
  return V.dot(r, previous) >= 0 ? r : V.scale(r, -1);
}

/** A jump across the surface: the path leaves at `exit` and comes back in at `entry` = −exit. */
export interface Jump {
  /** The index of the first sample after the jump. */
  readonly index: number;
  readonly exit: Vec3;
  readonly entry: Vec3;
}

/** A path traced through the ball: pieces broken at the jumps, the jumps, and the last point. */
export interface BallTrace {
  readonly pieces: readonly (readonly Vec3[])[];
  readonly jumps: readonly Jump[];
  readonly end: Vec3;
  /** The largest θ reached along the path (radians). */
  readonly reach: number;
}

/**
 * The unit axis where the path from a to b meets the surface, w = 0 (the sign of w changes there):
 * the vector part of the chord's point at w = 0, turned to point the way the path was going out.
 */
function surfaceAxis(a: Quat, b: Quat, from: Vec3): Vec3 {
  const t = a.w === b.w ? 0.5 : a.w / (a.w - b.w);
  const v = V.vec3(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z));
  const n = V.normalize(v);
  return V.dot(n, from) >= 0 ? n : V.scale(n, -1);
}

/**
 * The samples of a path traced through the ball ("Uniqueness"): where consecutive points are more
 * than π apart the path has crossed the surface (a continuous path moves a little between samples;
 * only a jump from near πn̂ to near −πn̂ covers the ball's width). Each piece ends on the surface
 * at the exit, the next starts at the antipodal entry.
 */
export function traceInBall(quats: readonly Quat[]): BallTrace {
  const pieces: Vec3[][] = [];
  const jumps: Jump[] = [];
  let piece: Vec3[] = [];
  let previous: Vec3 | undefined;
  let reach = 0;
  quats.forEach((q, i) => {
    const r = ballPoint(q, previous);
    if (previous && V.length(V.subtract(r, previous)) > Math.PI) {
      const axis = surfaceAxis(quats[i - 1]!, q, previous);
      const exit = V.scale(axis, Math.PI);
      const entry = V.scale(axis, -Math.PI);
      piece.push(exit);
      pieces.push(piece);
      piece = [entry];
      jumps.push({ index: i, exit, entry });
      reach = Math.PI;
    }
    piece.push(r);
    reach = Math.max(reach, V.length(r));
    previous = r;
  });
  pieces.push(piece);
  return { pieces, jumps, end: previous ?? V.ZERO3, reach };
}

/** The samples the path is traced at: finer for a long arcball drag. */
const pathSamples = (s: PathState): number =>
  s.mode === 'drag' ? Math.max(PATH_SAMPLES, s.drag.length - 1) : PATH_SAMPLES;

/** The shared path traced through the ball ("Uniqueness"). */
export const tracePath = (s: PathState): BallTrace =>
  traceInBall(samplePath(pathSpec(s), pathSamples(s)));

/** The turns the shrinking starts from: 2 at the 720° turn, 1 at the 360° turn, else none. */
export function shrinkTurns(s: PathState): 1 | 2 | undefined {
  if (s.mode !== 'turn') return undefined;
  if (s.degrees === MAX_DEGREES) return 2;
  if (s.degrees === MAX_DEGREES / 2) return 1;
  return undefined;
}

/** True when the path is the 720° turn, whose loop shrinks with both ends held at no turn. */
export const isTwoFullTurns = (s: PathState): boolean => shrinkTurns(s) === 2;

/** The direction the loop swings through as it shrinks: perpendicular to the turn's axis. */
export const swingAxis = (axis: Vec3): Vec3 => V.anyPerpendicular(axis);

/**
 * The loop L_u of the family that shrinks the turn about `axis` (src/math untangleLoop), traced
 * through the ball. From the 720° turn (turns = 2) it ends at the single point 0 with both ends
 * held there; from the 360° turn (turns = 1) it reaches 0 only by letting its end go on the way.
 */
export function shrinkLoop(
  axis: Vec3,
  u: number,
  samples = LOOP_SAMPLES,
  turns: 1 | 2 = 2,
): BallTrace {
  const m = swingAxis(axis);
  const quats = Array.from({ length: samples + 1 }, (_, i) =>
    untangleLoop(axis, m, u, i / samples, turns),
  );
  return traceInBall(quats);
}

/** How far the end of the 360° loop L_u has moved from no turn, in degrees (up to 180°). */
export function loopEndDegrees(axis: Vec3, u: number, turns: 1 | 2): number {
  const end = untangleLoop(axis, swingAxis(axis), u, 1, turns);
  return (V.length(ballPoint(end)) * 180) / Math.PI;
}

/** The earlier loops of the family drawn faintly behind the current one. */
export const GHOST_US: readonly number[] = [0, 0.25, 0.5, 0.75];

/** The family's loops shown for shrink u: the current one, and the ghosts before it. */
export function shrinkFamily(
  s: BallState,
  turns: 1 | 2 = 2,
): { loop: BallTrace; ghosts: BallTrace[] } {
  const axis = AXES[s.axis];
  return {
    loop: shrinkLoop(axis, s.u, LOOP_SAMPLES, turns),
    // Done shrinking, the point stands alone: no ghosts of the loops it came from.
    ghosts:
      s.u >= 1
        ? []
        : GHOST_US.filter((g) => g < s.u - 0.02).map((g) =>
            shrinkLoop(axis, g, LOOP_SAMPLES, turns),
          ),
  };
}

/** A label beside the surface: where it goes (radians) and what it says. */
export interface JumpLabel {
  readonly at: Vec3;
  readonly text: string;
}

/** Jump labels closer than this (radians) are merged into one. */
const SAME_PLACE = 0.15;

/** The labels of the jumps' ends, "out 1" at an exit and "in 1" at its entry; coinciding ones merge. */
export function jumpLabels(jumps: readonly Jump[]): JumpLabel[] {
  const groups: { at: Vec3; out: number[]; in: number[] }[] = [];
  const add = (at: Vec3, kind: 'out' | 'in', n: number) => {
    const g = groups.find((x) => V.length(V.subtract(x.at, at)) < SAME_PLACE);
    if (g) g[kind].push(n);
    else groups.push({ at, out: kind === 'out' ? [n] : [], in: kind === 'in' ? [n] : [] });
  };
  jumps.forEach((j, i) => {
    add(j.exit, 'out', i + 1);
    add(j.entry, 'in', i + 1);
  });
  return groups.map((g) => ({
    at: g.at,
    text: [
      g.out.length ? `out ${g.out.join(', ')}` : '',
      g.in.length ? `in ${g.in.join(', ')}` : '',
    ]
      .filter(Boolean)
      .join(' · '),
  }));
}

/**
 * A half circle just outside the ball from a jump's exit to its entry: the dashed mark that says the
 * two points are one rotation. Its plane faces `towards` (the camera) as nearly as it can, so it is
 * seen open, and it bows to the side of `bow`. Points in radians; `count` + 1 of them.
 */
export function jumpArc(jump: Jump, towards: Vec3, bow: Vec3, count: number): Vec3[] {
  const e = V.normalize(jump.exit);
  let p = V.cross(towards, e);
  if (V.length(p) < 1e-6) p = V.anyPerpendicular(e);
  p = V.normalize(p);
  if (V.dot(p, bow) < 0) p = V.scale(p, -1);
  const r = 1.08 * Math.PI;
  return Array.from({ length: count + 1 }, (_, i) => {
    const a = (Math.PI * i) / count;
    return V.add(V.scale(e, r * Math.cos(a)), V.scale(p, r * Math.sin(a)));
  });
}

/** Whether the path is a loop that shrinks to a point: only a loop that ends at q = +1 does. */
export type Shrinkable = 'yes' | 'no' | 'not a loop';

/** The answer for a path ending at sign (endSign): +1 even crossings, −1 odd, neither no loop. */
export const shrinkable = (sign: '+1' | '−1' | undefined): Shrinkable =>
  sign === '+1' ? 'yes' : sign === '−1' ? 'no' : 'not a loop';

/** "never", "once", "twice", "3 times". */
export const times = (n: number): string =>
  n === 0 ? 'never' : n === 1 ? 'once' : n === 2 ? 'twice' : `${n} times`;

/** What the picture shows for a state: the path, the loop drawn strongly and the faint ghosts. */
export interface BallPicture {
  /** The shared path, traced: its jumps are the crossings so far. */
  readonly path: BallTrace;
  /** True at the 360° and 720° turns, where the loop L_u of the shrinking family stands in for the path. */
  readonly shrinking: boolean;
  /** The turns the family starts from (1: 360°, 2: 720°), while shrinking. */
  readonly turns?: 1 | 2;
  /** While shrinking: how far the loop's end has moved from no turn, in degrees (0 for 720°). */
  readonly endMoved: number;
  /** The loop drawn strongly: L_u at the 720° turn, else the path. */
  readonly shown: BallTrace;
  readonly ghosts: readonly BallTrace[];
}

/** The picture of state s ("Uniqueness"). */
export function ballPicture(s: BallState): BallPicture {
  const path = tracePath(s);
  const turns = shrinkTurns(s);
  if (!turns) return { path, shrinking: false, shown: path, ghosts: [], endMoved: 0 };
  const { loop, ghosts } = shrinkFamily(s, turns);
  const endMoved = turns === 1 ? loopEndDegrees(AXES[s.axis], s.u, 1) : 0;
  return { path, shrinking: true, turns, shown: loop, ghosts, endMoved };
}

/** The live note: why this loop can or cannot shrink, or what to do to make one. */
export function ballMessage(
  s: BallState,
  pic: BallPicture,
  sign: '+1' | '−1' | undefined,
  turned: number,
): string {
  const n = pic.path.jumps.length;
  if (pic.shrinking && pic.turns === 1) {
    if (s.u <= 0)
      return `This loop ends at q = −1, the same rotation as +1, and crosses the surface once. Sliding a loop moves its crossings, but they come and go only in pairs: the count stays odd, so with both ends held at no turn this loop can never shrink. Try “Shrink the loop” and watch its end.`;
    if (s.u >= 1)
      return 'It reached the centre, but only because its end let go and went round a second time (q from −1 on to +1): 360° + 360° = 720°, the loop that does shrink. Held at no turn at both ends, a loop crossing once cannot: its one crossing has no partner to cancel with.';
    return `The loop shrinks only by letting go of its end: the end is now ${formatNumber(pic.endMoved, 0)}° from no turn, and its one crossing slides off that free end. Held at the centre at both ends, a 360° loop cannot shrink.`;
  }
  if (pic.shrinking) {
    const k = pic.shown.jumps.length;
    if (s.u >= 1)
      return 'The loop has shrunk to the single point 0, no turn at all, without ever breaking: the 720° turn can be undone, as the belt untangles.';
    if (k === 0)
      return `Shrunk by u = ${formatNumber(s.u, 2)}: the two crossings met on the surface and cancelled, and the loop now stays inside the ball, free to shrink to the centre. Slide on to 1.`;
    if (s.u > 0)
      return `Shrinking (u = ${formatNumber(s.u, 2)}): the loop still crosses the surface ${times(k)}, and its two crossings slide towards each other. At u = 0.5 they meet and cancel.`;
    return 'The 720° turn is a loop (q is back at +1) that crosses the surface twice. Two crossings can cancel: drag “Shrink the loop” or press Play, and watch them slide together.';
  }
  if (sign === '−1')
    return `This loop ends at q = −1, the same rotation as +1, and crosses the surface ${times(n)}. Sliding a loop moves its crossings, but they come and go only in pairs: the count stays odd, so this loop can never shrink to the centre. Turn on to 720°.`;
  if (sign === '+1' && turned < 1e-6)
    return `No turn yet: the path is the centre point. Turn to 360° or 720° ${s.mode === 'turn' ? '(the buttons above)' : '(choose “A turn about one axis” above)'}, or press Play.`;
  if (sign === '+1')
    return `This loop ends at q = +1 and crosses the surface ${times(n)}, an even number: its crossings can cancel in pairs, so it shrinks to a point. (The shrinking is drawn for the 720° turn.)`;
  return `This path ends at a rotation other than no turn, so it is not a loop yet. Turn to 360° (q = −1) or to 720° (q = +1) to close it${s.mode === 'turn' ? '' : ' (choose “A turn about one axis” above)'}, then see whether it shrinks.`;
}

/**
 * The ball's outline as the fixed camera sees it (scene units): seen from distance d, a sphere of
 * radius R shows the circle of radius R√(1 − R²/d²) about the point R²/d towards the camera.
 */
export function silhouette(pose: OrbitPose, count: number): Vec3[] {
  const placement = placeCamera(pose);
  const { right, up } = cameraAxes(placement);
  const d = V.length(placement.position); // the ball's centre is the origin
  const towards = V.scale(placement.position, 1 / d);
  const centre = V.scale(towards, (BALL_RADIUS * BALL_RADIUS) / d);
  const rho = BALL_RADIUS * Math.sqrt(1 - (BALL_RADIUS * BALL_RADIUS) / (d * d));
  return Array.from({ length: count + 1 }, (_, i) => {
    const a = (2 * Math.PI * i) / count;
    return V.add(centre, V.add(V.scale(right, rho * Math.cos(a)), V.scale(up, rho * Math.sin(a))));
  });
}

/**
 * Small shifts across the fixed camera's line of sight (scene units): a line drawn once at each
 * reads as `width` units thick, since WebGL draws lines 1 px wide.
 */
export function lineOffsets(pose: OrbitPose, width: number): Vec3[] {
  const { right, up } = cameraAxes(placeCamera(pose));
  const h = width / 2;
  return [V.ZERO3, V.scale(right, h), V.scale(right, -h), V.scale(up, h), V.scale(up, -h)];
}
