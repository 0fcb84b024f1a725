// The conventions scene's numbers: one rotation written as each tool writes it, the three checks
// that tell conventions apart, and the rotation's Euler angles in any of the 12 sequences.
// Slides "Notation" (q = (w, x, y, z)), "Quaternion Operations" (ij = k), "Action of a Quaternion"
// (active: q p q⁻¹ moves p) and "Cardan Angles" (three turns in a stated order and frame).
import { rotateVector } from '../../math/action';
import {
  LECTURE_FRAME,
  handedness,
  productByRule,
  readQuat,
  vectorFromFrame,
  vectorToFrame,
  writeQuat,
  type QuatConvention,
} from '../../math/conventions';
import {
  isProperEuler,
  quatToSequence,
  type EulerFrame,
  type EulerSequence,
} from '../../math/euler';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { formatDegrees, formatNumber } from '../../widgets/numbers';
import { tool, type EulerConvention, type Tool, type ToolId } from './tools';

/** Degrees or radians, as a tool's Euler angles are written. */
export type AngleUnit = 'degrees' | 'radians';

/** A tool's convention, with or without its own axes (off: the numbers stay in the lecture's axes). */
export const conventionOf = (t: Tool, convertAxes: boolean): QuatConvention =>
  convertAxes ? t.quat : { ...t.quat, frame: LECTURE_FRAME };

/** The lecture's q as this tool's numbers, each named, in the tool's order: "x 0.000, …, w 0.924". */
export function toolNumbers(q: Quat, t: Tool, convertAxes: boolean, digits = 4): string {
  const n = writeQuat(q, conventionOf(t, convertAxes));
  const names = t.quat.order === 'wxyz' ? ['w', 'x', 'y', 'z'] : ['x', 'y', 'z', 'w'];
  return `(${n.map((v, i) => `${names[i]} ${formatNumber(v, digits)}`).join(', ')})`;
}

/** An angle in the unit asked for: "45.00°" or "0.7854". */
export const formatAngle = (radians: number, unit: AngleUnit): string =>
  unit === 'degrees' ? formatDegrees(radians, 2) : formatNumber(radians, 4);

/** Euler angles read off a rotation: the text, and whether the sequence is at its gimbal lock. */
export interface EulerText {
  /** "Z 30.00°, X 45.00°, Z −10.00°": each angle with the axis it turns about, in order. */
  readonly text: string;
  readonly gimbalLock: boolean;
  /** At the lock: which angles are free and which was set to 0; null otherwise. */
  readonly lockNote: string | null;
}

/** The rotation q (in some frame's numbers, w first) as Euler angles of `seq` in `frame`, in `unit`. */
export function eulerText(
  q: Quat,
  seq: EulerSequence,
  frame: EulerFrame,
  unit: AngleUnit,
): EulerText {
  const d = quatToSequence(q, seq, frame);
  const text = d.angles.map((a, i) => `${seq[i]} ${formatAngle(a, unit)}`).join(', ');
  if (!d.gimbalLock) return { text, gimbalLock: false, lockNote: null };
  const middle = isProperEuler(seq) ? '0° or 180°' : '±90°';
  return {
    text,
    gimbalLock: true,
    lockNote:
      `Gimbal lock: the middle angle is ${middle}, so the first and last turns are about one ` +
      'axis and only their sum (or difference) is fixed. ' +
      `The last angle is set to 0 and the first takes the whole turn.`,
  };
}

/** The rotation as a tool's own numbers, w first, in its axes (what its Euler formula reads). */
function inToolAxes(q: Quat, t: Tool, convertAxes: boolean): Quat {
  const c = conventionOf(t, convertAxes);
  const [w, x, y, z] = writeQuat(q, {
    order: 'wxyz',
    rule: 'hamilton',
    sense: 'active',
    frame: c.frame,
  });
  return Q.quat(w, x, y, z);
}

/**
 * A tool's Euler angles as its call takes them: named tools (three.js, Unity, Blender) take x, y, z
 * whatever the order they are applied in, so they are listed by axis, with the order said after.
 */
function toolEuler(qTool: Quat, e: EulerConvention): string {
  const turns = `${e.frame} ${e.sequence}, ${e.unit}`;
  if (e.angles === 'positional')
    return `${e.syntax}: ${eulerText(qTool, e.sequence, e.frame, e.unit).text} (${turns})`;
  const d = quatToSequence(qTool, e.sequence, e.frame);
  const byAxis = (['X', 'Y', 'Z'] as const).map((axis) => {
    const a = d.angles[e.sequence.indexOf(axis)]!;
    return `${axis.toLowerCase()} ${formatAngle(a, e.unit)}`;
  });
  return `${e.syntax}: ${byAxis.join(', ')} (applied as ${turns})`;
}

/** One column of the side-by-side comparison: how tool `id` writes and reads this rotation. */
export interface ToolColumn {
  readonly id: ToolId;
  readonly name: string;
  readonly syntax: string;
  readonly numbers: string;
  readonly order: string;
  readonly rule: string;
  readonly sense: string;
  readonly axes: string;
  readonly euler: string;
  readonly note: string;
}

