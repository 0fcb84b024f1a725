// The one home of numbers on screen: formatting for readouts (fixed decimals, a true minus sign,
// no "−0", "∞" and never "Infinity" or "NaN") and parsing of what the reader types (decimal only).
// Angles are radians in code and degrees here, in the UI; the conversion itself lives in src/math.
import { radToDeg } from '../math/angles';
import { quatOrder, type QuatOrder } from '../state/quaternion-order';

/** Degrees ⇄ radians for the scenes' sliders and fields (the one conversion, src/math/angles.ts). */
export { degToRad, radToDeg } from '../math/angles';

const MINUS = '\u2212';

/** Shown for NaN (0/0 and its kind have no value): a dash, never "NaN" or "undefined" on screen. */
const NOT_A_NUMBER = '—';

/** x with `digits` decimals, "−" for negatives, never "−0.000"; ±Infinity as "∞", "−∞". */
export function formatNumber(x: number, digits = 3): string {
  if (Number.isNaN(x)) return NOT_A_NUMBER;
  if (!Number.isFinite(x)) return x > 0 ? '∞' : `${MINUS}∞`;
  const text = Math.abs(x).toFixed(digits);
  const isZero = Number(text) === 0;
  return x < 0 && !isZero ? `${MINUS}${text}` : text;
}

/** x with at most `digits` decimals, trailing zeros dropped ("0.5", "−2", "0"), for messages. */
export function formatShort(x: number, digits = 4): string {
  const text = formatNumber(x, digits);
  return text.includes('.') ? text.replace(/\.?0+$/, '') : text;
}

/** A number as people write it, for messages: "1,000,000", "−0.5" (digit groups, no exponent). */
export function readableNumber(x: number): string {
  const text = Math.abs(x).toLocaleString('en-US', { maximumFractionDigits: 6 });
  return x < 0 ? `${MINUS}${text}` : text;
}

/** An angle given in radians, shown in degrees ("90.0°"). */
export const formatDegrees = (radians: number, digits = 1): string =>
  `${formatNumber(radToDeg(radians), digits)}°`;

/**
 * A quaternion's four shown components, each tagged with its name, in the page's order
 * (src/state/quaternion-order.ts): "(w 0.949, x 0.200, y 0.231, z 0.080)" as the lecture writes it
 * ("Notation"), or "(x 0.200, y 0.231, z 0.080, w 0.949)" as three.js, Unity and ROS store it.
 * The tags keep the order readable in a screenshot or a copied line, away from the switch.
 */
export function orderedQuat(
  shown: { w: string; x: string; y: string; z: string },
  order: QuatOrder = quatOrder.get().order,
): string {
  return `(${quatNames(order)
    .map((n) => `${n} ${shown[n]}`)
    .join(', ')})`;
}

/** A quaternion's component names in the page's order ("Notation"): w, x, y, z, or x, y, z, w. */
export const quatNames = (
  order: QuatOrder = quatOrder.get().order,
): readonly ('w' | 'x' | 'y' | 'z')[] =>
  order === 'wxyz' ? (['w', 'x', 'y', 'z'] as const) : (['x', 'y', 'z', 'w'] as const);

/** A quaternion written as (scalar, vector) in symbols, in the page's order: "(cos θ, v sin θ)" or "(v sin θ, cos θ)". */
export const orderedParts = (
  scalar: string,
  vector: string,
  order: QuatOrder = quatOrder.get().order,
): string => (order === 'wxyz' ? `(${scalar}, ${vector})` : `(${vector}, ${scalar})`);

/** A quaternion readout in the page's order, each component named: "(w 0.949, x 0.200, …)". */
export const formatQuat = (q: { w: number; x: number; y: number; z: number }, digits = 3): string =>
  orderedQuat({
    w: formatNumber(q.w, digits),
    x: formatNumber(q.x, digits),
    y: formatNumber(q.y, digits),
    z: formatNumber(q.z, digits),
  });

/** A vector "(x, y, z)". */
export const formatVec3 = (v: { x: number; y: number; z: number }, digits = 3): string =>
  formatTuple([v.x, v.y, v.z], digits);

/** Numbers in parentheses, "(1.000, −0.500)", each as formatNumber shows it. */
export const formatTuple = (xs: readonly number[], digits = 3): string =>
  `(${xs.map((x) => formatNumber(x, digits)).join(', ')})`;

/** The result of reading a typed number: the value, or why not in plain words. */
export type Parsed =
  | { readonly ok: true; readonly value: number }
  | {
      readonly ok: false;
      readonly message: string;
      /** A well-formed number beyond the double range (1e400): bounded readers name their range. */
      readonly tooLarge?: true;
    };

/** Non-decimal forms that Number() would read ("0x10" as 16): named, then refused. */
const NON_DECIMAL: readonly (readonly [RegExp, string])[] = [
  [/^[+-]?0x[\da-f]+$/i, 'hexadecimal'],
  [/^[+-]?0b[01]+$/i, 'binary'],
  [/^[+-]?0o[0-7]+$/i, 'octal'],
];

