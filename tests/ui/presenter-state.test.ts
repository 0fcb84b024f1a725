// The deck's plan and its presses, kept pure (src/ui/presenter-state.ts).
import { describe, expect, it } from 'vitest';
import { deckMove, planDeck, presenterPositionText, pressesOf } from '../../src/ui/presenter-state';

describe('planDeck', () => {
  it('gives a section its poll first, then its own slide (with the scene), then a slide per derivation', () => {
    const deck = planDeck([
      { id: 'euler', poll: true, scene: true, derivations: [] },
      { id: 'lemmas', poll: false, scene: false, derivations: ['l1', 'l2'] },
    ]);
    expect(deck).toEqual([
      { section: 'euler', kind: 'poll' },
      { section: 'euler', kind: 'scene' },
      { section: 'lemmas', kind: 'text' },
      { section: 'lemmas', kind: 'derivation', derivation: 'l1' },
      { section: 'lemmas', kind: 'derivation', derivation: 'l2' },
    ]);
  });
});

describe('pressesOf', () => {
  it('takes two presses for a poll (question, answer), one per step for a derivation, one otherwise', () => {
    const steps = (id: string) => (id === 'l1' ? 9 : 0);
    expect(pressesOf({ section: 's', kind: 'poll' }, steps)).toBe(2);
    expect(pressesOf({ section: 's', kind: 'derivation', derivation: 'l1' }, steps)).toBe(9);
    expect(pressesOf({ section: 's', kind: 'derivation', derivation: 'empty' }, steps)).toBe(1);
    expect(pressesOf({ section: 's', kind: 'scene' }, steps)).toBe(1);
  });
});

describe('deckMove', () => {
  it('goes press by press, then to the next slide from its start', () => {
    expect(deckMove(3, 0, 9, 10, 1)).toEqual({ kind: 'press', press: 1 });
    expect(deckMove(3, 8, 9, 10, 1)).toEqual({ kind: 'slide', slide: 4, at: 'first' });
  });

  it('goes back the same way, entering the previous slide at its last press', () => {
    expect(deckMove(3, 2, 9, 10, -1)).toEqual({ kind: 'press', press: 1 });
    expect(deckMove(3, 0, 9, 10, -1)).toEqual({ kind: 'slide', slide: 2, at: 'last' });
  });

  it('stays at the two ends of the deck', () => {
    expect(deckMove(0, 0, 1, 10, -1)).toEqual({ kind: 'stay' });
    expect(deckMove(9, 0, 1, 10, 1)).toEqual({ kind: 'stay' });
  });
});

describe('presenterPositionText', () => {
  it('names the slide, the step of a derivation, and a poll’s two presses', () => {
    expect(presenterPositionText(5, 76, 'scene', 0, 1)).toBe('Slide 6/76');
    expect(presenterPositionText(5, 76, 'derivation', 2, 9)).toBe('Slide 6/76 · step 3/9');
    expect(presenterPositionText(5, 76, 'derivation', 0, 1)).toBe('Slide 6/76');
    expect(presenterPositionText(0, 76, 'poll', 0, 2)).toBe('Slide 1/76 · poll: the room answers');
    expect(presenterPositionText(0, 76, 'poll', 1, 2)).toBe('Slide 1/76 · answer');
  });
});
