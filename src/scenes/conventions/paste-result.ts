// What parsePaste answers, and the builders every reader shares: numbers in a tool's order and axes
// become a unit quaternion in the lecture's convention and axes, with its axis and angle.
import * as A from '../../math/action';
import { LECTURE_CONVENTION, LECTURE_FRAME, handedness, readQuat } from '../../math/conventions';
import type { ComponentOrder, QuatConvention } from '../../math/conventions';
import type { EulerFrame, EulerSequence, EulerTriple } from '../../math/euler';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import { binaryExponent, ldexp } from '../../math/scaling';
import type { Vec3 } from '../../math/vec3';
import { formatShort, radToDeg } from '../../widgets/numbers';
import { fail } from './paste-scan';
import { tool, type ToolId } from './tools';

/** Beyond this distance of |q| from 1 a pasted quaternion is flagged, not silently normalised. */
export const UNIT_TOLERANCE = 1e-3;

/** What the paste wrote: a quaternion's numbers, Euler angles, an axis and angle, or a matrix. */
export type Form = 'quaternion' | 'euler' | 'axis-angle' | 'matrix';

/** The syntax recognised: whose it is (null for a generic form such as a bare matrix) and its name. */
export interface Format {
  readonly toolId: ToolId | null;
  /** E.g. "three.js Quaternion (x, y, z, w)". */
  readonly label: string;
  readonly form: Form;
}

/** A rotation as the scene shows it: unit q in the lecture's convention and axes, w ≥ 0 not promised. */
export interface Rotation {
  readonly q: Quat;
  /** The unit axis (the x-axis for the identity) and the turn about it, in degrees, in [0, 360]. */
  readonly axis: Vec3;
  readonly angleDegrees: number;
  /** "90° about y", "the identity (no turn)", "120° about (0.577, 0.577, 0.577)". */
  readonly description: string;
}

/** The Euler angles a paste gave, as written: positional (angles[i] about sequence[i]), in `unit`. */
export interface EulerRead {
  readonly sequence: EulerSequence;
  readonly frame: EulerFrame;
  readonly unit: 'degrees' | 'radians';
  readonly angles: EulerTriple;
}

/** The numbers' own size: |q| of what was written, and whether it is off unit by > UNIT_TOLERANCE. */
export interface Size {
  readonly length: number;
  /** |q| as the scene writes it (formatMagnitude): "1.5", "1.00e−200", never "0" for a non-zero one. */
  readonly lengthText: string;
  readonly notUnit: boolean;
}

/** A recognised paste: one reading, its format, and notes (axes converted, text ignored, …). */
export interface Recognised extends Rotation, Size {
  readonly ok: true;
  readonly kind: 'recognised';
  readonly format: Format;
  /** The rotation with the tool's numbers kept in the tool's own axes (only order and rule changed). */
  readonly asWritten: Quat;
  readonly notes: readonly string[];
  /** Other tools that write exactly this syntax ("new Quaternion(x, y, z, w)": three.js and Unity). */
  readonly alsoFrom: readonly ToolId[];
  readonly euler?: EulerRead;
}

/** One reading of four bare numbers, in the lecture's axes (or, as a toolReading, in a tool's). */
export interface Reading extends Rotation, Size {
  readonly order: ComponentOrder;
  /** "(w, x, y, z)" or "(x, y, z, w)". */
  readonly label: string;
  /** 'identity', 'single-axis' (a turn about x, y or z), or null for any other rotation. */
  readonly shape: 'identity' | 'single-axis' | null;
}

/** What the UI can show the reader to decide between the two readings. */
export interface Fingerprint {
  /** "Print your tool's identity: (1, 0, 0, 0) means w first, (0, 0, 0, 1) means w last." */
  readonly identity: string;
  /** Which number is cos(θ/2) in each reading that is a single-axis turn. */
  readonly cosine: string;
  /** When one reading is the identity or a single-axis turn and the other is not, which and why. */
  readonly verdict: string | null;
}

