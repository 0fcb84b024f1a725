// README.md lists every embed id; the lists come from the registry, so they are checked against it.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations/index';
import { ERRATA_SECTION_ID } from '../../src/lecture/render-errata';
import { sections } from '../../src/lecture/sections';
import { checkpoints, selfTests } from '../../src/lessons/index';

const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');

/** The `ids` of the README's bullet "- <label>: `a`, `b`, …." (which may wrap over lines). */
function listed(label: string): string[] {
  const m = readme.match(new RegExp(`^- ${label}: ([\\s\\S]*?)\\.\\n(?:-|\\n)`, 'm'));
  expect(m, `README has no "- ${label}:" list`).not.toBeNull();
  return [...m![1]!.matchAll(/`([^`]+)`/g)].map((x) => x[1]!);
}

describe('README.md', () => {
  it('lists the embed ids of the registry, in page order', () => {
    // A scene shown in several sections (the action scene beside its proofs) is listed once.
    const scenes = new Set(sections.flatMap((s) => (s.scene ? [s.scene.id] : [])));
    expect(listed('Scenes')).toEqual([...scenes]);
    expect(listed('Derivations')).toEqual(derivations.map((d) => d.id));
    expect(listed('Sections')).toEqual([...sections.map((s) => s.id), ERRATA_SECTION_ID]);
    expect(listed('Checkpoints')).toEqual(checkpoints.map((c) => `predict-${c.id}`));
    expect(listed('Self-tests')).toEqual(selfTests.map((t) => `quiz-${t.part}`));
  });
});
