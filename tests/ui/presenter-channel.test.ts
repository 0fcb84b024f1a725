// The channel between the deck and its speaker notes: the notes' keys are the deck's keys, and a
// message is acted on only if it has the shape the deck and the notes post.
import { describe, expect, it } from 'vitest';
import { commandForKey, isPresenterMessage } from '../../src/ui/presenter-channel';

describe('commandForKey', () => {
  it('maps a clicker’s keys and the arrows as the deck does, and nothing else', () => {
    for (const key of ['PageDown', 'ArrowRight', 'ArrowDown', ' '])
      expect(commandForKey(key)).toBe('next');
    for (const key of ['PageUp', 'ArrowLeft', 'ArrowUp'])
      expect(commandForKey(key)).toBe('previous');
    expect(commandForKey('Home')).toBe('first');
    expect(commandForKey('End')).toBe('last');
    for (const key of ['Escape', 'b', 'Enter', 'p']) expect(commandForKey(key)).toBeUndefined();
  });
});

describe('isPresenterMessage', () => {
  it('accepts the three messages, and refuses anything else another window might post', () => {
    expect(isPresenterMessage({ kind: 'hello' })).toBe(true);
    expect(
      isPresenterMessage({ kind: 'place', section: 'euler-angles', place: 'euler-angles' }),
    ).toBe(true);
    expect(
      isPresenterMessage({
        kind: 'place',
        section: 'euler-angles',
        place: 'euler-angles',
        position: 'Slide 2/76',
        next: 'Cardan angles: the order matters',
      }),
    ).toBe(true);
    expect(isPresenterMessage({ kind: 'command', command: 'next' })).toBe(true);
    for (const bad of [
      null,
      'next',
      42,
      { kind: 'place', section: 3 },
      { kind: 'place', section: 'a', place: 'a', position: 2 },
      { kind: 'place', section: 'a', place: 'a', next: null },
      { kind: 'command', command: 'jump' },
      {},
    ])
      expect(isPresenterMessage(bad)).toBe(false);
  });
});