/** Four bare numbers: both orders read, the likely source named, and how to tell them apart. */
export interface Ambiguous {
  readonly ok: true;
  readonly kind: 'ambiguous';
  /** [w first (w, x, y, z), w last (x, y, z, w)]. */
  readonly readings: readonly [Reading, Reading];
  /**
   * The likelier reading: the one the text's shape suggests, or the simpler one (the identity, a
   * turn about one axis) when the shape says nothing; null when neither says, or when they disagree
   * (the verdict then says both).
   */
  readonly likely: 0 | 1 | null;
  /**
   * The shape's likely source, e.g. "Unity's Debug.Log prints (x, y, z, w) with 5 decimals"; for a
   * source whose axes are not the lecture's, also what the numbers are in its axes (toolReading).
   */
  readonly hint: string;
  readonly sources: readonly ToolId[];
  readonly fingerprint: Fingerprint;
  /**
   * When the likely source is a tool whose axes are not the lecture's (Unity): its own reading of
   * the numbers (its order, in its axes), `reading` shown in the lecture's axes as the same numbers
   * pasted as that tool's code would be, and `asWritten` kept in the tool's own axes.
   */
  readonly toolReading?: ToolReading;
}

/** Four bare numbers read as one tool reads them, in its order and its axes. */
export interface ToolReading {
  readonly toolId: ToolId;
  /** In the lecture's axes, as Recognised.q would be for the same numbers in the tool's code. */
  readonly reading: Reading;
  /** The same rotation in the tool's own axes (only order and rule changed), as Recognised.asWritten. */
  readonly asWritten: Quat;
}

/** A paste that could not be read: what was expected, and where reading stopped. */
export interface PasteFailure {
  readonly ok: false;
  /** E.g. "Expected a number after “_y:” at character 23; found “abc”". */
  readonly message: string;
  /** Offset in the text where parsing stopped. */
  readonly at: number;
  readonly expected: string;
}

/** The result of parsePaste. */
export type PasteResult = Recognised | Ambiguous | PasteFailure;

/** |q| without overflow or underflow (the components scaled by a power of two first). */
function robustLength(q: Quat): number {
  const k = binaryExponent(q.w, q.x, q.y, q.z);
  return ldexp(Q.length(Q.scaledBy(q, -k)), k);
}

const MINUS = '\u2212';

/**
 * A size for messages that is never shown as 0 unless it is 0: formatShort (6 decimals) between
 * 1e-4 and 1e6, else 3 significant digits in e-notation with a true minus ("1.00e−200", "2.50e12").
 */
export function formatMagnitude(x: number): string {
  const size = Math.abs(x);
  if (size === 0 || !Number.isFinite(x) || (size >= 1e-4 && size < 1e6)) return formatShort(x, 6);
  const [mantissa = '0', exponent = '0'] = x.toExponential(2).split('e');
  return `${mantissa.replace('-', MINUS)}e${exponent.replace('+', '').replace('-', MINUS)}`;
}

const AXIS_NAMES = ['x', 'y', 'z'] as const;

/** The axis, angle and a description of a unit q (the sign with w ≥ 0 names it, angle ≤ 180°). */
export function describeRotation(q: Quat): Rotation {
  const p = q.w < 0 ? Q.scale(q, -1) : q;
  const { axis, rotationAngle } = A.toAxisAngle(p);
  const angleDegrees = radToDeg(rotationAngle);
  const single = AXIS_NAMES.find((_, i) =>
    [axis.x, axis.y, axis.z].every((c, j) => j === i || Math.abs(c) < 1e-9),
  );
  const direction =
    single === undefined
      ? `(${formatShort(axis.x, 3)}, ${formatShort(axis.y, 3)}, ${formatShort(axis.z, 3)})`
      : `${axis[single] < 0 ? '−' : ''}${single}`;
  const description =
    angleDegrees < 1e-9
      ? 'the identity (no turn)'
      : `${formatShort(angleDegrees, 3)}° about ${direction}`;
  return { q, axis, angleDegrees, description };
}

