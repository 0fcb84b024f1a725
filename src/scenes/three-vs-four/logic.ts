// The three-vs-four scene's pure part: the expansion of (a + bi + cj [+ dk])(a − bi − cj [− dk])
// term by term, under the rules the reader picks, which terms cancel and which are left over; the
// i, j, k table with the reason for each product. Slides "Extending to 3-D", "The Fourth
// Coordinate", "With Quaternions". Unit products come from src/math/quaternion (Q.multiply).
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';

/** The units; '1' is the real unit. */
export type Unit = '1' | 'i' | 'j' | 'k';
export const UNIT_QUATS: Readonly<Record<Unit, Quat>> = { '1': Q.IDENTITY, i: Q.I, j: Q.J, k: Q.K };

/**
 * What the reader compares:
 * 'three'  a + bi + cj with only i² = j² = −1 (ij and ji unknown): a cross term is left over;
 * 'three-k' the same, once ij = k = −ji: the cross terms cancel, but k is a new unit;
 * 'four'   a + bi + cj + dk with Hamilton's rules: every cross term cancels.
 */
export type Mode = 'three' | 'three-k' | 'four';

/** A product of units after the rules: a sign and a unit, or an unknown product such as "ij". */
export type UnitValue =
  | { readonly sign: 1 | -1; readonly unit: Unit }
  | { readonly sign: 1 | -1; readonly unknown: string };

/** The unit product u·v under the mode's rules (from Q.multiply of the unit quaternions). */
export function unitProduct(u: Unit, v: Unit, mode: Mode): UnitValue {
  if (mode === 'three' && u !== v && u !== '1' && v !== '1')
    return { sign: 1, unknown: `${u}${v}` };
  return asUnit(Q.multiply(UNIT_QUATS[u], UNIT_QUATS[v]));
}

/** Reads ±1, ±i, ±j, ±k back from a unit quaternion (throws for anything else). */
export function asUnit(q: Quat): { sign: 1 | -1; unit: Unit } {
  const entries: [Unit, number][] = [
    ['1', q.w],
    ['i', q.x],
    ['j', q.y],
    ['k', q.z],
  ];
  const found = entries.filter(([, c]) => c !== 0);
  const [unit, c] = found[0] ?? ['1', 0];
  if (found.length !== 1 || Math.abs(c) !== 1)
    throw new Error(`not a unit: (${q.w}, ${q.x}, ${q.y}, ${q.z})`);
  return { sign: c > 0 ? 1 : -1, unit };
}

/** One factor term: coefficient letter, unit and sign ("a", "−bi", …). */
interface Factor {
  readonly letter: string;
  readonly unit: Unit;
  readonly sign: 1 | -1;
}

/** How a term ends up in the sum. */
export type TermStatus = 'real' | 'square' | 'cancels' | 'leftover';

/** One of the n² terms of the expansion, as written and after the rules. */
export interface Term {
  readonly row: number;
  readonly col: number;
  /** As expanded, e.g. "−bc·ij" (sign, letters, units in order). */
  readonly written: string;
  /** After the rules, e.g. "−bc·k", "+b²", "−bc·ij" (unknown). */
  readonly simplified: string;
  readonly status: TermStatus;
  /** Index of the term it cancels with, if any. */
  readonly partner?: number;
  /** Collecting key (letters and unit), and the signed value under the rules. */
  readonly key: string;
  readonly sign: 1 | -1;
  /** A product of two different imaginary units (ij, ji, …): the terms the fourth unit is for. */
  readonly cross: boolean;
}

/** The whole expansion for a mode. */
export interface Expansion {
  readonly mode: Mode;
  readonly left: string;
  readonly right: string;
  readonly factors: readonly string[];
  readonly rightFactors: readonly string[];
  readonly terms: readonly Term[];
  /** The collected sum, e.g. "a² + b² + c² − bc·ij − bc·ji". */
  readonly result: string;
  /** The left-over (non-cancelling, non-real) terms as written after the rules. */
  readonly leftovers: readonly string[];
}

