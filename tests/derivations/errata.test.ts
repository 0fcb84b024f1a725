// Every erratum note is true: the slide's version of the step really fails its numeric check at
// most random inputs (while the corrected step passes there), and its number is a row of ERRATA.md.
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations';
import { drawInputs, seededRandom } from '../../src/derivations/random';
import type { Derivation, Inputs, Step } from '../../src/derivations/types';
import { checkStep } from '../../src/ui/checks';
import { seedFor } from '../../src/ui/stepper';
import { RUNS, disagreement, randomInputs } from './check-support';

/** ERRATA.md lives beside the lecture, outside the repository (`../shared/lecture`). */
const ERRATA_PATH = resolve(__dirname, '../../../shared/lecture/ERRATA.md');

/** The numbers of the rows of the table in ERRATA.md ("| 1 | Vector Multiplication | …"). */
function errataNumbers(): Set<number> {
  const text = readFileSync(ERRATA_PATH, 'utf8');
  return new Set([...text.matchAll(/^\|\s*(\d+)\s*\|/gm)].map((m) => Number(m[1])));
}

const withErrata: [string, Derivation, Step][] = derivations.flatMap((d) =>
  d.steps
    .filter((s) => s.erratum)
    .map((s) => [`${d.id} / ${s.id}`, d, s] as [string, Derivation, Step]),
);

