// Build-time HTML of the lessons (src/lessons): a checkpoint opening its scene's section, the exercises
// of a section, and the self-test that ends each part. Every choice's feedback and every reveal is
// typeset here and deferred (src/lecture/html.ts `deferred`: kept as text until first shown, so
// the page's DOM grows only by the questions); src/ui/lessons shows them. The markup contract other code relies on:
//   [data-predict="<id>"]   a checkpoint (id `predict-<id>`); [data-quiz="<part>"] a self-test
//   (id `quiz-<part>`); [data-choice="<n>"] its numbered choices, [data-correct] the right one.
import type { Derivation } from '../derivations/types';
import {
  checkpointDomId,
  exerciseAt,
  exerciseDomId,
  exerciseKind,
  FIRST_SEED,
  selfTestDomId,
} from '../lessons/index';
import type {
  Checkpoint,
  ChoiceQuestion,
  ExerciseInstance,
  ExerciseKind,
  ProofRef,
  SelfTest,
} from '../lessons/types';
import type { TexRenderer } from '../ui/tex';
import { deferred, escapeHtml, proseToText, renderInline, slideTitleText } from './html';
import { stepDomId } from './render-derivation';
import type { Section } from './types';

/** What proof links are resolved against. */
export interface LessonContext {
  readonly derivations: ReadonlyMap<string, Derivation>;
  readonly sections: readonly Section[];
  readonly tex: TexRenderer;
}

/** The link to where an answer is shown: "Step 9 of “Interpretation”", or the section's title. Unknown targets fail the build. */
export function proofLink(ref: ProofRef, context: LessonContext): { href: string; label: string } {
  if ('section' in ref) {
    const section = context.sections.find((s) => s.id === ref.section);
    if (!section) throw new Error(`A lesson points to the unknown section "${ref.section}"`);
    return {
      href: `#${section.id}`,
      label: `the section “${renderInline(section.title, context.tex)}”`,
    };
  }
  const d = context.derivations.get(ref.derivation);
  const index = d?.steps.findIndex((s) => s.id === ref.step) ?? -1;
  if (!d || index < 0)
    throw new Error(`A lesson points to the unknown step "${ref.derivation}-${ref.step}"`);
  return {
    href: `#${stepDomId(d.id, ref.step)}`,
    label: `step ${index + 1} of “${renderInline(d.title, context.tex)}” (slide “${escapeHtml(slideTitleText(d.slide))}”)`,
  };
}

function renderProof(ref: ProofRef, lead: string, context: LessonContext, hidden = false): string {
  const { href, label } = proofLink(ref, context);
  return `<p class="lesson-proof"${hidden ? ' hidden' : ''}>${lead} <a href="${escapeHtml(href)}">${label}</a></p>`;
}

/** A question with numbered radio choices; each choice's feedback is typeset and hidden beneath it. */
export function renderChoices(q: ChoiceQuestion, tex: TexRenderer, number?: number): string {
  if (q.choices.filter((c) => c.correct).length !== 1)
    throw new Error(`Question "${q.id}" needs exactly one right choice`);
  const choices = q.choices
    .map((c, i) => {
      const n = i + 1;
      const id = `${q.id}--choice-${n}`;
      const marks = `${c.correct ? ' data-correct' : ''}${c.mistake ? ` data-mistake="${c.mistake}"` : ''}`;
      return (
        `<li class="choice" data-choice="${n}"${marks}>` +
        // The name in plain text: KaTeX's MathML alone gives a choice like "$k$" no accessible name.
        `<input type="radio" id="${escapeHtml(id)}" name="${escapeHtml(q.id)}" value="${n}" aria-label="${escapeHtml(`${n}: ${proseToText(c.text)}`)}">` +
        `<label for="${escapeHtml(id)}"><span class="choice-number" aria-hidden="true">${n}</span>${renderInline(c.text, tex)}</label>` +
        `<p class="choice-feedback" hidden data-deferred>${deferred(`<strong class="verdict"></strong> ${renderInline(c.feedback, tex)}`)}</p></li>`
      );
    })
    .join('');
  return (
    `<fieldset class="choice-question" data-question="${escapeHtml(q.id)}">` +
    `<legend>${itemNumber(number)}${renderInline(q.question, tex)}</legend><ol class="choices">${choices}</ol></fieldset>`
  );
}

/** A self-test item's number before its question ("3."), or nothing outside a self-test. */
const itemNumber = (number?: number): string =>
  number === undefined ? '' : `<span class="item-number">${number}.</span> `;

/** The text of a numeric answer's tolerance: "to within ±0.01" or "to within ±0.5°". */
export function toleranceText(e: ExerciseInstance): string {
  return `to within ±${e.tolerance}${e.angle ? '°' : ''}`;
}

