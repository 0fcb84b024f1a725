// The quaternion calculator's pure part: reading typed fields, building q1 and q2 (numbers, axis +
// angle, presets), and every result the scene shows ("Quaternion Operations" to "Norm & Inverse").
// All arithmetic comes from src/math; this file only reads input and arranges the results.
import * as A from '../../math/action';
import { NonFiniteError, ZeroLengthError } from '../../math/errors';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import {
  INPUT_LIMIT,
  degToRad,
  formatNumber,
  orderedQuat,
  parseInput,
  quatNames,
  radToDeg,
  type Parsed,
} from '../../widgets/numbers';

/** The largest magnitude a field accepts, the derivation panels' own: products and N(q) then stay far from overflow. */
export const MAX_MAGNITUDE = INPUT_LIMIT;
/** The smallest non-zero magnitude a field accepts: N(q) and the inverse then stay exact enough. */
export const MIN_MAGNITUDE = 1e-6;

/** How a quaternion is typed: its four numbers, or an axis and a turn angle in degrees. */
export type InputMode = 'numbers' | 'axis-angle';

/** The fields of one quaternion's input, as typed. */
export const NUMBER_FIELDS = ['w', 'x', 'y', 'z'] as const;
export const AXIS_FIELDS = ['ax', 'ay', 'az', 'angle'] as const;
export type NumberField = (typeof NUMBER_FIELDS)[number];
export type AxisField = (typeof AXIS_FIELDS)[number];
export type Field = NumberField | AxisField;

/** One quaternion's input: the mode and the text of every field (both modes keep their text). */
export interface QuatInput {
  readonly mode: InputMode;
  readonly text: Readonly<Record<Field, string>>;
}

/** The presets 1, i, j, k ("The Fourth Coordinate"). */
export const PRESETS: Readonly<Record<'1' | 'i' | 'j' | 'k', Quat>> = {
  '1': Q.IDENTITY,
  i: Q.I,
  j: Q.J,
  k: Q.K,
};
export type PresetName = keyof typeof PRESETS;

/**
 * Reads one typed field ("Quaternion Operations") with the derivation panels' own parser and
 * messages (parseInput): "2", " -0.5 ", "−3", "+1", "1e-3"; no words, NaN, Infinity or
 * hexadecimal; at most MAX_MAGNITUDE (1e400 included), and at least MIN_MAGNITUDE unless 0.
 */
export const parseNumber = (text: string): Parsed => parseInput(text, MAX_MAGNITUDE, MIN_MAGNITUDE);

/** The result of reading one quaternion's input. */
export type ReadQuat =
  | { readonly ok: true; readonly q: Quat }
  | {
      readonly ok: false;
      /** Each bad field's own message. */
      readonly errors: Readonly<Partial<Record<Field, string>>>;
      /** What is wrong with the axis as a whole (all zero), said once for its three fields. */
      readonly axis?: string;
    };

/**
 * Builds the quaternion an input describes: (w, x, y, z), or the unit quaternion turning by the
 * angle (degrees) about the axis, (cos(angle/2), v̂ sin(angle/2)) ("Theorem"). Every bad field gets
 * its message; a zero axis gets one message for its three fields.
 */
export function readQuat(input: QuatInput): ReadQuat {
  const fields = input.mode === 'numbers' ? NUMBER_FIELDS : AXIS_FIELDS;
  const errors: Partial<Record<Field, string>> = {};
  const values: number[] = [];
  for (const f of fields) {
    const parsed = parseNumber(input.text[f]);
    if (parsed.ok) values.push(parsed.value);
    else errors[f] = parsed.message;
  }
  if (Object.keys(errors).length > 0) return { ok: false, errors };
  const [a = 0, b = 0, c = 0, d = 0] = values;
  if (input.mode === 'numbers') return { ok: true, q: Q.quat(a, b, c, d) };
  try {
    return { ok: true, q: A.fromAxisRotationAngle(V.vec3(a, b, c), degToRad(d)) };
  } catch (error) {
    if (!(error instanceof ZeroLengthError)) throw error;
    const axis = 'The axis (0, 0, 0) has no direction: give it a non-zero component.';
    return { ok: false, errors: {}, axis };
  }
}

/** Field texts showing q as numbers (for presets and defaults); axis fields get a neutral value. */
export function inputOf(q: Quat): QuatInput {
  const t = (x: number) => formatPlain(x);
  return {
    mode: 'numbers',
    text: { w: t(q.w), x: t(q.x), y: t(q.y), z: t(q.z), ax: '0', ay: '0', az: '1', angle: '90' },
  };
}

/** An input switched to its other mode, and what the switch did to the quaternion ('' if nothing). */
export interface ModeSwitch {
  readonly input: QuatInput;
  readonly note: string;
}

