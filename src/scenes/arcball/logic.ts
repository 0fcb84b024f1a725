// The arcball scene's pure logic: one drag session driving two controllers ("follows the cursor",
// q = sqrt(−qv qu), and Shoemake's, q = qv qu⁻¹), axis constraints, keyboard steps, and the numbers
// the readouts show. No DOM, no three.js. Slides "Arcball Controller" … "Arcball Version".
//
// Each pointer move is one small drag from the previous ball point to the current one, composed onto
// the orientation so far: q_total = q_drag q_start (composeDrag). For Shoemake's controller the steps
// telescope, (q_c q_b⁻¹)(q_b q_a⁻¹) = q_c q_a⁻¹, so the path does not matter and a closed loop returns
// exactly; for the follow-the-cursor controller they do not, and a loop leaves the object turned.
import { rotateVector, toAxisAngle } from '../../math/action';
import { composeDrag, constrainToAxis, followCursorQuat, shoemakeQuat } from '../../math/arcball';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { degToRad } from '../../widgets/numbers';

/** The two controllers: "follows the cursor" (turns by θ) and Shoemake's (turns by 2θ). */
export type ControllerId = 'follow' | 'shoemake';

/** Both controllers, in the order they are shown (left to right). */
export const CONTROLLERS: readonly ControllerId[] = ['follow', 'shoemake'];

/** Which objects are shown: both side by side, or one alone. */
export type ShowMode = 'both' | ControllerId;

/** The controllers a mode shows. */
export const shownControllers = (mode: ShowMode): readonly ControllerId[] =>
  mode === 'both' ? CONTROLLERS : [mode];

/** A constraint axis: the object's own x, y or z axis, or the view axis (towards the reader). */
export type AxisKey = 'x' | 'y' | 'z' | 'view';

/** The axis keys, in the order the controls list them. */
export const AXIS_KEYS: readonly AxisKey[] = ['x', 'y', 'z', 'view'];

/** The constraint setting: none, one axis, or "nearest" (Shoemake's rule: the arc nearest the press). */
export type ConstraintSetting = 'none' | AxisKey | 'nearest';

/** The orientation of each controller's object. */
export type Orientations = Readonly<Record<ControllerId, Quat>>;

/** Where both objects start (and Reset returns): turned 30° about (1, −1, 0), so three faces show. */
export const START_ORIENTATION: Quat = Q.normalize(
  Q.quat(
    Math.cos(Math.PI / 12),
    Math.sin(Math.PI / 12) * Math.SQRT1_2,
    -Math.sin(Math.PI / 12) * Math.SQRT1_2,
    0,
  ),
);

/** Both objects at the start pose. */
export const START_ORIENTATIONS: Orientations = {
  follow: START_ORIENTATION,
  shoemake: START_ORIENTATION,
};

/** The drag quaternion of a controller for ball points u → v (θ for follow, 2θ for Shoemake). */
export function dragQuat(controller: ControllerId, u: Vec3, v: Vec3): Quat {
  return controller === 'follow' ? followCursorQuat(u, v) : shoemakeQuat(u, v);
}

/** The angle θ between two ball points, in [0, π] (atan2 form: accurate near 0 and π). */
export function ballAngle(u: Vec3, v: Vec3): number {
  return Math.atan2(V.length(V.cross(u, v)), V.dot(u, v));
}

/** A constraint axis in view coordinates: the object's body axis turned by q, or the view axis. */
export function constraintAxis(key: AxisKey, q: Quat): Vec3 {
  if (key === 'view') return V.Z_AXIS;
  const body = key === 'x' ? V.X_AXIS : key === 'y' ? V.Y_AXIS : V.Z_AXIS;
  return V.normalize(rotateVector(q, body));
}

/** Shoemake's choice: the axis whose constraint circle passes nearest the press point p (least |p·a|). */
export function nearestAxis(p: Vec3, q: Quat): AxisKey {
  let best: AxisKey = 'view';
  let bestDistance = Infinity;
  for (const key of AXIS_KEYS) {
    const d = Math.abs(V.dot(p, constraintAxis(key, q)));
    if (d < bestDistance - 1e-12) {
      best = key;
      bestDistance = d;
    }
  }
  return best;
}