const MINUS = '\u2212';
const SUPER2 = '²';

const letterPart = (a: string, b: string) => (a === b ? `${a}${SUPER2}` : [a, b].sort().join(''));
const signText = (s: 1 | -1) => (s > 0 ? '+' : MINUS);
const unitsText = (units: string) => (units === '' ? '' : `·${units}`);

/** Formats a factor such as "bi", "−cj", "a". */
const factorText = (f: Factor) =>
  `${f.sign < 0 ? MINUS : ''}${f.letter}${f.unit === '1' ? '' : f.unit}`;

/**
 * What became of a term, as its cell says: "cancels with +bc·k", "left over", "real", or, for a
 * square such as −c²·j², the rule that made it real ("a square: j² = −1 makes it positive").
 */
export function termNote(t: Term, terms: readonly Term[]): string {
  const partner = t.partner !== undefined ? terms[t.partner] : undefined;
  if (t.status === 'cancels' && partner) return `cancels with ${partner.simplified}`;
  if (t.status === 'leftover') return 'left over';
  if (t.status !== 'square') return 'real';
  return `a square: ${FACTORS[t.row]!.unit}² = −1 makes it positive`;
}

/** The factors of a + bi + cj + dk, in row (and column) order; the three-unit mode uses the first 3. */
const FACTORS: readonly Factor[] = [
  { letter: 'a', unit: '1', sign: 1 },
  { letter: 'b', unit: 'i', sign: 1 },
  { letter: 'c', unit: 'j', sign: 1 },
  { letter: 'd', unit: 'k', sign: 1 },
];

/** Expands (a + bi + cj [+ dk])(its conjugate) term by term under the mode's rules. */
export function expand(mode: Mode): Expansion {
  const n = mode === 'four' ? 4 : 3;
  const left = FACTORS.slice(0, n);
  const right = left.map((f, i) => (i === 0 ? f : { ...f, sign: -1 as const }));
  const raw: Omit<Term, 'status' | 'partner'>[] = [];
  left.forEach((l, row) => {
    right.forEach((r, col) => {
      const sign = (l.sign * r.sign) as 1 | -1;
      const letters = letterPart(l.letter, r.letter);
      const units =
        l.unit === r.unit && l.unit !== '1'
          ? `${l.unit}${SUPER2}`
          : [l.unit, r.unit].filter((u) => u !== '1').join('');
      const value = unitProduct(l.unit, r.unit, mode);
      const total = (sign * value.sign) as 1 | -1;
      const unitKey = 'unknown' in value ? value.unknown : value.unit === '1' ? '' : value.unit;
      raw.push({
        row,
        col,
        written: `${signText(sign)}${letters}${unitsText(units)}`,
        simplified: `${signText(total)}${letters}${unitsText(unitKey)}`,
        key: `${letters}|${unitKey}`,
        sign: total,
        cross: l.unit !== r.unit && l.unit !== '1' && r.unit !== '1',
      });
    });
  });
  // Pair each term with an opposite one of the same key; what is left is real or left over.
  const partner = new Map<number, number>();
  raw.forEach((t, i) => {
    if (partner.has(i)) return;
    const j = raw.findIndex(
      (u, k) => k > i && !partner.has(k) && u.key === t.key && u.sign === -t.sign,
    );
    if (j >= 0) {
      partner.set(i, j);
      partner.set(j, i);
    }
  });
  const terms: Term[] = raw.map((t, i) => {
    const p = partner.get(i);
    const real = t.key.endsWith('|');
    const status: TermStatus =
      p !== undefined
        ? 'cancels'
        : real
          ? t.row === t.col && t.row > 0
            ? 'square'
            : 'real'
          : 'leftover';
    return p !== undefined ? { ...t, status, partner: p } : { ...t, status };
  });
  // The sum as the slide writes it: the real terms first, then what is left over.
  const survivors = [
    ...terms.filter((t) => t.status === 'real' || t.status === 'square'),
    ...terms.filter((t) => t.status === 'leftover'),
  ];
  const leftovers = survivors.filter((t) => t.status === 'leftover').map((t) => t.simplified);
  const result = survivors
    .map((t, i) => {
      const body = t.simplified.slice(1);
      return i === 0 && t.sign > 0 ? body : `${t.sign > 0 ? '+' : MINUS} ${body}`;
    })
    .join(' ');
  const names = left.map(factorText);
  return {
    mode,
    left: `(${names.join(' + ')})`,
    right: `(${right.map(factorText).join(' ').replace(/ −/g, ' − ')})`,
    factors: names,
    rightFactors: right.map(factorText),
    terms,
    result: result || '0',
    leftovers,
  };
}

