// The slide registry against the lecture's slides (tests/fixtures/slide-titles.ts): every slide has
// a place, ids are sound and agree with the catalogs they name, and every piece of TeX (formulas,
// inline prose, erratum notes) renders with KaTeX.
import { describe, expect, it } from 'vitest';
import { renderStrict as render } from './strict-tex';
import { derivations } from '../../src/derivations/index';
import { errata, erratumNote, sectionNoting } from '../../src/lecture/errata';
import { ERRATA_SECTION_ID } from '../../src/lecture/render-errata';
import { parts, sections } from '../../src/lecture/sections';
import { sceneCatalog, sceneIds } from '../../src/scenes/index';
import { SLIDE_TITLES } from '../fixtures/slide-titles';

/** The lecture's slides, in order, with their numbers (from 1) for messages. */
const slideTitles = SLIDE_TITLES.map((title, i) => ({ line: i + 1, title }));

/** The registry of derivation ids: the derivation index. */
const DERIVATION_IDS = derivations.map((d) => d.id);

/** The $…$ pieces of a prose string; fails on an unclosed $. */
function inlineTex(text: string): string[] {
  expect(text.includes('\\$'), `no escaped dollars expected: ${text}`).toBe(false);
  const pieces = text.split('$');
  expect(pieces.length % 2, `unbalanced $ in: ${text}`).toBe(1);
  return pieces.filter((_, i) => i % 2 === 1);
}

