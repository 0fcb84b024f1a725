// The part-3 derivations are in the index under the ids the page links to, in lecture order.
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations';
import type { Value } from '../../src/derivations/types';
import { sections } from '../../src/lecture/sections';
import { SLIDE_TITLES } from '../fixtures/slide-titles';
import { randomInputs } from './check-support';

/** The derivations that part 3's sections place, in page order (the registry, src/lecture/sections.ts). */
const PART3 = sections.filter((s) => s.part === 'rotations').flatMap((s) => s.derivations);

describe('part-3 derivations', () => {
  it('are all in the index, in lecture order, after part 2', () => {
    expect(PART3.length).toBeGreaterThanOrEqual(19);
    expect(PART3[0]).toBe('lemma-1');
    expect(PART3.at(-1)).toBe('arcball-version');
    const ids = derivations.map((d) => d.id);
    expect(ids.filter((id) => PART3.includes(id))).toEqual(PART3);
    expect(ids.slice(-PART3.length)).toEqual(PART3);
  });

  it('carry the errata of their slides: #3, #4, #5, #6, #7, #8', () => {
    const numbers = (id: string) =>
      derivations
        .find((d) => d.id === id)!
        .steps.flatMap((s) => (s.erratum ? [s.erratum.number] : []));
    expect(numbers('lemma-1')).toEqual([3]);
    expect(numbers('minus-q')).toEqual([4]);
    expect(numbers('right-multiplication')).toEqual([5, 5]);
    expect(numbers('matrix-to-quaternion')).toEqual([6, 6, 6, 6, 6]);
    expect(numbers('arcball-2d-to-3d')).toEqual([7, 7]);
    expect(numbers('arcball-computing-quaternion')).toEqual([8, 8]);
  });

  it('name a slide title of the lecture for each derivation', () => {
    const titles = new Set(SLIDE_TITLES);
    for (const d of derivations.filter((x) => PART3.includes(x.id)))
      expect(titles.has(d.slide), d.slide).toBe(true);
  });

  // A step whose sides do not depend on the inputs checks nothing; only the chains that are 0 (or 1)
  // all the way, as the slide's claim says, may be constant.
  it('have checks that depend on the inputs, except the chains the slides prove constant', () => {
    const constant = new Set([
      'lemma-1/unit',
      ...[
        'conjugate-sum',
        'substitute',
        'unit-inverse',
        'conjugate-product',
        'double-conjugate',
        'factor',
        'vector-conjugate',
        'zero',
      ].map((s) => `lemma-4/${s}`),
      ...['perpendicular', 'unit-v', 'unit-w', 'n'].map((s) => `finding-a-basis/${s}`),
      ...[
        'perpendicular',
        'perpendicular-distribute',
        'perpendicular-basis',
        'perpendicular-zero',
      ].map((s) => `interpretation/${s}`),
      'arcball-2d-to-3d/z',
      'arcball-version/closed-loop',
    ]);
    const flat = (x: Value): readonly number[] => (typeof x === 'number' ? [x] : x);
    for (const d of derivations.filter((x) => PART3.includes(x.id))) {
      const inputs = randomInputs(d, 20);
      for (const step of d.steps) {
        const held = inputs.filter((v) => !step.assumes || step.assumes.holds(v));
        const sides = held.map((v) => flat(step.check(v)[1]));
        const varies = sides.some((s) => s.some((x, k) => Math.abs(x - sides[0]![k]!) > 1e-9));
        expect(varies, `${d.id}/${step.id}`).toBe(!constant.has(`${d.id}/${step.id}`));
      }
    }
  });
});