/** The reason for one entry u·v of the i, j, k table ("The Fourth Coordinate"). */
export interface TableEntry {
  readonly u: Unit;
  readonly v: Unit;
  /** The product, e.g. "k", "−i", "−1". */
  readonly product: string;
  readonly value: Quat;
  /** Why, in words and the slide's steps. */
  readonly why: string;
  /** 'forward' when u → v follows the cycle i → j → k → i, 'backward' against it, 'square' for u = v. */
  readonly direction: 'forward' | 'backward' | 'square';
}

const CYCLE: readonly Unit[] = ['i', 'j', 'k'];
const WHY: Readonly<Record<string, string>> = {
  ii: 'Hamilton’s rule: i² = j² = k² = ijk = −1.',
  jj: 'Hamilton’s rule: i² = j² = k² = ijk = −1.',
  kk: 'Hamilton’s rule: i² = j² = k² = ijk = −1.',
  ij: 'The definition of the fourth unit: k = ij.',
  ji: 'For the cross terms to cancel we need ji = −ij, so ji = −k.',
  jk: 'jk = j(−ji) = −j²i = −(−1)i = i, using ij = k = −ji.',
  kj: 'Swapping the order flips the sign: kj = −jk = −i.',
  ki: 'ki = (−ji)i = −ji² = −j(−1) = j, using k = −ji.',
  ik: 'Swapping the order flips the sign: ik = −ki = −j.',
};

/** The entry u·v of the table, computed with Q.multiply, with its reason. */
export function tableEntry(u: Unit, v: Unit): TableEntry {
  const value = Q.multiply(UNIT_QUATS[u], UNIT_QUATS[v]);
  const { sign, unit } = asUnit(value);
  const a = CYCLE.indexOf(u);
  const b = CYCLE.indexOf(v);
  const direction = u === v ? 'square' : (a + 1) % 3 === b ? 'forward' : 'backward';
  const cycleNote =
    direction === 'forward'
      ? ` ${u} → ${v} follows the cycle i → j → k → i, so the product is the next unit, with a plus sign.`
      : direction === 'backward'
        ? ` ${u} → ${v} runs against the cycle, so the product is the third unit with a minus sign.`
        : '';
  return {
    u,
    v,
    product: `${sign < 0 ? MINUS : ''}${unit}`,
    value,
    why: `${WHY[`${u}${v}`] ?? ''}${cycleNote}`,
    direction,
  };
}

/** What the expansion says, in one sentence per mode. */
export function verdict(e: Expansion): string {
  if (e.mode === 'three') {
    const left = e.leftovers
      .map((t, i) => (i === 0 ? t : t.replace(/^([+\u2212])/, '$1 ')))
      .join(' ');
    return `Left over: ${left}, that is −bc(ij + ji). It is zero only if ji = −ij, and then ij cannot be 1, i or j: it must be a new unit.`;
  }
  if (e.mode === 'three-k') {
    return 'With ij = k = −ji, −bc·ij becomes −bc·k and −bc·ji becomes +bc·k: they cancel. But k is a new unit, so the numbers need a fourth coordinate d.';
  }
  return 'Every cross term meets its opposite and cancels: qq* = a² + b² + c² + d², real and never negative.';
}