/** A numeric question: the given numbers, what to type, the field, and room for the verdict. */
export function renderNumeric(
  domId: string,
  kind: ExerciseKind,
  seed: number,
  number?: number,
): string {
  const e = exerciseAt(kind, seed);
  const input = `${domId}--answer`;
  const feedback = `${domId}--feedback`;
  return (
    `<div class="numeric-question" data-numeric="${escapeHtml(kind.id)}" data-seed="${seed}">` +
    `<p>${itemNumber(number)}<span class="given">${escapeHtml(e.given)}</span></p>` +
    `<p class="answer-line"><label for="${input}">Type <span class="ask">${escapeHtml(e.ask)}</span>, ` +
    `<span class="tolerance">${toleranceText(e)}</span>, ${e.size > 1 ? 'separated by commas' : 'as a number'}:</label>` +
    `<input type="text" id="${input}" autocomplete="off" spellcheck="false" aria-describedby="${feedback}"></p>` +
    `<p class="answer-feedback" id="${feedback}" aria-live="polite"></p>` +
    `<p class="worked" hidden><strong>Worked answer:</strong> <span class="worked-text">${escapeHtml(e.worked)}</span></p></div>`
  );
}

/** A checkpoint: the question first, then Check or Skip; the reveal, its try-it and its proof wait hidden. */
export function renderCheckpoint(c: Checkpoint, context: LessonContext): string {
  const id = checkpointDomId(c.id);
  const tex = context.tex;
  return (
    `<aside class="checkpoint lesson" id="${id}" data-predict="${escapeHtml(c.id)}" aria-labelledby="${id}--title">` +
    `<h4 class="lesson-title" id="${id}--title"><span class="lesson-kind">Predict</span> first, then read on and try it in the scene</h4>` +
    renderChoices(c, tex) +
    `<div class="lesson-actions"><button type="button" data-action="check">Check my prediction</button>` +
    `<button type="button" class="button-quiet" data-action="reveal">Skip: show the answer</button></div>` +
    `<p class="lesson-status" role="status" aria-live="polite"></p>` +
    `<div class="checkpoint-reveal" data-reveal hidden><div data-deferred>` +
    deferred(
      `<p>${renderInline(c.reveal, tex)}</p>` +
        `<p class="try-it"><strong>See it:</strong> ${escapeHtml(c.tryIt)}</p>` +
        renderProof(c.proof, 'Why:', context),
    ) +
    `</div><button type="button" class="button-quiet" data-action="again">Answer again</button></div>` +
    `</aside>`
  );
}

/** An exercise block: its numbers at the build's seed, Check, New numbers and the hint. */
export function renderExercise(kind: ExerciseKind, context: LessonContext): string {
  const id = exerciseDomId(kind.id);
  return (
    `<section class="exercise lesson" id="${id}" data-exercise="${escapeHtml(kind.id)}" aria-labelledby="${id}--title">` +
    `<h4 class="lesson-title" id="${id}--title"><span class="lesson-kind">Exercise</span> ${escapeHtml(kind.title)}</h4>` +
    renderNumeric(id, kind, FIRST_SEED) +
    `<div class="lesson-actions"><button type="button" data-action="check">Check</button>` +
    `<button type="button" class="button-quiet" data-action="new-numbers">New numbers</button></div>` +
    renderProof(kind.hint, 'Hint:', context) +
    `</section>`
  );
}

/** A part's self-test: its items, the score and Reset. Answers are kept in this browser only. */
export function renderSelfTest(test: SelfTest, context: LessonContext): string {
  const id = selfTestDomId(test.part);
  const items = test.items
    .map((item, i) => {
      const body =
        item.kind === 'choice'
          ? renderChoices(item, context.tex, i + 1) +
            `<p class="not-answered" hidden>Not answered: the answer is marked above.</p>` +
            renderProof(item.proof, 'Shown in', context, true)
          : renderNumeric(`${id}-${item.id}`, exerciseKind(item.exercise), item.seed, i + 1) +
            renderProof(exerciseKind(item.exercise).hint, 'Shown in', context, true);
      return `<li class="quiz-item" data-item="${escapeHtml(item.id)}" data-kind="${item.kind}">${body}</li>`;
    })
    .join('');
  return (
    `<section class="self-test lesson" id="${id}" data-quiz="${escapeHtml(test.part)}" aria-labelledby="${id}--title">` +
    `<h3 class="lesson-title" id="${id}--title">${escapeHtml(test.title)}</h3>` +
    `<p class="quiz-about">${test.items.length} questions. Answer them all, then check: every answer is explained. ` +
    `Your answers are kept in this browser only.</p>` +
    `<ol class="quiz-items">${items}</ol>` +
    `<div class="lesson-actions"><button type="button" data-action="score">Check my answers</button>` +
    `<button type="button" class="button-quiet" data-action="reset">Reset my answers</button></div>` +
    `<p class="quiz-score lesson-status" role="status" aria-live="polite"></p>` +
    `</section>`
  );
}
