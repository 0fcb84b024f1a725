// The derivation stepper: enhances one pre-rendered [data-derivation] panel with Next, Previous,
// Show all, Reset, the keyboard (→, ← and space), the step number and live numeric checks.
import { drawInputs, seededRandom } from '../derivations/random';
import { openDeferred } from './deferred';
import type { Derivation, Inputs } from '../derivations/types';
import { checkStep } from './checks';
import { parseInput } from '../widgets/numbers';
import { describeNormalization } from './normalization';
import * as S from './stepper-state';

/**
 * One side of a matrix check, drawn as the matrix ("Rot. Matrix to Quaternion" prints 16 entries a
 * side): `cells` by rows; an entry with a name in `differs` (a₁₂ …) is marked.
 */
function matrixHtml(size: number, cells: readonly string[], differs: readonly string[]): string {
  // Read aloud, entries are separated by commas and rows by semicolons (the grid shows neither).
  const gap = (i: number): string =>
    i === cells.length - 1
      ? ''
      : `<span class="visually-hidden">${(i + 1) % size ? ', ' : '; '}</span>`;
  const cell = (text: string, i: number): string =>
    differs[i]
      ? `<span class="differs" title="${differs[i]} differs">${text}${gap(i)}</span>`
      : `<span>${text}${gap(i)}</span>`;
  return (
    `<span class="visually-hidden">the ${size}×${size} matrix, by rows: </span>` +
    `<span class="check-matrix" data-size="${size}">${cells.map(cell).join('')}</span>`
  );
}

/** A live panel, as main.ts, deep links and presenter mode drive it. */
export interface Stepper {
  readonly id: string;
  readonly element: HTMLElement;
  readonly stepIds: readonly string[];
  state(): S.StepperState;
  /** Shows step `index` (clamped); `fromUser` makes the URL follow. */
  show(index: number, fromUser?: boolean): void;
  /** Puts every step's content in the page, shown or not (print shows every step). */
  openAll(): void;
  dispose(): void;
}

/** What the panel needs from the page. */
export interface StepperOptions {
  /** Called after a step change the reader made (the URL follows it). */
  onUserStep?: (stepper: Stepper, stepId: string) => void;
  /** True while presenter mode owns the arrow keys. */
  keysTakenElsewhere?: () => boolean;
  /** Called when a later step's content enters the page (its formulas can now be watched). */
  onOpen?: (step: HTMLElement) => void;
}

/** A stable seed per derivation id, so the first values are the same on every load. */
export function seedFor(id: string): number {
  let h = 2166136261;
  for (let i = 0; i < id.length; i++) h = Math.imul(h ^ id.charCodeAt(i), 16777619);
  return h >>> 0;
}

function fieldText(x: number): string {
  return String(Number(x.toFixed(4)));
}

