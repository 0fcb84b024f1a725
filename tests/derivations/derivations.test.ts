// Every step of every derivation in the index holds: at 200 seeded random inputs and at every edge
// value, its two sides agree (unless its stated assumption fails there), and all its TeX renders.
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations';
import * as Q from '../../src/math/quaternion';
import { splitInlineTex } from '../../src/lecture/html';
import { sections } from '../../src/lecture/sections';
import type { Derivation, Inputs, Step } from '../../src/derivations/types';
import { checkStep } from '../../src/ui/checks';
import { RUNS, disagreement, hasNaN, randomInputs, renderTex } from './check-support';

/** Share of random inputs at which every assumption must hold, so no step is checked vacuously. */
const MIN_SHARE_HELD = 0.4;

const show = (v: Inputs): string => JSON.stringify(v);

/** Every way step can fail at inputs v: a throw, a NaN, or two sides that differ. */
function failureAt(step: Step, v: Inputs): string | null {
  let sides;
  try {
    sides = step.check(v);
  } catch (error) {
    return `throws ${String(error)} at ${show(v)}`;
  }
  const [lhs, rhs] = sides;
  if (hasNaN(lhs) || hasNaN(rhs)) return `NaN at ${show(v)}: ${JSON.stringify(sides)}`;
  const why = disagreement(lhs, rhs, step.compare);
  return why === null ? null : `${why} at ${show(v)}`;
}

/** Renders the inline $…$ pieces of prose (a step's why, an erratum's note) as the page does. */
function renderProse(text: string): void {
  for (const piece of splitInlineTex(text)) if (piece.kind === 'tex') renderTex(piece.value, false);
}

describe('the derivation index', () => {
  it('has unique derivation ids in lowercase-kebab', () => {
    const ids = derivations.map((d) => d.id);
    expect(new Set(ids).size).toBe(ids.length);
    for (const id of ids) expect(id).toMatch(/^[a-z0-9]+(-[a-z0-9]+)*$/);
  });

  it('holds the derivations from complex numbers to the norm in lecture order', () => {
    // The registry's second part (src/lecture/sections.ts), from "Complex Operations" to "Norm & Inverse".
    const part2 = sections.filter((s) => s.part === 'operations').flatMap((s) => s.derivations);
    expect(part2[0]).toBe('complex-multiplication');
    expect(part2.at(-1)).toBe('norm-and-inverse');
    const ids = derivations.map((d) => d.id);
    expect(ids.filter((id) => part2.includes(id))).toEqual(part2);
  });

  it('is in the order in which the sections place the derivations on the page', () => {
    expect(derivations.map((d) => d.id)).toEqual(sections.flatMap((s) => s.derivations));
  });
});

