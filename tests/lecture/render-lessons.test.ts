// The lessons' build-time HTML: the markup contract (data-predict, data-quiz, numbered choices,
// the right one marked), proof links that resolve or fail the build, and where each lesson sits.
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations/index';
import { errata } from '../../src/lecture/errata';
import { proofLink, renderChoices, renderCheckpoint } from '../../src/lecture/render-lessons';
import { renderPage } from '../../src/lecture/render-page';
import { parts, sections } from '../../src/lecture/sections';
import { checkpoints, exerciseKinds, selfTests } from '../../src/lessons/index';

const fakeTex = (tex: string, display: boolean): string =>
  `<${display ? 'D' : 'I'}>${tex}</${display ? 'D' : 'I'}>`;
const byId = new Map(derivations.map((d) => [d.id, d]));
const context = { derivations: byId, sections, tex: fakeTex };
const page = renderPage({
  parts,
  sections,
  derivations,
  errata,
  tex: fakeTex,
  lessons: { checkpoints, exercises: exerciseKinds, selfTests },
});

describe('lessons on the page', () => {
  it('opens each scene’s section with its checkpoint, before the prose and the scene', () => {
    for (const c of checkpoints) {
      const frame = page.indexOf(`<figure class="scene-frame" id="scene-${c.scene}"`);
      const checkpoint = page.indexOf(`id="predict-${c.id}" data-predict="${c.id}"`);
      const head = page.lastIndexOf('</header>', checkpoint);
      expect(checkpoint, c.id).toBeGreaterThan(0);
      expect(frame, c.scene).toBeGreaterThan(checkpoint);
      // Right after the section's header: no prose, formula or figure before it.
      expect(page.slice(head, checkpoint)).toBe('</header><aside class="checkpoint lesson" ');
      expect(page.slice(checkpoint, frame)).not.toMatch(/<section class="lecture-section"|<figure/);
    }
  });

  it('ends each part with its self-test, and puts each exercise in its section', () => {
    for (const t of selfTests) {
      const quiz = page.indexOf(`id="quiz-${t.part}" data-quiz="${t.part}"`);
      const next = parts[parts.findIndex((p) => p.id === t.part) + 1];
      expect(quiz).toBeGreaterThan(page.indexOf(`id="part-${t.part}"`));
      if (next) expect(quiz).toBeLessThan(page.indexOf(`id="part-${next.id}"`));
    }
    for (const k of exerciseKinds) {
      const at = page.indexOf(`data-exercise="${k.id}"`);
      const section = page.lastIndexOf('<section class="lecture-section"', at);
      expect(page.slice(section, section + 200), k.id).toContain(`id="${k.section}"`);
    }
  });

  it('numbers the choices, marks the one right choice, and names each radio in plain text', () => {
    const c = checkpoints.find((x) => x.id === 'ij-and-ji')!;
    const html = renderChoices(c, fakeTex);
    expect(html.match(/data-choice="\d"/g)).toEqual([
      'data-choice="1"',
      'data-choice="2"',
      'data-choice="3"',
    ]);
    expect(html.match(/data-correct/g)).toHaveLength(1);
    expect(html).toContain('data-mistake="ij-sign"');
    expect(html).toContain('aria-label="2: ji = k"');
    expect(() =>
      renderChoices(
        { ...c, choices: c.choices.map((x) => ({ ...x, correct: true as const })) },
        fakeTex,
      ),
    ).toThrow('needs exactly one right choice');
  });

  it('links every proof to a step or section on the page, and refuses one that is not', () => {
    expect(proofLink({ derivation: 'interpretation', step: 'angle' }, context).href).toBe(
      '#interpretation-angle',
    );
    expect(proofLink({ section: 'euler-angles' }, context).label).toContain(
      'Euler angles and gimbal lock',
    );
    expect(() => proofLink({ derivation: 'interpretation', step: 'nope' }, context)).toThrow(
      'unknown step "interpretation-nope"',
    );
    expect(() =>
      renderCheckpoint({ ...checkpoints[0]!, proof: { section: 'nope' } }, context),
    ).toThrow('unknown section "nope"');
  });
});
