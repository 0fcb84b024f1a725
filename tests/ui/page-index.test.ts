// Deep links and embed ids resolve to the right section, derivation, step or scene.
import { describe, expect, it } from 'vitest';
import { embedIds, resolveEmbed, resolveHash, type PageIndex } from '../../src/ui/page-index';

const index: PageIndex = {
  sections: ['polar-multiplication', 'uniqueness'],
  derivations: new Map([
    ['polar', ['start', 'expand']],
    ['polar-multiplication-r3', ['r3', 'done']],
  ]),
  scenes: ['complex-plane', 'q-and-minus-q'],
  checkpoints: ['sandwich-angle'],
  quizzes: ['rotations'],
};

describe('resolveHash', () => {
  it('finds sections, derivations and steps', () => {
    expect(resolveHash('#uniqueness', index)).toEqual({ kind: 'section', id: 'uniqueness' });
    expect(resolveHash('#polar', index)).toEqual({ kind: 'derivation', id: 'polar' });
    expect(resolveHash('#polar-expand', index)).toEqual({
      kind: 'step',
      derivation: 'polar',
      step: 'expand',
      index: 1,
    });
  });

  it('tells a step from a derivation whose id shares a prefix', () => {
    expect(resolveHash('#polar-multiplication-r3-done', index)).toEqual({
      kind: 'step',
      derivation: 'polar-multiplication-r3',
      step: 'done',
      index: 1,
    });
    expect(resolveHash('#polar-multiplication', index)).toEqual({
      kind: 'section',
      id: 'polar-multiplication',
    });
  });

  it('finds scene frames (by frame id or scene id) and parts; unknown or empty hashes resolve to nothing', () => {
    expect(resolveHash('#scene-complex-plane', index)).toEqual({
      kind: 'scene',
      id: 'complex-plane',
    });
    expect(resolveHash('#q-and-minus-q', index)).toEqual({ kind: 'scene', id: 'q-and-minus-q' });
    expect(resolveHash('#part-operations', index)).toEqual({ kind: 'part', id: 'operations' });
    expect(resolveHash('#polar-nope', index)).toBeNull();
    expect(resolveHash('', index)).toBeNull();
    expect(resolveHash('#%E0%A4%A', index)).toBeNull();
  });
});

describe('resolveEmbed', () => {
  it('resolves scene, derivation and section ids, and rejects unknown ones', () => {
    expect(resolveEmbed('complex-plane', index)).toEqual({ kind: 'scene', id: 'complex-plane' });
    expect(resolveEmbed('scene-complex-plane', index)).toEqual({
      kind: 'scene',
      id: 'complex-plane',
    });
    expect(resolveEmbed('polar', index)).toEqual({ kind: 'derivation', id: 'polar' });
    expect(resolveEmbed('uniqueness', index)).toEqual({ kind: 'section', id: 'uniqueness' });
    expect(resolveEmbed('nope', index)).toBeNull();
  });

  it('lists every valid id for the unknown-id message', () => {
    expect(embedIds(index)).toEqual({
      sections: ['polar-multiplication', 'uniqueness'],
      derivations: ['polar', 'polar-multiplication-r3'],
      scenes: ['complex-plane', 'q-and-minus-q'],
      checkpoints: ['predict-sandwich-angle'],
      quizzes: ['quiz-rotations'],
    });
  });
});

describe('checkpoints and self-tests', () => {
  it('deep-link and embed by their prefixed ids', () => {
    expect(resolveHash('#predict-sandwich-angle', index)).toEqual({
      kind: 'predict',
      id: 'sandwich-angle',
    });
    expect(resolveHash('#quiz-rotations', index)).toEqual({ kind: 'quiz', id: 'rotations' });
    expect(resolveEmbed('predict-sandwich-angle', index)).toEqual({
      kind: 'predict',
      id: 'sandwich-angle',
    });
    expect(resolveEmbed('quiz-rotations', index)).toEqual({ kind: 'quiz', id: 'rotations' });
  });

  it('do not resolve without their prefix, or for ids the page lacks', () => {
    expect(resolveHash('#sandwich-angle', index)).toBeNull();
    expect(resolveEmbed('quiz-operations', index)).toBeNull();
    expect(resolveEmbed('predict-', index)).toBeNull();
  });
});
