// The slide registry against the lecture text: every slide has a place, ids are sound, and every
// piece of TeX (formulas, inline prose, erratum notes) renders with KaTeX.
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { parts, sections } from '../../src/lecture/sections';
import { TEX_MACROS } from '../../src/ui/tex';

const here = dirname(fileURLToPath(import.meta.url));
const lectureDir = resolve(here, '../../../shared/lecture');
const lecture = readFileSync(resolve(lectureDir, 'lecture-03-quaternions.txt'), 'utf8');
const errataText = readFileSync(resolve(lectureDir, 'ERRATA.md'), 'utf8');

/**
 * Lines of the lecture text that look like slide titles (a short line after a blank line, starting
 * with a capital or digit, not a bullet or TeX) but are not: the title slide and the agenda (the
 * page header covers those), and body text of slides.
 */
const NOT_TITLES = new Set([
  '03: Quaternions',
  'Agenda',
  'Initial Rotation:',
  'Final Rotation:',
  'Intermediate Rotation:',
  'Pitch = 0',
  'Pitch = 180',
  'Pitch = n',
  'Yaw = 0',
  'Yaw = 180',
  'Yaw = n',
  'Roll = 0',
  'Addition:',
  'Multiplication:',
  'Conjugation:',
  'Treat as *points* in 2D:',
  'Complex Addition:',
  'Is translation!',
  'In a quaternion $q=(w,x,y,z)$',
  'Let q be a quaternion.',
  'Claim:',
  'AND:',
  'Proof: Applying Lemmas 3 & 4, we get:',
  'Converting the',
  'Similarly,',
  'Quaternions rotate on',
  'Assume that:',
  'Do likewise with v_z .',
  'Look at slide 46!',
]);

/** Candidate title lines of the lecture text, in order, with their line numbers. */
function candidateTitles(text: string): { line: number; title: string }[] {
  const lines = text.split(/\r?\n/).map((l) => l.trim());
  const out: { line: number; title: string }[] = [];
  lines.forEach((title, i) => {
    const afterBlank = i === 0 || lines[i - 1] === '';
    if (title !== '' && afterBlank && title.length <= 40 && /^[A-Z0-9]/.test(title)) {
      out.push({ line: i + 1, title });
    }
  });
  return out;
}

const slideTitles = candidateTitles(lecture).filter((c) => !NOT_TITLES.has(c.title));

const DERIVATION_IDS = [
  'complex-multiplication',
  'complex-conjugation',
  'polar-multiplication',
  'what-about-theta',
  'extending-to-3d',
  'fourth-coordinate',
  'with-quaternions',
  'quaternion-multiplication',
  'vector-multiplication',
  'more-multiplication',
  'norm-and-inverse',
  'lemma-1',
  'lemma-2',
  'lemma-3',
  'lemma-4',
  'lemma-5',
  'theorem',
  'finding-a-basis',
  'action-on-v',
  'action-on-w',
  'interpretation',
  'left-multiplication',
  'right-multiplication',
  'full-action',
  'matrix-to-quaternion',
  'exponential-solution',
  'interpolation-hack',
  'arcball-2d-to-3d',
  'arcball-computing-quaternion',
  'arcball-version',
];

const SCENE_IDS = [
  'gimbal-lock',
  'cardan-orders',
  'keyframe-interpolation',
  'great-circle',
  'complex-plane',
  'three-vs-four',
  'quaternion-calculator',
  'action',
  'q-and-minus-q',
  'quaternion-matrix',
  'interpolation',
  'why-quaternions',
  'arcball',
];

/** Renders TeX as the page does, but stricter: any KaTeX warning fails too. */
function render(tex: string, displayMode: boolean): string {
  return katex.renderToString(tex, {
    displayMode,
    throwOnError: true,
    macros: { ...TEX_MACROS },
    trust: (context) => context.command === '\\htmlClass',
    strict: (code: string) => (code === 'htmlExtension' ? 'ignore' : 'error'),
  });
}