/** The axis a drag is constrained to, from the setting and Shift at press time (undefined: free). */
export function chooseConstraint(
  setting: ConstraintSetting,
  shiftKey: boolean,
  p: Vec3,
  q: Quat,
): AxisKey | undefined {
  if (setting === 'nearest' || (setting === 'none' && shiftKey)) return nearestAxis(p, q);
  return setting === 'none' ? undefined : setting;
}

/** One controller's part of a drag. */
export interface ControllerDrag {
  /** The constraint axis (view coordinates, fixed for the drag), or undefined when free. */
  readonly axis: Vec3 | undefined;
  /** The orientation when the drag began. */
  readonly start: Quat;
  /** The press point on the ball (constrained if there is an axis). */
  readonly u: Vec3;
  /** The current point (constrained: followed continuously round the circle, may reach the back). */
  readonly v: Vec3;
  /** The orientation now: every step composed onto `start`. */
  readonly current: Quat;
}

/** A drag in progress: raw ball points, each controller's state, and bookkeeping for the readouts. */
export interface DragSession {
  readonly rawU: Vec3;
  readonly rawV: Vec3;
  /** The axis key of the constraint, if any. */
  readonly axisKey: AxisKey | undefined;
  readonly controllers: Readonly<Record<ControllerId, ControllerDrag>>;
  /** Length of the cursor's path on the ball so far (radians; tells a loop from a tap). */
  readonly pathLength: number;
}

/** A ball point seen through a constraint: the point itself when free. */
function constrained(p: Vec3, axis: Vec3 | undefined): Vec3 {
  return axis ? constrainToAxis(p, axis) : V.normalize(p);
}

/** Starts a drag at ball point p from the given orientations, constrained to `axisKey` if given. */
export function beginDrag(
  p: Vec3,
  orientations: Orientations,
  axisKey: AxisKey | undefined,
): DragSession {
  const raw = V.normalize(p);
  const one = (c: ControllerId): ControllerDrag => {
    const start = orientations[c];
    const axis = axisKey ? constraintAxis(axisKey, start) : undefined;
    const u = constrained(raw, axis);
    return { axis, start, u, v: u, current: start };
  };
  return {
    rawU: raw,
    rawV: raw,
    axisKey,
    controllers: { follow: one('follow'), shoemake: one('shoemake') },
    pathLength: 0,
  };
}

/**
 * Moves the drag to ball point p: each controller composes the step from its previous point to the
 * new one, q_total = q_step q_before. Under a constraint, constrainToAxis flips points on the back to
 * the front (their antipode); the drag undoes that flip when it would jump, so the point moves on
 * round the circle instead of leaping half a turn.
 */
export function moveDrag(session: DragSession, p: Vec3): DragSession {
  const raw = V.normalize(p);
  const step = (c: ControllerId): ControllerDrag => {
    const d = session.controllers[c];
    let v = constrained(raw, d.axis);
    if (d.axis && V.dot(v, d.v) < 0) v = V.scale(v, -1);
    const current = composeDrag(dragQuat(c, d.v, v), d.current);
    return { ...d, v, current };
  };
  return {
    ...session,
    rawV: raw,
    controllers: { follow: step('follow'), shoemake: step('shoemake') },
    pathLength: session.pathLength + ballAngle(session.rawV, raw),
  };
}

/** The orientations a drag has reached. */
export const sessionOrientations = (s: DragSession): Orientations => ({
  follow: s.controllers.follow.current,
  shoemake: s.controllers.shoemake.current,
});

/** Turn angle (radians, [0, 2π]) of `current` relative to `start`: the angle of current·start⁻¹. */
export function turnSince(start: Quat, current: Quat): number {
  return toAxisAngle(Q.multiply(current, Q.conjugate(start))).rotationAngle;
}

/** The live numbers of a drag, per controller: θ on the ball and the object's turn since the press. */
export interface DragReadout {
  readonly ball: Readonly<Record<ControllerId, number>>;
  readonly turn: Readonly<Record<ControllerId, number>>;
  /** Shoemake's turn ÷ the follow-the-cursor turn, when both are big enough to divide (else undefined). */
  readonly speedUp: number | undefined;
}

/** Angles below this (radians) are too small to divide one by the other. */
const RATIO_MIN = 1e-3;

