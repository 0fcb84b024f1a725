// The lecture page as one HTML string, rendered at build time by the Vite plugin in vite.config.ts:
// a pure function of the slide registry, the derivations and a `tex → html` function.
import type { Derivation } from '../derivations/types';
import type { TexRenderer } from '../ui/tex';
import type { Part, Section } from './types';
import { sectionNoting, type SlideErratum } from './errata';
import { escapeHtml, renderDisplay, renderInline, slideTitleText } from './html';
import { renderDerivation } from './render-derivation';
import { renderEmbed } from './render-embed';
import { sceneFrames } from '../scenes/index';
import type { SceneFrameSpec } from '../host/scene-types';
import {
  renderCheckpoint,
  renderExercise,
  renderSelfTest,
  type LessonContext,
} from './render-lessons';
import type { Checkpoint, ExerciseKind, SelfTest } from '../lessons/types';
import {
  ERRATA_SECTION_ID,
  ERRATA_SECTION_TITLE,
  renderErrataSection,
  renderErratumNote,
} from './render-errata';

/** Everything the page is made of. */
export interface PageInput {
  readonly parts: readonly Part[];
  readonly sections: readonly Section[];
  readonly derivations: readonly Derivation[];
  readonly errata: readonly SlideErratum[];
  readonly tex: TexRenderer;
  /** The checkpoints, exercises and self-tests (src/lessons); none when absent. */
  readonly lessons?: Lessons;
}

/** The lessons the page carries (src/lessons/index.ts). */
export interface Lessons {
  readonly checkpoints: readonly Checkpoint[];
  readonly exercises: readonly ExerciseKind[];
  readonly selfTests: readonly SelfTest[];
}

const NO_LESSONS: Lessons = { checkpoints: [], exercises: [], selfTests: [] };

/** DOM id of a scene frame: `scene-<scene id>`. */
export function sceneDomId(sceneId: string): string {
  return `scene-${sceneId}`;
}

function renderToc(parts: readonly Part[], sections: readonly Section[], tex: TexRenderer): string {
  const items = parts
    .map((part) => {
      const links = sections
        .filter((s) => s.part === part.id)
        .map((s) => `<li><a href="#${escapeHtml(s.id)}">${renderInline(s.title, tex)}</a></li>`)
        .join('');
      return `<li><a href="#part-${escapeHtml(part.id)}">${escapeHtml(part.title)}</a><ol>${links}</ol></li>`;
    })
    .join('');
  const errata = `<li><a href="#${ERRATA_SECTION_ID}">${ERRATA_SECTION_TITLE}</a></li>`;
  // A <details>, folded as built so the lecture comes first and opening it never moves the page
  // (ui/contents.ts opens it beside the lecture, on wide screens, and shows the link back to it on
  // narrow ones once it has scrolled away).
  return (
    `<nav class="toc" id="contents" aria-labelledby="contents-title"><details class="toc-details">` +
    `<summary><h2 id="contents-title">Contents</h2></summary><ol>${items}${errata}</ol></details></nav>` +
    `<a class="to-contents" href="#contents" hidden><span aria-hidden="true">↑</span>Contents</a>`
  );
}

function renderSceneFrame(section: Section, seen: Set<string>): string {
  const scene = section.scene;
  if (!scene) return '';
  const first = !seen.has(scene.id);
  seen.add(scene.id);
  const id = first ? sceneDomId(scene.id) : `${sceneDomId(scene.id)}--${section.id}`;
  const title = escapeHtml(scene.title);
  const spec = sceneFrames[scene.id];
  return (
    `<figure class="scene-frame" id="${escapeHtml(id)}" data-scene="${escapeHtml(scene.id)}" data-title="${title}"` +
    ` data-scene-kind="${spec.kind}" data-scene-layout="${spec.layout}" style="${reserveStyle(spec)}">` +
    `<figcaption>Scene: ${title}</figcaption>` +
    // The host's own boxes, laid out already, so the frame has its mounted size before the scene
    // loads; the picture's box holds the scene's description until then (and in print).
    `<div class="scene-body"><div class="scene-viewport">` +
    `<p class="scene-placeholder scene-about">${escapeHtml(scene.about)}</p></div>` +
    `<div class="scene-controls"></div></div>` +
    `</figure>`
  );
}

/** The frame's reserved heights as the custom properties scenes.css sizes it by. */
function reserveStyle(spec: SceneFrameSpec): string {
  const { wide, narrow } = spec.reserve;
  const props: [string, number | undefined][] = [
    ['--controls-wide', wide.controls],
    ['--controls-narrow', narrow.controls],
    ['--picture-wide', wide.picture],
    ['--picture-narrow', narrow.picture],
  ];
  return props
    .filter((p): p is [string, number] => p[1] !== undefined)
    .map(([name, px]) => `${name}:${px}px`)
    .join(';');
}

/** What inside a section embeds alone: its scene and its derivation panels. */
function embeddableParts(section: Section): string[] {
  return [
    ...(section.scene ? [`scene <code>${escapeHtml(section.scene.id)}</code>`] : []),
    ...section.derivations.map((d) => `derivation <code>${escapeHtml(d)}</code>`),
  ];
}