/** 'identity', 'single-axis' or null for a unit q (components below 1e-9 count as zero). */
export function shapeOf(q: Quat): Reading['shape'] {
  const zeros = [q.x, q.y, q.z].filter((c) => Math.abs(c) < 1e-9).length;
  return zeros === 3 ? 'identity' : zeros === 2 ? 'single-axis' : null;
}

/**
 * Four numbers in `c`'s order, rule, sense and axes, as a unit q in the lecture's, with their size;
 * fails (at `at`) for zero, or a length beyond the double range.
 */
export function readNumbers(
  text: string,
  at: number,
  n: readonly [number, number, number, number],
  c: QuatConvention,
): { rotation: Rotation; asWritten: Quat; size: Size } {
  const raw = readQuat(n, c);
  const length = robustLength(raw);
  if (length === 0)
    fail(
      text,
      at,
      'a non-zero quaternion',
      '',
      'all four numbers are 0: the zero quaternion is no rotation',
    );
  if (!Number.isFinite(length))
    fail(text, at, 'a quaternion of finite length', '', 'its length is beyond ±1.8 × 10³⁰⁸');
  const asWritten = Q.normalize(readQuat(n, { ...c, frame: LECTURE_FRAME }));
  const rotation = describeRotation(Q.normalize(raw));
  const notUnit = Math.abs(length - 1) > UNIT_TOLERANCE;
  return { rotation, asWritten, size: { length, lengthText: formatMagnitude(length), notUnit } };
}

/** The note for a tool whose axes are not the lecture's, or null ("Unity's axes are left-handed…"). */
export function frameNote(id: ToolId): string | null {
  const t = tool(id);
  if (t.quat.frame.every((a, i) => a === LECTURE_FRAME[i])) return null;
  const hand = handedness(t.quat.frame) === 'left' ? 'left-handed' : 'right-handed';
  return `${t.name}'s axes are ${hand} (${t.axes}); shown here in the lecture's right-handed frame (x right, y up, z toward you).`;
}

/**
 * Four numbers pasted in tool `id`'s syntax, as a recognised result; `id` null reads them in the
 * lecture's convention and claims no tool.
 */
export function recognisedNumbers(
  text: string,
  at: number,
  n: readonly [number, number, number, number],
  id: ToolId | null,
  label: string,
  notes: readonly string[] = [],
  alsoFrom: readonly ToolId[] = [],
  convention: QuatConvention = id === null ? LECTURE_CONVENTION : tool(id).quat,
): Recognised {
  const { rotation, asWritten, size } = readNumbers(text, at, n, convention);
  const all = [id === null ? null : frameNote(id), ...notes].filter((s): s is string => s !== null);
  if (size.notUnit)
    all.push(
      `|q| = ${size.lengthText}, not 1: shown normalised (q/|q|); normalise it in your tool too.`,
    );
  return {
    ok: true,
    kind: 'recognised',
    format: { toolId: id, label, form: 'quaternion' },
    ...rotation,
    ...size,
    asWritten,
    notes: all,
    alsoFrom,
  };
}

/**
 * A rotation built in tool `id`'s own axes (from Euler angles, an axis and angle or a matrix), as a
 * recognised result in the lecture's axes; `toolId` null keeps the lecture's axes.
 */
export function recognisedRotation(
  qTool: Quat,
  id: ToolId | null,
  label: string,
  form: Form,
  notes: readonly string[] = [],
  euler?: EulerRead,
): Recognised {
  const frame = id === null ? LECTURE_FRAME : tool(id).quat.frame;
  const u = Q.normalize(qTool);
  const q = Q.normalize(readQuat([u.w, u.x, u.y, u.z], { ...LECTURE_CONVENTION, frame }));
  const all = [id === null ? null : frameNote(id), ...notes].filter((s): s is string => s !== null);
  return {
    ok: true,
    kind: 'recognised',
    format: { toolId: id, label, form },
    ...describeRotation(q),
    length: 1,
    lengthText: '1',
    notUnit: false,
    asWritten: u,
    notes: all,
    alsoFrom: [],
    ...(euler === undefined ? {} : { euler }),
  };
}
