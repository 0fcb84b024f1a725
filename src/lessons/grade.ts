// Grading a typed numeric answer against a generated exercise: right (within the stated
// tolerance), one of the known slips the exercise predicts, or simply wrong.
import type { ExerciseInstance, ExerciseMistake } from './types';

/** The verdict on one answer. */
export type Verdict =
  | { readonly kind: 'right' }
  | { readonly kind: 'mistake'; readonly mistake: ExerciseMistake }
  | { readonly kind: 'wrong' };

/** a − b for angles in degrees, folded into [−180°, 180°). */
function angleDifference(a: number, b: number): number {
  return ((((a - b + 180) % 360) + 360) % 360) - 180;
}

/** The largest difference between two answers, component by component (angles modulo 360°). */
export function answerDistance(a: readonly number[], b: readonly number[], angle = false): number {
  if (a.length !== b.length) return Infinity;
  let largest = 0;
  for (let i = 0; i < a.length; i++) {
    const d = angle ? angleDifference(a[i]!, b[i]!) : a[i]! - b[i]!;
    largest = Math.max(largest, Math.abs(d));
  }
  return largest;
}

/** True when `typed` is within the exercise's tolerance of `target`. */
export function within(e: ExerciseInstance, typed: readonly number[], target: readonly number[]) {
  return answerDistance(typed, target, e.angle) <= e.tolerance;
}

/** Grades `typed` (already read as numbers): right, a known slip, or wrong. */
export function gradeAnswer(e: ExerciseInstance, typed: readonly number[]): Verdict {
  if (e.answers.some((a) => within(e, typed, a))) return { kind: 'right' };
  const mistake = e.mistakes.find((m) => within(e, typed, m.answer));
  return mistake ? { kind: 'mistake', mistake } : { kind: 'wrong' };
}

/**
 * True when every predicted slip is really wrong and tells itself apart: each is more than twice
 * the tolerance from every accepted answer and from every other slip.
 */
export function slipsAreDistinct(e: ExerciseInstance): boolean {
  const apart = (a: readonly number[], b: readonly number[]) =>
    answerDistance(a, b, e.angle) > 2 * e.tolerance;
  return e.mistakes.every(
    (m, i) =>
      e.answers.every((a) => apart(m.answer, a)) &&
      e.mistakes.every((other, j) => j === i || apart(m.answer, other.answer)),
  );
}
