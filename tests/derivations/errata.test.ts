// Every erratum note is true: the slide's version of the step really fails its numeric check at
// most random inputs (or, for a case the slide assumes away, at the derivation's edge values) while
// the corrected step passes there. And the errata (src/lecture/errata.ts) and the steps agree both
// ways: every erratum has a step whose slide version fails, and every slide version names an erratum.
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations';
import { drawInputs, seededRandom } from '../../src/derivations/random';
import type { Derivation, Inputs, Step } from '../../src/derivations/types';
import { errata, stepsShowing } from '../../src/lecture/errata';
import { checkStep } from '../../src/ui/checks';
import { seedFor } from '../../src/ui/stepper';
import { RUNS, disagreement, randomInputs } from './check-support';

/** The numbers of the errata (src/lecture/errata.ts). */
const errataNumbers = (): Set<number> => new Set(errata.map((e) => e.number));

const withErrata: [string, Derivation, Step][] = derivations.flatMap((d) =>
  d.steps
    .filter((s) => s.erratum)
    .map((s) => [`${d.id} / ${s.id}`, d, s] as [string, Derivation, Step]),
);
/** Slide versions wrong at most inputs, and those wrong only where the slide assumes a case away. */
const mostly = withErrata.filter(([, , s]) => s.erratum!.failsAt === undefined);
const atEdges = withErrata.filter(([, , s]) => s.erratum!.failsAt === 'edges');

/** True when the slide's version of step fails at inputs v. */
const slideFails = (step: Step, v: Inputs): boolean => {
  const [lhs, rhs] = step.erratum!.check(v);
  return disagreement(lhs, rhs, step.compare) !== null;
};

describe('errata', () => {
  it('the errata data lists errata 1 to 9, each with its slide, what it has and what is correct', () => {
    const numbers = errataNumbers();
    for (let n = 1; n <= 9; n++) expect(numbers.has(n), `erratum ${n}`).toBe(true);
    expect(errata.length).toBe(9);
    for (const e of errata) {
      expect(e.slides.length, `erratum ${e.number}`).toBeGreaterThan(0);
      expect(e.has.trim(), `erratum ${e.number}`).not.toBe('');
      expect(e.correct.trim(), `erratum ${e.number}`).not.toBe('');
    }
  });

  it('every erratum has a step whose slide version fails, on a derivation of its slide', () => {
    for (const e of errata) {
      const shown = stepsShowing(e.number, derivations);
      expect(shown.length, `erratum ${e.number} has no slide version`).toBeGreaterThan(0);
      const fails = shown.some(({ derivation, step }) =>
        [...randomInputs(derivation), ...derivation.edges].some((v) => slideFails(step, v)),
      );
      expect(fails, `erratum ${e.number}: no slide version fails`).toBe(true);
      for (const { derivation, step } of shown)
        expect(e.slides, `${derivation.id}/${step.id}`).toContain(derivation.slide);
    }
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
    '%s: the slide version names an erratum of the errata data, with a note',
    (_name, _d, step) => {
      expect(errataNumbers().has(step.erratum!.number)).toBe(true);
      expect(step.erratum!.note).toMatch(/slide/i);
      expect(step.erratum!.slideTex.trim()).not.toBe('');
    },
  );

  it.each(mostly)(
    "%s: the slide's version fails at most random inputs, the correct one passes",
    (_name, d, step) => {
      let tried = 0;
      let failed = 0;
      for (const v of randomInputs(d)) {
        if (step.assumes && !step.assumes.holds(v)) continue;
        tried++;
        const [lhs, rhs] = step.check(v);
        expect(
          disagreement(lhs, rhs, step.compare),
          `correct step at ${JSON.stringify(v)}`,
        ).toBeNull();
        if (slideFails(step, v)) failed++;
      }
      expect(tried).toBeGreaterThan(0);
      expect(
        failed,
        `the slide's version fails at ${failed} of ${tried} inputs (of ${RUNS} drawn)`,
      ).toBeGreaterThan(tried / 2);
    },
  );

  it.each(atEdges)(
    "%s: the slide's version fails at an edge value the slide assumes away, and holds elsewhere",
    (_name, d, step) => {
      const failing = d.edges.filter((v) => slideFails(step, v));
      expect(failing.length, 'edges where the slide version fails').toBeGreaterThan(0);
      for (const v of d.edges) {
        const [lhs, rhs] = step.check(v);
        expect(
          disagreement(lhs, rhs, step.compare),
          `correct step at ${JSON.stringify(v)}`,
        ).toBeNull();
      }
      const random = randomInputs(d);
      const elsewhere = random.filter((v) => slideFails(step, v)).length;
      expect(elsewhere, 'random inputs where the slide version fails').toBeLessThan(
        random.length / 2,
      );
    },
  );

  it('Erratum 3: the slide’s axis (x, y, z)/sin θ fails exactly at q = ±1, where any axis will do', () => {
    const d = derivations.find((x) => x.id === 'lemma-1')!;
    const axis = d.steps.find((s) => s.id === 'axis')!;
    const at = (w: number) => ({ qw: w, qx: 0, qy: 0, qz: 0 });
    expect(checkStep(axis, at(1), true).status).toBe('differ');
    expect(checkStep(axis, at(-1), true).status).toBe('differ');
    expect(checkStep(axis, at(1)).status).toBe('equal');
    expect(checkStep(axis, at(-1)).status).toBe('equal');
  });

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