/** Tool `id`'s column for rotation q (lecture convention, unit). */
export function toolColumn(q: Quat, id: ToolId, convertAxes: boolean): ToolColumn {
  const t = tool(id);
  const frame = conventionOf(t, convertAxes).frame;
  const e = t.euler;
  const euler = e ? toolEuler(inToolAxes(q, t, convertAxes), e) : 'no Euler angles';
  return {
    id,
    name: t.name,
    syntax: t.quatSyntax.replace(/\n/g, ' '),
    numbers: toolNumbers(q, t, convertAxes),
    order: t.quat.order === 'wxyz' ? 'w first: (w, x, y, z)' : 'w last: (x, y, z, w)',
    rule: t.quat.rule === 'hamilton' ? 'Hamilton: ij = k' : 'JPL: ij = −k',
    sense: t.quat.sense === 'active' ? 'active: q moves the point' : 'passive: q turns the axes',
    axes: `${t.axes}; ${handedness(frame)}-handed${convertAxes ? '' : ' (numbers kept in the lecture’s axes)'}`,
    euler,
    note: t.note,
  };
}

/** What the three convention checks answer for one tool. */
export interface CheckRow {
  readonly id: ToolId;
  readonly name: string;
  /** "ij = k" or "ij = −k", from the tool's product rule. */
  readonly ij: string;
  /** What its formula makes of x̂ from its numbers for "90° about z", in its own coordinates. */
  readonly xAfter: string;
  /** Seen from the tip of the tool's own z axis, x̂ → xAfter is counter-clockwise or clockwise. */
  readonly turn: 'counter-clockwise' | 'clockwise';
  readonly sense: 'active' | 'passive';
}

const AXIS_TEXT: readonly [Vec3, string][] = [
  [V.X_AXIS, 'x̂'],
  [V.Y_AXIS, 'ŷ'],
  [V.Z_AXIS, 'ẑ'],
];

/** A unit coordinate vector by name ("ŷ", "−ŷ"); others as numbers. */
function nameVector(v: Vec3): string {
  for (const [axis, name] of AXIS_TEXT) {
    if (V.length(V.subtract(v, axis)) < 1e-9) return name;
    if (V.length(V.add(v, axis)) < 1e-9) return `−${name}`;
  }
  return `(${[v.x, v.y, v.z].map((c) => formatNumber(c, 3)).join(', ')})`;
}

/**
 * The three checks for tool `id`, each computed through its convention: the product i·j by its
 * rule; its own numbers for a 90° turn about its z, (cos 45°, 0, 0, sin 45°) written in its order,
 * read in its full convention and applied to its x axis; and its sense.
 */
export function checkRow(id: ToolId): CheckRow {
  const t = tool(id);
  const ij = productByRule(Q.I, Q.J, t.quat.rule);
  const c = Math.SQRT1_2;
  const numbers = t.quat.order === 'wxyz' ? ([c, 0, 0, c] as const) : ([0, 0, c, c] as const);
  const q = Q.normalize(readQuat(numbers, t.quat));
  const xTool = vectorFromFrame(V.X_AXIS, t.quat.frame);
  // Its own formula M applied to x̂: active, M turns the point (M = R); passive, M re-expresses it
  // in the turned axes (M = Rᵀ, the opposite turn).
  const moved = rotateVector(t.quat.sense === 'active' ? q : Q.conjugate(q), xTool);
  const zTool = vectorFromFrame(V.Z_AXIS, t.quat.frame);
  const ccw = V.dot(V.cross(xTool, moved), zTool) > 0;
  return {
    id,
    name: t.name,
    ij: ij.w === 0 && ij.z > 0 ? 'ij = k' : 'ij = −k',
    xAfter: `x̂ → ${nameVector(vectorToFrame(moved, t.quat.frame))}`,
    turn: ccw ? 'counter-clockwise' : 'clockwise',
    sense: t.quat.sense,
  };
}

/** How a tool's numbers become the lecture's: for a position, and for a quaternion (in the tool's order). */
export interface FrameFormulas {
  /** "(x, y, z) → (x, y, −z)": the tool's coordinates, then the same point in the lecture's. */
  readonly position: string;
  /** "(x, y, z, w) → (−x, −y, z, w)": the vector part moves as a pseudovector, det P · Pᵀ v. */
  readonly quaternion: string;
}

/** The formulas that carry tool `id`'s numbers into the lecture's axes ("Notation", with axes). */
export function frameFormulas(id: ToolId): FrameFormulas {
  const t = tool(id);
  const names = ['x', 'y', 'z'] as const;
  // Lecture component j is (the sign of) the tool component i whose axis lies along lecture axis j.
  const lectureFrom = (flip: number): string[] =>
    names.map((_, j) => {
      const i = t.quat.frame.findIndex((a) => a[1] === names[j]);
      const sign = (t.quat.frame[i]![0] === '-' ? -1 : 1) * flip;
      return `${sign < 0 ? '−' : ''}${names[i]!}`;
    });
  const det = handedness(t.quat.frame) === 'left' ? -1 : 1;
  const v = lectureFrom(det);
  const wFirst = t.quat.order === 'wxyz';
  const tuple = (xs: readonly string[]) => `(${(wFirst ? ['w', ...xs] : [...xs, 'w']).join(', ')})`;
  return {
    position: `(x, y, z) → (${lectureFrom(1).join(', ')})`,
    quaternion: `${tuple(names)} → ${tuple(v)}`,
  };
}
