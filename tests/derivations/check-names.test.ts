// Every check line names its two sides in the step's own terms ("r₃ = 4.7698 and r₁r₂ = 4.7698"):
// no step of any derivation, in its correct or its slide's version, falls back to a generic name.
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations';
import { checkStep } from '../../src/ui/checks';
import { randomInputs } from './check-support';

/** Names that say where a side is, not what it is: what the check lines printed before. */
const GENERIC =
  /^(left|right|this line|the line before|the claim|computed directly|the correct values|the slide’s line|the matrix)$/i;

/** Every side name a derivation's checks print, with where it is printed. */
function sideNames(): { where: string; name: string }[] {
  const out: { where: string; name: string }[] = [];
  for (const d of derivations) {
    const v = randomInputs(d, 1)[0]!;
    for (const s of d.steps) {
      for (const slide of s.erratum ? [false, true] : [false]) {
        const r = checkStep(s, v, slide, d.components);
        const sides = r.status === 'equal' || r.status === 'differ' ? r.sides : undefined;
        const where = `${d.id}/${s.id}${slide ? ' (slide)' : ''}`;
        // A step not checked at this draw still names its sides in its data.
        const named = sides ?? (slide ? s.erratum?.sides : s.sides);
        for (const name of named ?? ['(none)']) out.push({ where, name });
      }
    }
  }
  return out;
}

describe('check lines name what they compare', () => {
  const names = sideNames();

  it('no side of any step is named generically, in either version', () => {
    const generic = names.filter(({ name }) => GENERIC.test(name) || name === '(none)');
    expect(generic.map((g) => `${g.where}: ${g.name}`)).toEqual([]);
  });

  it('names are short plain text (Unicode, no TeX, no markup) that read as part of a sentence', () => {
    for (const { where, name } of names) {
      expect(name, where).toMatch(/^[^\\$<>&_{}]+$/);
      expect(name.length, `${where}: ${name}`).toBeLessThanOrEqual(60);
      expect(name, where).toBe(name.trim());
    }
  });

  it('the two sides of a step are told apart: never the same name twice', () => {
    for (const d of derivations)
      for (const s of d.steps) {
        for (const sides of [s.sides, s.erratum?.sides]) {
          if (!sides) continue;
          expect(sides[0], `${d.id}/${s.id}`).not.toBe(sides[1]);
        }
      }
  });

  it('"Polar Multiplication" reads r₃ against √(a₃² + b₃²), and ends at r₁r₂', () => {
    const polar = derivations.find((x) => x.id === 'polar-multiplication')!;
    const sides = (id: string) => polar.steps.find((st) => st.id === id)!.sides;
    expect(sides('r3')).toEqual(['r₃', '√(a₃² + b₃²)']);
    expect(sides('r1r2')).toEqual(['√(a₁² + b₁²)·√(a₂² + b₂²)', 'r₁r₂']);
  });

  it('a slide version names the slide’s own expression, e.g. x over 2w', () => {
    const m = derivations.find((x) => x.id === 'matrix-to-quaternion')!;
    const x = m.steps.find((st) => st.id === 'x')!;
    expect(x.sides).toEqual(['x of q', '(a₃₂ − a₂₃)/4w']);
    expect(x.erratum?.sides).toEqual(['x of q', 'the slide’s (a₃₂ − a₂₃)/2w']);
  });
});