describe('slide registry (src/lecture/sections.ts)', () => {
  it('knows the lecture’s 50 slides, as the lecture text has them', () => {
    expect(slideTitles.length).toBe(50);
    expect(slideTitles[0]?.title).toBe('Euler Angles');
    expect(slideTitles.at(-1)?.title).toBe('Arcball Version');
    const count = (t: string) => slideTitles.filter((s) => s.title === t).length;
    expect(count('Polar Multiplication')).toBe(2);
    expect(count('Geometric Interpretation')).toBe(2);
  });

  it('gives every slide a place, in the lecture’s order', () => {
    // Walk the registry's slide lists against the title lines of the text. An entry takes the next
    // title line; a title repeated at the start of the next section shares the previous line.
    let at = -1;
    for (const section of sections) {
      for (const slide of section.slides) {
        if (slideTitles[at + 1]?.title === slide) at++;
        else if (slideTitles[at]?.title !== slide) {
          throw new Error(
            `section "${section.id}" lists "${slide}", but the next slide is "${slideTitles[at + 1]?.title}" (slide ${slideTitles[at + 1]?.line})`,
          );
        }
      }
    }
    const missing = slideTitles.slice(at + 1).map((s) => `${s.title} (slide ${s.line})`);
    expect(missing, 'slides without a section').toEqual([]);
  });

  it('lists at least one slide per section, and shares a slide only across neighbouring sections', () => {
    for (const s of sections) expect(s.slides.length, s.id).toBeGreaterThan(0);
    const owners = new Map<string, number[]>();
    sections.forEach((s, i) =>
      new Set(s.slides).forEach((t) => owners.set(t, [...(owners.get(t) ?? []), i])),
    );
    for (const [title, idx] of owners) {
      if (title === 'Geometric Interpretation') continue; // two different slides of that name
      // A slide may run across neighbouring sections (Uniqueness: q and −q, the belt, the ball,
      // the cost), never across distant ones.
      expect(idx, `"${title}" is split across distant sections`).toEqual(
        idx.map((_, k) => idx[0]! + k),
      );
    }
  });

  it('has unique lowercase-kebab ids that clash with no scene or derivation id', () => {
    // The Errata section deep-links and embeds like a section, so its id is held to the same rules.
    const ids = [...sections.map((s) => s.id), ERRATA_SECTION_ID];
    for (const id of ids) expect(id).toMatch(/^[a-z0-9]+(-[a-z0-9]+)*$/);
    expect(new Set(ids).size).toBe(ids.length);
    for (const id of ids) {
      expect(sceneIds, id).not.toContain(id);
      expect(DERIVATION_IDS, id).not.toContain(id);
      // Derivation steps deep-link as #<derivation id>-<step id>; keep section ids out of that space.
      for (const d of DERIVATION_IDS) expect(id.startsWith(`${d}-`), `${id} vs ${d}`).toBe(false);
      expect(id.startsWith('part-'), id).toBe(false);
    }
  });

  it('has the agenda’s three parts in order, and every section in a valid part, parts in order', () => {
    expect(parts.map((p) => [p.id, p.title])).toEqual([
      ['shortcomings', 'Shortcomings of other rotation methods'],
      ['operations', 'Quaternion operations'],
      ['rotations', 'Rotations with quaternions'],
    ]);
    const order = parts.map((p) => p.id);
    const partIndex = sections.map((s) => order.indexOf(s.part));
    expect(partIndex).not.toContain(-1);
    expect([...partIndex].sort((a, b) => a - b)).toEqual(partIndex);
    for (const p of order)
      expect(
        sections.some((s) => s.part === p),
        p,
      ).toBe(true);
    // The parts start where the agenda says: at Euler Angles, at Quaternions, at Action of a Quaternion.
    const first = (p: string) => sections.find((s) => s.part === p)?.slides[0];
    expect([first('shortcomings'), first('operations'), first('rotations')]).toEqual([
      'Euler Angles',
      'Quaternions',
      'Action of a Quaternion',
    ]);
  });

  it('lists every derivation id exactly once, and no others', () => {
    const listed = sections.flatMap((s) => s.derivations);
    expect([...listed].sort()).toEqual([...DERIVATION_IDS].sort());
  });

  it('uses every scene of the catalog exactly once, each in the section of its slides, with a description', () => {
    const listed = sections.flatMap((s) => (s.scene ? [s.scene] : []));
    // A scene listed again (the action scene beside the proof panels that light it) counts once.
    const scenes = listed.filter((s, i) => listed.findIndex((t) => t.id === s.id) === i);
    // Both ways: a catalog scene placed in no section fails, and so does a section naming an unknown scene.
    expect(scenes.map((s) => s.id).sort()).toEqual([...sceneIds].sort());
    for (const scene of scenes) expect(Object.hasOwn(sceneCatalog, scene.id), scene.id).toBe(true);
    for (const scene of listed) {
      expect(scene.title.trim().length, scene.id).toBeGreaterThan(10);
      // One or two sentences on what the reader does there, never a placeholder.
      expect(scene.about, scene.id).toMatch(/^[A-Z].{40,}[.!]$/);
      expect(
        scene.about.split(/[.!](?:\s|$)/).filter(Boolean).length,
        scene.id,
      ).toBeLessThanOrEqual(2);
      expect(scene.about, scene.id).not.toMatch(/will live|placeholder|coming soon|todo/i);
    }
    const home = (sceneId: string) => sections.find((s) => s.scene?.id === sceneId)?.slides ?? [];
    expect(home('gimbal-lock')).toContain('Euler Angles');
    expect(home('cardan-orders')).toContain('Cardan Angles');
    expect(home('keyframe-interpolation')).toContain('Keyframe Interpolation');
    expect(home('great-circle')).toContain('Great Circle Rotation');
    expect(home('three-vs-four')).toContain('Extending to 3-D');
    expect(home('q-and-minus-q')).toContain('Uniqueness');
    expect(home('why-quaternions')).toContain('Uniqueness');
    expect(home('arcball')).toContain('Arcball Controller');
  });

  it('has 2–4 paragraphs of prose per section, and the facts the slides leave as questions', () => {
    for (const s of sections) {
      expect(s.prose.length, s.id).toBeGreaterThanOrEqual(2);
      expect(s.prose.length, s.id).toBeLessThanOrEqual(4);
      expect(s.title.trim().length, s.id).toBeGreaterThan(0);
    }
    const prose = (slide: string) =>
      sections
        .filter((s) => s.slides.includes(slide))
        .flatMap((s) => s.prose)
        .join(' ');
    expect(prose('Keyframe Interpolation')).toMatch(/roll of \$180\^\\circ\$/);
    const arcball = prose('Arcball Version');
    expect(arcball).toContain('(q_tq_v^{-1})(q_vq_u^{-1}) = q_tq_u^{-1}');
    expect(arcball).toMatch(/closed loop/);
    expect(arcball).toMatch(/360\^\\circ/);
  });

  it('notes every erratum #1–#9 once, in a section that holds the slide the erratum names', () => {
    expect(errata.map((e) => e.number)).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9]);
    const slideSet = new Set(SLIDE_TITLES);
    for (const e of errata) {
      for (const t of e.slides) expect(slideSet.has(t), `erratum ${e.number}: "${t}"`).toBe(true);
      const section = sectionNoting(e, sections);
      expect(section, `erratum ${e.number}`).toBeDefined();
      expect(
        e.slides.some((t) => section!.slides.includes(t)),
        `erratum ${e.number} in ${section!.id}`,
      ).toBe(true);
      expect(erratumNote(e), `erratum ${e.number}`).toMatch(
        /^The slide (has|calls) .+; correct is /,
      );
    }
  });

  it('renders every formula, every inline TeX and every erratum note with KaTeX', () => {
    let count = 0;
    for (const s of sections) {
      const where = (what: string) => `${s.id}: ${what}`;
      for (const f of s.formulas) {
        expect(() => render(f, true), where(f)).not.toThrow();
        count++;
      }
      const notes = errata.filter((e) => sectionNoting(e, sections) === s).map(erratumNote);
      for (const text of [s.title, ...s.prose, ...notes, ...(s.scene ? [s.scene.about] : [])]) {
        for (const t of inlineTex(text)) {
          expect(() => render(t, false), where(t)).not.toThrow();
          count++;
        }
      }
      expect(s.formulas.length, where('formulas')).toBeGreaterThan(0);
    }
    expect(count).toBeGreaterThan(200);
  });

  it('puts each derivation in the section of its slide, and names a slide of the lecture', () => {
    const slideSet = new Set(SLIDE_TITLES);
    for (const d of derivations) {
      expect(DERIVATION_IDS, d.id).toContain(d.id);
      expect(slideSet.has(d.slide), `${d.id}: "${d.slide}"`).toBe(true);
      const home = sections.find((s) => s.derivations.includes(d.id));
      expect(home?.slides, `${d.id} (slide "${d.slide}")`).toContain(d.slide);
    }
  });
});