describe.each(derivations.map((d) => [d.id, d] as const))('derivation %s', (_id, d: Derivation) => {
  const random = randomInputs(d);
  const names = d.inputs.map((i) => i.name);

  it('is well formed: ≥ 2 steps, unique step ids, a reason for each step, sane inputs and edges', () => {
    expect(d.title.trim()).not.toBe('');
    expect(d.slide.trim()).not.toBe('');
    expect(d.steps.length).toBeGreaterThanOrEqual(2);
    const stepIds = d.steps.map((s) => s.id);
    expect(new Set(stepIds).size, `duplicate step ids in ${stepIds.join(', ')}`).toBe(
      stepIds.length,
    );
    for (const s of d.steps) {
      expect(s.id).toMatch(/^[a-z0-9]+(-[a-z0-9]+)*$/);
      expect(s.why.trim(), `step ${s.id} has no reason`).not.toBe('');
      expect(s.tex.trim(), `step ${s.id} has no tex`).not.toBe('');
    }
    expect(new Set(names).size).toBe(names.length);
    for (const i of d.inputs) expect(i.min, `range of ${i.name}`).toBeLessThan(i.max);
    // An edge sets every input, so choosing it in the panel shows exactly that case.
    for (const e of d.edges)
      expect(Object.keys(e).sort(), `edge ${show(e)}`).toEqual([...names].sort());
  });

  it(`every step's two sides agree at ${RUNS} seeded random inputs`, () => {
    const failures: string[] = [];
    for (const step of d.steps) {
      let held = 0;
      for (const v of random) {
        if (step.assumes && !step.assumes.holds(v)) continue;
        held++;
        const f = failureAt(step, v);
        if (f) failures.push(`${step.id}: ${f}`);
      }
      // An assumption must not be vacuous: it holds at a large share of random inputs (most hold
      // almost everywhere).
      expect(
        held,
        `step ${step.id}: its assumption holds at only ${held} of ${RUNS} random inputs`,
      ).toBeGreaterThanOrEqual(MIN_SHARE_HELD * RUNS);
    }
    expect(failures.slice(0, 5), `${failures.length} failures`).toEqual([]);
  });

  it('every step is checked at its inputs: each check reads them, and its sides vary with them', () => {
    // A check that reads no input runs one comparison however many random inputs it is given.
    if (names.length === 0) return;
    const unread: string[] = [];
    for (const step of d.steps) {
      const read = new Set<string>();
      const v = random[0]!;
      const watched = new Proxy(v, {
        get: (target, key) => {
          if (typeof key === 'string') read.add(key);
          return Reflect.get(target, key);
        },
      });
      try {
        step.check(watched);
      } catch {
        // A throw is failureAt's to report; what matters here is what was read before it.
      }
      if (![...read].some((n) => names.includes(n))) unread.push(step.id);
    }
    expect(unread, 'steps whose check ignores the inputs').toEqual([]);
    const sides = (step: Step, v: Inputs): string => {
      try {
        return JSON.stringify(step.check(v));
      } catch {
        return 'throws';
      }
    };
    const varying = d.steps.filter((step) => new Set(random.map((v) => sides(step, v))).size > 1);
    expect(varying.length, 'steps whose sides change with the inputs').toBeGreaterThanOrEqual(
      d.steps.length / 2,
    );
  });

  it('a line that continues the chain ("= …") starts from the previous line\'s value', () => {
    const continues = /^\s*(\\begin\{aligned\}\s*)?&?\s*=/;
    const failures: string[] = [];
    d.steps.forEach((step, k) => {
      if (k === 0 || !continues.test(step.tex)) return;
      const before = d.steps[k - 1]!;
      for (const v of random) {
        if (
          (step.assumes && !step.assumes.holds(v)) ||
          (before.assumes && !before.assumes.holds(v))
        )
          continue;
        const why = disagreement(before.check(v)[1], step.check(v)[0], step.compare);
        if (why) failures.push(`${step.id}: ${why} at ${show(v)}`);
      }
    });
    expect(failures.slice(0, 5), `${failures.length} failures`).toEqual([]);
  });

  it('a check names its sides in plain words, and a line that continues names the line before', () => {
    const continues = /^\s*(\\begin\{aligned\}\s*)?&?\s*=/;
    d.steps.forEach((step, k) => {
      for (const name of step.sides ?? []) expect(name, step.id).toMatch(/^[^\\$]+$/);
      const before = d.steps[k - 1];
      if (!step.sides || !before?.sides || !continues.test(step.tex)) return;
      const [, previous] = before.sides;
      expect(step.sides[0], step.id).toBe(previous);
    });
  });

  it('every step holds at every edge value where its assumption holds', () => {
    const failures: string[] = [];
    for (const v of d.edges) {
      for (const step of d.steps) {
        if (step.assumes && !step.assumes.holds(v)) continue;
        const f = failureAt(step, v);
        if (f) failures.push(`${step.id}: ${f}`);
      }
    }
    expect(failures, `${failures.length} failures`).toEqual([]);
  });

  it("each version's caption names the divisor its own formula has (the slide's line gets the slide's reason)", () => {
    // A caption such as "divide by 4w" must not sit above a formula over 2w, in either version.
    const factors = (text: string): string[] =>
      [...text.matchAll(/\b(\d+)w(?:[xyz])?\b/g)].map((m) => m[1]!);
    for (const s of d.steps) {
      if (!s.erratum) continue;
      const versions: [string, string, string][] = [
        ['correct', s.why, s.tex],
        ['slide', s.erratum.why ?? s.why, s.erratum.slideTex],
      ];
      for (const [name, why, tex] of versions) {
        const inTex = new Set(factors(tex));
        for (const f of factors(why.replace(/\$/g, '')))
          expect(inTex.has(f), `${s.id} (${name}): "${why}" above ${tex}`).toBe(true);
      }
    }
  });

  it('names the order of every 4-tuple its checks print, (w, x, y, z) or (x, y, z, w)', () => {
    const v = random[0]!;
    for (const s of d.steps) {
      const checks = [s.check, ...(s.erratum ? [s.erratum.check] : [])];
      for (const check of checks) {
        const [lhs] = check(v);
        if (typeof lhs === 'number' || lhs.length !== 4) continue;
        const r = checkStep(s, v, check !== s.check, d.components);
        expect(
          r.status === 'equal' || r.status === 'differ' ? r.order : 'named',
          `${d.id}/${s.id}`,
        ).toMatch(/^\(.+, .+, .+, .+\)$/);
      }
    }
  });

  it('renders every TeX string with KaTeX (throwOnError)', () => {
    for (const i of d.inputs) renderTex(i.tex, false);
    renderProse(d.title);
    for (const s of d.steps) {
      expect(() => renderTex(s.tex), `step ${s.id}: ${s.tex}`).not.toThrow();
      expect(() => renderProse(s.why), `why of ${s.id}: ${s.why}`).not.toThrow();
      if (s.assumes)
        expect(() => renderTex(s.assumes!.tex, false), `assumption of ${s.id}`).not.toThrow();
      if (s.erratum) {
        expect(() => renderTex(s.erratum!.slideTex), `slide version of ${s.id}`).not.toThrow();
        expect(() => renderProse(s.erratum!.note), `erratum note of ${s.id}`).not.toThrow();
      }
    }
  });
});

