// A numeric question rendered at build time: reads what the reader typed (the one parser,
// src/widgets/numbers.ts), grades it against the exercise drawn from its seed (src/lessons/grade.ts),
// and says why, at the field.
import { gradeAnswer, type Verdict } from '../../lessons/grade';
import { exerciseAt, exerciseKind } from '../../lessons/index';
import type { ExerciseInstance } from '../../lessons/types';
import { parseNumbers } from '../../widgets/numbers';

/** The outcome of checking a numeric answer. */
export type NumericOutcome =
  Verdict | { readonly kind: 'unreadable'; readonly message: string } | { readonly kind: 'empty' };

/** One numeric question on the page. */
export interface NumericQuestion {
  readonly input: HTMLInputElement;
  /** Grades the typed text and shows the verdict (with the worked answer when `explain`). */
  check(explain: boolean): NumericOutcome;
  /** Draws the exercise of `seed` and clears the field and the verdict. */
  redraw(seed: number): void;
  /** Hides the verdict and the worked answer. */
  clear(): void;
}

const VERDICT_TEXT: Record<'right' | 'wrong' | 'mistake', string> = {
  right: '✓ Right.',
  wrong: '✗ Not yet.',
  mistake: '✗ Not yet.',
};

/** The verdict's words, in bold; the explanation after them stays in the text's own weight. */
function verdictWords(text: string): HTMLElement {
  const strong = document.createElement('strong');
  strong.textContent = text;
  return strong;
}

/** Wires the `.numeric-question` element `root`. */
export function numericQuestion(root: HTMLElement): NumericQuestion {
  const kind = exerciseKind(root.dataset.numeric ?? '');
  // Drawn on the first check, not at start-up: the page's numbers are already in its HTML.
  let current: ExerciseInstance | undefined;
  const exercise = (): ExerciseInstance =>
    (current ??= exerciseAt(kind, Number(root.dataset.seed)));
  const input = root.querySelector<HTMLInputElement>('input')!;
  const feedback = root.querySelector<HTMLElement>('.answer-feedback')!;
  const worked = root.querySelector<HTMLElement>('.worked')!;

  const clear = (): void => {
    feedback.textContent = '';
    delete root.dataset.verdict;
    worked.hidden = true;
    input.removeAttribute('aria-invalid');
  };
  input.addEventListener('input', () => {
    if (root.dataset.verdict === 'unreadable') clear();
  });

  return {
    input,
    check(explain) {
      clear();
      if (input.value.trim() === '') {
        feedback.textContent = explain ? 'Not answered.' : 'Type your answer first.';
        if (explain) {
          root.dataset.verdict = 'wrong';
          worked.hidden = false;
        }
        return { kind: 'empty' };
      }
      const parsed = parseNumbers(input.value, exercise().size);
      if (!parsed.ok) {
        feedback.textContent = `${parsed.message}.`;
        root.dataset.verdict = 'unreadable';
        input.setAttribute('aria-invalid', 'true');
        return { kind: 'unreadable', message: parsed.message };
      }
      const verdict = gradeAnswer(exercise(), parsed.values);
      const why =
        verdict.kind === 'mistake'
          ? ` ${verdict.mistake.feedback}`
          : verdict.kind === 'wrong'
            ? explain
              ? ''
              : ' Check your working against the hint, then try again.'
            : '';
      feedback.replaceChildren(verdictWords(VERDICT_TEXT[verdict.kind]), why);
      root.dataset.verdict = verdict.kind === 'right' ? 'right' : 'wrong';
      worked.hidden = !(explain || verdict.kind === 'right');
      return verdict;
    },
    redraw(seed) {
      root.dataset.seed = String(seed);
      current = exerciseAt(kind, seed);
      root.querySelector('.given')!.textContent = current.given;
      root.querySelector('.worked-text')!.textContent = current.worked;
      input.value = '';
      clear();
    },
    clear,
  };
}
