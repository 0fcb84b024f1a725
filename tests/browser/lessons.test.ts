// Lessons in a real browser: every checkpoint embedded alone answers right and wrong (the known
// mistake's own feedback), reveals on Skip and from outside (presenter mode's hook), and by
// keyboard alone; every self-test scores, explains, keeps its answers in this browser and resets;
// an exercise checks, explains a slip and draws new numbers. All on one reused page of small embeds.
import type { Locator, Page } from 'playwright-core';
import { expect, it } from 'vitest';
import { splitInlineTex } from '../../src/lecture/html';
import { checkpoints, exerciseAt, exerciseKind, selfTests } from '../../src/lessons/index';
import { storageKey } from '../../src/ui/lessons/storage';
import { baseUrl, describeInBrowser, runAxe, sharedApp } from './harness';

/** The longest plain-text piece of prose (its TeX typeset by KaTeX reads differently). */
const plainPiece = (prose: string): string =>
  splitInlineTex(prose)
    .filter((p) => p.kind === 'text')
    .map((p) => p.value.replace(/\*/g, '').trim())
    .sort((a, b) => b.length - a.length)[0] ?? '';

const normalized = (text: string): string => text.replace(/\s+/g, ' ');

async function embed(page: Page, id: string): Promise<void> {
  await page.goto(new URL(`?embed=${id}`, baseUrl()).href, { waitUntil: 'domcontentloaded' });
  await page.waitForSelector('html[data-ready="true"]');
}

/** The choice numbers whose feedback shows, with their state (right, wrong, answer). */
const shownFeedback = (root: Locator): Promise<string[]> =>
  root.evaluate((el) =>
    Array.from(el.querySelectorAll<HTMLElement>('li.choice'))
      .filter((li) => !li.querySelector<HTMLElement>('.choice-feedback')!.hidden)
      .map((li) => `${li.dataset.choice}:${li.dataset.state}`),
  );

/** Types the text a reader would for these numbers ("0.5, −1"). */
const typed = (values: readonly number[]): string =>
  values.map((v) => String(Math.round(v * 1000) / 1000)).join(', ');