/** A number for a field: rounded to 6 decimals (what the fields accept, and enough to read). */
const fieldText = (x: number): string => formatPlain(Number(x.toFixed(6)) || 0);

/**
 * Switches an input to `mode` and writes the quaternion it holds into that mode's fields, so both
 * modes show the same q ("Theorem": q = (cos(angle/2), axis · sin(angle/2))). An axis and an angle
 * give unit quaternions only, so numbers become q/|q|, and the note says so when |q| ≠ 1. When q
 * has no vector part (q = ±|q|) any axis will do, and the typed axis stays. When the fields cannot
 * be read, or q = 0, the other mode keeps its own values, and the note says why.
 */
export function switchMode(input: QuatInput, mode: InputMode, name: string): ModeSwitch {
  if (mode === input.mode) return { input, note: '' };
  const read = readQuat(input);
  const keep = (why: string): ModeSwitch => ({
    input: { ...input, mode },
    note: `${why}, so the ${mode === 'numbers' ? 'numbers' : 'axis and angle'} keep their own values.`,
  });
  if (!read.ok)
    return keep(`The ${input.mode === 'numbers' ? 'numbers' : 'axis and angle'} could not be read`);
  const q = read.q;
  if (mode === 'numbers') {
    const text = {
      ...input.text,
      w: fieldText(q.w),
      x: fieldText(q.x),
      y: fieldText(q.y),
      z: fieldText(q.z),
    };
    return { input: { mode, text }, note: '' };
  }
  const size = Q.length(q);
  if (size === 0) return keep(`${name} = 0 has no axis and no angle`);
  const { axis, rotationAngle } = A.toAxisAngle(q);
  const noAxis = q.x === 0 && q.y === 0 && q.z === 0;
  const text = {
    ...input.text,
    ...(noAxis ? {} : { ax: fieldText(axis.x), ay: fieldText(axis.y), az: fieldText(axis.z) }),
    angle: fieldText(radToDeg(rotationAngle)),
  };
  // Said when |q| differs from 1 at the 4 decimals shown (not for the fields' own rounding).
  const note =
    Math.abs(size - 1) >= 5e-5
      ? `An axis and an angle make unit quaternions: ${name} is now ${name}/|${name}| (|${name}| was ${formatNumber(size, 4)}).`
      : '';
  return { input: { mode, text }, note };
}

/** The inverse of one quaternion, or why there is none. */
export type InverseResult =
  | { readonly ok: true; readonly inverse: Quat; readonly check: Quat }
  | { readonly ok: false; readonly reason: string };

/** What the calculator shows for one quaternion ("Conjugation", "Norm & Inverse"). */
export interface SingleResults {
  readonly q: Quat;
  readonly conjugate: Quat;
  /** N(q) = q q* = w² + x² + y² + z², the lecture's norm (the squared length). */
  readonly norm: number;
  readonly inverse: InverseResult;
}

/** The product in the form (w1w2 − v1·v2, v1×v2 + w1v2 + w2v1), each part kept ("More Multiplication"). */
export interface ProductParts {
  readonly w1w2: number;
  readonly dot: number;
  readonly scalar: number;
  readonly cross: Vec3;
  readonly w1v2: Vec3;
  readonly w2v1: Vec3;
  readonly vector: Vec3;
}

/** Everything the calculator shows for q1 and q2. */
export interface Results {
  readonly sum: Quat;
  readonly q1q2: Quat;
  readonly q2q1: Quat;
  /** Which components (w, x, y, z) of q1q2 and q2q1 differ. */
  readonly differs: readonly [boolean, boolean, boolean, boolean];
  /** q1q2 − q2q1 = (0, 2 v1×v2): the only part that cares about order. */
  readonly commutator: Quat;
  readonly parts: ProductParts;
  readonly single: readonly [SingleResults, SingleResults];
  /** The vector parts multiplied as pure quaternions: (−v1·v2, v1×v2) ("Vector Multiplication"). */
  readonly vectors: {
    readonly v1: Vec3;
    readonly v2: Vec3;
    readonly product: Quat;
    readonly bothPure: boolean;
  };
  /** Values this small are rounding noise of the double arithmetic (shown as 0): 1e-14 × the inputs' scale. */
  readonly noise: number;
}

/** Tolerance for "the same number" when comparing q1q2 with q2q1 (relative to their size). */
const sameNumber = (a: number, b: number): boolean =>
  Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(a), Math.abs(b));