/** A decimal number: "1.5", "+3", ".25", "7.", "1e-3" (the only syntax any input accepts). */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/**
 * Reads a typed decimal number, the one grammar of every input: "1.5", "−2" with a true minus,
 * "+3", ".25", "1e-3"; "-0" reads as 0. Empty text, words, NaN, Infinity, a decimal comma,
 * hexadecimal, binary and octal ("0x10", which Number() would read as 16) and values that overflow
 * to Infinity (1e400) fail, each with a message that names what was typed.
 */
export function parseDecimal(text: string): Parsed {
  const shown = text.trim();
  const t = shown.replace(/\u2212/g, '-');
  if (t === '') return { ok: false, message: 'Type a number' };
  const base = NON_DECIMAL.find(([pattern]) => pattern.test(t));
  if (base)
    return { ok: false, message: `Type a decimal number (“${shown}” is written in ${base[1]})` };
  if (/^[+-]?\d*,\d+$/.test(t))
    return { ok: false, message: `Type a number with a decimal point (“${shown}” has a comma)` };
  if (/^[+-]?nan$/i.test(t))
    return { ok: false, message: `Type a number (“${shown}” is NaN, “not a number”)` };
  if (/^[+-]?(inf|infinity|∞)$/i.test(t))
    return { ok: false, message: `Type a number (“${shown}” is Infinity, not a finite number)` };
  if (!DECIMAL.test(t)) return { ok: false, message: `Type a number (“${shown}” is not a number)` };
  const x = Number(t);
  if (!Number.isFinite(x))
    return {
      ok: false,
      message: `${shown} is too large: beyond ±1.8 × 10³⁰⁸, no number can be stored`,
      tooLarge: true,
    };
  return { ok: true, value: x === 0 ? 0 : x };
}

/** Largest magnitude a derivation panel accepts: beyond it the checks overflow or lose all digits. */
export const INPUT_LIMIT = 1e6;

/**
 * Reads a bounded input box (a derivation panel's, the calculator's): parseDecimal, and a magnitude
 * of at most `limit` ("2e6 is too large: keep it between −1,000,000 and 1,000,000"; 1e400 too) and,
 * unless 0, at least `smallest` ("1e-7 is too small: use 0 or a size of at least 0.000001").
 */
export function parseInput(text: string, limit = INPUT_LIMIT, smallest = 0): Parsed {
  const parsed = parseDecimal(text);
  if (parsed.ok ? Math.abs(parsed.value) > limit : parsed.tooLarge) {
    return {
      ok: false,
      message: `${text.trim()} is too large: keep it between ${readableNumber(-limit)} and ${readableNumber(limit)}`,
    };
  }
  if (parsed.ok && parsed.value !== 0 && Math.abs(parsed.value) < smallest) {
    return {
      ok: false,
      message: `${text.trim()} is too small: use 0 or a size of at least ${readableNumber(smallest)}`,
    };
  }
  return parsed;
}

/**
 * Reads a typed angle in degrees within [min, max]: parseDecimal, with a "°" after the number
 * allowed ("12°"); a value out of range fails with the range in its message.
 */
export function parseDegrees(text: string, min: number, max: number): Parsed {
  const number = text.trim().replace(/°$/, '');
  if (number.trim() === '') return { ok: false, message: 'Type a number of degrees' };
  const parsed = parseDecimal(number);
  if (!parsed.ok && !parsed.tooLarge) return parsed;
  if (!parsed.ok || parsed.value < min || parsed.value > max) {
    return {
      ok: false,
      message: `Use a value from ${formatNumber(min, 0)}° to ${formatNumber(max, 0)}°`,
    };
  }
  return parsed;
}

/** The result of reading several typed numbers: the values, or why not in plain words. */
export type ParsedList =
  | { readonly ok: true; readonly values: readonly number[] }
  | { readonly ok: false; readonly message: string };

/**
 * Reads `size` typed numbers (an exercise's answer): "1, −2, 0.5, 3", with or without parentheses
 * or brackets, separated by commas, semicolons or spaces; each through parseDecimal, and a "°"
 * after a number allowed. One number is read whole, so "0,5" gets parseDecimal's comma message.
 */
export function parseNumbers(text: string, size: number): ParsedList {
  const inner = text
    .trim()
    .replace(/^[([]\s*/, '')
    .replace(/\s*[)\]]$/, '');
  // With commas (or semicolons) they alone separate, so "cos 45, 0" is two pieces, the first not a number.
  const separator = /[,;]/.test(inner) ? /\s*[,;]\s*/ : /\s+/;
  const pieces = size === 1 ? [inner] : inner.split(separator).filter((p) => p !== '');
  if (inner === '')
    return { ok: false, message: size === 1 ? 'Type a number' : `Type ${size} numbers` };
  if (pieces.length !== size) {
    // "0,5, 1,5": decimal commas read as separators.
    const commas = /\d,\d/.test(inner) ? '; write decimals with a point, as in 0.5' : '';
    return {
      ok: false,
      message: `Type ${size} numbers separated by commas (this has ${pieces.length}${commas})`,
    };
  }
  const values: number[] = [];
  for (const [i, piece] of pieces.entries()) {
    const parsed = parseDecimal(piece.replace(/°$/, ''));
    if (!parsed.ok)
      return {
        ok: false,
        message: size === 1 ? parsed.message : `Number ${i + 1}: ${parsed.message}`,
      };
    values.push(parsed.value);
  }
  return { ok: true, values };
}