describeInBrowser('lessons', () => {
  const shared = sharedApp('?embed=none-such', { waitFor: 'html[data-ready="true"]' });

  it('every checkpoint embeds alone: a wrong pick gets its own feedback, a right one is confirmed, Skip and the outside hook reveal; axe finds nothing', async () => {
    const page = shared().page;
    for (const c of checkpoints) {
      await embed(page, `predict-${c.id}`);
      const root = page.locator(`[data-predict="${c.id}"]`);
      const status = root.locator('.lesson-status');
      const right = c.choices.findIndex((x) => x.correct) + 1;
      // A known mistake where the checkpoint has one, else any wrong answer.
      const mistaken = c.choices.findIndex((x) => x.mistake);
      const wrongIndex = mistaken >= 0 ? mistaken : c.choices.findIndex((x) => !x.correct);
      const wrong = wrongIndex + 1;

      await root.locator('[data-action="check"]').click();
      expect(await status.innerText(), c.id).toContain('Choose one of the answers first');
      expect(await root.locator('[data-reveal]').isHidden()).toBe(true);

      await root.locator(`li[data-choice="${wrong}"] label`).click();
      await root.locator('[data-action="check"]').click();
      expect(await status.innerText(), c.id).toContain(`Not quite: you chose ${wrong} (`);
      expect(await status.innerText(), c.id).toContain(`The answer is ${right} (`);
      expect(await status.innerText(), c.id).not.toMatch(/[\\^{}$]/); // plain text, never TeX
      expect(await shownFeedback(root), c.id).toEqual([`${wrong}:wrong`, `${right}:answer`].sort());
      const wrongFeedback = normalized(
        await root.locator(`li[data-choice="${wrong}"] .choice-feedback`).innerText(),
      );
      expect(wrongFeedback, c.id).toContain('✗ Not this one.');
      expect(wrongFeedback, c.id).toContain(
        normalized(plainPiece(c.choices[wrongIndex]!.feedback)),
      );
      expect(await root.locator('[data-reveal]').isVisible()).toBe(true);
      const target =
        'section' in c.proof ? c.proof.section : `${c.proof.derivation}-${c.proof.step}`;
      expect(await root.locator('.lesson-proof a').getAttribute('href')).toBe(`#${target}`);

      await root.locator('[data-action="again"]').click();
      expect(await shownFeedback(root)).toEqual([]);
      expect(await root.locator('input:checked').count()).toBe(0);
      await root.locator(`li[data-choice="${right}"] label`).click();
      await root.locator('[data-action="check"]').click();
      expect(await status.innerText(), c.id).toMatch(new RegExp(`^Right: ${right} \\(.+\\)\\.$`));
      expect(await shownFeedback(root)).toEqual([`${right}:right`]);
      const rightFeedback = root.locator(`li[data-choice="${right}"] .choice-feedback`);
      expect(normalized(await rightFeedback.innerText())).toContain('✓ Right.');

      // Revealed without a pick: by Skip on the first, from outside (presenter mode) on the rest.
      await root.locator('[data-action="again"]').click();
      if (c === checkpoints[0]) await root.locator('[data-action="reveal"]').click();
      else await root.evaluate((el) => el.dispatchEvent(new CustomEvent('quaternions:reveal')));
      expect(await shownFeedback(root), c.id).toEqual([`${right}:answer`]);
      expect(await status.innerText()).toContain(`The answer is ${right} (`);
      expect(await root.locator('[data-reveal]').isVisible()).toBe(true);
      expect(await runAxe(page), c.id).toEqual([]);
    }
  }, 120_000);

  it('a checkpoint is answered by keyboard alone: Tab to the choices, arrows to pick, Tab and Enter to check', async () => {
    const page = shared().page;
    const c = checkpoints.find((x) => x.id === 'sandwich-angle')!;
    await embed(page, `predict-${c.id}`);
    await page.keyboard.press('Tab'); // the first radio
    for (let i = 1; i < c.choices.findIndex((x) => x.correct) + 1; i++)
      await page.keyboard.press('ArrowDown');
    await page.keyboard.press('Tab'); // Check my prediction
    await page.keyboard.press('Enter');
    const status = page.locator('.lesson-status');
    expect(await status.innerText()).toMatch(/^Right: 3 \(60°\)\.$/);
    expect(await status.getAttribute('role')).toBe('status');
  });

  it('a self-test is answered by keyboard alone: Tab reaches every question once, in order, then Check and Reset', async () => {
    const page = shared().page;
    const test = selfTests.find((t) => t.part === 'rotations')!;
    await embed(page, 'quiz-rotations');
    await page.evaluate((key) => localStorage.removeItem(key), storageKey('rotations'));
    const reached: string[] = [];
    for (let i = 0; i < test.items.length + 2; i++) {
      await page.keyboard.press('Tab');
      const focused = await page.evaluate(() => {
        const el = document.activeElement as HTMLInputElement | HTMLButtonElement;
        return (
          el.closest<HTMLElement>('.quiz-item')?.dataset.item ?? el.dataset.action ?? el.tagName
        );
      });
      reached.push(focused);
      const item = test.items.find((x) => x.id === focused);
      if (item?.kind === 'choice') await page.keyboard.press('Space'); // picks the focused choice
      if (item?.kind === 'number') await page.keyboard.type('1');
    }
    expect(reached).toEqual([...test.items.map((x) => x.id), 'score', 'reset']);
    // Leave the first question unanswered: after the check it says so.
    await page
      .locator('[data-quiz] .quiz-item')
      .first()
      .locator('input:checked')
      .evaluate((r) => {
        (r as HTMLInputElement).checked = false;
        r.dispatchEvent(new Event('change', { bubbles: true }));
      });
    await page.keyboard.press('Shift+Tab');
    await page.keyboard.press('Enter'); // Check my answers
    expect(await page.locator('.quiz-score').innerText()).toMatch(/^You got \d of 8 right\./);
    expect(await page.locator('.quiz-item').first().locator('.not-answered').innerText()).toBe(
      'Not answered: the answer is marked above.',
    );
    await page.keyboard.press('Tab');
    await page.keyboard.press('Enter'); // Reset my answers
    expect(await page.locator('.quiz-score').innerText()).toBe('Your answers are cleared.');
  });

  it.each(selfTests.map((t) => [t.part, t] as const))(
    'the %s self-test scores, explains every answer, keeps the answers in this browser, and resets',
    async (part, test) => {
      const page = shared().page;
      await embed(page, `quiz-${part}`);
      await page.evaluate((key) => localStorage.removeItem(key), storageKey(part));
      await embed(page, `quiz-${part}`);
      const root = page.locator(`[data-quiz="${part}"]`);
      expect(await runAxe(page), `${part} before`).toEqual([]);
      // Everything right, except the first choice item (a wrong pick) and the first numeric item (its known slip).
      const firstChoice = test.items.find((i) => i.kind === 'choice')!;
      const firstNumber = test.items.find((i) => i.kind === 'number')!;
      let slipFeedback = '';
      for (const item of test.items) {
        const li = root.locator(`[data-item="${item.id}"]`);
        if (item.kind === 'choice') {
          const pick =
            item.choices.findIndex((c) => (item === firstChoice ? !c.correct : c.correct)) + 1;
          await li.locator(`li[data-choice="${pick}"] label`).click();
        } else {
          const e = exerciseAt(exerciseKind(item.exercise), item.seed);
          const answer = item === firstNumber ? e.mistakes[0]!.answer : e.answers[0]!;
          if (item === firstNumber) slipFeedback = e.mistakes[0]!.feedback;
          await li.locator('input').fill(typed(answer));
        }
      }
      await root.locator('[data-action="score"]').click();
      const n = test.items.length;
      const score = root.locator('.quiz-score');
      expect(await score.innerText()).toBe(
        `You got ${n - 2} of ${n} right. Every answer is explained below it.`,
      );
      const verdicts = await root
        .locator('.quiz-item')
        .evaluateAll((els) =>
          els.map(
            (el) => `${(el as HTMLElement).dataset.item}:${(el as HTMLElement).dataset.verdict}`,
          ),
        );
      expect(verdicts).toEqual(
        test.items.map(
          (i) => `${i.id}:${i === firstChoice || i === firstNumber ? 'wrong' : 'right'}`,
        ),
      );
      const slip = root.locator(`[data-item="${firstNumber.id}"]`);
      expect(await slip.locator('.answer-feedback').innerText()).toBe(`✗ Not yet. ${slipFeedback}`);
      expect(await slip.locator('.worked').isVisible()).toBe(true);
      // Every item shows its explanation and where it is shown.
      expect(await root.locator('.lesson-proof:visible').count()).toBe(n);
      expect(await root.locator('.choice-feedback:visible').count()).toBeGreaterThanOrEqual(
        test.items.filter((i) => i.kind === 'choice').length + 1,
      );
      expect(await runAxe(page), `${part} scored`).toEqual([]);

      // Back later: the answers and the score are still there, in this browser only.
      await embed(page, `quiz-${part}`);
      expect(await score.innerText()).toContain(`You got ${n - 2} of ${n} right.`);
      const saved = JSON.parse(
        (await page.evaluate((key) => localStorage.getItem(key), storageKey(part)))!,
      );
      expect(Object.keys(saved.choices).length + Object.keys(saved.numbers).length).toBe(n);

      // A wrong answer can be changed and checked again.
      const first = root.locator(`[data-item="${firstChoice.id}"]`);
      const rightPick =
        firstChoice.kind === 'choice' ? firstChoice.choices.findIndex((c) => c.correct) + 1 : 0;
      await first.locator(`li[data-choice="${rightPick}"] label`).click();
      expect(await first.locator('.choice-feedback:visible').count()).toBe(0);
      await root.locator('[data-action="score"]').click();
      expect(await score.innerText()).toContain(`You got ${n - 1} of ${n} right.`);

      await root.locator('[data-action="reset"]').click();
      expect(await score.innerText()).toBe('Your answers are cleared.');
      expect(await root.locator('input:checked').count()).toBe(0);
      expect(
        await root
          .locator('.choice-feedback:visible, .worked:visible, .lesson-proof:visible')
          .count(),
      ).toBe(0);
      expect(await page.evaluate((key) => localStorage.getItem(key), storageKey(part))).toBeNull();
    },
    60_000,
  );

  it('a self-test says so where it cannot read an answer, or cannot keep the answers', async () => {
    const page = shared().page;
    await embed(page, 'quiz-operations');
    const root = page.locator('[data-quiz="operations"]');
    const item = root.locator('[data-item="quiz-product"]');
    await item.locator('input').fill('1, 2');
    await root.locator('[data-action="score"]').click();
    expect(await item.locator('.answer-feedback').innerText()).toBe(
      'Type 4 numbers separated by commas (this has 2).',
    );
    expect(await item.locator('input').getAttribute('aria-invalid')).toBe('true');
    expect(await root.locator('.quiz-score').innerText()).toContain('Answer 5 could not be read');
    await page.evaluate(() =>
      Object.defineProperty(window, 'localStorage', {
        get: () => {
          throw new DOMException('The operation is insecure.', 'SecurityError');
        },
      }),
    );
    await item.locator('input').fill('1, 2, 3, 4');
    expect(await root.locator('.quiz-storage-note').innerText()).toContain(
      'does not let the page keep your answers',
    );
    await root.locator('[data-action="reset"]').click();
  });

  it('an exercise explains a known slip, confirms the right answer with its working, and draws new numbers', async () => {
    const page = shared().page;
    await embed(page, 'norm-inverse');
    const root = page.locator('[data-exercise="inverse"]');
    const question = root.locator('.numeric-question');
    const e = exerciseAt(exerciseKind('inverse'), Number(await question.getAttribute('data-seed')));
    const feedback = root.locator('.answer-feedback');
    await root.locator('input').fill(typed(e.mistakes[0]!.answer));
    await root.locator('[data-action="check"]').click();
    expect(await feedback.innerText()).toBe(`✗ Not yet. ${e.mistakes[0]!.feedback}`);
    expect(await root.locator('.worked').isHidden()).toBe(true);
    await root.locator('input').fill(typed(e.answers[0]!));
    await root.locator('input').press('Enter');
    expect(await feedback.innerText()).toBe('✓ Right.');
    expect(await root.locator('.worked').innerText()).toContain(e.worked);

    const before = await root.locator('.given').innerText();
    await root.locator('[data-action="new-numbers"]').click();
    const seed = Number(await question.getAttribute('data-seed'));
    const next = exerciseAt(exerciseKind('inverse'), seed);
    expect(await root.locator('.given').innerText()).toBe(next.given);
    expect(next.given === before || (await root.locator('input').inputValue()) === '').toBe(true);
    expect(await feedback.isHidden()).toBe(true);
    expect(await root.locator('.lesson-proof a').getAttribute('href')).toBe(
      '#norm-and-inverse-inverse',
    );
  });
});
