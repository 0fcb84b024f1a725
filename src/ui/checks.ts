// Live numeric checks of derivation steps: evaluate both sides at the reader's values, compare,
// and format them so that equal sides read equal at the shown precision. Pure; no DOM.
import type { Comparison, Inputs, Step, Value } from '../derivations/types';
import { formatNumber, formatTuple } from '../widgets/numbers';

/** Digits after the decimal point in the panels. */
export const SHOWN_DIGITS = 4;

/** Relative tolerance of a check: sides agree when |a − b| ≤ TOLERANCE · max(1, |a|, |b|). */
export const TOLERANCE = 1e-8;

/** The outcome of one step's check at one set of inputs. */
export type CheckResult =
  | {
      readonly status: 'equal' | 'differ';
      readonly lhs: string;
      readonly rhs: string;
      /** The order of a tuple's components, e.g. "(x, y, z, w)", or '' when not a named tuple. */
      readonly order: string;
    }
  | { readonly status: 'assumption' }
  | { readonly status: 'error'; readonly message: string };

/** The difference a − b of two angles, wrapped into (−π, π]. */
export function angleDifference(a: number, b: number): number {
  const d = (a - b) % (2 * Math.PI);
  if (d > Math.PI) return d - 2 * Math.PI;
  if (d <= -Math.PI) return d + 2 * Math.PI;
  return d;
}

function closeNumbers(a: number, b: number, compare: Comparison): boolean {
  if (!Number.isFinite(a) || !Number.isFinite(b)) return false;
  const d = compare === 'angle' ? angleDifference(a, b) : a - b;
  return Math.abs(d) <= TOLERANCE * Math.max(1, Math.abs(a), Math.abs(b));
}

/** True when both sides agree within tolerance (tuples element by element; angles modulo 2π). */
export function valuesAgree(lhs: Value, rhs: Value, compare: Comparison = 'value'): boolean {
  if (typeof lhs === 'number' || typeof rhs === 'number') {
    return typeof lhs === 'number' && typeof rhs === 'number' && closeNumbers(lhs, rhs, compare);
  }
  return lhs.length === rhs.length && lhs.every((a, i) => closeNumbers(a, rhs[i], compare));
}

/** A value at the shown precision: a number, or a tuple "(w, x, y, z)" (as formatNumber shows them). */
export function formatValue(v: Value, digits = SHOWN_DIGITS): string {
  return typeof v === 'number' ? formatNumber(v, digits) : formatTuple(v, digits);
}

/**
 * For display: when the sides agree, the right side is shown as the left one, rounded the same way,
 * so that two sides within tolerance never read differently across a rounding boundary; an angle
 * is shown as the left angle plus the wrapped difference (equal modulo 2π reads equal).
 */
function displayed(lhs: Value, rhs: Value, compare: Comparison, agree: boolean): [string, string] {
  if (agree) return [formatValue(lhs), formatValue(lhs)];
  if (compare === 'angle' && typeof lhs === 'number' && typeof rhs === 'number') {
    return [formatValue(lhs), formatValue(lhs - angleDifference(lhs, rhs))];
  }
  return [formatValue(lhs), formatValue(rhs)];
}

/** "(x, y, z, w)" when `names` names every component of the tuple `v`, else ''. */
export function tupleOrder(v: Value, names: readonly string[] | undefined): string {
  return typeof v !== 'number' && names && names.length === v.length ? `(${names.join(', ')})` : '';
}

/**
 * Checks step at inputs v: the slide's version when `slide` is true and the step has an erratum.
 * The step's assumption guards the correct version only: the slide claims its line everywhere,
 * so where the assumption fails is exactly where the reader can watch the slide's version fail.
 * A tuple's components are named by the step's `components`, else by `components` (the derivation's).
 */
export function checkStep(
  step: Step,
  v: Inputs,
  slide = false,
  components?: readonly string[],
): CheckResult {
  const useSlide = slide && step.erratum !== undefined;
  if (!useSlide && step.assumes && !step.assumes.holds(v)) return { status: 'assumption' };
  const check = useSlide && step.erratum ? step.erratum.check : step.check;
  const compare = step.compare ?? 'value';
  try {
    const [lhs, rhs] = check(v);
    const agree = valuesAgree(lhs, rhs, compare);
    const [l, r] = displayed(lhs, rhs, compare, agree);
    const order = tupleOrder(lhs, step.components ?? components);
    return { status: agree ? 'equal' : 'differ', lhs: l, rhs: r, order };
  } catch (error) {
    return { status: 'error', message: error instanceof Error ? error.message : String(error) };
  }
}