/** The $…$ pieces of a prose string; fails on an unclosed $. */
function inlineTex(text: string): string[] {
  expect(text.includes('\\$'), `no escaped dollars expected: ${text}`).toBe(false);
  const pieces = text.split('$');
  expect(pieces.length % 2, `unbalanced $ in: ${text}`).toBe(1);
  return pieces.filter((_, i) => i % 2 === 1);
}

describe('slide registry (src/lecture/sections.ts)', () => {
  it('finds the lecture’s 50 slides, as the lecture text has them', () => {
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
            `section "${section.id}" lists "${slide}", but the next slide is "${slideTitles[at + 1]?.title}" (line ${slideTitles[at + 1]?.line})`,
          );
        }
      }
    }
    const missing = slideTitles.slice(at + 1).map((s) => `${s.title} (line ${s.line})`);
    expect(missing, 'slides without a section').toEqual([]);
  });

  it('lists at least one slide per section, and shares a slide only between neighbours', () => {
    for (const s of sections) expect(s.slides.length, s.id).toBeGreaterThan(0);
    const owners = new Map<string, number[]>();
    sections.forEach((s, i) =>
      new Set(s.slides).forEach((t) => owners.set(t, [...(owners.get(t) ?? []), i])),
    );
    for (const [title, idx] of owners) {
      if (title === 'Geometric Interpretation') continue; // two different slides of that name
      expect(
        idx.at(-1)! - idx[0]!,
        `"${title}" is split across distant sections`,
      ).toBeLessThanOrEqual(1);
    }
  });

  it('has unique lowercase-kebab ids that clash with no scene or derivation id', () => {
    const ids = sections.map((s) => s.id);
    for (const id of ids) expect(id).toMatch(/^[a-z0-9]+(-[a-z0-9]+)*$/);
    expect(new Set(ids).size).toBe(ids.length);
    for (const id of ids) {
      expect(SCENE_IDS, id).not.toContain(id);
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

  it('uses every scene id exactly once, each in the section of its slides', () => {
    const scenes = sections.flatMap((s) => (s.scene ? [s.scene] : []));
    expect(scenes.map((s) => s.id).sort()).toEqual([...SCENE_IDS].sort());
    for (const scene of scenes) expect(scene.title.trim().length, scene.id).toBeGreaterThan(10);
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

  it('notes every erratum #1–#9 once, in a section that holds the slide ERRATA.md names', () => {
    const rows = [...errataText.matchAll(/^\| (\d+) \| ([^|]+) \|/gm)].map((m) => ({
      number: Number(m[1]),
      slides: m[2]!
        .replace(/\(.*?\)/g, '')
        .split(',')
        .map((t) => t.trim()),
    }));
    expect(rows.map((r) => r.number)).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9]);
    const notes = sections.flatMap((s) => (s.errata ?? []).map((e) => ({ section: s, e })));
    expect(notes.map((n) => n.e.number).sort((a, b) => a - b)).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9]);
    for (const { section, e } of notes) {
      const row = rows.find((r) => r.number === e.number)!;
      expect(
        row.slides.some((t) => section.slides.includes(t)),
        `erratum ${e.number} in ${section.id}`,
      ).toBe(true);
      expect(e.note, `erratum ${e.number}`).toMatch(/^The slide (has|calls) .+; correct is /);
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
      for (const text of [s.title, ...s.prose, ...(s.errata ?? []).map((e) => e.note)]) {
        for (const t of inlineTex(text)) {
          expect(() => render(t, false), where(t)).not.toThrow();
          count++;
        }
      }
      expect(s.formulas.length, where('formulas')).toBeGreaterThan(0);
    }
    expect(count).toBeGreaterThan(200);
  });

  it('puts each written derivation in the section of its slide', async () => {
    // Imported here, so a derivation file in progress fails this test only.
    const { derivations } = await import('../../src/derivations/index');
    for (const d of derivations) {
      expect(DERIVATION_IDS, d.id).toContain(d.id);
      const home = sections.find((s) => s.derivations.includes(d.id));
      expect(home?.slides, `${d.id} (slide "${d.slide}")`).toContain(d.slide);
    }
  });
});
