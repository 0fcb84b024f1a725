// The paste parser: a rotation copied from another tool, recognised by its syntax and read in that
// tool's conventions, or four bare numbers read both ways. Never throws; never returns NaN.
import { NonFiniteError, NotARotationError, ZeroLengthError } from '../../math/errors';
import { AXIS_ANGLE_SYNTAX } from './paste-axis-angle';
import { parseBare } from './paste-bare';
import { EULER_SYNTAX } from './paste-euler';
import { MATRIX_SYNTAX } from './paste-matrix';
import { QUATERNION_SYNTAX } from './paste-quaternion';
import type { PasteFailure, PasteResult, Recognised } from './paste-result';
import { PasteError, type Recogniser } from './paste-scan';

export type * from './paste-result';

/** Every syntax with a head that names it, in the order they are tried (most specific first). */
const SYNTAX: readonly Recogniser<Recognised>[] = [
  ...AXIS_ANGLE_SYNTAX.slice(0, -1),
  ...EULER_SYNTAX,
  ...MATRIX_SYNTAX,
  ...QUATERNION_SYNTAX,
  AXIS_ANGLE_SYNTAX[AXIS_ANGLE_SYNTAX.length - 1]!, // "axis … angle …" in words, last
];

/** The longest paste read: far more than any rotation's text, so a stray paste stays fast. */
export const MAX_PASTE = 20000;

const failure = (message: string, at: number, expected: string): PasteFailure => ({
  ok: false,
  message,
  at,
  expected,
});

/**
 * Reads a pasted rotation: the first syntax whose head matches reads it (its errors say where it
 * stopped); with none, bare numbers (4 ambiguous, 9 or 16 a matrix). Every failure names what was
 * expected and the character where reading stopped.
 */
export function parsePaste(text: string): PasteResult {
  if (text.trim() === '')
    return failure(
      "Expected a rotation: paste a quaternion, Euler angles, an axis and angle or a matrix, in any tool's syntax",
      0,
      'a rotation',
    );
  if (text.length > MAX_PASTE)
    return failure(
      `Expected at most ${MAX_PASTE} characters; this paste has ${text.length}`,
      MAX_PASTE,
      'a shorter paste',
    );
  try {
    for (const s of SYNTAX) {
      const m = s.head.exec(text);
      if (m) return s.read(text, m);
    }
    return parseBare(text);
  } catch (error) {
    if (error instanceof PasteError) return failure(error.message, error.at, error.expected);
    // src/math's named errors, should a reader let one through: said, not thrown.
    if (
      error instanceof ZeroLengthError ||
      error instanceof NonFiniteError ||
      error instanceof NotARotationError
    )
      return failure(`Expected a rotation: ${error.message}`, 0, 'a rotation');
    throw error;
  }
}