function renderSection(
  section: Section,
  byId: ReadonlyMap<string, Derivation>,
  notes: readonly SlideErratum[],
  seenScenes: Set<string>,
  lessons: Lessons,
  context: LessonContext,
): string {
  const tex = context.tex;
  const firstFrame = section.scene !== undefined && !seenScenes.has(section.scene.id);
  const checkpoints = firstFrame
    ? lessons.checkpoints
        .filter((c) => c.scene === section.scene?.id)
        .map((c) => renderCheckpoint(c, context))
        .join('')
    : '';
  const id = escapeHtml(section.id);
  const prose = section.prose.map((p) => `<p>${renderInline(p, tex)}</p>`).join('');
  // The deck's slide (presenter mode) shows the key formula alone, under the lead sentence.
  const key = section.deck.formula ?? 0;
  const formulas = section.formulas
    .map((f, i) => renderDisplay(f, tex, i === key ? 'formula key-formula' : 'formula'))
    .join('');
  const lead = `<p class="slide-lead">${renderInline(section.deck.lead, tex)}</p>`;
  const start = section.deck.sceneStart
    ? ` data-scene-start="${escapeHtml(JSON.stringify(section.deck.sceneStart))}"`
    : '';
  const errata = notes.map((e) => renderErratumNote(e, tex)).join('');
  const panels = section.derivations
    .map((dId) => {
      const d = byId.get(dId);
      // An unknown id fails the build: the page never shows a placeholder for a missing panel.
      if (!d) throw new Error(`Section "${section.id}" names the unknown derivation "${dId}"`);
      return renderDerivation(d, tex);
    })
    .join('');
  // Slide titles are kept exactly as in the lecture text ("Action on \vec{v}"); shown as plain text.
  const slides = section.slides.map((s) => `“${escapeHtml(slideTitleText(s))}”`).join(', ');
  return (
    `<section class="lecture-section" id="${id}" data-section="${id}"${start} aria-labelledby="${id}--title">` +
    `<header class="section-head"><h3 id="${id}--title">${renderInline(section.title, tex)}</h3>` +
    `<p class="slides">Slides: ${slides}</p></header>` +
    // The checkpoint comes first, before the prose and the scene: the reader predicts, then reads
    // and tries it (Crouch et al. 2004: predicting first is what makes a demonstration teach).
    checkpoints +
    // The slide's lead: shown in presenter mode only (the article has the prose).
    lead +
    // The picture leads: the scene comes right after the question, and the prose that explains
    // it follows (issue 16: a section's scene within about 120 words of its title).
    renderSceneFrame(section, seenScenes) +
    `<div class="prose">${prose}</div>` +
    (formulas ? `<div class="formulas">${formulas}</div>` : '') +
    errata +
    panels +
    lessons.exercises
      .filter((k) => k.section === section.id)
      .map((k) => renderExercise(k, context))
      .join('') +
    renderEmbed(section.id, section.title, embeddableParts(section)) +
    `</section>`
  );
}

/** The page body: header with the agenda and the Present button, contents, the three parts, the errata, footer. */
export function renderPage(input: PageInput): string {
  const { parts, sections, derivations, errata, tex } = input;
  const lessons = input.lessons ?? NO_LESSONS;
  const byId = new Map(derivations.map((d) => [d.id, d]));
  const context: LessonContext = { derivations: byId, sections, tex };
  const notesOf = (s: Section) => errata.filter((e) => sectionNoting(e, sections) === s);
  const seenScenes = new Set<string>();
  const agenda = parts
    .map((p) => `<li><a href="#part-${escapeHtml(p.id)}">${escapeHtml(p.title)}</a></li>`)
    .join('');
  const body = parts
    .map((part) => {
      const inner = sections
        .filter((s) => s.part === part.id)
        .map((s) => renderSection(s, byId, notesOf(s), seenScenes, lessons, context))
        .join('');
      const selfTests = lessons.selfTests
        .filter((t) => t.part === part.id)
        .map((t) => renderSelfTest(t, context))
        .join('');
      return (
        `<section class="part" id="part-${escapeHtml(part.id)}" aria-labelledby="part-${escapeHtml(part.id)}--title">` +
        `<h2 id="part-${escapeHtml(part.id)}--title">${escapeHtml(part.title)}</h2>${inner}${selfTests}</section>`
      );
    })
    .join('');
  return (
    `<a class="skip-link" href="#app">Skip to the lecture</a>` +
    `<header class="site-header"><div class="site-header-inner">` +
    `<h1>Quaternions, interactively</h1>` +
    `<p class="subtitle">Lecture 03: Quaternions, as an explainer you can step through and check with numbers.</p>` +
    `<h2 class="agenda-title">Agenda</h2><ol class="agenda">${agenda}</ol>` +
    `<button type="button" class="present-button" data-action="present" hidden>Present (P)</button>` +
    `</div></header>` +
    `<div class="layout">${renderToc(parts, sections, tex)}<main id="app" tabindex="-1">${body}${renderErrataSection(errata, sections, derivations, tex)}</main></div>` +
    `<footer class="site-footer"><p>From the lecture “03: Quaternions” by Dr. Hamish Carr and Dr. Rafael Kuffner dos Anjos. ` +
    `Where the slides have a mistake, this page shows the correct mathematics with a note.</p></footer>`
  );
}
