// Numbers for readouts and typed inputs: fixed decimals, a true minus sign, no "−0", degrees in the UI.

const MINUS = '\u2212';

/** x with `digits` decimals, "−" for negatives, and never "−0.000". */
export function formatNumber(x: number, digits = 3): string {
  if (!Number.isFinite(x)) return String(x);
  const text = Math.abs(x).toFixed(digits);
  const isZero = Number(text) === 0;
  return x < 0 && !isZero ? `${MINUS}${text}` : text;
}

/** An angle given in radians, shown in degrees ("90.0°"). */
export const formatDegrees = (radians: number, digits = 1): string =>
  `${formatNumber((radians * 180) / Math.PI, digits)}°`;

/** A quaternion as the lecture writes it, scalar first: "(w, x, y, z)". */
export const formatQuat = (q: { w: number; x: number; y: number; z: number }, digits = 3): string =>
  `(${[q.w, q.x, q.y, q.z].map((c) => formatNumber(c, digits)).join(', ')})`;

/** A vector "(x, y, z)". */
export const formatVec3 = (v: { x: number; y: number; z: number }, digits = 3): string =>
  `(${[v.x, v.y, v.z].map((c) => formatNumber(c, digits)).join(', ')})`;

/** Degrees → radians (code keeps radians; the UI speaks degrees). */
export const degToRad = (degrees: number): number => (degrees * Math.PI) / 180;

/** Radians → degrees. */
export const radToDeg = (radians: number): number => (radians * 180) / Math.PI;

/** The result of reading a typed number. */
export type Parsed = { ok: true; value: number } | { ok: false; message: string };

/**
 * Reads a typed angle in degrees within [min, max]: accepts "45", " -30.5 ", "−30" (true minus),
 * "1e1"; rejects empty text, words, NaN, ±Infinity and values out of range, with a message.
 */
export function parseDegrees(text: string, min: number, max: number): Parsed {
  const cleaned = text
    .trim()
    .replace(/\u2212/g, '-')
    .replace(/°$/, '')
    .trim();
  if (cleaned === '') return { ok: false, message: 'Type a number of degrees.' };
  const value = Number(cleaned);
  if (!Number.isFinite(value))
    return { ok: false, message: `"${text.trim()}" is not a finite number.` };
  if (value < min || value > max) {
    return {
      ok: false,
      message: `Use a value from ${formatNumber(min, 0)}° to ${formatNumber(max, 0)}°.`,
    };
  }
  return { ok: true, value };
}