/** The readout of a drag session. */
export function dragReadout(s: DragSession): DragReadout {
  const ball = (c: ControllerId) => ballAngle(s.controllers[c].u, s.controllers[c].v);
  const turn = (c: ControllerId) => turnSince(s.controllers[c].start, s.controllers[c].current);
  return readout(
    { follow: ball('follow'), shoemake: ball('shoemake') },
    { follow: turn('follow'), shoemake: turn('shoemake') },
  );
}

/** A readout from ball angles and turns; the speed-up only where both turns are big enough to divide. */
function readout(
  ball: Record<ControllerId, number>,
  turn: Record<ControllerId, number>,
): DragReadout {
  const speedUp =
    turn.follow > RATIO_MIN && turn.shoemake > RATIO_MIN ? turn.shoemake / turn.follow : undefined;
  return { ball, turn, speedUp };
}

/** The readout of a whole drag from orientations `before` to `after` by a ball angle θ (a key step). */
export function stepReadout(before: Orientations, after: Orientations, theta: number): DragReadout {
  const turn = {
    follow: turnSince(before.follow, after.follow),
    shoemake: turnSince(before.shoemake, after.shoemake),
  };
  return readout({ follow: theta, shoemake: theta }, turn);
}

/** What a finished drag was: a closed loop, a (nearly) full turn, or an ordinary drag. */
export type DragKind = 'loop' | 'full-turn' | 'drag' | 'tap';

/** End point within this of the start (radians on the ball), after a path at least LOOP_MIN_PATH long: a loop. */
export const LOOP_CLOSE = degToRad(3);
export const LOOP_MIN_PATH = degToRad(40);
/** A Shoemake turn of at least this (radians) counts as a full turn. */
export const FULL_TURN_MIN = degToRad(340);

/** Classifies a finished drag from its raw points and readout. */
export function classifyDrag(s: DragSession, r: DragReadout): DragKind {
  if (s.pathLength < 1e-9) return 'tap';
  if (s.pathLength >= LOOP_MIN_PATH && ballAngle(s.rawU, s.rawV) <= LOOP_CLOSE) return 'loop';
  if (r.turn.shoemake >= FULL_TURN_MIN) return 'full-turn';
  return 'drag';
}

/** Keyboard steps: the angle θ on the ball per arrow press (Shift: fine). Shoemake turns 2θ. */
export const KEY_BALL_STEP = degToRad(7.5);
export const FINE_BALL_STEP = degToRad(0.5);

/** The angle θ on the ball of one arrow press: KEY_BALL_STEP, or FINE_BALL_STEP with Shift. */
export const ballStep = (fine: boolean): number => (fine ? FINE_BALL_STEP : KEY_BALL_STEP);

/**
 * The ball points of one arrow-key step, θ apart: free, from the ball's centre towards the arrow
 * (right and up are +1); under a constraint axis, along its circle (right/up: positive about the axis).
 */
export function keyStepPoints(
  dx: number,
  dy: number,
  theta: number,
  axis?: Vec3,
): { u: Vec3; v: Vec3 } {
  if (!axis) {
    const len = Math.hypot(dx, dy) || 1;
    const s = Math.sin(theta) / len;
    return { u: V.Z_AXIS, v: V.vec3(dx * s, dy * s, Math.cos(theta)) };
  }
  const u = constrainToAxis(V.Z_AXIS, axis);
  const w = V.cross(axis, u);
  const sign = dx + dy >= 0 ? 1 : -1;
  const c = Math.cos(theta);
  const s = Math.sin(theta) * sign;
  return { u, v: V.vec3(u.x * c + w.x * s, u.y * c + w.y * s, u.z * c + w.z * s) };
}

/** Applies one keyboard step to every controller: a whole drag u → v, the same math as the pointer. */
export function keyStep(
  orientations: Orientations,
  dx: number,
  dy: number,
  fine: boolean,
  axisKey?: AxisKey,
): Orientations {
  const theta = ballStep(fine);
  const one = (c: ControllerId) => {
    const axis = axisKey ? constraintAxis(axisKey, orientations[c]) : undefined;
    const { u, v } = keyStepPoints(dx, dy, theta, axis);
    return composeDrag(dragQuat(c, u, v), orientations[c]);
  };
  return { follow: one('follow'), shoemake: one('shoemake') };
}
