// Presenter mode's slides (SlideSpec, src/lecture/types.ts): every section of the registry carries
// the lead the room reads under its title (one or two short sentences, $…$ inline TeX that renders)
// and, when it has formulas, a valid key formula that renders with KaTeX.
import { describe, expect, it } from 'vitest';
import { renderStrict as render } from './strict-tex';
import { sections } from '../../src/lecture/sections';

/** The lead split at its $…$ signs: odd pieces are TeX, even pieces are words. Fails on an unclosed $. */
function pieces(lead: string): string[] {
  const split = lead.split('$');
  expect(split.length % 2, `unbalanced $ in: ${lead}`).toBe(1);
  return split;
}

/** The lead's text with each $…$ piece replaced by one word, X. */
function plainText(lead: string): string {
  return pieces(lead)
    .map((p, i) => (i % 2 === 1 ? 'X' : p))
    .join('');
}

/** Sentences: ends (". ", "? ", "! ") outside $…$, plus the final one. */
function sentenceCount(lead: string): number {
  return (plainText(lead).match(/[.?!]\s/g) ?? []).length + 1;
}

/** Words, counting each $…$ piece as one. */
function wordCount(lead: string): number {
  return plainText(lead).trim().split(/\s+/).length;
}

describe('presenter slides (the registry’s deck fields)', () => {
  it('counts sentences and words outside TeX', () => {
    expect(sentenceCount('One. Two.')).toBe(2);
    expect(sentenceCount('Turn by $2\\theta. $ twice.')).toBe(1);
    expect(wordCount('Turn $p$ by $2\\theta \\text{ rad}$ now.')).toBe(5);
  });

  it('gives every section a slide', () => {
    const missing = sections.filter((s) => s.deck === undefined).map((s) => s.id);
    expect(missing).toEqual([]);
  });

  it('has a short lead of one or two sentences for every section', () => {
    for (const s of sections) {
      const lead = s.deck?.lead ?? '';
      expect(lead.trim().length, s.id).toBeGreaterThan(0);
      expect(lead, s.id).toBe(lead.trim());
      expect(lead, s.id).toMatch(/[.?!]$/);
      expect(sentenceCount(lead), `${s.id}: ${lead}`).toBeLessThanOrEqual(2);
      expect(wordCount(lead), `${s.id}: ${lead}`).toBeLessThanOrEqual(40);
      expect(lead, s.id).not.toMatch(/—|todo|placeholder/i);
    }
  });

  it('renders every lead’s inline TeX with KaTeX', () => {
    for (const s of sections) {
      const tex = pieces(s.deck?.lead ?? '').filter((_, i) => i % 2 === 1);
      for (const t of tex) expect(() => render(t, false), `${s.id}: ${t}`).not.toThrow();
    }
  });

  it('names a valid key formula that renders, or none when there are no formulas', () => {
    for (const s of sections) {
      const formula = s.deck?.formula;
      if (formula !== undefined) {
        expect(Number.isInteger(formula), s.id).toBe(true);
        expect(formula, s.id).toBeGreaterThanOrEqual(0);
        expect(formula, s.id).toBeLessThan(s.formulas.length);
      }
      if (s.formulas.length > 0) {
        const key = s.formulas[formula ?? 0]!;
        expect(() => render(key, true), `${s.id}: ${key}`).not.toThrow();
      }
    }
  });
});
