// Drawing an exercise's numbers from a seeded random sequence (src/derivations/random.ts), and
// writing them as the page shows them.
import { formatShort } from '../widgets/numbers';
import { slipsAreDistinct } from './grade';
import type { ExerciseInstance } from './types';

/** A whole number from lo to hi, both included. */
export const integer = (random: () => number, lo: number, hi: number): number =>
  lo + Math.floor(random() * (hi - lo + 1));

/** One of `options`, each as likely. */
export const pick = <T>(random: () => number, options: readonly T[]): T =>
  options[Math.floor(random() * options.length)]!;

/** x rounded to `digits` decimals, as the page shows it (so the answer is computed from what is shown). */
export function rounded(x: number, digits = 3): number {
  const r = Number(x.toFixed(digits));
  return r === 0 ? 0 : r;
}

/** A number as an exercise shows it: at most 3 decimals, a true minus sign. */
export const shown = (x: number): string => formatShort(x, 3);

/** A quaternion's components as the lecture writes them, scalar first: [w, x, y, z]. */
export const wxyz = (q: { w: number; x: number; y: number; z: number }): number[] => [
  q.w,
  q.x,
  q.y,
  q.z,
];

/** A factor in a product, bracketed when negative: "3", "(−2)". */
export const factor = (x: number): string => (x < 0 ? `(${shown(x)})` : shown(x));

/** a + b·unit as people write it: "1 − 4i", "−2 + i", "3", "−j" (no "+ −", no "1i"). */
export function shownSum(a: number, b: number, unit: string): string {
  const term = (x: number) => `${Math.abs(x) === 1 ? '' : shown(Math.abs(x))}${unit}`;
  if (b === 0) return shown(a);
  if (a === 0) return `${b < 0 ? '−' : ''}${term(b)}`;
  return `${shown(a)} ${b < 0 ? '−' : '+'} ${term(b)}`;
}

/** Numbers in parentheses, as an exercise shows them: "(1, −0.5, 0, 2)". */
export const shownTuple = (xs: readonly number[]): string => `(${xs.map(shown).join(', ')})`;

/**
 * Draws until the exercise's predicted slips are all really wrong and tell themselves apart (a
 * product of parallel vectors commutes, say): a reader who makes the slip is always told which.
 */
export function drawDistinct(
  random: () => number,
  draw: (random: () => number) => ExerciseInstance,
): ExerciseInstance {
  for (let attempt = 0; attempt < 100; attempt++) {
    const e = draw(random);
    if (slipsAreDistinct(e)) return e;
  }
  throw new Error('drawDistinct: no exercise with distinct slips in 100 draws');
}
