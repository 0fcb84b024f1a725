// Build-time HTML of the page's Errata section: for a lecturer fixing the slides, every erratum with
// its slide, what the slide has and what is correct, and links to the derivation steps where the
// slide's version fails its check. Also the short note each erratum gets in its own section.
import type { Derivation } from '../derivations/types';
import type { TexRenderer } from '../ui/tex';
import {
  erratumDomId,
  erratumName,
  erratumNote,
  sectionNoting,
  stepsShowing,
  type ErratumStep,
  type SlideErratum,
} from './errata';
import { escapeHtml, renderInline, slideTitleText } from './html';
import { renderEmbed } from './render-embed';
import { stepDomId } from './render-derivation';
import type { Section } from './types';

/** The id of the Errata section: its deep link (#errata) and its embed id (?embed=errata). */
export const ERRATA_SECTION_ID = 'errata';

/** The section's title, as the contents and the embed snippet name it. */
export const ERRATA_SECTION_TITLE = 'Errata';

/** The note of erratum e inside its section: "Erratum n. The slide has …; correct is …". */
export function renderErratumNote(e: SlideErratum, tex: TexRenderer): string {
  const name = erratumName(e.number);
  return (
    `<aside class="erratum" aria-label="${name}"><p><strong>${name}.</strong> ` +
    `${renderInline(erratumNote(e), tex)}</p></aside>`
  );
}

/** One derivation's steps that show the erratum: "Lemma 1: …: step 4 (at its edge cases)". */
function stepLinks(steps: readonly ErratumStep[], tex: TexRenderer): string {
  const { derivation } = steps[0]!;
  const links = steps
    .map(({ step, index }) => {
      const where = step.erratum?.failsAt === 'edges' ? ' (at its edge cases)' : '';
      const href = escapeHtml(stepDomId(derivation.id, step.id));
      return `<a href="#${href}" data-erratum-step>step ${index + 1}</a>${where}`;
    })
    .join(', ');
  return `<li>${renderInline(derivation.title, tex)}: ${links}</li>`;
}

/** The steps, grouped by derivation, in page order. */
function byDerivation(steps: readonly ErratumStep[]): ErratumStep[][] {
  const groups = new Map<string, ErratumStep[]>();
  for (const s of steps) groups.set(s.derivation.id, [...(groups.get(s.derivation.id) ?? []), s]);
  return [...groups.values()];
}

function renderItem(
  e: SlideErratum,
  sections: readonly Section[],
  derivations: readonly Derivation[],
  tex: TexRenderer,
): string {
  const id = erratumDomId(e.number);
  const slides = e.slides.map((s) => `“${escapeHtml(slideTitleText(s))}”`).join(' and ');
  const home = sectionNoting(e, sections);
  const steps = byDerivation(stepsShowing(e.number, derivations))
    .map((group) => stepLinks(group, tex))
    .join('');
  return (
    `<li class="errata-item" id="${id}" data-erratum="${e.number}" aria-labelledby="${id}--title">` +
    `<h3 id="${id}--title"><span class="errata-number">${erratumName(e.number)}</span> ` +
    `<span class="errata-slide">Slide ${slides}</span></h3>` +
    `<dl class="errata-facts">` +
    `<div class="errata-has"><dt>The slide has</dt><dd>${renderInline(e.has, tex)}</dd></div>` +
    `<div class="errata-correct"><dt>Correct is</dt><dd>${renderInline(e.correct, tex)}</dd></div>` +
    `</dl>` +
    (steps
      ? `<div class="errata-steps"><p>Watch the slide’s version fail (press “Show the slide’s version” there):</p><ul>${steps}</ul></div>`
      : '') +
    (home
      ? `<p class="errata-home">On the page: <a href="#${escapeHtml(home.id)}">${renderInline(home.title, tex)}</a></p>`
      : '') +
    `</li>`
  );
}

/** The Errata section: all errata in order, each with its slide, the slide's and the correct version, and its steps. */
export function renderErrataSection(
  errata: readonly SlideErratum[],
  sections: readonly Section[],
  derivations: readonly Derivation[],
  tex: TexRenderer,
): string {
  const id = ERRATA_SECTION_ID;
  const items = errata.map((e) => renderItem(e, sections, derivations, tex)).join('');
  return (
    `<section class="errata-section" id="${id}" data-appendix="${id}" aria-labelledby="${id}--title">` +
    `<h2 id="${id}--title">${ERRATA_SECTION_TITLE}</h2>` +
    `<p class="errata-intro">The places where the lecture’s slides are wrong or incomplete, ${errata.length} in all. ` +
    `This page shows the correct mathematics; each step linked below also keeps the slide’s version, ` +
    `so you can watch its numbers fail.</p>` +
    `<ol class="errata-list">${items}</ol>` +
    renderEmbed(id, ERRATA_SECTION_TITLE) +
    `</section>`
  );
}
