// A part's self-test: answer every item, "Check my answers" shows the score and explains every
// answer; answers are kept in this browser (storage.ts) and "Reset my answers" clears them.
import { pickChoice, pickedChoice, showChoiceFeedback, rightChoice } from './choice';
import { numericQuestion, type NumericQuestion } from './numeric';
import { loadAnswers, NO_ANSWERS, saveAnswers, type SavedAnswers } from './storage';

type Item =
  | {
      readonly id: string;
      readonly root: HTMLElement;
      readonly kind: 'choice';
      readonly question: HTMLElement;
    }
  | {
      readonly id: string;
      readonly root: HTMLElement;
      readonly kind: 'number';
      readonly question: NumericQuestion;
    };

/** Wires the self-test `root` ([data-quiz]). */
export function setUpSelfTest(root: HTMLElement): void {
  const part = root.dataset.quiz ?? '';
  const score = root.querySelector<HTMLElement>('.quiz-score')!;
  const about = root.querySelector<HTMLElement>('.quiz-about')!;
  const items: Item[] = Array.from(root.querySelectorAll<HTMLElement>('.quiz-item'), (li) => {
    const id = li.dataset.item ?? '';
    return li.dataset.kind === 'choice'
      ? {
          id,
          root: li,
          kind: 'choice',
          question: li.querySelector<HTMLElement>('.choice-question')!,
        }
      : {
          id,
          root: li,
          kind: 'number',
          question: numericQuestion(li.querySelector<HTMLElement>('.numeric-question')!),
        };
  });
  let scored = false;

  const storageNote = (message: string | null): void => {
    let note = root.querySelector<HTMLElement>('.quiz-storage-note');
    if (!message) return note?.remove();
    if (!note) {
      note = document.createElement('p');
      note.className = 'quiz-storage-note';
      note.setAttribute('role', 'status');
      about.after(note);
    }
    note.textContent = message;
  };

  const current = (): SavedAnswers => {
    const choices: Record<string, number> = {};
    const numbers: Record<string, string> = {};
    for (const item of items) {
      if (item.kind === 'choice') {
        const n = pickedChoice(item.question);
        if (n !== null) choices[item.id] = n;
      } else if (item.question.input.value !== '') {
        numbers[item.id] = item.question.input.value;
      }
    }
    return { choices, numbers, scored };
  };
  const save = (): void => storageNote(saveAnswers(part, current()));

  const showScore = (): void => {
    scored = true;
    let right = 0;
    const unread: number[] = [];
    items.forEach((item, i) => {
      item.root.querySelector<HTMLElement>('.lesson-proof')!.hidden = false;
      if (item.kind === 'choice') {
        const picked = pickedChoice(item.question);
        showChoiceFeedback(item.question, picked, true, false);
        item.root.querySelector<HTMLElement>('.not-answered')!.hidden = picked !== null;
        if (picked === rightChoice(item.question)) right += 1;
        item.root.dataset.verdict = picked === rightChoice(item.question) ? 'right' : 'wrong';
      } else {
        const outcome = item.question.check(true);
        if (outcome.kind === 'right') right += 1;
        if (outcome.kind === 'unreadable') unread.push(i + 1);
        item.root.dataset.verdict = outcome.kind === 'right' ? 'right' : 'wrong';
      }
    });
    const unreadText = unread.length
      ? ` ${unread.length === 1 ? 'Answer' : 'Answers'} ${unread.join(', ')} could not be read; fix ${unread.length === 1 ? 'it' : 'them'} and check again.`
      : '';
    score.textContent = `You got ${right} of ${items.length} right.${unreadText} Every answer is explained below it.`;
  };

  const reset = (): void => {
    scored = false;
    for (const item of items) {
      delete item.root.dataset.verdict;
      item.root.querySelector<HTMLElement>('.lesson-proof')!.hidden = true;
      if (item.kind === 'choice') {
        showChoiceFeedback(item.question, null, false);
        pickChoice(item.question, null);
        item.root.querySelector<HTMLElement>('.not-answered')!.hidden = true;
      } else {
        item.question.input.value = '';
        item.question.clear();
      }
    }
  };

  const loaded = loadAnswers(part);
  const saved = loaded.ok ? (loaded.answers ?? NO_ANSWERS) : NO_ANSWERS;
  if (!loaded.ok) storageNote(loaded.message);
  for (const item of items) {
    if (item.kind === 'choice') pickChoice(item.question, saved.choices[item.id] ?? null);
    else item.question.input.value = saved.numbers[item.id] ?? '';
  }
  if (saved.scored) showScore();

  root.addEventListener('change', (event) => {
    // A changed answer's old verdict no longer holds: it waits for the next check.
    const li = (event.target as HTMLElement).closest<HTMLElement>('.quiz-item');
    const item = items.find((i) => i.root === li);
    if (item?.kind === 'choice' && item.root.dataset.verdict) {
      showChoiceFeedback(item.question, null, false);
      item.root.querySelector<HTMLElement>('.not-answered')!.hidden = true;
      delete item.root.dataset.verdict;
    }
    save();
  });
  root.addEventListener('input', save);
  root.addEventListener('keydown', (event) => {
    if (event.key === 'Enter' && (event.target as HTMLElement).matches('input[type="text"]')) {
      showScore();
      save();
    }
  });
  root.querySelector('[data-action="score"]')!.addEventListener('click', () => {
    showScore();
    save();
  });
  root.querySelector('[data-action="reset"]')!.addEventListener('click', () => {
    reset();
    storageNote(saveAnswers(part, null));
    score.textContent = 'Your answers are cleared.';
    items[0]?.root.querySelector<HTMLInputElement>('input')?.focus();
  });
}
