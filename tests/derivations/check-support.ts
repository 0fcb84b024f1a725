// Shared by the derivation tests: compare a step's two sides, and render TeX as the page does.
import katex from 'katex';
import type { Comparison, Derivation, Inputs, Value } from '../../src/derivations/types';
import { drawInputs, seededRandom } from '../../src/derivations/random';
import { SEED } from '../support/close';

/** Random draws per derivation (the issue asks for at least 200). */
export const RUNS = 200;

/** Relative tolerance: lines expand products, so a few ulps of each term add up. */
export const TOLERANCE = 1e-9;

const flat = (v: Value): readonly number[] => (typeof v === 'number' ? [v] : v);

/** a − b wrapped into (−π, π]. */
export function wrapAngle(d: number): number {
  const r = d % (2 * Math.PI);
  return r > Math.PI ? r - 2 * Math.PI : r <= -Math.PI ? r + 2 * Math.PI : r;
}

/** True when some component is NaN. */
export const hasNaN = (v: Value): boolean => flat(v).some(Number.isNaN);

/**
 * Why the two sides differ, or null when they agree: same shape, all finite, and each component
 * within TOLERANCE · max(1, largest |component| of either side); angles compared modulo 2π.
 */
export function disagreement(lhs: Value, rhs: Value, compare: Comparison = 'value'): string | null {
  if (typeof lhs !== typeof rhs) return `one side is a number, the other a tuple`;
  const a = flat(lhs);
  const b = flat(rhs);
  if (a.length !== b.length) return `tuples of length ${a.length} and ${b.length}`;
  if (![...a, ...b].every(Number.isFinite))
    return `not finite: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`;
  const scale = Math.max(1, ...a.map(Math.abs), ...b.map(Math.abs));
  for (let i = 0; i < a.length; i++) {
    const d = compare === 'angle' ? wrapAngle(a[i]! - b[i]!) : a[i]! - b[i]!;
    if (!(Math.abs(d) <= TOLERANCE * scale))
      return `component ${i}: ${a[i]} vs ${b[i]} (difference ${d})`;
  }
  return null;
}

/** The seeded random inputs of d, the same on every run. */
export function randomInputs(d: Derivation, runs = RUNS): Inputs[] {
  const random = seededRandom(SEED);
  return Array.from({ length: runs }, () => drawInputs(d, random));
}

/** Renders TeX with the page's macros and trust (src/ui/tex.ts); throws on any error. */
export function renderTex(tex: string, displayMode = true): string {
  return katex.renderToString(tex, {
    displayMode,
    throwOnError: true,
    // As the page's wrapper, but stricter: any non-LaTeX construct other than \htmlClass fails.
    strict: (errorCode: string) => (errorCode === 'htmlExtension' ? 'ignore' : 'error'),
    macros: { '\\hl': '\\htmlClass{hl}{#1}' },
    trust: (context) => context.command === '\\htmlClass',
  });
}
