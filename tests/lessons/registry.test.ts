// The lessons as data: every scene has a checkpoint, every checkpoint and self-test item has one
// right answer among its choices, the known mistakes are each answered somewhere, and the three
// self-tests cover every topic the issue lists, with at least six items each, concept and numeric.
import { describe, expect, it } from 'vitest';
import { parts, sections } from '../../src/lecture/sections';
import { checkpoints, exerciseKind, exerciseKinds, selfTests } from '../../src/lessons/index';
import type { KnownMistake, Topic } from '../../src/lessons/types';
import { sceneCatalog } from '../../src/scenes/index';

const TOPICS: readonly Topic[] = [
  'double-cover',
  'action-2theta',
  'arcball-doubling',
  'slerp-short-way',
  'gimbal-lock',
  'matrix-recovery',
  'non-commutativity',
  'conventions',
];

describe('checkpoints', () => {
  it('every scene of the catalog carries at least one, in page order', () => {
    const scenes = Object.keys(sceneCatalog);
    for (const id of scenes)
      expect(
        checkpoints.some((c) => c.scene === id),
        id,
      ).toBe(true);
    const pageOrder = sections.flatMap((s) => (s.scene ? [s.scene.id] : []));
    const order = checkpoints.map((c) => pageOrder.indexOf(c.scene));
    expect(order).toEqual([...order].sort((a, b) => a - b));
  });

  it('have unique ids, one right choice each, and feedback for every choice', () => {
    expect(new Set(checkpoints.map((c) => c.id)).size).toBe(checkpoints.length);
    for (const c of checkpoints) {
      expect(
        c.choices.filter((x) => x.correct),
        c.id,
      ).toHaveLength(1);
      expect(c.choices.length).toBeGreaterThanOrEqual(2);
      for (const x of c.choices) expect(x.feedback.length, c.id).toBeGreaterThan(20);
      expect(c.choices.find((x) => x.correct)?.mistake, c.id).toBeUndefined();
    }
  });

  it('answer the mistakes students really make, each by its own feedback', () => {
    const answered = new Set<KnownMistake>([
      ...checkpoints.flatMap((c) => c.choices.flatMap((x) => (x.mistake ? [x.mistake] : []))),
    ]);
    for (const m of ['half-angle', 'ij-sign', 'theta-for-2theta', 'w-last'] as const)
      expect(answered.has(m), m).toBe(true);
  });
});

describe('self-tests', () => {
  it('one a part, each with at least 6 items mixing concept and numeric ones', () => {
    expect(selfTests.map((t) => t.part)).toEqual(parts.map((p) => p.id));
    for (const t of selfTests) {
      expect(t.items.length, t.part).toBeGreaterThanOrEqual(6);
      expect(
        t.items.some((i) => i.kind === 'choice'),
        t.part,
      ).toBe(true);
      expect(
        t.items.some((i) => i.kind === 'number'),
        t.part,
      ).toBe(true);
    }
  });

  it('together cover every topic', () => {
    const covered = new Set(selfTests.flatMap((t) => t.items.flatMap((i) => i.covers)));
    for (const topic of TOPICS) expect(covered.has(topic), topic).toBe(true);
  });

  it('have ids unique on the page, one right choice per concept item, and numeric items of known kinds', () => {
    const ids = [
      ...checkpoints.map((c) => c.id),
      ...selfTests.flatMap((t) => t.items.map((i) => i.id)),
    ];
    expect(new Set(ids).size).toBe(ids.length);
    for (const item of selfTests.flatMap((t) => t.items)) {
      if (item.kind === 'choice')
        expect(
          item.choices.filter((c) => c.correct),
          item.id,
        ).toHaveLength(1);
      else expect(() => exerciseKind(item.exercise)).not.toThrow();
    }
  });
});

describe('exercise kinds', () => {
  it('each sit in a section of the registry, and every part has some', () => {
    for (const k of exerciseKinds)
      expect(
        sections.some((s) => s.id === k.section),
        k.id,
      ).toBe(true);
    for (const part of parts) {
      const inPart = exerciseKinds.filter(
        (k) => sections.find((s) => s.id === k.section)?.part === part.id,
      );
      expect(inPart.length, part.id).toBeGreaterThanOrEqual(3);
    }
  });

  it('an unknown kind is refused by name', () => {
    expect(() => exerciseKind('none-such')).toThrow('Unknown exercise kind "none-such"');
  });
});
