// A predict-then-see checkpoint: the reader commits to a choice, then sees whether it was right
// and why, what the scene shows, and the step that proves it. Skipping shows the answer; the
// scene works either way. From outside (presenter mode polls the room first), dispatch
//   element.dispatchEvent(new CustomEvent(REVEAL_EVENT))
// on the [data-predict] element to reveal the answer, as Skip does.
import { openDeferred } from '../deferred';
import { choiceText, pickedChoice, pickChoice, rightChoice, showChoiceFeedback } from './choice';

/** The event that reveals a checkpoint's answer when dispatched on its [data-predict] element. */
export const REVEAL_EVENT = 'quaternions:reveal';

/** Wires the checkpoint `root` ([data-predict]); it lives as long as the page. */
export function setUpCheckpoint(root: HTMLElement): void {
  const question = root.querySelector<HTMLElement>('.choice-question')!;
  const status = root.querySelector<HTMLElement>('.lesson-status')!;
  const reveal = root.querySelector<HTMLElement>('[data-reveal]')!;
  const checkButton = root.querySelector<HTMLButtonElement>('[data-action="check"]')!;
  const skipButton = root.querySelector<HTMLButtonElement>('[data-action="reveal"]')!;
  const on = (target: EventTarget, type: string, handler: () => void) =>
    target.addEventListener(type, handler);

  const show = (picked: number | null): void => {
    const right = rightChoice(question);
    showChoiceFeedback(question, picked);
    for (const part of reveal.querySelectorAll('[data-deferred]')) openDeferred(part);
    reveal.hidden = false;
    checkButton.hidden = true;
    skipButton.hidden = true;
    root.dataset.outcome = picked === null ? 'revealed' : picked === right ? 'right' : 'wrong';
    status.textContent =
      picked === null
        ? `The answer is ${choiceText(question, right)}.`
        : picked === right
          ? `Right: ${choiceText(question, right)}.`
          : `Not quite: you chose ${choiceText(question, picked)}. The answer is ${choiceText(question, right)}.`;
  };

  on(checkButton, 'click', () => {
    const picked = pickedChoice(question);
    if (picked === null) {
      status.textContent = 'Choose one of the answers first, or skip to see it.';
      question.querySelector<HTMLInputElement>('input')?.focus();
      return;
    }
    show(picked);
  });
  on(skipButton, 'click', () => show(null));
  on(root, REVEAL_EVENT, () => show(pickedChoice(question)));
  on(root.querySelector('[data-action="again"]')!, 'click', () => {
    showChoiceFeedback(question, null, false);
    pickChoice(question, null);
    reveal.hidden = true;
    checkButton.hidden = false;
    skipButton.hidden = false;
    delete root.dataset.outcome;
    status.textContent = '';
    question.querySelector<HTMLInputElement>('input')?.focus();
  });
  on(question, 'change', () => {
    if (status.textContent?.startsWith('Choose')) status.textContent = '';
  });
}
