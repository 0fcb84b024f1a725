// A multiple-choice question rendered at build time (src/lecture/render-lessons.ts): which choice
// is picked, and showing the feedback of the picked and the right choice, in words as well as colour.
import { openDeferred } from '../deferred';

/** The verdict words beside a choice's feedback; never colour alone. */
const VERDICT = {
  right: '✓ Right.',
  wrong: '✗ Not this one.',
  answer: '✓ The answer.',
} as const;

/** Which feedback a choice shows: the reader's right pick, a wrong pick, or the answer they did not pick. */
export type ChoiceState = keyof typeof VERDICT;

/** The choices of a question, in order. */
const choicesOf = (question: Element): HTMLElement[] =>
  Array.from(question.querySelectorAll<HTMLElement>('li.choice'));

/** The number of the picked choice (1, 2, …), or null. */
export function pickedChoice(question: Element): number | null {
  const input = question.querySelector<HTMLInputElement>('input[type="radio"]:checked');
  return input ? Number(input.value) : null;
}

/** Picks choice n (restoring saved answers), or none for null. */
export function pickChoice(question: Element, n: number | null): void {
  for (const input of question.querySelectorAll<HTMLInputElement>('input[type="radio"]'))
    input.checked = Number(input.value) === n;
}

/** The number of the right choice. */
export function rightChoice(question: Element): number {
  return Number(question.querySelector<HTMLElement>('li.choice[data-correct]')?.dataset.choice);
}

/** Choice n for announcements, "3 (60°)": its number and its radio's plain-text name (KaTeX's text would repeat itself). */
export function choiceText(question: Element, n: number): string {
  const name = question
    .querySelector(`li.choice[data-choice="${n}"] input`)
    ?.getAttribute('aria-label');
  return name ? `${n} (${name.replace(/^\d+: /, '')})` : String(n);
}

/**
 * Shows the feedback of the picked choice and of the right one (`picked` null: the right one
 * only), or hides all feedback (`show` false). With `lock`, the radios are locked while feedback
 * shows (a checkpoint's committed prediction); a self-test leaves them free to change.
 */
export function showChoiceFeedback(
  question: Element,
  picked: number | null,
  show = true,
  lock = show,
): void {
  const right = rightChoice(question);
  for (const li of choicesOf(question)) {
    const n = Number(li.dataset.choice);
    const state: ChoiceState | null = !show
      ? null
      : n === picked
        ? n === right
          ? 'right'
          : 'wrong'
        : n === right
          ? 'answer'
          : null;
    const feedback = li.querySelector<HTMLElement>('.choice-feedback');
    if (feedback && state) openDeferred(feedback);
    const verdict = li.querySelector<HTMLElement>('.verdict');
    if (feedback) feedback.hidden = state === null;
    if (verdict) verdict.textContent = state ? VERDICT[state] : '';
    if (state) li.dataset.state = state;
    else delete li.dataset.state;
    const input = li.querySelector<HTMLInputElement>('input');
    if (input) input.disabled = lock;
  }
}
