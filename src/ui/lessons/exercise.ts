// An exercise block: type an answer, Check (or Enter), and "New numbers" draws another from a new
// seed. The worked answer shows once it is right, or after the second try that is not.
import { numericQuestion } from './numeric';

/** A seed for "New numbers": any 31-bit number; the same seed always gives the same exercise. */
const newSeed = (): number => Math.floor(Math.random() * 2 ** 31);

/** Wires the exercise `root` ([data-exercise]). */
export function setUpExercise(root: HTMLElement): void {
  const question = numericQuestion(root.querySelector<HTMLElement>('.numeric-question')!);
  let misses = 0;
  const check = (): void => {
    // After a miss, a second answer also shows the working (an empty field is only asked for).
    const typed = question.input.value.trim() !== '';
    const outcome = question.check(typed && misses > 0);
    if (outcome.kind === 'wrong' || outcome.kind === 'mistake') misses += 1;
  };
  root.querySelector('[data-action="check"]')!.addEventListener('click', check);
  question.input.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') check();
  });
  root.querySelector('[data-action="new-numbers"]')!.addEventListener('click', () => {
    misses = 0;
    question.redraw(newSeed());
    question.input.focus();
  });
}