describe('errata', () => {
  it('ERRATA.md is there and lists rows 1 to 9', () => {
    expect(existsSync(ERRATA_PATH), ERRATA_PATH).toBe(true);
    const numbers = errataNumbers();
    for (let n = 1; n <= 9; n++) expect(numbers.has(n), `row ${n}`).toBe(true);
  });

  it('the part-2 derivations carry Erratum 1 (Vector Multiplication) and Erratum 9 (What about Theta?)', () => {
    const found = (id: string) =>
      derivations
        .find((d) => d.id === id)!
        .steps.flatMap((s) => (s.erratum ? [s.erratum.number] : []));
    expect(found('vector-multiplication')).toEqual([1, 1]);
    // Erratum 9 twice: the slide's θ = arctan(b/a) (first line) and arctan(tan(θ1 + θ2)) = θ1 + θ2 (last).
    expect(found('what-about-theta')).toEqual([9, 9]);
  });

  it.each(withErrata)(
    '%s: the erratum number is a row of ERRATA.md, with a note',
    (_name, _d, step) => {
      expect(errataNumbers().has(step.erratum!.number)).toBe(true);
      expect(step.erratum!.note).toMatch(/slide/i);
      expect(step.erratum!.slideTex.trim()).not.toBe('');
    },
  );

  it.each(withErrata)(
    "%s: the slide's version fails at most random inputs, the correct one passes",
    (_name, d, step) => {
      let tried = 0;
      let slideFails = 0;
      for (const v of randomInputs(d)) {
        if (step.assumes && !step.assumes.holds(v)) continue;
        tried++;
        const [lhs, rhs] = step.check(v);
        expect(
          disagreement(lhs, rhs, step.compare),
          `correct step at ${JSON.stringify(v)}`,
        ).toBeNull();
        const [slideLhs, slideRhs] = step.erratum!.check(v);
        if (disagreement(slideLhs, slideRhs, step.compare) !== null) slideFails++;
      }
      expect(tried).toBeGreaterThan(0);
      expect(
        slideFails,
        `the slide's version fails at ${slideFails} of ${tried} inputs (of ${RUNS} drawn)`,
      ).toBeGreaterThan(tried / 2);
    },
  );

  // The errata's specific claims, at hand-picked inputs.
  it('Erratum 9: the slide\u2019s arctan(b/a) is off by π for a < 0, and right for a > 0', () => {
    const d = derivations.find((x) => x.id === 'what-about-theta')!;
    const start = d.steps.find((s) => s.id === 'start')!;
    const wrongAngles = (a1: number, b1: number, a2: number, b2: number) => {
      const [truth, slide] = start.erratum!.check({ a1, b1, a2, b2 }) as [
        readonly number[],
        readonly number[],
      ];
      return truth.map((t, i) => Math.abs(Math.abs(t - slide[i]!) - Math.PI) < 1e-12);
    };
    // p1 = −1 + 0.5i (a1 < 0), p2 = 1 + i, p3 = −1.5 − 0.5i (a3 < 0): p1 and p3 off by π.
    expect(wrongAngles(-1, 0.5, 1, 1)).toEqual([true, false, true]);
    // All a > 0: the slide's angles are right.
    const [truth, slide] = start.erratum!.check({ a1: 1, b1: 0.5, a2: 1, b2: 0.25 });
    expect(disagreement(truth, slide, 'angle')).toBeNull();
  });

  it('Erratum 9: at random values and at the panel\u2019s first values, each check\u2019s verdict is the mathematics\u2019', () => {
    const d = derivations.find((x) => x.id === 'what-about-theta')!;
    const step = (id: string) => d.steps.find((s) => s.id === id)!;
    const a3 = (v: Inputs) => v.a1! * v.a2! - v.b1! * v.b2!;
    const first = drawInputs(d, seededRandom(seedFor(d.id)));
    // The values the student saw: a1 < 0 and a3 < 0, where the slide's arctan loses π.
    expect(first.a1).toBeLessThan(0);
    expect(a3(first)).toBeLessThan(0);
    for (const v of [first, ...randomInputs(d)]) {
      const where = JSON.stringify(v);
      // The correct version: every step passes wherever its assumption holds (a3 < 0 included).
      for (const s of d.steps) {
        const r = checkStep(s, v);
        expect(r.status === 'equal' || r.status === 'assumption', `${s.id} at ${where}`).toBe(true);
      }
      // The slide's first line, θ = arctan(b/a) for p1, p2, p3: wrong exactly where some a < 0.
      const anyNegative = v.a1! < 0 || v.a2! < 0 || a3(v) < 0;
      expect(checkStep(step('start'), v, true).status, `start at ${where}`).toBe(
        anyNegative ? 'differ' : 'equal',
      );
      // Its last line, arctan(tan(θ1 + θ2)) = θ1 + θ2: wrong exactly where a3 = r1r2 cos(θ1 + θ2) < 0.
      expect(checkStep(step('sum'), v, true).status, `sum at ${where}`).toBe(
        a3(v) < 0 ? 'differ' : 'equal',
      );
    }
    // The correct first line names atan2; the slide's names arctan.
    expect(step('start').tex).toContain('\\operatorname{atan2}');
    expect(step('start').erratum!.slideTex).toContain('\\arctan');
  });

  it('Erratum 1: the slide\u2019s middle lines are wrong in the j- and k-terms, its next line in the scalar only', () => {
    const d = derivations.find((x) => x.id === 'vector-multiplication')!;
    const v = { x1: 1, y1: 2, z1: 3, x2: -1, y2: 0.5, z2: 2 };
    const [truth, middle] = d.steps.find((s) => s.id === 'components')!.erratum!.check(v) as [
      readonly number[],
      readonly number[],
    ];
    expect(truth.map((t, i) => Math.abs(t - middle[i]!) < 1e-12)).toEqual([
      true,
      true,
      false,
      false,
    ]);
    const [truth2, next] = d.steps.find((s) => s.id === 'simplify')!.erratum!.check(v) as [
      readonly number[],
      readonly number[],
    ];
    expect(truth2.map((t, i) => Math.abs(t - next[i]!) < 1e-12)).toEqual([false, true, true, true]);
    // The final line (−v1·v2, v1 × v2) is right: that step has no erratum and passes.
    expect(d.steps.find((s) => s.id === 'dot-cross')!.erratum).toBeUndefined();
  });
});
