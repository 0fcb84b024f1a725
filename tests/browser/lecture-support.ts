// Helpers for the lecture-page browser tests.
import type { Page } from 'playwright-core';
import type { AppPage } from './harness';

/** The index of the current step of a panel, and how many steps are shown. */
export async function panelState(
  app: AppPage,
  id: string,
): Promise<{ current: number; shown: number; hash: string }> {
  return app.page.evaluate((pid) => {
    const panel = document.getElementById(pid)!;
    const steps = Array.from(panel.querySelectorAll<HTMLElement>('li.step'));
    return {
      current: steps.findIndex((s) => s.classList.contains('current')),
      shown: steps.filter((s) => !s.hidden).length,
      hash: location.hash,
    };
  }, id);
}

/**
 * Puts every derivation step's content in the page, as printing does (main.ts listens for
 * beforeprint), and returns how many steps were still waiting in their <noscript> before.
 */
export async function openEveryStep(page: Page): Promise<number> {
  return page.evaluate(() => {
    const waiting = document.querySelectorAll('li.step[data-deferred]').length;
    dispatchEvent(new Event('beforeprint'));
    const left = document.querySelectorAll('li.step[data-deferred], li.step noscript').length;
    if (left > 0) throw new Error(`${left} steps still deferred after beforeprint`);
    return waiting;
  });
}
