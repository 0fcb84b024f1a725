// Build-time HTML of one derivation panel. Every step is pre-rendered, both in its correct form and,
// where a slide has a mistake (src/lecture/errata.ts), in the slide's form; the stepper (src/ui/stepper.ts)
// opens the later steps (kept as text until then, see `deferred`) and toggles.
import type { Derivation, Step } from '../derivations/types';
import type { TexRenderer } from '../ui/tex';
import { erratumName } from './errata';
import { deferred, escapeHtml, proseToText, renderInline, slideTitleText } from './html';

/** DOM id (and deep link) of a derivation step: `<derivation id>-<step id>`. */
export function stepDomId(derivationId: string, stepId: string): string {
  return `${derivationId}-${stepId}`;
}

/** A number for an edge case's label: at most 4 decimals, π multiples by name, a real minus sign. */
function edgeNumber(x: number): string {
  const pis: Record<string, number> = {
    π: Math.PI,
    'π/2': Math.PI / 2,
    'π/4': Math.PI / 4,
    '2π': 2 * Math.PI,
  };
  for (const [name, value] of Object.entries(pis)) {
    if (Math.abs(Math.abs(x) - value) < 1e-12) return `${x < 0 ? '−' : ''}${name}`;
  }
  const r = Number(x.toFixed(4));
  const s = String(r === 0 ? 0 : r);
  return s.startsWith('-') ? `−${s.slice(1)}` : s;
}

/** An edge case's short name, as its button shows it: the derivation's ('θ = 0'), else "case 2". */
export function edgeName(d: Derivation, index: number): string {
  return d.edgeNames?.[index] ?? `case ${index + 1}`;
}

/**
 * "θ = 0 (edge case 1: theta = 0, vx = 0, …)": the button's name, starting with the text it shows,
 * then every value it sets.
 */
export function edgeLabel(d: Derivation, index: number): string {
  const edge = d.edges[index] ?? {};
  const values = d.inputs
    .filter((input) => input.name in edge)
    .map((input) => `${input.name} = ${edgeNumber(edge[input.name])}`)
    .join(', ');
  return `${edgeName(d, index)} (edge case ${index + 1}${values ? `: ${values}` : ''})`;
}

function renderInputs(d: Derivation, tex: TexRenderer): string {
  if (d.inputs.length === 0) return '';
  const fields = d.inputs
    .map((input) => {
      const id = `${d.id}--input-${input.name}`;
      const messageId = `${id}-message`;
      return (
        `<span class="input-field"><label for="${escapeHtml(id)}">${tex(input.tex, false)}` +
        `<span class="visually-hidden"> (${escapeHtml(input.name)})</span></label>` +
        `<input type="text" id="${escapeHtml(id)}" name="${escapeHtml(input.name)}"` +
        ` data-min="${input.min}" data-max="${input.max}" inputmode="decimal" autocomplete="off" spellcheck="false"` +
        ` aria-describedby="${escapeHtml(messageId)}">` +
        `<span class="input-message" id="${escapeHtml(messageId)}" aria-live="polite"></span></span>`
      );
    })
    .join('');
  const edges = d.edges
    .map((_edge, i) => {
      const label = escapeHtml(edgeLabel(d, i));
      return (
        `<button type="button" class="button-quiet button-small" data-action="edge" data-edge="${i}" ` +
        `aria-label="${label}" title="${label}">${escapeHtml(edgeName(d, i))}</button>`
      );
    })
    .join('');
  const edgeGroup = edges
    ? `<span class="edge-values" role="group" aria-labelledby="${escapeHtml(d.id)}--edges">` +
      `<span id="${escapeHtml(d.id)}--edges" title="Values the slide assumes away">Edge cases:</span> ${edges}</span>`
    : '';
  return (
    `<fieldset class="inputs"><legend>Try it with numbers</legend>` +
    `<div class="input-fields">${fields}</div>` +
    `<p class="inputs-note" aria-live="polite" hidden></p>` +
    `<div class="input-actions"><button type="button" data-action="new-values">New values</button>${edgeGroup}</div>` +
    `</fieldset>`
  );
}

/** The step's reason; where the slide reasons differently, its reason too, shown with the slide's line. */
function renderWhy(step: Step, tex: TexRenderer): string {
  const why = `<span class="why"${step.erratum?.why ? ' data-version="correct"' : ''}>${renderInline(step.why, tex)}</span>`;
  const slideWhy = step.erratum?.why;
  return slideWhy
    ? `${why}<span class="why" data-version="slide" hidden>${renderInline(slideWhy, tex)}</span>`
    : why;
}

function renderStep(d: Derivation, step: Step, index: number, tex: TexRenderer): string {
  const id = stepDomId(d.id, step.id);
  const parts = [
    `<div class="step-head"><span class="step-number">Step ${index + 1}</span>${renderWhy(step, tex)}</div>`,
    `<div class="step-tex" data-version="correct">${tex(step.tex, true)}</div>`,
  ];
  if (step.erratum) {
    const e = step.erratum;
    parts.push(
      `<div class="step-tex step-tex-slide" data-version="slide" hidden>${tex(e.slideTex, true)}</div>`,
      `<aside class="erratum" aria-label="${erratumName(e.number)}"><p><strong>${erratumName(e.number)}.</strong> ` +
        `${renderInline(e.note, tex)}</p>` +
        `<button type="button" class="button-quiet" data-action="slide-version" aria-pressed="false">` +
        `Show the slide’s version</button></aside>`,
    );
  }
  if (step.assumes) {
    parts.push(`<span class="assumption-tex" hidden>${tex(step.assumes.tex, false)}</span>`);
  }
  parts.push(`<p class="check" data-check></p>`);
  const body = parts.join('');
  // The first step is shown on load; the others wait until the reader steps to them.
  const attributes = `id="${escapeHtml(id)}" data-step="${escapeHtml(step.id)}" data-index="${index}"`;
  return index === 0
    ? `<li class="step" ${attributes}>${body}</li>`
    : `<li class="step" ${attributes} data-deferred>${deferred(body)}</li>`;
}

/** The panel of derivation d: title, inputs, every step (correct and slide versions), and the controls. */
export function renderDerivation(d: Derivation, tex: TexRenderer): string {
  const titleId = `${d.id}--title`;
  const steps = d.steps.map((step, i) => renderStep(d, step, i, tex)).join('');
  return (
    `<section class="derivation" id="${escapeHtml(d.id)}" data-derivation="${escapeHtml(d.id)}" ` +
    `aria-labelledby="${escapeHtml(titleId)}">` +
    `<header class="derivation-head"><h4 id="${escapeHtml(titleId)}">${renderInline(d.title, tex)}</h4>` +
    `<p class="from-slide">From the slide “${escapeHtml(slideTitleText(d.slide))}”</p></header>` +
    renderInputs(d, tex) +
    `<ol class="steps" aria-label="Steps of ${escapeHtml(proseToText(d.title))}">${steps}</ol>` +
    `<div class="stepper-controls" role="group" aria-label="Step through ${escapeHtml(proseToText(d.title))}" hidden>` +
    `<button type="button" data-action="prev">Previous</button>` +
    `<button type="button" data-action="next">Next</button>` +
    `<button type="button" data-action="all">Show all</button>` +
    `<button type="button" data-action="reset">Reset</button>` +
    `<span class="step-status" aria-live="polite"></span></div>` +
    `</section>`
  );
}
