// Small shared pieces for the derivations of numbers and operations (complex numbers, three to
// four coordinates, quaternion operations), used by the rotation derivations too: a chain-of-equalities builder, value tuples, and sums of unit terms,
// so that each line's value is computed as the line literally says.
import * as C from '../math/complex';
import * as Q from '../math/quaternion';
import type { Assumption, Comparison, Erratum, InputSpec, Inputs, Step, Value } from './types';

/** What one line of a derivation evaluates to, at the inputs v. */
export type LineValue = (v: Inputs) => Value;

/** The slide's own (wrong) version of a line (ERRATA.md): its value is compared with the same left side. */
export interface SlideLine {
  readonly number: number;
  readonly slideTex: string;
  readonly note: string;
  readonly value: LineValue;
  /** The left side to compare with, when it is not the step's own (e.g. a tuple of several angles). */
  readonly from?: LineValue;
  /** What `from` is called in the check line (plain text, e.g. 'θ₁, θ₂, θ₃'). */
  readonly fromName?: string;
  /** What the slide's line is called in the check line, in its own terms (e.g. 'arctan(b/a) of each'). */
  readonly name: string;
  /** The reason as the slide's line has it, where the line's own `why` does not fit it. */
  readonly why?: string;
}

/** One line of a chain: the step it becomes checks `from` (default: the previous line) against `value`. */
export interface ChainLine {
  readonly id: string;
  readonly tex: string;
  readonly why: string;
  readonly value: LineValue;
  /** The left side of this line's equality, when it is not the previous line (a new claim). */
  readonly from?: LineValue;
  readonly compare?: Comparison;
  readonly assumes?: Assumption;
  readonly slide?: SlideLine;
  readonly components?: readonly string[];
  /** What this line's value is called in the checks, in its own terms (plain text, e.g. 'r₁r₂', '√(a₃² + b₃²)'). */
  readonly name: string;
  /** What `from` is called, when the line has one (plain text, e.g. 'tan θ₃'). */
  readonly fromName?: string;
}

/**
 * The steps of a chain start = line₀ = line₁ = …: step 0 compares `start` (the claim's left side,
 * computed with src/math, called `startName` in the checks) with line₀; step k compares line k−1
 * with line k, or `from` with line k where a line starts a new claim. So each step checks exactly
 * the equality it adds, and its check line names the two by the lines' names: "r₃ = 4.7698 and
 * √(a₃² + b₃²) = 4.7698".
 */
export function chain(start: LineValue, lines: readonly ChainLine[], startName: string): Step[] {
  return lines.map((line, k) => {
    const left = line.from ?? (k === 0 ? start : lines[k - 1]!.value);
    const leftName = line.from
      ? (line.fromName ?? 'the claim')
      : k === 0
        ? startName
        : lines[k - 1]!.name;
    const step: { -readonly [K in keyof Step]: Step[K] } = {
      id: line.id,
      tex: line.tex,
      why: line.why,
      check: (v) => [left(v), line.value(v)],
      sides: [leftName, line.name],
    };
    if (line.compare) step.compare = line.compare;
    if (line.assumes) step.assumes = line.assumes;
    if (line.components) step.components = line.components;
    if (line.slide) {
      const s = line.slide;
      const erratum: { -readonly [K in keyof Erratum]: Erratum[K] } = {
        number: s.number,
        slideTex: s.slideTex,
        note: s.note,
        check: (v) => [(s.from ?? left)(v), s.value(v)],
        sides: [s.from ? (s.fromName ?? 'the correct values') : leftName, s.name],
      };
      if (s.why) erratum.why = s.why;
      step.erratum = erratum;
    }
    return step;
  });
}

/** Input specs, all in [min, max]: `inputs(-2, 2, ['a1', 'a_1'], …)`. */
export function inputs(
  min: number,
  max: number,
  ...names: readonly (readonly [string, string])[]
): InputSpec[] {
  return names.map(([name, tex]) => ({ name, tex, min, max }));
}

/** Reads input `name`; a missing input reads 0 (so edge values may list only what they set). */
export const num = (v: Inputs, name: string): number => v[name] ?? 0;

/** An edge value: every listed input set, the rest 0 (the panel and the tests see all of them). */
export function edge(
  names: readonly string[],
  set: Readonly<Record<string, number>>,
): Record<string, number> {
  const e: Record<string, number> = {};
  for (const n of names) e[n] = set[n] ?? 0;
  return e;
}

// ---- complex values, as tuples [re, im] ----

/** The complex unit i. */
export const CI: C.Complex = C.complex(0, 1);

/** The real number 1 as a complex number. */
export const C1: C.Complex = C.complex(1, 0);

/** A complex number as the value tuple [re, im]. */
export const ct = (p: C.Complex): number[] => [p.re, p.im];

/** coef·u, one term of a line such as "b1b2 i²". */
export const cterm = (coef: number, u: C.Complex): C.Complex => C.complex(coef * u.re, coef * u.im);

/** The sum of complex terms, left to right. */
export const csum = (...ps: C.Complex[]): C.Complex =>
  ps.reduce((a, b) => C.add(a, b), C.complex(0, 0));

/** (a1a2 − b1b2) + (a1b2 + b1a2)i: the product of p1 = a1 + b1 i and p2 = a2 + b2 i by its parts ("Complex Operations"). */
export const productByParts = ({ a1, b1, a2, b2 }: Inputs): C.Complex =>
  csum(cterm(a1 * a2 - b1 * b2, C1), cterm(a1 * b2 + b1 * a2, CI));

// ---- quaternion values, as tuples [w, x, y, z] ----

/** How a quaternion tuple's components are named on screen: (w, x, y, z), scalar first as in the lecture. */
export const WXYZ: readonly string[] = ['w', 'x', 'y', 'z'];

/** The same tuple read as the coefficients of 1, i, j, k (the slides' a + bi + cj + dk). */
export const UNIT_COEFFICIENTS: readonly string[] = ['1', 'i', 'j', 'k'];

/** A quaternion as the value tuple [w, x, y, z]. */
export const qt = (q: Q.Quat): number[] => [q.w, q.x, q.y, q.z];

/** coef·u, one term of a line such as "−bc ij" (u = ij computed with Q.multiply). */
export const qterm = (coef: number, u: Q.Quat): Q.Quat => Q.scale(u, coef);

/** The sum of quaternion terms, left to right. */
export const qsum = (...qs: Q.Quat[]): Q.Quat =>
  qs.reduce((a, b) => Q.add(a, b), Q.quat(0, 0, 0, 0));

/** The product of units (or any quaternions), left to right: qmul(I, J) = ij. */
export const qmul = (...qs: Q.Quat[]): Q.Quat => qs.reduce((a, b) => Q.multiply(a, b), Q.IDENTITY);

/** −q. */
export const qneg = (q: Q.Quat): Q.Quat => Q.scale(q, -1);