/** Enhances `panel` (rendered by src/lecture/render-derivation.ts) for derivation `d`. */
export function createStepper(
  panel: HTMLElement,
  d: Derivation,
  options: StepperOptions = {},
): Stepper {
  const steps = Array.from(panel.querySelectorAll<HTMLLIElement>('li.step'));
  const controls = panel.querySelector<HTMLElement>('.stepper-controls');
  const status = panel.querySelector<HTMLElement>('.step-status');
  const fields = Array.from(panel.querySelectorAll<HTMLInputElement>('.inputs input'));
  const slideVersion = new Set<number>();
  let state = S.initialStepper(steps.length);
  let values: Inputs = drawInputs(d, seededRandom(seedFor(d.id)));
  const abort = new AbortController();
  const listen = { signal: abort.signal };

  const button = (action: string): HTMLButtonElement | null =>
    panel.querySelector<HTMLButtonElement>(`.stepper-controls [data-action="${action}"]`);

  /**
   * A later step arrives as the text of its `<noscript>` (src/lecture/render-derivation.ts); the
   * first time it is needed, that text becomes the step's content, and its check is computed.
   */
  function open(i: number): void {
    const li = steps[i];
    if (!li || !openDeferred(li)) return;
    renderCheck(i);
    options.onOpen?.(li);
  }

  function renderSteps(): void {
    steps.forEach((li, i) => {
      const shown = S.isShown(state, i);
      if (shown) open(i);
      // Only a step the reader reveals fades in (never on load, never under reduced motion: see CSS).
      li.classList.toggle('just-shown', shown && li.hidden && panel.classList.contains('enhanced'));
      li.hidden = !shown;
      li.classList.toggle('current', i === state.current);
      if (i === state.current) li.setAttribute('aria-current', 'step');
      else li.removeAttribute('aria-current');
    });
    if (status) status.textContent = S.statusText(state);
    button('prev')?.setAttribute('aria-disabled', String(S.atStart(state)));
    button('next')?.setAttribute('aria-disabled', String(S.atEnd(state)));
    const all = button('all');
    all?.setAttribute('aria-disabled', String(S.atEnd(state)));
    // At the end the button says so, rather than only greying out (which reads as broken).
    if (all) all.textContent = S.atEnd(state) ? 'All shown' : 'Show all';
  }

  function renderCheck(i: number): void {
    const li = steps[i];
    const out = li.querySelector<HTMLElement>('[data-check]');
    const step = d.steps[i];
    if (!out || !step) return;
    const slide = slideVersion.has(i);
    const result = checkStep(step, values, slide, d.components);
    const who = slide ? 'The slide’s version' : 'This step';
    out.className = `check check-${result.status}`;
    if (result.status === 'assumption') {
      const tex = li.querySelector('.assumption-tex')?.innerHTML ?? '';
      out.innerHTML = `<span class="check-mark" aria-hidden="true">–</span> Not checked here: the step assumes ${tex}, which does not hold at these values.`;
    } else if (result.status === 'error') {
      out.textContent = `Cannot evaluate at these values: ${result.message}`;
    } else {
      const mod = step.compare === 'angle' ? ' (mod 2π)' : '';
      const ok = result.status === 'equal';
      const m = result.matrix;
      const [leftName, rightName] = result.sides; // "r₃", "√(a₃² + b₃²)", …
      const side = (text: string, cells: readonly string[] | undefined): string =>
        m && cells ? matrixHtml(m.size, cells, m.differs) : text;
      // One sentence: "r₃ = 4.7698 and r₁r₂ = 4.7698", or "… = 0.5000, but … = −0.5000 — …".
      const order = result.order ? ` <span class="check-order">${result.order}</span>` : '';
      out.innerHTML =
        `<span class="check-mark" aria-hidden="true">${ok ? '✓' : '✗'}</span> ` +
        `<span class="visually-hidden">${ok ? 'Check passes:' : 'Check fails:'} </span>` +
        `<span class="check-side">${leftName}${order} =&nbsp;<output class="lhs">${side(result.lhs, m?.lhs)}</output></span>` +
        `${ok ? ' and ' : ', but '}` +
        `<span class="check-side">${rightName} =&nbsp;<output class="rhs">${side(result.rhs, m?.rhs)}</output>${mod}</span>` +
        (ok ? '' : ` — ${who.toLowerCase()} fails its check${result.where}`);
    }
  }

  /** The checks of the steps in the page (a step still deferred gets its check when it opens). */
  function renderChecks(): void {
    steps.forEach((_li, i) => renderCheck(i));
  }

  function writeFields(): void {
    for (const f of fields) if (f.name in values) f.value = fieldText(values[f.name]);
  }

  const note = panel.querySelector<HTMLElement>('.inputs-note');
  const messageOf = (f: HTMLInputElement): HTMLElement | null =>
    panel.querySelector<HTMLElement>(`#${CSS.escape(`${f.id}-message`)}`);

  /** Shows (or clears) the panel's line under the inputs. */
  function setNote(text: string): void {
    if (!note) return;
    note.textContent = text;
    note.hidden = text === '';
  }

  /**
   * Reads every box. A box that holds no usable number gets its message and keeps its text; the
   * checks then keep the last good values, and the panel says so. When the derivation's
   * normalization changes the reader's values, the panel says how.
   */
  function readFields(): Inputs | null {
    const raw: Record<string, number> = { ...values };
    let bad = 0;
    for (const f of fields) {
      const parsed = parseInput(f.value);
      const message = messageOf(f);
      if (parsed.ok) {
        raw[f.name] = parsed.value;
        f.removeAttribute('aria-invalid');
        if (message) message.textContent = '';
      } else {
        bad++;
        f.setAttribute('aria-invalid', 'true');
        if (message) message.textContent = parsed.message;
      }
    }
    if (bad > 0) {
      setNote(
        `The checks below still use the last good values (${bad === 1 ? 'one box needs' : `${bad} boxes need`} a usable number; see the message under it).`,
      );
      return null;
    }
    const used = d.normalizeInputs ? d.normalizeInputs(raw) : raw;
    setNote(
      describeNormalization(
        raw,
        used,
        fields.map((f) => f.name),
      ),
    );
    return used;
  }

  /** After New values or an edge case: every box holds a good value again. */
  function clearMessages(): void {
    for (const f of fields) {
      f.removeAttribute('aria-invalid');
      const message = messageOf(f);
      if (message) message.textContent = '';
    }
    setNote('');
  }

  function setValues(next: Inputs, updateFields: boolean): void {
    values = next;
    if (updateFields) writeFields();
    renderChecks();
  }

  const stepper: Stepper = {
    id: d.id,
    element: panel,
    stepIds: d.steps.map((s) => s.id),
    state: () => state,
    show(index, fromUser = false) {
      const before = state;
      state = S.goTo(state, index);
      renderSteps();
      // Scenes follow the proof (e.g. 'action' highlights the part of its picture a step is about).
      const detail = { derivation: d.id, step: state.current, stepId: d.steps[state.current]?.id };
      panel.dispatchEvent(new CustomEvent('stepchange', { bubbles: true, detail }));
      // And the page remembers it, for a scene that mounts later (one released far from here).
      panel.ownerDocument.documentElement.dataset.lastStep = JSON.stringify(detail);
      if (fromUser && state !== before)
        options.onUserStep?.(stepper, d.steps[state.current]?.id ?? '');
    },
    openAll: () => steps.forEach((_li, i) => open(i)),
    dispose: () => abort.abort(),
  };

  const act = (action: string | undefined, target: HTMLElement): void => {
    if (action === 'next') stepper.show(state.current + 1, true);
    else if (action === 'prev') stepper.show(state.current - 1, true);
    else if (action === 'all') stepper.show(state.count - 1, true);
    else if (action === 'reset') stepper.show(0, true);
    else if (action === 'new-values') {
      clearMessages();
      setValues(drawInputs(d, seededRandom((Math.random() * 2 ** 32) >>> 0)), true);
    } else if (action === 'edge') {
      const edge = d.edges[Number(target.dataset.edge)];
      if (edge) {
        clearMessages();
        setValues({ ...values, ...edge }, true);
        // Say what the button set ("θ = 0 (edge case 1: theta = 0, …)"), not only on hover.
        setNote(`${target.title}. The checks below use these values.`);
      }
    } else if (action === 'slide-version') {
      const li = target.closest<HTMLLIElement>('li.step');
      const i = li ? steps.indexOf(li) : -1;
      if (!li || i < 0) return;
      const on = !slideVersion.has(i);
      if (on) slideVersion.add(i);
      else slideVersion.delete(i);
      li.classList.toggle('showing-slide', on);
      // The formula and, where the slide reasons differently, the caption: both versions switch together.
      for (const el of li.querySelectorAll<HTMLElement>('[data-version="correct"]'))
        el.toggleAttribute('hidden', on);
      for (const el of li.querySelectorAll<HTMLElement>('[data-version="slide"]'))
        el.toggleAttribute('hidden', !on);
      target.setAttribute('aria-pressed', String(on));
      target.textContent = on ? 'Show the correct version' : 'Show the slide’s version';
      renderCheck(i);
    }
  };

  panel.addEventListener(
    'click',
    (e) => {
      const target = (e.target as HTMLElement).closest<HTMLElement>('[data-action]');
      if (!target || !panel.contains(target)) return;
      // The pressed button stays where it was on screen: Reset after Show all folds away steps
      // above it, which would otherwise carry it (and the reader's place) a screen or more up.
      const before = target.getBoundingClientRect().top;
      act(target.dataset.action, target);
      const moved = target.getBoundingClientRect().top - before;
      if (Math.abs(moved) > 1)
        panel.ownerDocument.defaultView?.scrollBy({ top: moved, behavior: 'instant' });
    },
    listen,
  );
  panel.addEventListener(
    'keydown',
    (e) => {
      if (options.keysTakenElsewhere?.() || e.altKey || e.ctrlKey || e.metaKey) return;
      const target = e.target as HTMLElement;
      if (target.closest('input, textarea, select, [contenteditable="true"]')) return;
      if (e.key === 'ArrowRight' || (e.key === ' ' && !target.closest('button, summary, a'))) {
        e.preventDefault();
        stepper.show(state.current + 1, true);
      } else if (e.key === 'ArrowLeft') {
        e.preventDefault();
        stepper.show(state.current - 1, true);
      }
    },
    listen,
  );
  panel.addEventListener(
    'input',
    () => {
      const next = readFields();
      if (next) setValues(next, false);
    },
    listen,
  );
  // The boxes keep what the reader typed (never rewritten behind their back): when the derivation
  // normalizes the values, the note under the boxes says what the checks use instead.

  panel.classList.add('enhanced');
  panel.querySelector('ol.steps')?.setAttribute('tabindex', '0');
  if (controls) controls.hidden = false;
  writeFields();
  renderSteps();
  renderChecks();
  return stepper;
}
