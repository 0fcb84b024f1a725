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
      /** Where the sides differ: the components' names ("x", or "a₃₂" in a matrix), else "entry 3". */
      readonly differ: readonly string[];
      /** The same, said after "fails its check": " in x and z", " in 9 of 16 entries", or ''. */
      readonly where: string;
      /** What the two sides are called: the step's (or its slide version's) names, else left and right. */
      readonly sides: readonly [string, string];
      /** A step whose sides are n×n matrices: n, each side's entries by rows as shown, and their names. */
      readonly matrix?: {
        readonly size: number;
        readonly lhs: string[];
        readonly rhs: string[];
        /** Per entry: its name (a₁₂) where the sides differ there, else ''. */
        readonly differs: string[];
      };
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

const SUBSCRIPT = '₀₁₂₃₄₅₆₇₈₉';
const subscript = (n: number): string => [...String(n)].map((d) => SUBSCRIPT[Number(d)]).join('');

/** The name of entry `i` of an n×n matrix stored by rows, as the slides write it: a₁₁ … aₙₙ. */
function matrixEntryName(i: number, size: number): string {
  return `a${subscript(Math.floor(i / size) + 1)}${subscript((i % size) + 1)}`;
}

/**
 * Where two values differ, by name: the components' `names` when they name every one, a matrix
 * entry's a_rc when the step is an n×n matrix (`size`), else "entry k" counted from 1.
 */
function differingParts(
  lhs: Value,
  rhs: Value,
  compare: Comparison,
  names: readonly string[] | undefined,
  size = 0,
): string[] {
  if (typeof lhs === 'number' || typeof rhs === 'number' || lhs.length !== rhs.length) return [];
  const named = names !== undefined && names.length === lhs.length;
  return lhs.flatMap((a, i) =>
    closeNumbers(a, rhs[i]!, compare)
      ? []
      : [size > 0 ? matrixEntryName(i, size) : named ? names[i]! : `entry ${i + 1}`],
  );
}

/**
 * What a failing check adds after "fails its check": " in x and z", " in 9 of 16 entries", or ''.
 * A matrix's many differing entries are the ones its drawing underlines, and the line says so.
 */
function differingText(differ: readonly string[], total: number, matrix = false): string {
  if (differ.length === 0) return '';
  if (differ.length > 4)
    return ` in ${differ.length} of ${total} entries${matrix ? ' (underlined)' : ''}`;
  const list = (parts: readonly string[]): string =>
    parts.length === 1 ? parts[0]! : `${parts.slice(0, -1).join(', ')} and ${parts.at(-1)!}`;
  const counted = differ.map((d) => /^entry (\d+)$/.exec(d)?.[1]);
  if (counted.every((n) => n !== undefined))
    return ` in ${differ.length === 1 ? 'entry' : 'entries'} ${list(counted)}`;
  return ` in ${list(differ)}`;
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
    const names = step.components ?? components;
    const size = step.matrix ?? 0;
    const differ = agree ? [] : differingParts(lhs, rhs, compare, names, size);
    const sides: readonly [string, string] = useSlide
      ? (step.erratum?.sides ?? [step.sides?.[0] ?? 'left', 'the slide’s line'])
      : (step.sides ?? ['left', 'right']);
    const result = {
      status: agree ? ('equal' as const) : ('differ' as const),
      lhs: l,
      rhs: r,
      order: size > 0 ? '' : tupleOrder(lhs, names),
      differ,
      where: differingText(differ, typeof lhs === 'number' ? 1 : lhs.length, size > 0),
      sides,
    };
    if (size === 0 || typeof lhs === 'number' || typeof rhs === 'number') return result;
    const entries = (side: readonly number[]): string[] => side.map((x) => formatValue(x));
    const differs = lhs
      .map((_x, i) => matrixEntryName(i, size))
      .map((n) => (differ.includes(n) ? n : ''));
    return {
      ...result,
      matrix: { size, lhs: entries(lhs), rhs: entries(agree ? lhs : rhs), differs },
    };
  } catch (error) {
    return { status: 'error', message: error instanceof Error ? error.message : String(error) };
  }
}