// The edges are where the slides assume things away; they must really be tested, not skipped.
describe('check lines that say what they compare', () => {
  it('"Polar Multiplication" checks r₃ against its first line, and each line by the last one’s name', () => {
    const polar = derivations.find((x) => x.id === 'polar-multiplication')!;
    const sides = (id: string) => polar.steps.find((st) => st.id === id)!.sides;
    expect(sides('product')).toEqual(['p₁p₂', '(a₁a₂ − b₁b₂) + (a₁b₂ + b₁a₂)i']);
    expect(sides('r3')).toEqual(['r₃', '√(a₃² + b₃²)']);
    expect(sides('substitute')).toEqual(['√(a₃² + b₃²)', '√((a₁a₂ − b₁b₂)² + (a₁b₂ + b₁a₂)²)']);
    expect(sides('r1r2')?.[1]).toBe('r₁r₂');
  });

  it('a slide version with a left side of its own names it: the three angles against the slide’s arctan', () => {
    const theta = derivations.find((x) => x.id === 'what-about-theta')!;
    const start = theta.steps.find((st) => st.id === 'start')!;
    expect(start.sides).toEqual(['θ₃', 'atan2(b₃, a₃)']);
    expect(start.erratum?.sides).toEqual(['θ₁, θ₂, θ₃ by atan2', 'arctan(b/a) of p₁, p₂, p₃']);
  });
});

describe('edge values the slides assume away', () => {
  const byId = new Map(derivations.map((d) => [d.id, d]));
  const stepOf = (d: string, s: string): Step => byId.get(d)!.steps.find((x) => x.id === s)!;
  const edgesOf = (d: string): readonly Inputs[] => byId.get(d)!.edges;

  it('"What about Theta?" has edges with a1a2 = 0, a3 = 0, a < 0 and p = 0, and skips exactly the steps that need them', () => {
    const edges = edgesOf('what-about-theta');
    const divide = stepOf('what-about-theta', 'divide');
    const tangent = stepOf('what-about-theta', 'tangent');
    const sum = stepOf('what-about-theta', 'sum');
    expect(edges.some((v) => v.a1! * v.a2! === 0 && !divide.assumes!.holds(v))).toBe(true);
    expect(
      edges.some((v) => v.a1! * v.a2! - v.b1! * v.b2! === 0 && !tangent.assumes!.holds(v)),
    ).toBe(true);
    expect(edges.some((v) => v.a1! < 0 && divide.assumes!.holds(v))).toBe(true);
    // The conclusion θ3 = θ1 + θ2 (mod 2π) holds at every edge with non-zero factors, a < 0 included.
    const nonZero = edges.filter((v) => sum.assumes!.holds(v));
    expect(nonZero.length).toBeGreaterThanOrEqual(edges.length - 1);
    for (const v of nonZero) expect(failureAt(sum, v)).toBeNull();
  });

  it('the matrix slides print p as (x, y, z, w), everything else quaternions as (w, x, y, z)', () => {
    const xyzw = ['left-multiplication', 'right-multiplication', 'full-action'];
    for (const d of derivations) {
      if (xyzw.includes(d.id)) expect(d.components, d.id).toEqual(['x', 'y', 'z', 'w']);
      else if (d.components?.length === 4 && d.components[0] !== '1')
        expect(d.components, d.id).toEqual(['w', 'x', 'y', 'z']);
    }
    // Left-multiplication's first left side is q p laid out as the label says: x first, w last.
    const left = byId.get('left-multiplication')!;
    const v = randomInputs(left)[0]!;
    const qp = Q.multiply(Q.quat(v.qw!, v.qx!, v.qy!, v.qz!), Q.quat(v.pw!, v.px!, v.py!, v.pz!));
    expect(left.steps[0]!.check(v)[0]).toEqual([qp.x, qp.y, qp.z, qp.w]);
    // Lemma 2's left side is the quaternion (sq)p(sq)⁻¹ laid out scalar first, (w, x, y, z).
    const lemma2 = byId.get('lemma-2')!;
    const u = randomInputs(lemma2)[0]!;
    const sq = Q.scale(Q.quat(u.qw!, u.qx!, u.qy!, u.qz!), u.s!);
    const image = Q.multiply(Q.multiply(sq, Q.quat(u.pw!, u.px!, u.py!, u.pz!)), Q.inverse(sq));
    expect(lemma2.steps[0]!.check(u)[0]).toEqual([image.w, image.x, image.y, image.z]);
    expect(lemma2.components).toEqual(['w', 'x', 'y', 'z']);
  });

  it('"Extending to 3-D" leaves −bc·ij − bc·ji over, zero only at the edges b = 0 or c = 0', () => {
    const leftover = stepOf('extending-to-3d', 'leftover');
    const d = byId.get('extending-to-3d')!;
    for (const v of randomInputs(d)) {
      const [, value] = leftover.check(v) as [readonly number[], readonly number[]];
      const bc = v.b! * v.c!;
      expect(value.slice(3)).toEqual([-bc, -bc]); // the coefficients of ij and ji
      expect(bc).not.toBe(0);
    }
    expect(d.edges.some((v) => v.b === 0 && v.c !== 0)).toBe(true);
  });
});