/** The inverse q⁻¹ = q* / N(q) and the check q q⁻¹, or the reason there is none (q = 0, or q⁻¹ beyond the double range). */
export function inverseOf(q: Quat): InverseResult {
  try {
    const inverse = Q.inverse(q);
    return { ok: true, inverse, check: Q.multiply(q, inverse) };
  } catch (error) {
    if (error instanceof NonFiniteError)
      return {
        ok: false,
        reason: `q is so small that q⁻¹ is beyond the largest double (about 1.8e308): ${error.message}.`,
      };
    if (!(error instanceof ZeroLengthError)) throw error;
    return {
      ok: false,
      reason:
        'q = 0 has no inverse: N(0) = 0, and q⁻¹ = q*/N(q) would divide by zero. No quaternion times 0 gives 1.',
    };
  }
}

/** The results for one quaternion: conjugate, N(q), inverse and q q⁻¹. */
export const singleResults = (q: Quat): SingleResults => ({
  q,
  conjugate: Q.conjugate(q),
  norm: Q.squaredNorm(q),
  inverse: inverseOf(q),
});

/** Every result for q1 and q2, all from src/math. */
export function computeResults(q1: Quat, q2: Quat): Results {
  const q1q2 = Q.multiply(q1, q2);
  const q2q1 = Q.multiply(q2, q1);
  const v1 = Q.vectorPart(q1);
  const v2 = Q.vectorPart(q2);
  const w1w2 = q1.w * q2.w;
  const dot = V.dot(v1, v2);
  const cross = V.cross(v1, v2);
  const w1v2 = V.scale(v2, q1.w);
  const w2v1 = V.scale(v1, q2.w);
  const c = (k: keyof Quat) => !sameNumber(q1q2[k], q2q1[k]);
  return {
    sum: Q.add(q1, q2),
    q1q2,
    q2q1,
    differs: [c('w'), c('x'), c('y'), c('z')],
    commutator: Q.subtract(q1q2, q2q1),
    parts: {
      w1w2,
      dot,
      scalar: w1w2 - dot,
      cross,
      w1v2,
      w2v1,
      vector: V.add(V.add(cross, w1v2), w2v1),
    },
    single: [singleResults(q1), singleResults(q2)],
    vectors: {
      v1,
      v2,
      product: Q.multiply(Q.fromVector(v1), Q.fromVector(v2)),
      bothPure: q1.w === 0 && q2.w === 0,
    },
    noise: 1e-14 * Math.max(1, Q.length(q1), Q.length(q2), Q.length(q1) * Q.length(q2)),
  };
}

const MINUS = '\u2212';

/**
 * A number for the results: up to 4 decimals with trailing zeros dropped, a true minus, never "−0";
 * very large or very small values in e-notation with 6 significant digits ("1.23457e−7", so that
 * 999999² and 10¹² read apart); |x| ≤ `noise` (rounding noise) is 0.
 */
export function formatValue(x: number, noise = 0): string {
  if (!Number.isFinite(x)) return '—'; // never reached with checked input; never prints NaN
  const size = Math.abs(x);
  if (size <= noise) return '0';
  if (size !== 0 && (size >= 1e7 || size < 5e-5)) {
    const [mantissa = '0', exponent = '0'] = x.toExponential(5).split('e');
    const m = mantissa.replace(/\.?0+$/, '').replace('-', MINUS);
    return `${m}e${exponent.replace('+', '').replace('-', MINUS)}`;
  }
  const fixed = formatNumber(x, 4);
  return fixed.includes('.') ? fixed.replace(/\.?0+$/, '') : fixed;
}

/** Components below 1e-13 × the largest one are rounding noise (e.g. q q⁻¹ = (1, 0, 0, −2.8e−17)). */
export const relativeNoise = (...components: number[]): number =>
  1e-13 * Math.max(...components.map(Math.abs));

/** A quaternion for the results, named and in the page's order ("(w 1, x 0.5, …)"); rounding noise shows as 0. */
export const formatQuatValue = (q: Quat, noise = relativeNoise(q.w, q.x, q.y, q.z)): string =>
  orderedQuat({
    w: formatValue(q.w, noise),
    x: formatValue(q.x, noise),
    y: formatValue(q.y, noise),
    z: formatValue(q.z, noise),
  });

/** A vector for the results: "(x, y, z)". */
export const formatVecValue = (v: Vec3, noise = relativeNoise(v.x, v.y, v.z)): string =>
  `(${[v.x, v.y, v.z].map((c) => formatValue(c, noise)).join(', ')})`;

/** A number as plain, full-precision ASCII text that the fields read back exactly (for copying and URLs). */
export function formatPlain(x: number): string {
  return Object.is(x, -0) ? '0' : String(x);
}

/** A quaternion as plain text for the clipboard, at full precision in the page's order: "(w, x, y, z)" or "(x, y, z, w)". */
export const copyText = (q: Quat): string =>
  `(${quatNames()
    .map((n) => formatPlain(q[n]))
    .join(', ')})`;
